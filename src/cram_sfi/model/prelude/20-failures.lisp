;;;; CRAM's failure hierarchy (docs/semantics.md), in CRAM's own package names.

(defpackage :cram-common-failures
  (:nicknames :common-fail)
  (:use :common-lisp :cram-language)
  (:export #:low-level-failure #:high-level-failure #:description
           #:actionlib-action-timed-out
           #:manipulation-low-level-failure #:manipulation-goal-not-reached
           #:manipulation-pose-unreachable
           #:gripper-low-level-failure #:gripper-closed-completely #:gripper-goal-not-reached
           #:torso-low-level-failure #:torso-goal-unreachable #:torso-goal-not-reached
           #:navigation-low-level-failure #:navigation-pose-unreachable
           #:navigation-goal-not-reached #:location
           #:perception-low-level-failure #:perception-object-not-found #:object
           #:ptu-low-level-failure #:ptu-goal-unreachable #:ptu-goal-not-reached
           #:navigation-high-level-failure #:navigation-goal-in-collision
           #:looking-high-level-failure #:object-unreachable #:manipulation-goal-in-collision
           #:object-unfetchable #:object-undeliverable #:object-nowhere-to-be-found
           #:environment-unreachable #:environment-manipulation-impossible))

(in-package :cram-common-failures)

(define-condition low-level-failure (simple-plan-failure)
  ((description :initarg :description :initform nil :reader description)))
(define-condition actionlib-action-timed-out (low-level-failure) ())
(define-condition manipulation-low-level-failure (low-level-failure) ())
(define-condition manipulation-goal-not-reached (manipulation-low-level-failure) ())
(define-condition manipulation-pose-unreachable (manipulation-low-level-failure) ())
(define-condition gripper-low-level-failure (manipulation-low-level-failure) ())
(define-condition gripper-closed-completely (gripper-low-level-failure) ())
(define-condition gripper-goal-not-reached (gripper-low-level-failure) ())
(define-condition torso-low-level-failure (manipulation-low-level-failure) ())
(define-condition torso-goal-unreachable (torso-low-level-failure) ())
(define-condition torso-goal-not-reached (torso-low-level-failure) ())
(define-condition navigation-low-level-failure (low-level-failure)
  ((location :initarg :location :initform nil :reader location)))
(define-condition navigation-pose-unreachable (navigation-low-level-failure) ())
(define-condition navigation-goal-not-reached (navigation-low-level-failure) ())
(define-condition perception-low-level-failure (low-level-failure) ())
(define-condition perception-object-not-found (perception-low-level-failure)
  ((object :initarg :object :initform nil :reader object)))
(define-condition ptu-low-level-failure (low-level-failure) ())
(define-condition ptu-goal-unreachable (ptu-low-level-failure) ())
(define-condition ptu-goal-not-reached (ptu-low-level-failure) ())

(define-condition high-level-failure (simple-plan-failure)
  ((description :initarg :description :initform nil :reader description)))
(define-condition navigation-high-level-failure (high-level-failure) ())
(define-condition navigation-goal-in-collision (navigation-high-level-failure) ())
(define-condition looking-high-level-failure (high-level-failure) ())
(define-condition object-unreachable (high-level-failure) ())
(define-condition manipulation-goal-in-collision (high-level-failure) ())
(define-condition object-unfetchable (high-level-failure) ())
(define-condition object-undeliverable (high-level-failure) ())
(define-condition object-nowhere-to-be-found (high-level-failure) ())
(define-condition environment-unreachable (high-level-failure) ())
(define-condition environment-manipulation-impossible (high-level-failure) ())
