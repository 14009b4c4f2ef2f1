;;;; Ordinary lambda lists: &optional, &key, &rest, &aux, and argument-count errors.

;;; case: required-parameters
(defun sub3 (a b c) (- a b c))
(sub3 10 3 2)

;;; case: optional-default-nil
(defun opt (a &optional b) (list a b))
(opt 1)

;;; case: optional-supplied
(defun opt (a &optional b) (list a b))
(opt 1 2)

;;; case: optional-default-value
(defun opt (a &optional (b 10)) (+ a b))
(list (opt 1) (opt 1 2))

;;; case: optional-default-refers-to-earlier
(defun opt (a &optional (b (* a 2))) (list a b))
(opt 5)

;;; case: optional-supplied-p
(defun opt (&optional (x 0 x-p)) (list x x-p))
(list (opt) (opt 0) (opt 3))

;;; case: optional-several
(defun opt (&optional (a 1) (b (+ a 1)) (c (+ b 1))) (list a b c))
(list (opt) (opt 10) (opt 10 20))

;;; case: key-default-nil
(defun kw (&key a b) (list a b))
(kw :b 2)

;;; case: key-any-order
(defun kw (&key a b) (list a b))
(kw :b 2 :a 1)

;;; case: key-default-value
(defun kw (&key (size 3) (name 'anon)) (list size name))
(list (kw) (kw :name 'bob))

;;; case: key-supplied-p
(defun kw (&key (x 0 x-p)) (list x x-p))
(list (kw) (kw :x 0))

;;; case: key-explicit-keyword-name
(defun kw (&key ((:width w) 10)) (* w 2))
(list (kw) (kw :width 4))

;;; case: key-non-keyword-symbol-name
(defun kw (&key ((secret s) 'none)) s)
(kw 'secret 'found)

;;; case: key-duplicate-leftmost-wins
(defun kw (&key a) a)
(kw :a 1 :a 2)

;;; case: key-unknown-is-program-error
(defun kw (&key a) a)
(kw :b 1)

;;; case: key-odd-count-is-program-error
(defun kw (&key a) a)
(kw :a)

;;; case: key-allow-other-keys-in-lambda-list
(defun kw (&key a &allow-other-keys) a)
(kw :b 2 :a 1 :c 3)

;;; case: key-allow-other-keys-at-call
(defun kw (&key a) a)
(kw :b 2 :allow-other-keys t :a 1)

;;; case: key-allow-other-keys-nil-at-call-still-errors
(defun kw (&key a) a)
(kw :b 2 :allow-other-keys nil)

;;; case: key-default-refers-to-earlier
(defun kw (&key (lo 0) (hi (+ lo 10))) (list lo hi))
(list (kw) (kw :lo 5) (kw :hi 1))

;;; case: rest-collects
(defun rs (a &rest more) (list a more))
(list (rs 1) (rs 1 2 3))

;;; case: rest-with-keys
(defun rk (&rest all &key a b) (list all a b))
(rk :b 2 :a 1)

;;; case: optional-then-rest
(defun orr (a &optional (b 'b-default) &rest r) (list a b r))
(list (orr 1) (orr 1 2) (orr 1 2 3 4))

;;; case: optional-then-key
(defun ok (a &optional b &key c) (list a b c))
(ok 1 2 :c 3)

;;; case: aux-variables
(defun ax (a &aux (b (* a 2)) c) (list a b c))
(ax 4)

;;; case: aux-sequential
(defun ax (&aux (a 1) (b (+ a 1))) (list a b))
(ax)

;;; case: lambda-with-key
(funcall (lambda (&key (x 1) (y 2)) (+ x y)) :y 10)

;;; case: lambda-with-optional-and-rest
(apply (lambda (a &optional b &rest c) (list a b c)) '(1 2 3 4))

;;; case: flet-lambda-list-key
(flet ((f (&key (n 5)) (* n n)))
  (list (f) (f :n 2)))

;;; case: labels-lambda-list-optional
(labels ((count-down (n &optional (acc '()))
           (if (zerop n) acc (count-down (- n 1) (cons n acc)))))
  (count-down 4))

;;; case: too-few-arguments-is-program-error
(defun two (a b) (list a b))
(two 1)

;;; case: too-many-arguments-is-program-error
(defun two (a b) (list a b))
(two 1 2 3)

;;; case: too-many-optional-arguments-is-program-error
(defun opt (&optional a) a)
(opt 1 2)

;;; case: lambda-too-many-arguments-is-program-error
(funcall (lambda (x) x) 1 2)

;;; case: flet-wrong-argument-count-is-program-error
(flet ((f (x) x))
  (f))

;;; case: apply-spreads-last-list
(defun sum3 (a b c) (+ a b c))
(apply #'sum3 1 '(2 3))

;;; case: apply-wrong-count-is-program-error
(defun sum3 (a b c) (+ a b c))
(apply #'sum3 '(1 2))

;;; case: key-supplied-p-with-explicit-name
(defun kw (&key ((:in x) 0 in-p)) (list x in-p))
(list (kw) (kw :in 7))

;;; case: optional-supplied-p-with-nil
(defun opt (&optional (x 'default x-p)) (list x x-p))
(opt nil)

;;; case: defun-returns-name
(defun some-function (x) x)

;;; case: defun-docstring-not-returned
(defun doc-fn () "A documentation string." 'body)
(doc-fn)

;;; case: defun-only-docstring-returns-it
(defun doc-only () "just a string")
(doc-only)

;;; case: defun-declare-ignore
(defun ig (x y) (declare (ignore y)) x)
(ig 1 2)
