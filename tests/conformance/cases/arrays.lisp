;;;; Arrays: multi-dimensional and non-simple arrays (adjustable, fill pointers, displaced),
;;;; bit arrays. A non-simple array is changed in place and may be shared.

;;; case: vector-push-extend-grows-an-empty-adjustable-vector
(let ((v (make-array 0 :adjustable t :fill-pointer 0)))
  (vector-push-extend 1 v)
  (length v))

;;; case: vector-push-extend-is-seen-through-every-reference
(let* ((v (make-array 0 :adjustable t :fill-pointer 0))
       (holder (list v)))
  (vector-push-extend 'a (first holder))
  (vector-push-extend 'b v)
  (list v (first holder) (eq v (first holder))))

;;; case: vector-push-extend-in-a-function-changes-the-callers-vector
(defun add-twice (item vector)
  (vector-push-extend item vector)
  (vector-push-extend item vector))
(let ((v (make-array 1 :adjustable t :fill-pointer 0)))
  (add-twice 7 v)
  (list v (length v)))

;;; case: vector-push-extend-doubles-the-size
(let ((v (make-array 0 :adjustable t :fill-pointer 0)) (sizes '()))
  (dotimes (i 5) (vector-push-extend i v) (push (array-dimension v 0) sizes))
  (nreverse sizes))

;;; case: vector-push-extend-by-an-extension
(let ((v (make-array 2 :fill-pointer 2 :adjustable t :initial-element 0)))
  (vector-push-extend 9 v 10)
  (list (array-dimension v 0) (length v) v))

;;; case: vector-push-returns-the-index-or-nil-when-full
(let ((v (make-array 2 :fill-pointer 0)))
  (list (vector-push 'a v) (vector-push 'b v) (vector-push 'c v) v))

;;; case: vector-pop-returns-the-last-active-element
(let ((v (make-array 3 :fill-pointer 3 :initial-contents '(1 2 3))))
  (list (vector-pop v) (length v) (aref v 2) v))

;;; case: vector-pop-of-an-empty-vector-is-an-error
(vector-pop (make-array 2 :fill-pointer 0))

;;; case: fill-pointer-limits-the-sequence-functions
(let ((v (make-array 5 :fill-pointer 3 :initial-contents '(1 2 3 4 5))))
  (list (length v) (find 4 v) (position 3 v) (coerce v 'list) (subseq v 1) (reverse v)
        (count-if #'oddp v) (reduce #'+ v) (map 'list #'1+ v) (elt v 2)))

;;; case: elt-beyond-the-fill-pointer-is-an-error
(elt (make-array 3 :fill-pointer 1 :initial-element 0) 2)

;;; case: setf-fill-pointer
(let ((v (make-array 4 :fill-pointer 1 :initial-contents '(a b c d))))
  (setf (fill-pointer v) 3)
  (list (fill-pointer v) v))

;;; case: fill-pointer-of-a-simple-vector-is-an-error
(fill-pointer (vector 1 2))

;;; case: array-predicates-of-a-vector-with-a-fill-pointer
(let ((v (make-array 3 :fill-pointer 0)))
  (list (array-has-fill-pointer-p v) (adjustable-array-p v) (vectorp v) (arrayp v)
        (simple-vector-p v) (typep v 'simple-array) (typep v 'sequence)
        (array-has-fill-pointer-p (vector 1)) (adjustable-array-p (vector 1))))

;;; case: string-with-a-fill-pointer-is-a-string
(let ((s (make-array 0 :element-type 'character :adjustable t :fill-pointer 0)))
  (vector-push-extend #\a s)
  (vector-push-extend #\b s)
  (list s (stringp s) (string-upcase s) (length s) (concatenate 'string s "c")
        (string= s "ab") (intern s "KEYWORD") (format nil "<~A>" s)))

;;; case: format-to-a-string-with-a-fill-pointer-appends
(let ((s (make-array 0 :element-type 'character :adjustable t :fill-pointer 0)))
  (format s "a~D" 1)
  (format s "-~A" 'b)
  s)

;;; case: setf-aref-of-an-adjustable-vector-changes-it-in-place
(let* ((v (make-array 3 :adjustable t :initial-element 0))
       (w v))
  (setf (aref v 1) 'x)
  (list w (eq v w)))

;;; case: adjust-array-keeps-the-elements-and-the-identity
(let* ((v (make-array 2 :adjustable t :initial-contents '(a b)))
       (w (adjust-array v 4 :initial-element 'z)))
  (list (eq v w) v (array-dimensions v)))

;;; case: adjust-array-of-a-simple-vector-makes-a-new-one
(let* ((v (vector 1 2 3))
       (w (adjust-array v 5 :initial-element 0)))
  (list v w))

;;; case: adjust-array-of-a-matrix-keeps-the-common-elements
(let ((a (adjust-array (make-array '(2 3) :initial-contents '((1 2 3) (4 5 6))) '(3 2)
                       :initial-element 0)))
  (list (array-dimensions a) (loop for i below 6 collect (row-major-aref a i))))

;;; case: adjust-array-moves-the-fill-pointer
(let ((v (make-array 4 :fill-pointer 4 :adjustable t :initial-contents '(1 2 3 4))))
  (adjust-array v 2)
  (list (length v) v (adjust-array v 6 :fill-pointer 5 :initial-element 0)))

;;; case: make-array-of-two-dimensions
(let ((a (make-array '(2 3) :initial-contents '((1 2 3) (4 5 6)))))
  (list (aref a 1 2) (array-rank a) (array-dimensions a) (array-dimension a 1)
        (array-total-size a) (row-major-aref a 4) (array-row-major-index a 1 1)
        (array-in-bounds-p a 1 2) (array-in-bounds-p a 2 0)))

;;; case: setf-aref-of-a-matrix
(let ((a (make-array '(2 2) :initial-element 0)))
  (setf (aref a 0 1) 5)
  (incf (aref a 1 1) 2)
  (setf (row-major-aref a 2) 7)
  (list (aref a 0 1) (aref a 1 1) (aref a 1 0) (array-dimensions a)))

;;; case: aref-out-of-bounds-is-an-error
(let ((a (make-array '(2 2) :initial-element 0)))
  (aref a 1 2))

;;; case: make-array-of-rank-zero
(let ((a (make-array '() :initial-element 5)))
  (list (aref a) (array-rank a) (array-dimensions a) (array-total-size a)))

;;; case: initial-contents-of-the-wrong-length-is-an-error
(make-array '(2 2) :initial-contents '((1 2) (3)))

;;; case: displaced-array-shows-its-target
(let* ((matrix (make-array '(2 2) :initial-contents '((1 2) (3 4))))
       (flat (make-array 4 :displaced-to matrix)))
  (multiple-value-bind (target offset) (array-displacement flat)
    (list flat (length flat) (aref flat 3) (eq target matrix) offset
          (multiple-value-list (array-displacement matrix)))))

;;; case: displaced-array-with-an-offset
(let ((v (make-array 2 :displaced-to (vector 1 2 3 4) :displaced-index-offset 1)))
  (coerce v 'list))

;;; case: array-element-types
(list (array-element-type (make-array 2))
      (array-element-type (make-string 2))
      (array-element-type (make-array 2 :element-type 'bit))
      (array-element-type (make-array 2 :element-type 'fixnum :adjustable t))
      (array-element-type (make-array 2 :element-type 'character :fill-pointer 0)))

;;; case: upgraded-array-element-types
(mapcar #'upgraded-array-element-type
        '(t character standard-char base-char bit fixnum (integer 0 5) (unsigned-byte 8)
          (signed-byte 8) (signed-byte 32) (mod 300) single-float double-float symbol
          (integer -1 1) (unsigned-byte 64) (integer 0 1)))

;;; case: compound-array-types
(list (typep "ab" '(simple-array character (2))) (typep "ab" '(string 3))
      (typep (vector 1 2) '(simple-vector 2)) (typep (vector 1 2) '(vector t))
      (typep (make-array '(2 3)) '(array t (2 *))) (typep (make-array '(2 3)) '(array * 1))
      (typep (make-array 2 :adjustable t) '(vector t)) (typep "ab" '(vector character))
      (typep (vector 1) '(vector character)))

;;; case: bit-vectors
(let ((a (make-array 4 :element-type 'bit :initial-contents '(1 0 1 1)))
      (b (make-array 4 :element-type 'bit :initial-contents '(1 1 0 0))))
  (list (mapcar (lambda (bits) (coerce bits 'list))
                (list (bit-and a b) (bit-ior a b) (bit-xor a b) (bit-eqv a b) (bit-nand a b)
                      (bit-nor a b) (bit-andc1 a b) (bit-andc2 a b) (bit-orc1 a b)
                      (bit-orc2 a b) (bit-not a)))
        (bit a 0) (sbit a 1) (bit-vector-p a) (simple-bit-vector-p a)
        (bit-vector-p (vector 1 0)) (length a)))

;;; case: bit-and-into-an-adjustable-bit-vector
(let ((a (make-array 3 :element-type 'bit :adjustable t :initial-contents '(1 1 0)))
      (b (make-array 3 :element-type 'bit :initial-contents '(1 0 1))))
  (bit-and a b t)
  (list (coerce a 'list) (bit-vector-p a) (simple-bit-vector-p a)))

;;; case: setf-bit-of-a-fresh-bit-vector
(let ((a (make-array 3 :element-type 'bit :initial-element 0)))
  (setf (bit a 1) 1)
  (setf (sbit a 2) 1)
  (coerce a 'list))

;;; case: a-bit-vector-holds-only-bits
(let ((a (make-array 3 :element-type 'bit :initial-element 0)))
  (setf (aref a 0) 2))

;;; case: a-string-holds-only-characters
(let ((s (make-array 2 :element-type 'character :adjustable t :initial-element #\a)))
  (setf (aref s 0) 1))

;;; case: sort-changes-a-vector-with-a-fill-pointer-in-place
(let ((v (make-array 5 :fill-pointer 4 :initial-contents '(3 1 2 0 9))))
  (sort v #'<)
  (list v (aref v 4)))

;;; case: nreverse-fill-and-replace-change-a-non-simple-vector-in-place
(let ((v (make-array 4 :adjustable t :initial-contents '(1 2 3 4))))
  (nreverse v)
  (let ((reversed (coerce v 'list)))
    (fill v 0 :start 3)
    (let ((filled (coerce v 'list)))
      (replace v '(a b c) :start1 1 :start2 1)
      (list reversed filled v))))

;;; case: map-into-a-vector-with-a-fill-pointer
(let ((v (make-array 3 :fill-pointer 3 :initial-element 0)))
  (map-into v #'+ '(1 2 3) '(10 20 30))
  v)

;;; case: equalp-of-a-non-simple-vector-and-a-simple-one
(let ((v (make-array 2 :fill-pointer 2 :initial-contents '(1 2))))
  (list (equalp v #(1 2)) (equal v v) (eql v v)))

;;; case: setf-functions-of-arrays
(let ((v (make-array 2 :adjustable t :initial-element 0))
      (s (make-array 2 :element-type 'character :adjustable t :initial-element #\a)))
  (funcall #'(setf aref) 5 v 1)
  (funcall #'(setf elt) 6 v 0)
  (funcall #'(setf char) #\z s 0)
  (funcall #'(setf fill-pointer) 0 (make-array 2 :fill-pointer 2))
  (list v s))

;;; case: setf-functions-exist-for-the-standard-accessors
(every (lambda (name) (fboundp (list 'setf name)))
       '(car cdr caddr first tenth rest nth elt aref svref char schar bit sbit
         row-major-aref fill-pointer gethash symbol-value symbol-function symbol-plist
         fdefinition slot-value))

;;; case: adjust-array-keeps-the-fill-pointer-or-sets-it
(let ((v (make-array 4 :fill-pointer 2 :adjustable t :initial-contents '(1 2 3 4))))
  (adjust-array v 3)
  (list (length v) (array-dimension v 0)
        (adjust-array v 6 :fill-pointer 5 :initial-element 0)))

;;; case: type-of-arrays
(list (type-of (make-array 3 :fill-pointer 0))
      (type-of (make-array 3 :element-type 'character :adjustable t :fill-pointer 0))
      (type-of (make-array '(2 3)))
      (type-of (make-array '(2 2) :adjustable t))
      (type-of (make-array 3 :element-type 'bit))
      (type-of (make-array 0 :element-type 'bit :adjustable t :fill-pointer 0)))

;;; case: methods-dispatch-on-non-simple-arrays
(defgeneric kind-of (x))
(defmethod kind-of ((x string)) 'string)
(defmethod kind-of ((x vector)) 'vector)
(defmethod kind-of ((x array)) 'array)
(defmethod kind-of ((x t)) 'other)
(list (kind-of (make-array 2 :fill-pointer 0))
      (kind-of (make-array 2 :element-type 'character :adjustable t))
      (kind-of (make-array '(2 2))) (kind-of (make-array 2 :element-type 'bit)) (kind-of 1))
