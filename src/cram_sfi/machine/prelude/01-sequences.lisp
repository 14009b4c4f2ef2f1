;;;; More sequence, list, string and symbol functions of Common Lisp, and the SETF functions of
;;;; the standard accessors. Read in COMMON-LISP-USER, so (defun mismatch ...) defines
;;;; CL:MISMATCH. Destructive functions change non-simple arrays in place; conses and simple
;;;; vectors are immutable, so on them they return a new structure (docs/semantics.md).

(in-package :common-lisp-user)

;;; Sequences

(defun mismatch (sequence-1 sequence-2 &key from-end test test-not key
                                          (start1 0) end1 (start2 0) end2)
  (let* ((test (sfi-impl::test-function test test-not))
         (items-1 (subseq (sfi-impl::seq-list sequence-1) start1 end1))
         (items-2 (subseq (sfi-impl::seq-list sequence-2) start2 end2))
         (same (sfi-impl::same-prefix-length (if from-end (reverse items-1) items-1)
                                             (if from-end (reverse items-2) items-2)
                                             test key)))
    (cond ((= same (length items-1) (length items-2)) nil)
          (from-end (- (+ start1 (length items-1)) same))
          (t (+ start1 same)))))

(defun sfi-impl::same-prefix-length (items-1 items-2 test key)
  (let ((count 0))
    (loop
      (when (or (endp items-1) (endp items-2)
                (not (funcall test (sfi-impl::key-of key (car items-1))
                              (sfi-impl::key-of key (car items-2)))))
        (return count))
      (setq items-1 (cdr items-1) items-2 (cdr items-2) count (+ count 1)))))

