;;;; Runs the differential cases of tests/test_expander_*.py: each run's forms are read and
;;;; evaluated in a fresh package using COMMON-LISP, and its outcome printed between markers.

(defpackage #:sfi-expander-test
  (:use #:cl)
  (:export #:run-case #:report-macros))
(in-package #:sfi-expander-test)

;;; SIMPLE-TYPE-ERROR counts as TYPE-ERROR: SBCL signals either for the same mistake.
(defparameter *standard-conditions*
  '(type-error unbound-variable undefined-function unbound-slot cell-error
    division-by-zero arithmetic-error control-error program-error simple-error error))

(defun condition-name (condition)
  "The case's own condition class, else the first standard class the condition belongs to."
  (let ((name (class-name (class-of condition))))
    (if (eq (symbol-package name) *package*)
        name
        (find-if (lambda (type) (typep condition type)) *standard-conditions*))))

(defun describe-condition (condition)
  "Type-errors with datum and expected type; simple errors with their message."
  (let ((name (condition-name condition)))
    (cond ((typep condition 'type-error)
           (format nil "~s ~s ~s" name (type-error-datum condition)
                   (type-error-expected-type condition)))
          ((eq name 'simple-error) (format nil "~s ~s" name (princ-to-string condition)))
          (t (format nil "~s" name)))))

(defun evaluate-all (text)
  "The values of the last form in TEXT, as printed text."
  (let ((values '()))
    (with-input-from-string (in text)
      (loop for form = (read in nil in)
            until (eq form in)
            do (setf values (multiple-value-list (eval form)))))
    (format nil "VALUES ~s" values)))

(defvar *runs* 0)

(defun run-case (name text)
  (let* ((*package* (make-package (format nil "SFI-CASE-~d" (incf *runs*)) :use '(#:cl)))
         (*print-pretty* nil)
         (output (make-string-output-stream))
         (outcome (handler-case
                      (let ((*standard-output* output))
                        (handler-bind ((warning #'muffle-warning))
                          (sb-ext:with-timeout 10 (evaluate-all text))))
                    (sb-ext:timeout () "TIMEOUT")
                    (storage-condition () "STORAGE-CONDITION")
                    (error (condition) (format nil "ERROR ~a" (describe-condition condition))))))
    (format t "~&@@CASE ~a~%~a~%@@OUTPUT ~s~%@@END~%" name outcome
            (get-output-stream-string output))))

(defun report-macros (names)
  "Prints which of the COMMON-LISP symbols NAMES are macros or special operators."
  (format t "~&@@MACROS~{ ~a~}~%"
          (remove-if-not (lambda (name)
                           (let ((symbol (find-symbol name '#:cl)))
                             (or (macro-function symbol) (special-operator-p symbol))))
                         names)))
