;;;; A Prolog interpreter for CRAM's fact groups (R20), written from CPL.md in the machine's
;;;; Lisp, so that LISP-FUN can call any plan code (symbolic values and forks included).
;;;;
;;;; Terms are Lisp data; a symbol whose name starts with ? is a variable (? and ?_ are
;;;; anonymous: each occurrence is new and never bound). Bindings are an alist
;;;; ((variable . value) ...). The solver is written in continuation-passing style: (prove goal
;;;; bindings success) calls SUCCESS with the bindings of each solution, depth first, in rule
;;;; order, goals left to right; returning from PROVE is backtracking. A search that wants
;;;; only the first solution (once, ->, not, groundings) leaves with a non-local exit.
;;;;
;;;; Deviations from CRAM's Prolog: PROLOG returns a list of all solutions, not a lazy list
;;;; (CUT:LAZY-CAR and friends work on it); solutions bind only the query's own variables;
;;;; there is no occurs check. A predicate no rule and no builtin defines is a reasoning
;;;; subroutine under the worst case: it fails, or succeeds once binding its unbound
;;;; variables to fresh symbolic values (see PROVE-UNKNOWN).

(in-package :cram-prolog)

;;; Variables and bindings

(defun variable-p (term)
  (and (symbolp term) (not (keywordp term))
       (let ((name (symbol-name term)))
         (and (> (length name) 0) (char= (char name 0) #\?)))))

(defun anonymous-p (variable)
  (let ((name (symbol-name variable)))
    (or (string= name "?") (string= name "?_"))))

(defun walk (term bindings)
  "TERM, or what the variable TERM is bound to, followed through variables."
  (loop while (variable-p term)
        do (let ((binding (assoc term bindings)))
             (if binding
                 (setq term (cdr binding))
                 (return))))
  term)

(defun bind (variable value bindings)
  (if (anonymous-p variable)
      bindings
      (acons variable value bindings)))

(defun instantiate (term bindings)
  "TERM with every bound variable replaced by its value, recursively."
  (let ((term (walk term bindings)))
    (if (consp term)
        (cons (instantiate (car term) bindings) (instantiate (cdr term) bindings))
        term)))

(defun term-variables (term &optional found)
  "The named variables of TERM, in order of first occurrence, after FOUND."
  (cond ((variable-p term)
         (if (or (anonymous-p term) (member term found)) found (append found (list term))))
        ((consp term) (term-variables (cdr term) (term-variables (car term) found)))
        (t found)))

;;; Unification

(defun unify (x y bindings)
  "BINDINGS extended so that X and Y are equal, or :NO-MATCH. Variables are tested first:
comparing a symbolic value with anything is a question for the machine."
  (let ((x (walk x bindings))
        (y (walk y bindings)))
    (cond ((variable-p x)
           (if (and (variable-p y) (eq x y)) bindings (bind x y bindings)))
          ((variable-p y) (bind y x bindings))
          ((consp x) (if (consp y) (unify-conses x y bindings) :no-match))
          ((consp y) :no-match)
          ((equal x y) bindings)
          (t :no-match))))

(defun unify-conses (x y bindings)
  (let ((bindings (unify (car x) (car y) bindings)))
    (if (eq bindings :no-match)
        :no-match
        (unify (cdr x) (cdr y) bindings))))

(defun rename-variables (term)
  "TERM with each named variable replaced by a new one: a rule is renamed apart per use."
  (let ((renaming '()))
    (labels ((rename (term)
               (cond ((and (variable-p term) (not (anonymous-p term)))
                      (let ((known (assoc term renaming)))
                        (if known
                            (cdr known)
                            (let ((fresh (make-symbol (symbol-name term))))
                              (push (cons term fresh) renaming)
                              fresh))))
                     ((consp term) (cons (rename (car term)) (rename (cdr term))))
                     (t term))))
      (rename term))))

;;; The solver

(defun prove-all (goals bindings success)
  "(and goal...): each solution of the first goal, then the rest with its bindings."
  (if (null goals)
      (funcall success bindings)
      (prove (first goals) bindings
             (lambda (solution) (prove-all (rest goals) solution success)))))

(defun prove (goal bindings success)
  "Call SUCCESS with the bindings of each solution of GOAL, in order."
  (let* ((goal (walk goal bindings))
         (goal (if (and (symbolp goal) goal) (list goal) goal)))
    (unless (and (consp goal) (symbolp (car goal)))
      (error "PROLOG: ~s is not a goal (predicate argument...)" goal))
    (let ((rules (assoc (car goal) (sfi-impl::rule-index))))
      (if rules
          (prove-with-rules goal (cdr rules) bindings success)
          (let ((handler (builtin-handler (car goal))))
            (if handler
                (funcall handler (cdr goal) bindings success)
                (prove-unknown goal bindings success)))))))

(defun prove-with-rules (goal rules bindings success)
  "Each rule (head goal...) in order, renamed apart, whose head unifies with GOAL."
  (dolist (rule rules)
    (let* ((renamed (rename-variables rule))
           (matched (unify goal (car renamed) bindings)))
      (unless (eq matched :no-match)
        (prove-all (cdr renamed) matched success)))))

(defun first-solution (goals bindings)
  "(bindings) of the first solution of GOALS, or NIL; the search stops at it."
  (block search
    (prove-all goals bindings (lambda (solution) (return-from search (list solution))))
    nil))

(defun succeed-if-unified (x y bindings success)
  (let ((unified (unify x y bindings)))
    (unless (eq unified :no-match)
      (funcall success unified))))

;;; The worst case for a predicate nobody defines

(defvar sfi-impl::*assumed-predicates* '()
  "The predicates this path assumed under the worst case (no rule and no builtin defines
them), each once, newest first.")

(defun sfi-impl::note-assumed-predicate (predicate)
  (unless (member predicate sfi-impl::*assumed-predicates*)
    (push predicate sfi-impl::*assumed-predicates*)))

(defun prove-unknown (goal bindings success)
  "A reasoning subroutine: it fails, or succeeds once with its unbound variables bound to
fresh symbolic values. The choice forks directly, like an injected outcome."
  (sfi-impl::note-assumed-predicate (car goal))
  (when (eq (sfi-impl::%choose '(:fails :succeeds)) :succeeds)
    (funcall success (bind-fresh-values (term-variables (instantiate goal bindings))
                                        bindings))))

(defun bind-fresh-values (variables bindings)
  (dolist (variable variables bindings)
    (setq bindings (bind variable (sfi:sym-value (subseq (symbol-name variable) 1)) bindings))))

;;; Builtins: control by the name of the predicate (plans read them in their own packages),
;;; designator predicates by their symbols.

(defun builtin-handler (predicate)
  (cdr (or (assoc predicate '((spec:property . prove-property)
                              (desig:desig-prop . prove-property)
                              (desig:current-designator . prove-current-designator)))
           (assoc (symbol-name predicate)
                  '(("AND" . prove-all) ("OR" . prove-or) ("->" . prove-if-then-else)
                    ("ONCE" . prove-once) ("NOT" . prove-not) ("TRUE" . prove-true)
                    ("FAIL" . prove-fail) ("EQUAL" . prove-equal) ("==" . prove-identical)
                    ("MEMBER" . prove-member) ("LISP-FUN" . prove-lisp-fun)
                    ("LISP-PRED" . prove-lisp-pred) ("LISP-TYPE" . prove-lisp-type)
                    ("BOUND" . prove-bound) ("GROUND" . prove-ground)
                    ("FINDALL" . prove-findall) ("FORALL" . prove-forall))
                  :test #'string=))))

(defun prove-or (goals bindings success)
  "(or goal...): the solutions of each goal in turn."
  (dolist (goal goals)
    (prove goal bindings success)))

(defun prove-if-then-else (arguments bindings success)
  "(-> condition then [else]): THEN with the first solution of CONDITION, else ELSE (none:
fail)."
  (destructuring-bind (condition then &optional (else nil else-p)) arguments
    (let ((found (first-solution (list condition) bindings)))
      (cond (found (prove then (first found) success))
            (else-p (prove else bindings success))))))

(defun prove-once (goals bindings success)
  "(once goal...): the first solution only."
  (let ((found (first-solution goals bindings)))
    (when found
      (funcall success (first found)))))

(defun prove-not (goals bindings success)
  "(not goal...): negation as failure; binds nothing."
  (unless (first-solution goals bindings)
    (funcall success bindings)))

(defun prove-true (arguments bindings success)
  (declare (ignore arguments))
  (funcall success bindings))

(defun prove-fail (arguments bindings success)
  (declare (ignore arguments bindings success))
  nil)

(defun prove-equal (arguments bindings success)
  "(equal x y): X and Y unify."
  (succeed-if-unified (first arguments) (second arguments) bindings success))

(defun prove-identical (arguments bindings success)
  "(== x y): X and Y are equal as they are, binding nothing."
  (when (equal (instantiate (first arguments) bindings)
               (instantiate (second arguments) bindings))
    (funcall success bindings)))

(defun prove-member (arguments bindings success)
  "(member x list): X unifies with each element of LIST in turn."
  (destructuring-bind (element list) arguments
    (loop for rest = (walk list bindings) then (walk (cdr rest) bindings)
          while (consp rest)
          do (succeed-if-unified element (car rest) bindings success))))

(defun lisp-function (designator)
  "The function a rule names: a symbol, (function name) or a lambda expression."
  (cond ((symbolp designator) designator)
        ((and (consp designator) (eq (car designator) 'function)) (second designator))
        ((and (consp designator) (eq (car designator) 'lambda))
         (eval (list 'function designator)))
        (t (error "PROLOG: ~s does not name a function" designator))))

(defun call-lisp (call bindings)
  "Apply the function of CALL, (function argument...), to the instantiated arguments."
  (let ((call (instantiate call bindings)))
    (apply (lisp-function (car call)) (cdr call))))

(defun prove-lisp-fun (arguments bindings success)
  "(lisp-fun function argument... ?result): ?RESULT unifies with the function's value."
  (let ((result (call-lisp (butlast arguments) bindings)))
    (succeed-if-unified (car (last arguments)) result bindings success)))

(defun prove-lisp-pred (arguments bindings success)
  "(lisp-pred function argument...): the function returns true."
  (when (call-lisp arguments bindings)
    (funcall success bindings)))

(defun prove-lisp-type (arguments bindings success)
  "(lisp-type x type): X is of TYPE."
  (when (typep (instantiate (first arguments) bindings) (instantiate (second arguments) bindings))
    (funcall success bindings)))

(defun prove-bound (arguments bindings success)
  (unless (variable-p (walk (first arguments) bindings))
    (funcall success bindings)))

(defun prove-ground (arguments bindings success)
  (unless (term-variables (instantiate (first arguments) bindings))
    (funcall success bindings)))

(defun prove-findall (arguments bindings success)
  "(findall template goal ?result): ?RESULT unifies with TEMPLATE for every solution."
  (destructuring-bind (template goal result) arguments
    (let ((found '()))
      (prove goal bindings (lambda (solution) (push (instantiate template solution) found)))
      (succeed-if-unified result (reverse found) bindings success))))

(defun prove-forall (arguments bindings success)
  "(forall condition action): ACTION holds for every solution of CONDITION."
  (destructuring-bind (condition action) arguments
    (prove-not (list (list 'and condition (list 'not action))) bindings success)))

;;; Designator predicates

(defun prove-property (arguments bindings success)
  "(spec:property designator (key value)): each property of the designator, in order."
  (destructuring-bind (designator pattern) arguments
    (let ((designator (walk designator bindings)))
      (when (desig:designator-p designator)
        (dolist (property (desig:properties designator))
          (succeed-if-unified pattern property bindings success))))))

(defun prove-current-designator (arguments bindings success)
  "(desig:current-designator designator ?current): the newest designator of its chain."
  (destructuring-bind (designator current) arguments
    (let ((designator (walk designator bindings)))
      (when (desig:designator-p designator)
        (succeed-if-unified current (desig:current-desig designator) bindings success)))))

;;; Queries

(defun solution-bindings (variables solution)
  "The bound VARIABLES with their instantiated values, in order."
  (loop for variable in variables
        for value = (walk variable solution)
        unless (and (variable-p value) (eq value variable))
          collect (cons variable (instantiate value solution))))

(defun prolog (query &optional bindings)
  "Every solution of QUERY, in order, as a list of binding alists (CRAM's is lazy)."
  (let ((variables (term-variables query (mapcar #'car bindings)))
        (solutions '()))
    (prove query bindings
           (lambda (solution) (push (solution-bindings variables solution) solutions)))
    (reverse solutions)))

(defun sfi-impl::action-grounding (designator)
  "R20: the grounding (function argument...) of the first solution of
(desig:action-grounding designator ?grounding), or NIL when there is none."
  (let ((found (first-solution (list (list 'desig:action-grounding designator '?grounding))
                               '())))
    (when found
      (instantiate '?grounding (first found)))))

;;; The utilities plans use on solutions

(defun cut:var-value (variable bindings)
  "The value of VARIABLE in BINDINGS, instantiated; the variable itself when unbound."
  (instantiate variable bindings))

(defun cut:is-var (term)
  (variable-p term))

(defun cut:lazy-car (list) (car list))

(defun cut:lazy-cdr (list) (cdr list))

(defun cut:force-ll (list) list)

(defun cut:lazy-mapcar (function list &rest lists)
  (apply #'mapcar function list lists))

(defun cut:lazy-elt (list index) (nth index list))
