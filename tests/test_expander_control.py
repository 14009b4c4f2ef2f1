"""WHEN UNLESS COND AND OR, the CASE and TYPECASE families, PROG1 PROG2 PROG PROG* RETURN LAMBDA
and the multiple-value macros: each expansion must behave under SBCL as the original does."""

import pytest

from expander_support import Case, DifferentialSuite

CASES = [Case(name, code) for name, code in [
    ("when-true", "(when (> 2 1) 'a 'b)"),
    ("when-false", "(when (> 1 2) 'a)"),
    ("when-empty-body", "(when t)"),
    ("when-values", "(when t (values 1 2 3))"),
    ("when-side-effects", "(when (progn (princ 1) t) (princ 2) (princ 3))"),
    ("unless-true", "(unless (> 2 1) 'a)"),
    ("unless-false", "(unless (> 1 2) 'a 'b)"),
    ("unless-values", "(unless nil (values 1 2))"),
    ("cond-empty", "(cond)"),
    ("cond-first", "(cond ((= 1 1) 'one) ((= 2 2) 'two))"),
    ("cond-second", "(let ((x 2)) (cond ((= x 1) 'one) ((= x 2) 'two) (t 'other)))"),
    ("cond-default", "(let ((x 5)) (cond ((= x 1) 'one) (t 'other)))"),
    ("cond-none", "(let ((x 5)) (cond ((= x 1) 'one) ((= x 2) 'two)))"),
    ("cond-test-only", "(cond ((member 2 '(1 2 3))) (t 'no))"),
    ("cond-test-only-last", "(cond (nil 1) ((floor 7 2)))"),
    ("cond-test-only-primary", "(multiple-value-list (cond ((floor 7 2)) (t 0)))"),
    ("cond-values", "(multiple-value-list (cond (nil 1) (t (values 1 2))))"),
    ("cond-body-order", "(cond ((progn (princ 'a) nil) (princ 'b)) ((progn (princ 'c) t) "
                        "(princ 'd) 'e))"),
    ("and-empty", "(and)"),
    ("and-one", "(and 5)"),
    ("and-all-true", "(and 1 2 3)"),
    ("and-short-circuit", "(and (princ 1) nil (princ 2))"),
    ("and-last-values", "(multiple-value-list (and t (values 1 2)))"),
    ("or-empty", "(or)"),
    ("or-one-values", "(multiple-value-list (or (values 1 2)))"),
    ("or-first-true", "(or nil 2 (princ 3))"),
    ("or-all-false", "(or nil nil)"),
    ("or-primary-only", "(multiple-value-list (or (values 1 2) 3))"),
    ("or-last-values", "(multiple-value-list (or nil (values 4 5)))"),
    ("or-once", "(let ((n 0)) (list (or (incf n) 9) n))"),
    ("case-symbol", "(case 'b (a 1) (b 2) (c 3))"),
    ("case-key-list", "(case 3 ((1 2) 'low) ((3 4) 'mid) (otherwise 'high))"),
    ("case-otherwise", "(case 9 ((1 2) 'low) (otherwise 'high))"),
    ("case-t-clause", "(case 9 (1 'one) (t 'other))"),
    ("case-no-match", "(case 9 (1 'one))"),
    ("case-nil-key", "(case nil ((nil) 'empty) (t 'full))"),
    ("case-nil-keys-never", "(case nil (nil 'never) (t 'other))"),
    ("case-t-as-key", "(case t ((t) 'true) (otherwise 'other))"),
    ("case-character", "(case #\\b (#\\a 1) (#\\b 2))"),
    ("case-eql-not-equal", "(case \"a\" ((\"a\") 'same) (t 'different))"),
    ("case-once", "(let ((n 0)) (list (case (incf n) (1 'one) (2 'two)) n))"),
    ("case-empty-body", "(case 1 (1))"),
    ("case-values", "(multiple-value-list (case 1 (1 (values 'a 'b))))"),
    ("ecase-match", "(ecase 2 (1 'one) (2 'two))"),
    ("ecase-failure", "(ecase 5 (1 'one) ((2 3) 'two))"),
    ("ecase-t-key", "(ecase t (t 'true))"),
    ("ccase-match", "(let ((x 1)) (ccase x (1 'one) (2 'two)))"),
    ("ccase-failure", "(let ((x 7)) (ccase x (1 'one) (2 'two)))"),
    ("typecase-integer", "(typecase 5 (string 's) (integer 'i) (t 'other))"),
    ("typecase-string", "(typecase \"x\" (integer 'i) (string 's))"),
    ("typecase-otherwise", "(typecase 'sym (integer 'i) (otherwise 'other))"),
    ("typecase-none", "(typecase 'sym (integer 'i))"),
    ("typecase-compound-type", "(typecase 5 ((integer 0 3) 'small) ((integer 4 9) 'big))"),
    ("etypecase-match", "(etypecase 1.5 (integer 'i) (float 'f))"),
    ("etypecase-failure", "(etypecase 'sym (integer 'i) (string 's))"),
    ("ctypecase-failure", "(let ((x #\\c)) (ctypecase x (integer 'i) (string 's)))"),
    ("typecase-nil-type", "(typecase 5 (nil 'never) (t 'always))"),
    ("case-clause-order", "(case 1 (1 (princ 'first)) ((1) (princ 'second)))"),
    ("prog1-value", "(prog1 1 2 3)"),
    ("prog1-order", "(let ((x 1)) (list (prog1 x (setq x 2)) x))"),
    ("prog1-primary", "(multiple-value-list (prog1 (values 1 2) 3))"),
    ("prog1-alone", "(multiple-value-list (prog1 (values 1 2)))"),
    ("prog2-value", "(prog2 (princ 1) 2 (princ 3))"),
    ("prog2-primary", "(multiple-value-list (prog2 1 (values 2 3)))"),
    ("prog-basic", "(prog ((x 1) (y 2)) (return (+ x y)))"),
    ("prog-tags", "(prog ((n 0) (acc nil)) top (when (= n 3) (return acc)) (push n acc) "
                  "(incf n) (go top))"),
    ("prog-falls-off", "(prog (x) (setq x 1))"),
    ("prog-parallel", "(let ((x 1)) (prog ((x 2) (y x)) (return (list x y))))"),
    ("prog*-sequential", "(let ((x 1)) (prog* ((x 2) (y x)) (return (list x y))))"),
    ("prog-declare", "(prog ((x 1)) (declare (fixnum x)) (return x))"),
    ("return-value", "(block nil (return 5) 6)"),
    ("return-nothing", "(block nil (return) 6)"),
    ("return-values", "(multiple-value-list (block nil (return (values 1 2))))"),
    ("lambda-funcall", "(funcall (lambda (x) (* x 2)) 21)"),
    ("lambda-closure", "(let ((n 10)) (mapcar (lambda (x) (+ x n)) '(1 2)))"),
    ("lambda-optional", "(funcall (lambda (&optional (x 3)) x))"),
    ("mvb-basic", "(multiple-value-bind (q r) (floor 7 2) (list q r))"),
    ("mvb-missing", "(multiple-value-bind (a b c) (values 1 2) (list a b c))"),
    ("mvb-extra", "(multiple-value-bind (a) (values 1 2 3) a)"),
    ("mvb-none", "(multiple-value-bind () (values 1 2) 'done)"),
    ("mvb-declare", "(multiple-value-bind (a b) (values 1 2) (declare (fixnum a)) (+ a b))"),
    ("mvb-body-values", "(multiple-value-list (multiple-value-bind (a b) (values 1 2) "
                        "(values b a)))"),
    ("mvb-scope", "(let ((a 10)) (multiple-value-bind (a b) (values a 2) (list a b)))"),
    ("mvl-basic", "(multiple-value-list (values 1 2 3))"),
    ("mvl-none", "(multiple-value-list (values))"),
    ("nth-value-0", "(nth-value 0 (floor 7 2))"),
    ("nth-value-1", "(nth-value 1 (floor 7 2))"),
    ("nth-value-beyond", "(nth-value 5 (floor 7 2))"),
    ("nth-value-order", "(let ((i 0)) (nth-value (progn (princ 'i) i) (progn (princ 'f) "
                        "(values 'a 'b))))"),
]]


SUITE = DifferentialSuite("control", CASES)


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
