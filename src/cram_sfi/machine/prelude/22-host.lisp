;;;; Files, loading and the host: the variables with SBCL's initial values (where the host
;;;; decides, the stand-ins docs/semantics.md describes), and the functions and macros over
;;;; them.

(in-package :common-lisp-user)

(defvar *features* (sfi-impl::%default-features))
(defvar *modules* '())
(defvar *default-pathname-defaults* (make-pathname))
(defvar *load-pathname* nil)
(defvar *load-truename* nil)
(defvar *compile-file-pathname* nil)
(defvar *compile-file-truename* nil)
(defvar *load-verbose* nil)
(defvar *load-print* nil)
(defvar *compile-verbose* t)
(defvar *compile-print* nil)
(defvar *gensym-counter* 1)
(defvar *macroexpand-hook* 'funcall)

;;; The REPL's variables: no read-eval-print loop runs a plan.
(defvar + nil)
(defvar ++ nil)
(defvar +++ nil)
(defvar * nil)
(defvar ** nil)
(defvar *** nil)
(defvar / nil)
(defvar // nil)
(defvar /// nil)
(defvar - nil)

(defmacro with-open-file ((var filespec &rest options) &body body)
  (multiple-value-bind (declarations forms) (sfi-impl::split-body body)
    `(let ((,var (open ,filespec ,@options)))
       ,@declarations
       (unwind-protect (progn ,@forms)
         (when ,var (close ,var))))))

(defun provide (module-name)
  (setq *modules* (adjoin (string module-name) *modules* :test #'string=))
  t)

(defun require (module-name &optional pathnames)
  "Loads nothing: the systems a plan needs are loaded before it runs."
  (declare (ignore pathnames))
  (string module-name)
  nil)

(defvar sfi-impl::*logical-hosts* '()
  "The logical hosts: an alist from a host's name to its translations.")

(defun logical-pathname-translations (host)
  (let ((entry (assoc (string-upcase (string host)) sfi-impl::*logical-hosts*
                      :test #'string=)))
    (unless entry
      (error 'type-error :datum host :expected-type 'string))
    (cdr entry)))

(defun (setf logical-pathname-translations) (translations host)
  (let ((name (string-upcase (string host))))
    (setq sfi-impl::*logical-hosts*
          (acons name translations
                 (remove name sfi-impl::*logical-hosts* :key #'car :test #'string=)))
    translations))

(defun load-logical-pathname-translations (host)
  "NIL for a defined host; no translations file exists to a plan."
  (if (assoc (string-upcase (string host)) sfi-impl::*logical-hosts* :test #'string=)
      nil
      (error 'file-error :pathname host)))

;;; Questions to the user: any answer (a symbolic boolean), after the prompt.
(defun y-or-n-p (&optional control &rest arguments)
  (when control
    (fresh-line *query-io*)
    (apply #'format *query-io* control arguments)
    (write-string " (y or n) " *query-io*))
  (sfi:sym-bool "Y-OR-N-P"))

(defun yes-or-no-p (&optional control &rest arguments)
  (when control
    (fresh-line *query-io*)
    (apply #'format *query-io* control arguments)
    (write-string " (yes or no) " *query-io*))
  (sfi:sym-bool "YES-OR-NO-P"))

;;; The debugging tools trace and step nothing.
(defmacro trace (&rest names)
  `',names)

(defmacro untrace (&rest names)
  (declare (ignore names))
  t)

(defmacro step (form)
  form)

(defun apropos (string &optional package external-only)
  "Each symbol APROPOS-LIST finds on a line of its own, with its value when it is bound and
(fbound) when it names a function; no values."
  (dolist (symbol (apropos-list string package external-only) (values))
    (fresh-line)
    (prin1 symbol)
    (when (boundp symbol)
      (write-string " = ")
      (prin1 (symbol-value symbol)))
    (when (fboundp symbol)
      (write-string " (fbound)"))))
