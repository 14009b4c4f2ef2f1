;;; Packages of the fetch-and-deliver example.

(defpackage :fetch-and-deliver-failures
  (:nicknames #:fd-fail)
  (:use #:common-lisp)
  (:documentation "Failures the fetch-and-deliver plans signal.")
  (:export #:object-unreachable #:delivery-failed #:hand-over-failed
           #:unreachable-object))

(defpackage :fetch-and-deliver-plans
  (:nicknames #:fd-plans #:fdp)
  (:use #:common-lisp #:cram-prolog #:fetch-and-deliver-failures)
  (:export #:fetch-object #:deliver-object #:fetch-and-deliver
           #:*search-retries* #:*delivery-retries*))
