(in-package :fd-plans)

(cpl:def-cram-function transport (?object ?search-location ?delivery-location
                                  &key ((:arm ?arm)) ((:container ?container))
                                       ((:delivery-robot-location ?delivery-robot-location)))
  "Bring ?OBJECT from ?SEARCH-LOCATION to ?DELIVERY-LOCATION with ?ARM. When the object
is kept in ?CONTAINER, open the container first and close it again at the end, whether
the transport succeeded or not."
  (when ?container
    (exe:perform (desig:an action (type accessing) (container ?container) (arm ?arm))))
  (unwind-protect
       (let* ((?found (exe:perform (desig:an action (type searching) (object ?object)
                                             (location ?search-location))))
              (?held (exe:perform (desig:an action (type fetching) (object ?found)
                                            (arm ?arm)))))
         (exe:perform (desig:an action (type delivering) (object ?held)
                                (target ?delivery-location) (arm ?arm)
                                (robot-location ?delivery-robot-location))))
    (when ?container
      (exe:perform (desig:an action (type sealing) (container ?container) (arm ?arm))))))
