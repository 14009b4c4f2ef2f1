(in-package :missing-handler-plans)

;;; Navigation failures are handled; perception failures are not.
(cpl:def-cram-function find-cup ()
  (cpl:with-failure-handling
      ((common-fail:navigation-low-level-failure (e)
         (return (list :not-there e))))
    (exe:perform (desig:a motion (type going) (pose :table)))
    (exe:perform (desig:a motion (type detecting) (object :cup)))))
