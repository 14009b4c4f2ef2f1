;;; case: defsetf-short-form
(defvar *table* (make-hash-table))
(defun lookup (key) (gethash key *table*))
(defun store (key value) (setf (gethash key *table*) value))
(defsetf lookup store)
(setf (lookup 'a) 1)
(incf (lookup 'a) 10)
(lookup 'a)

;;; case: defsetf-long-form
(defvar *cells* (make-hash-table))
(defun cell (key &optional (default 0)) (gethash key *cells* default))
(defsetf cell (key &optional default) (new)
  `(progn ,default (setf (gethash ,key *cells*) ,new)))
(setf (cell 'x) 5)
(incf (cell 'x))
(list (cell 'x) (cell 'y))

;;; case: defsetf-store-form-value-is-the-setf-value
(defvar *slots* (make-hash-table))
(defun slot-of (k) (gethash k *slots*))
(defsetf slot-of (k) (v) `(progn (setf (gethash ,k *slots*) ,v) ,v))
(list (setf (slot-of 1) 'one) (slot-of 1))

;;; case: define-setf-expander-over-another-place
(define-setf-expander halved (place &environment env)
  (multiple-value-bind (temps vals stores store access) (get-setf-expansion place env)
    (let ((new (gensym)))
      (values temps vals (list new)
              `(let ((,(first stores) (* 2 ,new))) ,store ,new)
              `(/ ,access 2)))))
(let ((h 10))
  (list (setf (halved h) 21) h))

;;; case: get-setf-expansion-of-a-variable
(multiple-value-bind (temps vals stores store access) (get-setf-expansion 'x)
  (list temps vals (length stores) (first store) access))

;;; case: define-modify-macro-appends
(define-modify-macro appendf (&rest lists) append)
(let ((x (list 1 2))) (appendf x '(3) '(4)) x)

;;; case: define-modify-macro-with-a-required-argument
(define-modify-macro multf (factor) *)
(let ((x 3)) (multf x 4) x)

;;; case: define-symbol-macro-reads-and-writes-its-expansion
(defvar *position* (list 3 4))
(define-symbol-macro position-x (first *position*))
(setf position-x 7)
(list position-x *position*)

;;; case: define-symbol-macro-shadowed-by-a-let
(define-symbol-macro shadowed-thing 'global)
(list shadowed-thing (let ((shadowed-thing 'local)) shadowed-thing))

;;; case: define-compiler-macro-keeps-the-function
(defun square-it (x) (* x x))
(define-compiler-macro square-it (&whole form x) (if (numberp x) (* x x) form))
(list (square-it 3) (funcall #'square-it 4) (not (null (compiler-macro-function 'square-it))))

;;; case: define-compiler-macro-returns-its-name
(define-compiler-macro some-compiled-name (x) x)

;;; case: special-operator-p-of-the-special-operators
(mapcar #'special-operator-p '(if let quote progn block catch eval-when the locally progv))

;;; case: special-operator-p-of-macros-and-functions
(mapcar #'special-operator-p '(when defun car loop setf))

;;; case: macro-function-of-standard-macros
(mapcar (lambda (name) (not (null (macro-function name))))
        '(when unless defun defstruct loop setf handler-case car if))

;;; case: fboundp-of-macros-special-operators-and-functions
(mapcar (lambda (name) (not (null (fboundp name)))) '(when if car no-such-function-here))

;;; case: standard-macro-function-expands
(let ((expansion (funcall (macro-function 'when) '(when a b) nil)))
  (eval `(let ((a t) (b 2)) ,expansion)))

;;; case: compile-nil-lambda-returns-a-function
(funcall (compile nil '(lambda (x) (declare (optimize (speed 3) (safety 1))) (* 2 x))) 21)

;;; case: compile-name-and-definition-installs-it
(list (compile 'doubled '(lambda (x) (* 2 x))) (doubled 4))

;;; case: compile-returns-three-values
(multiple-value-bind (function warnings failure) (compile nil '(lambda () 1))
  (list (functionp function) warnings failure))

;;; case: declarations-are-accepted
(funcall (compile nil '(lambda (x)
                         (declare (ignorable x) (dynamic-extent x) (notinline car)
                                  (type integer x) (optimize debug space compilation-speed))
                         x))
         5)

;;; case: declaim-and-proclaim-accept-declarations
(declaim (inline fast-one) (optimize (speed 3)) (ftype (function (t) t) fast-one)
         (declaration my-own-declaration))
(proclaim '(optimize (safety 3)))
(defun fast-one (x) (declare (my-own-declaration x)) x)
(fast-one 1)

;;; case: compiled-function-p-of-functions
(list (compiled-function-p #'car) (compiled-function-p (lambda (x) x)) (compiled-function-p 'car))

;;; case: documentation-set-and-read
(defun documented () 1)
(setf (documentation 'documented 'function) "Returns one.")
(documentation 'documented 'function)
