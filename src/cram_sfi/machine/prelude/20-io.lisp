;;;; Streams and printing: the standard streams and the printer variables with SBCL's initial
;;;; values, and the macros over the stream functions.

(in-package :common-lisp-user)

;;; SBCL's arrangement: the fd-streams *stdin*, *stdout* and *stderr*, and synonym streams
;;; to them (the terminal's output is the program's output, see docs/semantics.md).
(defvar sfi-impl::*stdin* (sfi-impl::%standard-stream :input))
(defvar sfi-impl::*stdout* (sfi-impl::%standard-stream :output))
(defvar sfi-impl::*stderr* (sfi-impl::%standard-stream :error))
(defvar *standard-output* (make-synonym-stream 'sfi-impl::*stdout*))
(defvar *error-output* (make-synonym-stream 'sfi-impl::*stderr*))
(defvar *trace-output* (make-synonym-stream '*standard-output*))
(defvar *terminal-io* (make-two-way-stream (make-synonym-stream 'sfi-impl::*stdin*)
                                           (make-synonym-stream 'sfi-impl::*stdout*)))
(defvar *debug-io* (make-synonym-stream '*terminal-io*))
(defvar *query-io* (make-synonym-stream '*terminal-io*))

(defvar *print-array* t)
(defvar *print-base* 10)
(defvar *print-case* :upcase)
(defvar *print-circle* nil)
(defvar *print-escape* t)
(defvar *print-gensym* t)
(defvar *print-length* nil)
(defvar *print-level* nil)
(defvar *print-lines* nil)
(defvar *print-miser-width* nil)
(defvar *print-pprint-dispatch* (copy-pprint-dispatch nil))
(defvar *print-pretty* nil)
(defvar *print-radix* nil)
(defvar *print-readably* nil)
(defvar *print-right-margin* nil)

(defun (setf concatenated-stream-streams) (streams stream)
  (sfi-impl::set-concatenated-stream-streams streams stream))

(defmacro with-output-to-string ((var &optional string &rest keys) &body body)
  "The text BODY writes to VAR, a string output stream."
  (declare (ignore keys))
  (when string
    (error "WITH-OUTPUT-TO-STRING into a given string is not supported"))
  `(let ((,var (make-string-output-stream)))
     ,@body
     (get-output-stream-string ,var)))

(defmacro with-open-stream ((var stream) &body body)
  (multiple-value-bind (declarations forms) (sfi-impl::split-body body)
    `(let ((,var ,stream))
       ,@declarations
       (unwind-protect (progn ,@forms) (close ,var)))))

(defmacro with-standard-io-syntax (&body body)
  "BODY with the printer and reader variables at their standard values."
  `(progv '(*package* *print-array* *print-base* *print-case* *print-circle* *print-escape*
            *print-gensym* *print-length* *print-level* *print-lines* *print-miser-width*
            *print-pprint-dispatch* *print-pretty* *print-radix* *print-readably*
            *print-right-margin* *read-base* *read-default-float-format* *read-eval*
            *read-suppress*)
       (list (find-package "COMMON-LISP-USER") t 10 :upcase nil t t nil nil nil nil
             (copy-pprint-dispatch nil) nil nil t nil 10 'single-float t nil)
     ,@body))

;;; The pretty printer's logical blocks, written out on one line: the prefix, what the body
;;; writes (the conditional newlines, indentation and tabs it asks for do nothing), the
;;; suffix. PPRINT-POP and PPRINT-EXIT-IF-LIST-EXHAUSTED are local macros of the body.
(defmacro pprint-logical-block ((stream-symbol object &key (prefix "") per-line-prefix
                                                           (suffix ""))
                                &body body)
  (let ((var (case stream-symbol ((nil) '*standard-output*) ((t) '*terminal-io*)
                   (t stream-symbol)))
        (list (gensym "LIST")) (count (gensym "COUNT")) (block (gensym "BLOCK"))
        (pop (gensym "POP")) (exit (gensym "EXIT")))
    `(let ((,list ,object))
       (if (not (listp ,list))
           (write ,list :stream ,var)
           (let ((,count 0))
             (write-string ,(or per-line-prefix prefix) ,var)
             (block ,block
               (flet ((,pop ()
                        (cond ((not (listp ,list))
                               (write-string ". " ,var)
                               (write ,list :stream ,var)
                               (return-from ,block))
                              ((and ,list *print-length* (>= ,count *print-length*))
                               (write-string "..." ,var)
                               (return-from ,block))
                              (t (setq ,count (+ ,count 1))
                                 (pop ,list))))
                      (,exit ()
                        (when (null ,list) (return-from ,block))))
                 (declare (ignorable (function ,pop) (function ,exit)))
                 (macrolet ((pprint-pop () '(,pop))
                            (pprint-exit-if-list-exhausted () '(,exit)))
                   ,@body)))
             (write-string ,suffix ,var)
             nil)))))

(defmacro pprint-pop ()
  (error "PPRINT-POP must be used inside PPRINT-LOGICAL-BLOCK"))

(defmacro pprint-exit-if-list-exhausted ()
  (error "PPRINT-EXIT-IF-LIST-EXHAUSTED must be used inside PPRINT-LOGICAL-BLOCK"))

(defun sfi-impl::%standard-pprint (stream object)
  (let ((*print-pretty* t)) (write object :stream stream)))

(defun pprint-dispatch (object &optional (table *print-pprint-dispatch*))
  "The function of the highest-priority entry of TABLE for OBJECT's type, and T; else the
standard printer's, and whether the standard table has an entry (conses)."
  (dolist (entry (sfi-impl::%pprint-entries table)
                 (values #'sfi-impl::%standard-pprint (consp object)))
    (when (typep object (first entry))
      (return (values (second entry) t)))))

(defmacro formatter (control)
  "A function of (stream &rest arguments) that FORMATs CONTROL, returning the unused
arguments; FORMAT takes it as its control."
  `(sfi-impl::%make-formatter ,control))

(defmacro print-unreadable-object ((object stream &key type identity) &body body)
  "#<, the object's type when TYPE, what BODY writes, its identity when IDENTITY (a number of
the machine's where SBCL writes an address), >; as SBCL spaces them."
  (let ((value (gensym "OBJECT")) (out (gensym "STREAM")))
    `(let ((,value ,object) (,out (sfi-impl::%output-stream ,stream)))
       (when *print-readably*
         (error 'print-not-readable :object ,value))
       (write-string "#<" ,out)
       ,@(when type `((prin1 (type-of ,value) ,out) (write-char #\Space ,out)))
       ,@body
       ,@(when identity
           `(,@(when body `((write-char #\Space ,out)))
             (format ,out "{~X}" (sfi-impl::%identity ,value))))
       (write-char #\> ,out)
       nil)))
