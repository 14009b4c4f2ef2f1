(in-package :tidy-pick-place)

(defparameter *default-arm* :right "The arm to use when an action does not say.")

(defvar *side-grasps* t "True: grasp from the side, approaching beside the object.")

(defclass grasp-parameters ()
  ((arm :initarg :arm :reader grasp-arm)
   (grasp :initarg :grasp :initform :top :reader grasp-type)
   (approach-offset :initarg :approach-offset :initform 0.1 :accessor approach-offset))
  (:documentation "How to grasp an object."))

(defclass side-grasp-parameters (grasp-parameters)
  ((approach-offset :initform 0.05)))

(defgeneric approach-pose (parameters object-pose)
  (:documentation "The pose to move the tool to before grasping at OBJECT-POSE."))

(defmethod approach-pose ((parameters grasp-parameters) object-pose)
  (cram-tf:translate-pose object-pose :z-offset (approach-offset parameters)))

(defmethod approach-pose :before ((parameters grasp-parameters) object-pose)
  (roslisp:ros-debug (tidy pick-place) "approaching ~a from ~a"
                     object-pose (grasp-type parameters)))

(defmethod approach-pose :around ((parameters side-grasp-parameters) object-pose)
  (declare (ignore object-pose))
  (list :beside (call-next-method)))

(defun make-grasp-parameters (arm grasp)
  (make-instance (if *side-grasps* 'side-grasp-parameters 'grasp-parameters)
                 :arm arm :grasp grasp))

(defun retract-pose (pose)
  (cram-tf:translate-pose pose :z-offset 0.15))

(defun default-arm ()
  *default-arm*)
