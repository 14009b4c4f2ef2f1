;;;; handler-case and ignore-errors on simple errors (the full condition system comes later).

;;; case: handler-case-no-error-returns-value
(handler-case (+ 1 2) (error () 'failed))

;;; case: handler-case-catches-simple-error
(handler-case (error "boom") (error () 'caught))

;;; case: handler-case-binds-condition-message
(handler-case (error "boom ~a" 42)
  (error (c) (format nil "~a" c)))

;;; case: handler-case-simple-error-clause
(handler-case (error "x") (simple-error () 'simple))

;;; case: handler-case-first-matching-clause
(handler-case (error "x")
  (type-error () 'type)
  (simple-error () 'simple)
  (error () 'error))

;;; case: handler-case-type-error-from-car
(handler-case (car 5) (type-error () 'type-error-caught))

;;; case: handler-case-division-by-zero
(handler-case (/ 10 0) (division-by-zero () 'div0) (arithmetic-error () 'arith))

;;; case: handler-case-arithmetic-error-superclass
(handler-case (/ 10 0) (arithmetic-error () 'arith))

;;; case: handler-case-non-matching-propagates
(handler-case (error "x") (type-error () 'wrong-clause))

;;; case: handler-case-nested-inner-handles
(handler-case
    (handler-case (error "inner") (error () 'inner-handler))
  (error () 'outer-handler))

;;; case: handler-case-nested-outer-handles
(handler-case
    (handler-case (error "x") (type-error () 'inner-handler))
  (error () 'outer-handler))

;;; case: handler-case-error-from-called-function
(defun fails (x) (if (> x 0) (error "positive") 'fine))
(list (handler-case (fails -1) (error () 'caught))
      (handler-case (fails 1) (error () 'caught)))

;;; case: handler-case-runs-unwind-protect-cleanup
(let ((log '()))
  (list (handler-case (unwind-protect (error "x") (push 'cleanup log))
          (error () 'handled))
        log))

;;; case: handler-case-restores-special-binding
(defvar *state* 'outside)
(handler-case (let ((*state* 'inside)) (error "x"))
  (error () *state*))

;;; case: handler-case-no-error-clause
(handler-case (values 1 2) (:no-error (a b) (list 'no-error a b)))

;;; case: handler-case-error-in-handler-propagates
(handler-case (error "first") (error () (error "second")))

;;; case: handler-case-catches-program-error-from-argument-count
(defun one-arg (x) x)
(handler-case (one-arg 1 2) (program-error () 'program-error-caught))

;;; case: handler-case-catches-unbound-variable
(handler-case (symbol-value 'no-such-variable-anywhere) (unbound-variable () 'unbound))

;;; case: ignore-errors-no-error-value
(ignore-errors (+ 1 2))

;;; case: ignore-errors-returns-nil-on-error
(ignore-errors (error "boom") 'not-reached)

;;; case: ignore-errors-second-value-is-condition
(multiple-value-bind (v c) (ignore-errors (error "boom"))
  (list v (typep c 'simple-error)))

;;; case: ignore-errors-type-error
(list (ignore-errors (car 'x)) 'continued)

;;; case: ignore-errors-in-loop
(loop for x in '(1 0 2) collect (ignore-errors (/ 10 x)))

;;; case: error-with-format-arguments-message
(handler-case (error "~a + ~a" 1 2) (simple-error (c) (princ-to-string c)))

;;; case: handler-case-catches-ecase-failure
(handler-case (ecase 5 (1 'one)) (type-error () 'ecase-failed))

;;; case: handler-case-catches-assert
(handler-case (assert (= 1 2)) (error () 'assert-failed))

;;; case: handler-case-catches-throw-without-catch
(handler-case (throw 'no-catch 1) (control-error () 'control-error-caught))

;;; case: error-with-type-error-keyword-class
(handler-case (error 'type-error :datum 1 :expected-type 'string)
  (type-error (c) (list (type-error-datum c) (type-error-expected-type c))))

;;; case: error-with-condition-class-escapes
(error 'program-error)

;;; case: simple-condition-format-control
(handler-case (error "fmt ~a" 1)
  (simple-error (c) (list (simple-condition-format-control c)
                          (simple-condition-format-arguments c))))
