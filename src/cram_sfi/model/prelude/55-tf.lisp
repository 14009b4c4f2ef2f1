;;;; CRAM's coordinate frames (cram-tf). Its code listens to and broadcasts ROS's tf, so the
;;;; system is never loaded; its package stands here with the real one's name and exports
;;;; (cram_common/cram_tf/src/package.lisp), so that plans naming cram-tf:... read the symbols
;;;; they would read over the real system. It defines none of them: the default model has the
;;;; robot's current pose (a reasoning subroutine), the rest is unknown.

(defpackage :cram-tf
  (:use :common-lisp)
  (:export #:make-euclidean-distance-filter
           #:make-tf-broadcaster #:add-transform #:remove-transform #:publish-transforms
           #:start-publishing-transforms #:stop-publishing-transforms
           #:poses-equal-p #:frame-to-pose-in-fixed-frame
           #:pose->flat-list #:pose->flat-list-w-first #:pose->list
           #:flat-list->pose #:flat-list-w-first->pose #:list->pose
           #:ensure-pose-in-frame #:ensure-point-in-frame #:translate-pose #:rotate-pose
           #:tf-frame-converged #:pose->transform-stamped #:transform-stamped-inv
           #:multiply-transform-stampeds #:strip-transform-stamped #:copy-transform-stamped
           #:translate-transform-stamped #:pose-stamped->transform-stamped #:apply-transform
           #:pose #:pose-stamped #:position #:orientation #:poses-equal #:location-pose
           #:robot-current-pose
           #:*transformer* #:*tf-default-timeout*
           #:*fixed-frame* #:*robot-base-frame* #:*odom-frame*
           #:*robot-torso-frame* #:*robot-torso-joint*
           #:*robot-left-tool-frame* #:*robot-right-tool-frame*
           #:*broadcaster* #:*tf-broadcasting-enabled* #:*tf-broadcasting-topic*
           #:*tf-broadcasting-interval*
           #:visualize-marker))
