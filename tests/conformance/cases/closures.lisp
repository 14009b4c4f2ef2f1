;;;; Closures: captured variables, mutation through closures, sharing.

;;; case: closure-captures-parameter
(defun adder (n) (lambda (x) (+ x n)))
(funcall (adder 10) 5)

;;; case: closure-counter-increments
(defun make-counter ()
  (let ((n 0)) (lambda () (setq n (+ n 1)))))
(let ((c (make-counter)))
  (funcall c)
  (funcall c)
  (funcall c))

;;; case: closure-counters-are-independent
(defun make-counter ()
  (let ((n 0)) (lambda () (setq n (+ n 1)))))
(let ((a (make-counter)) (b (make-counter)))
  (funcall a)
  (funcall a)
  (list (funcall a) (funcall b)))

;;; case: closures-share-one-variable
(defun make-pair ()
  (let ((n 0))
    (cons (lambda () (setq n (+ n 1)))
          (lambda () n))))
(let ((p (make-pair)))
  (funcall (car p))
  (funcall (car p))
  (funcall (cdr p)))

;;; case: closure-sees-later-assignment
(let* ((x 1)
       (f (lambda () x)))
  (setq x 2)
  (funcall f))

;;; case: closure-assignment-seen-outside
(let ((x 1))
  (funcall (lambda () (setq x 99)))
  x)

;;; case: closure-incf-captured
(let ((total 0))
  (mapc (lambda (x) (incf total x)) '(1 2 3 4))
  total)

;;; case: closures-in-dolist-with-fresh-let
(let ((fns '()))
  (dolist (x '(1 2 3))
    (let ((y x))
      (push (lambda () y) fns)))
  (mapcar #'funcall fns))

;;; case: closures-in-dotimes-fresh-let
(let ((fns '()))
  (dotimes (i 3)
    (let ((j i))
      (push (lambda () (* j 10)) fns)))
  (mapcar #'funcall (reverse fns)))

;;; case: closures-from-mapcar-each-own-binding
(let ((fns (mapcar (lambda (x) (lambda () (* x x))) '(1 2 3))))
  (mapcar #'funcall fns))

;;; case: closures-over-loop-collect-with-let
(let ((fns (loop for i from 1 to 3 collect (let ((k i)) (lambda () k)))))
  (mapcar #'funcall fns))

;;; case: closure-over-closure
(defun compose (f g) (lambda (x) (funcall f (funcall g x))))
(funcall (compose (lambda (x) (* x 2)) (lambda (x) (+ x 1))) 5)

;;; case: closure-returned-from-labels
(defun make-fib ()
  (labels ((fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2))))))
    #'fib))
(funcall (make-fib) 15)

;;; case: closure-accumulator-generator
(defun make-acc (start)
  (lambda (delta) (setq start (+ start delta))))
(let ((acc (make-acc 100)))
  (funcall acc 10)
  (funcall acc -5))

;;; case: closure-over-flet-function
(defun make-scaler (k)
  (flet ((scale (x) (* k x)))
    #'scale))
(mapcar (make-scaler 3) '(1 2 3))

;;; case: closure-bank-account
(defun make-account (balance)
  (list (lambda (amount) (setq balance (+ balance amount)))
        (lambda (amount) (setq balance (- balance amount)))
        (lambda () balance)))
(let ((acct (make-account 100)))
  (funcall (first acct) 50)
  (funcall (second acct) 30)
  (funcall (third acct)))

;;; case: closure-captures-let-star-variables
(let* ((a 1) (b (+ a 1)) (f (lambda () (list a b))))
  (setq a 10)
  (funcall f))

;;; case: closure-with-optional-argument
(let ((f (lambda (x &optional (y 10)) (+ x y))))
  (list (funcall f 1) (funcall f 1 2)))

;;; case: closure-apply-with-list
(let ((f (lambda (&rest xs) (length xs))))
  (apply f 1 2 '(3 4 5)))

;;; case: closure-passed-down-and-called
(defun call-twice (f) (funcall f) (funcall f))
(let ((n 0))
  (call-twice (lambda () (setq n (+ n 10))))
  n)

;;; case: closure-setq-parameter-inside
(defun make-toggle ()
  (let ((on nil)) (lambda () (setq on (not on)))))
(let ((tg (make-toggle)))
  (list (funcall tg) (funcall tg) (funcall tg)))

;;; case: closure-memo-alist
(let ((cache '()) (calls 0))
  (flet ((square (x)
           (let ((hit (assoc x cache)))
             (if hit
                 (cdr hit)
                 (progn (incf calls)
                        (push (cons x (* x x)) cache)
                        (* x x))))))
    (list (square 3) (square 3) (square 4) calls)))

;;; case: closure-push-onto-captured-list
(let ((items '()))
  (let ((add (lambda (x) (push x items))))
    (funcall add 1)
    (funcall add 2))
  items)

;;; case: closures-two-generations-share
(defun make-cell ()
  (let ((v 0))
    (lambda (msg &optional arg)
      (case msg
        (:get v)
        (:set (setq v arg))))))
(let ((cell (make-cell)))
  (funcall cell :set 5)
  (funcall cell :get))

;;; case: closure-reduce-with-captured
(let ((offset 100))
  (reduce (lambda (acc x) (+ acc x offset)) '(1 2 3) :initial-value 0))

;;; case: closure-do-loop-variable-captured-after
(let ((f nil))
  (do ((i 0 (+ i 1)))
      ((= i 3))
    (when (= i 1)
      (let ((saved i)) (setq f (lambda () saved)))))
  (funcall f))
