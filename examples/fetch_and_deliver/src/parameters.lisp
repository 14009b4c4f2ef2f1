(in-package :fd-plans)

;;; Retry budgets that depend on what the robot knows about an object. The others are
;;; written where they are used, in the plans' WITH-RETRY-COUNTERS forms.

(defparameter *perception-retries* 4
  "How often perceiving detects again after the object was not seen.")

(defparameter *cad-model-perception-retries* 1
  "The same for an object whose CAD model perception has matched already: detecting it
again from the same place rarely helps.")
