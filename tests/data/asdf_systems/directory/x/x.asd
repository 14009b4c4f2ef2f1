(defsystem "x" :depends-on ("y") :components ((:file "package") (:file "x")))
