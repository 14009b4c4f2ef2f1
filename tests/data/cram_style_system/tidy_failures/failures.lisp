(in-package :tidy-failures)

;;; Every failure of the tidy-up plans is a high-level failure: callers that handle
;;; common-fail:high-level-failure see them all.

(define-condition tidy-failure (common-fail:high-level-failure)
  ((action :initarg :action :initform nil :reader failed-action))
  (:report (lambda (condition stream)
             (format stream "tidying up failed while ~(~a~): ~a"
                     (failed-action condition) (common-fail:description condition)))))

;;; Two parents: a plan that handles CRAM's object-unfetchable handles this one too.
(define-condition object-not-graspable (tidy-failure common-fail:object-unfetchable)
  ((object :initarg :object :initform nil :reader failure-object)
   (arm :initarg :arm :initform :right :reader failure-arm))
  (:documentation "Reaching for or grasping the object failed.")
  (:report "the object could not be grasped"))

(define-condition placement-failed (tidy-failure common-fail:object-undeliverable)
  ((location :initarg :location :initform nil :reader failure-location)))

(define-condition nothing-found (tidy-failure common-fail:object-nowhere-to-be-found) ())

(define-condition retries-exhausted (tidy-failure)
  ((attempts :initarg :attempts :initform 0 :reader attempts))
  (:report (lambda (condition stream)
             (format stream "gave up after ~d attempts" (attempts condition)))))
