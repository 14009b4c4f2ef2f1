;;; Searching, fetching, delivering and transporting objects.

(defsystem "tidy-fetch-deliver"
  :description "Fetch-and-deliver plans and the grounding rules of their action types."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-designators" "cram-executive" "cram-prolog"
               "cram-occasions-events" "cram-plan-occasions-events" "roslisp"
               "tidy-failures" "tidy-atomic-actions" "tidy-recovery" "tidy-pick-place")
  :components
  ((:file "package")
   (:module "src"
    :depends-on ("package")
    :serial t
    :components ((:file "parameters")
                 (:file "searching")
                 (:file "fetching")
                 (:file "delivering")
                 (:file "transporting")
                 (:file "action-designators")))))
