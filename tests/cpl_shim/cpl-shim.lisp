;;;; cpl-shim.lisp -- a small CPL-compatible shim for SBCL, written from shared/CPL.md.
;;;;
;;;; Enough of the CRAM Planning Language to run generated plans concretely under SBCL and
;;;; compare them with cram-sfi: failures (R7, R8), with-failure-handling (R9-R11), retry
;;;; counters (R12), and tasks (R13, R14) emulated in one thread with handler-bind and a block.
;;;; It is not CRAM's code, and only as faithful as CPL.md: par, pursue and friends are absent.

(defpackage :cram-language
  (:use :common-lisp)
  (:nicknames :cpl :cpl-impl)
  (:shadow #:sleep)
  (:export #:plan-failure #:simple-plan-failure #:composite-failure #:composite-failures
           #:fail #:with-failure-handling #:retry
           #:with-retry-counters #:do-retry #:reset-counter #:get-counter
           #:def-cram-function #:def-top-level-cram-function #:top-level #:seq #:sleep
           #:*debug-on-lisp-errors*))

(defpackage :cram-language-retry-counters
  (:use)
  (:documentation "Names of the hidden variables that hold retry counters."))

(in-package :cram-language)

;;; R7: the failure classes

(define-condition plan-failure (serious-condition) ()
  (:documentation "The root of plan failures."))

(define-condition simple-plan-failure (simple-condition plan-failure) ()
  (:report (lambda (condition stream)
             (if (simple-condition-format-control condition)
                 (apply #'format stream (simple-condition-format-control condition)
                        (simple-condition-format-arguments condition))
                 (write-string "Plan failure." stream)))))

(define-condition composite-failure (plan-failure)
  ((failures :initarg :failures :initform '() :reader composite-failures)))

(defvar *debug-on-lisp-errors* t
  "Only T is emulated: a Lisp error leaving a task escapes to the top at once (R14).")

;;; Escapes to the top level (R14).  A driver that binds *ESCAPE-TAG* to a catch tag gets
;;; the escaping error thrown there; the first one escaping wins, in *ESCAPED*, even if a
;;; cleanup run by the throw should exit non-locally elsewhere.  Without a driver, the
;;; debugger is entered, as in CRAM.

(defvar *escape-tag* nil)
(defvar *escaped* nil)

(defun escape (condition)
  (cond ((null *escape-tag*) (invoke-debugger condition))
        (t (unless *escaped* (setf *escaped* condition))
           (throw *escape-tag* condition))))

;;; R8: fail

(defun accepted-initargs (type initargs)
  "INITARGS without the ones the class named TYPE does not declare (they are ignored)."
  (let ((declared (loop for slot in (sb-mop:class-slots (find-class type))
                        append (sb-mop:slot-definition-initargs slot))))
    (loop for (key value) on initargs by #'cddr
          when (member key declared) append (list key value))))

(defun fail (&rest args)
  "Signal a plan failure: (fail), (fail control args...), (fail type initargs...) or
(fail condition).  A condition that is not a plan failure is signalled the same way, with
ERROR; a plan failure never returns, because a task's outermost handler always exits."
  (let ((datum (first args)))
    (error (typecase datum
             (null (make-condition 'simple-plan-failure))
             (string (make-condition 'simple-plan-failure
                                     :format-control datum :format-arguments (rest args)))
             (condition datum)
             (t (apply #'make-condition datum (accepted-initargs datum (rest args))))))))

;;; R9-R11: with-failure-handling

(defmacro retry ()
  "Outside a with-failure-handling clause there is nothing to retry."
  (error "(CPL:RETRY) used outside the handler clauses of CPL:WITH-FAILURE-HANDLING"))

(defun clause-bindings (clause retry-tag)
  "The handler-bind bindings of one clause: one per type of an (or ...) type (R10)."
  (destructuring-bind (type (&optional (var (gensym "FAILURE"))) &body body) clause
    (let ((handler `(lambda (,var)
                      (declare (ignorable ,var))
                      (macrolet ((retry () '(go ,retry-tag)))
                        ,@body))))
      (if (and (consp type) (eq (first type) 'or))
          (mapcar (lambda (subtype) `(,subtype ,handler)) (rest type))
          (list `(,type ,handler))))))

(defmacro with-failure-handling (clauses &body body)
  "From outside in: (block nil), a retry tag, one handler-bind cluster of the clauses in
written order; the body's value is returned through the block."
  (let ((retry-tag (gensym "RETRY")))
    `(block nil
       (tagbody
          ,retry-tag
          (return
            (handler-bind ,(loop for clause in clauses
                                 append (clause-bindings clause retry-tag))
              ,@body))))))

;;; R12: retry counters.  A counter is a cons (current . initial) bound lexically to a
;;; variable whose name only this shim can spell, so nested counters shadow each other.

(defun counter-variable (name)
  (intern (format nil "~A::~A"
                  (if (symbol-package name) (package-name (symbol-package name)) "")
                  (symbol-name name))
          :cram-language-retry-counters))

(defmacro with-retry-counters (specs &body body)
  `(let ,(loop for (name initial) in specs
               collect `(,(counter-variable name)
                         (let ((value ,initial)) (cons value value))))
     ,@body))

(defmacro do-retry (name &body body)
  (let ((counter (counter-variable name)))
    `(when (> (car ,counter) 0)
       (decf (car ,counter))
       ,@body)))

(defmacro reset-counter (name)
  (let ((counter (counter-variable name)))
    `(setf (car ,counter) (cdr ,counter))))

(defmacro get-counter (name)
  `(car ,(counter-variable name)))

;;; R13, R14: tasks

(defun call-as-task (function)
  "Call FUNCTION as a child task.  The task's handlers are the innermost cluster outside
everything the body establishes, so the caller's are never reached: a plan failure leaving
the body unwinds it completely, then is signalled again here, in the caller; a Lisp error
leaving it escapes to the top at once."
  (let ((failure nil))
    (block task
      (handler-bind ((plan-failure (lambda (condition)
                                     (setf failure condition)
                                     (return-from task)))
                     (error #'escape))
        (return-from call-as-task (funcall function))))
    (error failure)))

(defun split-body (body)
  "The docstring and declarations at the head of BODY, and the forms after them."
  (let ((head '()))
    (loop while (or (and (consp (first body)) (eq (first (first body)) 'declare))
                    (and (stringp (first body)) (rest body)))
          do (push (pop body) head))
    (values (nreverse head) body)))

(defmacro def-cram-function (name lambda-list &body body)
  (multiple-value-bind (head forms) (split-body body)
    `(defun ,name ,lambda-list
       ,@head
       (call-as-task (lambda () ,@forms)))))

(defmacro top-level (&body body)
  "The root task: a plan failure leaving it is signalled again as a Lisp error (R16)."
  `(call-as-task (lambda () ,@body)))

(defmacro def-top-level-cram-function (name lambda-list &body body)
  (multiple-value-bind (head forms) (split-body body)
    `(defun ,name ,lambda-list
       ,@head
       (top-level ,@forms))))

;;; R17, the sequential part

(defmacro seq (&body body)
  `(progn ,@body))

(defun sleep (seconds)
  (declare (ignore seconds))
  nil)

;;; Enough of cram-designators for conformance case 7 (R19).

(defpackage :cram-designators
  (:use :common-lisp)
  (:nicknames :desig)
  (:export #:designator-error))

(define-condition cram-designators:designator-error (simple-error) ())
