;;;; Non-local exits: return-from, go and throw through unwind-protect and closures.

;;; case: return-from-through-unwind-protect-runs-cleanup
(let ((log '()))
  (block b
    (unwind-protect (return-from b 'exited)
      (push 'cleanup log)))
  log)

;;; case: return-from-through-unwind-protect-value
(block b
  (unwind-protect (return-from b 'exited)
    'cleanup-value-ignored))

;;; case: go-through-unwind-protect-runs-cleanup
(let ((log '()))
  (tagbody
     (unwind-protect (go out)
       (push 'cleanup log))
   out
     (push 'after log))
  log)

;;; case: throw-through-unwind-protect-runs-cleanup
(let ((log '()))
  (list (catch 'tag
          (unwind-protect (throw 'tag 'thrown)
            (push 'cleanup log)))
        log))

;;; case: throw-through-several-cleanups-in-order
(let ((log '()))
  (catch 'tag
    (unwind-protect
         (unwind-protect
              (unwind-protect (throw 'tag nil)
                (push 'inner log))
           (push 'middle log))
      (push 'outer log)))
  (reverse log))

;;; case: return-from-through-several-cleanups-in-order
(let ((log '()))
  (block b
    (unwind-protect
         (unwind-protect (return-from b nil)
           (push 1 log))
      (push 2 log)))
  (reverse log))

;;; case: cleanup-runs-when-body-returns-normally-nested
(let ((log '()))
  (unwind-protect
       (unwind-protect (push 'body log)
         (push 'inner log))
    (push 'outer log))
  (reverse log))

;;; case: cleanup-return-from-replaces-throw
(block outer
  (catch 'tag
    (unwind-protect (throw 'tag 'from-body)
      (return-from outer 'from-cleanup)))
  'after-catch)

;;; case: cleanup-throw-replaces-return
(catch 'other
  (block b
    (unwind-protect (return-from b 'from-body)
      (throw 'other 'from-cleanup))))

;;; case: cleanup-go-replaces-return-from
(let ((log '()))
  (tagbody
     (block b
       (unwind-protect (return-from b 'body)
         (go escape)))
     (push 'not-reached log)
   escape
     (push 'escaped log))
  log)

;;; case: unwind-protect-cleanup-forms-all-run
(let ((log '()))
  (catch 'tag
    (unwind-protect (throw 'tag nil)
      (push 1 log)
      (push 2 log)
      (push 3 log)))
  log)

;;; case: unwind-protect-value-after-cleanup-mutation
(let ((x 1))
  (list (unwind-protect x (setq x 2)) x))

;;; case: throw-from-deep-call
(defun level3 () (throw 'top 'from-level3))
(defun level2 () (list 'level2 (level3)))
(defun level1 () (list 'level1 (level2)))
(catch 'top (level1))

;;; case: throw-from-deep-call-runs-cleanups-in-order
(defvar *log* '())
(defun inner () (unwind-protect (throw 'top 'x) (push 'inner *log*)))
(defun outer () (unwind-protect (inner) (push 'outer *log*)))
(catch 'top (outer))
(reverse *log*)

;;; case: throw-value-multiple-values
(multiple-value-list (catch 'tag (throw 'tag (values 1 2 3))))

;;; case: return-from-multiple-values
(multiple-value-list (block b (return-from b (values 'a 'b))))

;;; case: throw-to-outer-catch-skips-inner
(catch 'outer
  (catch 'inner
    (throw 'outer 'to-outer))
  'not-reached)

;;; case: catch-dynamic-extent-not-lexical
(defun throw-it () (throw 'dyn 'thrown))
(catch 'dyn (throw-it) 'not-reached)

;;; case: nested-blocks-same-name-inner-wins
(block b
  (list 'outer (block b (return-from b 'inner))))

;;; case: nested-blocks-same-name-lexical-outer
(block b
  (let ((f (lambda () (return-from b 'outer-exit))))
    (block b
      (funcall f)
      'inner-not-reached)))

;;; case: return-from-inside-closure-called-deeper
(defun search-list (items target)
  (block search
    (mapc (lambda (x) (when (eql x target) (return-from search x))) items)
    nil))
(list (search-list '(1 2 3) 2) (search-list '(1 2 3) 9))

;;; case: return-from-closure-through-two-functions
(defun call-it (f) (list 'called (funcall f)))
(defun via (f) (list 'via (call-it f)))
(block b
  (via (lambda () (return-from b 'escaped))))

;;; case: return-from-closure-passed-to-mapcar
(block b
  (mapcar (lambda (x) (if (> x 2) (return-from b (list 'stopped-at x)) x))
          '(1 2 3 4)))

;;; case: go-from-closure-called-deeper
(defun call-it (f) (funcall f))
(let ((log '()))
  (tagbody
     (call-it (lambda () (go escape)))
     (push 'not-reached log)
   escape
     (push 'escaped log))
  log)

;;; case: return-from-defun-block
(defun first-even (list)
  (dolist (x list)
    (when (evenp x) (return-from first-even x)))
  'none)
(list (first-even '(1 3 4 5)) (first-even '(1 3)))

;;; case: return-from-flet-block
(flet ((f (x) (when (> x 0) (return-from f 'positive)) 'other))
  (list (f 1) (f -1)))

;;; case: return-from-labels-block
(labels ((g (x) (if (zerop x) (return-from g 'zero) (g (- x 1)))))
  (g 5))

;;; case: return-from-exited-block-is-control-error
(funcall (block b (lambda () (return-from b 3))))

;;; case: go-to-exited-tagbody-is-control-error
(let ((f nil))
  (tagbody (setq f (lambda () (go a))) a)
  (funcall f))

;;; case: throw-without-catch-is-control-error
(throw 'nobody-catches 1)

;;; case: throw-without-catch-cleanup-runs-when-handled
(defvar *ran* nil)
(ignore-errors
 (unwind-protect (throw 'nobody-catches 1)
   (setq *ran* t)))
*ran*

;;; case: error-through-unwind-protect-runs-cleanup
(let ((log '()))
  (list (ignore-errors
         (unwind-protect (error "boom")
           (push 'cleanup log)))
        log))

;;; case: loop-return-through-unwind-protect
(let ((log '()))
  (list (dolist (x '(1 2 3))
          (unwind-protect (when (= x 2) (return x))
            (push x log)))
        log))

;;; case: recursive-catch-same-tag
(defun down (n)
  (catch 'step
    (if (zerop n)
        (throw 'step 0)
        (+ 1 (down (- n 1))))))
(down 3)

;;; case: unwind-protect-in-loop-with-go
(let ((count 0) (i 0))
  (tagbody
   top
     (unwind-protect
          (when (< i 3) (setq i (+ i 1)) (go top))
       (setq count (+ count 1))))
  (list i count))

;;; case: block-exit-from-nested-let-restores-nothing-lexical
(let ((x 1))
  (block b
    (let ((x 2))
      (return-from b x))))
