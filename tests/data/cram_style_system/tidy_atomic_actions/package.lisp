(defpackage :tidy-atomic-actions
  (:nicknames #:taa #:tidy-atomic)
  (:use #:common-lisp #:cram-language)
  (:shadowing-import-from #:cram-language #:sleep)
  (:export #:go-to #:look-at #:detect #:move-tcp #:open-gripper #:grip
           #:*gripper-effort* #:*collision-mode*))
