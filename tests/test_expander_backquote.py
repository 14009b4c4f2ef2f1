"""Backquote (QUASIQUOTE): each expansion must build under SBCL what SBCL's own backquote builds.
Nested backquotes leave inner templates as data, which the cases evaluate again (under SBCL with
the shim's QUASIQUOTE macro for our markers)."""

import pytest

from expander_support import Case, DifferentialSuite

CASES = [Case(name, code) for name, code in [
    ("constant-list", "`(a b c)"),
    ("constant-atom", "`a"),
    ("constant-number", "`5"),
    ("constant-nested", "`(a (b (c)) \"s\" 1)"),
    ("unquote", "(let ((x 1)) `(a ,x))"),
    ("unquote-first", "(let ((x 1)) `(,x a b))"),
    ("unquote-only", "(let ((x '(1 2))) `,x)"),
    ("unquote-expression", "(let ((x 2)) `(a ,(* x 10) c))"),
    ("splice-middle", "(let ((l '(1 2))) `(a ,@l b))"),
    ("splice-last", "(let ((l '(1 2))) `(a ,@l))"),
    ("splice-first", "(let ((l '(1 2))) `(,@l a))"),
    ("splice-alone", "(let ((l '(1 2))) `(,@l))"),
    ("splice-two", "(let ((l '(1 2)) (m '(3))) `(,@l ,@m))"),
    ("splice-empty", "(let ((l nil)) `(a ,@l b))"),
    ("splice-copies-but-last", "(let* ((l (list 1 2)) (r `(,@l x))) (list r (eq (cdr r) l)))"),
    ("dotted-unquote", "(let ((x 1)) `(a . ,x))"),
    ("dotted-unquote-list", "(let ((x '(2 3))) `(a . ,x))"),
    ("dotted-constant", "`(a . b)"),
    ("dotted-after-splice", "(let ((l '(1 2)) (x 3)) `(,@l . ,x))"),
    ("nested-lists", "(let ((x 1) (y 2)) `((a ,x) (b ,y) (c)))"),
    ("deep", "(let ((x 1)) `(a (b (c ,x))))"),
    ("quote-inside", "(let ((x 1)) `(quote ,x))"),
    ("quote-shorthand-inside", "(let ((x 1)) `(a ',x))"),
    ("function-inside", "`(mapcar #'car l)"),
    ("code-building", "(let ((var 'i) (n 3)) (eval `(let ((,var 0)) (dotimes (j ,n ,var) "
                      "(incf ,var)))))"),
    ("vector-constant", "`#(1 2 3)"),
    ("vector-unquote", "(let ((x 2)) `#(1 ,x 3))"),
    ("vector-splice", "(let ((l '(2 3))) `#(1 ,@l))"),
    ("vector-in-list", "(let ((x 2)) `(a #(b ,x)))"),
    ("evaluation-order", "`(,(princ 1) ,@(progn (princ 2) nil) ,(princ 3))"),
    ("keyword-and-string", "(let ((x 1)) `(:key ,x \"text\" #\\c))"),
    ("unquote-nil", "`(a ,nil b)"),
    ("macro-definition", "(defmacro swap-pair (p) `(cons (cdr ,p) (car ,p)))\n"
                         "(swap-pair '(1 . 2))"),
    ("nested-inner-data-evaluated", "(defparameter *y* 5)\n(let ((x '*y*)) (eval ``(a ,,x)))"),
    ("nested-quote-unquote", "(let ((n 5)) (eval ``(list ,',n)))"),
    ("nested-splice-inner", "(let ((l '(1 2))) (eval ``(+ ,@',l)))"),
    ("nested-macro-defining-macro", "(defmacro def-adder (name n) `(defmacro ,name (x) "
                                    "`(+ ,x ,',n)))\n(def-adder add5 5)\n(add5 10)"),
    ("nested-constant", "(eval ``(a b))"),
]]


SUITE = DifferentialSuite("backquote", CASES)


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
