(defsystem "optional" :components ((:file "optional")))
