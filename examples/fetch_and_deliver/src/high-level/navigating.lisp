(in-package :fd-plans)

(cpl:def-cram-function navigate (?location)
  "Drive the base to a pose of ?LOCATION, a location designator, unless the robot would
collide there. Going is not retried: the callers choose another location instead."
  (cpl:with-failure-handling
      ((desig:designator-error (e)
         (roslisp:ros-warn (fd-plans navigate) "No pose for ~a: ~a" ?location e)
         (cpl:fail 'common-fail:navigation-high-level-failure
                   :description "The goal location cannot be resolved.")))
    (let ((?pose (desig:reference ?location)))
      (when (fd-reasoning:check-navigating-collisions ?pose)
        (cpl:fail 'common-fail:navigation-goal-in-collision
                  :description "The robot would collide at the goal."))
      (cpl:with-retry-counters ((going-retries 0))
        (cpl:with-failure-handling
            ((common-fail:navigation-low-level-failure (e)
               (roslisp:ros-warn (fd-plans navigate) "Going failed: ~a" e)
               (cpl:do-retry going-retries
                 (cpl:retry))
               (roslisp:ros-warn (fd-plans navigate) "Giving up going to ~a." ?pose)))
          (exe:perform (desig:a motion (type going) (pose ?pose))))))))

(cpl:def-cram-function turn-towards (?target)
  "Turn the base on the spot until ?TARGET, a location designator, is in front of the
robot, then point the head at it. If the head cannot point there, it looks straight
ahead: the base already faces the target."
  (let* ((?robot-pose (cram-tf:robot-current-pose))
         (?facing (desig:a location (pose ?robot-pose) (facing ?target))))
    (cpl:with-retry-counters ((turning-retries 1))
      (cpl:with-failure-handling
          ((common-fail:navigation-low-level-failure (e)
             (roslisp:ros-warn (fd-plans turn-towards) "Turning failed: ~a" e)
             (cpl:do-retry turning-retries
               (cpl:retry))
             (cpl:fail 'common-fail:navigation-high-level-failure
                       :description "The robot cannot turn towards the target.")))
        (let ((?turned (desig:reference ?facing)))
          (exe:perform (desig:a motion (type going) (pose ?turned))))))
    (cpl:with-failure-handling
        ((common-fail:ptu-low-level-failure (e)
           (roslisp:ros-warn (fd-plans turn-towards)
                             "Cannot point the head at the target: ~a. Looking ahead." e)
           (exe:perform (desig:a motion (type looking) (direction forward)))
           (return)))
      (exe:perform (desig:a motion (type looking) (target ?target))))))
