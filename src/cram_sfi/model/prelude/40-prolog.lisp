;;;; CRAM's Prolog: its packages, and fact groups (the rules of action groundings, R20).
;;;; The engine that runs the rules, and its rule table, are in 45-prolog-engine.lisp.

(defpackage :cram-prolog
  (:nicknames :prolog)
  (:use :common-lisp)
  (:export #:def-fact-group #:<- #:prolog #:def-prolog-handler #:*break-on-lisp-errors*
           ;; the predicates, as CRAM's cram-prolog exports them
           #:and #:or #:not #:-> #:*-> #:cut #:lisp-fun #:lisp-pred #:assert-type #:bound
           #:ground #:true #:fail #:once #:call #:findall #:bagof #:setof #:every #:forall
           #:member #:take #:filter-bindings #:generate-values #:== #:equal #:length
           #:append #:sort #:reduce #:max #:string-concat #:format #:warn #:error
           #:slot-value #:get-slot-value #:instance-of #:lisp-type #:symbol-value
           #:set-symbol-value #:?_ #:< #:> #:<= #:>=))

(defpackage :cram-utilities
  (:nicknames :cut)
  (:use :common-lisp)
  (:export #:var-value #:lazy-car #:lazy-cdr #:force-ll #:lazy-mapcar #:lazy-elt #:is-var
           #:add-bdg))

(defpackage :cram-designator-specification
  (:nicknames :spec)
  (:use :common-lisp)
  (:export #:property))

(in-package :cram-prolog)

(defmacro def-fact-group (name (&rest predicates) &body rules)
  "Define the rules of a fact group (by name: a later definition replaces it). The image
keeps them as written (for the static view of groundings, cram_sfi/model/groundings.py), the
engine's table as rules to run."
  `(progn (sfi-impl::%def-fact-group ',name ',predicates ',rules)
          (sfi-impl::register-fact-group ',name ',predicates ',rules)))

(defmacro <- (head &body goals)
  "(<- head goal...): a rule, only inside DEF-FACT-GROUP (as in CRAM)."
  (declare (ignore head goals))
  `(error "Facts cannot be declared outside fact-groups."))
