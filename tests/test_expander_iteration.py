"""DOLIST DOTIMES DO DO*: each expansion must behave under SBCL as the original does."""

import pytest

from expander_support import Case, DifferentialSuite

CASES = [Case(name, code) for name, code in [
    ("dolist-collect", "(let ((r nil)) (dolist (x '(1 2 3)) (push x r)) r)"),
    ("dolist-result", "(let ((r nil)) (dolist (x '(1 2 3) r) (push (* x x) r)))"),
    ("dolist-result-sees-nil", "(dolist (x '(1 2) x))"),
    ("dolist-empty", "(dolist (x nil 'done) (princ x))"),
    ("dolist-return", "(dolist (x '(1 2 3 4)) (when (= x 3) (return (* x 10))))"),
    ("dolist-returns-nil", "(dolist (x '(1 2)) x)"),
    ("dolist-list-once", "(let ((n 0)) (dolist (x (progn (incf n) '(a b))) x) n)"),
    ("dolist-tags", "(let ((r nil)) (dolist (x '(1 2 3) r) (when (oddp x) (go skip)) "
                    "(push x r) skip))"),
    ("dolist-closures", "(let ((fs nil)) (dolist (x '(1 2 3)) (push (lambda () x) fs)) "
                        "(mapcar #'funcall fs))"),
    ("dolist-declare", "(let ((s 0)) (dolist (x '(1 2 3)) (declare (fixnum x)) (incf s x)) s)"),
    ("dolist-nested", "(let ((r nil)) (dolist (x '(1 2)) (dolist (y '(a b)) "
                      "(push (list x y) r))) r)"),
    ("dolist-not-a-list", "(dolist (x 5) x)"),
    ("dolist-body-modifies-var", "(let ((r nil)) (dolist (x '(1 2 3) r) (setq x (* x 10)) "
                                 "(push x r)))"),
    ("dotimes-count", "(let ((r nil)) (dotimes (i 4) (push i r)) r)"),
    ("dotimes-result", "(let ((s 0)) (dotimes (i 5 s) (incf s i)))"),
    ("dotimes-result-sees-count", "(dotimes (i 3 i))"),
    ("dotimes-zero", "(dotimes (i 0 'none) (princ i))"),
    ("dotimes-negative", "(dotimes (i -2 'none) (princ i))"),
    ("dotimes-return", "(dotimes (i 10) (when (= i 4) (return i)))"),
    ("dotimes-count-once", "(let ((n 3) (r nil)) (dotimes (i (progn (princ 'c) n) r) "
                           "(push i r) (setq n 0)))"),
    ("dotimes-closures", "(let ((fs nil)) (dotimes (i 3) (push (lambda () i) fs)) "
                         "(mapcar #'funcall fs))"),
    ("dotimes-tags", "(let ((r nil)) (dotimes (i 5 r) (when (evenp i) (go next)) (push i r) "
                     "next))"),
    ("do-basic", "(do ((i 0 (1+ i)) (acc nil (cons i acc))) ((= i 3) acc))"),
    ("do-parallel-step", "(do ((x 1 y) (y 2 x) (n 0 (1+ n))) ((= n 3) (list x y)))"),
    ("do-parallel-init", "(let ((x 10)) (do ((x 1) (y x)) (t (list x y))))"),
    ("do-no-step", "(do ((i 0) (r nil)) ((> i 2) r) (push i r) (incf i))"),
    ("do-bare-var", "(do (x (i 0 (1+ i))) ((= i 2) x) (setq x i))"),
    ("do-results", "(do ((i 0 (1+ i))) ((= i 2) (princ 'a) (princ 'b) i))"),
    ("do-no-results", "(do ((i 0 (1+ i))) ((= i 2)))"),
    ("do-return", "(do ((i 0 (1+ i))) (nil) (when (= i 5) (return (* i i))))"),
    ("do-body-tags", "(do ((i 0 (1+ i)) (r nil)) ((= i 4) r) (when (oddp i) (go skip)) "
                     "(push i r) skip)"),
    ("do-declare", "(do ((i 0 (1+ i))) ((= i 3) i) (declare (fixnum i)))"),
    ("do-no-vars", "(let ((n 0)) (do () ((> n 3) n) (incf n)))"),
    ("do*-sequential-step", "(do* ((x 1 (1+ x)) (y x (* 10 x))) ((> x 3) (list x y)))"),
    ("do*-sequential-init", "(let ((x 10)) (do* ((x 1) (y x)) (t (list x y))))"),
    ("do*-fibonacci", "(do* ((n 0 (1+ n)) (a 0 b) (b 1 (+ a b))) ((= n 10) a))"),
    ("do-fibonacci", "(do ((n 0 (1+ n)) (a 0 b) (b 1 (+ a b))) ((= n 10) a))"),
    ("do-end-test-first", "(do ((i 0 (1+ i))) ((progn (princ i) (>= i 2)) 'end) (princ '-))"),
]]


SUITE = DifferentialSuite("iteration", CASES)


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
