(in-package :fd-fail)

;;; High-level failures: the plans turn low-level failures they cannot recover from
;;; into one of these.

(define-condition object-unreachable (common-fail:high-level-failure)
  ((object :initarg :object :initform nil :reader unreachable-object))
  (:documentation "The object was found, but the robot cannot get it into its gripper."))

(define-condition delivery-failed (common-fail:high-level-failure)
  ((target :initarg :target :initform nil))
  (:report (lambda (condition stream)
             (format stream "Could not deliver to ~a." (slot-value condition 'target)))))

;; Two parents: a failed hand-over is a failed delivery and a plain plan failure.
(define-condition hand-over-failed (delivery-failed cpl:simple-plan-failure) ())
