(defsystem "dup" :components ((:file "second")))
