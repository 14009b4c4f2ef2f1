;;;; CRAM's process modules (cram-process-modules) and projection (cram-projection). A
;;;; process module runs the motions of a robot in its own thread; here performing a motion
;;;; designator is the model's atomic action (R21, the [motions] of the model), so a process
;;;; module's body is compiled (its definition is checked) and kept, but never run.
;;;; Projection runs a plan in a simulated world; here a plan is analysed under the worst
;;;; case whatever the environment, so a projection environment runs its body as it is.

(defpackage :cram-process-modules
  (:nicknames :cpm)
  (:use :common-lisp)
  (:export #:process-module #:abstract-process-module #:asynchronous-process-module
           #:def-process-module #:def-asynchronous-process-module #:register-process-module
           #:get-process-module-names #:with-process-modules-running
           #:with-process-module-aliases #:with-process-module-registered-running
           #:pm-execute #:pm-execute-matching #:matching-process-module
           #:available-process-module #:projection-running))

(in-package :cram-process-modules)

(defclass abstract-process-module () ())
(defclass process-module (abstract-process-module) ())
(defclass asynchronous-process-module (abstract-process-module) ())

(defun sfi-impl::process-modules ()
  "((name . body-function-or-nil) ...): the process modules defined, newest first."
  '())

(defun register-process-module (name)
  (unless (assoc name (sfi-impl::process-modules))
    (sfi-impl::register-entry 'sfi-impl::process-modules name nil))
  name)

(defun get-process-module-names ()
  (reverse (mapcar #'car (sfi-impl::process-modules))))

(defmacro def-process-module (name (designator) &body body)
  "(def-process-module name (designator) body...): a process module whose BODY would run a
motion DESIGNATOR; performing a motion is the model's atomic action instead."
  `(progn
     (defclass ,name (process-module) ())
     (sfi-impl::register-entry 'sfi-impl::process-modules ',name
                               (lambda (,designator) (block nil ,@body)))))

(defmacro def-asynchronous-process-module (name direct-slots &rest options)
  "(def-asynchronous-process-module name slots option...): a process module class."
  `(progn
     (defclass ,name (asynchronous-process-module) ,direct-slots ,@options)
     (register-process-module ',name)))

(defmacro with-process-modules-running ((&rest process-modules) &body body)
  "(with-process-modules-running (name-or-(alias name)...) body...): BODY; the motions it
performs are the model's atomic actions whichever process modules run."
  (declare (ignore process-modules))
  `(progn ,@body))

(defmacro with-process-module-aliases ((&rest aliases) &body body)
  "(with-process-module-aliases ((alias name)...) body...): BODY."
  (declare (ignore aliases))
  `(progn ,@body))

(defmacro with-process-module-registered-running ((name instance) &body body)
  "(with-process-module-registered-running (name instance) body...): BODY."
  `(progn ,name ,instance ,@body))

(defun pm-execute (name designator &rest designators)
  "Perform the motion DESIGNATOR (and DESIGNATORS) on process module NAME: the model's
atomic actions, whichever process module it is."
  (declare (ignore name))
  (let ((result (exe:perform designator)))
    (dolist (each designators result)
      (exe:perform each))))

(defun pm-execute-matching (designator)
  "Perform DESIGNATOR on the process module that matches it: the model's atomic action."
  (exe:perform designator))

(defpackage :cram-projection
  (:nicknames :proj)
  (:use :common-lisp)
  (:export #:define-projection-environment #:define-special-projection-variable
           #:with-projection-environment #:*projection-environment*
           #:with-partially-ordered-clock-disabled))

(in-package :cram-projection)

(defvar *projection-environment* nil
  "The projection environment a body runs in (none here: see WITH-PROJECTION-ENVIRONMENT).")

(defun sfi-impl::projection-environments ()
  "((name) ...): the projection environments defined, newest first."
  '())

(defmacro define-projection-environment (name &key special-variable-initializers
                                                   process-module-definitions startup
                                                   shutdown)
  "(define-projection-environment name &key ...): a projection environment; its
variables, process modules, startup and shutdown belong to the simulation, which is not run."
  (declare (ignore special-variable-initializers process-module-definitions startup
                   shutdown))
  `(sfi-impl::register-entry 'sfi-impl::projection-environments ',name nil))

(defmacro define-special-projection-variable (name initializer)
  "(define-special-projection-variable name initializer): NAME is a special variable that
projection binds to INITIALIZER's value (not here: bodies run as they are)."
  (declare (ignore initializer))
  `(defvar ,name))

(defmacro with-projection-environment (name &body body)
  "(with-projection-environment name body...): BODY, analysed under the worst case as any
plan is, with *PROJECTION-ENVIRONMENT* bound to NAME."
  `(let ((*projection-environment* ',name))
     ,@body))

(defmacro with-partially-ordered-clock-disabled (clock &body body)
  "(with-partially-ordered-clock-disabled clock body...): BODY (no projection clock)."
  `(progn ,clock ,@body))
