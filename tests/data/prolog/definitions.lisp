;;;; The rules and data the Prolog cases (queries.txt) use; loaded, in this package, both by
;;;; cram-sfi and by SBCL with CRAM's real cram-prolog (record.lisp).

(defpackage :prolog-cases
  (:use :common-lisp :cram-prolog))

(in-package :prolog-cases)

(def-fact-group colours (colour)
  (<- (colour red))
  (<- (colour green)))

(def-fact-group cuts (first-of classify pick either)
  ;; A cut commits the goals before it and the predicate's remaining rules.
  (<- (first-of ?x) (member ?x (1 2 3)) (cut))
  (<- (first-of 99))
  (<- (classify ?x small) (< ?x 10) (cut))
  (<- (classify ?x big))
  (<- (pick ?x) (colour ?x) (cut))
  (<- (pick blue))
  ;; A cut after an OR commits its alternatives too.
  (<- (either ?x) (or (equal ?x 1) (equal ?x 2)) (cut))
  (<- (either 3)))

(defclass thing ()
  ((size :initarg :size)))

(defvar *answer* 42)
(defvar *scratch* nil)
