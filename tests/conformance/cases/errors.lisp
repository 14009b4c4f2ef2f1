;;;; Errors as outcomes: bad programs end in a Lisp condition, as SBCL's eval signals it.

;;; case: error-simple-string
(error "x")

;;; case: error-after-definitions
(defun check (x) (if (> x 10) (error "too big: ~a" x) x))
(check 5)
(check 50)

;;; case: earlier-form-error-is-outcome
(error "first form fails")
'never-reached

;;; case: car-of-integer-is-type-error
(car 1)

;;; case: cdr-of-string-is-type-error
(cdr "abc")

;;; case: division-by-zero-in-function
(defun ratio-of (a b) (/ a b))
(ratio-of 1 0)

;;; case: wrong-argument-count-to-defun
(defun needs-one (x) x)
(needs-one)

;;; case: wrong-argument-count-to-lambda
((lambda (a b) (+ a b)) 1)

;;; case: wrong-argument-count-to-labels
(labels ((f (a) a)) (f 1 2))

;;; case: wrong-argument-count-to-builtin
(car '(1) '(2))

;;; case: unbound-variable-reference
(+ undefined-variable-here 1)

;;; case: unbound-variable-in-function
(defun reads-free () free-variable-never-bound)
(reads-free)

;;; case: unbound-variable-symbol-value
(symbol-value 'nobody-bound-this)

;;; case: unbound-variable-after-let-ends
(let ((temp 1)) temp)
temp

;;; case: ecase-fall-through-is-type-error
(ecase 'c (a 1) (b 2))

;;; case: etypecase-fall-through-is-type-error
(etypecase "s" (integer 1))

;;; case: go-to-missing-tag-in-tagbody
(tagbody (go missing))

;;; case: go-to-missing-tag-inside-function
(defun bad-go () (tagbody start (go missing)))
(bad-go)

;;; case: defun-with-bad-go-is-still-defined
(defun bad-go () (tagbody start (go missing)))
'defined-fine

;;; case: go-without-tagbody
(go anywhere)

;;; case: return-from-unknown-block
(return-from nowhere 1)

;;; case: return-from-unknown-block-inside-function
(defun bad-return () (return-from not-this-name 1))
(bad-return)

;;; case: return-outside-nil-block
(return 1)

;;; case: malformed-let-binding
(let ((x 1 2)) x)

;;; case: malformed-let-binding-inside-function
(defun bad-let () (let ((x 1 2)) x))
(bad-let)

;;; case: malformed-let-star-binding
(let* ((x 1 2)) x)

;;; case: malformed-let-not-a-list
(let x x)

;;; case: malformed-if-no-arguments-inside-lambda
(funcall (lambda () (if)))

;;; case: malformed-if-too-many-arguments-inside-function
(defun bad-if () (if t 1 2 3))
(bad-if)

;;; case: malformed-quote-inside-function
(defun bad-quote () (quote))
(bad-quote)

;;; case: malformed-quote-two-arguments-inside-let
(let () (quote a b))

;;; case: malformed-setq-odd-arguments-inside-function
(defun bad-setq () (let ((x 1)) (setq x 2 x)))
(bad-setq)

;;; case: malformed-setq-of-constant-name
(let () (setq 1 2))

;;; case: malformed-block-without-name
(let () (block))

;;; case: malformed-function-of-non-function-name
(let () (function 1))

;;; case: malformed-flet-definition
(flet ((f)) 1)

;;; case: malformed-lambda-list-in-lambda
(funcall (lambda (&optional &optional) 1))

;;; case: malformed-macro-use-inside-function
(defun bad-when () (when))
(bad-when)

;;; case: malformed-dolist-inside-function
(defun bad-dolist () (dolist (x) x))
(bad-dolist)

;;; case: lambda-in-operator-position-wrong-count
((lambda (x) x))

;;; case: setq-of-defconstant-is-error
(defconstant +fixed+ 1)
(defun change-fixed () (setq +fixed+ 2))
(change-fixed)

;;; case: check-type-failure-is-type-error
(defun wants-string (s) (check-type s string) s)
(wants-string 5)

;;; case: assert-failure-is-simple-error
(defun wants-positive (n) (assert (plusp n)) n)
(wants-positive -1)

;;; case: error-condition-class-by-name
(error 'type-error :datum 1 :expected-type 'list)

;;; case: error-division-by-zero-class-by-name
(error 'division-by-zero)

;;; case: signalling-inside-deep-recursion
(defun countdown (n) (if (zerop n) (error "bottom") (+ 1 (countdown (- n 1)))))
(countdown 20)

;;; case: funcall-of-non-function-is-type-error
(funcall 5)

;;; case: apply-last-argument-not-list-is-error
(apply #'+ 1 2)

;;; case: aref-out-of-bounds-is-type-error
(aref (vector 1 2) 5)

;;; case: throw-to-missing-catch-is-control-error
(defun toss () (throw 'missing-tag 1))
(toss)
