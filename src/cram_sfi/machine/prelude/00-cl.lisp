;;;; The Common Lisp functions that take functions as arguments, written in Lisp.
;;;; Builtins in Python cannot call back into Lisp, so mapcar, member :test, sort and friends
;;;; live here. Read in COMMON-LISP-USER, so (defun mapcar ...) defines CL:MAPCAR.

(in-package :common-lisp-user)

(defun sfi-impl::seq-list (sequence)
  (if (listp sequence) sequence (coerce sequence 'list)))

(defun sfi-impl::like-sequence (original list)
  (cond ((listp original) list)
        ((stringp original) (coerce list 'string))
        (t (coerce list 'vector))))

(defun sfi-impl::test-function (test test-not)
  (cond (test-not (let ((f test-not)) (lambda (a b) (not (funcall f a b)))))
        (test test)
        (t #'eql)))

(defun sfi-impl::key-of (key item)
  (if key (funcall key item) item))

(defun sfi-impl::firsts-and-rests (lists)
  "The cars of LISTS and their cdrs, or :END when one of them is exhausted."
  (let ((cars '()) (cdrs '()))
    (dolist (list lists (values (nreverse cars) (nreverse cdrs)))
      (when (endp list) (return :end))
      (push (car list) cars)
      (push (cdr list) cdrs))))

(defun mapcar (function list &rest more-lists)
  (if (null more-lists)
      (let ((result '()))
        (dolist (item list (nreverse result))
          (push (funcall function item) result)))
      (let ((lists (cons list more-lists)) (result '()))
        (loop
          (multiple-value-bind (cars cdrs) (sfi-impl::firsts-and-rests lists)
            (when (eq cars :end) (return (nreverse result)))
            (push (apply function cars) result)
            (setq lists cdrs))))))

(defun mapc (function list &rest more-lists)
  (apply #'mapcar function list more-lists)
  list)

(defun mapcan (function list &rest more-lists)
  (apply #'append (apply #'mapcar function list more-lists)))

(defun maplist (function list &rest more-lists)
  (let ((lists (cons list more-lists)) (result '()))
    (loop
      (when (some #'endp lists) (return (nreverse result)))
      (push (apply function lists) result)
      (setq lists (mapcar #'cdr lists)))))

(defun mapl (function list &rest more-lists)
  (apply #'maplist function list more-lists)
  list)

(defun mapcon (function list &rest more-lists)
  (apply #'append (apply #'maplist function list more-lists)))

(defun map (result-type function sequence &rest more-sequences)
  (let ((result (apply #'mapcar function (sfi-impl::seq-list sequence)
                       (mapcar #'sfi-impl::seq-list more-sequences))))
    (if result-type (coerce result result-type) nil)))

(defun map-into (target function &rest sequences)
  (declare (ignore target function sequences))
  (error "MAP-INTO modifies its target destructively, which cram-sfi does not support"))

(defun every (predicate sequence &rest more)
  (let ((lists (cons (sfi-impl::seq-list sequence) (mapcar #'sfi-impl::seq-list more))))
    (loop
      (multiple-value-bind (cars cdrs) (sfi-impl::firsts-and-rests lists)
        (when (eq cars :end) (return t))
        (unless (apply predicate cars) (return nil))
        (setq lists cdrs)))))

(defun some (predicate sequence &rest more)
  (let ((lists (cons (sfi-impl::seq-list sequence) (mapcar #'sfi-impl::seq-list more))))
    (loop
      (multiple-value-bind (cars cdrs) (sfi-impl::firsts-and-rests lists)
        (when (eq cars :end) (return nil))
        (let ((value (apply predicate cars)))
          (when value (return value)))
        (setq lists cdrs)))))

(defun notany (predicate sequence &rest more)
  (not (apply #'some predicate sequence more)))

(defun notevery (predicate sequence &rest more)
  (not (apply #'every predicate sequence more)))

(defun complement (function)
  (lambda (&rest arguments) (not (apply function arguments))))

(defun constantly (value)
  (lambda (&rest arguments) (declare (ignore arguments)) value))

(defun reduce (function sequence &key key from-end (start 0) end
                                   (initial-value nil initial-value-p))
  (let* ((items (subseq (sfi-impl::seq-list sequence) start end))
         (items (if key (mapcar key items) items))
         (items (if from-end (reverse items) items))
         (combine (if from-end (lambda (acc x) (funcall function x acc)) function)))
    (cond (initial-value-p
           (let ((acc initial-value))
             (dolist (item items acc) (setq acc (funcall combine acc item)))))
          ((null items) (funcall function))
          (t (let ((acc (car items)))
               (dolist (item (cdr items) acc) (setq acc (funcall combine acc item))))))))

;;; Searching and filtering

(defun sfi-impl::matches (item element test test-not key)
  (funcall (sfi-impl::test-function test test-not) item (sfi-impl::key-of key element)))

(defun member (item list &key key test test-not)
  (if (or key test test-not)
      (do ((tail list (cdr tail)))
          ((endp tail) nil)
        (when (sfi-impl::matches item (car tail) test test-not key) (return tail)))
      (do ((tail list (cdr tail)))  ; the commonest call, EQL without a key: no funcalls
          ((endp tail) nil)
        (when (eql item (car tail)) (return tail)))))

(defun member-if (predicate list &key key)
  (do ((tail list (cdr tail)))
      ((endp tail) nil)
    (when (funcall predicate (sfi-impl::key-of key (car tail))) (return tail))))

(defun member-if-not (predicate list &key key)
  (member-if (complement predicate) list :key key))

(defun assoc (item alist &key key test test-not)
  (if (or key test test-not)
      (dolist (pair alist nil)
        (when (and pair (sfi-impl::matches item (car pair) test test-not key)) (return pair)))
      (dolist (pair alist nil)  ; EQL without a key: no funcalls
        (when (and pair (eql item (car pair))) (return pair)))))

(defun assoc-if (predicate alist &key key)
  (dolist (pair alist nil)
    (when (and pair (funcall predicate (sfi-impl::key-of key (car pair)))) (return pair))))

(defun assoc-if-not (predicate alist &key key)
  (assoc-if (complement predicate) alist :key key))

(defun rassoc (item alist &key key test test-not)
  (dolist (pair alist nil)
    (when (and pair (sfi-impl::matches item (cdr pair) test test-not key)) (return pair))))

(defun rassoc-if (predicate alist &key key)
  (dolist (pair alist nil)
    (when (and pair (funcall predicate (sfi-impl::key-of key (cdr pair)))) (return pair))))

(defun sfi-impl::bounded (sequence start end from-end)
  "The elements of SEQUENCE between START and END paired with their index, maybe reversed."
  (let ((pairs '()) (index 0))
    (dolist (element (sfi-impl::seq-list sequence))
      (when (and (>= index start) (or (null end) (< index end)))
        (push (cons index element) pairs))
      (incf index))
    (if from-end pairs (nreverse pairs))))

(defun find-if (predicate sequence &key key from-end (start 0) end)
  (dolist (pair (sfi-impl::bounded sequence start end from-end) nil)
    (when (funcall predicate (sfi-impl::key-of key (cdr pair))) (return (cdr pair)))))

(defun find-if-not (predicate sequence &rest options)
  (apply #'find-if (complement predicate) sequence options))

(defun find (item sequence &key key test test-not from-end (start 0) end)
  (let ((test (sfi-impl::test-function test test-not)))
    (find-if (lambda (x) (funcall test item x)) sequence
             :key key :from-end from-end :start start :end end)))

(defun position-if (predicate sequence &key key from-end (start 0) end)
  (dolist (pair (sfi-impl::bounded sequence start end from-end) nil)
    (when (funcall predicate (sfi-impl::key-of key (cdr pair))) (return (car pair)))))

(defun position-if-not (predicate sequence &rest options)
  (apply #'position-if (complement predicate) sequence options))

(defun position (item sequence &key key test test-not from-end (start 0) end)
  (let ((test (sfi-impl::test-function test test-not)))
    (position-if (lambda (x) (funcall test item x)) sequence
                 :key key :from-end from-end :start start :end end)))

(defun count-if (predicate sequence &key key from-end (start 0) end)
  (let ((count 0))
    (dolist (pair (sfi-impl::bounded sequence start end from-end) count)
      (when (funcall predicate (sfi-impl::key-of key (cdr pair))) (incf count)))))

(defun count-if-not (predicate sequence &rest options)
  (apply #'count-if (complement predicate) sequence options))

(defun count (item sequence &key key test test-not from-end (start 0) end)
  (let ((test (sfi-impl::test-function test test-not)))
    (count-if (lambda (x) (funcall test item x)) sequence
              :key key :from-end from-end :start start :end end)))

(defun remove-if (predicate sequence &key key from-end (start 0) end count)
  (let ((kept '()) (removed 0) (index 0)
        (items (sfi-impl::seq-list sequence)))
    (when from-end
      (return-from remove-if
        (sfi-impl::like-sequence
         sequence
         (reverse (remove-if predicate (reverse items) :key key :count count
                             :start (if end (- (length items) end) 0)
                             :end (if (plusp start) (- (length items) start) nil))))))
    (dolist (element items)
      (if (and (>= index start) (or (null end) (< index end))
               (or (null count) (< removed count))
               (funcall predicate (sfi-impl::key-of key element)))
          (incf removed)
          (push element kept))
      (incf index))
    (sfi-impl::like-sequence sequence (nreverse kept))))

(defun remove-if-not (predicate sequence &rest options)
  (apply #'remove-if (complement predicate) sequence options))

(defun remove (item sequence &key key test test-not from-end (start 0) end count)
  (let ((test (sfi-impl::test-function test test-not)))
    (remove-if (lambda (x) (funcall test item x)) sequence
               :key key :from-end from-end :start start :end end :count count)))

(defun delete (item sequence &rest options)
  (sfi-impl::keep-elements sequence (apply #'remove item sequence options)))
(defun delete-if (predicate sequence &rest options)
  (sfi-impl::keep-elements sequence (apply #'remove-if predicate sequence options)))
(defun delete-if-not (predicate sequence &rest options)
  (sfi-impl::keep-elements sequence (apply #'remove-if-not predicate sequence options)))

(defun remove-duplicates (sequence &key key test test-not from-end (start 0) end)
  (let* ((items (sfi-impl::seq-list sequence))
         (test (sfi-impl::test-function test test-not))
         (head (subseq items 0 start))
         (middle (subseq items start end))
         (tail (if end (nthcdr end items) nil))
         (kept '()))
    (if from-end
        (dolist (element middle)
          (unless (member (sfi-impl::key-of key element) kept
                          :test test :key (lambda (x) (sfi-impl::key-of key x)))
            (push element kept)))
        (do ((rest middle (cdr rest)))
            ((endp rest))
          (unless (member (sfi-impl::key-of key (car rest)) (cdr rest)
                          :test test :key (lambda (x) (sfi-impl::key-of key x)))
            (push (car rest) kept))))
    (sfi-impl::like-sequence sequence (append head (nreverse kept) tail))))

(defun delete-duplicates (sequence &rest options)
  (sfi-impl::keep-elements sequence (apply #'remove-duplicates sequence options)))

(defun substitute-if (new predicate sequence &key key count from-end (start 0) end)
  (declare (ignore from-end))
  (let ((changed 0) (index 0) (result '()))
    (dolist (element (sfi-impl::seq-list sequence))
      (if (and (>= index start) (or (null end) (< index end))
               (or (null count) (< changed count))
               (funcall predicate (sfi-impl::key-of key element)))
          (progn (incf changed) (push new result))
          (push element result))
      (incf index))
    (sfi-impl::like-sequence sequence (nreverse result))))

(defun substitute (new old sequence &key key test test-not count from-end (start 0) end)
  (let ((test (sfi-impl::test-function test test-not)))
    (substitute-if new (lambda (x) (funcall test old x)) sequence
                   :key key :count count :from-end from-end :start start :end end)))

(defun substitute-if-not (new predicate sequence &rest options)
  (apply #'substitute-if new (complement predicate) sequence options))

(defun nsubstitute (&rest arguments) (apply #'substitute arguments))
(defun nsubstitute-if (&rest arguments) (apply #'substitute-if arguments))

(defun subst (new old tree &key key test test-not)
  (let ((test (sfi-impl::test-function test test-not)))
    (labels ((walk (subtree)
               (cond ((funcall test old (sfi-impl::key-of key subtree)) new)
                     ((consp subtree) (cons (walk (car subtree)) (walk (cdr subtree))))
                     (t subtree))))
      (walk tree))))

(defun sublis (alist tree &key key test test-not)
  (labels ((walk (subtree)
             (let ((pair (assoc (sfi-impl::key-of key subtree) alist :test test
                                :test-not test-not)))
               (cond (pair (cdr pair))
                     ((consp subtree) (cons (walk (car subtree)) (walk (cdr subtree))))
                     (t subtree)))))
    (walk tree)))

;;; Sets

(defun adjoin (item list &key key test test-not)
  (if (member (sfi-impl::key-of key item) list :key key :test test :test-not test-not)
      list
      (cons item list)))

(defun union (list-1 list-2 &key key test test-not)
  (let ((result list-2))
    (dolist (item (reverse list-1) result)
      (unless (member (sfi-impl::key-of key item) list-2 :key key :test test
                      :test-not test-not)
        (push item result)))))

(defun intersection (list-1 list-2 &key key test test-not)
  (remove-if-not (lambda (item) (member (sfi-impl::key-of key item) list-2 :key key
                                        :test test :test-not test-not))
                 list-1))

(defun set-difference (list-1 list-2 &key key test test-not)
  (remove-if (lambda (item) (member (sfi-impl::key-of key item) list-2 :key key
                                    :test test :test-not test-not))
             list-1))

(defun subsetp (list-1 list-2 &key key test test-not)
  (every (lambda (item) (member (sfi-impl::key-of key item) list-2 :key key
                                :test test :test-not test-not))
         list-1))

(defun nunion (&rest arguments) (apply #'union arguments))
(defun nintersection (&rest arguments) (apply #'intersection arguments))
(defun nset-difference (&rest arguments) (apply #'set-difference arguments))

;;; Sorting: a stable merge sort (sort is stable too; CL allows it)

(defun sfi-impl::merge-lists (left right predicate key)
  (let ((result '()))
    (loop
      (cond ((null left) (return (nreconc result right)))
            ((null right) (return (nreconc result left)))
            ((funcall predicate (sfi-impl::key-of key (car right))
                      (sfi-impl::key-of key (car left)))
             (push (pop right) result))
            (t (push (pop left) result))))))

(defun sfi-impl::merge-sort (list predicate key)
  (if (or (null list) (null (cdr list)))
      list
      (let* ((half (floor (length list) 2))
             (left (subseq list 0 half))
             (right (nthcdr half list)))
        (sfi-impl::merge-lists (sfi-impl::merge-sort left predicate key)
                               (sfi-impl::merge-sort right predicate key)
                               predicate key))))

(defun stable-sort (sequence predicate &key key)
  (let ((sorted (sfi-impl::merge-sort (sfi-impl::seq-list sequence) predicate key)))
    (if (listp sequence) sorted (sfi-impl::store-elements sequence sorted))))

(defun sort (sequence predicate &key key)
  (stable-sort sequence predicate :key key))

(defun merge (result-type sequence-1 sequence-2 predicate &key key)
  (coerce (sfi-impl::merge-lists (sfi-impl::seq-list sequence-1) (sfi-impl::seq-list sequence-2)
                                 predicate key)
          result-type))

;;; Hash tables

(defun maphash (function table)
  (dolist (pair (sfi-impl::hash-table-pairs table) nil)
    (funcall function (car pair) (cdr pair))))

(defmacro with-hash-table-iterator ((name hash-table) &body body)
  "(NAME) gives T, a key and its value, then NIL once every entry was given (the entries as
they were when the form was entered)."
  (let ((entries (gensym "ENTRIES")))
    `(let ((,entries (sfi-impl::hash-table-pairs ,hash-table)))
       (macrolet ((,name ()
                    '(if ,entries
                         (let ((entry (pop ,entries)))
                           (values t (car entry) (cdr entry)))
                         nil)))
         ,@body))))

(defmacro loop-finish ()
  "Only LOOP bodies may use it: LOOP defines it there."
  (error "LOOP-FINISH is only allowed inside LOOP"))
