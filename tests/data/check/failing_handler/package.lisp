;;; Plans whose handlers signal failures of their own.

(defpackage :failing-handler-plans
  (:use :common-lisp)
  (:export #:grasp-cup #:search-cup))
