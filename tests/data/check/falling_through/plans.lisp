(in-package :falling-through-plans)

;;; One retry, then the clause falls off its end: it declines, and the failure escapes
;;; (CPL.md R11, R12). NAVIGATION-POSE-UNREACHABLE is not handled at all.
(cpl:def-cram-function go-to-table ()
  (cpl:with-retry-counters ((going-retries 1))
    (cpl:with-failure-handling
        ((common-fail:navigation-goal-not-reached (e)
           (declare (ignore e))
           (cpl:do-retry going-retries
             (cpl:retry))))
      (exe:perform (desig:a motion (type going) (pose :table))))))

;;; A clause whose body is only NIL: it declines every failure it takes.
(cpl:def-cram-function shrug ()
  (cpl:with-failure-handling
      ((common-fail:navigation-low-level-failure (e)
         (declare (ignore e))
         nil))
    (exe:perform (desig:a motion (type going) (pose :table)))))
