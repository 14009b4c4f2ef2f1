;;;; The standard method combination, run for a generic function's applicable methods
;;;; (sorted most specific first by the dispatcher, afters least specific first).

(in-package :common-lisp-user)

(defun sfi-impl::call-next (next arguments)
  (if next
      (funcall next arguments)
      (sfi-impl::no-next-method "CALL-NEXT-METHOD: there is no next method" arguments)))

(defun sfi-impl::method-chain (methods final)
  "A function of the arguments that runs the first method with the others as its next."
  (if (null methods)
      final
      (let ((method (first methods))
            (next (sfi-impl::method-chain (rest methods) final)))
        (lambda (arguments) (funcall method arguments next)))))

(defun sfi-impl::run-standard-combination (arounds befores primaries afters arguments)
  (let ((inner (lambda (arguments)
                 (dolist (method befores) (funcall method arguments nil))
                 (multiple-value-prog1
                     (if primaries
                         (funcall (sfi-impl::method-chain primaries nil) arguments)
                         (sfi-impl::no-next-method "no primary method is applicable"
                                                   arguments))
                   (dolist (method afters) (funcall method arguments nil))))))
    (funcall (sfi-impl::method-chain arounds inner) arguments)))

(defgeneric initialize-instance (instance &rest initargs &key &allow-other-keys))

(defmethod initialize-instance ((instance t) &rest initargs)
  (declare (ignore initargs))
  instance)

(defgeneric print-object (object stream))
