(in-package :grounding-plans)

;;; Going may fail in both ways the going motion can: nothing handles them.
(cpl:def-cram-function go-to (?location)
  (exe:perform (desig:a motion (type going) (pose ?location))))

;;; Every failure of the looking motion is handled.
(cpl:def-cram-function look-at (?target ?action)
  (declare (ignore ?action))
  (cpl:with-failure-handling
      ((common-fail:ptu-low-level-failure (e)
         (declare (ignore e))
         (return :gave-up)))
    (exe:perform (desig:a motion (type looking) (target ?target)))))

;;; Navigating (an action, grounded by the rules) and then detecting.
(cpl:def-cram-function fetch (?object)
  (exe:perform (desig:an action (type navigating) (location ?object)))
  (exe:perform (desig:a motion (type detecting) (object ?object))))
