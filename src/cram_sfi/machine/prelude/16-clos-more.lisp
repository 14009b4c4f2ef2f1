;;;; More of CLOS, over clos.py and clos_protocol.py: the initialization protocol
;;;; (SHARED-INITIALIZE, REINITIALIZE-INSTANCE, CHANGE-CLASS...), NO-APPLICABLE-METHOD, and
;;;; method combinations other than the standard one. A method combination is a function of
;;;; the generic function, its applicable methods (most specific first) and the options of
;;;; its :method-combination; it returns the effective method form, in which CALL-METHOD and
;;;; MAKE-METHOD are the global macros below over the variable sfi-impl::arguments. The form
;;;; is compiled once per generic function and list of methods.

(in-package :common-lisp-user)

;;; The initialization protocol

(defgeneric shared-initialize (instance slot-names &rest initargs &key &allow-other-keys))

(defmethod shared-initialize ((instance standard-object) slot-names &rest initargs)
  (sfi-impl::%shared-initialize instance slot-names initargs))

(defgeneric reinitialize-instance (instance &rest initargs &key &allow-other-keys))

(defmethod reinitialize-instance ((instance standard-object) &rest initargs)
  (apply #'shared-initialize instance nil initargs))

(defgeneric update-instance-for-different-class (previous current &rest initargs
                                                 &key &allow-other-keys))

(defmethod update-instance-for-different-class ((previous standard-object)
                                                (current standard-object) &rest initargs)
  (let ((added (set-difference (sfi-impl::%class-slot-names current)
                               (sfi-impl::%class-slot-names previous))))
    (apply #'shared-initialize current added initargs)))

(defgeneric change-class (instance new-class &rest initargs &key &allow-other-keys))

(defmethod change-class ((instance standard-object) new-class &rest initargs)
  (let ((previous (sfi-impl::%change-class instance new-class)))
    (apply #'update-instance-for-different-class previous instance initargs)
    instance))

(defgeneric update-instance-for-redefined-class (instance added-slots discarded-slots
                                                 property-list &rest initargs
                                                 &key &allow-other-keys))

(defmethod update-instance-for-redefined-class ((instance standard-object) added-slots
                                                discarded-slots property-list &rest initargs)
  (declare (ignore discarded-slots property-list))
  (apply #'shared-initialize instance added-slots initargs))

(defgeneric no-applicable-method (generic-function &rest arguments))

(defmethod no-applicable-method ((generic-function t) &rest arguments)
  (error 'error :format-control "There is no applicable method for the generic function ~S ~
                                 when called with arguments ~S."
                :format-arguments (list generic-function arguments)))

(defgeneric no-next-method (generic-function method &rest arguments))

(defmethod no-next-method ((generic-function t) method &rest arguments)
  (error "There is no next method for the generic function ~S when called from method ~S ~
          with arguments ~S." generic-function method arguments))

(defgeneric slot-missing (class object slot-name operation &optional new-value))

(defmethod slot-missing ((class t) object slot-name operation &optional new-value)
  (declare (ignore new-value))
  (error "When attempting to ~A, the slot ~S is missing from the object ~S."
         operation slot-name object))

(defgeneric slot-unbound (class instance slot-name))

(defmethod slot-unbound ((class t) instance slot-name)
  (error 'unbound-slot :name slot-name :instance instance))

(defgeneric make-load-form (object &optional environment))

(defmethod make-load-form ((object t) &optional environment)
  (declare (ignore environment))
  (error "Don't know how to dump ~S (default MAKE-LOAD-FORM method called)." object))

(defun make-load-form-saving-slots (object &key (slot-names nil slot-names-p) environment)
  (declare (ignore environment))
  (let ((names (if slot-names-p slot-names (sfi-impl::%class-slot-names object))))
    (values `(allocate-instance (class-of ',object))
            `(progn ,@(loop for name in names
                            when (slot-boundp object name)
                              collect `(setf (slot-value ',object ',name)
                                             ',(slot-value object name)))))))

(defgeneric describe-object (object stream))

(defmethod describe-object ((object t) stream)
  (format stream "~&~S~%" object))

(defmethod print-object ((object t) stream)
  (prin1 object stream))

;;; Method combinations

(defvar sfi-impl::*method-combinations* (make-hash-table))

(defvar sfi-impl::*effective-methods* (make-hash-table :test 'equal))

(defun sfi-impl::run-method-combination (generic-function methods name options arguments)
  (let* ((key (list* generic-function name methods))
         (effective (or (gethash key sfi-impl::*effective-methods*)
                        (setf (gethash key sfi-impl::*effective-methods*)
                              (sfi-impl::effective-method generic-function methods name
                                                          options)))))
    (funcall effective arguments)))

(defun sfi-impl::effective-method (generic-function methods name options)
  (let ((combination (gethash name sfi-impl::*method-combinations*)))
    (cond ((null combination)
           (error "~S is not a defined method combination." name))
          ((null methods)
           (lambda (arguments) (apply #'no-applicable-method generic-function arguments)))
          (t
           (compile nil `(lambda (sfi-impl::arguments)
                           (declare (ignorable sfi-impl::arguments))
                           ,(funcall combination generic-function methods options)))))))

(defun sfi-impl::method-form (method)
  "A form whose value is METHOD: a method object, or a (make-method form)."
  (if (and (consp method) (eq (first method) 'make-method)) method `',method))

(defmacro call-method (method &optional next-methods)
  `(funcall (sfi-impl::%method-function ,(sfi-impl::method-form method))
            sfi-impl::arguments
            (sfi-impl::method-chain
             (mapcar #'sfi-impl::%method-function
                     (list ,@(mapcar #'sfi-impl::method-form next-methods)))
             nil)))

(defmacro make-method (form)
  `(sfi-impl::%make-method (lambda (sfi-impl::arguments next)
                             (declare (ignore next) (ignorable sfi-impl::arguments))
                             ,form)))

(defun invalid-method-error (method format-control &rest arguments)
  (error "Invalid method ~S: ~?" method format-control arguments))

(defun method-combination-error (format-control &rest arguments)
  (error "Method combination error: ~?" format-control arguments))

(defun sfi-impl::short-combination-form (methods name operator identity-with-one-argument
                                         order)
  (let ((arounds '()) (primaries '()))
    (dolist (method methods)
      (let ((qualifiers (method-qualifiers method)))
        (cond ((equal qualifiers '(:around)) (push method arounds))
              ((equal qualifiers (list name)) (push method primaries))
              (t (invalid-method-error method "its qualifiers are not ~S or (:AROUND)."
                                       (list name))))))
    (setq arounds (nreverse arounds))
    (setq primaries (if (eq order :most-specific-last) primaries (nreverse primaries)))
    (unless primaries
      (method-combination-error "no primary method of the ~S method combination applies." name))
    (let ((form (if (and identity-with-one-argument (null (rest primaries)))
                    `(call-method ,(first primaries))
                    `(,operator ,@(mapcar (lambda (method) `(call-method ,method)) primaries)))))
      (if arounds
          `(call-method ,(first arounds) (,@(rest arounds) (make-method ,form)))
          form))))

(defun sfi-impl::qualifiers-match-p (qualifiers pattern)
  "CLHS 7.6.6.4: * matches anything, a list matches equal qualifiers, * in it the rest."
  (cond ((eq pattern '*) t)
        ((not (listp pattern)) (funcall pattern qualifiers))
        (t (loop
             (cond ((eq pattern '*) (return t))
                   ((null pattern) (return (null qualifiers)))
                   ((null qualifiers) (return nil))
                   ((not (eq (first pattern) (first qualifiers))) (return nil)))
             (setq pattern (rest pattern) qualifiers (rest qualifiers))))))

(defun sfi-impl::group-methods (methods groups)
  "The methods of each group (patterns order required-p name), in the group's order."
  (let ((grouped (mapcar (lambda (group) (declare (ignore group)) '()) groups)))
    (dolist (method methods)
      (let ((index (position-if (lambda (group)
                                  (some (lambda (pattern)
                                          (sfi-impl::qualifiers-match-p
                                           (method-qualifiers method) pattern))
                                        (first group)))
                                groups)))
        (if index
            (push method (nth index grouped))
            (invalid-method-error method "no method group matches its qualifiers."))))
    (loop for group in groups
          for members in grouped
          do (when (and (third group) (null members))
               (method-combination-error "no method in the required group ~S." (fourth group)))
          collect (if (eq (second group) :most-specific-last) members (reverse members)))))

(defun sfi-impl::group-option (options key default)
  (let ((tail (member key options)))
    (if tail (second tail) default)))

(defun sfi-impl::group-description (specifier)
  "(list 'patterns order-form required-form 'name) for a method group specifier."
  (destructuring-bind (name &rest rest) specifier
    (let ((patterns (loop while (and rest (not (keywordp (first rest)))) collect (pop rest))))
      `(list ',patterns ,(sfi-impl::group-option rest :order :most-specific-first)
             ,(sfi-impl::group-option rest :required nil) ',name))))

(defun sfi-impl::argument-bindings (lambda-list)
  "Bindings of the :arguments variables to forms reading the generic function's arguments."
  (let ((bindings '()) (index 0) (mode nil))
    (dolist (item lambda-list (nreverse bindings))
      (cond ((member item '(&optional &rest &key &aux &whole)) (setq mode item))
            ((eq mode '&rest) (push `(,item '(nthcdr ,index sfi-impl::arguments)) bindings))
            ((eq mode '&whole) (push `(,item 'sfi-impl::arguments) bindings))
            (t (push `(,(if (consp item) (first item) item)
                       '(nth ,index sfi-impl::arguments))
                     bindings)
               (incf index))))))

(defmacro define-method-combination (name &rest rest)
  (if (or (null rest) (keywordp (first rest)))
      (destructuring-bind (&key documentation identity-with-one-argument (operator name)) rest
        (declare (ignore documentation))
        `(progn
           (setf (gethash ',name sfi-impl::*method-combinations*)
                 (lambda (generic-function methods options)
                   (declare (ignore generic-function))
                   (sfi-impl::short-combination-form
                    methods ',name ',operator ',identity-with-one-argument
                    (if options (first options) :most-specific-first))))
           ',name))
      (destructuring-bind (lambda-list groups &rest body) rest
        (let ((arguments (rest (assoc :arguments (remove-if-not #'consp body))))
              (generic (second (assoc :generic-function (remove-if-not #'consp body))))
              (body (remove-if (lambda (form)
                                 (and (consp form)
                                      (member (first form) '(:arguments :generic-function))))
                               body)))
          (when (stringp (first body)) (setq body (rest body)))
          `(progn
             (setf (gethash ',name sfi-impl::*method-combinations*)
                   (lambda (sfi-impl::generic-function sfi-impl::methods sfi-impl::options)
                     (declare (ignorable sfi-impl::generic-function))
                     (apply (lambda ,lambda-list
                              (let (,@(when generic `((,generic sfi-impl::generic-function)))
                                    ,@(sfi-impl::argument-bindings arguments))
                                (destructuring-bind ,(mapcar #'first groups)
                                    (sfi-impl::group-methods
                                     sfi-impl::methods
                                     (list ,@(mapcar #'sfi-impl::group-description groups)))
                                  ,@body)))
                            sfi-impl::options)))
             ',name)))))

(define-method-combination progn :identity-with-one-argument t)
(define-method-combination and :identity-with-one-argument t)
(define-method-combination or :identity-with-one-argument t)
(define-method-combination list)
(define-method-combination append :identity-with-one-argument t)
(define-method-combination nconc :identity-with-one-argument t)
(define-method-combination + :identity-with-one-argument t)
(define-method-combination max :identity-with-one-argument t)
(define-method-combination min :identity-with-one-argument t)
