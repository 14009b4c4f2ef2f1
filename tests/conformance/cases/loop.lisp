;;;; The LOOP macro: iteration clauses, accumulation, termination, named loops.

;;; case: loop-for-in-collect
(loop for x in '(1 2 3) collect (* x x))

;;; case: loop-for-in-by-cddr
(loop for x in '(1 2 3 4 5 6) by #'cddr collect x)

;;; case: loop-for-on-sublists
(loop for tail on '(1 2 3) collect tail)

;;; case: loop-for-from-to
(loop for i from 1 to 5 collect i)

;;; case: loop-for-from-below
(loop for i from 0 below 4 collect i)

;;; case: loop-for-from-downto
(loop for i from 5 downto 1 collect i)

;;; case: loop-for-from-by
(loop for i from 0 to 10 by 3 collect i)

;;; case: loop-for-upfrom-implicit-zero
(loop for i below 3 collect i)

;;; case: loop-for-across-vector
(loop for x across #(10 20 30) collect (+ x 1))

;;; case: loop-for-across-string
(loop for c across "abc" collect (char-upcase c))

;;; case: loop-for-equals-then
(loop for x = 1 then (* x 2) repeat 5 collect x)

;;; case: loop-for-equals-each-iteration
(loop for i from 1 to 3 for sq = (* i i) collect sq)

;;; case: loop-two-for-clauses-stop-at-shortest
(loop for x in '(a b c d) for i from 0 collect (list i x))

;;; case: loop-for-destructuring
(loop for (a b) in '((1 2) (3 4)) collect (+ a b))

;;; case: loop-for-destructuring-dotted
(loop for (k . v) in '((a . 1) (b . 2)) collect v)

;;; case: loop-repeat
(let ((n 0)) (loop repeat 4 do (setq n (+ n 1))) n)

;;; case: loop-append
(loop for x in '((1 2) (3) (4 5)) append x)

;;; case: loop-nconc-fresh-lists
(loop for x in '(1 2 3) nconc (list x x))

;;; case: loop-sum
(loop for x in '(1 2 3 4) sum x)

;;; case: loop-count
(loop for x in '(1 2 3 4 5) count (oddp x))

;;; case: loop-maximize
(loop for x in '(3 9 2 7) maximize x)

;;; case: loop-minimize
(loop for x in '(3 9 2 7) minimize x)

;;; case: loop-collect-into-finally-return
(loop for x in '(1 2 3 4)
      when (evenp x) collect x into evens
      else collect x into odds
      finally (return (list evens odds)))

;;; case: loop-sum-into
(loop for x in '(1 2 3) sum x into total finally (return (* total 10)))

;;; case: loop-do-clause
(let ((acc '())) (loop for x in '(1 2 3) do (push x acc)) acc)

;;; case: loop-when-collect
(loop for x from 1 to 10 when (zerop (mod x 3)) collect x)

;;; case: loop-unless-collect
(loop for x from 1 to 6 unless (evenp x) collect x)

;;; case: loop-if-else-end
(loop for x in '(1 2 3 4)
      if (evenp x) collect 'even else collect 'odd end)

;;; case: loop-when-and-clauses
(loop for x in '(1 2 3 4)
      when (evenp x) collect x and collect (* x 100))

;;; case: loop-when-it
(loop for x in '((a . 1) (b . nil) (c . 3)) when (cdr x) collect it)

;;; case: loop-while
(loop for x in '(1 2 3 10 4) while (< x 5) collect x)

;;; case: loop-until
(loop for i from 0 until (> (* i i) 10) collect i)

;;; case: loop-always-true
(loop for x in '(2 4 6) always (evenp x))

;;; case: loop-always-false
(loop for x in '(2 3 6) always (evenp x))

;;; case: loop-never
(loop for x in '(1 3 5) never (evenp x))

;;; case: loop-thereis
(loop for x in '(1 4 5) thereis (and (evenp x) (* x 10)))

;;; case: loop-thereis-none
(loop for x in '(1 3) thereis (evenp x))

;;; case: loop-return-clause
(loop for x in '(1 2 3 4) when (> x 2) return (* x 100))

;;; case: loop-return-form-in-do
(loop for i from 0 do (when (= i 3) (return 'three)))

;;; case: loop-with-variable
(loop with base = 100 for x in '(1 2) collect (+ base x))

;;; case: loop-with-sequential
(loop with a = 1 with b = (+ a 1) repeat 1 collect (list a b))

;;; case: loop-finally-return
(loop for x in '(1 2 3) finally (return 'done))

;;; case: loop-initially-runs-first
(let ((log '()))
  (loop initially (push 'start log)
        for x in '(1 2)
        do (push x log)
        finally (push 'end log))
  (reverse log))

;;; case: loop-named-return-from
(loop named outer
      for x in '(1 2 3)
      do (loop for y in '(10 20)
               do (when (= (+ x y) 22) (return-from outer (list x y)))))

;;; case: loop-simple-infinite-with-return
(let ((n 0)) (loop (setq n (+ n 1)) (when (= n 5) (return n))))

;;; case: loop-empty-list-collect-is-nil
(loop for x in '() collect x)

;;; case: loop-sum-empty-is-zero
(loop for x in '() sum x)

;;; case: loop-count-into-with-finally
(loop for x in '(a b a c a) count (eq x 'a) into n finally (return n))

;;; case: loop-maximize-into
(loop for x in '(3 8 1) maximize x into m finally (return (list 'max m)))

;;; case: loop-collect-multiple-accumulators-default
(loop for x in '(1 2 3) collect x collect (- x))

;;; case: loop-for-on-by
(loop for tail on '(1 2 3 4) by #'cddr collect (car tail))

;;; case: loop-downfrom
(loop for i downfrom 3 to 0 collect i)

;;; case: loop-from-above-by
(loop for i from 10 above 0 by 4 collect i)

;;; case: loop-nested-collect
(loop for i from 1 to 2 collect (loop for j from 1 to 2 collect (* i j)))

;;; case: loop-for-as-synonym
(loop for i from 1 to 3 as j = (* 2 i) collect j)

;;; case: loop-append-into
(loop for x in '((a) (b c)) append x into all finally (return (length all)))

;;; case: loop-while-with-do
(let ((stack '(1 2 3)) (popped '()))
  (loop while stack do (push (pop stack) popped))
  popped)

;;; case: loop-being-the-external-symbols-of-a-package
(defpackage :loop-syms (:use) (:export #:beta #:alpha) (:intern #:hidden))
(sort (loop for s being the external-symbols of :loop-syms collect (symbol-name s)) #'string<)

;;; case: loop-being-each-present-symbol-in-a-package
(defpackage :loop-present (:use) (:export #:shown) (:intern #:hidden))
(sort (loop for s being each present-symbol in :loop-present collect (symbol-name s)) #'string<)
