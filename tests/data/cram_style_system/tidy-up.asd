;;; Tidying up a kitchen: the top system. It loads the plan systems it depends on and a
;;; demo that transports objects to where they belong.

(defsystem "tidy-up"
  :description "Tidy up: transport every object to its place."
  :license "BSD-3-Clause"
  :depends-on ("tidy-failures" "tidy-atomic-actions" "tidy-recovery" "tidy-pick-place"
               "tidy-fetch-deliver")
  :components ((:module "demo"
                :serial t
                :components ((:file "package")
                             (:file "tidy-up")))))
