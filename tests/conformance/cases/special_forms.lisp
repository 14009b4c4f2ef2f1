;;;; Special forms: one behaviour per case.

;;; case: quote-symbol
(quote foo)

;;; case: quote-list
'(a (b c) "d" 4)

;;; case: quote-nested-quote
''a

;;; case: quote-keyword-self-evaluates
:key

;;; case: if-true-branch
(if t 1 2)

;;; case: if-false-branch
(if nil 1 2)

;;; case: if-missing-else-is-nil
(if nil 1)

;;; case: if-empty-list-is-false
(if '() 'yes 'no)

;;; case: if-zero-is-true
(if 0 'yes 'no)

;;; case: progn-returns-last
(progn 1 2 3)

;;; case: progn-empty-is-nil
(progn)

;;; case: let-binds-in-parallel
(let ((x 1))
  (let ((x 2) (y x))
    (list x y)))

;;; case: let-uninitialised-is-nil
(let (x (y)) (list x y))

;;; case: let-shadows-outer
(let ((x 1))
  (list (let ((x 2)) x) x))

;;; case: let-empty-body-is-nil
(let ((x 1)) (declare (ignorable x)))

;;; case: let-star-sequential
(let* ((x 1) (y (+ x 1)) (z (* y 10)))
  (list x y z))

;;; case: setq-returns-last-value
(let (a b) (setq a 1 b (+ a 1)))

;;; case: setq-sequential-assignment
(let ((a 1) (b 2))
  (setq a b b a)
  (list a b))

;;; case: setq-no-pairs-is-nil
(setq)

;;; case: function-of-lambda
(funcall (function (lambda (x) (* x x))) 7)

;;; case: function-sharp-quote-builtin
(funcall #'+ 1 2 3)

;;; case: function-of-flet-name
(flet ((double (x) (* 2 x)))
  (mapcar #'double '(1 2 3)))

;;; case: lambda-form-in-operator-position
((lambda (x y) (- x y)) 10 3)

;;; case: lambda-macro-value
(funcall (lambda () 'called))

;;; case: flet-local-function
(flet ((add1 (x) (+ x 1)))
  (add1 41))

;;; case: flet-body-sees-outer-function
(defun helper (x) (* x 100))
(flet ((helper (x) (helper (+ x 1))))
  (helper 1))

;;; case: flet-functions-do-not-see-each-other
(defun twice (x) (* 2 x))
(flet ((twice (x) (* 3 x))
       (use (x) (twice x)))
  (use 5))

;;; case: labels-recursion
(labels ((fact (n) (if (<= n 1) 1 (* n (fact (- n 1))))))
  (fact 10))

;;; case: labels-mutual-recursion
(labels ((ev (n) (if (= n 0) t (od (- n 1))))
         (od (n) (if (= n 0) nil (ev (- n 1)))))
  (list (ev 10) (od 7) (ev 3)))

;;; case: labels-function-object-is-callable
(labels ((sq (x) (* x x)))
  (mapcar #'sq '(1 2 3)))

;;; case: macrolet-local-macro
(macrolet ((twice (form) `(progn ,form ,form)))
  (let ((n 0))
    (twice (setq n (+ n 5)))
    n))

;;; case: macrolet-shadows-function
(defun pick () 'function)
(macrolet ((pick () ''macro))
  (pick))

;;; case: symbol-macrolet-expands-reference
(let ((pair (list 1 2)))
  (symbol-macrolet ((second-of-pair (cadr pair)))
    (* 10 second-of-pair)))

;;; case: symbol-macrolet-setq-becomes-setf
(let ((pair (list 1 2)))
  (symbol-macrolet ((head (car pair)))
    (setq head 10)
    pair))

;;; case: symbol-macrolet-shadowed-by-let
(symbol-macrolet ((x 'expanded))
  (list x (let ((x 'bound)) x)))

;;; case: block-returns-last-form
(block b 1 2 3)

;;; case: block-return-from-value
(block b 1 (return-from b 2) 3)

;;; case: block-return-from-no-value-is-nil
(block b (return-from b) 3)

;;; case: block-nil-and-return
(block nil (return 7) 8)

;;; case: return-from-inner-named-block
(block outer
  (+ 1 (block inner (return-from inner 10) 20)))

;;; case: return-from-outer-block-skips-inner
(block outer
  (+ 1 (block inner (return-from outer 10) 20)))

;;; case: tagbody-returns-nil
(tagbody a b c)

;;; case: tagbody-go-loop
(let ((n 0) (acc '()))
  (tagbody
   top
     (when (< n 4)
       (push n acc)
       (setq n (+ n 1))
       (go top)))
  acc)

;;; case: tagbody-go-forward-skips
(let ((log '()))
  (tagbody
     (push 'a log)
     (go skip)
     (push 'b log)
   skip
     (push 'c log))
  log)

;;; case: tagbody-integer-tags
(let ((log '()))
  (tagbody
     (go 2)
   1 (push 1 log) (go 3)
   2 (push 2 log) (go 1)
   3 (push 3 log))
  log)

;;; case: catch-no-throw-returns-body
(catch 'tag 1 2)

;;; case: catch-throw-value
(catch 'tag (throw 'tag 5) 6)

;;; case: catch-throw-from-called-function
(defun thrower (x) (throw 'done (* x 2)))
(catch 'done (+ 1 (thrower 21)))

;;; case: catch-innermost-matching-tag-wins
(catch 'a
  (list 'outer (catch 'a (throw 'a 'inner))))

;;; case: catch-tag-is-evaluated
(let ((tag (list 'fresh)))
  (catch tag (throw tag 'caught)))

;;; case: unwind-protect-normal-returns-protected
(let ((log '()))
  (list (unwind-protect 'value (push 'cleanup log)) log))

;;; case: unwind-protect-cleanup-runs-after
(let ((log '()))
  (unwind-protect (push 'body log) (push 'cleanup log))
  log)

;;; case: multiple-value-call-collects-all-values
(multiple-value-call #'list (values 1 2) (values) (values 3))

;;; case: multiple-value-call-with-floor
(multiple-value-call #'+ (floor 7 2))

;;; case: multiple-value-prog1-keeps-first-values
(let ((n 0))
  (multiple-value-list
   (multiple-value-prog1 (values 1 2) (setq n 5) n)))

;;; case: multiple-value-prog1-side-effect
(let ((n 0))
  (multiple-value-prog1 n (setq n 5)))

;;; case: the-passes-value
(the fixnum (+ 1 2))

;;; case: the-values-type
(the (values integer integer) (floor 7 2))

;;; case: the-wrong-type-signals
(the fixnum "not a number")

;;; case: locally-returns-body
(locally (declare (optimize speed)) 1 2)

;;; case: locally-special-declaration
(let ((ls 'dynamic))
  (declare (special ls))
  (let ((ls 'lexical))
    (declare (ignorable ls))
    (locally (declare (special ls)) ls)))

;;; case: eval-when-execute
(eval-when (:execute) 'ran)

;;; case: eval-when-all-situations
(eval-when (:compile-toplevel :load-toplevel :execute) 'ran)

;;; case: eval-when-compile-only-is-nil
(eval-when (:compile-toplevel) 'ran)

;;; case: eval-when-load-only-is-nil
(eval-when (:load-toplevel) 'ran)

;;; case: eval-when-inside-function
(defun ew () (list (eval-when (:execute) 1) (eval-when (:load-toplevel) 2)))
(ew)

;;; case: progv-binds-symbols
(progv '(pa pb) '(1 2)
  (list (symbol-value 'pa) (symbol-value 'pb)))

;;; case: progv-fewer-values-leaves-unbound
(progv '(pc pd) '(1)
  (list (boundp 'pc) (boundp 'pd)))

;;; case: progv-seen-by-called-function
(defvar *pv* 0)
(defun read-pv () *pv*)
(progv '(*pv*) '(5) (read-pv))

;;; case: progv-restored-after
(defvar *pv2* 0)
(progv '(*pv2*) '(5) *pv2*)
*pv2*

;;; case: progv-computed-symbol-list
(let ((syms (list 'pe 'pf)))
  (progv syms '(10 20)
    (+ (symbol-value 'pe) (symbol-value 'pf))))
