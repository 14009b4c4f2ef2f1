;;;; Logging as plans do it: roslisp's ros-info & co. are macros whose first argument is a
;;;; logger name (not evaluated). The message goes to the ROS log, which nothing in the plan
;;;; reads: sfi-impl::log-message (a builtin) only checks it as FORMAT would.

(defpackage :roslisp
  (:use :common-lisp)
  (:export #:ros-info #:ros-warn #:ros-error #:ros-debug #:ros-fatal))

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
