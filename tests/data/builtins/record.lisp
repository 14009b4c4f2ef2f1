;;;; Evaluate builtin test cases in SBCL and print each outcome as one JSON line.
;;;;
;;;; Usage: sbcl --script record.lisp CASES-FILE
;;;; CASES-FILE holds one form per line (blank lines and lines starting with ; are skipped).
;;;; Each output line is {"form": "<the line>", "outcome": OUTCOME} where OUTCOME is
;;;;   ["values", [VALUE ...]]  or  ["error", "CLASS-NAME", ["STANDARD-CONDITION-TYPE" ...]]
;;;; and VALUE is one of
;;;;   ["integer", N]  ["ratio", N, D]  ["single-float", BITS]  ["double-float", BITS]
;;;;   ["complex", REAL-PART, IMAGINARY-PART]
;;;;   ["string", S]  ["character", CODE]  ["symbol", PACKAGE-OR-NULL, NAME]
;;;;   ["list", [VALUE ...]]  ["dotted-list", [VALUE ...], TAIL]  ["vector", [VALUE ...]]
;;;;   ["package", NAME]  ["hash-table", TEST-NAME]  ["unknown", PRINTED]
;;;; The SFI-IMPL functions that cram-sfi defines natively are defined here from CL's own.

(defpackage "SFI-IMPL"
  (:use "COMMON-LISP")
  (:export "%FIND" "%POSITION" "%COUNT" "%REMOVE" "%DELETE" "%SUBSTITUTE" "%SEARCH"
           "%REMOVE-DUPLICATES" "%MISMATCH" "%MEMBER" "%ASSOC" "%RASSOC" "%ADJOIN" "%UNION"
           "%INTERSECTION" "%SET-DIFFERENCE" "PUTHASH" "HASH-TABLE-PAIRS"))

(in-package "SFI-IMPL")

