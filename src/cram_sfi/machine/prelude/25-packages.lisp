;;;; Iterating over packages' symbols.

(in-package :common-lisp-user)

(defmacro do-symbols ((var &optional (package '*package*) result) &body body)
  `(dolist (,var (sfi-impl::%package-symbols ,package '(:internal :external :inherited))
                 ,result)
     ,@body))

(defmacro do-external-symbols ((var &optional (package '*package*) result) &body body)
  `(dolist (,var (sfi-impl::%package-symbols ,package '(:external)) ,result)
     ,@body))

(defmacro do-all-symbols ((var &optional result) &body body)
  `(dolist (,var (sfi-impl::%all-symbols) ,result)
     ,@body))

(defmacro with-package-iterator ((name package-list-form &rest symbol-types) &body body)
  "(NAME) gives T, a symbol, its status and its package, then NIL when all were given."
  (let ((entries (gensym "ENTRIES")))
    `(let ((,entries (sfi-impl::%package-iterator-entries ,package-list-form
                                                          ',symbol-types)))
       (macrolet ((,name ()
                    '(if ,entries
                         (values-list (cons t (pop ,entries)))
                         nil)))
         ,@body))))
