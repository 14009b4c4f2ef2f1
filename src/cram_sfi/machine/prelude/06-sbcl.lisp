;;;; SBCL's own packages, as far as CRAM code and its libraries use them (the reader's features
;;;; hold :sbcl, so their #+sbcl code is read and names these packages). Written from SBCL's
;;;; documented behaviour; docs/model.md ("Built-in substitutes") lists what is provided, what
;;;; is a worst case and what is refused, docs/semantics.md the single-threaded world.
;;;;
;;;; The machine runs one thread. A thread made with make-thread runs its function at once, to
;;;; its end, before make-thread returns, with no handler of its maker active (as in a new
;;;; thread): its effects are all there for the code after it, and an error it does not
;;;; handle escapes, as an error of the thread would reach the debugger. Waiting (a condition
;;;; variable, a mailbox, a mutex) returns at once when SBCL could; a wait no other thread
;;;; could end stops the path as incomplete.

(defpackage :sb-ext
  (:use :common-lisp)
  (:export #:timeout #:with-timeout #:compiler-note #:package-lock-violation
           #:package-locked-error #:symbol-package-locked-error #:implicit-generic-function-warning
           #:muffle-conditions #:unmuffle-conditions #:disable-package-locks
           #:enable-package-locks #:with-unlocked-packages #:without-package-locks
           #:make-timer #:schedule-timer #:unschedule-timer #:timer #:timer-name
           #:timer-scheduled-p #:list-all-timers #:get-time-of-day #:gc #:*after-gc-hooks*
           #:*posix-argv* #:defglobal #:define-load-time-global #:word #:most-positive-word
           #:finalize #:cancel-finalization #:make-weak-pointer #:weak-pointer
           #:weak-pointer-p #:weak-pointer-value #:with-locked-hash-table
           #:define-hash-table-test #:compare-and-swap #:atomic-incf #:atomic-decf
           #:float-infinity-p #:float-nan-p #:run-program
           #:single-float-positive-infinity #:single-float-negative-infinity
           #:short-float-positive-infinity #:short-float-negative-infinity
           #:double-float-positive-infinity #:double-float-negative-infinity
           #:long-float-positive-infinity #:long-float-negative-infinity))

(defpackage :sb-int
  (:use :common-lisp :sb-ext)
  (:export #:simple-reader-error #:simple-program-error #:simple-style-warning
           #:simple-control-error #:simple-file-error #:simple-parse-error
           #:simple-reader-package-error #:reference-condition #:package-at-variance
           #:style-warn #:truly-dynamic-extent #:with-float-traps-masked #:named-lambda
           #:missing-arg #:constant-form-value #:base-char-code-limit))

(defpackage :sb-sys
  (:use :common-lisp :sb-ext :sb-int)
  (:export #:with-deadline #:deadline-timeout #:defer-deadline #:cancel-deadline
           #:signal-deadline #:decode-timeout #:without-interrupts #:with-interrupts
           #:allow-with-interrupts #:without-gcing #:with-pinned-objects
           #:sap-ref-8 #:sap-ref-16 #:sap-ref-32 #:sap-ref-64 #:sap-int #:int-sap
           #:vector-sap #:add-fd-handler #:remove-fd-handler #:fd-stream-fd
           #:make-fd-stream))

(defpackage :sb-alien
  (:nicknames :sb-c-call)
  (:use :common-lisp :sb-ext :sb-int :sb-sys)
  (:export #:with-alien #:alien-sap #:make-alien #:free-alien #:deref #:slot
           #:extern-alien #:alien-funcall #:define-alien-routine #:define-alien-type
           #:load-shared-object #:unsigned #:signed))

(defpackage :sb-kernel
  (:use :common-lisp :sb-ext :sb-int :sb-sys :sb-alien)
  (:export #:redefinition-warning #:dynamic-usage))

(defpackage :sb-thread
  (:use :common-lisp :sb-int :sb-sys :sb-kernel)
  (:export #:thread #:thread-name #:*current-thread* #:main-thread #:main-thread-p
           #:list-all-threads #:make-thread #:join-thread #:thread-alive-p
           #:terminate-thread #:interrupt-thread #:symbol-value-in-thread #:thread-yield
           #:thread-error #:join-thread-error #:interrupt-thread-error
           #:mutex #:make-mutex #:mutex-name #:mutex-owner #:grab-mutex #:release-mutex
           #:with-mutex #:with-recursive-lock #:holding-mutex-p
           #:waitqueue #:make-waitqueue #:waitqueue-name #:condition-wait
           #:condition-notify #:condition-broadcast))

(defpackage :sb-unix
  (:use :common-lisp :sb-ext :sb-int :sb-sys :sb-alien)
  (:export #:unix-close #:unix-open #:unix-read #:unix-write #:unix-getpid))

(defpackage :sb-vm
  (:use :common-lisp :sb-ext :sb-int :sb-sys :sb-kernel :sb-alien)
  (:export #:word #:n-word-bits #:n-word-bytes))

(defpackage :sb-mop
  (:use :common-lisp)
  (:export #:class-slots #:slot-definition-name #:slot-definition-initargs
           #:standard-effective-slot-definition))

(defpackage :sb-pcl
  (:use :common-lisp :sb-mop :sb-ext :sb-int :sb-kernel))

(defpackage :sb-impl
  (:use :common-lisp :sb-ext :sb-int :sb-sys :sb-kernel :sb-alien))

(defpackage :sb-introspect
  (:use :common-lisp)
  (:export #:function-lambda-list))

(defpackage :sb-posix
  (:use :common-lisp)
  (:export #:mktemp #:mkstemp #:getpid #:getenv #:open #:close #:unlink #:getcwd)
  (:shadow #:open #:close))

(defpackage :sb-concurrency
  (:use :common-lisp :sb-thread)
  (:export #:queue #:make-queue #:queuep #:queue-name #:enqueue #:dequeue #:queue-count
           #:queue-empty-p #:list-queue-contents
           #:mailbox #:make-mailbox #:mailboxp #:mailbox-name #:send-message
           #:receive-message #:receive-message-no-hang #:receive-pending-messages
           #:list-mailbox-messages #:mailbox-count #:mailbox-empty-p))

(defpackage :sb-queue
  (:use :common-lisp :sb-concurrency)
  (:export #:queue #:make-queue #:queuep #:queue-name #:enqueue #:dequeue #:queue-count
           #:queue-empty-p #:list-queue-contents))

(defpackage :sb-rotate-byte
  (:use :common-lisp)
  (:export #:rotate-byte))

;;; ------------------------------------------------------------------------------------------
;;; Conditions, with SBCL's class precedence

(in-package :sb-int)

(define-condition simple-reader-error (reader-error simple-condition) ())
(define-condition simple-program-error (simple-condition program-error) ())
(define-condition simple-style-warning (simple-condition style-warning) ())
(define-condition simple-control-error (simple-condition control-error) ())
(define-condition simple-file-error (simple-condition file-error) ())
(define-condition simple-parse-error (simple-condition parse-error) ())
(define-condition simple-reader-package-error (simple-reader-error package-error) ())
(define-condition reference-condition ()
  ((references :initarg :references :initform '() :reader reference-condition-references)))
(define-condition package-at-variance (reference-condition simple-warning) ())

(defun style-warn (datum &rest arguments)
  "(style-warn datum argument...): WARN, a SIMPLE-STYLE-WARNING for a format control."
  (if (stringp datum)
      (warn 'simple-style-warning :format-control datum :format-arguments arguments)
      (apply #'warn datum arguments)))

(defun missing-arg ()
  (error "A required &KEY or &OPTIONAL argument was not supplied."))

(defun constant-form-value (form &optional environment)
  (declare (ignore environment))
  (eval form))

(defconstant base-char-code-limit 128)

(defmacro named-lambda (name lambda-list &body body)
  "(named-lambda name lambda-list body...): a function named NAME."
  `(flet ((,name ,lambda-list ,@body))
     #',name))

(defmacro with-float-traps-masked (traps &body body)
  "(with-float-traps-masked (trap...) body...): the body, with the traps still on (the
machine's floating-point traps cannot be masked)."
  (declare (ignore traps))
  `(progn ,@body))

(in-package :sb-ext)

(define-condition timeout (serious-condition)
  ((seconds :initarg :seconds :initform nil :reader timeout-seconds))
  (:report (lambda (condition stream)
             (format stream "Timeout occurred~@[ after ~A second~:P~]."
                     (timeout-seconds condition)))))
(define-condition compiler-note (condition) ())
(define-condition package-lock-violation (package-error sb-int:reference-condition
                                          simple-condition)
  ((current-package :initarg :current-package :initform nil)))
(define-condition package-locked-error (package-lock-violation) ())
(define-condition symbol-package-locked-error (package-lock-violation)
  ((symbol :initarg :symbol :reader package-locked-error-symbol)))
(define-condition implicit-generic-function-warning (style-warning)
  ((name :initarg :name)))

(in-package :sb-kernel)

(define-condition redefinition-warning (style-warning)
  ((name :initarg :name :reader redefinition-warning-name)
   (new-location :initarg :new-location :initform nil)))

(in-package :sb-sys)

(define-condition deadline-timeout (timeout) ())

(in-package :sb-thread)

(define-condition thread-error (error)
  ((thread :initarg :thread :reader thread-error-thread)))
(define-condition join-thread-error (thread-error)
  ((problem :initarg :problem :initform nil :reader join-thread-problem)))
(define-condition interrupt-thread-error (thread-error) ())

;;; ------------------------------------------------------------------------------------------
;;; Threads, mutexes and condition variables in a world of one thread

(defstruct (thread (:constructor %make-thread (name)) (:copier nil) (:predicate threadp))
  name (alive-p t) (results '()))

(defvar *current-thread* (%make-thread "main thread"))

(defun main-thread ()
  *main-thread*)

(defvar *main-thread* *current-thread*)

(defun main-thread-p (&optional (thread *current-thread*))
  (eq thread *main-thread*))

(defun list-all-threads ()
  "Only the main thread is alive: every other thread ran to its end when it was made."
  (list *main-thread*))

(defun make-thread (function &key name arguments ephemeral)
  "(make-thread function &key name arguments): runs FUNCTION at once, to its end, as the new
thread (no handler of the caller active); the thread is then finished."
  (declare (ignore ephemeral))
  (let ((thread (%make-thread name))
        (arguments (if (listp arguments) arguments (list arguments))))
    (setf (thread-results thread)
          (sfi-impl::%in-new-task
           name
           (lambda ()
             (let ((*current-thread* thread))
               (multiple-value-list (apply function arguments))))))
    (setf (thread-alive-p thread) nil)
    thread))

(defun join-thread (thread &key (default nil default-p) timeout)
  "The values the thread's function returned (every thread but the caller has finished)."
  (declare (ignore default timeout))
  (cond ((not (eq thread *current-thread*)) (values-list (thread-results thread)))
        (default-p default)
        (t (error 'join-thread-error :thread thread :problem :self-join))))

(defun terminate-thread (thread)
  "A finished thread stays finished; terminating the running one unwinds it (SBCL kills it)."
  (when (eq thread *current-thread*)
    (sfi-impl::%incomplete "SB-THREAD:TERMINATE-THREAD of the running thread"))
  nil)

(defun interrupt-thread (thread function)
  "The running thread runs FUNCTION at once; a finished thread cannot be interrupted."
  (unless (thread-alive-p thread)
    (error 'interrupt-thread-error :thread thread))
  (funcall function)
  nil)

(defun symbol-value-in-thread (symbol thread &optional (errorp t))
  "The running thread's value; a finished thread has none."
  (cond ((eq thread *current-thread*) (values (symbol-value symbol) t))
        (errorp (error 'thread-error :thread thread))
        (t (values nil nil))))

(defun thread-yield ()
  nil)

(defstruct (mutex (:constructor make-mutex (&key name)) (:copier nil) (:predicate nil))
  name (owner nil))

(defun holding-mutex-p (mutex)
  (eq (mutex-owner mutex) *current-thread*))

(defun grab-mutex (mutex &key (waitp t) timeout)
  "T once the running thread holds MUTEX. It cannot wait for another thread's mutex: only a
thread made while it is held can meet one, and every thread ran to its end when made."
  (declare (ignore timeout))
  (let ((owner (mutex-owner mutex)))
    (cond ((null owner) (setf (mutex-owner mutex) *current-thread*) t)
          ((eq owner *current-thread*) (error "Recursive lock attempt ~S." mutex))
          ((not waitp) nil)
          (t (sfi-impl::%incomplete
              "SB-THREAD:GRAB-MUTEX waits for a mutex another thread holds")))))

(defun release-mutex (mutex &key (if-not-owner :punt))
  (cond ((holding-mutex-p mutex) (setf (mutex-owner mutex) nil))
        ((eq if-not-owner :error)
         (error "~S is not owned by the current thread." mutex)))
  nil)

(defmacro with-mutex ((mutex &key (wait-p t) timeout value) &body body)
  "(with-mutex (mutex &key wait-p timeout) body...): the body's values, with MUTEX held."
  (declare (ignore value))
  (let ((place (gensym "MUTEX")))
    `(let ((,place ,mutex))
       (when (grab-mutex ,place :waitp ,wait-p :timeout ,timeout)
         (unwind-protect (progn ,@body)
           (release-mutex ,place))))))

(defmacro with-recursive-lock ((mutex &key (wait-p t) timeout) &body body)
  "(with-recursive-lock (mutex &key wait-p timeout) body...): as WITH-MUTEX, and the body
runs at once if the running thread holds MUTEX already."
  (let ((place (gensym "MUTEX")))
    `(let ((,place ,mutex))
       (if (holding-mutex-p ,place)
           (progn ,@body)
           (with-mutex (,place :wait-p ,wait-p :timeout ,timeout) ,@body)))))

(defstruct (waitqueue (:constructor make-waitqueue (&key name)) (:copier nil)
                      (:predicate nil))
  name)

(defun condition-wait (queue mutex &key timeout)
  "No other thread is left to notify QUEUE: the wait ends as SBCL allows a wait to end
without one, spuriously (T), or with a timeout (NIL), any of both; the deadline of an
enclosing with-deadline may pass."
  (declare (ignore queue))
  (unless (holding-mutex-p mutex)
    (error "~S is not owned by the current thread." mutex))
  (sb-sys::deadline-may-pass)
  (if timeout
      (sfi-impl::%choose '(t nil))
      t))

(defun condition-notify (queue &optional (n 1))
  (declare (ignore queue n))
  nil)

(defun condition-broadcast (queue)
  (declare (ignore queue))
  nil)

;;; ------------------------------------------------------------------------------------------
;;; Deadlines, timeouts and timers

(in-package :sb-sys)

(defvar sb-impl::*deadline* nil
  "The seconds of the innermost with-deadline, or NIL.")

(defvar sb-impl::*deadline-seconds* nil)

(defmacro with-deadline ((&key seconds override) &body body)
  "(with-deadline (&key seconds override) body...): the body's values. Its deadline may pass
at any wait inside it (condition-wait, receive-message), which then signals DEADLINE-TIMEOUT."
  (declare (ignore override))
  `(let* ((sb-impl::*deadline-seconds* ,seconds)
          (sb-impl::*deadline* sb-impl::*deadline-seconds*))
     ,@body))

(defun deadline-may-pass ()
  "At a wait: with a deadline, the worst case signals it, or it does not pass (a choice)."
  (when (and sb-impl::*deadline* (sfi-impl::%choose '(nil t)))
    (signal-deadline)))

(defun signal-deadline ()
  "Signal DEADLINE-TIMEOUT, with the restarts DEFER-DEADLINE and CANCEL-DEADLINE."
  (restart-case (error 'deadline-timeout :seconds sb-impl::*deadline-seconds*)
    (defer-deadline (&optional seconds)
      :report "Defer the deadline."
      seconds)
    (cancel-deadline ()
      :report "Cancel the deadline and continue."
      (setq sb-impl::*deadline* nil))))

(defun defer-deadline (seconds &optional condition)
  (invoke-restart (find-restart 'defer-deadline condition) seconds))

(defun cancel-deadline (&optional condition)
  (invoke-restart (find-restart 'cancel-deadline condition)))

(defun decode-timeout (seconds)
  "(decode-timeout seconds): the seconds and their microseconds (the host's clock is not
read: no absolute deadline)."
  (if seconds
      (multiple-value-bind (whole fraction) (truncate seconds)
        (values whole (truncate (* fraction 1000000))))
      (values nil nil)))

(defmacro without-interrupts (&body body)
  `(progn ,@body))

(defmacro with-interrupts (&body body)
  `(progn ,@body))

(defmacro allow-with-interrupts (&body body)
  `(progn ,@body))

(defmacro without-gcing (&body body)
  `(progn ,@body))

(defmacro with-pinned-objects ((&rest objects) &body body)
  `(progn ,@objects ,@body))

(in-package :sb-ext)

(defmacro with-timeout (expires &body body)
  "(with-timeout seconds body...): the body's values; or, at worst, the timer fires before
the body ends: TIMEOUT is signalled (as SBCL's timer does, by CERROR) as the body starts."
  (let ((seconds (gensym "SECONDS")))
    `(let ((,seconds ,expires))
       (when (sfi-impl::%choose '(nil t))
         (cerror "Continue" 'timeout :seconds ,seconds))
       ,@body)))

(defstruct (timer (:constructor make-timer (function &key name thread)) (:copier nil)
                  (:predicate nil))
  function name thread)

(defun schedule-timer (timer time &key repeat-interval absolute-p catch-up)
  "The timer's function runs once, at once (the moment it would run is the host's)."
  (declare (ignore time repeat-interval absolute-p catch-up))
  (funcall (timer-function timer))
  nil)

(defun unschedule-timer (timer)
  (declare (ignore timer))
  nil)

(defun timer-scheduled-p (timer &key delay)
  (declare (ignore timer delay))
  nil)

(defun list-all-timers ()
  '())

;;; ------------------------------------------------------------------------------------------
;;; The host: what only it knows is any answer it could give

(defun get-time-of-day ()
  "Seconds since 1970 and microseconds: any non-negative integer, any in [0, 999999]."
  (let ((seconds (sfi:sym-int "SECONDS"))
        (microseconds (sfi:sym-int "MICROSECONDS")))
    (sfi:assume (<= 0 seconds))
    (sfi:assume (<= 0 microseconds 999999))
    (values seconds microseconds)))

(defvar *after-gc-hooks* '())

(defun gc (&key full gen)
  "Collects nothing the plan could observe."
  (declare (ignore full gen))
  nil)

(defun sb-kernel:dynamic-usage ()
  "The bytes in use: any non-negative integer."
  (let ((bytes (sfi:sym-int "DYNAMIC-USAGE")))
    (sfi:assume (<= 0 bytes))
    bytes))

(defvar *posix-argv* (list "sbcl")
  "As if SBCL had been started without arguments.")

(defmacro defglobal (name value &optional documentation)
  "(defglobal name value [documentation]): VALUE is assigned only if NAME is unbound."
  `(defvar ,name ,value ,@(when documentation (list documentation))))

(defmacro define-load-time-global (name value &optional documentation)
  `(defvar ,name ,value ,@(when documentation (list documentation))))

(deftype word () '(unsigned-byte 64))

(defconstant most-positive-word (1- (expt 2 64)))

(defconstant sb-vm:n-word-bits 64)

(defconstant sb-vm:n-word-bytes 8)

;;; The garbage collector never collects what the plan can still reach, and the plan runs
;;; too briefly for anything else to matter: finalizers never run, weak pointers never break.

(defun finalize (object function &key dont-save)
  (declare (ignore function dont-save))
  object)

(defun cancel-finalization (object)
  object)

(defstruct (weak-pointer (:constructor make-weak-pointer (%value)) (:copier nil))
  (%value nil :read-only t))

(defun weak-pointer-value (weak-pointer)
  (values (weak-pointer-%value weak-pointer) t))

(defmacro define-hash-table-test (name hash-function)
  "(define-hash-table-test name hash-function): records NAME's test function and
HASH-FUNCTION under NAME (its SB-IMPL::HASH-TABLE-TEST property)."
  `(progn
     (setf (get ',name 'sb-impl::hash-table-test)
           (cons #',name ,(if (symbolp hash-function) `#',hash-function hash-function)))
     ',name))

(defun sfi-impl::make-custom-hash-table (&rest options &key (test 'eql) &allow-other-keys)
  "MAKE-HASH-TABLE with a :TEST that is not one of the four standard ones: a test of
DEFINE-HASH-TABLE-TEST (by name or function), else an error as in SBCL."
  (declare (ignore options))
  (let ((name (if (functionp test) (nth-value 2 (function-lambda-expression test)) test)))
    (unless (and (symbolp name) (get name 'sb-impl::hash-table-test))
      (error "MAKE-HASH-TABLE: the :TEST must be EQ, EQL, EQUAL or EQUALP (as a symbol or a ~
              function), or defined with DEFINE-HASH-TABLE-TEST"))
    (sfi-impl::%make-custom-hash-table name)))

(defun sfi-impl::custom-stored-key (key table)
  "The key stored in TABLE (whose test is from DEFINE-HASH-TABLE-TEST) that the test finds
equal to KEY, and whether there is one."
  (let ((test (car (get (hash-table-test table) 'sb-impl::hash-table-test))))
    (loop for (stored . nil) in (sfi-impl:hash-table-pairs table)
          when (funcall test key stored)
            do (return-from sfi-impl::custom-stored-key (values stored t)))
    (values nil nil)))

(defun sfi-impl::custom-gethash (key table &optional default)
  (multiple-value-bind (stored found) (sfi-impl::custom-stored-key key table)
    (if found
        (sfi-impl::%stored-gethash stored table)
        (values default nil))))

(defun sfi-impl::custom-puthash (key table value)
  (multiple-value-bind (stored found) (sfi-impl::custom-stored-key key table)
    (sfi-impl::%stored-puthash (if found stored key) table value)))

(defun sfi-impl::custom-remhash (key table)
  (multiple-value-bind (stored found) (sfi-impl::custom-stored-key key table)
    (and found (sfi-impl::%stored-remhash stored table))))

(defmacro with-locked-hash-table ((hash-table) &body body)
  `(progn ,hash-table ,@body))

(defmacro with-unlocked-packages ((&rest packages) &body body)
  (declare (ignore packages))
  `(progn ,@body))

(defmacro without-package-locks (&body body)
  `(progn ,@body))

(defmacro compare-and-swap (place old new)
  "(compare-and-swap place old new): the old value of PLACE; NEW is stored if it was EQ to OLD."
  (let ((current (gensym "CURRENT")))
    `(let ((,current ,place))
       (when (eq ,current ,old)
         (setf ,place ,new))
       ,current)))

(defmacro atomic-incf (place &optional (difference 1))
  "(atomic-incf place [difference]): the old value of PLACE, which is incremented."
  `(prog1 ,place (incf ,place ,difference)))

(defmacro atomic-decf (place &optional (difference 1))
  `(prog1 ,place (decf ,place ,difference)))

(defconstant single-float-positive-infinity (sfi-impl::%infinity 'single-float 1))
(defconstant single-float-negative-infinity (sfi-impl::%infinity 'single-float -1))
(defconstant short-float-positive-infinity single-float-positive-infinity)
(defconstant short-float-negative-infinity single-float-negative-infinity)
(defconstant double-float-positive-infinity (sfi-impl::%infinity 'double-float 1))
(defconstant double-float-negative-infinity (sfi-impl::%infinity 'double-float -1))
(defconstant long-float-positive-infinity double-float-positive-infinity)
(defconstant long-float-negative-infinity double-float-negative-infinity)

;;; ------------------------------------------------------------------------------------------
;;; What is not modelled: foreign memory (builtins/sbcl.py has the functions)

(in-package :sb-alien)

(defmacro with-alien (&whole form bindings &body body)
  (declare (ignore bindings body))
  `(sfi-impl::%not-modelled ',(car form)))

(defmacro define-alien-routine (&whole form name result-type &rest arguments)
  (declare (ignore name result-type arguments))
  `(sfi-impl::%not-modelled ',(car form)))

(defmacro define-alien-type (&whole form name type)
  (declare (ignore name type))
  `(sfi-impl::%not-modelled ',(car form)))

;;; ------------------------------------------------------------------------------------------
;;; Introspection over the machine's CLOS

(in-package :sb-mop)

(defstruct (standard-effective-slot-definition
            (:constructor make-slot-definition (name initargs)) (:copier nil)
            (:predicate nil) (:conc-name slot-definition-))
  (name nil :read-only t)
  (initargs '() :read-only t))

(defun class-slots (class)
  "The slots of CLASS, its own and its superclasses', as slot definitions."
  (mapcar (lambda (entry) (make-slot-definition (car entry) (cdr entry)))
          (sfi-impl::%class-slots-and-initargs class)))

(deftype sb-pcl::condition-class ()
  '(satisfies sfi-impl::%condition-class-p))

;;; ------------------------------------------------------------------------------------------
;;; What SBCL's internals tell of functions and readtables (named-readtables reads them)

(in-package :sb-impl)

(defun %fun-name (function)
  "(%fun-name function): its name; the reader's dispatching macro function is named as
SBCL names the closures it makes for one."
  (let ((name (sfi-impl::%fun-name function)))
    (cond ((equal name "READ-DISPATCH") '(lambda (stream char) :in %make-dispatch-macro-char))
          ((stringp name) (intern name :sb-impl))
          (t name))))

(defun character-macro-array (readtable)
  "The macro functions of the characters below base-char-code-limit, by code (NIL: none)."
  (let ((array (make-array base-char-code-limit :initial-element nil)))
    (loop for (char . function) in (sfi-impl::%readtable-macros readtable)
          when (< (char-code char) base-char-code-limit)
            do (setf (svref array (char-code char)) function))
    array))

(defun character-macro-hash-table (readtable)
  "The macro functions of the other characters, by character."
  (let ((table (make-hash-table)))
    (loop for (char . function) in (sfi-impl::%readtable-macros readtable)
          unless (< (char-code char) base-char-code-limit)
            do (setf (gethash char table) function))
    table))

(defun dispatch-tables (readtable)
  "An alist from each dispatching macro character to a hash table of its sub-characters."
  (loop for (char . entries) in (sfi-impl::%readtable-dispatch-tables readtable)
        collect (let ((table (make-hash-table)))
                  (loop for (sub-char . function) in entries
                        do (setf (gethash sub-char table) function))
                  (cons char table))))

(defun (setf dispatch-tables) (tables readtable)
  "Changes nothing, as in SBCL 2.2.9, where a dispatching character's table belongs to its
macro function (SET-SYNTAX-FROM-CHAR removes both)."
  (declare (ignore readtable))
  tables)

;;; ------------------------------------------------------------------------------------------
;;; SB-CONCURRENCY: queues and mailboxes

(in-package :sb-concurrency)

(defstruct (queue (:constructor %make-queue (name items)) (:copier nil) (:predicate queuep))
  name (items '()))

(defun make-queue (&key name initial-contents)
  (%make-queue name (coerce initial-contents 'list)))

(defun enqueue (value queue)
  (setf (queue-items queue) (append (queue-items queue) (list value)))
  value)

(defun dequeue (queue)
  "The first value and T, or NIL and NIL when QUEUE is empty."
  (if (queue-items queue)
      (values (pop (queue-items queue)) t)
      (values nil nil)))

(defun list-queue-contents (queue)
  (copy-list (queue-items queue)))

(defun queue-count (queue)
  (length (queue-items queue)))

(defun queue-empty-p (queue)
  (null (queue-items queue)))

(defstruct (mailbox (:constructor %make-mailbox (name messages)) (:copier nil)
                    (:predicate mailboxp))
  name (messages '()))

(defun make-mailbox (&key name initial-contents)
  (%make-mailbox name (coerce initial-contents 'list)))

(defun send-message (mailbox message)
  (setf (mailbox-messages mailbox) (append (mailbox-messages mailbox) (list message)))
  nil)

(defun receive-message-no-hang (mailbox)
  "The first message and T, or NIL and NIL when MAILBOX is empty."
  (if (mailbox-messages mailbox)
      (values (pop (mailbox-messages mailbox)) t)
      (values nil nil)))

(defun receive-message (mailbox &key timeout)
  "The first message and T. An empty mailbox: no other thread can send one; with a timeout,
NIL and NIL, without, the wait never ends."
  (sb-sys::deadline-may-pass)
  (cond ((mailbox-messages mailbox) (receive-message-no-hang mailbox))
        (timeout (values nil nil))
        (t (sfi-impl::%incomplete
            "SB-CONCURRENCY:RECEIVE-MESSAGE waits for a message no thread can send"))))

(defun receive-pending-messages (mailbox &optional n)
  (let ((messages (mailbox-messages mailbox)))
    (when (and n (< n (length messages)))
      (setq messages (subseq messages 0 n)))
    (setf (mailbox-messages mailbox) (nthcdr (length messages) (mailbox-messages mailbox)))
    messages))

(defun list-mailbox-messages (mailbox)
  (copy-list (mailbox-messages mailbox)))

(defun mailbox-count (mailbox)
  (length (mailbox-messages mailbox)))

(defun mailbox-empty-p (mailbox)
  (null (mailbox-messages mailbox)))

;;; ------------------------------------------------------------------------------------------
;;; SB-ROTATE-BYTE

(in-package :sb-rotate-byte)

(defun rotate-byte (count bytespec integer)
  "(rotate-byte count bytespec integer): INTEGER with the field BYTESPEC rotated left by
COUNT bits (right for a negative COUNT)."
  (let* ((size (byte-size bytespec))
         (field (ldb bytespec integer))
         (shift (if (zerop size) 0 (mod count size))))
    (dpb (ldb (byte size 0) (logior (ash field shift) (ash field (- shift size))))
         bytespec integer)))
