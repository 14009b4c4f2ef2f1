;;;; Definition macros over the machine's primitives: places (DEFSETF, DEFINE-SETF-EXPANDER,
;;;; DEFINE-MODIFY-MACRO), symbol macros, compiler macros. A setf expander is a function of
;;;; (form env) that returns the list of GET-SETF-EXPANSION's five values.

(in-package :common-lisp-user)

(defun sfi-impl::constant-form-p (form)
  (or (keywordp form) (numberp form) (stringp form) (characterp form) (member form '(t nil))
      (and (consp form) (eq (car form) 'quote))))

(defun sfi-impl::setf-temporaries (arguments)
  "For a place's argument forms: what stands for each in the storing form (a constant stands
for itself, anything else for a fresh temporary), and the temporaries with their forms."
  (let ((standing '()) (temporaries '()) (forms '()))
    (dolist (argument arguments)
      (if (sfi-impl::constant-form-p argument)
          (push argument standing)
          (let ((temporary (gensym "G")))
            (push temporary standing)
            (push temporary temporaries)
            (push argument forms))))
    (values (nreverse standing) (nreverse temporaries) (nreverse forms))))

(defun sfi-impl::without-environment (lambda-list)
  "LAMBDA-LIST without its &environment parameter, and that parameter (or NIL)."
  (let ((tail (member '&environment lambda-list)))
    (if tail
        (values (append (ldiff lambda-list tail) (cddr tail)) (second tail))
        (values lambda-list nil))))

(defmacro define-setf-expander (access-fn lambda-list &body body)
  (let ((form (gensym "FORM")) (env (gensym "ENV")))
    `(progn
       (sfi-impl::%define-setf-expander
        ',access-fn
        (let ((expander (sfi-impl::%macro-lambda ,access-fn ,lambda-list ,@body)))
          (lambda (,form ,env)
            (multiple-value-list (funcall expander ,form ,env)))))
       ',access-fn)))

(defmacro defsetf (access-fn &rest rest)
  (if (and rest (symbolp (first rest)) (first rest))
      `(sfi-impl::%define-setf-expander
        ',access-fn (sfi-impl::short-setf-expander ',access-fn ',(first rest)))
      (destructuring-bind (lambda-list store-variables &body body) rest
        (multiple-value-bind (parameters env-parameter) (sfi-impl::without-environment lambda-list)
          (let ((form (gensym "FORM")) (env (gensym "ENV")))
            `(sfi-impl::%define-setf-expander
              ',access-fn
              (lambda (,form ,env)
                (declare (ignorable ,env))
                (sfi-impl::long-setf-expansion
                 ',access-fn ,form ',store-variables
                 (lambda (standing stores)
                   (let (,@(when env-parameter `((,env-parameter ,env))))
                     (apply (lambda ,store-variables
                              (destructuring-bind ,parameters standing ,@body))
                            stores)))))))))))

(defun sfi-impl::short-setf-expander (access-fn update-fn)
  (lambda (form env)
    (declare (ignore env))
    (multiple-value-bind (standing temporaries forms) (sfi-impl::setf-temporaries (cdr form))
      (let ((store (gensym "NEW")))
        (list temporaries forms (list store)
              `(,update-fn ,@standing ,store)
              `(,access-fn ,@standing))))))

(defun sfi-impl::long-setf-expansion (access-fn form store-variables store-form)
  (multiple-value-bind (standing temporaries forms) (sfi-impl::setf-temporaries (cdr form))
    (let ((stores (mapcar (lambda (variable) (gensym (symbol-name variable))) store-variables)))
      (list temporaries forms stores
            (funcall store-form standing stores)
            `(,access-fn ,@standing)))))

(defmacro define-modify-macro (name lambda-list function &optional documentation)
  (declare (ignore documentation))
  (let ((place (gensym "PLACE")) (env (gensym "ENV"))
        (arguments (sfi-impl::lambda-list-variables lambda-list))
        (rest (second (member '&rest lambda-list))))
    `(defmacro ,name (,place ,@lambda-list &environment ,env)
       (sfi-impl::modify-expansion ,place ,env ',function
                                   (list* ,@(remove rest arguments) ,rest)))))

(defun sfi-impl::lambda-list-variables (lambda-list)
  (let ((variables '()))
    (dolist (item lambda-list (nreverse variables))
      (unless (member item '(&optional &rest &key &aux &allow-other-keys))
        (push (if (consp item) (first item) item) variables)))))

(defun sfi-impl::modify-expansion (place env function arguments)
  (multiple-value-bind (temporaries forms stores store-form access-form)
      (get-setf-expansion place env)
    `(let* (,@(mapcar #'list temporaries forms)
            (,(first stores) (,function ,access-form ,@arguments)))
       ,store-form)))

(defmacro define-symbol-macro (symbol expansion)
  `(sfi-impl::%define-symbol-macro ',symbol ',expansion))

(defmacro define-compiler-macro (name lambda-list &body body)
  `(sfi-impl::%define-compiler-macro
    ',name (sfi-impl::%macro-lambda ,(if (consp name) (second name) name) ,lambda-list ,@body)))

(defmacro with-compilation-unit ((&rest options) &body body)
  "Compiling defers no warnings here: the body runs as it is."
  (declare (ignore options))
  `(progn ,@body))

(defconstant lambda-list-keywords
  '(&allow-other-keys &aux &body &environment &key &optional &rest &whole))
