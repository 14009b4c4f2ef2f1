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
           #:current-designator #:first-desig #:effective))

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
