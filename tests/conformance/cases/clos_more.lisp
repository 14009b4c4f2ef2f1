;;; case: method-combination-plus-with-around
(defgeneric total (x) (:method-combination +))
(defmethod total + ((x integer)) 1)
(defmethod total + ((x number)) 10)
(defmethod total :around ((x integer)) (* 2 (call-next-method)))
(list (total 5) (total 1.5))

;;; case: method-combination-list-most-specific-last
(defgeneric kinds (x) (:method-combination list :most-specific-last))
(defmethod kinds list ((x integer)) 'integer)
(defmethod kinds list ((x number)) 'number)
(defmethod kinds list ((x t)) 't)
(kinds 3)

;;; case: method-combination-progn-runs-every-method
(defvar *notes* '())
(defgeneric note (x) (:method-combination progn))
(defmethod note progn ((x integer)) (push 'integer *notes*))
(defmethod note progn ((x number)) (push 'number *notes*))
(note 1)
*notes*

;;; case: method-combination-and-stops-at-nil
(defgeneric all-ok (x) (:method-combination and))
(defmethod all-ok and ((x integer)) (> x 0))
(defmethod all-ok and ((x number)) (< x 100))
(list (all-ok 5) (all-ok -5) (all-ok 500))

;;; case: method-combination-append
(defgeneric parts (x) (:method-combination append))
(defmethod parts append ((x integer)) (list 'i))
(defmethod parts append ((x number)) (list 'n))
(parts 1)

;;; case: method-combination-wrong-qualifier-is-an-error
(defgeneric summed (x) (:method-combination +))
(defmethod summed :before ((x integer)) 1)
(summed 1)

;;; case: define-method-combination-short-form
(define-method-combination my-max :operator max :identity-with-one-argument t)
(defgeneric biggest (x) (:method-combination my-max))
(defmethod biggest my-max ((x integer)) 3)
(defmethod biggest my-max ((x number)) 7)
(biggest 1)

;;; case: define-method-combination-long-form-with-options
(define-method-combination hooks (&key (hook-combination #'list))
  ((methods *))
  "Runs every method and combines the results."
  `(funcall ,hook-combination ,@(loop for m in methods collecting `(call-method ,m))))
(defgeneric hook (x) (:method-combination hooks :hook-combination (lambda (&rest r) (apply #'+ r))))
(defmethod hook first ((x integer)) 1)
(defmethod hook second ((x number)) 2)
(defgeneric plain-hook (x) (:method-combination hooks))
(defmethod plain-hook a ((x integer)) 'a)
(defmethod plain-hook b ((x number)) 'b)
(list (hook 1) (plain-hook 1) (plain-hook 1.5))

;;; case: define-method-combination-long-form-groups-and-make-method
(define-method-combination wrapped ()
  ((around (:around)) (primary () :required t))
  (let ((form `(list ,@(mapcar (lambda (m) `(call-method ,m)) primary))))
    (if around
        `(call-method ,(first around) (,@(rest around) (make-method ,form)))
        form)))
(defgeneric wrapped-f (x) (:method-combination wrapped))
(defmethod wrapped-f ((x integer)) 'int)
(defmethod wrapped-f ((x number)) 'num)
(defmethod wrapped-f :around ((x integer)) (cons 'around (call-next-method)))
(list (wrapped-f 1) (wrapped-f 1.5))

;;; case: define-method-combination-required-group-missing-is-an-error
(define-method-combination needs-primary ()
  ((primary () :required t) (other (:other)))
  `(list ,@(mapcar (lambda (m) `(call-method ,m)) (append primary other))))
(defgeneric needy (x) (:method-combination needs-primary))
(defmethod needy :other ((x integer)) 1)
(needy 1)

;;; case: no-applicable-method-can-be-specialised
(defgeneric handled (x))
(defmethod handled ((x integer)) 'int)
(defmethod no-applicable-method ((gf (eql #'handled)) &rest args) (list 'none args))
(list (handled 1) (handled 'a))

;;; case: find-method-and-method-qualifiers
(defgeneric described (x))
(defmethod described :before ((x integer)) nil)
(defmethod described ((x integer)) 'int)
(list (method-qualifiers (find-method #'described '(:before) (list (find-class 'integer))))
      (find-method #'described '(:after) (list (find-class 'integer)) nil))

;;; case: remove-method-removes-it
(defgeneric removable (x))
(defmethod removable ((x t)) 'general)
(defmethod removable ((x integer)) 'specific)
(remove-method #'removable (find-method #'removable '() (list (find-class 'integer))))
(removable 1)

;;; case: add-method-adds-a-removed-method-back
(defgeneric re-added (x))
(defmethod re-added ((x t)) 'general)
(defmethod re-added ((x integer)) 'specific)
(let ((method (find-method #'re-added '() (list (find-class 'integer)))))
  (remove-method #'re-added method)
  (let ((without (re-added 1)))
    (add-method #'re-added method)
    (list without (re-added 1))))

;;; case: compute-applicable-methods-most-specific-first
(defgeneric ranked (x))
(defmethod ranked ((x t)) 't)
(defmethod ranked ((x number)) 'number)
(defmethod ranked ((x integer)) 'integer)
(mapcar (lambda (method) (funcall #'ranked 1) (method-qualifiers method))
        (compute-applicable-methods #'ranked '(1)))

;;; case: ensure-generic-function-makes-a-function
(ensure-generic-function 'ensured)
(defmethod ensured ((x integer)) (* x 2))
(ensured 4)

;;; case: function-keywords-of-a-method
(defgeneric keyed (x &key))
(defmethod keyed ((x integer) &key alpha beta) (list alpha beta))
(multiple-value-list (function-keywords (find-method #'keyed '() (list (find-class 'integer)))))

;;; case: initialize-instance-after-method-gets-the-initargs
(defclass scaled () ((x :initarg :x :initform 1 :accessor scaled-x)))
(defmethod initialize-instance :after ((s scaled) &key (factor 1))
  (setf (scaled-x s) (* factor (scaled-x s))))
(list (scaled-x (make-instance 'scaled :x 2 :factor 10)) (scaled-x (make-instance 'scaled)))

;;; case: reinitialize-instance-sets-given-slots-only
(defclass settings () ((a :initarg :a :initform 1 :accessor settings-a)
                       (b :initarg :b :initform 2 :accessor settings-b)))
(let ((s (make-instance 'settings :a 10)))
  (setf (settings-b s) 20)
  (reinitialize-instance s :a 5)
  (list (settings-a s) (settings-b s)))

;;; case: shared-initialize-fills-unbound-named-slots
(defclass lazy () ((a :initarg :a :initform 'default-a) (b :initform 'default-b)))
(let ((instance (allocate-instance (find-class 'lazy))))
  (shared-initialize instance '(b))
  (list (slot-boundp instance 'a) (slot-value instance 'b)))

;;; case: change-class-keeps-common-slots-and-initializes-new-ones
(defclass vehicle () ((wheels :initarg :wheels :accessor wheels)))
(defclass truck () ((wheels :initarg :wheels :accessor wheels) (load :initform 0 :accessor truck-load)))
(let* ((v (make-instance 'vehicle :wheels 4)) (same v))
  (change-class v 'truck)
  (list (class-name (class-of same)) (wheels same) (truck-load same)))

;;; case: change-class-runs-update-instance-for-different-class
(defclass before-change () ((a :initarg :a)))
(defclass after-change () ((a :initarg :a) (doubled :initform nil)))
(defmethod update-instance-for-different-class :after ((old before-change) (new after-change) &key)
  (setf (slot-value new 'doubled) (* 2 (slot-value old 'a))))
(let ((x (make-instance 'before-change :a 21)))
  (change-class x 'after-change)
  (slot-value x 'doubled))

;;; case: allocate-instance-leaves-slots-unbound
(defclass allocated () ((a :initform 1)))
(slot-boundp (allocate-instance (find-class 'allocated)) 'a)

;;; case: slot-exists-p-and-slot-makunbound
(defclass slotted () ((a :initform 1)))
(let ((s (make-instance 'slotted)))
  (list (slot-exists-p s 'a) (slot-exists-p s 'b) (progn (slot-makunbound s 'a) (slot-boundp s 'a))))

;;; case: make-load-form-saving-slots-forms
(defclass saved () ((a :initform 1)))
(multiple-value-bind (creation initialization) (make-load-form-saving-slots (make-instance 'saved))
  (list (first creation) (first initialization)))

;;; case: with-accessors-reads-and-writes
(defclass account () ((balance :initarg :balance :accessor balance)))
(let ((a (make-instance 'account :balance 10)))
  (with-accessors ((b balance)) a
    (incf b 5)
    (list b (balance a))))

;;; case: standard-classes-exist
(mapcar (lambda (name) (not (null (find-class name nil))))
        '(standard-class built-in-class standard-object standard-generic-function
          standard-method generic-function method method-combination class structure-class))

;;; case: class-of-a-method-is-standard-method
(defgeneric classy (x))
(defmethod classy ((x t)) x)
(class-name (class-of (find-method #'classy '() (list (find-class 't)))))

;;; case: a-generic-function-is-a-standard-generic-function
(defgeneric generic-thing (x))
(list (class-name (class-of #'generic-thing)) (typep #'generic-thing 'generic-function)
      (typep #'generic-thing 'function) (typep #'car 'generic-function))

;;; case: a-superclass-nobody-defined-yet-is-forward-referenced
(defclass fr-sub (fr-not-yet-defined) ())
(not (null (find-class 'fr-not-yet-defined nil)))

;;; case: a-forward-referenced-superclass-defined-later-is-inherited
(defclass fr-late-sub (fr-late) ())
(defclass fr-late () ((y :initform 4 :reader fr-late-y)))
(fr-late-y (make-instance 'fr-late-sub))

;;; case: a-built-in-class-is-no-superclass-of-a-standard-class
(handler-case (progn (defclass bic-table (hash-table) ()) :made) (error () :error))

;;; case: a-structure-is-no-superclass-of-a-standard-class
(defstruct sic-point x)
(handler-case (progn (defclass sic-point-class (sic-point) ()) :made) (error () :error))
