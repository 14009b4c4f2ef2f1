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

;;; case: type-of-complex-numbers
(list (type-of (complex 1 2)) (type-of (complex 1.0 2.0)) (type-of (complex 3d0 -1d0))
      (type-of (complex 1/2 3)))

;;; case: type-of-a-random-state
(type-of (make-random-state t))

;;; case: complex-arithmetic-through-the-machine
(let ((z (* (complex 1 2) (complex 3 4))))
  (list (realpart z) (imagpart z) (complexp z) (= z (complex -5 10)) (eql z (complex -5 10))
        (abs (complex 3 4)) (zerop (- z z))))

;;; case: sqrt-of-a-negative-number-is-complex
(let ((root (sqrt -4)))
  (list (realpart root) (imagpart root) (typep root '(complex single-float))))

;;; case: complex-numbers-as-hash-keys
(let ((table (make-hash-table :test 'eql)))
  (setf (gethash (complex 1 2) table) :found)
  (gethash (complex 1 2) table))

;;; case: equalp-compares-complex-numbers-with-equal
(list (equalp (complex 1 2) (complex 1.0 2.0)) (equal (complex 1 2) (complex 1 2))
      (eql (complex 1.0 2.0) (complex 1.0d0 2.0d0)))

;;; case: decoded-time-round-trip
(multiple-value-bind (second minute hour date month year day daylight zone)
    (decode-universal-time (encode-universal-time 30 15 10 24 12 2026 -1) -1)
  (list second minute hour date month year day daylight zone))

;;; case: random-of-one-is-zero
(random 1)

;;; case: ffloor-returns-a-float-quotient
(multiple-value-list (ffloor 7 2))

;;; case: decode-float-parts
(multiple-value-list (decode-float -1.5d0))

;;; case: bits-of-integers
(list (logand #xff0 #x0ff) (logior 1 2 4) (logxor 5 3) (lognot 5) (ash 1 62) (ash -7 -1)
      (logcount 255) (integer-length 1024) (logbitp 3 8) (ldb (byte 4 4) #xabcd)
      (dpb 15 (byte 4 0) #xab00) (boole boole-andc2 12 10))

;;; case: hyperbolic-functions
(list (sinh 0) (cosh 0) (tanh 0) (sinh 1d0) (acosh 1) (atanh 0.5d0))

;;; case: methods-dispatch-on-number-classes
(defgeneric kind-of-number (x))
(defmethod kind-of-number ((x number)) :number)
(defmethod kind-of-number ((x fixnum)) :fixnum)
(defmethod kind-of-number ((x bignum)) :bignum)
(defmethod kind-of-number ((x complex)) :complex)
(defmethod kind-of-number ((x float)) :float)
(list (kind-of-number 1) (kind-of-number (expt 2 80)) (kind-of-number (complex 1 2))
      (kind-of-number 1.5) (kind-of-number 1/2))
