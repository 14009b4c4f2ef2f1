(in-package :tidy-fetch-deliver)

(defun fetch-with-some-arm (?object ?location arms)
  "Fetch ?OBJECT with each of ARMS in turn until one can; the arm and the attempts made."
  (let ((attempts 0))
    (dolist (?arm arms (cpl:fail 'common-fail:object-unfetchable
                                 :description "no arm could fetch the object"))
      (incf attempts)
      (cpl:with-failure-handling
          ((common-fail:object-unfetchable (e)
             (roslisp:ros-warn (tidy transport) "fetching with ~a failed: ~a" ?arm e)
             (return nil)))
        (exe:perform (desig:an action
                               (type fetching)
                               (object ?object)
                               (location ?location)
                               (arm ?arm)))
        (return-from fetch-with-some-arm (values ?arm attempts))))))

(cpl:def-cram-function transport (?object ?search-location ?delivery-location)
  "Fetch ?OBJECT from ?SEARCH-LOCATION and deliver it to ?DELIVERY-LOCATION."
  (assert ?object () "transporting needs an object")
  (let* ((parameters (make-instance 'transport-parameters))
         (arms (arms-to-try parameters)))
    (assert (consp arms) (arms) "no arm to transport with")
    (cram-occasions-events:on-event
     (make-instance 'cram-plan-occasions-events:robot-state-changed :reason :transporting))
    (destructuring-bind (first-arm &rest other-arms) arms
      (roslisp:ros-info (tidy transport) "fetching with ~a, else ~a" first-arm other-arms))
    (multiple-value-bind (?arm attempts)
        (fetch-with-some-arm ?object ?search-location arms)
      (roslisp:ros-info (tidy transport) "fetched with ~a in ~d attempts" ?arm attempts)
      (exe:perform (desig:an action
                             (type delivering)
                             (object ?object)
                             (target ?delivery-location)
                             (arm ?arm))))))
