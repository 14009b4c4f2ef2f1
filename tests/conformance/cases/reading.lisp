;;;; Reading: read-from-string, string input streams, read-char and friends, readtables.

;;; case: read-from-string-object-and-position
(multiple-value-list (read-from-string "(a b) c"))

;;; case: read-from-string-consumes-one-whitespace-after-a-token
(multiple-value-list (read-from-string "abc  def"))

;;; case: read-from-string-preserve-whitespace
(multiple-value-list (read-from-string "abc  def" t nil :preserve-whitespace t))

;;; case: read-from-string-start-and-end
(multiple-value-list (read-from-string "(1 2) (3 4) (5)" t nil :start 6 :end 11))

;;; case: read-from-string-eof-value
(multiple-value-list (read-from-string "   " nil :done))

;;; case: read-from-string-eof-error
(read-from-string "  ; only a comment")

;;; case: read-from-string-incomplete-list-is-end-of-file
(read-from-string "(a b")

;;; case: read-from-string-unmatched-paren-is-reader-error
(handler-case (read-from-string ")") (reader-error () :reader-error))

;;; case: read-from-string-every-standard-syntax
(read-from-string "(#x1F #b101 #o17 #3r12 #\\Space #(1 2) 'q #'car #:g #+sbcl yes #-sbcl no 1/2 -0.5 1d0)")

;;; case: read-from-string-read-base-16
(let ((*read-base* 16)) (read-from-string "(ff 10 1.5 10.)"))

