(in-package :fd-plans)

(cpl:def-cram-function manipulate-container (?mode ?container ?arm &optional ?robot-location)
  "Open (?MODE :ACCESSING) or close (?MODE :SEALING) ?CONTAINER, a drawer or a door, with
?ARM, standing at ?ROBOT-LOCATION or anywhere the container is reachable from; park the
arms afterwards. Tries 10 other places to stand before giving up. ?MODE is the type of
the action designator that reaches this plan."
  (let ((?robot-location (or ?robot-location
                             (desig:a location (reachable-for robot) (object ?container)))))
    (cpl:with-failure-handling
        ((desig:designator-error (e)
           (roslisp:ros-warn (fd-plans manipulate-container) "Cannot resolve ~a: ~a"
                             ?container e)
           (cpl:fail 'common-fail:environment-unreachable
                     :description "No location to reach the container from.")))
      (cpl:with-retry-counters ((relocation-retries 10))
        (cpl:with-failure-handling
            (((or common-fail:navigation-low-level-failure
                  common-fail:navigation-high-level-failure
                  common-fail:manipulation-goal-in-collision) (e)
               (roslisp:ros-warn (fd-plans manipulate-container) "Cannot reach it: ~a" e)
               (cpl:do-retry relocation-retries
                 (let ((?next (desig:next-solution ?robot-location)))
                   (when ?next
                     (setf ?robot-location ?next)
                     (cpl:retry))))
               (cpl:fail 'common-fail:environment-unreachable
                         :description "The container cannot be reached from anywhere.")))
          (exe:perform (desig:an action (type navigating) (location ?robot-location)))
          (when (fd-reasoning:check-environment-collisions ?container ?arm)
            (cpl:fail 'common-fail:manipulation-goal-in-collision
                      :description "The arm would collide with the furniture."))
          (cpl:with-failure-handling
              ((common-fail:manipulation-low-level-failure (e)
                 (roslisp:ros-warn (fd-plans manipulate-container) "Manipulation failed: ~a" e)
                 (cpl:fail 'common-fail:environment-manipulation-impossible
                           :description "The container does not move as it should.")))
            (ecase ?mode
              (:accessing
               (exe:perform (desig:an action (type opening) (container ?container)
                                      (arm ?arm))))
              (:sealing
               (exe:perform (desig:an action (type closing) (container ?container)
                                      (arm ?arm)))))))))
    (exe:perform (desig:an action (type parking-arms) (arm ?arm)))))
