;;; The failures of the tidy-up plans, below CRAM's high-level failures.

(defsystem "tidy-failures"
  :description "Failure classes the tidy-up plans signal."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-common-failures")
  :components ((:file "package")
               (:file "failures" :depends-on ("package"))))
