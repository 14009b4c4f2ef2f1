(defsystem "util" :version "1.2" :components ((:file "util")))
