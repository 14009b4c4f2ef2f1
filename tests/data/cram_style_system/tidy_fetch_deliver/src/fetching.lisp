(in-package :tidy-fetch-deliver)

(cpl:def-cram-function fetch (?object ?search-location ?arm)
  "Drive to where ?OBJECT is visible at ?SEARCH-LOCATION, look, detect it and pick it up."
  (let ((?base-location (desig:a location
                                 (visible-for :robot)
                                 (location ?search-location))))
    (tidy-rec:with-retries-on (relocation-retries *relocation-retries* ?base-location
                               common-fail:navigation-low-level-failure
                               :give-up 'common-fail:navigation-high-level-failure)
      (taa:go-to (desig:reference ?base-location))))
  (cpl:par
    (taa:look-at ?search-location)
    (taa:open-gripper ?arm))
  (let ((?perceived (taa:detect ?object ?search-location)))
    (roslisp:ros-info (tidy fetch) "believed at ~a" (btr:object-pose ?perceived))
    #+ros
    (cram-occasions-events:on-event
     (make-instance 'cram-plan-occasions-events:object-perceived-event
                    :object-designator ?perceived :perception-source :tidy-up))
    (exe:perform (desig:an action
                           (type picking-up)
                           (object ?perceived)
                           (arm ?arm)))))
