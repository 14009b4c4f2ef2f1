(in-package :tidy-pick-place)

;;; Whatever happens, the arm is retracted afterwards: the cleanup performs a motion, and
;;; when that fails, its failure replaces the one that was on its way out.
(cpl:def-cram-function place (?object ?target ?arm)
  "Put the held ?OBJECT down at the location designator ?TARGET."
  (declare (ignore ?object))
  (let ((?target-pose (desig:reference ?target)))
    (unwind-protect
         (cpl:with-failure-handling
             (((or common-fail:manipulation-pose-unreachable
                   common-fail:torso-low-level-failure) (e)
                (roslisp:ros-warn (tidy pick-place) "cannot put it there: ~a" e)
                (cpl:fail 'tidy-fail:placement-failed :location ?target :action :placing)))
           (taa:move-tcp ?arm ?target-pose)
           (taa:open-gripper ?arm))
      (taa:move-tcp ?arm (retract-pose ?target-pose)))))
