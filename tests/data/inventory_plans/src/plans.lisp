(in-package :fd-plans)

(defparameter *search-retries* 3
  "How many other search locations FETCH-OBJECT tries.")

(defvar *delivery-retries* 2)

(defun log-failure (plan failure)
  (roslisp:ros-warn (fetch-and-deliver) "~a: ~a" plan failure))

(defmacro with-logged-failures ((plan) &body body)
  "Run BODY; log every plan failure that leaves it, then let it continue outward."
  `(cpl:with-failure-handling
       ((cpl:plan-failure (e)
          (log-failure ',plan e)))
     ,@body))

#+fetch-and-deliver-debug
(defun show (designator)
  (format t "~&performing ~a~%" designator))

#-(or sbcl ccl)
(error "This example is written for SBCL or CCL.")

(cpl:def-cram-function fetch-object (?object ?search-location
                                     &key (retries *search-retries*) ((:arm ?arm) :left))
  "Find ?OBJECT near ?SEARCH-LOCATION and pick it up with ?ARM."
  (cpl:with-retry-counters ((relocation-retries retries))
    (cpl:with-failure-handling
        (((or common-fail:navigation-low-level-failure
              common-fail:perception-object-not-found) (e)
           (log-failure 'fetch-object e)
           (cpl:do-retry relocation-retries
             (setf ?search-location (desig:next-solution ?search-location))
             (when ?search-location
               (cpl:retry)))
           (cpl:fail 'object-unreachable :object ?object))
         (desig:designator-error (e)
           (log-failure 'fetch-object e)
           (cpl:fail 'object-unreachable :object ?object)))
      (let ((?pose (desig:reference ?search-location)))
        (exe:perform (desig:a motion (type going) (pose ?pose)))
        (exe:perform (desig:a motion (type looking) (target (desig:a location (pose ?pose)))))
        (let ((?found (exe:perform (desig:a motion (type detecting) (object ?object)))))
          (pick-up ?found ?arm)
          ?found)))))

(cpl:def-cram-function pick-up (?object ?arm)
  (cpl:with-retry-counters ((grasp-retries 1))
    (cpl:with-failure-handling
        ((common-fail:gripper-low-level-failure (e)
           (log-failure 'pick-up e)
           (cpl:do-retry grasp-retries
             (exe:perform (desig:a motion (type opening) (gripper ?arm)))
             (cpl:retry)))
         (common-fail:manipulation-low-level-failure (e)
           (log-failure 'pick-up e)
           (cpl:fail 'object-unreachable :object ?object)))
      (exe:perform (desig:a motion (type moving-tcp) (left-pose (desig:reference ?object))))
      (exe:perform (desig:a motion (type gripping) (gripper ?arm) (effort 50.0))))))

(cpl:def-cram-function deliver-object (?object ?target)
  (declare (ignorable ?object))
  (cpl:with-retry-counters ((delivery-retries *delivery-retries*))
    (cpl:with-failure-handling
        ((common-fail:navigation-low-level-failure (e)
           (log-failure 'deliver-object e)
           (cpl:do-retry delivery-retries
             (cpl:retry))
           (cpl:fail 'delivery-failed :target ?target))
         (common-fail:gripper-low-level-failure (e)
           ;; Logging only: the failure goes on to the caller's handlers.
           (log-failure 'deliver-object e)))
      (exe:perform (desig:a motion (type going) (pose (desig:reference ?target))))
      (exe:perform (desig:a motion (type opening) (gripper left))))))

(cpl:def-top-level-cram-function fetch-and-deliver (?object ?search-location ?target)
  (with-logged-failures (fetch-and-deliver)
    (let ((?fetched (exe:perform (desig:an action
                                           (type fetching)
                                           (object ?object)
                                           (location ?search-location)))))
      (exe:perform (desig:an action
                             (type delivering)
                             (object ?fetched)
                             (target ?target))))))
