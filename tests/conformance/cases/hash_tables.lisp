;;;; Hash tables: make-hash-table, gethash, remhash, maphash, hash-table-count.

;;; case: gethash-missing-two-values
(let ((h (make-hash-table)))
  (multiple-value-list (gethash 'missing h)))

;;; case: gethash-found-two-values
(let ((h (make-hash-table)))
  (setf (gethash 'k h) nil)
  (multiple-value-list (gethash 'k h)))

;;; case: gethash-default
(let ((h (make-hash-table)))
  (gethash 'missing h 'default))

;;; case: hash-table-count-after-puts
(let ((h (make-hash-table)))
  (setf (gethash 1 h) 'a (gethash 2 h) 'b (gethash 1 h) 'c)
  (hash-table-count h))

;;; case: hash-table-overwrite
(let ((h (make-hash-table)))
  (setf (gethash 'k h) 1)
  (setf (gethash 'k h) 2)
  (gethash 'k h))

;;; case: remhash-existing
(let ((h (make-hash-table)))
  (setf (gethash 'k h) 1)
  (list (remhash 'k h) (hash-table-count h) (gethash 'k h)))

;;; case: remhash-missing
(let ((h (make-hash-table))) (remhash 'nothing h))

;;; case: maphash-sum-values
(let ((h (make-hash-table)) (sum 0))
  (setf (gethash 'a h) 1 (gethash 'b h) 2 (gethash 'c h) 3)
  (maphash (lambda (k v) (declare (ignore k)) (incf sum v)) h)
  sum)

;;; case: maphash-returns-nil
(let ((h (make-hash-table)))
  (setf (gethash 'a h) 1)
  (maphash (lambda (k v) (list k v)) h))

;;; case: maphash-collect-sorted-keys
(let ((h (make-hash-table)) (keys '()))
  (dolist (k '(3 1 2)) (setf (gethash k h) (* k k)))
  (maphash (lambda (k v) (declare (ignore v)) (push k keys)) h)
  (sort keys #'<))

;;; case: hash-table-test-equal-strings
(let ((h (make-hash-table :test #'equal)))
  (setf (gethash "key" h) 'found)
  (gethash (copy-seq "key") h))

;;; case: hash-table-test-eql-strings-distinct
(let ((h (make-hash-table)))
  (setf (gethash (copy-seq "key") h) 'found)
  (gethash (copy-seq "key") h 'not-found))

;;; case: hash-table-test-equal-list-keys
(let ((h (make-hash-table :test 'equal)))
  (setf (gethash '(1 2) h) 'pair)
  (gethash (list 1 2) h))

;;; case: hash-table-count-empty
(hash-table-count (make-hash-table))

;;; case: hash-table-p
(list (hash-table-p (make-hash-table)) (hash-table-p '()))

;;; case: hash-table-incf-counts
(let ((h (make-hash-table)))
  (dolist (x '(a b a a c b)) (incf (gethash x h 0)))
  (list (gethash 'a h) (gethash 'b h) (gethash 'c h)))

;;; case: hash-table-push-onto-entry
(let ((h (make-hash-table)))
  (push 1 (gethash 'k h))
  (push 2 (gethash 'k h))
  (gethash 'k h))

;;; case: hash-table-mutated-in-function
(defun remember (table key value) (setf (gethash key table) value))
(let ((h (make-hash-table)))
  (remember h 'x 10)
  (gethash 'x h))

;;; case: hash-table-remhash-during-count
(let ((h (make-hash-table)))
  (dotimes (i 5) (setf (gethash i h) t))
  (remhash 0 h)
  (remhash 4 h)
  (hash-table-count h))

;;; case: gethash-on-non-table-is-type-error
(gethash 1 '(1 2))

;;; case: hash-table-size-and-rehash-parameters-of-a-default-table
(let ((h (make-hash-table))) (list (hash-table-size h) (hash-table-rehash-size h) (hash-table-rehash-threshold h)))

;;; case: with-hash-table-iterator-gives-each-entry-then-nil
(let ((h (make-hash-table)))
  (setf (gethash :a h) 1)
  (with-hash-table-iterator (next h)
    (list (multiple-value-list (next)) (multiple-value-list (next)))))

;;; case: define-hash-table-test-finds-keys-by-its-test
(defun same-floor (a b) (= (floor a) (floor b)))
(defun floor-hash (a) (sxhash (floor a)))
(sb-ext:define-hash-table-test same-floor floor-hash)
(let ((table (make-hash-table :test 'same-floor)))
  (setf (gethash 1.5 table) :a)
  (setf (gethash 1.7 table) :b)
  (list (gethash 1.2 table) (hash-table-count table) (gethash 3 table)))

;;; case: define-hash-table-test-removes-by-its-test
(defun same-floor (a b) (= (floor a) (floor b)))
(defun floor-hash (a) (sxhash (floor a)))
(sb-ext:define-hash-table-test same-floor floor-hash)
(let ((table (make-hash-table :test #'same-floor)))
  (setf (gethash 2.5 table) :a)
  (list (remhash 2.9 table) (hash-table-count table) (remhash 2.9 table)))

;;; case: define-hash-table-test-table-names-its-test
(defun same-floor (a b) (= (floor a) (floor b)))
(defun floor-hash (a) (sxhash (floor a)))
(sb-ext:define-hash-table-test same-floor floor-hash)
(hash-table-test (make-hash-table :test 'same-floor))

;;; case: make-hash-table-refuses-an-undefined-test
(make-hash-table :test 'string=)
