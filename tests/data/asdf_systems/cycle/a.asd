(defsystem "a" :depends-on ("b") :components ())
