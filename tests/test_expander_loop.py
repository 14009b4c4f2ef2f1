"""LOOP, simple and extended: each expansion must behave under SBCL as the original does."""

import pytest

from expander_support import Case, DifferentialSuite

CASES = [Case(name, code) for name, code in [
    ("simple-return", "(let ((n 0)) (loop (incf n) (when (> n 4) (return n))))"),
    ("simple-return-values", "(multiple-value-list (loop (return (values 1 2))))"),
    ("simple-block-nil", "(block nil (loop (return 'out)) 'after)"),
    ("in-collect", "(loop for x in '(1 2 3) collect (* x x))"),
    ("in-empty", "(loop for x in nil collect x)"),
    ("in-by", "(loop for x in '(1 2 3 4 5) by #'cddr collect x)"),
    ("in-by-lambda", "(loop for x in '(1 2 3 4 5 6 7) by (lambda (l) (cdddr l)) collect x)"),
    ("in-by-quoted", "(loop for x in '(1 2 3 4) by 'cddr collect x)"),
    ("in-list-once", "(let ((n 0)) (loop for x in (progn (incf n) '(a b)) collect x) n)"),
    ("in-destructure", "(loop for (a b) in '((1 2) (3 4)) collect (+ a b))"),
    ("in-destructure-dotted", "(loop for (k . v) in '((a . 1) (b . 2)) collect (list v k))"),
    ("in-destructure-nil", "(loop for (nil b) in '((1 2) (3 4)) collect b)"),
    ("in-destructure-short", "(loop for (a b c) in '((1 2) (3)) collect (list a b c))"),
    ("in-destructure-nested", "(loop for (a (b c)) in '((1 (2 3)) (4 (5 6))) collect (+ a b c))"),
    ("on-collect", "(loop for tail on '(1 2 3) collect tail)"),
    ("on-by", "(loop for tail on '(1 2 3 4 5) by #'cddr collect (car tail))"),
    ("on-dotted", "(loop for tail on '(1 2 . 3) collect tail)"),
    ("on-destructure", "(loop for (a b) on '(1 2 3 4) collect (list a b))"),
    ("from-to", "(loop for i from 1 to 5 collect i)"),
    ("from-below", "(loop for i from 0 below 4 collect i)"),
    ("below-only", "(loop for i below 3 collect i)"),
    ("upto", "(loop for i upfrom 2 upto 4 collect i)"),
    ("from-by", "(loop for i from 0 to 10 by 3 collect i)"),
    ("downto", "(loop for i from 5 downto 1 collect i)"),
    ("downfrom-above", "(loop for i downfrom 10 above 5 collect i)"),
    ("downfrom-to", "(loop for i downfrom 3 to 1 collect i)"),
    ("downto-by", "(loop for i from 10 downto 0 by 4 collect i)"),
    ("from-unbounded", "(loop for i from 1 when (> i 3) return i)"),
    ("from-limit-once", "(let ((n 0)) (loop for i from 1 to (progn (incf n) 3) sum i) n)"),
    ("from-variable-limit", "(let ((n 3)) (loop for i from 1 to n do (setq n 10) collect i))"),
    ("from-float", "(loop for x from 0 to 1 by 0.25 collect x)"),
    ("from-empty", "(loop for i from 5 to 1 collect i)"),
    ("from-final-value", "(loop for i from 1 to 3 finally (return i))"),
    ("equals-then", "(loop for x = 1 then (* x 2) repeat 5 collect x)"),
    ("equals-no-then", "(let ((n 0)) (loop for x = (incf n) repeat 3 collect x))"),
    ("equals-sees-previous", "(loop for y in '(1 2 3) for x = (* y 10) collect x)"),
    ("equals-then-sees-previous", "(loop for y in '(1 2 3) for x = y then (+ x y) collect x)"),
    ("equals-destructure", "(loop for (a b) = '(1 2) then (list b a) repeat 3 collect a)"),
    ("equals-pop", "(let ((stack (list 1 2 3))) (loop for x = (pop stack) while x collect x))"),
    ("across-vector", "(loop for x across #(1 2 3) collect x)"),
    ("across-string", "(loop for c across \"abc\" collect (char-upcase c))"),
    ("across-empty", "(loop for x across #() collect x)"),
    ("across-once", "(let ((n 0)) (loop for x across (progn (incf n) (vector 1 2)) sum x) n)"),
    ("and-swap", "(loop for x = 1 then y and y = 2 then x repeat 4 collect (list x y))"),
    ("and-previous-value", "(loop for x in '(1 2 3) and y = 0 then x collect (list x y))"),
    ("and-arithmetic", "(loop for i from 1 to 3 and j from 10 collect (+ i j))"),
    ("and-binding-scope", "(let ((x 100)) (loop for x from 1 to 2 and y = x then x "
                          "collect (list x y)))"),
    ("and-destructure", "(loop for (a b) in '((1 2) (3 4)) and c from 0 collect (list a b c))"),
    ("and-three", "(loop for a in '(1 2 3) and b in '(x y z) and c = 0 then (+ a 10) "
                  "collect (list a b c))"),
    ("and-then-sequential", "(loop for x in '(1 2 3) and y = 0 then x for z = (list x y) "
                            "collect z)"),
    ("parallel-drivers-shortest", "(loop for x in '(a b c) for i from 1 collect (list i x))"),
    ("repeat", "(loop repeat 3 collect 'a)"),
    ("repeat-zero", "(loop repeat 0 collect 'a)"),
    ("repeat-negative", "(loop repeat -1 collect 'a)"),
    ("repeat-once", "(let ((n 0)) (loop repeat (progn (incf n) 2) do (princ 'x)) n)"),
    ("repeat-with-for", "(loop repeat 2 for x in '(1 2 3) collect x)"),
    ("with-basic", "(loop with x = 10 for i from 1 to 3 collect (+ x i))"),
    ("with-sequential", "(loop with a = 1 with b = (+ a 1) repeat 1 collect (list a b))"),
    ("with-and", "(let ((a 5)) (loop with a = 1 and b = a repeat 1 collect (list a b)))"),
    ("with-no-value", "(loop with x repeat 1 collect x)"),
    ("with-typed", "(loop with x fixnum repeat 1 collect x)"),
    ("with-of-type", "(loop with x of-type integer = 3 repeat 1 collect x)"),
    ("with-destructure", "(loop with (a b) = '(1 2) repeat 1 collect (+ a b))"),
    ("with-counter", "(loop with count = 0 for x in '(a b c) do (incf count) "
                     "finally (return count))"),
    ("typed-for", "(loop for i of-type fixnum from 1 to 3 collect i)"),
    ("typed-for-simple", "(loop for i fixnum from 1 to 3 sum i)"),
    ("collect-into", "(loop for x in '(1 2 3) collect x into xs finally (return (reverse xs)))"),
    ("collect-into-visible", "(loop for x in '(1 2 3) collect x into xs do (princ xs))"),
    ("collecting", "(loop for x in '(1 2) collecting (list x))"),
    ("append", "(loop for x in '((1 2) (3) () (4 5)) append x)"),
    ("append-fresh", "(let ((l (list 1 2))) (let ((r (loop repeat 2 append l))) r))"),
    ("nconc", "(loop for i from 1 to 3 nconc (list i i))"),
    ("collect-and-append", "(loop for x in '(1 2) collect x append (list 'a 'b))"),
    ("sum", "(loop for x in '(1 2 3 4) sum x)"),
    ("sum-empty", "(loop for x in nil sum x)"),
    ("summing-into", "(loop for x in '(1 2 3) summing x into total finally (return (* 2 total)))"),
    ("count", "(loop for x in '(1 nil 2 nil 3) count x)"),
    ("count-evenp", "(loop for x from 1 to 10 count (evenp x))"),
    ("sum-and-count", "(loop for x in '(1 2 3) sum x count t)"),
    ("maximize", "(loop for x in '(3 9 2 7) maximize x)"),
    ("minimize", "(loop for x in '(3 9 2 7) minimize x)"),
    ("maximize-negative", "(loop for x in '(-5 -3 -8) maximize x)"),
    ("maximize-into", "(loop for x in '(1 5 2) maximize x into m finally (return (list m)))"),
    ("two-accumulators", "(loop for x in '(1 2 3 4) when (evenp x) collect x into evens "
                         "else collect x into odds finally (return (list evens odds)))"),
    ("do-multiple", "(loop for x in '(1 2) do (princ x) (princ '-))"),
    ("doing", "(loop for x in '(1 2) doing (princ x))"),
    ("do-returns-nil", "(loop for x in '(1 2) do (princ x))"),
    ("when-collect", "(loop for x in '(1 2 3 4 5) when (oddp x) collect x)"),
    ("if-collect", "(loop for x in '(1 2 3 4 5) if (evenp x) collect x)"),
    ("unless-collect", "(loop for x in '(1 2 3 4 5) unless (oddp x) collect x)"),
    ("when-else", "(loop for x in '(1 2 3 4) when (oddp x) collect 'odd else collect 'even)"),
    ("when-and", "(loop for x in '(1 2 3) when (oddp x) collect x and do (princ x))"),
    ("when-and-else-and", "(loop for x in '(1 2 3 4) when (oddp x) collect x and collect 'o "
                          "else collect (- x) and do (princ x))"),
    ("when-end", "(loop for x in '(1 2 3) when (oddp x) collect x end collect 'z)"),
    ("when-nested", "(loop for x in '(1 2 3 4 5 6) when (evenp x) when (> x 2) collect x)"),
    ("when-nested-else", "(loop for x in '(1 2 3 4) when (evenp x) if (> x 2) collect 'big "
                         "else collect 'small end else collect 'odd)"),
    ("when-it-collect", "(loop for x in '((a . 1) (b . 2)) when (cdr x) collect it)"),
    ("when-it-return", "(loop for x in '(1 2 3 4) when (and (> x 2) (* x 10)) return it)"),
    ("unless-it", "(loop for x in '(1 nil 2) unless x collect it)"),
    ("when-sum", "(loop for x in '(1 2 3 4) when (evenp x) sum x)"),
    ("when-do", "(loop for x in '(1 2 3) when (> x 1) do (princ x))"),
    ("while", "(loop for x in '(1 2 3 4 5) while (< x 4) collect x)"),
    ("until", "(loop for x in '(1 2 3 4 5) until (> x 2) collect x)"),
    ("while-before-for", "(loop for x in '(1 2 3) while (< x 3) for y = (* x 10) collect y)"),
    ("while-runs-finally", "(loop for x in '(1 2 3) while (< x 2) finally (princ 'fin))"),
    ("while-only", "(let ((n 0)) (loop while (< n 3) do (incf n)) n)"),
    ("until-only", "(let ((n 0)) (loop until (>= n 3) do (incf n) finally (return n)))"),
    ("body-then-while", "(let ((n 0)) (loop do (incf n) while (< n 3)) n)"),
    ("always-true", "(loop for x in '(1 2 3) always (> x 0))"),
    ("always-false", "(loop for x in '(1 2 3) always (> x 1))"),
    ("always-skips-finally", "(loop for x in '(1 2 3) always (> x 1) finally (princ 'fin))"),
    ("always-runs-finally", "(loop for x in '(1 2 3) always (> x 0) finally (princ 'fin))"),
    ("never-true", "(loop for x in '(1 2 3) never (> x 5))"),
    ("never-false", "(loop for x in '(1 2 3) never (= x 2))"),
    ("thereis-found", "(loop for x in '(1 2 3) thereis (and (> x 1) (* x 10)))"),
    ("thereis-none", "(loop for x in '(1 2 3) thereis (> x 5))"),
    ("return-clause", "(loop for x in '(1 2 3) when (= x 2) return (list 'found x))"),
    ("return-unconditional", "(loop for x in '(1 2 3) return x)"),
    ("return-skips-finally", "(loop for x in '(1 2) do (return 'early) finally (princ 'fin))"),
    ("initially-finally", "(loop for x in '(1 2) initially (princ 'start) do (princ x) "
                          "finally (princ 'end))"),
    ("initially-before-first-step", "(loop for x = (progn (princ 'step) 1) then 2 "
                                    "initially (princ 'init) repeat 2 collect x)"),
    ("initially-empty-loop", "(loop for x in nil initially (princ 'i) finally (princ 'f))"),
    ("finally-return", "(loop for x in '(1 2 3) sum x into s finally (return (* s 100)))"),
    ("finally-sees-vars", "(loop for x in '(1 2 3) finally (return x))"),
    ("named", "(loop named outer for x in '(1 2 3) do (loop for y in '(a b) "
              "when (and (= x 2) (eq y 'b)) do (return-from outer (list x y))))"),
    ("named-collect", "(loop named foo for x in '(1 2) collect x)"),
    ("return-inside-do", "(loop for x in '(1 2 3) do (when (= x 2) (return 'two)))"),
    ("hash-keys", "(let ((h (make-hash-table))) (setf (gethash 'a h) 1 (gethash 'b h) 2) "
                  "(sort (loop for k being the hash-keys of h collect (symbol-name k)) "
                  "#'string<))"),
    ("hash-values", "(let ((h (make-hash-table))) (setf (gethash 'a h) 1 (gethash 'b h) 2) "
                    "(sort (loop for v being each hash-value in h collect v) #'<))"),
    ("hash-keys-using", "(let ((h (make-hash-table))) (setf (gethash 1 h) 10 (gethash 2 h) 20) "
                        "(sort (loop for k being the hash-keys of h using (hash-value v) "
                        "collect (+ k v)) #'<))"),
    ("hash-values-using", "(let ((h (make-hash-table))) (setf (gethash 1 h) 10 (gethash 2 h) 20)"
                          " (sort (loop for v being the hash-values of h using (hash-key k) "
                          "collect (list k v)) #'< :key #'car))"),
    ("hash-empty", "(loop for k being the hash-keys of (make-hash-table) collect k)"),
    ("keywords-as-keywords", "(loop :for x :in '(1 2) :collect x)"),
    ("as-clause", "(loop as x in '(1 2) collect x)"),
    ("closure-shared-binding", "(let ((fs (loop for x in '(1 2 3) collect (lambda () x)))) "
                               "(mapcar #'funcall fs))"),
    ("nested-loops", "(loop for x from 1 to 3 collect (loop for y from 1 to x collect y))"),
    ("side-effect-order", "(loop for x in (progn (princ 'l) '(1 2)) for y from (progn "
                          "(princ 'f) 1) to (progn (princ 't) 5) collect (list x y))"),
]]


SUITE = DifferentialSuite("loop", CASES)


@pytest.fixture(scope="module")
def sbcl_run():
    return SUITE.sbcl_run()


@pytest.mark.parametrize("case", CASES, ids=lambda case: case.name)
def test_expansion_agrees_with_sbcl(case, sbcl_run):
    SUITE.check_against_sbcl(case, sbcl_run)


def test_expansions_call_no_macro_but_core(sbcl_run):
    assert sbcl_run.leftover_macros == []


@pytest.mark.parametrize("case", CASES, ids=lambda case: case.name)
def test_expansion_is_the_recorded_one(case):
    SUITE.check_recorded(case)
