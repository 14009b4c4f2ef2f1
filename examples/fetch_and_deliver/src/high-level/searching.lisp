(in-package :fd-plans)

(cpl:def-cram-function search-for-object (?object ?search-location &optional ?robot-location)
  "Find ?OBJECT at ?SEARCH-LOCATION: stand at ?ROBOT-LOCATION (or wherever the search
location is visible from), turn towards the search location and perceive the object.
Tries 9 other places to stand before giving up; returns the perceived object."
  (let ((?robot-location (or ?robot-location
                             (desig:a location (visible-for robot)
                                               (location ?search-location)))))
    (cpl:with-failure-handling
        ((desig:designator-error (e)
           (roslisp:ros-warn (fd-plans search) "Cannot resolve where to search: ~a" e)
           (cpl:fail 'common-fail:object-nowhere-to-be-found
                     :description "The search location cannot be resolved.")))
      (cpl:with-retry-counters ((search-location-retries 9))
        (cpl:with-failure-handling
            (((or common-fail:navigation-low-level-failure
                  common-fail:navigation-high-level-failure
                  common-fail:looking-high-level-failure
                  common-fail:perception-low-level-failure) (e)
               (roslisp:ros-warn (fd-plans search) "Searching failed: ~a" e)
               (cpl:do-retry search-location-retries
                 (let ((?next (desig:next-solution ?robot-location)))
                   (when ?next
                     (roslisp:ros-info (fd-plans search) "Searching from another place.")
                     (setf ?robot-location ?next)
                     (cpl:retry))))
               (cpl:fail 'common-fail:object-nowhere-to-be-found
                         :description "The object is not at the search location.")))
          (exe:perform (desig:an action (type navigating) (location ?robot-location)))
          (exe:perform (desig:an action (type turning-towards) (target ?search-location)))
          (perceive ?object ?search-location))))))
