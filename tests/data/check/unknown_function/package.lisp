;;; A plan that calls a function no loaded file defines.

(defpackage :unknown-function-plans
  (:use :common-lisp)
  (:export #:go-planned))
