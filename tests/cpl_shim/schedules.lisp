;;;; schedules.lisp -- run a CRAM-style plan under every fault schedule, with the CPL shim.
;;;;
;;;; For tests/test_witness_differential.py: the plans of tests/worst_case_plans.py, rewritten
;;;; by that test so that each `exe:perform`, `cpl:fail` and declining handler names its source
;;;; position (LINE:COLUMN as cram-sfi reports it): `(perform-at SITE designator)`,
;;;; `(fail-at SITE datum)`, `(note-decline condition CLAUSE-SITE)`.  The program defines the
;;;; failure types (package COMMON-FAIL) and *FAILURES* before the plan, and ends with
;;;; `(every-schedule-report '(plan ...))`.
;;;;
;;;; A fault schedule gives each perform, in the order they run, an outcome: 0 succeeds, i > 0
;;;; fails with the i-th failure of the motion (in a child task, as a perform does); missing
;;;; outcomes succeed.  Every schedule is run once.  Each run's line is
;;;;   PLAN <TAB> OUTCOMES <TAB> RETURNED
;;;;   PLAN <TAB> OUTCOMES <TAB> FAILURE ORIGIN HANDLER...
;;;; OUTCOMES the schedule's outcomes joined by commas, FAILURE the escaping condition's type
;;;; (PACKAGE:NAME), ORIGIN the site where it was first signalled, then the clauses that took it
;;;; and declined it (returned normally), oldest first.

(defpackage :cram-executive (:use :common-lisp) (:nicknames :exe) (:export #:perform))
(defpackage :roslisp (:use :common-lisp) (:export #:ros-info #:ros-warn))
(export (intern "A" :cram-designators) :cram-designators)

(defmacro roslisp:ros-info (&rest arguments)
  (declare (ignore arguments))
  nil)

(defmacro cram-designators::a (kind &rest properties)
  `'(,kind ,@properties))

(defpackage :schedule-driver
  (:use :common-lisp)
  (:export #:perform-at #:fail-at #:note-decline #:every-schedule-report #:*failures*))

(in-package :schedule-driver)

(defvar *failures* '() "(MOTION-NAME failure-type...) for each motion type, by name.")
(defvar *schedule* '())
(defvar *alternatives* '() "How many failures each perform run so far could choose from.")
(defvar *origins* (make-hash-table :test 'eq) "condition -> where it was first signalled")
(defvar *declines* (make-hash-table :test 'eq) "condition -> clauses that declined it, newest first")

(defun note-origin (condition site)
  (unless (gethash condition *origins*)
    (setf (gethash condition *origins*) site))
  condition)

(defun note-decline (condition site)
  (unless (equal (first (gethash condition *declines*)) site)
    (push site (gethash condition *declines*)))
  nil)

(defun fail-at (site datum)
  "cpl:fail of a failure type or of a condition (signalled again: its origin stays)."
  (cpl:fail (note-origin (if (typep datum 'condition) datum (make-condition datum)) site)))

(cpl:def-cram-function fail-as-task (failure site)
  (fail-at site failure))

(defun motion-type (designator)
  (symbol-name (second (find "TYPE" (rest designator) :key (lambda (p) (symbol-name (first p)))
                                                       :test #'string=))))

(defun perform-at (site designator)
  (let ((failures (rest (assoc (motion-type designator) *failures* :test #'string=)))
        (choice (if *schedule* (pop *schedule*) 0)))
    (push (length failures) *alternatives*)
    (if (zerop choice) :done (fail-as-task (nth (1- choice) failures) site))))

(defun qualified-name (symbol)
  (format nil "~A:~A" (package-name (symbol-package symbol)) (symbol-name symbol)))

(defun run-schedule (plan schedule)
  "The ending of one run (a description) and how many failures each perform could choose."
  (setf *schedule* schedule *alternatives* '())
  (clrhash *origins*)
  (clrhash *declines*)
  (let ((escaped (handler-case (progn (funcall plan) nil)
                   (serious-condition (condition) condition))))
    (values (if escaped
                (format nil "~A ~A~{ ~A~}" (qualified-name (type-of escaped))
                        (gethash escaped *origins* "-") (reverse (gethash escaped *declines*)))
                "RETURNED")
            (reverse *alternatives*))))

(defun every-schedule (plan)
  "One line per fault schedule of PLAN.  A run with the schedule PREFIX lets every later
perform succeed; each of those performs is where the schedules extending PREFIX by one
failure branch off."
  (let ((pending (list '()))
        (lines '()))
    (loop while pending
          do (let ((prefix (pop pending)))
               (multiple-value-bind (ending alternatives) (run-schedule plan prefix)
                 (push (format nil "~A~C~{~A~^,~}~C~A" (symbol-name plan) #\Tab prefix #\Tab
                               ending)
                       lines)
                 (loop for position from (length prefix) below (length alternatives)
                       do (loop for choice from 1 to (nth position alternatives)
                                do (push (append prefix
                                                 (make-list (- position (length prefix))
                                                            :initial-element 0)
                                                 (list choice))
                                         pending))))))
    (nreverse lines)))

(defun every-schedule-report (plans)
  (format nil "~{~A~%~}" (loop for plan in plans append (every-schedule plan))))
