;;; Packages of the fetch-and-deliver plans.

(defpackage :fetch-and-deliver-reasoning
  (:nicknames #:fd-reasoning)
  (:use #:common-lisp)
  (:documentation "What the plans ask the robot's projection before they move: whether a
motion would collide. Implemented by a projection system that is not part of these files;
cram-sfi takes their worst case from cram-sfi.toml.")
  (:export #:check-navigating-collisions #:check-picking-up-collisions
           #:check-placing-collisions #:check-environment-collisions))

(defpackage :fetch-and-deliver-low-level
  (:nicknames #:fd-low-level #:fdll)
  (:use #:common-lisp)
  (:documentation "Low-level plans: picking up, placing, opening and closing containers.
They perform atomic actions and leave high-level decisions to their callers.")
  (:export #:pick-up #:place #:open-container #:close-container))

(defpackage :fetch-and-deliver-plans
  (:nicknames #:fd-plans #:fdp)
  (:use #:common-lisp)
  (:documentation "High-level plans, reached through action designators: navigating,
turning towards a target, searching, fetching, delivering, accessing and sealing
containers, and transporting, which uses all of them.")
  (:export #:navigate #:turn-towards #:search-for-object #:fetch #:deliver
           #:manipulate-container #:transport
           #:*perception-retries* #:*object-relocation-retries*))
