;;; Picking up and placing objects, and parking the arms.

(defsystem "tidy-pick-place"
  :description "Pick-and-place plans and the grounding rules of their action types."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-designators" "cram-executive" "cram-prolog"
               "cram-tf" "roslisp" "tidy-failures" "tidy-atomic-actions")
  :components
  ((:file "package")
   (:module "src"
    :depends-on ("package")
    :serial t
    :components ((:file "grasping")
                 (:file "picking-up")
                 (:file "placing")
                 (:file "parking")
                 (:file "action-designators")))))
