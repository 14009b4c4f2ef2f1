(defpackage :tidy-up-demo
  (:nicknames #:tidy-demo)
  (:use #:common-lisp #:cram-language)
  (:shadowing-import-from #:cram-language #:sleep)
  (:export #:tidy-up))
