;;; case: with-output-to-string-collects-print-prin1-princ-terpri
(with-output-to-string (s) (print 'x s) (prin1 "a" s) (princ "b" s) (terpri s))

;;; case: with-output-to-string-rebinds-standard-output-for-format-t
(with-output-to-string (*standard-output*) (format t "x~a" 1) (princ 2))

;;; case: with-output-to-string-allows-declarations-in-its-body
(with-output-to-string (s) (declare (ignorable s)) (write-string "ok" s))

;;; case: format-to-a-string-stream-returns-nil
(let ((s (make-string-output-stream)))
  (list (format s "~a-~a" 1 2) (get-output-stream-string s)))

;;; case: get-output-stream-string-empties-the-stream
(let ((s (make-string-output-stream)))
  (write-string "ab" s)
  (list (get-output-stream-string s) (get-output-stream-string s)))

;;; case: fresh-line-writes-a-newline-only-after-text
(let ((s (make-string-output-stream)))
  (write-string "abc" s)
  (list (fresh-line s) (fresh-line s) (get-output-stream-string s) (fresh-line s)))

;;; case: format-tilde-ampersand-knows-the-stream-column
(let ((s (make-string-output-stream)))
  (write-string "a" s)
  (format s "~&b~&")
  (get-output-stream-string s))

;;; case: write-char-returns-the-character
(let ((s (make-string-output-stream)))
  (list (write-char #\a s) (write-char #\b s) (get-output-stream-string s)))

;;; case: write-string-and-write-line-take-bounds
(with-output-to-string (s) (write-string "abcdef" s :start 1 :end 3) (write-line "xyz" s :end 1))

;;; case: write-sequence-writes-characters-of-a-list-or-string
(with-output-to-string (s)
  (write-sequence '(#\a #\b #\c) s :start 1)
  (write-sequence "xyz" s :end 2))

;;; case: write-keywords-set-the-printer-variables
(let ((s (make-string-output-stream)))
  (list (write 'abc :stream s :case :downcase) (write 12 :stream s :base 2 :radix t)
        (write "q" :stream s :escape nil) (get-output-stream-string s)))

;;; case: write-to-string-takes-the-write-keywords
(list (write-to-string 'abc :case :downcase) (write-to-string "a" :escape nil)
      (write-to-string 10 :base 2 :radix t) (write-to-string '(1 2 3) :length 1))

;;; case: finish-force-and-clear-output-return-nil
(let ((s (make-string-output-stream)))
  (list (finish-output s) (force-output s) (clear-output s) (finish-output)))

;;; case: broadcast-stream-writes-to-every-stream
(let* ((a (make-string-output-stream)) (b (make-string-output-stream))
       (both (make-broadcast-stream a b)))
  (format both "hi ~a" 1)
  (list (get-output-stream-string a) (get-output-stream-string b)
        (length (broadcast-stream-streams both))))

;;; case: empty-broadcast-stream-discards-output
(let ((s (make-broadcast-stream)))
  (list (format s "abc") (write-char #\a s) (fresh-line s) (file-position s) (file-length s)
        (stream-element-type s) (stream-external-format s)))

;;; case: broadcast-stream-of-a-non-stream-is-a-type-error
(make-broadcast-stream 1)

;;; case: synonym-stream-writes-to-the-variable-s-current-stream
(defvar *sink* (make-string-output-stream))
(let ((syn (make-synonym-stream '*sink*)))
  (write-string "one" syn)
  (let ((*sink* (make-string-output-stream)))
    (write-string "two" syn)
    (list (synonym-stream-symbol syn) (get-output-stream-string *sink*))))

;;; case: synonym-stream-of-a-non-symbol-is-a-type-error
(make-synonym-stream "x")

;;; case: two-way-stream-needs-an-input-stream
(make-two-way-stream (make-string-output-stream) (make-string-output-stream))

;;; case: two-way-stream-writes-to-its-output-stream
(let* ((out (make-string-output-stream))
       (both (make-two-way-stream (make-concatenated-stream) out)))
  (write-string "x" both)
  (list (eq (two-way-stream-output-stream both) out) (input-stream-p both)
        (output-stream-p both) (get-output-stream-string out)))

;;; case: echo-stream-writes-to-its-output-stream
(let* ((out (make-string-output-stream))
       (echo (make-echo-stream (make-concatenated-stream) out)))
  (write-string "x" echo)
  (list (eq (echo-stream-output-stream echo) out) (typep echo 'echo-stream)
        (typep echo 'two-way-stream) (get-output-stream-string out)))

;;; case: concatenated-stream-is-an-input-stream-only
(let ((s (make-concatenated-stream)))
  (list (input-stream-p s) (output-stream-p s) (concatenated-stream-streams s)))

;;; case: writing-to-an-input-stream-is-a-type-error
(write-char #\a (make-concatenated-stream))

;;; case: closed-stream-cannot-be-written
(let ((s (make-string-output-stream)))
  (close s)
  (handler-case (write-char #\a s) (stream-error () :stream-error)))

;;; case: close-returns-t-and-the-stream-is-no-longer-open
(let ((s (make-string-output-stream)))
  (list (open-stream-p s) (close s) (close s) (open-stream-p s)
        (get-output-stream-string s)))

;;; case: stream-predicates-on-the-standard-streams
(list (streamp *standard-output*) (output-stream-p *standard-output*)
      (input-stream-p *standard-output*) (input-stream-p *terminal-io*)
      (output-stream-p *error-output*) (interactive-stream-p *standard-output*)
      (streamp 1) (open-stream-p *standard-output*))

;;; case: stream-types-of-made-streams
(let ((s (make-string-output-stream)))
  (list (typep s 'stream) (typep s 'string-stream) (typep s 'file-stream)
        (typep (make-broadcast-stream) 'broadcast-stream)
        (typep (make-synonym-stream 'x) 'synonym-stream)
        (typep (make-concatenated-stream) 'concatenated-stream)
        (typep *terminal-io* 'two-way-stream) (typep 1 'stream)))

;;; case: string-output-stream-element-type-and-external-format
(let ((s (make-string-output-stream)))
  (list (stream-element-type s) (stream-external-format s)))

;;; case: file-position-of-a-string-stream-counts-characters
(let ((s (make-string-output-stream)))
  (write-string "abc" s)
  (file-position s))

;;; case: open-stream-p-of-a-non-stream-is-a-type-error
(open-stream-p 1)

;;; case: write-byte-to-a-character-stream-is-a-type-error
(write-byte 1 (make-string-output-stream))

;;; case: with-open-stream-closes-the-stream
(let ((kept nil))
  (list (with-open-stream (s (make-string-output-stream)) (setq kept s) (write-string "a" s) 7)
        (open-stream-p kept)))

;;; case: print-writes-newline-object-space
(with-output-to-string (s) (print '(1 "a") s) (print 2 s))

;;; case: pprint-returns-no-values
(let ((s (make-string-output-stream)))
  (list (multiple-value-list (pprint '(a b) s)) (get-output-stream-string s)))

;;; case: setf-concatenated-stream-streams-replaces-the-streams
(let ((s (make-concatenated-stream (make-concatenated-stream))))
  (setf (concatenated-stream-streams s) '())
  (concatenated-stream-streams s))

;;; case: methods-dispatch-on-stream-classes
(defgeneric stream-kind (x))
(defmethod stream-kind ((x string-stream)) :string)
(defmethod stream-kind ((x stream)) :stream)
(defmethod stream-kind ((x t)) :other)
(list (stream-kind (make-string-output-stream)) (stream-kind (make-broadcast-stream))
      (stream-kind 1))

;;; case: methods-dispatch-on-pathnames-and-packages
(defgeneric thing-kind (x))
(defmethod thing-kind ((x pathname)) :pathname)
(defmethod thing-kind ((x package)) :package)
(defmethod thing-kind ((x t)) :other)
(list (thing-kind (pathname "/a")) (thing-kind (find-package "CL")) (thing-kind "x"))

;;; case: print-unreadable-object-writes-type-and-body
;; (the texts without their #<, which the recording refuses)
(mapcar (lambda (text) (if (stringp text) (subseq text 2) text))
 (list (with-output-to-string (s) (print-unreadable-object ('(1) s :type t) (princ "hi" s)))
      (with-output-to-string (s) (print-unreadable-object ('(1) s :type t)))
      (with-output-to-string (s) (print-unreadable-object ('(1) s) (princ "hi" s)))
      (with-output-to-string (s)
        (print-unreadable-object ('(1) s :type nil :identity nil) (princ "hi" s)))
      (print-unreadable-object ('(1) (make-broadcast-stream)) 5)))

;;; case: print-unreadable-object-with-print-readably-is-an-error
(let ((*print-readably* t))
  (with-output-to-string (s) (print-unreadable-object ('(1) s) (princ "hi" s))))

;;; case: write-sequence-with-bad-bounds-is-an-error
(handler-case (write-sequence "abc" (make-string-output-stream) :start 5) (error () :error))

;;; case: synonym-stream-element-type-is-its-target-s
(defvar *string-sink* (make-string-output-stream))
(list (stream-element-type (make-synonym-stream '*string-sink*))
      (stream-external-format (make-synonym-stream '*string-sink*)))

;;; case: standard-output-bound-to-a-non-stream-is-a-type-error
(let ((*standard-output* 5)) (princ 1))

;;; case: synonym-stream-to-a-non-stream-is-a-type-error
(defvar *not-a-stream* 5)
(write-char #\a (make-synonym-stream '*not-a-stream*))
