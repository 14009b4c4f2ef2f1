(in-package :fd-low-level)

(cpl:def-cram-function place (?object ?arm ?pose)
  "Put ?OBJECT, held in ?ARM, down at ?POSE, let go of it and retract the arm. Putting
that falls short is tried twice more at the same pose."
  (cpl:with-retry-counters ((putting-retries 2))
    (cpl:with-failure-handling
        ((common-fail:manipulation-goal-not-reached (e)
           (roslisp:ros-warn (fd-low-level place) "Putting fell short: ~a." e)
           (cpl:do-retry putting-retries
             (roslisp:ros-info (fd-low-level place) "Putting it down again.")
             (cpl:retry))
           (roslisp:ros-warn (fd-low-level place) "Cannot put the object down at this pose.")))
      (exe:perform (desig:an action (type reaching) (arm ?arm) (target ?pose)))
      (exe:perform (desig:an action (type putting) (arm ?arm) (object ?object)
                             (target ?pose)))))
  (cpl:with-failure-handling
      ((common-fail:gripper-low-level-failure (e)
         (roslisp:ros-warn (fd-low-level place)
                           "The gripper did not open completely: ~a. The object is down." e)
         (return)))
    (exe:perform (desig:an action (type releasing) (gripper ?arm) (object ?object))))
  (exe:perform (desig:an action (type retracting) (arm ?arm)))
  ?object)
