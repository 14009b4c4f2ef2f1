(in-package :tidy-atomic-actions)

#+sbcl
(defparameter *gripper-effort* 35.0 "Effort of the gripping motion, in Newton.")
#-sbcl
(defparameter *gripper-effort* 50.0 "Effort of the gripping motion, in Newton.")

(defvar *collision-mode* :avoid-all
  "How moving-tcp treats collisions; NIL leaves it to the process module.")
