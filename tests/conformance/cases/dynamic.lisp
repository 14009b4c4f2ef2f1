;;;; Dynamic (special) variables: defvar, defparameter, special declarations.

;;; case: defvar-returns-name
(defvar *dv* 1)

;;; case: defvar-value
(defvar *dv* 1)
*dv*

;;; case: defvar-does-not-reassign
(defvar *dv* 1)
(defvar *dv* 2)
*dv*

;;; case: defvar-without-value-is-unbound
(defvar *unset*)
(boundp '*unset*)

;;; case: defvar-without-value-reference-signals
(defvar *unset*)
*unset*

;;; case: defparameter-returns-name
(defparameter *dp* 1)

;;; case: defparameter-reassigns
(defparameter *dp* 1)
(defparameter *dp* 2)
*dp*

;;; case: special-let-seen-by-called-function
(defvar *depth* 0)
(defun current-depth () *depth*)
(let ((*depth* 3)) (current-depth))

;;; case: special-let-restored-after-exit
(defvar *depth* 0)
(let ((*depth* 3)) *depth*)
*depth*

;;; case: special-nested-lets
(defvar *level* 0)
(defun level () *level*)
(let ((*level* 1))
  (list (level) (let ((*level* 2)) (level)) (level)))

;;; case: special-setq-inside-let-is-local-to-binding
(defvar *sv* 'global)
(let ((*sv* 'bound))
  (setq *sv* 'assigned))
*sv*

;;; case: special-setq-without-let-changes-global
(defvar *sv* 'global)
(defun assign-sv () (setq *sv* 'assigned))
(assign-sv)
*sv*

;;; case: special-restored-after-throw
(defvar *mode* 'normal)
(catch 'out
  (let ((*mode* 'special))
    (throw 'out *mode*)))
(list *mode*)

;;; case: special-restored-after-return-from
(defvar *mode* 'normal)
(block b
  (let ((*mode* 'special))
    (return-from b nil)))
*mode*

;;; case: special-restored-after-go
(defvar *mode* 'normal)
(tagbody
   (let ((*mode* 'special))
     (go out))
 out)
*mode*

;;; case: special-restored-after-error
(defvar *mode* 'normal)
(ignore-errors
 (let ((*mode* 'special))
   (error "boom")))
*mode*

;;; case: special-value-seen-in-cleanup
(defvar *mode* 'normal)
(let ((seen nil))
  (catch 'out
    (let ((*mode* 'special))
      (unwind-protect (throw 'out nil)
        (setq seen *mode*))))
  (list seen *mode*))

;;; case: declare-special-in-let
(defun read-dyn () (declare (special dyn)) dyn)
(let ((dyn 42))
  (declare (special dyn))
  (read-dyn))

;;; case: declare-special-in-function-parameter
(defun read-param () (declare (special p)) p)
(defun bind-param (p) (declare (special p)) (read-param))
(bind-param 'from-parameter)

;;; case: lexical-binding-not-seen-by-called-function
(defvar *shadow* 'global)
(defun read-shadow () *shadow*)
(let ((x 'lexical))
  (list x (read-shadow)))

;;; case: special-let-star-sequential
(defvar *a* 1)
(defun read-a () *a*)
(let* ((*a* 10) (b (read-a)))
  b)

;;; case: closure-sees-dynamic-value-at-call-time
(defvar *ctx* 'outside)
(let ((f (let ((*ctx* 'at-creation)) (lambda () *ctx*))))
  (list (funcall f) (let ((*ctx* 'at-call)) (funcall f))))

;;; case: defparameter-in-function-body
(defparameter *counter* 0)
(defun bump () (setq *counter* (+ *counter* 1)))
(bump)
(bump)
*counter*

;;; case: symbol-value-of-special
(defvar *sym-val* 'v)
(let ((*sym-val* 'bound)) (symbol-value '*sym-val*))

;;; case: boundp-of-defvar
(defvar *b* nil)
(list (boundp '*b*) (boundp 'never-bound-anywhere))

;;; case: defconstant-value
(defconstant +limit+ 10)
(* +limit+ 2)

;;; case: defconstant-returns-name
(defconstant +limit+ 10)
