;;;; defmacro, macrolet and backquote: expansion, lambda lists, hygiene with gensym.

;;; case: defmacro-returns-name
(defmacro my-macro () 1)

;;; case: defmacro-simple-expansion
(defmacro square (x) `(* ,x ,x))
(square 7)

;;; case: defmacro-unquote-splicing
(defmacro my-list (&rest items) `(list 'start ,@items 'end))
(my-list 1 2 3)

;;; case: defmacro-body-parameter
(defmacro my-when (test &body body) `(if ,test (progn ,@body) nil))
(list (my-when t 1 2 3) (my-when nil 1))

;;; case: defmacro-arguments-not-evaluated
(defmacro quote-it (x) `',x)
(quote-it (this is not evaluated))

;;; case: defmacro-evaluates-twice-without-gensym
(defmacro double-eval (x) `(+ ,x ,x))
(let ((n 0))
  (double-eval (setq n (+ n 1)))
  n)

;;; case: defmacro-gensym-evaluates-once
(defmacro double-once (x)
  (let ((v (gensym)))
    `(let ((,v ,x)) (+ ,v ,v))))
(let ((n 0))
  (list (double-once (setq n (+ n 1))) n))

;;; case: defmacro-gensym-avoids-capture
(defmacro my-swap (a b)
  (let ((tmp (gensym "TMP")))
    `(let ((,tmp ,a)) (setq ,a ,b ,b ,tmp))))
(let ((tmp 1) (other 2))
  (my-swap tmp other)
  (list tmp other))

;;; case: defmacro-destructuring-parameter
(defmacro with-pair ((a b) pair &body body)
  `(destructuring-bind (,a ,b) ,pair ,@body))
(with-pair (x y) (list 1 2) (+ x y))

;;; case: defmacro-destructuring-optional-in-sublist
(defmacro range-list ((var from &optional (to 3)))
  `(loop for ,var from ,from below ,to collect ,var))
(list (range-list (i 0)) (range-list (i 1 5)))

;;; case: defmacro-key-parameters
(defmacro make-thing (&key (kind ''widget) (count 1))
  `(list ,kind ,count))
(list (make-thing) (make-thing :count 5))

;;; case: defmacro-whole
(defmacro whole-form (&whole w a b)
  (declare (ignore a b))
  `',w)
(whole-form 1 2)

;;; case: defmacro-environment-accepted
(defmacro env-macro (x &environment env)
  (declare (ignore env))
  `(list ,x ,x))
(env-macro 3)

;;; case: defmacro-environment-macroexpand
(defmacro inner-m () 42)
(defmacro outer-m (&environment env)
  (macroexpand '(inner-m) env))
(outer-m)

;;; case: defmacro-expands-into-macro
(defmacro m1 (x) `(m2 ,x ,x))
(defmacro m2 (a b) `(list ,a ,b))
(m1 5)

;;; case: defmacro-recursive-expansion
(defmacro my-and (&rest forms)
  (cond ((null forms) t)
        ((null (cdr forms)) (car forms))
        (t `(if ,(car forms) (my-and ,@(cdr forms)) nil))))
(list (my-and) (my-and 1 2 3) (my-and 1 nil 3))

;;; case: defmacro-used-in-function-defined-after
(defmacro plus-one (x) `(+ 1 ,x))
(defun use-plus-one (y) (plus-one y))
(use-plus-one 41)

;;; case: defmacro-dotted-rest
(defmacro dotted (a . rest) `(list ,a ',rest))
(dotted 1 2 3)

;;; case: defmacro-wrong-argument-count-in-function
(defmacro needs-two (a b) `(list ,a ,b))
(defun bad-use () (needs-two 1))
(bad-use)

;;; case: macroexpand-1-result
(defmacro sq (x) `(* ,x ,x))
(macroexpand-1 '(sq 3))

;;; case: macroexpand-full
(defmacro m-a (x) `(m-b ,x))
(defmacro m-b (x) `(list ,x))
(macroexpand '(m-a 1))

;;; case: macroexpand-non-macro-unchanged
(macroexpand '(+ 1 2))

;;; case: macrolet-with-body-and-splice
(macrolet ((my-progn (&body forms) `(list ,@forms)))
  (my-progn 1 2 3))

;;; case: macrolet-nested-shadowing
(macrolet ((m () ''outer))
  (list (m) (macrolet ((m () ''inner)) (m))))

;;; case: macrolet-expansion-uses-outer-macro
(defmacro base (x) `(* 10 ,x))
(macrolet ((wrap (x) `(+ 1 (base ,x))))
  (wrap 4))

;;; case: macrolet-destructuring
(macrolet ((with-both ((a b) &body body) `(let ((,a 1) (,b 2)) ,@body)))
  (with-both (x y) (list x y)))

;;; case: backquote-plain-list
`(a b c)

;;; case: backquote-unquote
(let ((x 5)) `(a ,x c))

;;; case: backquote-splice-middle
(let ((xs '(1 2))) `(a ,@xs b))

;;; case: backquote-splice-end-dotted
(let ((xs '(1 2))) `(a . ,xs))

;;; case: backquote-nested-lists
(let ((x 1) (y '(2 3))) `((,x) (,@y) ((nested ,x))))

;;; case: backquote-vector
(let ((x 2)) `#(1 ,x 3))

;;; case: backquote-nested-backquote
(defmacro def-caller (name fn)
  `(defmacro ,name (&rest args) `(,',fn ,@args)))
(def-caller call-list list)
(call-list 1 2 3)

;;; case: backquote-nested-macro-defining-macro
(defmacro def-adder (name n)
  `(defmacro ,name (x) `(+ ,x ,',n)))
(def-adder add5 5)
(add5 10)

;;; case: backquote-splice-empty
(let ((xs '())) `(a ,@xs b))

;;; case: backquote-unquote-expression
`(sum ,(+ 1 2) product ,(* 2 3))

;;; case: gensym-is-uninterned
(symbol-package (gensym))

;;; case: gensym-distinct
(eq (gensym) (gensym))

;;; case: defmacro-docstring
(defmacro documented (x) "Doubles." `(* 2 ,x))
(documented 21)

;;; case: defmacro-redefinition-takes-effect
(defmacro version () 1)
(defmacro version () 2)
(version)

;;; case: defmacro-expansion-calls-function
(eval-when (:compile-toplevel :load-toplevel :execute)
  (defun build-sum (xs) (cons '+ xs)))
(defmacro sum-of (&rest xs) (build-sum xs))
(sum-of 1 2 3 4)

;;; case: nested-backquote-comma-of-a-splice-puts-a-comma-around-each-item
(defvar *nb-a* 1)
(defvar *nb-b* 2)
(let ((x '(*nb-a* *nb-b*)))
  (eval ``(list ,,@x)))

;;; case: once-only-style-macro-with-nested-backquotes
(defmacro nb-once-only ((&rest names) &body body)
  (let ((gensyms (mapcar (lambda (n) (declare (ignore n)) (gensym)) names)))
    `(let ,(mapcar (lambda (g) `(,g (gensym))) gensyms)
       `(let (,,@(mapcar (lambda (g n) ``(,,g ,,n)) gensyms names))
          ,(let ,(mapcar (lambda (n g) (list n g)) names gensyms)
             ,@body)))))
(defmacro nb-square (x) (nb-once-only (x) `(* ,x ,x)))
(let ((n 2)) (list (nb-square (incf n)) n))
