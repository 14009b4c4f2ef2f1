;;; Failure-handling macros shared by the tidy-up plans.

(defsystem "tidy-recovery"
  :description "Retrying with other solutions of a location designator, and more."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-designators" "roslisp" "tidy-failures")
  :components ((:file "package")
               (:file "macros" :depends-on ("package"))))
