;;; Plans whose handler clauses fall off their end.

(defpackage :falling-through-plans
  (:use :common-lisp)
  (:export #:go-to-table #:shrug))
