(defsystem "top" :depends-on ("dup") :components ())
