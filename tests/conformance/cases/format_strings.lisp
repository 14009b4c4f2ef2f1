;;;; format with destination NIL, strings, symbols and characters.

;;; case: format-a-directive
(format nil "x=~a" 42)

;;; case: format-a-string-without-quotes
(format nil "~a" "text")

;;; case: format-s-string-with-quotes
(format nil "~s" "text")

;;; case: format-a-and-s-symbol
(format nil "~a ~s ~a" 'sym 'sym :key)

;;; case: format-a-list
(format nil "~a" '(1 "two" three))

;;; case: format-s-list
(format nil "~s" '(1 "two" three))

;;; case: format-d-integer
(format nil "~d items" 12)

;;; case: format-d-non-integer-like-a
(format nil "~d" 'sym)

;;; case: format-f-float
(format nil "~f" 1.5)

;;; case: format-f-with-digits
(format nil "~,2f" 3.14159)

;;; case: format-newline
(format nil "a~%b")

;;; case: format-fresh-line
(format nil "~&a~&~&b")

;;; case: format-iteration
(format nil "~{~a~^, ~}" '(1 2 3))

;;; case: format-iteration-empty
(format nil "[~{~a~^, ~}]" '())

;;; case: format-iteration-pairs
(format nil "~{~a=~a~^ ~}" '(x 1 y 2))

;;; case: format-conditional-index
(format nil "~[zero~;one~;two~]" 1)

;;; case: format-conditional-default
(format nil "~[zero~;one~:;many~]" 5)

;;; case: format-conditional-boolean
(list (format nil "~:[no~;yes~]" nil) (format nil "~:[no~;yes~]" 'x))

;;; case: format-skip-argument
(format nil "~a ~*~a" 1 2 3)

;;; case: format-tilde-newline-skips-whitespace
(format nil "abc~
             def")

;;; case: format-tilde-tilde
(format nil "100~~")

;;; case: format-no-directives
(format nil "plain")

;;; case: format-nested-iteration
(format nil "~{(~{~a~^ ~})~}" '((1 2) (3)))

;;; case: format-case-of-symbols-upcase
(format nil "~a" 'mixed-Case)

;;; case: format-a-nil
(format nil "~a and ~s" nil nil)

;;; case: format-a-character-and-s-character
(format nil "~a ~s" #\x #\x)

;;; case: format-too-few-arguments-is-error
(format nil "~a ~a" 1)

;;; case: string-equal-and-not
(list (string= "abc" "abc") (string= "abc" "abd") (string= "abc" "ABC"))

;;; case: string-equal-symbol-designator
(string= 'foo "FOO")

;;; case: string-less-than-returns-index
(list (string< "abc" "abd") (string< "b" "a"))

;;; case: string-equal-case-insensitive
(string-equal "Hello" "hELLO")

;;; case: string-upcase-downcase
(list (string-upcase "abc") (string-downcase "ABC"))

;;; case: concatenate-strings
(concatenate 'string "foo" "-" "bar")

;;; case: string-of-symbol
(string 'hello)

;;; case: symbol-name-of-symbol
(symbol-name 'robot-arm)

;;; case: symbol-name-of-keyword
(symbol-name :left)

;;; case: intern-gives-symbol
(intern "GRASP")

;;; case: intern-same-as-read-symbol
(eq (intern "PICK-UP") 'pick-up)

;;; case: intern-lowercase-name-prints-escaped
(intern "lower")

;;; case: intern-keyword-package
(intern "KW" "KEYWORD")

;;; case: symbolp-keywordp
(list (symbolp 'a) (symbolp :a) (keywordp :a) (keywordp 'a) (symbolp nil))

;;; case: char-and-char-code
(list (char "hello" 1) (char-code #\A) (code-char 97))

;;; case: string-printing-escapes-quote
"say \"hi\""

;;; case: string-printing-escapes-backslash
"back\\slash"

;;; case: character-printing
(list #\a #\Newline)

;;; case: symbol-printing-special-characters
(list '|hello world| 'nil 't :x)

;;; case: string-trim-whitespace
(string-trim " " "  padded  ")

;;; case: parse-integer-value
(parse-integer "123")

;;; case: prin1-to-string-and-princ-to-string
(list (prin1-to-string "a") (princ-to-string "a") (prin1-to-string 'sym))

;;; case: write-to-string-number
(write-to-string 42)

;;; case: search-substring
(list (search "lo" "hello") (search "z" "hello"))

;;; case: string-to-list-and-back
(coerce (reverse (coerce "abc" 'list)) 'string)

;;; case: format-d-negative
(format nil "~d" -7)

;;; case: format-a-ratio-and-float
(format nil "~a ~a" 1/2 2.5)

;;; case: symbol-name-of-non-symbol-is-type-error
(symbol-name "not a symbol")

;;; case: intern-non-string-is-type-error
(intern 'not-a-string)
