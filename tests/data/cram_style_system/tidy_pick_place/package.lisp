(defpackage :tidy-pick-place
  (:nicknames #:tidy-pp #:tpp)
  (:use #:common-lisp #:cram-prolog)
  (:export #:pick-up #:place #:park-arms
           #:grasp-parameters #:approach-pose #:default-arm #:*side-grasps* #:*default-arm*))
