;;;; Designators (R18, R19) and the executive (R15, R20, R21).
;;;; The designator objects and their functions are native (cram_sfi/model/designators.py);
;;;; this file gives them CRAM's packages and the construction syntax of desig:a / desig:an.

(defpackage :cram-designators
  (:nicknames :desig)
  (:use :common-lisp)
  (:export #:a #:an #:all #:make-designator #:desig-prop-value #:properties #:description
           #:copy-designator #:equate #:current-desig #:newest-effective-designator
           #:reference #:next-solution #:designator-error #:designator #:designator-p
           #:desig-equal #:action-grounding #:motion-grounding #:desig-prop
           #:current-designator #:first-desig #:effective
           #:register-location-generator #:register-location-validation-function
           #:list-location-generators #:list-location-validation-functions
           #:with-designator-solution-filter #:register-designator-class
           #:with-desig-props #:action-designator #:motion-designator #:location-designator
           #:object-designator #:human-designator #:loc-desig? #:obj-desig? #:action-desig?
           #:motion-desig?))

(defpackage :cram-executive
  (:nicknames :exe)
  (:use :common-lisp)
  (:export #:perform))

(in-package :cram-designators)

(define-condition designator-error (simple-error) ())

(define-condition cram-executive::designator-reference-failure
    (cram-language:simple-plan-failure designator-error) ())

(defun sfi-impl::variable-name-p (symbol)
  (and (symbolp symbol) (> (length (symbol-name symbol)) 1)
       (char= (char (symbol-name symbol) 0) #\?)))

(defun sfi-impl::designator-form-p (form)
  (and (consp form) (symbolp (car form))
       (member (symbol-name (car form)) '("A" "AN" "ALL") :test #'string=)
       (string= (package-name (symbol-package (car form))) "CRAM-DESIGNATORS")))

(defun sfi-impl::when-entry-p (form)
  (and (consp form) (symbolp (car form)) (string= (symbol-name (car form)) "WHEN")))

(defun sfi-impl::designator-atom-form (value)
  "R18: ?-variables and special variables are evaluated, other symbols become keywords."
  (cond ((or (null value) (eq value t) (keywordp value)) value)
        ((sfi-impl::variable-name-p value) value)
        ((symbolp value)
         (if (sfi-impl::%special-variable-p value)
             value
             (list 'quote (intern (symbol-name value) "KEYWORD"))))
        (t value)))

(defun sfi-impl::designator-value-form (value)
  (cond ((atom value) (sfi-impl::designator-atom-form value))
        ((sfi-impl::designator-form-p value) value)
        (t (cons 'list (mapcar (lambda (element)
                                 (if (and (consp element)
                                          (not (sfi-impl::designator-form-p element)))
                                     (sfi-impl::property-form element)
                                     (sfi-impl::designator-value-form element)))
                               value)))))

(defun sfi-impl::property-form (property)
  (unless (and (consp property) (listp (cdr property)))
    (error "DESIG:A: a property must be a list (key value), got ~s" property))
  (list* 'list (sfi-impl::designator-atom-form (car property))
         (mapcar #'sfi-impl::designator-value-form (cdr property))))

(defun sfi-impl::properties-form (properties)
  (cons 'append
        (mapcar (lambda (property)
                  (if (sfi-impl::when-entry-p property)
                      (list 'if (second property)
                            (cons 'list (mapcar #'sfi-impl::property-form (cddr property)))
                            nil)
                      (list 'list (sfi-impl::property-form property))))
                properties)))

(defmacro a (kind &rest properties)
  "(desig:a location (pose ?p)): a designator of KIND with these properties."
  (list 'make-designator (intern (symbol-name kind) "KEYWORD")
        (sfi-impl::properties-form properties)))

(defmacro an (kind &rest properties)
  (list* 'a kind properties))

(defmacro all (kind &rest properties)
  (list 'sfi-impl::%make-designator (intern (symbol-name kind) "KEYWORD")
        (sfi-impl::properties-form properties) :all))

(defun make-designator (kind properties &optional parent)
  (let ((designator (sfi-impl::%make-designator kind properties :a)))
    (when parent (equate parent designator))
    designator))

;;; Registries. A table is the value of a function, as the Prolog engine's rule table is:
;;; functions live in the image, not in any state, and registrations happen while loading.

(defun sfi-impl::register-entry (table key entry)
  "Make the function TABLE return its alist with ENTRY under KEY (first, replacing an
older entry of KEY); KEY."
  (let ((entries (acons key entry (remove key (funcall table) :key #'car))))
    (sfi-impl::%defun table (lambda () entries))
    key))

;;; Resolving location designators. CRAM runs the registered generators and validation
;;; functions of a location designator; here resolving any designator is desig:reference, a
;;; reasoning subroutine of the worst case (default.toml): registrations are kept, not run.

(defun sfi-impl::location-generators ()
  "((function priority documentation) ...), newest first."
  '())

(defun sfi-impl::location-validation-functions ()
  "((function priority documentation) ...), newest first."
  '())

(defun sfi-impl::by-priority (table)
  (mapcar #'car (stable-sort (reverse (funcall table)) #'< :key #'second)))

(defmacro register-location-generator (priority function &optional documentation)
  "(register-location-generator priority function [documentation]): FUNCTION (a symbol)
generates the solutions of location designators, smaller priorities first."
  `(sfi-impl::register-entry 'sfi-impl::location-generators ',function
                             (list ,priority ,documentation)))

(defmacro register-location-validation-function (priority function &optional documentation)
  "(register-location-validation-function priority function [documentation]): FUNCTION (a
symbol) accepts or rejects the solutions of location designators."
  `(sfi-impl::register-entry 'sfi-impl::location-validation-functions ',function
                             (list ,priority ,documentation)))

(defun list-location-generators ()
  (sfi-impl::by-priority 'sfi-impl::location-generators))

(defun list-location-validation-functions ()
  (sfi-impl::by-priority 'sfi-impl::location-validation-functions))

(defvar *filter-functions* '()
  "The solution filters of WITH-DESIGNATOR-SOLUTION-FILTER, innermost first.")

(defmacro with-designator-solution-filter (filter &body body)
  "(with-designator-solution-filter filter body...): BODY with FILTER (a function of a
solution) among the filters of location solutions."
  `(let ((*filter-functions* (cons ,filter *filter-functions*)))
     ,@body))

;;; Designator classes and properties

;;; CRAM's designator classes, with the real DESIGNATOR's slots, so that a defclass over them
;;; (a test's own designator class) is an ordinary standard class. The model's designators are
;;; native values that belong to these classes (install_designator_classes in runtime.py);
;;; their readers are the native functions above, so the slots name no readers here.
(defclass designator ()
  ((timestamp :initform nil) (description :initarg :description)
   (parent :initarg :parent :initform nil) (successor :initform nil) (effective :initform nil)
   (data :initform nil) (lock :initform nil) (quantifier :initform :a)))

(defclass action-designator (designator) ())
(defclass motion-designator (designator) ())
(defclass location-designator (designator) ())
(defclass object-designator (designator) ())
(defclass human-designator (designator) ())

(defun sfi-impl::designator-classes ()
  "((type . class-name) ...): the classes registered for designator types, newest first."
  '())

(defmacro register-designator-class (type class-name)
  "(register-designator-class type class-name): designators of TYPE are of class
CLASS-NAME in CRAM; here every designator is the model's own."
  `(sfi-impl::register-entry 'sfi-impl::designator-classes ',type ',class-name))

(defmacro with-desig-props ((&rest properties) designator &body body)
  "(with-desig-props (property...) designator body...): BODY with each PROPERTY bound to
the designator's value of the property of that name (a keyword), or NIL."
  (let ((value (gensym "DESIGNATOR")))
    `(let* ((,value ,designator)
            ,@(mapcar (lambda (property)
                        `(,property (desig-prop-value ,value
                                                      ,(intern (symbol-name property)
                                                               "KEYWORD"))))
                      properties))
       ,@body)))
