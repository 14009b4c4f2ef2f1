;;;; Restarts, over the machine's core: a restart is a structure in a list of clusters bound
;;;; dynamically (sfi-impl::*restart-clusters*, innermost first); invoking one is a non-local
;;;; exit (GO) to its RESTART-CASE, or a call of its RESTART-BIND function. WARN, CERROR,
;;;; BREAK and INVOKE-DEBUGGER are defined here, over them.

(defpackage :sfi-impl-restarts (:use :common-lisp))

(in-package :sfi-impl-restarts)

(defvar sfi-impl::*restart-clusters* '())

(defvar *break-on-signals* nil)

(defvar *debugger-hook* nil)

(defstruct (restart (:constructor make-restart
                        (name function &key report-function interactive-function
                                            (test-function (constantly t))))
                    (:copier nil)
                    (:predicate restartp))
  name function report-function interactive-function test-function (conditions '()))

(defun applicable-p (restart condition)
  "CLHS 9.1.4.2.4: with a condition, only restarts associated with it or with none."
  (and (or (null condition)
           (null (restart-conditions restart))
           (member condition (restart-conditions restart)))
       (funcall (restart-test-function restart) condition)))

(defun compute-restarts (&optional condition)
  (let ((result '()))
    (dolist (cluster sfi-impl::*restart-clusters* (nreverse result))
      (dolist (restart cluster)
        (when (applicable-p restart condition)
          (push restart result))))))

(defun find-restart (identifier &optional condition)
  (dolist (cluster sfi-impl::*restart-clusters* nil)
    (dolist (restart cluster)
      (when (and (if (restartp identifier)
                     (eq restart identifier)
                     (eq (restart-name restart) identifier))
                 (applicable-p restart condition))
        (return-from find-restart restart)))))

(defun active-restart (identifier &optional condition)
  (or (find-restart identifier condition)
      (error 'control-error :format-control "The restart ~S is not active."
                            :format-arguments (list identifier))))

(defun invoke-restart (restart &rest arguments)
  (apply (restart-function (active-restart restart)) arguments))

(defun invoke-restart-interactively (restart)
  (let* ((active (active-restart restart))
         (interactive (restart-interactive-function active)))
    (apply (restart-function active) (if interactive (funcall interactive) '()))))

(defmacro restart-bind (bindings &body body)
  `(let ((sfi-impl::*restart-clusters*
           (cons (list ,@(mapcar (lambda (binding)
                                   (destructuring-bind (name function &rest options) binding
                                     `(make-restart ',name ,function ,@options)))
                                 bindings))
                 sfi-impl::*restart-clusters*)))
     ,@body))

(defmacro with-condition-restarts (condition-form restarts-form &body body)
  (let ((condition (gensym "CONDITION")) (restarts (gensym "RESTARTS")))
    `(let ((,condition ,condition-form) (,restarts ,restarts-form))
       (unwind-protect
            (progn (dolist (restart ,restarts) (push ,condition (restart-conditions restart)))
                   ,@body)
         (dolist (restart ,restarts)
           (setf (restart-conditions restart)
                 (remove ,condition (restart-conditions restart) :count 1)))))))

;;; RESTART-CASE

(defun clause-options (body)
  "The :report, :interactive and :test options at the start of a clause body, as
RESTART-BIND options, and the rest of the body."
  (let ((options '()))
    (loop
      (let ((key (first body)))
        (unless (and (member key '(:report :interactive :test)) (rest body))
          (return (values (nreverse options) body)))
        (let ((value (second body)))
          (setq body (cddr body))
          (cond ((and (eq key :report) (stringp value))
                 (push :report-function options)
                 (push `(lambda (stream) (write-string ,value stream)) options))
                (t
                 (push (ecase key
                         (:report :report-function)
                         (:interactive :interactive-function)
                         (:test :test-function))
                       options)
                 (push `(function ,value) options))))))))

(defun signalling-form (form env)
  "FORM, or when it is a call of SIGNAL, ERROR, CERROR or WARN, that call with the
restarts of the innermost cluster associated with its condition (CLHS 5.3 RESTART-CASE)."
  (let ((expansion (macroexpand form env)))
    (if (and (consp expansion) (member (first expansion) '(signal error cerror warn)))
        (let* ((operator (first expansion))
               (continue-format (when (eq operator 'cerror) (list (second expansion))))
               (datum-and-arguments (if (eq operator 'cerror) (cddr expansion) (rest expansion)))
               (condition (gensym "CONDITION")))
          `(let ((,condition (sfi-impl::coerce-condition
                              ,(first datum-and-arguments) (list ,@(rest datum-and-arguments))
                              ',(case operator
                                  (signal 'simple-condition)
                                  (warn 'simple-warning)
                                  (t 'simple-error)))))
             (with-condition-restarts ,condition (first sfi-impl::*restart-clusters*)
               (,operator ,@continue-format ,condition))))
        form)))

(defmacro restart-case (form &rest clauses &environment env)
  (let ((block (gensym "RESTART-CASE")) (arguments (gensym "ARGUMENTS"))
        (bindings '()) (bodies '()))
    (dolist (clause clauses)
      (destructuring-bind (name lambda-list &rest body) clause
        (multiple-value-bind (options forms) (clause-options body)
          (let ((tag (gensym (symbol-name name))) (rest (gensym "REST")))
            (push `(,name (lambda (&rest ,rest) (setq ,arguments ,rest) (go ,tag)) ,@options)
                  bindings)
            (push `(,tag (return-from ,block (apply (lambda ,lambda-list ,@forms) ,arguments)))
                  bodies)))))
    `(block ,block
       (let ((,arguments '()))
         (tagbody
            (restart-bind ,(nreverse bindings)
              (return-from ,block ,(signalling-form form env)))
            ,@(apply #'append (nreverse bodies)))))))

(defmacro with-simple-restart ((name format-control &rest format-arguments) &body forms)
  `(restart-case (progn ,@forms)
     (,name ()
       :report (lambda (stream) (format stream ,format-control ,@format-arguments))
       (values nil t))))

;;; The standard restart functions

(defun abort (&optional condition)
  (invoke-restart (active-restart 'abort condition)))

(defun muffle-warning (&optional condition)
  (invoke-restart (active-restart 'muffle-warning condition)))

(defun continue (&optional condition)
  (let ((restart (find-restart 'continue condition)))
    (when restart (invoke-restart restart))))

(defun store-value (value &optional condition)
  (let ((restart (find-restart 'store-value condition)))
    (when restart (invoke-restart restart value))))

(defun use-value (value &optional condition)
  (let ((restart (find-restart 'use-value condition)))
    (when restart (invoke-restart restart value))))

;;; Signalling with restarts

(defun sfi-impl::coerce-condition (datum arguments default-type)
  "The condition ERROR, SIGNAL, WARN and CERROR signal for DATUM and ARGUMENTS (CLHS 9.1.2.1)."
  (cond ((typep datum 'condition) datum)
        ((symbolp datum) (apply #'make-condition datum arguments))
        ((stringp datum)
         (make-condition default-type :format-control datum :format-arguments arguments))
        (t (error 'type-error :datum datum :expected-type '(or condition symbol string)))))

(defun warn (datum &rest arguments)
  "Signals the warning with a MUFFLE-WARNING restart; not muffled, it is not printed (the
machine has no error output)."
  (let ((condition (sfi-impl::coerce-condition datum arguments 'simple-warning)))
    (unless (typep condition 'warning)
      (error 'type-error :datum condition :expected-type 'warning))
    (restart-case (signal condition)
      (muffle-warning () :report "Skip warning." nil))
    nil))

(defun cerror (continue-format-control datum &rest arguments)
  (let ((condition (sfi-impl::coerce-condition datum arguments 'simple-error)))
    (with-simple-restart (continue "~?" continue-format-control arguments)
      (error condition))
    nil))

(defun invoke-debugger (condition)
  "The debugger hook, if any, then the debugger: for cram-sfi, the condition escapes."
  (let ((hook *debugger-hook*))
    (when hook
      (let ((*debugger-hook* nil))
        (funcall hook condition hook))))
  (sfi-impl::%enter-debugger condition))

(defun break (&optional (format-control "Break") &rest format-arguments)
  (with-simple-restart (continue "Return from BREAK.")
    (let ((*debugger-hook* nil))
      (invoke-debugger (make-condition 'simple-condition :format-control format-control
                                                         :format-arguments format-arguments))))
  nil)
