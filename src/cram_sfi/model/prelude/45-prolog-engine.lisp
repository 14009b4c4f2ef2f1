;;;; A Prolog interpreter for CRAM's fact groups (docs/semantics.md), written in the machine's
;;;; Lisp, so that LISP-FUN can call any plan code (symbolic values and forks included).
;;;;
;;;; Terms are Lisp data; a symbol whose name starts with ? is a variable (? and ?_ are
;;;; anonymous: each occurrence is new and never bound). Bindings are an alist
;;;; ((variable . value) ...). The solver is written in continuation-passing style: (prove goal
;;;; bindings success) calls SUCCESS with the bindings of each solution, depth first, in rule
;;;; order, goals left to right; returning from PROVE is backtracking. A search that wants
;;;; only the first solution (once, ->, not, groundings) leaves with a non-local exit.
;;;;
;;;; The predicates are CRAM's (cram_prolog's handlers and the fact groups of its
;;;; prolog-facts.lisp, see BUILTINS-BY-NAME), with its answers: tests/data/prolog checks them
;;;; against the real engine. Deviations from CRAM's Prolog: PROLOG returns a list of all
;;;; solutions, not a lazy list (CUT:LAZY-CAR and friends work on it); solutions bind only the
;;;; query's own variables; there is no occurs check; cut is the standard one (CRAM's, built
;;;; on conditions and restarts over lazy lists, agrees with it on the cases tested). A
;;;; predicate no rule and no builtin defines is a reasoning subroutine under the worst case:
;;;; it fails, or succeeds once binding its unbound variables to fresh symbolic values (see
;;;; PROVE-UNKNOWN); CRAM's engine fails it with a warning.

(in-package :cram-prolog)

;;; Variables and bindings

