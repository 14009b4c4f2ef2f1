(defsystem "builder" :components ((:file "builder")))
