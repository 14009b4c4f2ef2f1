;;;; sbcl_driver.lisp -- run every conformance case under SBCL and print its outcome.
;;;;
;;;; Usage: sbcl --script sbcl_driver.lisp CASES-DIR
;;;;
;;;; Each *.lisp file in CASES-DIR (in name order) holds cases; a case starts at a line
;;;; ";;; case: NAME" and runs to the next such line.  The forms of a case are read and
;;;; evaluated one at a time in a fresh package that uses only COMMON-LISP.  The outcome
;;;; is that of the last form, or of the first form that signals a serious condition:
;;;;
;;;;   NAME <TAB> value: <prin1 of the primary value>
;;;;   NAME <TAB> condition: <PACKAGE:CLASS, normalised as below>
;;;;
;;;; Backslash, tab and newline in an outcome are written as \\, \t and \n.

(defpackage :conformance-driver
  (:use :common-lisp))

(in-package :conformance-driver)

(defparameter *condition-order*
  '(division-by-zero floating-point-overflow arithmetic-error
    unbound-variable undefined-function unbound-slot cell-error
    type-error control-error program-error package-error
    simple-error error simple-warning warning simple-condition condition)
  "Standard condition types, most specific first; a condition is reported as the first it is of.")

(defun condition-outcome (condition case-package)
  "The reported name of CONDITION: user-defined classes keep their name, others are normalised."
  (let ((name (class-name (class-of condition))))
    (if (eq (symbol-package name) case-package)
        (format nil "condition: COMMON-LISP-USER:~A" (symbol-name name))
        (format nil "condition: COMMON-LISP:~A"
                (symbol-name (find-if (lambda (type) (typep condition type))
                                      *condition-order*))))))

(defun escape (string)
  "STRING with backslash, tab and newline escaped, so that it fits on one TSV line."
  (with-output-to-string (out)
    (loop for char across string
          do (case char
               (#\\ (write-string "\\\\" out))
               (#\Tab (write-string "\\t" out))
               (#\Newline (write-string "\\n" out))
               (t (write-char char out))))))

(defun run-case (source case-package)
  "Read and evaluate the forms of SOURCE in CASE-PACKAGE; return the outcome line."
  (with-standard-io-syntax
    (let ((*package* case-package)
          (*print-readably* nil)
          (*print-pretty* nil)
          (*standard-output* (make-broadcast-stream))
          (*error-output* (make-broadcast-stream))
          (*trace-output* (make-broadcast-stream)))
      (handler-case
          (handler-bind ((warning #'muffle-warning))
            (with-input-from-string (in source)
              (let ((eof (list :eof))
                    (value nil))
                (loop for form = (read in nil eof)
                      until (eq form eof)
                      do (setf value (eval form)))
                (format nil "value: ~A" (escape (prin1-to-string value))))))
        (serious-condition (condition)
          (condition-outcome condition case-package))))))

(defun header-name (line)
  "The case name if LINE is a case header, else NIL."
  (let ((prefix ";;; case:"))
    (when (and (>= (length line) (length prefix))
               (string= prefix line :end2 (length prefix)))
      (string-trim " " (subseq line (length prefix))))))

(defun file-cases (path)
  "The cases of the file at PATH, as a list of (name . source)."
  (let ((cases '()))
    (with-open-file (in path :external-format :utf-8)
      (loop for line = (read-line in nil)
            while line
            do (let ((name (header-name line)))
                 (cond (name (push (cons name (list line)) cases))
                       (cases (push line (cdr (first cases))))))))
    (mapcar (lambda (case)
              (cons (car case)
                    (format nil "~{~A~%~}" (reverse (cdr case)))))
            (reverse cases))))

(defun as-directory (name)
  "The directory pathname named by NAME, with or without a trailing slash."
  (truename (if (char= #\/ (char name (1- (length name))))
                name
                (concatenate 'string name "/"))))

(defun main (cases-dir)
  (let ((files (sort (directory (merge-pathnames "*.lisp" (as-directory cases-dir)))
                     #'string< :key #'namestring))
        (counter 0))
    (dolist (file files)
      (loop for (name . source) in (file-cases file)
            do (let ((case-package (make-package (format nil "CONFORMANCE-CASE-~D"
                                                         (incf counter))
                                                 :use '("COMMON-LISP"))))
                 (format t "~A~C~A~%" name #\Tab (run-case source case-package))
                 (finish-output))))))

(main (or (second sb-ext:*posix-argv*)
          (error "usage: sbcl --script sbcl_driver.lisp CASES-DIR")))