(defun variable-p (term)
  (and (plain-symbolp term) (not (plain-keywordp term))
       (let ((name (symbol-name term)))
         (and (> (length name) 0) (char= (char name 0) #\?)))))

(defun plain-consp (x)
  "CONSP of a term; a symbolic value is an atom of the term, never looked into."
  (and (not (sfi:symbolic-p x)) (consp x)))

(defun plain-symbolp (x)
  (and (not (sfi:symbolic-p x)) (symbolp x)))

(defun plain-keywordp (x)
  (and (not (sfi:symbolic-p x)) (keywordp x)))

(defun anonymous-p (variable)
  (let ((name (symbol-name variable)))
    (or (string= name "?") (string= name "?_"))))

;;; WALK, INSTANTIATE, TERM-VARIABLES, RENAMING-FOR, RENAMED, UNIFY (up to a comparison of
;;; symbolic values) and the type filter of PROVE-WITH-RULES are native (model/prolog_terms.py):
;;; they run for every rule a goal is tried against, and take terms apart only (a symbolic
;;; value is an atom of a term).

(defun walk (term bindings)
  "TERM, or what the variable TERM is bound to, followed through variables."
  (sfi-impl::%walk term bindings))

(defun bind (variable value bindings)
  (if (anonymous-p variable)
      bindings
      (acons variable value bindings)))

(defun instantiate (term bindings)
  "TERM with every bound variable replaced by its value, recursively."
  (sfi-impl::%instantiate term bindings))

(defun term-variables (term &optional found)
  "The named variables of TERM, in order of first occurrence, after FOUND (native: every
rule's are found when its fact group is defined)."
  (sfi-impl::%term-variables term found))

;;; Unification

(defun unify (x y bindings)
  "BINDINGS extended so that X and Y are equal, or :NO-MATCH (native, but for a comparison
of symbolic values: the machine's question)."
  (let ((unified (sfi-impl::%unify x y bindings)))
    (if (eq unified :symbolic)
        (unify-in-lisp x y bindings)
        unified)))

(defun unify-in-lisp (x y bindings)
  "UNIFY in the machine's Lisp. Variables are tested first: comparing a symbolic value with
anything is a question for the machine."
  (let ((x (walk x bindings))
        (y (walk y bindings)))
    (cond ((variable-p x)
           (if (and (variable-p y) (eq x y)) bindings (bind x y bindings)))
          ((variable-p y) (bind y x bindings))
          ((plain-consp x) (if (plain-consp y) (unify-conses x y bindings) :no-match))
          ((plain-consp y) :no-match)
          ((equal x y) bindings)
          (t :no-match))))

(defun unify-conses (x y bindings)
  (let ((bindings (unify-in-lisp (car x) (car y) bindings)))
    (if (eq bindings :no-match)
        :no-match
        (unify-in-lisp (cdr x) (cdr y) bindings))))

(defun renaming-for (variables)
  "A new variable for each of VARIABLES: a rule is renamed apart per use."
  (sfi-impl::%renaming-for variables))

(defun renamed (term renaming)
  "TERM with the variables of RENAMING replaced by their new ones."
  (sfi-impl::%renamed term renaming))

;;; The rule table. It is kept as the value of functions, not of special variables: functions
;;; live in the image, shared by every state, so the table is not part of any state (nor of
;;; its fingerprint). Fact groups are defined while loading, before exploration forks.

(defun sfi-impl::fact-group-table ()
  "((fact-group-name . rules) ...), in the order the fact groups were first defined."
  '())

(defun sfi-impl::rule-index ()
  "((predicate . rules) ...): the rules of every predicate, in fact-group then rule order.
Action and motion groundings are always defined: no rule means no grounding."
  '((desig:action-grounding) (desig:motion-grounding)))

(defun rule-form-p (form)
  "(<- head goal...), whatever package <- was read in."
  (and (plain-consp form) (plain-symbolp (car form)) (string= (symbol-name (car form)) "<-")
       (plain-consp (cdr form)) (plain-consp (second form))))

;; A fact group adds its rules to the index without rebuilding it (loading a system defines
;; its fact groups one after another: rebuilding at each was quadratic, 4.4 of the 5.6 s that
;; loading cram-mobile-pick-place-plans took). Only a redefinition rebuilds the index.

(defun rule-entry (rule)
  "RULE, (<- head goal...), as the engine keeps it: (variables type-guard barrier head
goal...). Its variables are found once, not at every use; see TYPE-GUARD. BARRIER is NIL,
or, for a body that cuts, the variable its cuts name (see WITH-CUT-BARRIER)."
  (let* ((barrier (when (some #'cuts-p (cddr rule)) (make-symbol "?CUT-BARRIER")))
         (body (if barrier
                   (mapcar (lambda (goal) (with-cut-barrier goal barrier)) (cddr rule))
                   (cddr rule))))
    (list* (if barrier
               (cons barrier (term-variables (cdr rule)))
               (term-variables (cdr rule)))
           (type-guard (second rule) (third rule))
           barrier (second rule) body)))

(defun type-guard (head first-goal)
  "The type K when FIRST-GOAL is (spec:property ?d (:type K)) for the first argument ?d of
HEAD (as grounding rules begin), the list of the types of an OR of such goals, else NIL."
  (let ((subject (second head)))
    (when (variable-p subject)
      (if (and (plain-consp first-goal) (plain-symbolp (car first-goal))
               (string= (symbol-name (car first-goal)) "OR") (rest first-goal))
          (let ((types (mapcar (lambda (goal) (type-asked goal subject)) (rest first-goal))))
            (unless (member nil types) types))
          (type-asked first-goal subject)))))

(defun type-asked (goal subject)
  "K when GOAL is (spec:property SUBJECT (:type K)) (or desig:desig-prop), else NIL."
  (when (and (plain-consp goal)
             (member (car goal) '(spec:property desig:desig-prop))
             (eq (second goal) subject))
    (let ((pattern (third goal)))
      (when (and (plain-consp pattern) (eq (first pattern) :type) (plain-consp (rest pattern))
                 (plain-keywordp (second pattern)) (null (cddr pattern)))
        (second pattern)))))

(defun rule-predicate (rule)
  (car (second rule)))

(defun new-predicates (index candidates)
  "The symbols of CANDIDATES that INDEX has no entry for, each once, in order."
  (let ((found '()))
    (dolist (candidate candidates (nreverse found))
      (when (and (plain-symbolp candidate) (not (sfi-impl::%assoc candidate index))
                 (not (member candidate found)))
        (push candidate found)))))

(defun index-group (index rules predicates)
  "INDEX with the entries of RULES (a new fact group's) after each predicate's older ones,
and an entry for every predicate it declares or defines that INDEX lacks, after the others."
  (let* ((heads (mapcar #'rule-predicate rules))
         (added (new-predicates index (append predicates heads)))
         (extended (append index (mapcar #'list added))))
    (if (null rules)
        extended
        (let ((entries (mapcar #'rule-entry rules)))
          (mapcar (lambda (slot)
                    (if (sfi-impl::%member (car slot) heads)  ; predicates: plain symbols
                        (cons (car slot)
                              (append (cdr slot)
                                      (loop for head in heads
                                            for entry in entries
                                            when (eq head (car slot)) collect entry)))
                        slot))
                  extended)))))

(defun reindex (table predicates)
  "The index of every rule of TABLE, with an entry for each of PREDICATES first."
  (let ((index (mapcar #'list (new-predicates '() predicates))))
    (dolist (group table index)
      (setq index (index-group index (cdr group) '())))))

(defun with-group-replaced (table name rules)
  (mapcar (lambda (group) (if (eq (car group) name) (cons name rules) group)) table))

(defun sfi-impl::register-fact-group (name predicates rules)
  "Make the rules of fact group NAME the ones the engine uses (see def-fact-group): a later
definition replaces an earlier one in its place, a new one goes last. The predicates a fact
group declares are defined from then on, even with no rule."
  ;; No variable here is assigned: the tables' functions close over them, and a closure
  ;; over an assigned variable would hold a heap cell of this state, not of the image.
  (let* ((rules (remove-if-not #'rule-form-p rules))
         (old-table (sfi-impl::fact-group-table))
         (redefined (assoc name old-table))
         (table (if redefined
                    (with-group-replaced old-table name rules)
                    (append old-table (list (cons name rules)))))
         (index (if redefined
                    (reindex table (append (mapcar #'car (sfi-impl::rule-index)) predicates))
                    (index-group (sfi-impl::rule-index) rules predicates))))
    (sfi-impl::%defun 'sfi-impl::fact-group-table (lambda () table))
    (sfi-impl::%defun 'sfi-impl::rule-index (lambda () index))
    name))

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
         (goal (if (and (plain-symbolp goal) goal) (list goal) goal)))
    (unless (and (plain-consp goal) (plain-symbolp (car goal)))
      (error "PROLOG: ~s is not a goal (predicate argument...)" goal))
    (let ((rules (sfi-impl::%assoc (car goal) (sfi-impl::rule-index)))
          (lisp-handler (sfi-impl::%assoc (car goal) (sfi-impl::prolog-handlers))))
      (cond ((sfi-impl::%member (car goal) (sfi-impl::world-predicates))
             (prove-anyhow goal bindings success))
            (lisp-handler (prove-with-lisp-handler goal (cdr lisp-handler) (cdr rules)
                                                   bindings success))
            (rules (prove-with-rules goal (cdr rules) bindings success))
            (t (let ((handler (builtin-handler (car goal))))
                 (if handler
                     (funcall handler (cdr goal) bindings success)
                     (prove-unknown goal bindings success))))))))

(defun prove-with-rules (goal rules bindings success)
  "Each rule in order whose head unifies with GOAL, renamed apart; a goal of its body is
renamed when the search reaches it (most rules fail at their first goals)."
  (let* ((of-type (sfi-impl::%rules-of-type rules goal bindings))
         (guarded (eq of-type :unfiltered)))  ; else every rule left may match
    (dolist (rule (if guarded rules of-type))
      (unless (and guarded (excluded-by-type-p (second rule) goal bindings))
        (let* ((renaming (renaming-for (first rule)))
               (matched (unify goal (renamed (fourth rule) renaming) bindings)))
          (unless (eq matched :no-match)
            (if (third rule)
                (when (cut-by-p (cdr (assoc (third rule) renaming))
                                (lambda () (prove-renamed (cddddr rule) renaming matched
                                                          success)))
                  (return))
                (prove-renamed (cddddr rule) renaming matched success))))))))

;;; Cut. A cut commits the clause it is in: the goals before it in the body and the
;;; remaining rules of the predicate are not tried again. The body's cuts (also inside and,
;;; or, and the branches of -> and *->) name a barrier, a variable renamed apart at each use
;;; of the rule, so each use has its own; once the cut's continuation is done, it throws to
;;; that barrier. A goal run apart (not, once, call, findall, a query) is its own clause.

(defun cut-goal-p (goal)
  (and (plain-consp goal) (plain-symbolp (car goal)) (string= (symbol-name (car goal)) "CUT")))

(defun transparent-goals (goal)
  "The subgoals of GOAL a cut inside commits GOAL's clause from, or NIL."
  (when (and (plain-consp goal) (plain-symbolp (car goal)))
    (let ((name (symbol-name (car goal))))
      (cond ((member name '("AND" "OR") :test #'string=) (cdr goal))
            ((member name '("->" "*->") :test #'string=) (cddr goal))))))

(defun cuts-p (goal)
  "GOAL cuts its clause."
  (or (and (cut-goal-p goal) (null (cdr goal)))
      (some #'cuts-p (transparent-goals goal))))

(defun with-cut-barrier (goal barrier)
  "GOAL with each of its cuts naming BARRIER."
  (cond ((and (cut-goal-p goal) (null (cdr goal))) (list (car goal) barrier))
        ((transparent-goals goal)
         (let ((kept (ldiff goal (transparent-goals goal))))
           (append kept (mapcar (lambda (subgoal) (with-cut-barrier subgoal barrier))
                                (transparent-goals goal)))))
        (t goal)))

(defun cut-by-p (barrier search)
  "Run SEARCH; true when a cut naming BARRIER ended it."
  (eq (catch barrier (funcall search) nil) barrier))

(defun prove-apart (goal bindings success)
  "The solutions of GOAL as a clause of its own: a cut in it commits only GOAL."
  (if (cuts-p goal)
      (let ((barrier (make-symbol "?CUT-BARRIER")))
        (cut-by-p barrier (lambda () (prove (with-cut-barrier goal barrier) bindings success))))
      (prove goal bindings success)))

(defun prove-cut (arguments bindings success)
  "(cut): succeed once, then commit the clause (its barrier is the argument)."
  (funcall success bindings)
  (when arguments
    (throw (first arguments) (first arguments))))

(defun excluded-by-type-p (type goal bindings)
  "A shortcut with the same answer as trying the rule: GOAL's first argument is a designator
none of whose properties can unify with the (:type TYPE) the rule's first goal asks for (TYPE
a list: with any of them)."
  (when type
    (let ((designator (walk (second goal) bindings)))
      (and (not (sfi-impl::%assumed-designator-p designator))
           (desig:designator-p designator)
           (dolist (property (desig:properties designator) t)
             (unless (other-property-p property type)
               (return nil)))))))

(defun other-property-p (property type)
  "PROPERTY is plainly not (:type TYPE), nor of any type of the list TYPE: another key, or
another type (symbols only)."
  (let ((key (first property)))
    (and (plain-symbolp key) (not (variable-p key))
         (or (not (eq key :type))
             (let ((value (second property)))
               (and (plain-symbolp value) (not (variable-p value))
                    (if (listp type) (not (member value type)) (not (eq value type)))))))))

(defun prove-renamed (goals renaming bindings success)
  (if (null goals)
      (funcall success bindings)
      (prove (renamed (first goals) renaming) bindings
             (lambda (solution) (prove-renamed (rest goals) renaming solution success)))))

(defun first-solution (goals bindings)
  "(bindings) of the first solution of GOALS, or NIL; the search stops at it."
  (block search
    (prove-apart (cons 'and goals) bindings
                 (lambda (solution) (return-from search (list solution))))
    nil))

(defun succeed-if-unified (x y bindings success)
  (let ((unified (unify x y bindings)))
    (unless (eq unified :no-match)
      (funcall success unified))))

;;; Predicates written in Lisp (def-prolog-handler). Their table is a function's value, as
;;; the rule table is.

(defun sfi-impl::prolog-handlers ()
  "((predicate . handler) ...), newest first."
  '())

(defmacro def-prolog-handler (name (bindings &rest arguments) &body body)
  "(def-prolog-handler name (bindings argument...) body...): the predicate NAME answered by
Lisp. BODY sees the bindings of the goal and its arguments as written (variables
unsubstituted: CUT:VAR-VALUE reads them) and returns the binding sets of its solutions, a
list or a lazy list, each BINDINGS extended (CUT:ADD-BDG)."
  `(sfi-impl::register-entry 'sfi-impl::prolog-handlers ',name
                             (lambda (,bindings ,@arguments) ,@body)))

(defun prove-with-lisp-handler (goal handler rules bindings success)
  "Each binding set HANDLER returns for GOAL; when it returns none, GOAL's rules (as CRAM's
engine does)."
  (let ((solutions (apply handler bindings (cdr goal))))
    (if solutions
        (loop for rest = solutions then (cut:lazy-cdr rest)
              while rest
              do (funcall success (cut:lazy-car rest)))
        (prove-with-rules goal rules bindings success))))

;;; The worst case for a predicate nobody defines, and for one the model says is a fact of
;;; the world (SFI-IMPL::WORLD-PREDICATES, installed with the model)

(defun sfi-impl::world-predicates () '())

(defvar sfi-impl::*assumed-predicates* '()
  "The predicates this path assumed under the worst case (no rule and no builtin defines
them), each once, newest first.")

(defun sfi-impl::note-assumed-predicate (predicate)
  (unless (member predicate sfi-impl::*assumed-predicates*)
    (push predicate sfi-impl::*assumed-predicates*)))

(defun prove-unknown (goal bindings success)
  "A reasoning subroutine: see PROVE-ANYHOW."
  (sfi-impl::note-assumed-predicate (car goal))
  (prove-anyhow goal bindings success))

(defun prove-anyhow (term bindings success)
  "The worst case of a question nothing can answer: no solution, or one with the unbound
variables of TERM bound to fresh symbolic values. The choice forks directly, like an
injected outcome."
  (when (eq (sfi-impl::%choose '(:fails :succeeds)) :succeeds)
    (funcall success (bind-fresh-values (term-variables (instantiate term bindings))
                                        bindings))))

(defun bind-fresh-values (variables bindings)
  (dolist (variable variables bindings)
    (setq bindings (bind variable (sfi:sym-value (subseq (symbol-name variable) 1)) bindings))))

;;; Builtins: control by the name of the predicate (plans read them in their own packages),
;;; designator predicates by their symbols.

(defun builtin-handler (predicate)
  (cdr (or (sfi-impl::%assoc predicate '((spec:property . prove-property)
                                          (desig:desig-prop . prove-property)
                                          (desig:current-designator . prove-current-designator)
                                          (desig:designator . prove-designator)
                                          (desig:newest-effective-designator
                                           . prove-newest-effective-designator)
                                          (desig:desig-equal . prove-desig-equal)
                                          (desig:loc-desig? . prove-location-designator)
                                          (desig:obj-desig? . prove-object-designator)
                                          (desig:action-desig? . prove-action-designator)
                                          (desig:motion-desig? . prove-motion-designator)))
           (sfi-impl::%assoc (symbol-name predicate) (builtins-by-name) 'string=))))

(defun builtins-by-name ()
  "The predicates of CRAM's Prolog (cram_prolog: its handlers and the fact groups of
prolog-facts.lisp), by name: plans write them in their own packages."
  '(;; control
    ("AND" . prove-all) ("OR" . prove-or) ("->" . prove-if-then-else)
    ("*->" . prove-soft-if-then-else) ("ONCE" . prove-once) ("NOT" . prove-not)
    ("TRUE" . prove-true) ("FAIL" . prove-fail) ("CUT" . prove-cut) ("CALL" . prove-call)
    ;; terms
    ("EQUAL" . prove-equal) ("==" . prove-equal) ("BOUND" . prove-bound)
    ("GROUND" . prove-ground) ("LISP-TYPE" . prove-lisp-type)
    ("ASSERT-TYPE" . prove-assert-type)
    ;; Lisp
    ("LISP-FUN" . prove-lisp-fun) ("LISP-PRED" . prove-lisp-pred)
    ("<" . prove-less) (">" . prove-greater) ("<=" . prove-at-most) (">=" . prove-at-least)
    ("SYMBOL-VALUE" . prove-symbol-value) ("SET-SYMBOL-VALUE" . prove-set-symbol-value)
    ("SLOT-VALUE" . prove-slot-value) ("GET-SLOT-VALUE" . prove-get-slot-value)
    ("INSTANCE-OF" . prove-instance-of) ("GENERATE-VALUES" . prove-generate-values)
    ("FORMAT" . prove-format) ("WARN" . prove-warn) ("ERROR" . prove-error)
    ;; lists and strings
    ("MEMBER" . prove-member) ("LENGTH" . prove-length) ("APPEND" . prove-append)
    ("SORT" . prove-sort) ("REDUCE" . prove-reduce) ("MAX" . prove-max) ("TAKE" . prove-take)
    ("STRING-CONCAT" . prove-string-concat)
    ;; all solutions
    ("FINDALL" . prove-findall) ("BAGOF" . prove-bagof) ("SETOF" . prove-setof)
    ("FORALL" . prove-forall) ("EVERY" . prove-every)
    ("FILTER-BINDINGS" . prove-filter-bindings)))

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

(defun prove-member (arguments bindings success)
  "(member x list): X unifies with each element of LIST in turn."
  (destructuring-bind (element list) arguments
    (loop for rest = (walk list bindings) then (walk (cdr rest) bindings)
          while (plain-consp rest)
          do (succeed-if-unified element (car rest) bindings success))))

(defun lisp-function (designator)
  "The function a rule names: a symbol, (function name) or a lambda expression."
  (cond ((plain-symbolp designator) designator)
        ((and (plain-consp designator) (eq (car designator) 'function)) (second designator))
        ((and (plain-consp designator) (eq (car designator) 'lambda))
         (eval (list 'function designator)))
        (t (error "PROLOG: ~s does not name a function" designator))))

(defvar *break-on-lisp-errors* nil
  "When true, a Lisp error in LISP-FUN or LISP-PRED escapes the query, and ASSERT-TYPE
checks; else the goal fails with a warning (as in CRAM).")

(defun call-lisp (call bindings)
  "Apply the function of CALL, (function argument...), to the instantiated arguments: its
value and T, or NIL and NIL when it signalled an error (a warning says which) and
*BREAK-ON-LISP-ERRORS* is false."
  (let ((call (instantiate call bindings)))
    (if *break-on-lisp-errors*
        (values (apply (lisp-function (car call)) (cdr call)) t)
        (handler-case (values (apply (lisp-function (car call)) (cdr call)) t)
          (error (condition)
            (warn "An error occurred while executing the lisp function `~a': `~a'"
                  (car call) condition)
            (values nil nil))))))

(defun prove-lisp-fun (arguments bindings success)
  "(lisp-fun function argument... ?result): ?RESULT unifies with the function's value."
  (multiple-value-bind (result returned) (call-lisp (butlast arguments) bindings)
    (when returned
      (succeed-if-unified (car (last arguments)) result bindings success))))

(defun prove-lisp-pred (arguments bindings success)
  "(lisp-pred function argument...): the function returns true."
  (when (call-lisp arguments bindings)
    (funcall success bindings)))

(defun bound-p (term bindings)
  "TERM is not an unbound variable (CRAM's IS-BOUND)."
  (not (variable-p (walk term bindings))))

(defun prove-lisp-type (arguments bindings success)
  "(lisp-type x type): with X bound and TYPE not, TYPE unifies with X's TYPE-OF; with both
ground, X is of TYPE."
  (destructuring-bind (object type) arguments
    (cond ((and (bound-p object bindings) (not (bound-p type bindings)))
           (prove-lisp-fun (list 'type-of object type) bindings success))
          ((and (ground-p object bindings) (ground-p type bindings))
           (prove-lisp-pred (list 'typep object type) bindings success)))))

(defun prove-assert-type (arguments bindings success)
  "(assert-type object type tag): succeeds; with *BREAK-ON-LISP-ERRORS*, only when OBJECT
is of TYPE (else a SIMPLE-ERROR naming TAG)."
  (destructuring-bind (object type tag) arguments
    (when *break-on-lisp-errors*
      (let ((object (instantiate object bindings))
            (type (instantiate type bindings)))
        (unless (typep object type)
          (error "[~a]: ~a had to be of type ~a" (instantiate tag bindings) object type))))
    (funcall success bindings)))

(defun prove-bound (arguments bindings success)
  (when (bound-p (first arguments) bindings)
    (funcall success bindings)))

(defun ground-p (term bindings)
  (null (term-variables (instantiate term bindings))))

(defun prove-ground (arguments bindings success)
  (when (ground-p (first arguments) bindings)
    (funcall success bindings)))

;;; All the solutions of a goal. The goal is run apart: a cut in it commits only the goal.

(defun template-instances (template goal bindings)
  "TEMPLATE instantiated by every solution of GOAL, in order."
  (let ((found '()))
    (prove-apart goal bindings (lambda (solution) (push (instantiate template solution) found)))
    (reverse found)))

(defun prove-findall (arguments bindings success)
  "(findall template goal ?result): ?RESULT unifies with TEMPLATE for every solution."
  (destructuring-bind (template goal result) arguments
    (succeed-if-unified result (template-instances template goal bindings) bindings success)))

(defun prove-bagof (arguments bindings success)
  "(bagof template goal ?result): findall, failing when GOAL has no solution."
  (destructuring-bind (template goal result) arguments
    (let ((found (template-instances template goal bindings)))
      (when found
        (succeed-if-unified result found bindings success)))))

(defun prove-setof (arguments bindings success)
  "(setof template goal ?result): bagof without repeated (EQUAL) instances; the last of
equal ones stays, as REMOVE-DUPLICATES leaves it (CRAM's)."
  (destructuring-bind (template goal result) arguments
    (let ((found (remove-duplicates (template-instances template goal bindings) :test #'equal)))
      (when found
        (succeed-if-unified result found bindings success)))))

(defun prove-call (arguments bindings success)
  "(call goal): the solutions of GOAL (a term, typically a variable bound to one)."
  (prove-apart (instantiate (first arguments) bindings) bindings success))

(defun prove-forall (arguments bindings success)
  "(forall condition action): ACTION holds for every solution of CONDITION."
  (destructuring-bind (condition action) arguments
    (prove-not (list (list 'and condition (list 'not action))) bindings success)))

(defun query-solutions (goal bindings)
  "Every solution of GOAL run apart, each as the alist of the bound variables of GOAL and
BINDINGS with their instantiated values."
  (let ((variables (term-variables (mapcar #'car bindings) (term-variables goal)))
        (found '()))
    (prove-apart goal bindings
                 (lambda (solution) (push (solution-bindings variables solution) found)))
    (reverse found)))

(defun merged-bindings (solution bindings)
  "BINDINGS with each binding of SOLUTION unified in, or :NO-MATCH."
  (dolist (binding solution bindings)
    (setq bindings (unify (car binding) (cdr binding) bindings))
    (when (eq bindings :no-match)
      (return :no-match))))

(defun prove-every (arguments bindings success)
  "(every generator pattern): PATTERN holds for each solution of GENERATOR in turn, with the
same values for its variables GENERATOR does not bind. (CRAM's also forgets the bindings
the query had before, when they are GENERATOR's; here they are kept.)"
  (destructuring-bind (generator pattern) arguments
    (let ((free (remove-if (lambda (variable) (bound-p variable bindings))
                           (term-variables generator))))
      (prove-for-each pattern free (query-solutions generator bindings) bindings success))))

(defun prove-for-each (pattern free solutions bindings success)
  (if (null solutions)
      (funcall success bindings)
      (let ((merged (merged-bindings (first solutions) bindings)))
        (unless (eq merged :no-match)
          (dolist (solution (query-solutions pattern merged))
            (prove-for-each pattern free (rest solutions)
                            (remove-if (lambda (binding) (member (car binding) free)) solution)
                            success))))))

(defun prove-filter-bindings (arguments bindings success)
  "(filter-bindings term goal...): each solution of the goals with only the variables of
TERM bound (the others, older bindings too, are dropped)."
  (destructuring-bind (term &rest goals) arguments
    (let ((variables (term-variables term)))
      (prove-all goals bindings
                 (lambda (solution) (funcall success (solution-bindings variables solution)))))))

(defun prove-soft-if-then-else (arguments bindings success)
  "(*-> condition then [else]): THEN with each solution of CONDITION; ELSE when it has none."
  (destructuring-bind (condition then &optional (else nil else-p)) arguments
    (let ((found nil))
      (prove-apart condition bindings
                   (lambda (solution) (setq found t) (prove then solution success)))
      (when (and (not found) else-p)
        (prove else bindings success)))))

;;; The predicates CRAM's prolog-facts.lisp defines by rules, each as its rules answer:
;;; most of them call Lisp once their arguments are bound (LISP-FUN: an error fails them).

(defun prove-comparison (function arguments bindings success)
  (prove-lisp-pred (cons function arguments) bindings success))

(defun prove-less (arguments bindings success) (prove-comparison '< arguments bindings success))
(defun prove-greater (arguments bindings success)
  (prove-comparison '> arguments bindings success))
(defun prove-at-most (arguments bindings success)
  (prove-comparison '<= arguments bindings success))
(defun prove-at-least (arguments bindings success)
  (prove-comparison '>= arguments bindings success))

(defun prove-symbol-value (arguments bindings success)
  "(symbol-value symbol ?value)."
  (prove-lisp-fun (cons 'symbol-value arguments) bindings success))

(defun prove-set-symbol-value (arguments bindings success)
  "(set-symbol-value symbol value): SET."
  (prove-lisp-fun (append (list 'set) arguments (list '?_)) bindings success))

(defun set-slot (object slot value)
  (setf (slot-value object slot) value))

(defun prove-slot-value (arguments bindings success)
  "(slot-value object slot ?value): with ?VALUE unbound, the slot's value; bound, it is
stored in the slot."
  (destructuring-bind (object slot value) arguments
    (when (and (bound-p object bindings) (bound-p slot bindings))
      (if (bound-p value bindings)
          (prove-lisp-fun (list 'set-slot object slot value '?_) bindings success)
          (prove-lisp-fun (list 'slot-value object slot value) bindings success)))))

(defun prove-get-slot-value (arguments bindings success)
  "(get-slot-value object slot ?value): ?VALUE unifies with the slot's value."
  (destructuring-bind (object slot value) arguments
    (when (and (bound-p object bindings) (bound-p slot bindings))
      (prove-lisp-fun (list 'slot-value object slot value) bindings success))))

(defun prove-instance-of (arguments bindings success)
  "(instance-of type ?object): a new instance of TYPE when ?OBJECT is unbound, then
(lisp-type ?object type)."
  (destructuring-bind (type object) arguments
    (when (and (bound-p type bindings) (not (bound-p object bindings)))
      (prove-lisp-fun (list 'make-instance type object) bindings success))
    (prove-lisp-type (list object type) bindings success)))

(defun prove-generate-values (arguments bindings success)
  "(generate-values ?values (function argument...)): ?VALUES unifies with the function's
value."
  (destructuring-bind (values generator) arguments
    (let ((call (instantiate generator bindings)))
      (unless (and (plain-consp call) (plain-symbolp (car call)) (fboundp (car call)))
        (error "Generator function `~a' not valid" (and (plain-consp call) (car call))))
      (succeed-if-unified values (apply (car call) (cdr call)) bindings success))))

(defun format-to-output (arguments)
  (apply #'format t arguments))

(defun prove-format (arguments bindings success)
  "(format control argument...): FORMAT to standard output."
  (prove-lisp-fun (list 'format-to-output arguments '?_) bindings success))

(defun prolog-message (prefix datum)
  (concatenate 'string prefix datum))

(defun warn-from-prolog (datum arguments)
  (apply #'warn (prolog-message "[PROLOG WARNING] " datum) arguments))

(defun error-from-prolog (datum arguments)
  (apply #'error (prolog-message "[PROLOG ERROR] " datum) arguments))

(defun prove-warn (arguments bindings success)
  "(warn [control argument...]): a warning."
  (prove-lisp-fun (list 'warn-from-prolog (if arguments (first arguments) "")
                        (rest arguments) '?_)
                  bindings success))

(defun prove-error (arguments bindings success)
  "(error [control argument...]): an error, which LISP-FUN catches: the goal fails, with a
warning (it escapes with *BREAK-ON-LISP-ERRORS*)."
  (prove-lisp-fun (list 'error-from-prolog (if arguments (first arguments) "")
                        (rest arguments) '?_)
                  bindings success))

(defun prove-length (arguments bindings success)
  "(length list ?length), LIST bound."
  (when (bound-p (first arguments) bindings)
    (prove-lisp-fun (cons 'length arguments) bindings success)))

(defun prove-append (arguments bindings success)
  "(append list-1 list-2 ?result): with both lists bound, their APPEND (committed: no other
solution when it unifies); else the relation, list by list."
  (destructuring-bind (first second result) arguments
    (unless (and (bound-p first bindings) (bound-p second bindings)
                 (let ((found nil))
                   (prove-lisp-fun (list 'append first second result) bindings
                                   (lambda (solution) (setq found t)
                                     (funcall success solution)))
                   found))
      (succeed-if-unified (list first second) (list nil result) bindings success)
      (let* ((element (make-symbol "?ELEM"))
             (rest (make-symbol "?REST"))
             (appended (make-symbol "?RESULT"))
             (matched (unify (list first result)
                             (list (cons element rest) (cons element appended))
                             bindings)))
        (unless (eq matched :no-match)
          (prove-append (list rest second appended) matched success))))))

(defun sorted-copy (list predicate key)
  (sort (copy-list (cut:force-ll list)) predicate :key key))

(defun prove-sort (arguments bindings success)
  "(sort list predicate [key] ?result), all but ?RESULT bound."
  (destructuring-bind (list predicate key &optional (result nil result-p)) arguments
    (unless result-p
      (setq result key key 'identity))
    (when (every (lambda (term) (bound-p term bindings)) (list list predicate key))
      (prove-lisp-fun (list 'sorted-copy list predicate key result) bindings success))))

(defun reduced (function list)
  (reduce function (copy-list (cut:force-ll list))))

(defun prove-reduce (arguments bindings success)
  "(reduce function list ?result), LIST bound."
  (destructuring-bind (function list result) arguments
    (when (bound-p list bindings)
      (prove-lisp-fun (list 'reduced function list result) bindings success))))

(defun prove-max (arguments bindings success)
  "(max list ?result)."
  (prove-reduce (cons 'max arguments) bindings success))

(defun prove-take (arguments bindings success)
  "(take n list ?taken): the first N elements of LIST (all of them when it is shorter)."
  (destructuring-bind (count list taken) arguments
    (let ((list (instantiate list bindings)))
      (succeed-if-unified taken (subseq list 0 (min (instantiate count bindings) (length list)))
                          bindings success))))

(defun prove-string-concat (arguments bindings success)
  "(string-concat string-1 string-2 ?result), both strings bound (else CRAM's rule calls
ERROR, \"Not implemented.\": the goal fails)."
  (destructuring-bind (first second result) arguments
    (if (and (bound-p first bindings) (bound-p second bindings))
        (prove-lisp-fun (list 'prolog-message first second result) bindings success)
        (prove-error (list "Not implemented.") bindings success))))

;;; Designator predicates. An opaque symbolic value (a plan's argument, a property of a
;;; designator under `check --action`, what a reasoning subroutine returned) that they read is
;;; assumed to be a designator nothing is known of (ASSUMED-DESIGNATOR-P); what is asked about
;;; another value the machine cannot look into has the worst-case answer (PROVE-ANYHOW).

(defun assumed-designator-p (value)
  "VALUE is a designator nothing is known of: an opaque value (a plan's argument, a property
of such a designator, what a reasoning subroutine returned) that the plan uses as a
designator is assumed to be one when a designator predicate reads it (see
cram_sfi/model/assumed_designators.py); its copies and successors too."
  (sfi-impl::%assumed-designator-p value))

(defun unknown-value-p (value)
  "VALUE is symbolic, or another object the machine cannot look into: TYPE-OF answers T for
those (and for designators, which are known)."
  (or (sfi:symbolic-p value) (and (eq (type-of value) t) (not (desig:designator-p value)))))

(defun prove-property (arguments bindings success)
  "(spec:property designator (key value)): each property of the designator, in order."
  (destructuring-bind (designator pattern) arguments
    (let ((designator (walk designator bindings)))
      (cond ((assumed-designator-p designator)
             (prove-assumed-property designator (walk pattern bindings) bindings success))
            ((desig:designator-p designator)
             (dolist (property (desig:properties designator))
               (succeed-if-unified pattern property bindings success)))
            ((unknown-value-p designator) (prove-anyhow pattern bindings success))))))

(defun prove-assumed-property (designator pattern bindings success)
  "(spec:property designator (key value)) of a designator nothing is known of: its KEY
property is any value, the same one DESIG:DESIG-PROP-VALUE reads; one that reads as NIL
may also be absent. A KEY that is a variable may be any property (PROVE-ANYHOW)."
  (let ((key (and (plain-consp pattern) (walk (car pattern) bindings))))
    (if (and (plain-symbolp key) (not (variable-p key))
             (plain-consp (cdr pattern)) (null (cddr pattern)))
        (dolist (property (sfi-impl::%assumed-property designator key))
          (succeed-if-unified pattern property bindings success))
        (prove-anyhow pattern bindings success))))

(defun prove-current-designator (arguments bindings success)
  "(desig:current-designator designator ?current): the newest designator of its chain (an
unknown designator stands for its newest one); of NIL, NIL (CRAM's current-desig is
NIL-safe)."
  (destructuring-bind (designator current) arguments
    (let ((designator (walk designator bindings)))
      (cond ((and (not (sfi:symbolic-p designator)) (null designator))
             (succeed-if-unified current nil bindings success))
            ((or (assumed-designator-p designator) (desig:designator-p designator))
             (succeed-if-unified current (desig:current-desig designator) bindings success))
            ((unknown-value-p designator)
             (succeed-if-unified current designator bindings success))))))

(defun prove-newest-effective-designator (arguments bindings success)
  "(desig:newest-effective-designator designator ?effective): the newest referenced
designator of its chain, or NIL (for NIL too)."
  (prove-lisp-fun (cons 'desig:newest-effective-designator arguments) bindings success))

(defun prove-desig-equal (arguments bindings success)
  "(desig:desig-equal designator-1 designator-2): both are designators of one chain."
  (destructuring-bind (first second) arguments
    (let ((first (walk first bindings))
          (second (walk second bindings)))
      (cond ((or (unknown-value-p first) (unknown-value-p second))
             (prove-anyhow nil bindings success))
            ((and (desig:designator-p first) (desig:designator-p second)
                  (desig:desig-equal first second))
             (funcall success bindings))))))

(defun prove-designator-class (class arguments bindings success)
  "(loc-desig? designator) and its kin: the value is a designator of CLASS (an unknown
value may be one or not)."
  (let ((designator (walk (first arguments) bindings)))
    (cond ((and (eq class 'desig:designator) (assumed-designator-p designator))
           (funcall success bindings))
          ((or (assumed-designator-p designator) (unknown-value-p designator))
           (prove-anyhow nil bindings success))
          ((typep designator class) (funcall success bindings)))))

(defun prove-location-designator (arguments bindings success)
  (prove-designator-class 'desig:location-designator arguments bindings success))
(defun prove-object-designator (arguments bindings success)
  (prove-designator-class 'desig:object-designator arguments bindings success))
(defun prove-action-designator (arguments bindings success)
  (prove-designator-class 'desig:action-designator arguments bindings success))
(defun prove-motion-designator (arguments bindings success)
  (prove-designator-class 'desig:motion-designator arguments bindings success))

;; Grounding rules build the designator they pass on with this one.
(defun prove-designator (arguments bindings success)
  "(desig:designator kind properties ?designator): a new designator of KIND with PROPERTIES
when ?DESIGNATOR is unbound; for a designator, its properties unify with PROPERTIES (its kind
is not compared). (desig:designator value): VALUE is a designator (an unknown value may be
one or not; CRAM's enumerates every designator when it is unbound, here there is none)."
  (if (null (cdr arguments))
      (prove-designator-class 'desig:designator arguments bindings success)
      (prove-designator-3 arguments bindings success)))

(defun prove-designator-3 (arguments bindings success)
  (destructuring-bind (kind properties designator) arguments
    (let ((designator (walk designator bindings)))
      (cond ((variable-p designator)
             (succeed-if-unified designator
                                 (desig:make-designator (instantiate kind bindings)
                                                        (instantiate properties bindings))
                                 bindings success))
            ((assumed-designator-p designator) (prove-anyhow properties bindings success))
            ((desig:designator-p designator)
             (succeed-if-unified properties (desig:properties designator) bindings success))
            ((unknown-value-p designator) (prove-anyhow properties bindings success))))))

;;; Queries

(defun solution-bindings (variables solution)
  "The bound VARIABLES with their instantiated values, in order."
  (loop for variable in variables
        for value = (walk variable solution)
        unless (and (variable-p value) (eq value variable))
          collect (cons variable (instantiate value solution))))

(defun prolog (query &optional bindings)
  "Every solution of QUERY, in order, as a list of binding alists (CRAM's is lazy)."
  (let ((variables (term-variables (mapcar #'car bindings) (term-variables query)))
        (solutions '()))
    (prove-apart query bindings
                 (lambda (solution) (push (solution-bindings variables solution) solutions)))
    (reverse solutions)))

(defun sfi-impl::nth-action-grounding (designator number)
  "R20: the grounding (function argument...) of solution NUMBER (from 0) of
(desig:action-grounding designator ?grounding), or NIL when there are fewer; solutions that
leave ?grounding unbound do not count (as in CRAM's resolve-designator)."
  (block search
    (prove-apart (list 'desig:action-grounding designator '?grounding) '()
                 (lambda (solution)
                   (let ((grounding (walk '?grounding solution)))
                     (unless (variable-p grounding)
                       (when (zerop number)
                         (return-from search (instantiate grounding solution)))
                       (decf number)))))
    nil))

;;; The utilities plans use on solutions

(defun cut:var-value (variable bindings)
  "The value of VARIABLE in BINDINGS, instantiated; the variable itself when unbound."
  (instantiate variable bindings))

(defun cut:is-var (term)
  (variable-p term))

(defun cut:add-bdg (variable value bindings)
  "BINDINGS with VARIABLE bound to VALUE, and T; a VARIABLE bound to another value: NIL and
NIL."
  (let ((old (and (not (anonymous-p variable)) (assoc variable bindings))))
    (cond ((anonymous-p variable) (values bindings t))
          ((not old) (values (acons variable value bindings) t))
          ((equal (instantiate (cdr old) bindings) value) (values bindings t))
          (t (values nil nil)))))

(defun cut:lazy-car (list) (car list))

(defun cut:lazy-cdr (list) (cdr list))

(defun cut:force-ll (list) list)

(defun cut:lazy-mapcar (function list &rest lists)
  (apply #'mapcar function list lists))

(defun cut:lazy-elt (list index) (nth index list))
