(in-package :grounding-plans)

(def-fact-group grounding-plans-actions (desig:action-grounding)

  (<- (desig:action-grounding ?action (go-to ?location))
    (spec:property ?action (:type :navigating))
    (spec:property ?action (:location ?location)))

  (<- (desig:action-grounding ?action (look-at ?target ?current))
    (spec:property ?action (:type :looking))
    (desig:current-designator ?action ?current)
    (-> (spec:property ?action (:target ?target))
        (true)
        (equal ?target :ahead)))

  (<- (desig:action-grounding ?action (fetch ?object))
    (spec:property ?action (:type :fetching))
    (spec:property ?action (:object ?object))))
