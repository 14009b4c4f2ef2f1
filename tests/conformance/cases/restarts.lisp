;;; case: restart-case-returns-the-form-value-without-a-restart
(restart-case (+ 1 2) (use-value (v) v))

;;; case: invoke-restart-returns-from-restart-case
(handler-bind ((error (lambda (c) (declare (ignore c)) (invoke-restart 'use-value 42))))
  (restart-case (error "boom") (use-value (v) (list 'used v))))

;;; case: restart-case-clause-with-report-and-several-arguments
(handler-bind ((error (lambda (c) (declare (ignore c)) (invoke-restart 'retry-with 1 2))))
  (restart-case (error "boom")
    (retry-with (a b) :report "Retry with two values." (+ a b))))

;;; case: restart-case-restarts-unwind-the-stack
(let ((log '()))
  (handler-bind ((error (lambda (c) (declare (ignore c)) (invoke-restart 'skip))))
    (restart-case (unwind-protect (error "boom") (push 'cleanup log))
      (skip () (push 'skipped log))))
  log)

;;; case: restart-bind-calls-the-function-without-unwinding
(restart-bind ((double (lambda (x) (* 2 x))))
  (invoke-restart 'double 21))

;;; case: find-restart-finds-an-active-restart
(restart-case (list (restart-name (find-restart 'my-restart)) (find-restart 'other-restart))
  (my-restart () nil))

;;; case: find-restart-outside-its-extent-is-nil
(progn (restart-case nil (gone () nil)) (find-restart 'gone))

;;; case: invoke-restart-of-an-inactive-restart-is-a-control-error
(invoke-restart 'no-such-restart-active)

;;; case: compute-restarts-lists-inner-restarts-first
(restart-case
    (restart-case (subseq (mapcar #'restart-name (compute-restarts)) 0 3)
      (inner () nil))
  (outer-a () nil)
  (outer-b () nil))

;;; case: restart-case-associates-restarts-with-the-signalled-condition
(define-condition my-problem (error) ())
(handler-bind ((my-problem (lambda (c)
                             (invoke-restart (find-restart 'fix c) (type-of c)))))
  (restart-case (error 'my-problem)
    (fix (what) (list 'fixed what))))

;;; case: restarts-of-another-condition-are-not-found
(let ((other (make-condition 'simple-error :format-control "other" :format-arguments nil)))
  (handler-bind ((error (lambda (c)
                          (declare (ignore c))
                          (return-from nil nil))))
    nil)
  (handler-case
      (restart-case (error "mine")
        (mine () :test (lambda (c) (declare (ignore c)) t) 'mine))
    (error (c) (list (not (null (find-restart 'mine c)))
                     (not (null (find-restart 'mine other)))))))

;;; case: restart-test-function-hides-a-restart
(restart-case (find-restart 'hidden)
  (hidden () :test (lambda (c) (declare (ignore c)) nil) nil))

;;; case: with-simple-restart-returns-nil-and-t
(handler-bind ((error (lambda (c) (declare (ignore c)) (invoke-restart 'skip-it))))
  (multiple-value-list (with-simple-restart (skip-it "Skip ~a." 'it) (error "boom"))))

;;; case: with-simple-restart-without-a-condition
(multiple-value-list (with-simple-restart (skip-it "Skip.") (values 1 2)))

;;; case: use-value-function-invokes-the-restart
(handler-bind ((error (lambda (c) (use-value 7 c))))
  (restart-case (error "boom") (use-value (v) (* v 2))))

;;; case: store-value-function-invokes-the-restart
(handler-bind ((error (lambda (c) (store-value 'stored c))))
  (restart-case (error "boom") (store-value (v) v)))

;;; case: muffle-warning-suppresses-a-warning
(let ((log '()))
  (handler-bind ((warning (lambda (c) (push 'seen log) (muffle-warning c))))
    (warn "careful")
    (push 'after log))
  log)

;;; case: warn-returns-nil
(handler-bind ((warning #'muffle-warning)) (warn "careful"))

;;; case: warn-of-a-non-warning-is-a-type-error
(warn 'simple-error :format-control "x" :format-arguments nil)

;;; case: cerror-continue-returns-nil
(handler-bind ((error (lambda (c) (continue c))))
  (list (cerror "Go on." "problem ~a" 1) 'continued))

;;; case: cerror-unhandled-is-an-error
(cerror "Go on." "problem")

;;; case: check-type-store-value-restart-stores-and-rechecks
(let ((x 'bad) (tries 0))
  (handler-bind ((type-error (lambda (c) (incf tries) (store-value (if (< tries 2) 'still-bad 5) c))))
    (check-type x integer))
  (list x tries))

;;; case: assert-continue-restart-tests-again
(let ((n 0))
  (handler-bind ((error (lambda (c) (incf n) (continue c))))
    (assert (> n 2)))
  n)

;;; case: invoke-restart-interactively-uses-the-interactive-function
(handler-bind ((error (lambda (c) (declare (ignore c)) (invoke-restart-interactively 'supply))))
  (restart-case (error "boom")
    (supply (a b) :interactive (lambda () (list 1 2)) (list a b))))

;;; case: restart-is-a-class
(restart-case (list (typep (find-restart 'here) 'restart) (class-name (find-class 'restart)))
  (here () nil))

;;; case: break-on-signals-defaults-to-nil
*break-on-signals*
