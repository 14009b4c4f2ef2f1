(defpackage :tidy-failures
  (:nicknames #:tidy-fail)
  (:use #:common-lisp)
  (:export #:tidy-failure #:failed-action
           #:object-not-graspable #:failure-object #:failure-arm
           #:placement-failed #:failure-location
           #:nothing-found
           #:retries-exhausted #:attempts))
