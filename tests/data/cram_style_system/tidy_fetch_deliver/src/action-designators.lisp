(in-package :tidy-fetch-deliver)

;;; With a mock perception the robot would fetch without looking: never loaded here.
#+tidy-up-with-mock-perception
(def-fact-group tidy-mock-fetching (desig:action-grounding)
  (<- (desig:action-grounding ?action-designator (fetch-without-looking ?object))
    (spec:property ?action-designator (:type :fetching))
    (spec:property ?action-designator (:object ?object))))

(def-fact-group tidy-fetch-deliver-actions (desig:action-grounding)

  (<- (desig:action-grounding ?action-designator (search-for ?object-type ?area))
    (spec:property ?action-designator (:type :searching))
    (spec:property ?action-designator (:object ?object-type))
    (spec:property ?action-designator (:location ?area)))

  (<- (desig:action-grounding ?action-designator (fetch ?object ?location ?arm))
    (spec:property ?action-designator (:type :fetching))
    (and (spec:property ?action-designator (:object ?object))
         (spec:property ?action-designator (:location ?location)))
    (-> (spec:property ?action-designator (:arm ?arm))
        (true)
        (lisp-fun tidy-pp:default-arm ?arm)))

  (<- (desig:action-grounding ?action-designator (deliver ?object ?target ?arm))
    (spec:property ?action-designator (:type :delivering))
    (desig:current-designator ?action-designator ?current)
    (desig:desig-prop ?current (:object ?object))
    (desig:desig-prop ?current (:target ?target))
    (once (or (desig:desig-prop ?current (:arm ?arm))
              (equal ?arm :right))))

  ;; Transporting chooses its arms itself, and needs a target.
  (<- (desig:action-grounding ?action-designator (transport ?object ?from ?to))
    (spec:property ?action-designator (:type :transporting))
    (not (spec:property ?action-designator (:arm ?_)))
    (spec:property ?action-designator (:object ?object))
    (spec:property ?action-designator (:location ?from))
    (spec:property ?action-designator (:target ?to))
    (lisp-pred identity ?to)))
