(in-package :failing-handler-plans)

;;; The recovery inside the handler can fail too; that failure escapes, because what a handler
;;; signals is seen only by the clusters outside its own (CPL.md R4, R11).
(cpl:def-cram-function grasp-cup ()
  (cpl:with-failure-handling
      ((common-fail:gripper-low-level-failure (e)
         (declare (ignore e))
         (exe:perform (desig:a motion (type opening) (gripper :left)))
         (return :released)))
    (exe:perform (desig:a motion (type gripping) (gripper :left)))))

;;; The first clause turns a perception failure into a high-level failure, which the sibling
;;; clause does not see (conformance case 4); the parent type PERCEPTION-LOW-LEVEL-FAILURE
;;; is not handled at all.
(cpl:def-cram-function search-cup ()
  (cpl:with-failure-handling
      ((common-fail:perception-object-not-found (e)
         (cpl:fail 'common-fail:object-nowhere-to-be-found :description e))
       (common-fail:high-level-failure (e)
         (return (list :lost e))))
    (exe:perform (desig:a motion (type detecting) (object :cup)))))
