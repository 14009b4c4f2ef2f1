;;;; Numbers: constants, CONSTANTP, places of bytes, the host's time and randomness.

;;; case: fixnum-and-limit-constants
(list most-positive-fixnum most-negative-fixnum array-dimension-limit array-rank-limit
      array-total-size-limit call-arguments-limit lambda-parameters-limit
      multiple-values-limit char-code-limit internal-time-units-per-second)

;;; case: pi-is-a-double-float
(list pi (type-of pi))

;;; case: single-float-constants
(list single-float-epsilon single-float-negative-epsilon short-float-epsilon
      short-float-negative-epsilon most-positive-single-float most-negative-single-float
      least-positive-single-float least-negative-single-float
      least-positive-normalized-single-float least-negative-normalized-single-float
      most-positive-short-float most-negative-short-float least-positive-short-float
      least-negative-short-float least-positive-normalized-short-float
      least-negative-normalized-short-float)

;;; case: double-float-constants
(list double-float-epsilon double-float-negative-epsilon long-float-epsilon
      long-float-negative-epsilon most-positive-double-float most-negative-double-float
      least-positive-double-float least-negative-double-float
      least-positive-normalized-double-float least-negative-normalized-double-float
      most-positive-long-float most-negative-long-float least-positive-long-float
      least-negative-long-float least-positive-normalized-long-float
      least-negative-normalized-long-float)

;;; case: epsilon-is-the-least-that-changes-one
(list (= (+ 1.0 single-float-epsilon) 1.0) (= (+ 1.0 (/ single-float-epsilon 2)) 1.0)
      (= (- 1d0 double-float-negative-epsilon) 1d0))

;;; case: boole-constants
(list boole-clr boole-set boole-1 boole-2 boole-c1 boole-c2 boole-and boole-ior boole-xor
      boole-eqv boole-nand boole-nor boole-andc1 boole-andc2 boole-orc1 boole-orc2)

;;; case: boole-with-its-constants
(list (boole boole-and 12 10) (boole boole-orc1 12 10) (boole boole-c2 12 10))

;;; case: standard-lambda-list-keywords-are-listed
(every (lambda (keyword) (member keyword lambda-list-keywords))
       '(&allow-other-keys &aux &body &environment &key &optional &rest &whole))

;;; case: constants-are-bound-constants
(list (constantp 'pi) (boundp 'pi) (constantp 'most-positive-fixnum) (constantp 'nil)
      (constantp 't) (constantp :key) (boundp 'boole-and))

;;; case: constantp-of-self-evaluating-and-quoted-forms
(list (constantp 1) (constantp "text") (constantp #\a) (constantp '(quote x))
      (constantp ''(1 2)))

;;; case: constantp-of-variables-and-calls
(defvar *not-a-constant* 1)
(list (constantp 'x) (constantp '*not-a-constant*) (constantp '(car '(1)))
      (constantp '(list 1 2)) (constantp '(+ x 1)) (constantp '(foo 1)))

;;; case: constantp-folds-number-functions-and-simple-forms
(list (constantp '(+ 1 2)) (constantp '(+ pi 1)) (constantp '(ash 1 (* 2 3)))
      (constantp '(progn 1)) (constantp '(if t 1 2)) (constantp '(the fixnum 1)))

;;; case: defconstant-makes-a-constant
(defconstant +answer+ 42)
(list (constantp '+answer+) +answer+)

;;; case: setf-ldb-stores-into-the-byte
(let ((x 0))
  (list (setf (ldb (byte 4 4) x) 255) x))

;;; case: incf-ldb-updates-the-byte-only
(let ((x #xff0))
  (incf (ldb (byte 4 0) x) 3)
  (incf (ldb (byte 4 8) x))
  x)

;;; case: setf-mask-field-keeps-the-field-bits
(let ((x 0))
  (list (setf (mask-field (byte 4 0) x) #xff) x))

;;; case: setf-ldb-of-a-list-element
(let ((bytes (list 0 0)))
  (setf (ldb (byte 8 8) (second bytes)) 1)
  bytes)

;;; case: time-returns-the-values-of-its-form
(multiple-value-list (time (floor 7 2)))

;;; case: constantp-folds-calls-without-fresh-structure
(list (constantp '(car '(1))) (constantp '(length "abc")) (constantp '(byte 8 0))
      (constantp '(string-upcase "a")) (constantp '(reverse '(1))) (constantp '(/ 1 0))
      (constantp '(values 1)))
