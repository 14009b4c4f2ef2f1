(in-package :unknown-function-plans)

;;; PLAN-ROUTE is defined nowhere: the analysis can only assume it returns any value.
(cpl:def-cram-function go-planned ()
  (let ((?pose (plan-route :table)))
    (cpl:with-failure-handling
        ((common-fail:navigation-low-level-failure (e)
           (return (list :failed e))))
      (exe:perform (desig:a motion (type going) (pose ?pose))))))
