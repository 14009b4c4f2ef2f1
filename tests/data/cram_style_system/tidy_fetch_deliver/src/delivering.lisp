(in-package :tidy-fetch-deliver)

;;; A plain function: it runs in the task that performs the delivering action.
(defun deliver (?object ?target ?arm)
  "Bring the held ?OBJECT to the location designator ?TARGET and put it down there."
  (let ((?base-location (desig:a location (reachable-for :robot) (location ?target))))
    (cpl:seq
      (tidy-rec:with-retries-on (relocation-retries *relocation-retries* ?base-location
                                 common-fail:navigation-low-level-failure)
        (taa:go-to (desig:reference ?base-location)))
      (cpl:with-failure-handling
          ((tidy-fail:placement-failed (e)
             (roslisp:ros-warn (tidy deliver) "~a: keeping the object" e)
             (return :kept)))
        (exe:perform (desig:an action
                               (type placing)
                               (object ?object)
                               (target ?target)
                               (arm ?arm)))))))
