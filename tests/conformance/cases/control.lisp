;;;; Standard control macros: conditionals, iteration, binding and checking.

;;; case: when-true
(when t 1 2)

;;; case: when-false-is-nil
(when nil 1 2)

;;; case: unless-false
(unless nil 1 2)

;;; case: unless-true-is-nil
(unless t 1 2)

;;; case: cond-first-true-clause
(let ((x 5))
  (cond ((< x 0) 'negative) ((< x 10) 'small) (t 'large)))

;;; case: cond-no-clause-is-nil
(cond (nil 1) ((= 1 2) 2))

;;; case: cond-test-only-clause-returns-test
(cond ((member 2 '(1 2 3))) (t 'no))

;;; case: cond-clause-body-progn
(cond (t 1 2 3))

;;; case: case-matches-key
(case 2 (1 'one) (2 'two) (3 'three))

;;; case: case-key-list
(case 'b ((a b c) 'first-three) (otherwise 'other))

;;; case: case-otherwise
(case 99 (1 'one) (otherwise 'other))

;;; case: case-t-clause
(case 99 (1 'one) (t 'default))

;;; case: case-no-match-is-nil
(case 99 (1 'one))

;;; case: case-uses-eql
(case 1.0 (1 'integer-one) (1.0 'float-one))

;;; case: case-nil-key-list-matches-nothing
(case nil (() 'empty-keys) (otherwise 'fell-through))

;;; case: ecase-match
(ecase 'b (a 1) (b 2))

;;; case: ecase-no-match-is-type-error
(ecase 'z (a 1) (b 2))

;;; case: typecase-dispatch
(mapcar (lambda (x) (typecase x (integer 'int) (string 'str) (symbol 'sym) (t 'other)))
        (list 1 "s" 'a 1.5))

;;; case: typecase-no-match-is-nil
(typecase 1.5 (integer 'int) (string 'str))

;;; case: typecase-otherwise
(typecase #\c (integer 'int) (otherwise 'other))

;;; case: etypecase-match
(etypecase '(1) (cons 'cons) (null 'null))

;;; case: etypecase-no-match-is-type-error
(etypecase 1 (string 'str) (symbol 'sym))

;;; case: and-all-true-returns-last
(and 1 2 3)

;;; case: and-stops-at-nil
(let ((n 0)) (list (and 1 nil (setq n 1)) n))

;;; case: and-empty-is-t
(and)

;;; case: or-first-true
(or nil 2 3)

;;; case: or-all-false
(or nil nil)

;;; case: or-empty-is-nil
(or)

;;; case: or-stops-at-first-true
(let ((n 0)) (list (or 1 (setq n 1)) n))

;;; case: or-primary-value-only-in-middle
(multiple-value-list (or (values nil 1) (values 2 3)))

;;; case: not-of-nil-and-non-nil
(list (not nil) (not 0) (not '()))

;;; case: dolist-result-form
(let ((sum 0)) (dolist (x '(1 2 3) sum) (setq sum (+ sum x))))

;;; case: dolist-returns-nil
(dolist (x '(1 2)) x)

;;; case: dolist-return-exits
(dolist (x '(1 2 3 4)) (when (> x 2) (return (* x 10))))

;;; case: dolist-var-nil-in-result
(dolist (x '(1 2 3) x))

;;; case: dotimes-count
(let ((acc '())) (dotimes (i 4 acc) (push i acc)))

;;; case: dotimes-result-sees-count
(dotimes (i 3 i))

;;; case: dotimes-zero-iterations
(let ((n 0)) (dotimes (i 0 n) (setq n 1)))

;;; case: do-parallel-step
(do ((i 0 (+ i 1))
     (acc '() (cons i acc)))
    ((= i 3) acc))

;;; case: do-parallel-step-sees-old-values
(do ((a 1 b) (b 2 a) (n 0 (+ n 1)))
    ((= n 3) (list a b)))

;;; case: do-star-sequential-step
(do* ((i 0 (+ i 1))
      (sq (* i i) (* i i)))
     ((= i 3) sq))

;;; case: do-body-and-return
(do ((i 0 (+ i 1))) (nil) (when (= i 5) (return 'five)))

;;; case: do-no-step-variable
(do ((i 0 (+ i 1)) (fixed 'same)) ((= i 2) fixed))

;;; case: do-tagbody-in-body
(let ((log '()))
  (do ((i 0 (+ i 1))) ((= i 3) log)
    (when (= i 1) (go skip))
    (push i log)
    skip))

;;; case: prog1-returns-first
(let ((x 1)) (prog1 x (setq x 2)))

;;; case: prog2-returns-second
(prog2 1 2 3)

;;; case: psetq-parallel-assignment
(let ((a 1) (b 2)) (psetq a b b a) (list a b))

;;; case: psetq-returns-nil
(let ((a 1)) (psetq a 2))

;;; case: return-from-nil-block-in-do
(do ((i 0 (+ i 1))) ((= i 10) 'never) (when (= i 2) (return i)))

;;; case: multiple-value-bind-basic
(multiple-value-bind (q r) (floor 17 5) (list q r))

;;; case: multiple-value-bind-missing-values-are-nil
(multiple-value-bind (a b c) (values 1 2) (list a b c))

;;; case: multiple-value-bind-extra-values-ignored
(multiple-value-bind (a) (values 1 2 3) a)

;;; case: multiple-value-list-of-values
(multiple-value-list (values 1 2 3))

;;; case: multiple-value-list-of-no-values
(multiple-value-list (values))

;;; case: values-primary-only-in-argument
(list (values 1 2) (floor 7 2))

;;; case: values-list
(multiple-value-list (values-list '(a b c)))

;;; case: nth-value-second
(nth-value 1 (floor 17 5))

;;; case: nth-value-out-of-range-is-nil
(nth-value 5 (values 1 2))

;;; case: destructuring-bind-flat
(destructuring-bind (a b c) '(1 2 3) (list c b a))

;;; case: destructuring-bind-nested
(destructuring-bind (a (b c) d) '(1 (2 3) 4) (list a b c d))

;;; case: destructuring-bind-optional-key-rest
(destructuring-bind (a &optional (b 2) &rest r) '(1) (list a b r))

;;; case: destructuring-bind-key
(destructuring-bind (&key x (y 'dy)) '(:x 1) (list x y))

;;; case: destructuring-bind-dotted
(destructuring-bind (a . b) '(1 2 3) (list a b))

;;; case: destructuring-bind-whole
(destructuring-bind (&whole w a b) '(1 2) (list w a b))

;;; case: destructuring-bind-too-few-is-error
(destructuring-bind (a b) '(1) (list a b))

;;; case: destructuring-bind-too-many-is-error
(destructuring-bind (a) '(1 2) a)

;;; case: assert-passes
(let ((x 5)) (assert (> x 0)) 'ok)

;;; case: assert-fails-is-simple-error
(let ((x -5)) (assert (> x 0)) 'ok)

;;; case: assert-with-message-fails
(let ((x -5)) (assert (> x 0) (x) "x must be positive, got ~a" x) 'ok)

;;; case: check-type-passes
(let ((x 5)) (check-type x integer) 'ok)

;;; case: check-type-fails-is-type-error
(let ((x "five")) (check-type x integer) 'ok)

;;; case: check-type-compound-type
(let ((x 5)) (check-type x (integer 0 10)) 'ok)

;;; case: check-type-compound-type-fails
(let ((x 50)) (check-type x (integer 0 10)) 'ok)

;;; case: return-from-named-in-dolist-in-function
(defun find-big (xs) (dolist (x xs 'none) (when (> x 10) (return x))))
(list (find-big '(1 20 30)) (find-big '(1 2)))
