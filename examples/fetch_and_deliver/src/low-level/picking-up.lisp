(in-package :fd-low-level)

(cpl:def-cram-function pick-up (?object ?arm ?grasp)
  "Open the gripper of ?ARM, reach ?OBJECT with ?GRASP, close the gripper on it and lift
it. A failed grasp is tried once more with the gripper opened again; any manipulation
failure left over retracts the arm and becomes OBJECT-UNREACHABLE."
  (cpl:with-failure-handling
      ((common-fail:manipulation-low-level-failure (e)
         (roslisp:ros-warn (fd-low-level pick-up) "Picking up failed: ~a. Retracting." e)
         (exe:perform (desig:an action (type retracting) (arm ?arm)))
         (cpl:fail 'common-fail:object-unreachable
                   :description "The object could not be picked up.")))
    (exe:perform (desig:an action (type setting-gripper) (gripper ?arm) (position open)))
    (exe:perform (desig:an action (type reaching) (arm ?arm) (object ?object) (grasp ?grasp)))
    (cpl:with-retry-counters ((regrasp-retries 1))
      (cpl:with-failure-handling
          ((common-fail:gripper-low-level-failure (e)
             (roslisp:ros-warn (fd-low-level pick-up) "Grasping failed: ~a." e)
             (cpl:do-retry regrasp-retries
               (roslisp:ros-info (fd-low-level pick-up) "Opening the gripper to grasp again.")
               (exe:perform (desig:an action (type opening-gripper) (gripper ?arm)))
               (cpl:retry))
             (roslisp:ros-warn (fd-low-level pick-up) "No regrasps left.")))
        (exe:perform (desig:an action (type grasping) (arm ?arm) (object ?object)
                               (grasp ?grasp)))
        (exe:perform (desig:an action (type gripping) (gripper ?arm) (object ?object)))))
    (exe:perform (desig:an action (type lifting) (arm ?arm) (object ?object)))
    ?object))
