;;; case: defstruct-default-constructor-and-accessors
(defstruct point x (y 2))
(let ((p (make-point :x 1))) (list (point-x p) (point-y p)))

;;; case: defstruct-prints-as-sharp-s
(defstruct point2 x (y "a") (z 'q))
(make-point2 :x 1)

;;; case: defstruct-setf-accessor-seen-through-every-reference
(defstruct box content)
(let* ((b (make-box :content 1)) (same b))
  (setf (box-content b) 5)
  (incf (box-content same))
  (list (box-content b) (box-content same)))

;;; case: defstruct-predicate-and-type-of
(defstruct thing1 a)
(list (thing1-p (make-thing1)) (thing1-p 3) (type-of (make-thing1))
      (typep (make-thing1) 'thing1) (typep (make-thing1) 'structure-object))

;;; case: defstruct-copier-makes-an-independent-copy
(defstruct cell1 v)
(let* ((a (make-cell1 :v 1)) (b (copy-cell1 a)))
  (setf (cell1-v b) 2)
  (list (cell1-v a) (cell1-v b) (eq a b)))

;;; case: copy-structure-copies-the-slots
(defstruct cell2 v)
(let* ((a (make-cell2 :v (list 1 2))) (b (copy-structure a)))
  (list b (eq (cell2-v a) (cell2-v b))))

;;; case: defstruct-conc-name
(defstruct (task-descriptor (:conc-name td-)) name (priority 0))
(td-priority (make-task-descriptor :name 'a :priority 3))

;;; case: defstruct-conc-name-nil
(defstruct (entry (:conc-name nil)) key value)
(let ((e (make-entry :key 1 :value 2))) (list (key e) (value e)))

;;; case: defstruct-boa-constructor
(defstruct (event (:constructor %make-event (tag &optional (values 0) &key reason)))
  tag values reason (sync 'none))
(%make-event 'go 1 :reason 'because)

;;; case: defstruct-boa-optional-uses-slot-initform
(defstruct (pair (:constructor make-pair (left &optional right))) left (right 'default))
(make-pair 1)

;;; case: defstruct-several-constructors
(defstruct (gate (:constructor make-gate) (:constructor open-gate (&aux (open t))))
  (open nil))
(list (make-gate) (open-gate))

;;; case: defstruct-constructor-nil-and-named-constructor
(defstruct (lexer (:constructor make-lexer-internal)) (pos 0))
(list (fboundp 'make-lexer) (make-lexer-internal :pos 4))

;;; case: defstruct-include-inherits-slots-and-type
(defstruct barrier (count 0))
(defstruct (cyclic-barrier (:include barrier)) (cycle 1))
(let ((c (make-cyclic-barrier :count 2)))
  (list c (barrier-count c) (cyclic-barrier-count c) (barrier-p c) (typep c 'barrier)
        (barrier-p (make-barrier))))

;;; case: defstruct-include-overrides-slot-default
(defstruct shape (sides 0) (name "shape"))
(defstruct (square (:include shape (sides 4))) (size 1))
(make-square)

;;; case: defstruct-accessor-of-wrong-type-is-a-type-error
(defstruct widget a)
(widget-a 5)

;;; case: defstruct-slot-type-is-checked-by-the-constructor
(defstruct typed-slot (n 0 :type integer))
(make-typed-slot :n "five")

;;; case: defstruct-read-only-slot-has-no-setf-function
(defstruct frozen (a 1 :read-only t) b)
(list (fboundp '(setf frozen-a)) (not (null (fboundp '(setf frozen-b)))))

;;; case: defstruct-type-list-named
(defstruct (lpt (:type list) :named) x (y 5))
(let ((p (make-lpt :x 1)))
  (setf (lpt-x p) 9)
  (list p (lpt-p p) (lpt-p '(1 2)) (lpt-y p)))

;;; case: defstruct-type-vector-with-initial-offset
(defstruct (vpt (:type vector) (:initial-offset 2)) a b)
(let ((v (make-vpt :a 1 :b 2))) (list v (vpt-b v)))

;;; case: defstruct-type-list-unnamed-has-no-predicate
(defstruct (upt (:type list)) a b)
(list (make-upt :a 1 :b 2) (fboundp 'upt-p))

;;; case: equalp-compares-structure-slots
(defstruct eq-item a b)
(list (equalp (make-eq-item :a 1 :b "X") (make-eq-item :a 1.0 :b "x"))
      (equal (make-eq-item :a 1) (make-eq-item :a 1))
      (equalp (make-eq-item :a 1) (make-eq-item :a 2)))

;;; case: defstruct-returns-its-name
(defstruct named-result a)

;;; case: defstruct-slot-value-reads-a-structure-slot
(defstruct sv-item (a 3))
(slot-value (make-sv-item) 'a)

;;; case: defstruct-methods-dispatch-on-structure-classes
(defstruct animal name)
(defstruct (dog (:include animal)) breed)
(defgeneric speak (x))
(defmethod speak ((x animal)) 'generic-sound)
(defmethod speak ((x dog)) (list 'woof (call-next-method)))
(list (speak (make-dog)) (speak (make-animal)))

;;; case: defstruct-class-of-and-find-class
(defstruct located a)
(list (eq (class-of (make-located)) (find-class 'located)) (class-name (class-of (make-located))))

;;; case: defstruct-print-function-option-is-accepted
(defstruct (printed (:print-function (lambda (object stream depth)
                                       (declare (ignore depth))
                                       (format stream "<printed ~a>" (printed-a object)))))
  a)
(printed-a (make-printed :a 1))
