;;;; CRAM's Prolog: fact groups are collected as data (rules for action groundings, R20).

(defpackage :cram-prolog
  (:nicknames :prolog)
  (:use :common-lisp)
  (:export #:def-fact-group #:<- #:prolog #:fail #:lisp-fun #:lisp-pred #:once #:true))

(defpackage :cram-utilities
  (:nicknames :cut)
  (:use :common-lisp)
  (:export #:var-value #:lazy-car #:lazy-cdr #:force-ll #:is-var))

(in-package :cram-prolog)

(defmacro def-fact-group (name (&rest predicates) &body rules)
  "Record the rules of a fact group (by name: a later definition replaces it)."
  `(sfi-impl::%def-fact-group ',name ',predicates ',rules))
