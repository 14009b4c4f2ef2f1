;;; case: printer-variables-have-sbcl-defaults
(list *print-array* *print-base* *print-case* *print-circle* *print-escape* *print-gensym*
      *print-length* *print-level* *print-lines* *print-miser-width* *print-radix*
      *print-readably* *print-right-margin*)

;;; case: print-case-downcase-lowers-symbol-names
(let ((*print-case* :downcase))
  (list (prin1-to-string '(foo-bar |Foo| :key car)) (princ-to-string '(foo-bar |Foo|))))

;;; case: print-case-capitalize-capitalizes-words
(let ((*print-case* :capitalize))
  (list (prin1-to-string '(foo-bar foo1bar |fooBAR| foo.bar :key))
        (princ-to-string '(foo-bar |fooBAR|))))

;;; case: print-gensym-nil-drops-the-uninterned-marker
(let ((*print-gensym* nil))
  (list (prin1-to-string '#:foo) (princ-to-string '#:foo)))

;;; case: print-radix-marks-the-base
(let ((*print-radix* t))
  (list (prin1-to-string '(12 -5 1/2)) (princ-to-string 12)
        (let ((*print-base* 16)) (prin1-to-string '(255 -1/2)))
        (let ((*print-base* 3)) (prin1-to-string 5))
        (format nil "~a ~s ~d ~x" 10 10 10 10)))

;;; case: print-base-changes-integers-and-ratios
(let ((*print-base* 16))
  (list (prin1-to-string 255) (prin1-to-string 1/31) (format nil "~a ~d" 255 255)
        (prin1-to-string 1.5)))

;;; case: print-length-cuts-lists-and-vectors
(let ((*print-length* 2))
  (list (prin1-to-string '(1 2 3)) (prin1-to-string '(1 2)) (prin1-to-string '(1 2 . 3))
        (prin1-to-string '(1 2 3 . 4)) (prin1-to-string #(1 2 3))
        (let ((*print-length* 0)) (prin1-to-string '(1 2)))))

;;; case: print-level-hides-deep-structure
(let ((*print-level* 1))
  (list (prin1-to-string '(1 (2 (3)))) (prin1-to-string '((1))) (prin1-to-string #(1 #(2)))
        (let ((*print-level* 0)) (prin1-to-string '(1)))))

;;; case: print-level-and-length-together
(let ((*print-level* 2) (*print-length* 3))
  (prin1-to-string '(1 (2 (3 4 5 6)) 7 8)))

;;; case: print-escape-nil-makes-write-print-like-princ
(let ((*print-escape* nil))
  (list (write-to-string "a") (write-to-string #\b) (prin1-to-string "a")))

;;; case: princ-ignores-print-readably
(let ((*print-readably* t))
  (list (princ-to-string "a") (princ-to-string 'a) (prin1-to-string 'a)))

;;; case: print-readably-refuses-a-function
(let ((*print-readably* t))
  (handler-case (prin1-to-string #'car) (print-not-readable () :not-readable)))

;;; case: format-aesthetic-uses-print-case
(let ((*print-case* :downcase))
  (format nil "~a ~s" 'foo :bar))

;;; case: with-standard-io-syntax-binds-the-standard-values
(let ((*print-base* 16) (*print-case* :downcase) (*print-length* 1)
      (*package* (find-package "KEYWORD")))
  (with-standard-io-syntax
    (list *print-base* *print-case* *print-length* *print-readably* *print-pretty*
          (prin1-to-string '(cl-user::a 17)))))

;;; case: pprint-fill-and-linear-print-on-one-line
(list (with-output-to-string (s) (pprint-fill s '(1 2 3)))
      (with-output-to-string (s) (pprint-fill s '(1 2 3) nil))
      (with-output-to-string (s) (pprint-fill s 5))
      (with-output-to-string (s) (pprint-linear s '("a" b)))
      (with-output-to-string (s) (pprint-fill s '(1 2 . 3))))

;;; case: pprint-tabular-aligns-elements-at-tab-stops
(list (with-output-to-string (s) (pprint-tabular s '(1 22 333) t nil 4))
      (with-output-to-string (s) (pprint-tabular s '(1 22 333)))
      (with-output-to-string (s) (write-string "ab" s) (pprint-tabular s '(1 22 333) t nil 4)))

;;; case: pprint-logical-block-writes-prefix-body-suffix
(with-output-to-string (s)
  (pprint-logical-block (s '(1 2 3) :prefix "[" :suffix "]")
    (loop (pprint-exit-if-list-exhausted)
          (write (pprint-pop) :stream s)
          (pprint-exit-if-list-exhausted)
          (write-char #\space s)
          (pprint-newline :fill s))))

;;; case: pprint-logical-block-of-a-non-list-writes-the-object
(with-output-to-string (s)
  (pprint-logical-block (s 7 :prefix "[" :suffix "]") (write 1 :stream s)))

;;; case: pprint-pop-of-a-dotted-tail-writes-it-and-ends-the-block
(with-output-to-string (s)
  (pprint-logical-block (s '(1 . 2) :prefix "[" :suffix "]")
    (write (pprint-pop) :stream s) (write (pprint-pop) :stream s)
    (write (pprint-pop) :stream s)))

;;; case: pprint-pop-stops-at-print-length
(let ((*print-length* 2))
  (with-output-to-string (s)
    (pprint-logical-block (s '(1 2 3 4))
      (loop (pprint-exit-if-list-exhausted)
            (write (pprint-pop) :stream s)
            (write-char #\space s)))))

;;; case: pprint-newline-indent-and-tab-do-nothing-outside-a-block
(let ((s (make-string-output-stream)))
  (list (pprint-newline :fill s) (pprint-indent :block 2 s) (pprint-tab :line 1 1 s)
        (get-output-stream-string s)))

;;; case: pprint-newline-of-an-unknown-kind-is-a-type-error
(pprint-newline :foo)

;;; case: formatter-function-returns-the-unused-arguments
(let ((s (make-string-output-stream)))
  (list (funcall (formatter "~a-~a") s 1 2 3) (get-output-stream-string s)))

;;; case: pprint-dispatch-finds-a-set-entry
(let ((table (copy-pprint-dispatch nil)))
  (set-pprint-dispatch 'integer 'my-printer 0 table)
  (list (multiple-value-list (pprint-dispatch 1 table))
        (nth-value 1 (pprint-dispatch "a" table))
        (nth-value 1 (pprint-dispatch '(1)))))

;;; case: print-base-escapes-symbols-that-read-as-numbers
(let ((*print-base* 16))
  (list (prin1-to-string 'f00) (prin1-to-string '|10|) (prin1-to-string 'a)
        (prin1-to-string 'fg) (prin1-to-string :beef) (prin1-to-string 'ab/cd)))

;;; case: format-with-print-readably-refuses-a-function
(let ((*print-readably* t))
  (handler-case (format nil "~s" #'car) (print-not-readable () :not-readable)))

;;; case: format-takes-a-formatter-function-as-its-control
(list (format nil (formatter "x~ay") 5)
      (with-output-to-string (s) (format s (formatter "~a-~a") 1 2))
      (functionp (formatter "~a")))

;;; case: format-of-a-non-string-control-is-a-type-error
(format nil 5)

;;; case: print-right-margin-decides-where-pretty-lines-break
(let ((*print-pretty* t) (*print-right-margin* 20))
  (list (prin1-to-string '(aaaa bbbb cccc dddd eeee ffff))
        (prin1-to-string '(defun f (x) (let ((y x)) (list x y))))
        (write-to-string '(aaaa bbbb cccc dddd eeee ffff) :right-margin 200)))

;;; case: pretty-printing-honours-print-length-and-print-level
(let ((*print-pretty* t))
  (list (let ((*print-length* 2)) (prin1-to-string '(1 2 3)))
        (let ((*print-length* 2)) (prin1-to-string '(1 2)))
        (let ((*print-length* 2)) (prin1-to-string '(1 2 . 3)))
        (let ((*print-length* 2)) (prin1-to-string #(1 2 3)))
        (let ((*print-length* 0)) (prin1-to-string '(1 2)))
        (let ((*print-length* 1)) (prin1-to-string '(defun f (x) y)))
        (let ((*print-length* 2)) (prin1-to-string ''(a b c)))
        (let ((*print-level* 1)) (prin1-to-string '(1 (2 (3)))))
        (let ((*print-level* 1)) (prin1-to-string '((1))))
        (let ((*print-level* 1)) (prin1-to-string #(1 #(2))))
        (let ((*print-level* 0)) (prin1-to-string '(1)))
        (let ((*print-level* 1)) (prin1-to-string ''(a (b))))
        (let ((*print-level* 2) (*print-length* 3))
          (prin1-to-string '(1 (2 (3 4 5 6)) 7 8)))))

;;; case: format-logical-block-takes-a-list-argument
(list (format nil "~<~A-~A~:>" '(1 2)) (format nil "~:<~A ~A~:>" '(1 2))
      (format nil "~<[~;~A ~A~;]~:>" '(1 2)) (format nil "~<~A~:>x" 5)
      (format nil "~<~@{~A~^, ~}~:>" '(1 2 3)))

;;; case: format-logical-block-with-at-sign-takes-the-remaining-arguments
(list (format nil "~@<~A ~:_~A~:>" 1 2) (format nil "Asserted~%  ~@<~A~:>~%not to return." 'x)
      (format nil "~@<FLUENT ~A ~:_[~S]~:>" 'f 3) (format nil "~A~@<~A~:>~A" 1 2 3))

;;; case: format-logical-block-ends-at-tilde-caret
(format nil "~<~A~^ ~A~^ ~A~:>" '(1 2))

;;; case: format-logical-block-fill-style-on-one-line
(format nil "~@<aaa bbb ccc ~A~@:>" 1)
