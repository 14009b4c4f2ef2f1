(defsystem "y" :components ((:file "y")))
