;;; A small example plan system for cram-sfi, written in the style of CRAM's
;;; fetch-and-deliver plans (original code, not taken from CRAM).

(defsystem "fetch-and-deliver"
  :description "Fetch an object and deliver it, with failure handling and retries."
  :license "BSD-3-Clause"
  :depends-on ("cram-language" "cram-prolog" "cram-designators" "cram-executive"
               "cram-common-failures")
  :components
  ((:file "package")
   (:module "src"
    :serial t
    :components
    ((:file "failures")
     (:file "groundings")
     (:file "plans")))))
