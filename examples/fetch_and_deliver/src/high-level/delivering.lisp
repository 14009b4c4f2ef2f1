(in-package :fd-plans)

(cpl:def-cram-function deliver (?object ?target-location ?arm &optional ?robot-location)
  "Bring ?OBJECT, held in ?ARM, to ?TARGET-LOCATION and put it down there, standing at
?ROBOT-LOCATION or anywhere the target is reachable from. Three levels of retries:
placing puts down again twice at the same pose, delivering tries 5 other poses at the
target and 2 other places to stand."
  (let ((?robot-location (or ?robot-location
                             (desig:a location (reachable-for robot)
                                               (location ?target-location)))))
    (cpl:with-failure-handling
        ((desig:designator-error (e)
           (roslisp:ros-warn (fd-plans deliver) "Cannot resolve where to deliver: ~a" e)
           (cpl:fail 'common-fail:object-undeliverable
                     :description "No location to put the object.")))
      (cpl:with-retry-counters ((relocation-retries 2))
        (cpl:with-failure-handling
            (((or common-fail:navigation-high-level-failure
                  common-fail:manipulation-low-level-failure) (e)
               (roslisp:ros-warn (fd-plans deliver) "Delivering failed: ~a" e)
               (cpl:do-retry relocation-retries
                 (let ((?next (desig:next-solution ?robot-location)))
                   (when ?next
                     (roslisp:ros-info (fd-plans deliver) "Delivering from another place.")
                     (setf ?robot-location ?next)
                     (cpl:retry))))
               (roslisp:ros-warn (fd-plans deliver) "No place left to deliver from.")))
          (exe:perform (desig:an action (type navigating) (location ?robot-location)))
          (exe:perform (desig:an action (type turning-towards) (target ?target-location)))
          (cpl:with-retry-counters ((placing-retries 5))
            (cpl:with-failure-handling
                (((or common-fail:manipulation-goal-in-collision
                      common-fail:manipulation-low-level-failure) (e)
                   (roslisp:ros-warn (fd-plans deliver) "Placing failed: ~a" e)
                   (cpl:do-retry placing-retries
                     (let ((?next (desig:next-solution ?target-location)))
                       (when ?next
                         (roslisp:ros-info (fd-plans deliver) "Placing at another pose.")
                         (setf ?target-location ?next)
                         (cpl:retry))))
                   (roslisp:ros-warn (fd-plans deliver) "No pose left at the target.")))
              (let ((?pose (desig:reference ?target-location)))
                (when (fd-reasoning:check-placing-collisions ?object ?arm ?pose)
                  (cpl:fail 'common-fail:manipulation-goal-in-collision
                            :description "Placing the object would collide."))
                (exe:perform (desig:an action (type placing) (object ?object) (arm ?arm)
                                       (target ?pose)))))))))))
