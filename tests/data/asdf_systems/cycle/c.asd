(defsystem "c" :depends-on ("a") :components ())
