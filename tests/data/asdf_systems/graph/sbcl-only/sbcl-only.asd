(defsystem "sbcl-only" :components ((:file "sbcl-only")))
