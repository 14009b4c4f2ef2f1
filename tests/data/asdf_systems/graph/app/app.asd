;;; The top system: every kind of system dependency ASDF knows.
(defsystem "app"
  :defsystem-depends-on ("builder")
  :depends-on ("lib" (:version "util" "1.0") (:feature :sbcl "sbcl-only")
               (:feature (:not :sbcl) "never") (:require "sb-posix"))
  :weakly-depends-on ("optional" "absent-optional")
  :components ((:file "app")))

(defsystem "app/tests"
  :depends-on ("app")
  :components ((:file "tests")))
