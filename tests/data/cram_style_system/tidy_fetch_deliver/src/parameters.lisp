(in-package :tidy-fetch-deliver)

(defparameter *relocation-retries* 1
  "How often to drive to another solution of a base location after a navigation failure.")

(defparameter *arm-preference* :both
  "Which arms transporting tries: :both (in the order of the robot's arms), :left or :right.")

(def-fact-group tidy-robot-arms (robot-arm)
  (<- (robot-arm :right))
  (<- (robot-arm :left)))

(defun robot-arms ()
  "The robot's arms, as the fact group says."
  (mapcar (lambda (bindings) (cut:var-value '?arm bindings))
          (cut:force-ll (prolog '(robot-arm ?arm)))))

(defvar *broken-arms* '() "Arms that must not be used.")

(defclass transport-parameters ()
  ((arms :initarg :arms :accessor transport-arms))
  (:documentation "How to transport an object: the arms to try fetching it with."))

(defmethod initialize-instance :after ((parameters transport-parameters) &key)
  (unless (slot-boundp parameters 'arms)
    (setf (transport-arms parameters)
          (ecase *arm-preference*
            (:both (loop for arm in (robot-arms)
                         unless (member arm *broken-arms*)
                           collect arm))
            (:left (list :left))
            (:right (list :right))))))

(defgeneric arms-to-try (parameters)
  (:documentation "The arms to fetch with, in the order to try them."))

(defmethod arms-to-try ((parameters transport-parameters))
  (transport-arms parameters))

(defmethod arms-to-try :before ((parameters transport-parameters))
  (roslisp:ros-debug (tidy transport) "arms to try: ~{~(~a~)~^, ~}"
                     (transport-arms parameters)))
