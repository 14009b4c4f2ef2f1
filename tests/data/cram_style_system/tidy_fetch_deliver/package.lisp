(defpackage :tidy-fetch-deliver
  (:nicknames #:tidy-fd #:tfd)
  (:use #:common-lisp #:cram-prolog)
  (:export #:search-for #:fetch #:deliver #:transport
           #:transport-parameters #:arms-to-try #:*arm-preference* #:*relocation-retries*))
