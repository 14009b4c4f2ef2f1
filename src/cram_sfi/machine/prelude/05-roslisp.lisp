;;;; Logging as plans do it: roslisp's ros-info & co. are macros whose first argument is a
;;;; logger name (not evaluated). Messages go to the program's output and cannot fail.

(defpackage :roslisp
  (:use :common-lisp)
  (:export #:ros-info #:ros-warn #:ros-error #:ros-debug #:ros-fatal))

(in-package :roslisp)

(defun sfi-impl::log-message (level logger control &rest arguments)
  (format t "[~a] ~(~a~): ~?~%" level logger control arguments)
  nil)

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
