(in-package :tidy-recovery)

(defmacro with-retries-on ((counter retries location failure-type
                            &key (give-up ''tidy-fail:retries-exhausted))
                           &body body)
  "Run BODY. When it fails with FAILURE-TYPE, run it again with the next solution of the
location designator in the variable LOCATION, at most RETRIES times (the retry counter is
named COUNTER). When the retries or the solutions run out, fail with GIVE-UP."
  (let ((next (gensym "NEXT")))
    `(with-retry-counters ((,counter ,retries))
       (with-failure-handling
           ((,failure-type (e)
              (roslisp:ros-warn (tidy recovery) "~a: ~a" ',counter e)
              (do-retry ,counter
                (let ((,next (desig:next-solution ,location)))
                  (when ,next
                    (setf ,location ,next)
                    (retry))))
              (fail ,give-up :description (format nil "~a: no more solutions" ',counter)
                             :attempts (1+ ,retries))))
         ,@body))))

(defmacro with-perception-retries ((retries) &body body)
  "Run BODY; when perception fails, look again, at most RETRIES times, then fail with
tidy-fail:nothing-found. The retry counter is hidden: its name is a fresh symbol."
  (let ((counter (gensym "PERCEPTION-RETRIES")))
    `(with-retry-counters ((,counter ,retries))
       (with-failure-handling
           ((common-fail:perception-low-level-failure (e)
              (do-retry ,counter
                (roslisp:ros-warn (tidy recovery) "perception failed (~a), again" e)
                (retry))
              (fail 'tidy-fail:nothing-found :description "perception gave up"
                                             :action :searching)))
         ,@body))))
