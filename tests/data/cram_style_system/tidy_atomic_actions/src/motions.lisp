(in-package :tidy-atomic-actions)

;;; One motion designator per plan. Each perform may fail as its process module can
;;; (going: navigation, looking: ptu, detecting: perception, moving-tcp: manipulation and
;;; torso, opening-gripper and gripping: gripper). None of them handles its failures.

(def-cram-function go-to (?pose)
  "Drive the base to ?POSE."
  (roslisp:ros-info (tidy atomic) "going to ~a" ?pose)
  (exe:perform (desig:a motion (type going) (pose ?pose))))

(def-cram-function look-at (?target)
  (exe:perform (desig:a motion
                        (type looking)
                        (target (desig:a location (pose ?target))))))

(def-cram-function detect (?object-type ?area)
  "Detect an object of ?OBJECT-TYPE in ?AREA."
  (exe:perform (desig:a motion
                        (type detecting)
                        (object (desig:an object
                                          (type ?object-type)
                                          (location (desig:a location (on ?area))))))))

(def-cram-function move-tcp (?arm ?pose &optional (?collision-mode *collision-mode*))
  "Move the tool centre point of ?ARM to ?POSE."
  (declare (type (or null keyword) ?collision-mode))
  (exe:perform (desig:a motion
                        (type moving-tcp)
                        (arm ?arm)
                        (pose ?pose)
                        (desig:when ?collision-mode
                          (collision-mode ?collision-mode)))))

(def-cram-function open-gripper (?arm)
  (exe:perform (desig:a motion (type opening-gripper) (gripper ?arm))))

(def-cram-function grip (?arm &key (?effort *gripper-effort*))
  (exe:perform (desig:a motion (type gripping) (gripper ?arm) (effort ?effort))))

;;; Moving the torso is not part of these plans: the feature is never set.
#+tidy-up-with-torso
(def-cram-function move-torso (?height)
  (exe:perform (desig:a motion (type moving-torso) (joint-angle ?height))))
