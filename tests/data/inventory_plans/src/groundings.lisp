(in-package :fd-plans)

;;; How action designators are grounded: (exe:perform (desig:an action (type fetching) ...))
;;; calls FETCH-OBJECT with the designator's properties.

(def-fact-group fetch-and-deliver-actions (desig:action-grounding)

  (<- (desig:action-grounding ?action-designator (fetch-object ?object ?location))
    (spec:property ?action-designator (:type :fetching))
    (spec:property ?action-designator (:object ?object))
    (spec:property ?action-designator (:location ?location)))

  (<- (desig:action-grounding ?action-designator (deliver-object ?object ?target))
    (spec:property ?action-designator (:type :delivering))
    (spec:property ?action-designator (:object ?object))
    (or (spec:property ?action-designator (:target ?target))
        (equal ?target nil))))
