;;;; SFI-IMPL for SBCL: the internal functions the standard macros' expansions call, so that the
;;;; expansions run under SBCL in the differential tests. Our own code, written from the
;;;; docstring of cram_sfi/expander/places.py. The functional helpers return fresh structure.

(defpackage #:sfi-impl (:use #:cl))
(in-package #:sfi-impl)

(defun puthash (key table value)
  (setf (gethash key table) value))

(defun set-slot-value (object slot-name value)
  (setf (slot-value object slot-name) value))

(defun the-cons (object)
  (if (consp object) object (error 'type-error :datum object :expected-type 'cons)))

(defun with-car (cons new)
  (cons new (cdr (the-cons cons))))

(defun with-cdr (cons new)
  (cons (car (the-cons cons)) new))

(defun with-nthcdr (list new n)
  (if (zerop n)
      new
      (with-cdr list (with-nthcdr (cdr list) new (1- n)))))

(defun with-nth (list new n)
  (with-nthcdr list (with-car (nthcdr n list) new) n))

(defun with-getf (plist new indicator)
  (cond ((endp plist) (list indicator new))
        ((eq (car plist) indicator) (list* indicator new (cddr plist)))
        ((get-properties (cddr plist) (list indicator))
         (list* (car plist) (cadr plist) (with-getf (cddr plist) new indicator)))
        (t (list* indicator new plist))))

(defun with-elt (sequence new index)
  (let ((copy (copy-seq sequence)))
    (setf (elt copy index) new)
    copy))

(defun with-aref (array new &rest subscripts)
  (let ((copy (copy-seq array)))
    (setf (apply #'aref copy subscripts) new)
    copy))

(defun hash-table-pairs (table)
  (let ((pairs '()))
    (maphash (lambda (key value) (push (cons key value) pairs)) table)
    (nreverse pairs)))

;;; Backquote templates that survive as data (nested backquotes) are evaluated by SBCL when the
;;; data is later used as code: this small expander makes them run (no vectors, no sharing).

(defmacro quasiquote (template)
  (template-form template 1))

(defun template-form (template depth)
  (cond ((atom template) (list 'quote template))
        ((eq (car template) 'quasiquote)
         (list 'list ''quasiquote (template-form (cadr template) (1+ depth))))
        ((member (car template) '(unquote unquote-splicing))
         (if (= depth 1)
             (cadr template)
             (list 'list (list 'quote (car template)) (template-form (cadr template) (1- depth)))))
        (t (list 'append (element-form (car template) depth)
                 (template-form (cdr template) depth)))))

(defun element-form (element depth)
  (if (and (consp element) (eq (car element) 'unquote-splicing) (= depth 1))
      (cadr element)
      (list 'list (template-form element depth))))
