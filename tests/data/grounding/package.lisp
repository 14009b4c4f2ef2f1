;;; A small plan system whose action designators are grounded by rules (R20).

(defpackage :grounding-plans
  (:nicknames :gp)
  (:use :common-lisp :cram-prolog)
  (:export #:go-to #:look-at #:fetch))
