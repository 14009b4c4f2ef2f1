(defsystem "cram-common-failures" :components ((:file "failures")))
