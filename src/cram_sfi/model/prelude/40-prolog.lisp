;;;; CRAM's Prolog: its packages, and fact groups (the rules of action groundings, R20).
;;;; The engine that runs the rules is in 45-prolog-engine.lisp.

(defpackage :cram-prolog
  (:nicknames :prolog)
  (:use :common-lisp)
  (:export #:def-fact-group #:<- #:prolog #:fail #:lisp-fun #:lisp-pred #:lisp-type #:once
           #:true #:-> #:bound #:ground #:findall #:forall #:==))

(defpackage :cram-utilities
  (:nicknames :cut)
  (:use :common-lisp)
  (:export #:var-value #:lazy-car #:lazy-cdr #:force-ll #:lazy-mapcar #:lazy-elt #:is-var))

(defpackage :cram-designator-specification
  (:nicknames :spec)
  (:use :common-lisp)
  (:export #:property))

(in-package :cram-prolog)

;;; The rule table. It is kept as the value of functions, not of special variables: functions
;;; live in the image, shared by every state, so the table is not part of any state (nor of
;;; its fingerprint). Fact groups are defined while loading, before exploration forks.

(defun sfi-impl::fact-group-table ()
  "((fact-group-name . rules) ...), in the order the fact groups were first defined."
  '())

(defun sfi-impl::rule-index ()
  "((predicate . rules) ...): the rules of every predicate, in fact-group then rule order.
Action and motion groundings are always defined: no rule means no grounding."
  '((desig:action-grounding) (desig:motion-grounding)))

(defun rule-form-p (form)
  "(<- head goal...), whatever package <- was read in."
  (and (consp form) (symbolp (car form)) (string= (symbol-name (car form)) "<-")
       (consp (cdr form)) (consp (second form))))

(defun replace-fact-group (table name rules)
  "TABLE with fact group NAME holding RULES: a later definition replaces an earlier one in
its place, a new one goes last."
  (if (assoc name table)
      (mapcar (lambda (entry) (if (eq (car entry) name) (cons name rules) entry)) table)
      (append table (list (cons name rules)))))

(defun adjoin-all (known items)
  "KNOWN, then each symbol of ITEMS not yet among them, in order."
  (dolist (item items known)
    (when (and (symbolp item) (not (member item known)))
      (setf known (append known (list item))))))

(defun rules-of (predicate table)
  "The rules (head goal...) of PREDICATE in TABLE, in fact-group then rule order."
  (loop for group in table
        append (loop for rule in (cdr group)
                     when (eq (car (second rule)) predicate)
                       collect (cdr rule))))

(defun index-rules (table declared)
  "The rule index of TABLE, with an entry for every DECLARED predicate (rules or not)."
  (let ((heads (loop for group in table
                     append (mapcar (lambda (rule) (car (second rule))) (cdr group)))))
    (mapcar (lambda (predicate) (cons predicate (rules-of predicate table)))
            (adjoin-all declared heads))))

(defun sfi-impl::register-fact-group (name predicates rules)
  "Make the rules of fact group NAME the ones the engine uses (see def-fact-group).
The predicates a fact group declares are defined from then on, even with no rule."
  (let* ((table (replace-fact-group (sfi-impl::fact-group-table) name
                                    (remove-if-not #'rule-form-p rules)))
         (declared (adjoin-all (mapcar #'car (sfi-impl::rule-index)) predicates))
         (index (index-rules table declared)))
    (sfi-impl::%defun 'sfi-impl::fact-group-table (lambda () table))
    (sfi-impl::%defun 'sfi-impl::rule-index (lambda () index))
    name))

(defmacro def-fact-group (name (&rest predicates) &body rules)
  "Define the rules of a fact group (by name: a later definition replaces it)."
  `(progn (sfi-impl::%def-fact-group ',name ',predicates ',rules)
          (sfi-impl::register-fact-group ',name ',predicates ',rules)))
