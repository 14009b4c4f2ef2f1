;;; cram-language is always cram-sfi's own; cram-common-failures is the real one when found.
(defsystem "user" :depends-on ("cram-language" "cram-common-failures" "cram-executive")
  :components ((:file "user")))
