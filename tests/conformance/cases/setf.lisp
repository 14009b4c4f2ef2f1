;;;; setf and place-modifying macros on unshared places.

;;; case: setf-variable
(let ((x 1)) (setf x 2) x)

;;; case: setf-returns-last-value
(let (a b) (setf a 1 b 2))

;;; case: setf-several-pairs-sequential
(let ((a 1) (b 2)) (setf a b b 10) (list a b))

;;; case: setf-car-of-fresh-list
(let ((xs (list 1 2 3))) (setf (car xs) 'one) xs)

;;; case: setf-cdr-of-fresh-list
(let ((xs (list 1 2 3))) (setf (cdr xs) '(two)) xs)

;;; case: setf-nth
(let ((xs (list 'a 'b 'c))) (setf (nth 1 xs) 'bee) xs)

;;; case: setf-first-and-rest
(let ((xs (list 1 2 3))) (setf (first xs) 10) (setf (rest xs) '(20)) xs)

;;; case: setf-second
(let ((xs (list 1 2 3))) (setf (second xs) 'b) xs)

;;; case: setf-cadr
(let ((xs (list 1 2 3))) (setf (cadr xs) 'x) xs)

;;; case: setf-getf-existing
(let ((pl (list :a 1 :b 2))) (setf (getf pl :b) 20) pl)

;;; case: setf-getf-new-key
(let ((pl (list :a 1))) (setf (getf pl :c) 3) (getf pl :c))

;;; case: setf-getf-on-empty
(let ((pl '())) (setf (getf pl :k) 'v) pl)

;;; case: setf-gethash
(let ((h (make-hash-table)))
  (setf (gethash 'a h) 1)
  (gethash 'a h))

;;; case: setf-gethash-returns-value
(let ((h (make-hash-table))) (setf (gethash 'a h) 'stored))

;;; case: setf-value-returned
(let ((xs (list 1 2))) (setf (car xs) 'new))

;;; case: push-onto-variable
(let ((xs '(2 3))) (push 1 xs) xs)

;;; case: push-returns-new-list
(let ((xs '())) (push 'a xs))

;;; case: push-onto-place
(let ((pl (list :items '()))) (push 'x (getf pl :items)) (push 'y (getf pl :items)) pl)

;;; case: pop-returns-head
(let ((xs '(1 2 3))) (list (pop xs) xs))

;;; case: pop-empty-is-nil
(let ((xs '())) (list (pop xs) xs))

;;; case: pushnew-adds-new
(let ((xs '(1 2))) (pushnew 3 xs) xs)

;;; case: pushnew-skips-existing
(let ((xs '(1 2))) (pushnew 2 xs) xs)

;;; case: pushnew-with-test
(let ((xs (list "a"))) (pushnew "a" xs :test #'string=) xs)

;;; case: pushnew-key
(let ((xs '((a . 1)))) (pushnew '(a . 2) xs :key #'car) xs)

;;; case: incf-default-delta
(let ((n 1)) (incf n) n)

;;; case: incf-delta-and-return
(let ((n 1)) (list (incf n 10) n))

;;; case: decf-default-and-delta
(let ((n 10)) (decf n) (decf n 3) n)

;;; case: incf-place-car
(let ((xs (list 1 2))) (incf (car xs) 100) xs)

;;; case: incf-gethash-with-default
(let ((h (make-hash-table)))
  (dolist (w '(a b a c a)) (incf (gethash w h 0)))
  (list (gethash 'a h) (gethash 'b h) (gethash 'z h 0)))

;;; case: incf-getf
(let ((pl (list :n 1))) (incf (getf pl :n) 5) pl)

;;; case: rotatef-two
(let ((a 1) (b 2)) (rotatef a b) (list a b))

;;; case: rotatef-three
(let ((a 1) (b 2) (c 3)) (rotatef a b c) (list a b c))

;;; case: rotatef-returns-nil
(let ((a 1) (b 2)) (rotatef a b))

;;; case: shiftf-returns-old
(let ((a 1) (b 2)) (list (shiftf a b 'new) a b))

;;; case: rotatef-list-elements
(let ((xs (list 1 2 3))) (rotatef (first xs) (third xs)) xs)

;;; case: setf-symbol-macro-place
(let ((pair (list 1 2)))
  (symbol-macrolet ((tail-head (cadr pair)))
    (setf tail-head 'b)
    pair))

;;; case: incf-evaluates-subform-once
(let ((xs (list 0 0 0)) (i 0))
  (incf (nth (incf i) xs) 5)
  (list i xs))

;;; case: setf-nested-getf-in-variable
(let ((config (list :size 1 :name "x")))
  (setf (getf config :size) (+ (getf config :size) 1))
  (getf config :size))

;;; case: push-then-pop-stack
(let ((stack '()))
  (push 1 stack) (push 2 stack) (push 3 stack)
  (list (pop stack) (pop stack) stack))

;;; case: setf-special-variable
(defvar *place* 1)
(setf *place* 2)
*place*
