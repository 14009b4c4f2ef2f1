(in-package :fd-plans)

(defun perceive (?object ?location &key (retries *perception-retries*))
  "Look at ?LOCATION and detect ?OBJECT there; return the perceived object designator.
Looking is tried twice. Each detection first raises the torso for a better view (where
the torso is stuck, the robot detects from its current height); an object that is not
seen is detected again RETRIES times, then the failure goes to the caller. A plain
function: its handlers run in the caller's task, inside the caller's handlers."
  (cpl:with-retry-counters ((looking-retries 1))
    (cpl:with-failure-handling
        ((common-fail:ptu-low-level-failure (e)
           (roslisp:ros-warn (fd-plans perceive) "Looking failed: ~a" e)
           (cpl:do-retry looking-retries
             (cpl:retry))
           (cpl:fail 'common-fail:looking-high-level-failure
                     :description "The robot cannot look at the location.")))
      (exe:perform (desig:a motion (type looking) (target ?location)))
      (cpl:with-retry-counters ((detecting-retries retries))
        (cpl:with-failure-handling
            ((common-fail:perception-object-not-found (e)
               (roslisp:ros-warn (fd-plans perceive) "Object not seen: ~a" e)
               (cpl:do-retry detecting-retries
                 (cpl:retry))
               (roslisp:ros-warn (fd-plans perceive) "Object not seen; giving up here.")))
          (cpl:with-failure-handling
              ((common-fail:torso-low-level-failure (e)
                 (roslisp:ros-warn (fd-plans perceive)
                                   "Torso did not move: ~a. Detecting from here." e)
                 (return)))
            (exe:perform (desig:a motion (type moving-torso) (joint-angle upper-limit))))
          (exe:perform (desig:a motion (type detecting) (object ?object))))))))
