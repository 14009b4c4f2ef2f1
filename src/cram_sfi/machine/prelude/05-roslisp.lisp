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
