;;;; The CRAM Planning Language over the machine's Common Lisp core (docs/semantics.md states
;;;; its rules). Failure handling is handler-bind, retries are tagbody/go, tasks hide their
;;;; callers' handlers: the semantics come out by construction.

(defpackage :cram-language
  (:nicknames :cpl :cpl-impl :cram-language-implementation)
  (:use :common-lisp)
  (:shadow #:sleep)
  (:export #:plan-failure #:simple-plan-failure #:composite-failure #:composite-failures
           #:fail #:with-failure-handling #:retry #:with-retry-counters #:do-retry
           #:reset-counter #:get-counter #:def-cram-function #:def-top-level-cram-function
           #:top-level #:named-top-level #:seq #:par #:pursue #:try-in-order #:try-all
           #:with-tags #:sleep #:*debug-on-lisp-errors* #:def-plan #:def-top-level-plan
           #:def-plan-macro #:define-task-variable #:def-cpl-parameter #:without-scheduling
           #:with-scheduling #:retry-after-suspension #:on-suspension #:with-task-suspended
           #:with-task-tree-node #:try-each-in-order #:par-loop #:partial-order
           #:fluent #:make-fluent #:value #:peek-value #:pulse #:wait-for #:whenever
           #:fl-funcall #:fl-apply #:pulsed #:fl-pulsed #:fl-value-changed))

(in-package :cram-language)

;;; R7: failures

(define-condition plan-failure (serious-condition) ())

(define-condition simple-plan-failure (simple-condition plan-failure) ())

(define-condition composite-failure (plan-failure)
  ((failures :initarg :failures :initform nil :reader composite-failures)))

(defvar *debug-on-lisp-errors* t
  "R14: when true, a Lisp error (not a plan failure) leaving a task escapes at once.")

;;; R8: fail

(defun make-failure (arguments)
  (let ((datum (first arguments)))
    (cond ((null arguments)
           (make-condition 'simple-plan-failure :format-control "Plan failure."
                                                :format-arguments nil))
          ((stringp datum)
           (make-condition 'simple-plan-failure :format-control datum
                                                :format-arguments (rest arguments)))
          ((typep datum 'condition) datum)
          ((and (symbolp datum) (subtypep datum 'condition))
           (apply #'make-condition datum (rest arguments)))
          (t (error "CPL:FAIL: ~s is neither a condition, a condition type nor a format string"
                    datum)))))

(defun fail (&rest arguments)
  "Signal a plan failure; it never returns (a task's outermost handler always exits)."
  (error (make-failure arguments)))

;;; R13-R16: tasks

(defun sfi-impl::call-as-task (name thunk)
  "Run THUNK as a child task: the caller's handlers are invisible inside; a plan failure
that leaves it unwinds the child completely and is then signalled again at the call site."
  (let ((failure nil))
    (block task
      (return-from sfi-impl::call-as-task
        (sfi-impl::%in-new-task
         name
         (lambda ()
           (handler-bind ((plan-failure (lambda (condition)
                                          (setq failure condition)
                                          (return-from task)))
                          (error (lambda (condition)
                                   (if *debug-on-lisp-errors*
                                       (invoke-debugger condition)
                                       (progn (setq failure condition)
                                              (return-from task))))))
             (funcall thunk))))))
    (error failure)))

(defun sfi-impl::split-body (body)
  "Docstring and declarations of BODY (as a list of forms) and the rest."
  (let ((declarations '()))
    (when (and (stringp (first body)) (rest body))
      (setq body (rest body)))
    (loop while (and (consp (first body)) (eq (car (first body)) 'declare))
          do (push (pop body) declarations))
    (values (nreverse declarations) body)))

(defmacro def-cram-function (name lambda-list &body body)
  "R13: a function whose call runs its body as a child task."
  (multiple-value-bind (declarations forms) (sfi-impl::split-body body)
    `(defun ,name ,lambda-list
       ,@declarations
       (sfi-impl::call-as-task ',name (lambda () ,@forms)))))

(defmacro def-plan (name lambda-list &body body)
  `(def-cram-function ,name ,lambda-list ,@body))

(defmacro top-level (&body body)
  "R16: run BODY as the root task."
  `(sfi-impl::call-as-task nil (lambda () ,@body)))

(defmacro named-top-level ((&key name) &body body)
  `(sfi-impl::call-as-task ',name (lambda () ,@body)))

(defmacro def-top-level-cram-function (name lambda-list &body body)
  (multiple-value-bind (declarations forms) (sfi-impl::split-body body)
    `(defun ,name ,lambda-list
       ,@declarations
       (top-level (sfi-impl::call-as-task ',name (lambda () ,@forms))))))

(defmacro def-top-level-plan (name lambda-list &body body)
  `(def-top-level-cram-function ,name ,lambda-list ,@body))

;;; R9-R11: with-failure-handling

(defun sfi-impl::clause-bindings (clauses handler-variables)
  "One handler-bind binding per type; an (or a b) clause gives one binding per type (R10)."
  (loop for clause in clauses
        for variable in handler-variables
        for type = (first clause)
        append (if (and (consp type) (eq (first type) 'or))
                   (mapcar (lambda (each) (list each variable)) (rest type))
                   (list (list type variable)))))

(defun sfi-impl::check-clause (clause)
  (unless (and (consp clause) (consp (rest clause)) (listp (second clause))
               (<= (length (second clause)) 1))
    (error "CPL:WITH-FAILURE-HANDLING: malformed clause ~s, expected (type (variable) body...)"
           clause)))

(defmacro with-failure-handling (clauses &body body)
  "R9: (block nil), a retry tag, and one handler-bind cluster of the clauses in order."
  (unless (listp clauses)
    (error "CPL:WITH-FAILURE-HANDLING: expected a list of clauses, got ~s" clauses))
  (mapc #'sfi-impl::check-clause clauses)
  (let ((retry-tag (gensym "RETRY"))
        (handler-variables (mapcar (lambda (clause) (declare (ignore clause)) (gensym "HANDLER"))
                                   clauses)))
    `(block nil
       (tagbody
          ,retry-tag
          (return
            (let ,(loop for clause in clauses
                        for variable in handler-variables
                        collect (let ((parameter (or (first (second clause)) (gensym "FAILURE"))))
                                  `(,variable
                                    (flet ((retry () (go ,retry-tag)))
                                      (declare (ignorable (function retry)))
                                      ,(sfi-impl::%with-position
                                        `(lambda (,parameter)
                                           (declare (ignorable ,parameter))
                                           ,@(cddr clause))
                                        clause)))))
              (handler-bind ,(sfi-impl::clause-bindings clauses handler-variables)
                ,@body)))))))

(defun retry ()
  (error "CPL:RETRY is only allowed inside a handler clause of CPL:WITH-FAILURE-HANDLING"))

;;; R12: retry counters

(defmacro sfi-impl::%retry-counters ()
  "Expands (through the lexical environment) to the counters visible here."
  nil)

(defun sfi-impl::counter-variable (name kind)
  "The hidden variable of a retry counter (a gensym's name is unique: it needs no package)."
  (let ((package (symbol-package name)))
    (intern (concatenate 'string kind "-" (if package (package-name package) "#") "::"
                         (symbol-name name))
            "SFI-IMPL")))

(defun sfi-impl::visible-counters (environment)
  (macroexpand-1 '(sfi-impl::%retry-counters) environment))

(defun sfi-impl::check-counter (name environment form)
  (unless (member name (sfi-impl::visible-counters environment))
    (error "~s: there is no retry counter named ~s here (use CPL:WITH-RETRY-COUNTERS)"
           form name)))

(defmacro with-retry-counters (definitions &body body &environment environment)
  "R12: one hidden counter per name, with its initial value, for BODY."
  (let ((names (mapcar (lambda (definition)
                         (unless (and (consp definition) (symbolp (first definition))
                                      (consp (rest definition)))
                           (error "CPL:WITH-RETRY-COUNTERS: malformed counter ~s, expected ~
                                   (name initial-value)" definition))
                         (first definition))
                       definitions)))
    `(let* ,(loop for (name initial) in definitions
                  append `((,(sfi-impl::counter-variable name "INITIAL") ,initial)
                           (,(sfi-impl::counter-variable name "COUNTER")
                            ,(sfi-impl::counter-variable name "INITIAL"))))
       (macrolet ((sfi-impl::%retry-counters ()
                    '(,@names ,@(sfi-impl::visible-counters environment))))
         ,@body))))

(defmacro do-retry (name &body body &environment environment)
  "(when (> counter 0) (decf counter) body...)"
  (sfi-impl::check-counter name environment 'do-retry)
  (let ((counter (sfi-impl::counter-variable name "COUNTER")))
    `(when (> ,counter 0)
       (setq ,counter (- ,counter 1))
       ,@body)))

(defmacro reset-counter (name &environment environment)
  (sfi-impl::check-counter name environment 'reset-counter)
  `(setq ,(sfi-impl::counter-variable name "COUNTER")
         ,(sfi-impl::counter-variable name "INITIAL")))

(defmacro get-counter (name &environment environment)
  (sfi-impl::check-counter name environment 'get-counter)
  (sfi-impl::counter-variable name "COUNTER"))

;;; R17: composing plans

(defmacro seq (&body body)
  `(progn ,@body))

(defun sfi-impl::run-capturing-failure (thunk)
  "Run THUNK as a task; (values :value v) or (values :failure condition)."
  (block run
    (handler-bind ((plan-failure (lambda (condition)
                                   (return-from run (values :failure condition)))))
      (values :value (sfi-impl::call-as-task nil thunk)))))

(defun sfi-impl::run-all (thunks)
  "The (kind . value) outcome of every child, run to its end in order (see par)."
  (mapcar (lambda (thunk)
            (multiple-value-bind (kind value) (sfi-impl::run-capturing-failure thunk)
              (cons kind value)))
          thunks))

(defun sfi-impl::par (thunks)
  "Every child runs; if any fails, par fails with one failure, any of those that occurred:
the one deliberate abstraction of concurrency (which child fails first is timing)."
  (let* ((outcomes (sfi-impl::run-all thunks))
         (failures (loop for (kind . value) in outcomes
                         when (eq kind :failure) collect value)))
    (if failures
        (error (sfi-impl::%choose failures))
        (cdr (first outcomes)))))

(defmacro par (&body forms)
  `(sfi-impl::par (list ,@(mapcar (lambda (form) `(lambda () ,form)) forms))))

(defun sfi-impl::pursue (thunks)
  "Ends when the first child ends; any child may be the first."
  (when thunks
    (sfi-impl::call-as-task nil (sfi-impl::%choose thunks))))

(defmacro pursue (&body forms)
  `(sfi-impl::pursue (list ,@(mapcar (lambda (form) `(lambda () ,form)) forms))))

(defun sfi-impl::try-in-order (thunks)
  (let ((failures '()))
    (dolist (thunk thunks)
      (multiple-value-bind (kind value) (sfi-impl::run-capturing-failure thunk)
        (if (eq kind :value)
            (return-from sfi-impl::try-in-order value)
            (push value failures))))
    (error 'composite-failure :failures (nreverse failures))))

(defmacro try-in-order (&body forms)
  `(sfi-impl::try-in-order (list ,@(mapcar (lambda (form) `(lambda () ,form)) forms))))

(defun sfi-impl::try-all (thunks)
  (let* ((outcomes (sfi-impl::run-all thunks))
         (success (find :value outcomes :key #'car)))
    (if success
        (cdr success)
        (error 'composite-failure :failures (mapcar #'cdr outcomes)))))

(defmacro try-all (&body forms)
  `(sfi-impl::try-all (list ,@(mapcar (lambda (form) `(lambda () ,form)) forms))))

(defun sfi-impl::strip-tags (form)
  "(:tag name body...) -> (progn body...), anywhere in FORM."
  (cond ((atom form) form)
        ((and (eq (first form) :tag) (consp (rest form)))
         `(progn ,@(mapcar #'sfi-impl::strip-tags (cddr form))))
        ((eq (first form) 'quote) form)
        (t (let ((result '()) (rest form))
             (loop while (consp rest)
                   do (push (sfi-impl::strip-tags (pop rest)) result))
             (nreconc result rest)))))

(defmacro with-tags (&body body)
  `(progn ,@(mapcar #'sfi-impl::strip-tags body)))

(defun sleep (seconds)
  (declare (ignore seconds))
  nil)

;;; The rest of CPL's API. Tasks run one at a time here and nothing suspends them: what
;;; only another task or a suspension could do does not happen, and a wait ends (worst case:
;;; whatever a plan waits for may come at any time).

(defmacro def-plan-macro (name lambda-list &body body)
  "(def-plan-macro name lambda-list body...): a macro of plan code (CRAM records it in the
task tree; there is none here)."
  `(defmacro ,name ,lambda-list ,@body))

(defmacro define-task-variable (name &optional (global-value nil global-value-p)
                                       (documentation nil) &key type init-function
                                                                ignore-package-locks)
  "(define-task-variable name [global-value [documentation]] &key ...): a special variable
(CRAM binds it afresh in every task; here assignments are seen by the caller too)."
  (declare (ignore type init-function ignore-package-locks))
  (if global-value-p
      `(defvar ,name ,global-value ,@(when documentation (list documentation)))
      `(defvar ,name)))

(defmacro def-cpl-parameter (name &optional value documentation)
  "(def-cpl-parameter name [value [documentation]]): a global variable (a fluent in CRAM,
read and set as a variable)."
  `(defparameter ,name ,value ,@(when documentation (list documentation))))

(defmacro without-scheduling (&body body)
  `(progn ,@body))

(defmacro with-scheduling (&body body)
  `(progn ,@body))

(defmacro retry-after-suspension (&body body)
  "(retry-after-suspension body...): BODY, run again after a suspension; nothing suspends."
  `(progn ,@body))

(defmacro on-suspension (when-suspended &body body)
  "(on-suspension when-suspended body...): BODY; WHEN-SUSPENDED would run at a suspension."
  (declare (ignore when-suspended))
  `(progn ,@body))

(defmacro with-task-suspended ((task &key reason) &body body)
  "(with-task-suspended (task &key reason) body...): BODY while TASK waits."
  `(progn ,task ,reason ,@body))

(defmacro with-task-tree-node ((&key path-part name sexp lambda-list parameters
                                     log-parameters log-pattern)
                               &body body)
  "(with-task-tree-node (&key path-part ...) body...): BODY under a node of the task tree,
which is not kept here."
  (declare (ignore name sexp lambda-list log-parameters log-pattern))
  `(progn ,path-part ,parameters ,@body))

(defun sfi-impl::try-each-in-order (function list)
  (let ((failures '()))
    (dolist (element list)
      (handler-case (return-from sfi-impl::try-each-in-order (funcall function element))
        (plan-failure (failure) (push failure failures))))
    (error 'composite-failure :failures (nreverse failures))))

(defmacro try-each-in-order ((variable list) &body body)
  "(try-each-in-order (variable list) body...): BODY for each element of LIST in turn until
it returns; a composite failure of all their failures when every one fails."
  `(sfi-impl::try-each-in-order (lambda (,variable) ,@body) ,list))

(defmacro par-loop ((variable list) &body body)
  "(par-loop (variable list) body...): BODY for each element of LIST, in parallel (PAR)."
  `(sfi-impl::par (mapcar (lambda (,variable) (lambda () ,@body)) ,list)))

(defmacro partial-order ((&body steps) &body orderings)
  "(partial-order (step...) (:order before after)...): the steps in PAR, which already
lets any child fail; the orderings are not enforced."
  (declare (ignore orderings))
  `(par ,@steps))

;;; Fluents: a fluent holds a value that other tasks may change. Here no other task runs,
;;; so a fluent is a cell; a fluent network is computed once, from the values it is made of.

(defstruct (fluent (:constructor %make-fluent (name value)))
  name value)

(defun make-fluent (&key name value allow-tracing max-tracing-freq)
  (declare (ignore allow-tracing max-tracing-freq))
  (%make-fluent name value))

(defun value (object)
  "The value of a fluent; any other object is its own value."
  (if (fluent-p object) (fluent-value object) object))

(defun (setf value) (new-value fluent)
  (setf (fluent-value fluent) new-value))

(defun peek-value (object)
  (value object))

(defun pulse (fluent)
  (declare (ignore fluent))
  nil)

(defun wait-for (fluent &key timeout wait-status)
  "The wait ends: with a TIMEOUT, by the fluent becoming true (T) or by the timeout (NIL),
either; without, by the fluent becoming true."
  (declare (ignore fluent wait-status))
  (if timeout (sfi-impl::%choose '(t nil)) t))

(defmacro whenever ((fluent &key (wait-status :waiting)) &body body)
  "(whenever (fluent &key wait-status) body...): BODY each time FLUENT is true or pulsed,
until BODY returns from the implicit block NIL."
  `(block nil
     (let ((fluent ,fluent))
       (loop (wait-for fluent :wait-status ,wait-status)
             ,@body))))

(defun fl-funcall (function &rest arguments)
  "A fluent whose value is FUNCTION of the values of ARGUMENTS."
  (%make-fluent nil (apply function (mapcar #'value arguments))))

(defun fl-apply (function argument &rest arguments)
  (apply #'fl-funcall function (apply #'list* argument arguments)))

(defun pulsed (fluent &key handle-missed-pulses)
  (declare (ignore handle-missed-pulses))
  (fl-funcall #'identity fluent))

(defun fl-pulsed (fluent &key handle-missed-pulses)
  (pulsed fluent :handle-missed-pulses handle-missed-pulses))

(defun fl-value-changed (fluent &key test key)
  (declare (ignore test key))
  (fl-funcall #'identity fluent))

