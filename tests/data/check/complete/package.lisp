;;; Plans whose failure handling is complete: nothing can escape them.

(defpackage :complete-plans
  (:use :common-lisp)
  (:export #:go-safely #:look-around))
