(in-package :complete-plans)

;;; Every failure of the going motion is handled: the plan returns instead.
(cpl:def-cram-function go-safely ()
  (cpl:with-failure-handling
      ((common-fail:navigation-low-level-failure (e)
         (return (list :gave-up e))))
    (exe:perform (desig:a motion (type going) (pose :table)))))

;;; Looking is retried twice, then the plan gives up quietly.
(cpl:def-cram-function look-around ()
  (cpl:with-retry-counters ((look-retries 2))
    (cpl:with-failure-handling
        ((common-fail:ptu-low-level-failure (e)
           (declare (ignore e))
           (cpl:do-retry look-retries
             (cpl:retry))
           (return nil)))
      (exe:perform (desig:a motion (type looking) (target :shelf))))))
