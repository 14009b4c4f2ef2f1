(in-package :tidy-fetch-deliver)

;;; Perception is tried twice; what looking signals is not handled.
(cpl:def-cram-function search-for (?object-type ?area)
  "Find an object of ?OBJECT-TYPE in ?AREA."
  (taa:look-at ?area)
  (tidy-rec:with-perception-retries (1)
    (taa:detect ?object-type ?area)))
