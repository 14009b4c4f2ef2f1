;;;; Logging as plans do it: roslisp's ros-info & co. are macros whose first argument is a
;;;; logger name (not evaluated). The message goes to the ROS log, which nothing in the plan
;;;; reads: sfi-impl::log-message (a builtin) only checks it as FORMAT would.

(defpackage :roslisp
  (:use :common-lisp)
  (:export #:ros-info #:ros-warn #:ros-error #:ros-debug #:ros-fatal
           #:make-message #:make-msg #:make-request #:make-response #:with-fields
           #:msg-slot-value #:loop-at-most-every #:with-ros-node))

(in-package :roslisp)

(defmacro ros-info (logger control &rest arguments)
  `(sfi-impl::log-message "INFO" ',logger ,control ,@arguments))

(defmacro ros-warn (logger control &rest arguments)
  `(sfi-impl::log-message "WARN" ',logger ,control ,@arguments))

(defmacro ros-error (logger control &rest arguments)
  `(sfi-impl::log-message "ERROR" ',logger ,control ,@arguments))

(defmacro ros-debug (logger control &rest arguments)
  `(sfi-impl::log-message "DEBUG" ',logger ,control ,@arguments))

(defmacro ros-fatal (logger control &rest arguments)
  `(sfi-impl::log-message "FATAL" ',logger ,control ,@arguments))

;;;; Messages. A message the plan makes keeps the fields it was given; any other field, and
;;;; every field of a message that came from ROS (an unknown value), is any value: a fresh
;;;; symbolic value at each read.

(defstruct (message (:constructor %make-message (type fields)))
  type fields)

(defun sfi-impl::field-path (field)
  "A field, FIELD or (FIELD PARENT...) as roslisp writes it, as a list of names."
  (mapcar #'string (if (listp field) field (list field))))

(defun sfi-impl::message-fields (arguments)
  "((path . value) ...) of the alternating FIELD VALUE of ARGUMENTS."
  (loop for (field value) on arguments by #'cddr
        collect (cons (sfi-impl::field-path field) value)))

(defun sfi-impl::make-message (type &rest arguments)
  (%make-message type (sfi-impl::message-fields arguments)))

(defun msg-slot-value (message field)
  "The value of FIELD of MESSAGE (any value when the plan did not set it)."
  (let ((entry (and (not (sfi:symbolic-p message)) (message-p message)
                    (assoc (sfi-impl::field-path field) (message-fields message)
                           :test #'equal))))
    (if entry (cdr entry) (sfi:sym-value (format nil "~{~a~^.~}" (sfi-impl::field-path field))))))

(defun sfi-impl::message-arguments (arguments)
  "ARGUMENTS, alternating field and value form, with each field quoted."
  (loop for (field value) on arguments by #'cddr
        append (list (list 'quote field) value)))

(defmacro make-message (type &rest fields-and-values)
  "(make-message type field value ...): a message of TYPE (\"package/Type\") with these
fields, each a name or (name parent...)."
  `(sfi-impl::make-message ,type ,@(sfi-impl::message-arguments fields-and-values)))

(defmacro make-msg (type &rest fields-and-values)
  `(make-message ,type ,@fields-and-values))

(defmacro make-request (service-type &rest fields-and-values)
  `(make-message ,service-type ,@fields-and-values))

(defmacro make-response (service-type &rest fields-and-values)
  `(make-message ,service-type ,@fields-and-values))

(defmacro with-fields ((&rest bindings) message &body body)
  "(with-fields (name-or-(variable field)...) message body...): BODY with each variable
bound to its field of MESSAGE."
  (let ((value (gensym "MESSAGE")))
    `(let* ((,value ,message)
            ,@(mapcar (lambda (binding)
                        (if (consp binding)
                            `(,(first binding) (msg-slot-value ,value ',(second binding)))
                            `(,binding (msg-slot-value ,value ',binding))))
                      bindings))
       ,@body)))

(defmacro loop-at-most-every (period &body body)
  "(loop-at-most-every period body...): BODY again and again (at most every PERIOD
seconds), until it exits."
  `(progn ,period (loop ,@body)))

(defmacro with-ros-node ((name &rest options) &body body)
  "(with-ros-node (name option...) body...): BODY (no node starts)."
  (declare (ignore name options))
  `(progn ,@body))

;;;; roslisp-utilities: CRAM's systems register what to do when the ROS node starts and
;;;; stops (advertising topics, making action clients). No node ever starts here, so the
;;;; functions are registered (ROS-INIT-FUNCTIONS lists them) and never called.

(defpackage :roslisp-utilities
  (:use :common-lisp)
  (:export #:register-ros-init-function #:register-ros-cleanup-function
           #:ros-init-functions #:ros-cleanup-functions))

(in-package :roslisp-utilities)

(defun ros-init-functions ()
  "The registered init functions, in order of registration."
  '())

(defun ros-cleanup-functions ()
  "The registered cleanup functions, in order of registration."
  '())

(defun sfi-impl::register-ros-function (table name)
  (let ((names (append (remove name (funcall table)) (list name))))
    (sfi-impl::%defun table (lambda () names))
    name))

(defmacro register-ros-init-function (name)
  "(register-ros-init-function name): call the function NAME when the ROS node starts."
  `(sfi-impl::register-ros-function 'ros-init-functions ',name))

(defmacro register-ros-cleanup-function (name)
  "(register-ros-cleanup-function name): call the function NAME when the ROS node stops."
  `(sfi-impl::register-ros-function 'ros-cleanup-functions ',name))
