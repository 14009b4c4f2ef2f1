;;; Generalized fetch-and-deliver plans: an example plan system for cram-sfi, written in
;;; the style of CRAM's plans (original code). README.md explains every plan and what
;;; cram-sfi finds in it.

(defsystem "fetch-and-deliver"
  :description "Search, fetch, deliver and transport objects, opening and closing the
containers they are kept in, with CPL failure handling and retries."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-designators" "cram-executive"
               "cram-common-failures" "cram-tf" "roslisp")
  :components
  ((:file "package")
   (:module "src"
    :serial t
    :components
    ((:file "parameters")
     (:module "low-level"
      :serial t
      :components ((:file "picking-up")
                   (:file "placing")
                   (:file "containers")))
     (:module "high-level"
      :serial t
      :components ((:file "navigating")
                   (:file "perceiving")
                   (:file "searching")
                   (:file "fetching")
                   (:file "delivering")
                   (:file "environment")
                   (:file "transporting")))))))
