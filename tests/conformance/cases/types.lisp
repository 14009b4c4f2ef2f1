;;; case: deftype-without-arguments
(deftype small-number () '(integer 0 9))
(list (typep 3 'small-number) (typep 30 'small-number) (typep 'a 'small-number))

;;; case: deftype-with-arguments-and-star-default
(deftype list-of-length (&optional n)
  (if (eq n '*) 'list `(cons t ,(if (> n 1) `(list-of-length ,(- n 1)) 'null))))
(list (typep '(1 2) '(list-of-length 2)) (typep '(1 2) '(list-of-length 3))
      (typep '(1 2 3) 'list-of-length))

;;; case: deftype-expanding-to-another-deftype
(deftype digit () '(integer 0 9))
(deftype odd-digit () '(and digit (satisfies oddp)))
(list (typep 3 'odd-digit) (typep 4 'odd-digit) (typep 11 'odd-digit))

;;; case: deftype-in-typecase
(deftype name-like () '(or symbol string))
(mapcar (lambda (x) (typecase x (name-like 'name) (integer 'number) (t 'other))) '(a "b" 1 2.5))

;;; case: deftype-in-check-type
(deftype positive () '(integer 1))
(defun needs-positive (x) (check-type x positive) x)
(list (needs-positive 3) (handler-case (needs-positive -3) (type-error () 'refused)))

;;; case: deftype-in-a-declaration
(deftype counter-value () 'integer)
(defun count-up (x) (declare (type counter-value x)) (+ x 1))
(count-up 4)

;;; case: deftype-returns-its-name
(deftype some-type () 't)

;;; case: satisfies-type-calls-the-predicate
(defun short-string-p (x) (and (stringp x) (< (length x) 3)))
(list (typep "ab" '(satisfies short-string-p)) (typep "abcd" '(satisfies short-string-p)))

;;; case: find-class-of-built-in-classes
(mapcar (lambda (name) (class-name (find-class name)))
        '(integer cons symbol string hash-table number t standard-object structure-object))

;;; case: class-of-built-in-values
(mapcar (lambda (x) (class-name (class-of x))) (list 1 'a nil '(1) #\a 1.5 (make-hash-table)))

;;; case: class-of-a-class-is-its-metaclass
(defclass some-class () ())
(defstruct some-structure)
(mapcar (lambda (name) (class-name (class-of (find-class name))))
        '(integer some-class some-structure))

;;; case: find-class-of-nothing-with-errorp-nil
(find-class 'no-such-class-anywhere nil)

;;; case: methods-specialised-on-built-in-classes
(defgeneric describe-it (x))
(defmethod describe-it ((x integer)) (list 'integer (call-next-method)))
(defmethod describe-it ((x number)) 'number)
(defmethod describe-it ((x list)) 'list)
(defmethod describe-it ((x t)) 'anything)
(list (describe-it 1) (describe-it 1.5) (describe-it nil) (describe-it '(1)) (describe-it "s"))

;;; case: subtypep-of-built-in-types
(mapcar (lambda (pair) (multiple-value-list (subtypep (first pair) (second pair))))
        '((fixnum integer) (integer fixnum) (bit number) (null list) (cons sequence)
          (string vector) (simple-string string) (keyword symbol) (integer atom) (list atom)
          (cons atom) (nil integer) (integer t) (integer (or string integer))
          ((or fixnum bit) integer) (character integer) (integer symbol) ((integer 0 9) real)
          ((member 1 2) integer) ((eql a) number)))

;;; case: subtypep-of-classes-conditions-structures-and-deftypes
(defclass animal-class () ())
(defclass dog-class (animal-class) ())
(define-condition my-subtype-error (error) ())
(defstruct base-structure)
(defstruct (derived-structure (:include base-structure)))
(deftype digit-type () '(integer 0 9))
(mapcar (lambda (pair) (multiple-value-list (subtypep (first pair) (second pair))))
        '((dog-class animal-class) (animal-class dog-class) (dog-class standard-object)
          (my-subtype-error error) (my-subtype-error condition) (error my-subtype-error)
          (derived-structure base-structure) (derived-structure structure-object)
          (digit-type integer) (dog-class integer)))
