(in-package :through-handlers-plans)

(defvar *failures* 0)

;;; Every handler on the way only counts the failure and so declines it (CPL.md R3, R11, R14):
;;; the failure leaves PLACE-CUP, passes both handlers of SERVE-CUP, and escapes.
(cpl:def-cram-function place-cup ()
  (cpl:with-failure-handling
      ((common-fail:manipulation-low-level-failure (e)
         (declare (ignore e))
         (incf *failures*)))
    (exe:perform (desig:a motion (type moving-arm-joints) (joint-states :place)))))

(cpl:def-cram-function serve-cup ()
  (cpl:with-failure-handling
      ((common-fail:low-level-failure (e)
         (declare (ignore e))
         (incf *failures*)))
    (cpl:with-failure-handling
        ((common-fail:manipulation-goal-not-reached (e)
           (declare (ignore e))
           (incf *failures*)))
      (place-cup))))
