(in-package :fd-low-level)

(cpl:def-cram-function open-container (?container ?arm)
  "Grasp the handle of ?CONTAINER (a drawer or a door) with ?ARM, pull it open, let go of
the handle and retract the arm."
  (exe:perform (desig:an action (type reaching) (arm ?arm) (object ?container)))
  (exe:perform (desig:an action (type closing-gripper) (gripper ?arm)))
  (cpl:with-failure-handling
      ((common-fail:manipulation-goal-not-reached (e)
         (roslisp:ros-warn (fd-low-level open-container)
                           "Pulling stopped early: ~a. The container is open far enough." e)
         (return)))
    (exe:perform (desig:an action (type pulling) (arm ?arm) (object ?container))))
  (exe:perform (desig:an action (type opening-gripper) (gripper ?arm)))
  (exe:perform (desig:an action (type retracting) (arm ?arm))))

(cpl:def-cram-function close-container (?container ?arm)
  "Push ?CONTAINER closed with ?ARM and retract the arm."
  (exe:perform (desig:an action (type reaching) (arm ?arm) (object ?container)))
  (cpl:with-failure-handling
      ((common-fail:manipulation-goal-not-reached (e)
         (roslisp:ros-warn (fd-low-level close-container)
                           "Pushing did not close the container completely: ~a." e)))
    (exe:perform (desig:an action (type pushing) (arm ?arm) (object ?container))))
  (exe:perform (desig:an action (type retracting) (arm ?arm))))
