(in-package :tidy-pick-place)

(defparameter *park-poses* '((:left . :left-park-pose) (:right . :right-park-pose)))

(defun park-pose (arm)
  (cdr (assoc arm *park-poses*)))

;;; A plain function: it runs in the task that performs the parking-arms action.
(defun park-arms (?arm)
  (ecase ?arm
    (:left (taa:move-tcp :left (park-pose :left)))
    (:right (taa:move-tcp :right (park-pose :right)))
    (:both (cpl:par
             (taa:move-tcp :left (park-pose :left))
             (taa:move-tcp :right (park-pose :right))))))
