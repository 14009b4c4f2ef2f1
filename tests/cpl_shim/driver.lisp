;;;; driver.lisp -- run CPL programs under SBCL with the shim and print each one's outcome.
;;;;
;;;; Usage: sbcl --script driver.lisp PROGRAMS-FILE [compile]
;;;;
;;;; PROGRAMS-FILE holds programs, each starting at a line ";;; program: NAME" and running to
;;;; the next such line.  The shim (cpl-shim.lisp, next to this file) is loaded once; each
;;;; program is read and evaluated form by form in a fresh package that uses only
;;;; COMMON-LISP, as cram-sfi evaluates it in CL-USER.  One line per program:
;;;;
;;;;   NAME <TAB> value: <prin1 of the last form's value>
;;;;   NAME <TAB> condition: <PACKAGE:NAME of the class of the condition that escaped>
;;;;
;;;; A condition escapes when no handler takes it (found by an outermost handler-bind, at
;;;; the signal point, before anything unwinds) or when it is a Lisp error leaving a task
;;;; (R14).  Classes the program defines are reported in COMMON-LISP-USER.  Backslash, tab
;;;; and newline in an outcome are written as \\, \t and \n.
;;;;
;;;; Programs run in SBCL's interpreter (sb-eval), which is twenty times faster here than
;;;; compiling them; with the argument "compile" they are compiled, as a cross-check.

(load (merge-pathnames "cpl-shim.lisp" *load-truename*))

(defpackage :cpl-shim-driver
  (:use :common-lisp))

(in-package :cpl-shim-driver)

(defun condition-outcome (condition program-package)
  (let* ((name (class-name (class-of condition)))
         (package (symbol-package name)))
    (format nil "condition: ~A:~A"
            (if (eq package program-package) "COMMON-LISP-USER" (package-name package))
            (symbol-name name))))

(defun escape (string)
  (with-output-to-string (out)
    (loop for char across string
          do (case char
               (#\\ (write-string "\\\\" out))
               (#\Tab (write-string "\\t" out))
               (#\Newline (write-string "\\n" out))
               (t (write-char char out))))))

(defun evaluate-forms (source)
  "The value of the last form of SOURCE, each form read and evaluated in turn."
  (with-input-from-string (in source)
    (let ((eof (list :eof))
          (value nil))
      (loop for form = (read in nil eof)
            until (eq form eof)
            do (setf value (eval form)))
      value)))

(defun run-program (source program-package)
  "The outcome line of the program SOURCE, evaluated in PROGRAM-PACKAGE."
  (with-standard-io-syntax
    (let* ((*package* program-package)
           (*print-readably* nil)
           (*print-pretty* nil)
           (*standard-output* (make-broadcast-stream))
           (*error-output* (make-broadcast-stream))
           (*trace-output* (make-broadcast-stream))
           (tag (list :escape))
           (cpl-impl::*escape-tag* tag)
           (cpl-impl::*escaped* nil)
           (value nil))
      (catch tag
        (handler-bind ((warning #'muffle-warning)
                       (serious-condition #'cpl-impl::escape))
          (setf value (evaluate-forms source))))
      (if cpl-impl::*escaped*
          (condition-outcome cpl-impl::*escaped* program-package)
          (format nil "value: ~A" (escape (prin1-to-string value)))))))

(defun header-name (line)
  (let ((prefix ";;; program:"))
    (when (and (>= (length line) (length prefix))
               (string= prefix line :end2 (length prefix)))
      (string-trim " " (subseq line (length prefix))))))

(defun read-programs (path)
  "The programs in the file at PATH, as a list of (name . source)."
  (let ((programs '()))
    (with-open-file (in path :external-format :utf-8)
      (loop for line = (read-line in nil)
            while line
            do (let ((name (header-name line)))
                 (cond (name (push (list name) programs))
                       (programs (push line (cdr (first programs))))))))
    (mapcar (lambda (program)
              (cons (car program) (format nil "~{~A~%~}" (reverse (cdr program)))))
            (reverse programs))))

(defun main (path)
  (loop for (name . source) in (read-programs path)
        for counter from 1
        do (let ((package (make-package (format nil "CPL-PROGRAM-~D" counter)
                                        :use '("COMMON-LISP"))))
             (format t "~A~C~A~%" name #\Tab (run-program source package))
             (finish-output)
             (delete-package package))))

(setf sb-ext:*evaluator-mode*
      (if (equal (third sb-ext:*posix-argv*) "compile") :compile :interpret))

(main (or (second sb-ext:*posix-argv*)
          (error "usage: sbcl --script driver.lisp PROGRAMS-FILE [compile]")))
