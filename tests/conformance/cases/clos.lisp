;;; case: defclass-initargs-and-readers
(defclass pose () ((x :initarg :x :reader pose-x) (y :initarg :y :reader pose-y)))
(let ((p (make-instance 'pose :x 1 :y 2))) (list (pose-x p) (pose-y p)))

;;; case: defclass-initform-used-when-initarg-missing
(defclass counter () ((count :initarg :count :initform (+ 1 2) :reader counter-count)))
(counter-count (make-instance 'counter))

;;; case: defclass-initarg-overrides-initform
(defclass counter2 () ((count :initarg :count :initform 10 :reader counter2-count)))
(counter2-count (make-instance 'counter2 :count 4))

;;; case: defclass-accessor-with-setf
(defclass box () ((content :initarg :content :accessor box-content)))
(let ((b (make-instance 'box :content 1)))
  (setf (box-content b) 5)
  (incf (box-content b))
  (box-content b))

;;; case: defclass-writer-option
(defclass cell () ((v :initform 0 :reader cell-v :writer set-cell-v)))
(let ((c (make-instance 'cell))) (set-cell-v 9 c) (cell-v c))

;;; case: slot-value-and-setf-slot-value
(defclass thing () ((name :initarg :name)))
(let ((th (make-instance 'thing :name 'cup)))
  (setf (slot-value th 'name) 'plate)
  (slot-value th 'name))

;;; case: slot-unbound-is-an-error
(defclass empty-slot () ((v)))
(slot-value (make-instance 'empty-slot) 'v)

;;; case: slot-boundp-reports-binding
(defclass maybe-slot () ((v :initarg :v)))
(list (slot-boundp (make-instance 'maybe-slot) 'v) (slot-boundp (make-instance 'maybe-slot :v 1) 'v))

;;; case: subclass-inherits-slots
(defclass base-obj () ((id :initarg :id :reader obj-id)))
(defclass derived-obj (base-obj) ((extra :initarg :extra :reader obj-extra)))
(let ((d (make-instance 'derived-obj :id 7 :extra 8))) (list (obj-id d) (obj-extra d)))

;;; case: typep-of-instances-follows-subclasses
(defclass animal () ())
(defclass dog (animal) ())
(let ((d (make-instance 'dog)))
  (list (typep d 'dog) (typep d 'animal) (typep (make-instance 'animal) 'dog)))

;;; case: type-of-an-instance-is-its-class-name
(defclass robot () ())
(type-of (make-instance 'robot))

;;; case: class-name-of-class-of
(defclass gripper () ())
(class-name (class-of (make-instance 'gripper)))

;;; case: defmethod-dispatches-on-class
(defclass shape () ())
(defclass square (shape) ())
(defmethod describe-shape ((s shape)) :shape)
(defmethod describe-shape ((s square)) :square)
(list (describe-shape (make-instance 'shape)) (describe-shape (make-instance 'square)))

;;; case: defmethod-dispatches-on-built-in-classes
(defmethod kind-of ((x integer)) :integer)
(defmethod kind-of ((x string)) :string)
(defmethod kind-of ((x symbol)) :symbol)
(defmethod kind-of ((x list)) :list)
(defmethod kind-of (x) :other)
(list (kind-of 1) (kind-of "s") (kind-of 'a) (kind-of '(1)) (kind-of 1.5))

;;; case: nil-is-a-symbol-and-a-list-null-first
(defmethod which ((x symbol)) :symbol)
(defmethod which ((x null)) :null)
(which nil)

;;; case: eql-specializer-is-most-specific
(defmethod react ((x symbol)) :any-symbol)
(defmethod react ((x (eql :stop))) :stop)
(list (react :go) (react :stop))

;;; case: call-next-method-runs-the-less-specific-method
(defclass a-obj () ())
(defclass b-obj (a-obj) ())
(defmethod path-of ((x a-obj)) '(a))
(defmethod path-of ((x b-obj)) (cons 'b (call-next-method)))
(path-of (make-instance 'b-obj))

;;; case: call-next-method-with-new-arguments
(defmethod scale ((x number) factor) (* x factor))
(defmethod scale ((x integer) factor) (call-next-method x (* 2 factor)))
(scale 3 5)

;;; case: next-method-p-tells-if-there-is-one
(defclass c-obj () ())
(defclass d-obj (c-obj) ())
(defmethod probe ((x c-obj)) (next-method-p))
(defmethod probe ((x d-obj)) (list (next-method-p) (call-next-method)))
(probe (make-instance 'd-obj))

;;; case: before-after-and-around-methods-order
(defvar *order* nil)
(defclass e-obj () ())
(defmethod act ((x e-obj)) (push :primary *order*) :result)
(defmethod act :before ((x e-obj)) (push :before *order*))
(defmethod act :after ((x e-obj)) (push :after *order*))
(defmethod act :around ((x e-obj)) (push :around-in *order*)
  (let ((v (call-next-method))) (push :around-out *order*) v))
(list (act (make-instance 'e-obj)) (reverse *order*))

;;; case: before-methods-most-specific-first-after-methods-least-specific-first
(defvar *calls* nil)
(defclass f-obj () ())
(defclass g-obj (f-obj) ())
(defmethod step-it ((x f-obj)) (push :primary *calls*))
(defmethod step-it :before ((x f-obj)) (push :before-f *calls*))
(defmethod step-it :before ((x g-obj)) (push :before-g *calls*))
(defmethod step-it :after ((x f-obj)) (push :after-f *calls*))
(defmethod step-it :after ((x g-obj)) (push :after-g *calls*))
(step-it (make-instance 'g-obj))
(reverse *calls*)

;;; case: method-value-is-the-primary-value-not-after-methods
(defmethod answer ((x integer)) 42)
(defmethod answer :after ((x integer)) 0)
(answer 1)

;;; case: no-applicable-method-is-an-error
(defmethod only-strings ((x string)) x)
(only-strings 3)

;;; case: defgeneric-with-method-options
(defgeneric greet (x)
  (:method ((x integer)) :number)
  (:method ((x string)) :text))
(list (greet 1) (greet "hi"))

;;; case: redefining-a-method-replaces-it
(defmethod version ((x integer)) 1)
(defmethod version ((x integer)) 2)
(version 0)

;;; case: initialize-instance-after-method-runs
(defclass tracked () ((log :initform nil :accessor tracked-log)))
(defmethod initialize-instance :after ((x tracked) &key)
  (setf (tracked-log x) '(initialized)))
(tracked-log (make-instance 'tracked))

;;; case: default-initargs-supply-missing-initargs
(defclass arm () ((side :initarg :side :reader arm-side)) (:default-initargs :side :left))
(list (arm-side (make-instance 'arm)) (arm-side (make-instance 'arm :side :right)))

;;; case: with-slots-reads-and-writes-slots
(defclass point3 () ((x :initarg :x) (y :initarg :y)))
(let ((p (make-instance 'point3 :x 1 :y 2)))
  (with-slots (x y) p (setf x (+ x y)))
  (slot-value p 'x))

;;; case: with-accessors-uses-accessor-functions
(defclass seg () ((len :initarg :len :accessor seg-len)))
(let ((s (make-instance 'seg :len 3)))
  (with-accessors ((l seg-len)) s (setf l (* l 10)))
  (seg-len s))

;;; case: methods-on-condition-classes
(define-condition plan-problem (error) ())
(define-condition grip-problem (plan-problem) ())
(defmethod severity ((c plan-problem)) :medium)
(defmethod severity ((c grip-problem)) :high)
(list (severity (make-condition 'plan-problem)) (severity (make-condition 'grip-problem)))

;;; case: instances-are-independent
(defclass tally () ((n :initform 0 :accessor tally-n)))
(let ((a (make-instance 'tally)) (b (make-instance 'tally)))
  (incf (tally-n a)) (incf (tally-n a))
  (list (tally-n a) (tally-n b)))

;;; case: find-class-of-a-defined-class
(defclass located () ())
(class-name (find-class 'located))
