(defsystem "b" :depends-on ("c") :components ())
