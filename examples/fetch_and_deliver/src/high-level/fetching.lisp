(in-package :fd-plans)

(cpl:def-cram-function fetch (?object &key ((:arm ?arm)) ((:grasp ?grasp))
                                           ((:robot-location ?robot-location)))
  "Pick up ?OBJECT, which searching has perceived already, with ?ARM and ?GRASP: go to
?ROBOT-LOCATION (or anywhere the object is reachable from), perceive the object again,
check that picking it up is free of collisions, pick it up and park the arms. Tries 10
other places to stand before giving up; returns the object in the gripper."
  (let ((?robot-location (or ?robot-location
                             (desig:a location (reachable-for robot) (object ?object))))
        (?object-location (desig:a location (of ?object))))
    (cpl:with-failure-handling
        ((desig:designator-error (e)
           (roslisp:ros-warn (fd-plans fetch) "Cannot resolve where to fetch from: ~a" e)
           (cpl:fail 'common-fail:object-unfetchable
                     :description "No location to fetch the object from.")))
      (cpl:with-retry-counters ((relocation-retries 10))
        (cpl:with-failure-handling
            (((or common-fail:navigation-low-level-failure
                  common-fail:navigation-high-level-failure
                  common-fail:perception-object-not-found
                  common-fail:manipulation-goal-in-collision
                  common-fail:object-unreachable) (e)
               (roslisp:ros-warn (fd-plans fetch) "Fetching failed: ~a" e)
               (cpl:do-retry relocation-retries
                 (let ((?next (desig:next-solution ?robot-location)))
                   (when ?next
                     (roslisp:ros-info (fd-plans fetch) "Fetching from another place.")
                     (setf ?robot-location ?next)
                     (cpl:retry))))
               (cpl:fail 'common-fail:object-unfetchable
                         :description "The object cannot be reached from anywhere.")))
          (exe:perform (desig:an action (type navigating) (location ?robot-location)))
          (exe:perform (desig:an action (type turning-towards) (target ?object-location)))
          (let ((?perceived (perceive ?object ?object-location
                                      :retries *cad-model-perception-retries*)))
            (when (fd-reasoning:check-picking-up-collisions ?perceived ?arm ?grasp)
              (cpl:fail 'common-fail:manipulation-goal-in-collision
                        :description "Picking up the object would collide."))
            (exe:perform (desig:an action (type picking-up) (object ?perceived) (arm ?arm)
                                   (grasp ?grasp)))
            (cpl:with-failure-handling
                ((common-fail:manipulation-low-level-failure (e)
                   (roslisp:ros-warn (fd-plans fetch)
                                     "Cannot park the arms: ~a. Driving on carefully." e)
                   (return ?perceived)))
              (exe:perform (desig:an action (type parking-arms) (arm ?arm))))
            ?perceived))))))
