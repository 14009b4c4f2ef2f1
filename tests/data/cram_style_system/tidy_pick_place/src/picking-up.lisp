(in-package :tidy-pick-place)

;;; Reaching fails as a whole (object-not-graspable); lifting is tried twice.
(cpl:def-cram-function pick-up (?object ?arm ?grasp)
  "Grasp ?OBJECT with ?ARM and lift it."
  (let* ((?object-pose (desig:reference (desig:a location (of ?object))))
         (parameters (make-grasp-parameters ?arm ?grasp))
         (?approach-pose (approach-pose parameters ?object-pose)))
    (taa:open-gripper ?arm)
    (cpl:with-failure-handling
        ((common-fail:manipulation-low-level-failure (e)
           (roslisp:ros-warn (tidy pick-place) "reaching failed: ~a" e)
           (cpl:fail 'tidy-fail:object-not-graspable
                     :object ?object :arm ?arm :action :picking-up
                     :description "cannot reach the object")))
      (taa:move-tcp ?arm ?approach-pose)
      (taa:move-tcp ?arm ?object-pose :allow-hand))
    (taa:grip ?arm)
    (cpl:with-retry-counters ((lift-retries 1))
      (cpl:with-failure-handling
          ((common-fail:manipulation-goal-not-reached (e)
             (cpl:do-retry lift-retries
               (roslisp:ros-warn (tidy pick-place) "lifting failed: ~a, again" e)
               (cpl:retry))
             (roslisp:ros-warn (tidy pick-place) "lifting failed twice")))
        (taa:move-tcp ?arm ?approach-pose)))))
