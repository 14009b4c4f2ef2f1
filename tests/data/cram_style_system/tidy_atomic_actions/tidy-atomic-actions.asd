;;; Atomic actions: plans that perform one motion designator each.

(defsystem "tidy-atomic-actions"
  :description "The robot's motions, as plans the tidy-up plans call."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-designators" "cram-executive" "roslisp"
               "tidy-failures")
  :components ((:file "package")
               (:module "src"
                :depends-on ("package")
                :serial t
                :components ((:file "parameters")
                             (:file "motions")))))
