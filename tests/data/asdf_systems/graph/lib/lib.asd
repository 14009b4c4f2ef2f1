;;; Serial components below a :pathname, a module with its own :pathname, features.
(defpackage :lib-system (:use :cl :asdf))
(in-package :lib-system)

(defsystem :lib
  :depends-on (#:util)
  :pathname "src"
  :serial t
  :components ((:file "package")
               (:module "parts" :pathname "pieces" :components ((:file "part")))
               (:file "code" :if-feature :sbcl)
               (:file "plain" :if-feature (:not :sbcl))
               #+sbcl (:file "native")
               (:static-file "README")))
