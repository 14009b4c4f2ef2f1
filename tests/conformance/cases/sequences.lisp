;;;; Sequence, list, string, character and symbol functions (the less common ones).

;;; case: replace-returns-the-target-with-the-source-elements
(list (replace (list 1 2 3 4) '(a b)) (replace (copy-seq "abcdef") "XY" :start1 2)
      (replace (vector 1 2 3) #(9 8 7) :start1 1 :start2 1)
      (replace (list 1 2 3 4 5) '(a b c) :start1 1 :end1 2))

;;; case: fill-returns-the-sequence-filled
(list (fill (list 1 2 3) 0) (fill (copy-seq "abcd") #\z :start 1 :end 3)
      (fill (vector 1 2 3) 'x :start 2))

;;; case: fill-with-bad-bounds-is-an-error
(fill (list 1 2) 0 :start 3)

;;; case: mismatch-finds-the-first-difference
(list (mismatch "abcd" "abxd") (mismatch '(1 2 3) '(1 2 3)) (mismatch '(1 2) '(1 2 3))
      (mismatch "abc" "xbc" :from-end t) (mismatch "abc" "ABD" :test #'char-equal)
      (mismatch '(1 2 3) '(5 1 2 3) :start2 1) (mismatch '((a) (b)) '((a) (c)) :key #'car)
      (mismatch "abc" "abc" :end1 2) (mismatch "xabc" "abc" :start1 1 :from-end t))

;;; case: make-sequence-of-each-kind
(list (make-sequence 'list 2 :initial-element 'a) (make-sequence 'string 3 :initial-element #\z)
      (make-sequence 'vector 2 :initial-element 0) (length (make-sequence 'list 3))
      (make-sequence '(vector t) 1 :initial-element 'q) (make-sequence 'simple-string 0))

;;; case: map-into-a-list
(map-into (list 1 2 3) #'+ '(10 20) '(1 1 1))

;;; case: copy-alist-copies-the-pairs
(let* ((alist (list (cons 'a 1) (cons 'b 2) 'c))
       (copy (copy-alist alist)))
  (list copy (equal copy alist) (eq (first copy) (first alist))))

;;; case: tree-equal-compares-atoms-with-eql
(list (tree-equal '(1 (2 3)) '(1 (2 3))) (tree-equal '(1 (2 3)) '(1 (2 4)))
      (tree-equal '("a") '("a") :test #'equal)
      (tree-equal '(1 . 2) '(1 2)) (tree-equal 'a 'a))

;;; case: subst-if-and-subst-if-not
(list (subst-if 'x #'numberp '(a 1 (b 2 . 3))) (subst-if-not 'x #'listp '(a (b)))
      (subst-if 'one (lambda (x) (eql x 1)) '((1) (2)) :key (lambda (x) (if (consp x) (car x) x))))

;;; case: nsubst-and-nsublis
(list (nsubst 'b 'a (list 'a (list 'a 'c)))
      (nsubst-if 0 (lambda (x) (and (integerp x) (oddp x))) (list 1 2 3))
      (nsubst-if-not 0 (lambda (x) (or (consp x) (symbolp x))) (list 'a 1))
      (nsublis '((a . 1) (b . 2)) (list 'a (list 'b))))

;;; case: nsubstitute-if-not
(nsubstitute-if-not 0 #'evenp (list 1 2 3 4))

;;; case: rassoc-if-not
(list (rassoc-if-not #'numberp '((a . 1) (b . c) (d . e))) (rassoc-if-not #'numberp '((a . 1))))

;;; case: nbutlast
(list (nbutlast (list 1 2 3)) (nbutlast (list 1 2 3) 2) (nbutlast (list 1) 1) (nbutlast nil))

;;; case: set-exclusive-or-keeps-what-one-list-has
(list (sort (set-exclusive-or '(1 2 3) '(2 3 4)) #'<) (set-exclusive-or '(a b) '(a b))
      (sort (nset-exclusive-or (list 1 2) (list 2 3)) #'<)
      (set-exclusive-or '((a . 1)) '((b . 1)) :key #'cdr)
      (set-exclusive-or '("a" "b") '("B") :test #'string-equal))

;;; case: nstring-case-conversion
(list (nstring-upcase (copy-seq "hello")) (nstring-downcase (copy-seq "HeLLo") :start 1)
      (nstring-capitalize (copy-seq "hello big world") :end 9))

;;; case: get-properties-finds-the-first-of-the-indicators
(list (multiple-value-list (get-properties '(a 1 b 2 c 3) '(c b)))
      (multiple-value-list (get-properties '(a 1) '(z))))

;;; case: remf-removes-a-property
(let ((plist (list :a 1 :b 2 :a 3)))
  (list (remf plist :a) plist (remf plist :z) plist (remf plist :b) plist))

;;; case: remf-on-a-place-in-a-structure
(let ((cell (list 'x (list :k 1 :j 2))))
  (remf (second cell) :k)
  cell)

;;; case: remprop-removes-a-symbol-property
(progn
  (setf (get 'remprop-test 'color) 'red)
  (setf (get 'remprop-test 'size) 3)
  (list (remprop 'remprop-test 'color) (symbol-plist 'remprop-test)
        (remprop 'remprop-test 'weight)))

;;; case: setf-symbol-plist
(progn
  (setf (symbol-plist 'plist-test) (list 'a 1))
  (list (get 'plist-test 'a) (symbol-plist 'plist-test)))

;;; case: copy-symbol-is-a-fresh-uninterned-symbol
(let ((copy (copy-symbol 'car)))
  (list (symbol-name copy) (symbol-package copy) (eq copy 'car) (fboundp copy)))

;;; case: copy-symbol-copies-value-function-and-plist
(progn
  (defvar *copied-variable* 42)
  (setf (get '*copied-variable* 'note) 'yes)
  (let ((copy (copy-symbol '*copied-variable* t)))
    (list (symbol-value copy) (get copy 'note) (and (fboundp (copy-symbol 'car t)) t))))

;;; case: gentemp-interns-numbered-symbols
(let ((a (gentemp)) (b (gentemp "FOO")))
  (list (eq (symbol-package a) *package*) (eq a (find-symbol (symbol-name a)))
        (string= (symbol-name b) "FOO" :end1 3) (eq a b)))

;;; case: character-functions
(list (char-int #\a) (character "a") (character 'b) (character #\c)
      (standard-char-p #\a) (standard-char-p #\Tab) (standard-char-p (code-char 10))
      (standard-char-p (code-char 233)))

;;; case: character-of-a-long-string-is-an-error
(character "ab")

;;; case: char-name-gives-sbcls-names
(mapcar #'char-name (list #\a #\Space (code-char 0) (code-char 127) (code-char 200)
                          (code-char 955) #\Newline (code-char 7) (code-char 160) (code-char 13)
                          (code-char 9) #\A #\0 (code-char #x1F514) (code-char #xE000)
                          (code-char 8) (code-char 27) (code-char 12)))

;;; case: name-char-reads-names-in-any-case
(mapcar #'char-code
        (remove nil (mapcar #'name-char
                            '("Linefeed" "Null" "Escape" "Altmode" "Del" "Delete" "Bs" "Lf"
                              "Cr" "Esc" "Nul" "space" "SPACE" "U+3BB" "U3BB" "u3bb"
                              "greek_small_letter_lamda" "Latin_Small_Letter_A" "C80"
                              "No-Break_Space" "Rubout" "Backspace" "Page" "Tab" "Return"
                              "Newline" "Bel" "Soh" "Us" "Sp" "Bell"))))

;;; case: name-char-of-an-unknown-name-is-nil
(list (name-char "NoSuchName") (name-char "A") (name-char "GREEK SMALL LETTER LAMDA")
      (name-char "Escape_") (name-char 'space))

;;; case: sxhash-is-equal-for-equal-objects
(list (= (sxhash "abc") (sxhash (copy-seq "abc"))) (= (sxhash '(1 (2))) (sxhash (list 1 (list 2))))
      (typep (sxhash 'foo) '(integer 0)) (= (sxhash 1.5) (sxhash 1.5)))

;;; case: setf-functions-of-list-accessors-exist
(every (lambda (name) (fboundp (list 'setf name))) '(car cadddr tenth nth rest))

;;; case: setf-gethash-as-a-function
(let ((table (make-hash-table)))
  (funcall #'(setf gethash) 'v 'k table)
  (gethash 'k table))

;;; case: setf-symbol-value-as-a-function
(progn
  (defvar *set-by-function* 1)
  (funcall #'(setf symbol-value) 2 '*set-by-function*)
  *set-by-function*)

;;; case: setf-fdefinition-defines-a-function
(progn
  (setf (fdefinition 'defined-by-setf) (lambda (x) (* x 2)))
  (setf (symbol-function 'also-defined-by-setf) #'1+)
  (list (defined-by-setf 4) (also-defined-by-setf 1)))
