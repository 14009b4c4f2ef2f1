;;;; Reading: the reader variables and the macros over the reading primitives
;;;; (src/cram_sfi/machine/reading.py). Read in COMMON-LISP-USER.

(in-package :common-lisp-user)

(defvar *readtable* (sfi-impl::standard-readtable-copy))
(defvar *read-base* 10)
(defvar *read-default-float-format* 'single-float)
(defvar *read-eval* t)
(defvar *read-suppress* nil)
;; The plan gets no terminal input: reading from *standard-input* meets the end of file.
(defvar *standard-input* (make-string-input-stream ""))

(defun sfi-impl::call-collecting-values (function &rest arguments)
  "The values of FUNCTION called on ARGUMENTS, as a list (for the reader's hooks)."
  (multiple-value-list (apply function arguments)))

(defun sfi-impl::call-with-read-suppress (function &rest arguments)
  "FUNCTION called on ARGUMENTS with *read-suppress* true (a reader macro in a skipped form)."
  (let ((*read-suppress* t))
    (apply function arguments)))

(defun (setf readtable-case) (mode readtable)
  (sfi-impl::set-readtable-case readtable mode))

(defmacro with-input-from-string ((var string &key index (start 0) end) &body body)
  (let ((declarations (loop while (and (consp (car body)) (eq (caar body) 'declare))
                            collect (pop body))))
    `(let ((,var (make-string-input-stream ,string ,start ,end)))
       ,@declarations
       (multiple-value-prog1 (progn ,@body)
         ,@(when index
             `((setf ,index (sfi-impl::string-input-stream-position ,var))))))))

;; The user, asked a question, may answer either way: the exploration forks over the answer.
;; The question is checked as FORMAT reads it, and not shown.
(defun y-or-n-p (&optional format-control &rest arguments)
  (when format-control (apply #'format nil format-control arguments))
  (if (sfi:sym-bool "Y-OR-N-P") t nil))

(defun yes-or-no-p (&optional format-control &rest arguments)
  (when format-control (apply #'format nil format-control arguments))
  (if (sfi:sym-bool "YES-OR-NO-P") t nil))