;;; case: read-from-string-double-float-format
(let ((*read-default-float-format* 'double-float))
  (list (read-from-string "1.5") (read-from-string "1.5e0") (read-from-string "1.5f0")))

;;; case: read-from-string-read-eval
(read-from-string "#.(+ 1 2)")

;;; case: read-from-string-read-eval-refused
(handler-case (let ((*read-eval* nil)) (read-from-string "#.(+ 1 2)"))
  (reader-error () :refused))

;;; case: read-from-string-read-suppress
(let ((*read-suppress* t)) (read-from-string "(a #.(error \"no\") #\\NoSuchName)"))

;;; case: read-from-string-labels
(let ((x (read-from-string "(#1=(a) #1# #1#)")))
  (list (eq (first x) (second x)) (eq (second x) (third x)) x))

;;; case: read-from-string-circular-list
(let ((x (read-from-string "#1=(a b . #1#)")))
  (list (first x) (second x) (third x) (eq x (cddr x))))

;;; case: read-from-string-new-data-syntaxes
(list (read-from-string "#*1011") (read-from-string "#C(1 2)") (read-from-string "#C(1/2 0)")
      (read-from-string "#2A((1 2) (3 4))") (read-from-string "#P\"/tmp/a.lisp\""))

;;; case: read-from-string-character-names
(mapcar #'char-code (read-from-string "(#\\Esc #\\Null #\\Del #\\U+41 #\\LATIN_SMALL_LETTER_A #\\Nul #\\Rubout)"))

;;; case: read-char-and-peek-char
(with-input-from-string (s "ab c")
  (list (read-char s) (peek-char nil s) (read-char s) (peek-char t s) (read-char s)))

;;; case: read-char-eof-value
(with-input-from-string (s "x")
  (list (read-char s) (read-char s nil :eof)))

;;; case: read-char-eof-error
(with-input-from-string (s "") (read-char s))

;;; case: peek-char-to-a-character
(with-input-from-string (s "abc;def")
  (list (peek-char #\; s) (read-char s) (read-char s)))

;;; case: unread-char-reads-the-character-again
(with-input-from-string (s "xy")
  (let ((c (read-char s)))
    (unread-char c s)
    (list (read-char s) (read-char s))))

;;; case: read-line-lines-and-missing-newline
(with-input-from-string (s (format nil "one~%two"))
  (list (multiple-value-list (read-line s)) (multiple-value-list (read-line s))
        (read-line s nil :eof)))

;;; case: read-then-read-line-on-one-stream
(with-input-from-string (s (format nil "(1 2) rest of line~%next"))
  (list (read s) (read-line s) (read-line s)))

;;; case: read-eof-value-on-stream
(with-input-from-string (s "1 2")
  (list (read s) (read s) (read s nil :end)))

;;; case: listen-until-the-end
(with-input-from-string (s "a")
  (list (listen s) (read-char s) (listen s)))

;;; case: read-delimited-list-up-to-a-bracket
(with-input-from-string (s "1 2 (3) ] 4")
  (list (read-delimited-list #\] s) (read s)))

;;; case: with-input-from-string-index
(let ((i nil))
  (with-input-from-string (s "12 34" :index i)
    (read s))
  i)

;;; case: with-input-from-string-start-end
(with-input-from-string (s "abcdef" :start 2 :end 4)
  (list (read-char s) (read-char s) (read-char s nil :eof)))

;;; case: make-string-input-stream-reads
(let ((s (make-string-input-stream "hello world" 6)))
  (read s))

;;; case: standard-input-is-at-end-of-file
(read-line *standard-input* nil :no-input)

;;; case: readtablep-of-readtable
(list (readtablep *readtable*) (readtablep (copy-readtable nil)) (readtablep 'x))

;;; case: readtable-case-default-and-setf
(let ((rt (copy-readtable nil)))
  (list (readtable-case rt)
        (progn (setf (readtable-case rt) :invert) (readtable-case rt))))

;;; case: readtable-case-preserve-reads-mixed-case
(let ((*readtable* (copy-readtable nil)))
  (setf (readtable-case *readtable*) :preserve)
  (symbol-name (read-from-string "Foo")))

;;; case: readtable-case-downcase
(let ((*readtable* (copy-readtable nil)))
  (setf (readtable-case *readtable*) :downcase)
  (symbol-name (read-from-string "FooBar")))

;;; case: readtable-case-invert
(let ((*readtable* (copy-readtable nil)))
  (setf (readtable-case *readtable*) :invert)
  (mapcar #'symbol-name (read-from-string "(foo FOO Foo |foo|)")))

;;; case: set-macro-character-user-function
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\! (lambda (stream char)
                             (declare (ignore char))
                             (list 'bang (read stream t nil t))))
  (read-from-string "(a !b !(c d))"))

;;; case: set-macro-character-no-values-is-a-comment
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\% (lambda (stream char)
                             (declare (ignore char))
                             (read-line stream nil)
                             (values)))
  (read-from-string (format nil "(1 % ignored~% 2)")))

;;; case: set-macro-character-terminating-ends-a-token
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\! (lambda (stream char) (declare (ignore stream char)) :bang))
  (read-from-string "(ab!cd)"))

;;; case: set-macro-character-non-terminating-stays-in-a-token
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\! (lambda (stream char) (declare (ignore stream char)) :bang) t)
  (read-from-string "(ab!cd !)"))

;;; case: get-macro-character-of-standard-and-constituent
(list (not (null (get-macro-character #\()))
      (multiple-value-list (get-macro-character #\a))
      (second (multiple-value-list (get-macro-character #\#))))

;;; case: set-dispatch-macro-character-with-argument
(let ((*readtable* (copy-readtable nil)))
  (set-dispatch-macro-character #\# #\L (lambda (stream char n)
                                          (declare (ignore char))
                                          (list 'l n (read stream t nil t))))
  (read-from-string "(#L x #3l(y))"))

;;; case: make-dispatch-macro-character-new-table
(let ((*readtable* (copy-readtable nil)))
  (make-dispatch-macro-character #\!)
  (set-dispatch-macro-character #\! #\v (lambda (stream char n)
                                          (declare (ignore char n))
                                          (vector (read stream t nil t))))
  (read-from-string "!v(1 2)"))

;;; case: get-dispatch-macro-character-unset-is-nil
(list (get-dispatch-macro-character #\# #\Z) (not (null (get-dispatch-macro-character #\# #\())))

;;; case: reader-macro-reads-chars-from-the-stream
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\[ (lambda (stream char)
                             (declare (ignore char))
                             (coerce (loop for c = (read-char stream)
                                           until (char= c #\])
                                           collect c)
                                     'string)))
  (read-from-string "([abc] [d e])"))

;;; case: reader-macro-read-delimited-list
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\{ (lambda (stream char)
                             (declare (ignore char))
                             (cons 'set (read-delimited-list #\} stream t))))
  (set-macro-character #\} (get-macro-character #\)))
  (read-from-string "{1 2 {3}}"))

;;; case: set-syntax-from-char-makes-a-comment-character
(let ((*readtable* (copy-readtable nil)))
  (set-syntax-from-char #\% #\;)
  (read-from-string (format nil "(1 %two~% 3)")))

;;; case: set-syntax-from-char-makes-whitespace
(let ((*readtable* (copy-readtable nil)))
  (set-syntax-from-char #\! #\Space)
  (read-from-string "(a!b)"))

;;; case: copy-readtable-is-independent
(let ((copy (copy-readtable nil)))
  (set-macro-character #\! (lambda (s c) (declare (ignore s c)) :bang) nil copy)
  (list (let ((*readtable* copy)) (read-from-string "!"))
        (read-from-string "!")))

;;; case: peek-char-t-skips-the-readtables-whitespace
(let ((*readtable* (copy-readtable nil)))
  (set-syntax-from-char #\_ #\Space)
  (with-input-from-string (s "__ x") (peek-char t s)))

;;; case: readtable-type
(list (typep *readtable* 'readtable) (type-of (copy-readtable nil)) (typep 1 'readtable))

;;; case: read-char-from-a-reader-macro-stream-then-unread
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\$ (lambda (stream char)
                             (declare (ignore char))
                             (let ((c (read-char stream)))
                               (unread-char c stream)
                               (list 'dollar c (read stream t nil t)))))
  (read-from-string "$abc"))

;;; case: reader-macro-error-reaches-the-handler
(let ((*readtable* (copy-readtable nil)))
  (set-macro-character #\$ (lambda (stream char)
                             (declare (ignore stream char))
                             (error "no dollars")))
  (handler-case (read-from-string "$x")
    (simple-error (e) (format nil "caught: ~a" e))))

;;; case: read-eval-error-reaches-the-handler
(handler-case (read-from-string "#.(error \"at read time\")")
  (simple-error (e) (format nil "caught: ~a" e)))

;;; case: reader-macro-in-a-skipped-form-sees-read-suppress
(let ((*readtable* (copy-readtable nil))
      (seen '()))
  (set-macro-character #\$ (lambda (stream char)
                             (declare (ignore char))
                             (push *read-suppress* seen)
                             (read stream t nil t)))
  (list (read-from-string "(#+nil $a $b)") seen))

;;; case: read-char-no-hang-and-clear-input
(with-input-from-string (s "ab")
  (list (read-char-no-hang s) (clear-input s) (read-char-no-hang s) (read-char-no-hang s nil :eof)))

;;; case: read-preserving-whitespace-on-a-stream
(with-input-from-string (s "abc def")
  (list (read-preserving-whitespace s) (read-char s) (read s)))

;;; case: with-input-from-string-body-declarations
(with-input-from-string (s "42")
  (declare (ignorable s))
  (+ 1 (read s)))

;;; case: read-on-standard-input-eof-value
(list (read *standard-input* nil :eof) (read-char nil nil :none) (listen))

;;; case: read-from-string-uses-the-current-package
(defpackage "READ-HERE" (:use "COMMON-LISP"))
(let ((*package* (find-package "READ-HERE")))
  (package-name (symbol-package (read-from-string "fresh-symbol"))))

;;; case: read-byte-on-a-character-stream-is-a-type-error
(handler-case (read-byte (make-string-input-stream "a") nil :eof)
  (type-error () :not-binary))

;;; case: set-syntax-from-char-makes-a-string-delimiter
(let ((*readtable* (copy-readtable nil)))
  (set-syntax-from-char #\' #\")
  (read-from-string "('ab' 'c\\'d')"))
