(defpackage :tidy-recovery
  (:nicknames #:tidy-rec)
  (:use #:common-lisp #:cram-language)
  (:shadowing-import-from #:cram-language #:sleep)
  (:export #:with-retries-on #:with-perception-retries))
