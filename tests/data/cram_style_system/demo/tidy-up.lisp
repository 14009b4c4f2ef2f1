(in-package :tidy-up-demo)

(defparameter *where-things-belong*
  '((:cup . :cupboard) (:bowl . :cupboard) (:spoon . :drawer)))

(def-top-level-cram-function tidy-up (?objects ?area)
  "Transport each of ?OBJECTS from ?AREA to where it belongs."
  (dolist (?object ?objects)
    (let* ((?place (cdr (assoc ?object *where-things-belong*)))
           (?target (desig:a location (on ?place))))
      (with-failure-handling
          ((common-fail:high-level-failure (e)
             (roslisp:ros-warn (tidy demo) "could not tidy up ~a: ~a" ?object e)
             (return)))
        (exe:perform (desig:an action
                               (type transporting)
                               (object ?object)
                               (location ?area)
                               (target ?target)))))))

#-(or sbcl ccl)
(error "The tidy-up demo needs SBCL or CCL.")
