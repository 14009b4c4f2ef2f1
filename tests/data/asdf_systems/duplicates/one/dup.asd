(defsystem "dup" :components ((:file "first")))
