;;;; List and sequence functions used by plan code.

;;; case: car-cdr-cons
(let ((c (cons 1 2))) (list (car c) (cdr c)))

;;; case: car-cdr-of-nil
(list (car nil) (cdr nil))

;;; case: cxr-combinations
(let ((x '((1 2) 3 4))) (list (caar x) (cadr x) (cddr x) (cdar x) (caddr x)))

;;; case: first-through-third-and-rest
(let ((x '(a b c d))) (list (first x) (second x) (third x) (rest x)))

;;; case: cons-dotted-pair-printing
(cons 'a 'b)

;;; case: list-star
(list* 1 2 '(3 4))

;;; case: list-star-single
(list* 'only)

;;; case: list-star-dotted
(list* 1 2 3)

;;; case: append-lists
(append '(1 2) '(3) '() '(4 5))

;;; case: append-last-atom
(append '(1 2) 3)

;;; case: append-no-args
(append)

;;; case: reverse-list
(reverse '(1 2 3))

;;; case: reverse-string
(reverse "abc")

;;; case: length-of-list-and-string
(list (length '(1 2 3)) (length "four") (length '()))

;;; case: nth-and-nthcdr
(list (nth 0 '(a b c)) (nth 2 '(a b c)) (nth 5 '(a b c)) (nthcdr 1 '(a b c)))

;;; case: last-and-butlast
(list (last '(1 2 3)) (last '(1 2 3) 2) (butlast '(1 2 3)) (butlast '(1 2 3) 2))

;;; case: subseq-list
(list (subseq '(a b c d e) 1 3) (subseq '(a b c) 1))

;;; case: subseq-string
(subseq "hello world" 6)

;;; case: subseq-out-of-range-is-error
(subseq '(1 2) 1 5)

;;; case: mapcar-one-list
(mapcar #'1+ '(1 2 3))

;;; case: mapcar-two-lists-shortest
(mapcar #'+ '(1 2 3) '(10 20))

;;; case: mapcar-with-lambda
(mapcar (lambda (x) (list x x)) '(a b))

;;; case: mapc-returns-first-list
(let ((n 0)) (list (mapc (lambda (x) (setq n (+ n x))) '(1 2 3)) n))

;;; case: mapcan-fresh-lists
(mapcan (lambda (x) (if (evenp x) (list x) '())) '(1 2 3 4))

;;; case: maplist-tails
(maplist #'length '(a b c))

;;; case: reduce-plus
(reduce #'+ '(1 2 3 4))

;;; case: reduce-initial-value
(reduce #'cons '(1 2 3) :initial-value '())

;;; case: reduce-from-end
(reduce #'cons '(1 2 3) :from-end t :initial-value '())

;;; case: reduce-empty-calls-with-no-args
(reduce #'+ '())

;;; case: reduce-single-element
(reduce #'max '(7))

;;; case: remove-if
(remove-if #'evenp '(1 2 3 4 5))

;;; case: remove-if-not
(remove-if-not #'evenp '(1 2 3 4 5))

;;; case: remove-item
(remove 'a '(a b a c))

;;; case: remove-with-key-and-test
(remove 2 '((a . 1) (b . 2) (c . 2)) :key #'cdr :test #'=)

;;; case: remove-duplicates-keeps-last
(remove-duplicates '(a b a c b))

;;; case: find-item
(list (find 3 '(1 2 3)) (find 9 '(1 2 3)))

;;; case: find-with-key
(find 'b '((a 1) (b 2)) :key #'first)

;;; case: find-string-with-test
(find "b" '("a" "b") :test #'string=)

;;; case: find-if
(find-if (lambda (x) (> x 2)) '(1 2 3 4))

;;; case: find-if-not-found
(find-if #'stringp '(1 a 2))

;;; case: position-item
(list (position 'c '(a b c)) (position 'z '(a b c)))

;;; case: position-if
(position-if #'oddp '(2 4 5 6))

;;; case: member-returns-tail
(member 2 '(1 2 3))

;;; case: member-not-found
(member 9 '(1 2 3))

;;; case: member-uses-eql-by-default
(list (member (list 1) '((1) (2))) (member (list 1) '((1) (2)) :test #'equal))

;;; case: member-with-key
(member 'b '((a 1) (b 2) (c 3)) :key #'car)

;;; case: member-eql-tells-numbers-of-other-types-apart
(list (member 1.0 '(1 1.0 2)) (member -0.0 '(0.0 -0.0)) (member #\a '(#\A #\a)))

;;; case: member-of-a-dotted-list-is-type-error
(member 9 '(1 2 . 3))

;;; case: assoc-found
(assoc 'b '((a . 1) (b . 2)))

;;; case: assoc-not-found
(assoc 'z '((a . 1)))

;;; case: assoc-first-match-wins
(cdr (assoc 'a '((a . 1) (a . 2))))

;;; case: assoc-with-test
(assoc "b" '(("a" . 1) ("b" . 2)) :test #'string=)

;;; case: assoc-skips-nil-elements
(assoc 2 '(nil (1 . a) nil (2 . b)))

;;; case: assoc-of-a-non-cons-element-is-type-error
(assoc 2 '((1 . a) 7 (2 . b)))

;;; case: rassoc-found
(rassoc 2 '((a . 1) (b . 2)))

;;; case: getf-found-and-default
(let ((pl '(:a 1 :b 2))) (list (getf pl :b) (getf pl :z) (getf pl :z 'default)))

;;; case: every-and-some
(list (every #'evenp '(2 4)) (every #'evenp '(2 3)) (some #'evenp '(1 3)) (some #'evenp '(1 2)))

;;; case: some-returns-predicate-value
(some (lambda (x) (and (> x 1) (* x 10))) '(1 2 3))

;;; case: every-empty-is-t
(every #'stringp '())

;;; case: every-two-lists
(every #'< '(1 2 3) '(2 3 4))

;;; case: notany-notevery
(list (notany #'evenp '(1 3)) (notevery #'evenp '(2 4)))

;;; case: apply-with-spread-args
(apply #'list 1 2 '(3 4))

;;; case: apply-symbol-designator
(apply '+ '(1 2 3))

;;; case: funcall-symbol-designator
(funcall 'list 'a 'b)

;;; case: identity-returns-argument
(mapcar #'identity '(1 a "s"))

;;; case: sort-numbers-returned-value
(sort (list 3 1 2) #'<)

;;; case: sort-with-key
(sort (list '(b 2) '(a 1) '(c 3)) #'< :key #'second)

;;; case: sort-strings
(sort (list "pear" "apple" "fig") #'string<)

;;; case: stable-sort-keeps-order-of-ties
(stable-sort (list '(a 1) '(b 0) '(c 1) '(d 0)) #'< :key #'second)

;;; case: copy-list-equal-not-eq
(let* ((a (list 1 2)) (b (copy-list a))) (list (equal a b) (eq a b)))

;;; case: count-and-count-if
(list (count 'a '(a b a)) (count-if #'oddp '(1 2 3 5)))

;;; case: intersection-union-length
(list (length (union '(1 2 3) '(2 3 4))) (length (intersection '(1 2 3) '(2 3 4))))

;;; case: set-difference-sorted
(sort (set-difference '(1 2 3 4) '(2 4)) #'<)

;;; case: adjoin-adds-when-missing
(list (adjoin 1 '(1 2)) (adjoin 3 '(1 2)))

;;; case: null-and-endp
(list (null '()) (null '(1)) (endp '()))

;;; case: listp-consp-atom
(list (listp nil) (consp nil) (atom nil) (consp '(1)) (atom 5))

;;; case: list-length-of-dotted-via-length-is-error
(length '(1 2 . 3))

;;; case: car-of-non-list-is-type-error
(car 1)

;;; case: nth-negative-is-type-error
(nth -1 '(1 2))

;;; case: elt-list
(list (elt '(a b c) 1) (elt "xyz" 2))

;;; case: elt-out-of-range-is-error
(elt '(1 2) 5)

;;; case: coerce-list-to-vector-and-back
(coerce (coerce '(1 2 3) 'vector) 'list)

;;; case: vector-and-aref
(let ((v (vector 'a 'b 'c))) (list (aref v 0) (aref v 2) (length v)))

;;; case: mapcar-vector-via-map
(map 'list #'1+ #(1 2 3))

;;; case: substitute-item
(substitute 'x 'a '(a b a))

;;; case: equal-structures
(list (equal '(1 (2 "x")) (list 1 (list 2 "x"))) (equal "abc" "abc") (equal 1 1.0))

;;; case: eql-numbers-and-chars
(list (eql 1 1) (eql 1 1.0) (eql #\a #\a) (eql (list 1) (list 1)))

;;; case: eq-symbols
(list (eq 'a 'a) (eq 'a 'b) (eq nil '()))

;;; case: equalp-case-insensitive
(list (equalp "ABC" "abc") (equalp 1 1.0))
