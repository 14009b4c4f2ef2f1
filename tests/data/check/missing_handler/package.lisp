;;; A plan that handles navigation failures but not perception failures.

(defpackage :missing-handler-plans
  (:use :common-lisp)
  (:export #:find-cup))