(defun nsubstitute-if-not (new predicate sequence &rest options)
  (apply #'substitute-if new (complement predicate) sequence options))

(defun map-into (target function &rest sequences)
  (let* ((count (reduce #'min (mapcar #'length sequences) :initial-value (length target)))
         (lists (mapcar (lambda (sequence) (subseq (sfi-impl::seq-list sequence) 0 count))
                        sequences))
         (values (if lists
                     (apply #'mapcar function lists)
                     (let ((result '()))
                       (dotimes (i count (nreverse result)) (push (funcall function) result))))))
    (replace target values)))

;;; Trees and lists

(defun tree-equal (tree-1 tree-2 &key test test-not)
  (let ((test (sfi-impl::test-function test test-not)))
    (labels ((same (a b)
               (if (and (consp a) (consp b))
                   (and (same (car a) (car b)) (same (cdr a) (cdr b)))
                   (and (atom a) (atom b) (funcall test a b) t))))
      (same tree-1 tree-2))))

(defun subst-if (new predicate tree &key key)
  (labels ((walk (subtree)
             (cond ((funcall predicate (sfi-impl::key-of key subtree)) new)
                   ((consp subtree) (cons (walk (car subtree)) (walk (cdr subtree))))
                   (t subtree))))
    (walk tree)))

(defun subst-if-not (new predicate tree &rest options)
  (apply #'subst-if new (complement predicate) tree options))

(defun nsubst (&rest arguments) (apply #'subst arguments))
(defun nsubst-if (&rest arguments) (apply #'subst-if arguments))
(defun nsubst-if-not (&rest arguments) (apply #'subst-if-not arguments))
(defun nsublis (&rest arguments) (apply #'sublis arguments))

(defun rassoc-if-not (predicate alist &key key)
  (rassoc-if (complement predicate) alist :key key))

(defun set-exclusive-or (list-1 list-2 &key key test test-not)
  (let ((test (sfi-impl::test-function test test-not)))
    (flet ((missing-from (list other from-first)
             (remove-if (lambda (item)
                          (member-if (lambda (x)
                                       (if from-first
                                           (funcall test (sfi-impl::key-of key item) x)
                                           (funcall test x (sfi-impl::key-of key item))))
                                     other :key key))
                        list)))
      (append (missing-from list-1 list-2 t) (missing-from list-2 list-1 nil)))))

(defun nset-exclusive-or (&rest arguments) (apply #'set-exclusive-or arguments))

;;; Strings

(defun nstring-upcase (string &key (start 0) end)
  (replace string (string-upcase string :start start :end end)))

(defun nstring-downcase (string &key (start 0) end)
  (replace string (string-downcase string :start start :end end)))

(defun nstring-capitalize (string &key (start 0) end)
  (replace string (string-capitalize string :start start :end end)))

;;; Property lists and symbols

(defun get-properties (plist indicator-list)
  (do ((tail plist (cddr tail)))
      ((endp tail) (values nil nil nil))
    (when (member (car tail) indicator-list :test #'eq)
      (return (values (car tail) (cadr tail) tail)))))

(defun remprop (symbol indicator)
  "The tail of the plist that started with the property (as in SBCL), or NIL."
  (let* ((plist (symbol-plist symbol))
         (tail (do ((tail plist (cddr tail)))
                   ((endp tail) nil)
                 (when (eq (car tail) indicator) (return tail)))))
    (when tail
      (remf plist indicator)
      (setf (symbol-plist symbol) plist))
    tail))

(defun copy-symbol (symbol &optional copy-properties)
  (let ((copy (make-symbol (symbol-name symbol))))
    (when copy-properties
      (when (boundp symbol) (setf (symbol-value copy) (symbol-value symbol)))
      (when (fboundp symbol) (setf (symbol-function copy) (symbol-function symbol)))
      (setf (symbol-plist copy) (copy-list (symbol-plist symbol))))
    copy))

(defvar sfi-impl::*gentemp-counter* 0)

(defun gentemp (&optional (prefix "T") (package *package*))
  (loop
    (setq sfi-impl::*gentemp-counter* (+ sfi-impl::*gentemp-counter* 1))
    (let ((name (format nil "~A~D" prefix sfi-impl::*gentemp-counter*)))
      (unless (find-symbol name package)
        (return (values (intern name package)))))))

;;; SETF functions of the standard accessors. A list or a simple array cannot be changed in
;;; place, so those of CAR, NTH, AREF of a simple vector, ... signal an error, as RPLACA does
;;; (SETF of the place itself works: it rebuilds the structure). While the sources load, a
;;; list is changed in place (the WITH- helpers return it), as in Common Lisp.

(defun sfi-impl::changed-in-place (name old new)
  (unless (eq old new)
    (error "(SETF ~A): a list or simple array cannot be changed in place (conses and simple ~
            vectors are immutable in cram-sfi); use SETF on the place instead" name)))

(defun sfi-impl::list-accessor-setter (name)
  "The SETF function of the list accessor NAME (CAR, CADR, ..., FIRST to TENTH, REST, NTH)."
  (let ((ordinal (position name '(first second third fourth fifth sixth seventh eighth ninth
                                  tenth))))
    (cond ((eq name 'nth)
           (lambda (new n list)
             (sfi-impl::changed-in-place name list (sfi-impl::with-nth list new n))
             new))
          (ordinal
           (lambda (new list)
             (sfi-impl::changed-in-place name list (sfi-impl::with-nth list new ordinal))
             new))
          (t
           ;; CxyzR changes the car (x = A) or the cdr (x = D) of (CyzR list)
           (let* ((letters (if (eq name 'rest) "D" (string-trim "CR" (symbol-name name))))
                  (inner (subseq letters 1))
                  (reader (if (string= inner "")
                              #'identity
                              (symbol-function
                               (find-symbol (concatenate 'string "C" inner "R") :cl)))))
             (lambda (new list)
               (let ((cons (funcall reader list)))
                 (sfi-impl::changed-in-place
                  name cons (if (char= (char letters 0) #\A)
                                (sfi-impl::with-car cons new)
                                (sfi-impl::with-cdr cons new))))
               new))))))

(dolist (name '(car cdr caar cadr cdar cddr caaar caadr cadar caddr cdaar cdadr cddar cdddr
                caaaar caaadr caadar caaddr cadaar cadadr caddar cadddr
                cdaaar cdaadr cdadar cdaddr cddaar cddadr cdddar cddddr
                first second third fourth fifth sixth seventh eighth ninth tenth rest nth))
  (setf (fdefinition (list 'setf name)) (sfi-impl::list-accessor-setter name)))

(defun (setf elt) (new sequence index)
  (sfi-impl::changed-in-place 'elt sequence (sfi-impl::with-elt sequence new index))
  new)

(defun (setf aref) (new array &rest subscripts)
  (sfi-impl::changed-in-place 'aref array (apply #'sfi-impl::with-aref array new subscripts))
  new)

(defun (setf row-major-aref) (new array index)
  (sfi-impl::changed-in-place 'row-major-aref array
                              (sfi-impl::with-row-major-aref array new index))
  new)

(defun (setf bit) (new array &rest subscripts)
  (apply #'bit array subscripts)
  (apply #'(setf aref) new array subscripts))

(defun (setf sbit) (new array &rest subscripts)
  (apply #'(setf bit) new array subscripts))

(defun (setf svref) (new vector index)
  (svref vector index)
  (funcall #'(setf aref) new vector index))

(defun (setf char) (new string index)
  (char string index)
  (funcall #'(setf aref) new string index))

(defun (setf schar) (new string index)
  (funcall #'(setf char) new string index))

(defun (setf fill-pointer) (new vector)
  (sfi-impl::set-fill-pointer vector new))

(defun (setf gethash) (new key table &optional default)
  (declare (ignore default))
  (sfi-impl::puthash key table new))

(defun (setf symbol-value) (new symbol)
  (set symbol new))

(defun (setf slot-value) (new object slot-name)
  (sfi-impl::set-slot-value object slot-name new))