(defun test-of (test) (or test 'eql))

(defun %find (item sequence &optional test from-end)
  (find item sequence :test (test-of test) :from-end from-end))
(defun %position (item sequence &optional test from-end)
  (position item sequence :test (test-of test) :from-end from-end))
(defun %count (item sequence &optional test from-end)
  (count item sequence :test (test-of test) :from-end from-end))
(defun %remove (item sequence &optional test from-end)
  (remove item sequence :test (test-of test) :from-end from-end))
(defun %delete (item sequence &optional test from-end)
  (remove item sequence :test (test-of test) :from-end from-end))
(defun %substitute (new old sequence &optional test)
  (substitute new old sequence :test (test-of test)))
(defun %search (pattern sequence &optional test from-end)
  (search pattern sequence :test (test-of test) :from-end from-end))
(defun %remove-duplicates (sequence &optional test from-end)
  (remove-duplicates sequence :test (test-of test) :from-end from-end))
(defun %mismatch (sequence1 sequence2 &optional test from-end)
  (mismatch sequence1 sequence2 :test (test-of test) :from-end from-end))
(defun %member (item list &optional test) (member item list :test (test-of test)))
(defun %assoc (item alist &optional test) (assoc item alist :test (test-of test)))
(defun %rassoc (item alist &optional test) (rassoc item alist :test (test-of test)))
(defun %adjoin (item list &optional test) (adjoin item list :test (test-of test)))
(defun %union (list1 list2 &optional test) (union list1 list2 :test (test-of test)))
(defun %intersection (list1 list2 &optional test)
  (intersection list1 list2 :test (test-of test)))
(defun %set-difference (list1 list2 &optional test)
  (set-difference list1 list2 :test (test-of test)))
(defun puthash (key table value) (setf (gethash key table) value))
(defun hash-table-pairs (table)
  (let ((pairs '()))
    (maphash (lambda (key value) (push (cons key value) pairs)) table)
    (nreverse pairs)))

;;; JSON output

(defun write-json-string (string stream)
  (write-char #\" stream)
  (loop for char across string
        for code = (char-code char)
        do (cond ((member char '(#\" #\\)) (write-char #\\ stream) (write-char char stream))
                 ((<= 32 code 126) (write-char char stream))
                 ((< code #x10000) (format stream "\\u~4,'0x" code))
                 (t (let ((offset (- code #x10000)))
                      (format stream "\\u~4,'0x\\u~4,'0x" (+ #xD800 (ash offset -10))
                              (+ #xDC00 (ldb (byte 10 0) offset)))))))
  (write-char #\" stream))

(defun write-json-list (items stream)
  (write-char #\[ stream)
  (loop for (item . more) on items
        do (write-value item stream)
           (when more (write-string ", " stream)))
  (write-char #\] stream))

(defun write-tagged (tag stream &rest parts)
  (format stream "[\"~a\"" tag)
  (dolist (part parts)
    (write-string ", " stream)
    (etypecase part
      (integer (format stream "~d" part))
      (string (write-json-string part stream))
      (null (write-string "null" stream))
      (cons (if (eq (car part) :values)
                (write-json-list (cdr part) stream)
                (write-value (cdr part) stream)))))
  (write-char #\] stream))

(defun float-bits (float)
  (etypecase float
    (single-float (ldb (byte 32 0) (sb-kernel:single-float-bits float)))
    (double-float (logior (ash (ldb (byte 32 0) (sb-kernel:double-float-high-bits float)) 32)
                          (sb-kernel:double-float-low-bits float)))))

(defun list-parts (list)
  "The elements of LIST and the atom that ends it."
  (loop for tail = list then (cdr tail)
        while (consp tail)
        collect (car tail) into items
        finally (return (values items tail))))

(defun write-value (value stream)
  (typecase value
    (integer (write-tagged "integer" stream value))
    (ratio (write-tagged "ratio" stream (numerator value) (denominator value)))
    (single-float (write-tagged "single-float" stream (float-bits value)))
    (double-float (write-tagged "double-float" stream (float-bits value)))
    (complex (write-tagged "complex" stream (cons :value (realpart value))
                           (cons :value (imagpart value))))
    (string (write-tagged "string" stream (coerce value 'simple-string)))
    (character (write-tagged "character" stream (char-code value)))
    (symbol (write-tagged "symbol" stream
                          (and (symbol-package value) (package-name (symbol-package value)))
                          (symbol-name value)))
    (cons (multiple-value-bind (items tail) (list-parts value)
            (if (null tail)
                (write-tagged "list" stream (cons :values items))
                (write-tagged "dotted-list" stream (cons :values items) (cons :value tail)))))
    (simple-vector (write-tagged "vector" stream (cons :values (coerce value 'list))))
    (package (write-tagged "package" stream (package-name value)))
    (hash-table (write-tagged "hash-table" stream (symbol-name (hash-table-test value))))
    (t (write-tagged "unknown" stream (princ-to-string value)))))

(defparameter *condition-types*
  '(type-error division-by-zero floating-point-overflow floating-point-invalid-operation
    arithmetic-error parse-error program-error package-error simple-error control-error
    cell-error error))

(defun write-outcome (thunk stream)
  (handler-case
      (let ((values (multiple-value-list (funcall thunk))))
        (write-string "[\"values\", " stream)
        (write-json-list values stream)
        (write-char #\] stream))
    (error (condition)
      (format stream "[\"error\", ")
      (write-json-string (prin1-to-string (type-of condition)) stream)
      (write-string ", " stream)
      (write-char #\[ stream)
      (format stream "~{\"~a\"~^, ~}"
              (remove-if-not (lambda (type) (typep condition type)) *condition-types*))
      (write-string "]]" stream))))

(defun case-line-p (line)
  (let ((text (string-trim " " line)))
    (and (plusp (length text)) (char/= (char text 0) #\;))))

(defun record (path)
  (let ((*package* (find-package "COMMON-LISP-USER"))
        (*error-output* (make-broadcast-stream)))
    (with-open-file (in path :external-format :utf-8)
      (loop for line = (read-line in nil)
            while line
            when (case-line-p line)
              do (let ((form (read-from-string line)))
                   (write-string "{\"form\": " *standard-output*)
                   (write-json-string line *standard-output*)
                   (write-string ", \"outcome\": " *standard-output*)
                   (write-outcome (lambda () (eval form)) *standard-output*)
                   (write-line "}" *standard-output*))))))

(setf sb-impl::*default-external-format* :utf-8)
(record (second sb-ext:*posix-argv*))
