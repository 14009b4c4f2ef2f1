(defsystem "cram-language" :components ((:file "threads")))
