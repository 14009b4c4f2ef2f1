;;;; SBCL's own packages (SB-INT, SB-EXT, SB-THREAD, ...) as the prelude provides them:
;;;; what a single-threaded program sees, so SBCL can check it (prelude/06-sbcl.lisp).

;;; case: simple-reader-error-is-a-reader-error-and-a-simple-condition
(let ((c (make-condition 'sb-int:simple-reader-error :stream nil :format-control "x"
                                                     :format-arguments '())))
  (list (typep c 'reader-error) (typep c 'simple-condition) (typep c 'parse-error)
        (typep c 'stream-error) (typep c 'error)))

;;; case: simple-reader-error-is-handled-as-a-reader-error
(handler-case (error 'sb-int:simple-reader-error :stream nil :format-control "bad ~a"
                                                 :format-arguments '(1))
  (reader-error (e) (simple-condition-format-arguments e)))

;;; case: sbcl-simple-conditions-have-both-parents
(list (subtypep 'sb-int:simple-program-error 'program-error)
      (subtypep 'sb-int:simple-program-error 'simple-condition)
      (subtypep 'sb-int:simple-style-warning 'style-warning)
      (subtypep 'sb-int:simple-style-warning 'simple-condition)
      (subtypep 'sb-int:simple-control-error 'control-error)
      (subtypep 'sb-int:simple-file-error 'file-error)
      (subtypep 'sb-int:simple-parse-error 'parse-error))

;;; case: simple-program-error-reports-its-format-control
(handler-case (error 'sb-int:simple-program-error :format-control "bad ~a"
                                                  :format-arguments '(1))
  (program-error (e) (princ-to-string e)))

;;; case: deadline-timeout-is-a-timeout-and-not-an-error
(list (subtypep 'sb-sys:deadline-timeout 'sb-ext:timeout)
      (subtypep 'sb-ext:timeout 'serious-condition)
      (subtypep 'sb-ext:timeout 'error))

;;; case: timeout-is-handled-as-a-serious-condition
(handler-case (error 'sb-sys:deadline-timeout :seconds 2)
  (serious-condition (c) (typep c 'sb-ext:timeout)))

;;; case: redefinition-warning-is-a-style-warning
(list (subtypep 'sb-kernel:redefinition-warning 'style-warning)
      (subtypep 'sb-ext:compiler-note 'warning)
      (subtypep 'sb-ext:compiler-note 'condition))

;;; case: package-locked-error-is-a-package-error
(list (subtypep 'sb-ext:package-locked-error 'package-error)
      (subtypep 'sb-ext:package-locked-error 'sb-ext:package-lock-violation)
      (subtypep 'sb-ext:package-locked-error 'simple-condition))

;;; case: package-at-variance-is-a-simple-warning
(list (subtypep 'sb-int:package-at-variance 'simple-warning)
      (subtypep 'sb-int:package-at-variance 'sb-int:reference-condition))

;;; case: style-warn-signals-a-simple-style-warning
(handler-case (sb-int:style-warn "x ~a" 1)
  (warning (w) (list (type-of w) (princ-to-string w))))

;;; case: sbcl-declarations-are-accepted
(defun add-twice (x)
  (declare (sb-ext:muffle-conditions style-warning))
  (let ((l (list x x)))
    (declare (sb-int:truly-dynamic-extent l))
    (declare (sb-ext:unmuffle-conditions style-warning))
    (apply #'+ l)))
(locally (declare (sb-ext:muffle-conditions compiler-note)) nil)
(add-twice 4)

;;; case: alien-package-has-its-nickname
(package-name (find-package "SB-C-CALL"))

;;; case: with-mutex-returns-the-bodys-values
(multiple-value-list (sb-thread:with-mutex ((sb-thread:make-mutex)) (values 1 2)))

;;; case: with-mutex-holds-the-mutex-in-its-body-only
(let ((m (sb-thread:make-mutex :name "lock")))
  (list (sb-thread:holding-mutex-p m)
        (sb-thread:with-mutex (m) (sb-thread:holding-mutex-p m))
        (sb-thread:holding-mutex-p m)
        (sb-thread:mutex-name m)))

;;; case: with-mutex-releases-the-mutex-on-a-non-local-exit
(let ((m (sb-thread:make-mutex)))
  (catch 'out
    (sb-thread:with-mutex (m) (throw 'out 1)))
  (sb-thread:holding-mutex-p m))

;;; case: with-mutex-inside-with-mutex-is-a-recursive-lock-error
(let ((m (sb-thread:make-mutex)))
  (sb-thread:with-mutex (m)
    (sb-thread:with-mutex (m) 1)))

;;; case: with-recursive-lock-nests
(let ((m (sb-thread:make-mutex)))
  (multiple-value-list
   (sb-thread:with-recursive-lock (m)
     (sb-thread:with-recursive-lock (m)
       (values (sb-thread:holding-mutex-p m) 4)))))

;;; case: grab-mutex-and-release-mutex
(let ((m (sb-thread:make-mutex)))
  (list (sb-thread:grab-mutex m) (sb-thread:holding-mutex-p m)
        (progn (sb-thread:release-mutex m) (sb-thread:holding-mutex-p m))))

;;; case: condition-notify-and-broadcast-return-nil
(let ((queue (sb-thread:make-waitqueue :name "q")))
  (list (sb-thread:condition-notify queue) (sb-thread:condition-broadcast queue)
        (sb-thread:waitqueue-name queue)))

;;; case: the-current-thread-is-the-main-thread
(list (typep sb-thread:*current-thread* 'sb-thread:thread)
      (sb-thread:thread-name sb-thread:*current-thread*)
      (sb-thread:thread-alive-p sb-thread:*current-thread*)
      (not (null (member sb-thread:*current-thread* (sb-thread:list-all-threads)))))

;;; case: join-thread-returns-the-values-of-the-threads-function
(multiple-value-list
 (sb-thread:join-thread
  (sb-thread:make-thread (lambda (a b) (values b a)) :arguments '(1 2) :name "worker")))

;;; case: a-thread-keeps-its-name
(sb-thread:thread-name (sb-thread:make-thread (lambda () nil) :name "worker"))

;;; case: a-thread-sees-the-global-value-and-itself
(defvar *shared* 10)
(sb-thread:join-thread
 (sb-thread:make-thread (lambda ()
                          (list *shared*
                                (eq sb-thread:*current-thread* sb-thread:*current-thread*)))))

;;; case: symbol-value-in-the-current-thread-sees-its-binding
(defvar *seen* 5)
(let ((*seen* 6))
  (sb-thread:symbol-value-in-thread '*seen* sb-thread:*current-thread*))

;;; case: with-deadline-returns-the-bodys-values
(multiple-value-list (sb-sys:with-deadline (:seconds 10) (values 1 2)))

;;; case: words-have-64-bits
(list sb-vm:n-word-bits (typep (1- (expt 2 64)) 'sb-ext:word) (typep -1 'sb-vm:word)
      (eq 'sb-ext:word 'sb-vm:word) (= sb-ext:most-positive-word (1- (expt 2 64))))

;;; case: float-infinities-and-their-predicates
(list (sb-ext:float-infinity-p sb-ext:double-float-positive-infinity)
      (sb-ext:float-infinity-p sb-ext:single-float-negative-infinity)
      (sb-ext:float-infinity-p 1.0)
      (sb-ext:float-nan-p 1.0d0)
      (> sb-ext:single-float-positive-infinity most-positive-single-float)
      (typep sb-ext:single-float-negative-infinity 'single-float)
      (typep sb-ext:long-float-positive-infinity 'double-float))

;;; case: float-infinity-p-of-an-integer-is-a-type-error
(sb-ext:float-infinity-p 1)

;;; case: named-lambda-is-a-function
(funcall (lambda () (funcall (sb-int:named-lambda twice (x) (* 2 x)) 4)))

;;; case: defglobal-keeps-its-first-value
(sb-ext:defglobal **counter** 1)
(sb-ext:defglobal **counter** 2)
**counter**

;;; case: compare-and-swap-stores-when-the-old-value-matches
(defvar *cell* 1)
(list (sb-ext:compare-and-swap (symbol-value '*cell*) 1 5) *cell*
      (sb-ext:compare-and-swap (symbol-value '*cell*) 1 7) *cell*)

;;; case: atomic-incf-returns-the-old-value
(let ((c (list 1)))
  (list (sb-ext:atomic-incf (car c)) (sb-ext:atomic-decf (car c) 3) c))

;;; case: gc-returns-nil
(list (sb-ext:gc) (sb-ext:gc :full t))

;;; case: weak-pointers-keep-their-value
(let* ((object (list 1 2))
       (pointer (sb-ext:make-weak-pointer object)))
  (list (sb-ext:weak-pointer-p pointer) (eq (sb-ext:weak-pointer-value pointer) object)))

;;; case: finalize-returns-the-object
(let ((object (list 1)))
  (list (eq (sb-ext:finalize object (lambda () nil)) object)
        (sb-ext:cancel-finalization object)))

;;; case: fun-name-of-named-functions
(defun named-here () 1)
(funcall (lambda () (list (sb-impl::%fun-name #'car) (sb-impl::%fun-name #'named-here))))

;;; case: class-slots-of-a-class
(defclass point () ((x :initarg :x) (y)))
(make-instance 'point)
(list (mapcar #'sb-mop:slot-definition-name (sb-mop:class-slots (find-class 'point)))
      (mapcar #'sb-mop:slot-definition-initargs (sb-mop:class-slots (find-class 'point))))

;;; case: function-lambda-list-of-a-lambda
(require :sb-introspect)
(sb-introspect:function-lambda-list (lambda (a &optional b &rest r) (list a b r)))

;;; case: a-queue-is-first-in-first-out
(require :sb-concurrency)
(let ((q (sb-concurrency:make-queue :initial-contents '(1 2))))
  (sb-concurrency:enqueue 3 q)
  (list (multiple-value-list (sb-concurrency:dequeue q))
        (sb-concurrency:list-queue-contents q)
        (sb-concurrency:queue-count q)
        (sb-concurrency:queue-empty-p q)
        (sb-concurrency:queuep q)))

;;; case: dequeue-of-an-empty-queue
(require :sb-concurrency)
(multiple-value-list (sb-concurrency:dequeue (sb-concurrency:make-queue)))

;;; case: sb-queue-has-sb-concurrencys-queues
(require :sb-queue)
(list (eq 'sb-queue:enqueue 'sb-concurrency:enqueue)
      (let ((q (sb-queue:make-queue)))
        (sb-queue:enqueue :a q)
        (sb-queue:list-queue-contents q)))

;;; case: a-mailbox-delivers-its-messages-in-order
(require :sb-concurrency)
(let ((box (sb-concurrency:make-mailbox :name "box")))
  (list (sb-concurrency:send-message box 1)
        (progn (sb-concurrency:send-message box 2) (sb-concurrency:mailbox-count box))
        (sb-concurrency:list-mailbox-messages box)
        (multiple-value-list (sb-concurrency:receive-message box))
        (multiple-value-list (sb-concurrency:receive-message-no-hang box))
        (multiple-value-list (sb-concurrency:receive-message-no-hang box))
        (sb-concurrency:mailbox-empty-p box)))

;;; case: receive-message-with-a-timeout-from-an-empty-mailbox
(require :sb-concurrency)
(multiple-value-list (sb-concurrency:receive-message (sb-concurrency:make-mailbox)
                                                     :timeout 0.01))

;;; case: rotate-byte-rotates-a-field
(require :sb-rotate-byte)
(list (sb-rotate-byte:rotate-byte 3 (byte 32 0) 1)
      (sb-rotate-byte:rotate-byte -1 (byte 8 0) 1)
      (sb-rotate-byte:rotate-byte 4 (byte 8 4) #xABCD)
      (sb-rotate-byte:rotate-byte 1 (byte 32 0) #x80000000))

;;; case: character-macro-array-holds-the-macro-characters-by-code
(let ((array (sb-impl::character-macro-array (copy-readtable nil))))
  (list (length array) (not (null (svref array (char-code #\())))
        (svref array (char-code #\a))))

;;; case: character-macro-hash-table-of-the-standard-readtable-is-empty
(hash-table-count (sb-impl::character-macro-hash-table (copy-readtable nil)))

;;; case: dispatch-tables-of-the-standard-readtable
(let ((tables (sb-impl::dispatch-tables (copy-readtable nil))))
  (list (mapcar #'car tables)
        (not (null (gethash #\' (cdr (assoc #\# tables)))))))

;;; case: setf-dispatch-tables-changes-nothing
(let ((readtable (copy-readtable nil)))
  (list (setf (sb-impl::dispatch-tables readtable) nil)
        (mapcar #'car (sb-impl::dispatch-tables readtable))))

;;; case: fun-name-of-the-dispatching-macro-function
(funcall (lambda () (sb-impl::%fun-name (get-macro-character #\#))))

;;; case: define-hash-table-test-returns-its-name
(defun same-parity-p (a b) (eq (evenp a) (evenp b)))
(defun parity-hash (a) (if (evenp a) 0 1))
(sb-ext:define-hash-table-test same-parity-p parity-hash)
