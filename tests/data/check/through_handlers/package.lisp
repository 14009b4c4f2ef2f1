;;; Plans whose handlers only count failures, and so decline them.

(defpackage :through-handlers-plans
  (:use :common-lisp)
  (:export #:place-cup #:serve-cup #:*failures*))
