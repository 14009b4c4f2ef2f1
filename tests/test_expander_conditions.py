"""HANDLER-CASE IGNORE-ERRORS ASSERT CHECK-TYPE: each expansion must behave under SBCL as the
original does (conditions compare by standard type, TYPE-ERRORs also by datum and expected type,
SIMPLE-ERRORs also by message)."""

import pytest

from expander_support import Case, DifferentialSuite

MY_ERROR = "(define-condition my-error (error) ((code :initarg :code :reader code)))\n"

CASES = [Case(name, code) for name, code in [
    ("handler-case-no-condition", "(handler-case (+ 1 2) (error () 'caught))"),
    ("handler-case-values", "(multiple-value-list (handler-case (values 1 2) (error () 0)))"),
    ("handler-case-no-clauses", "(handler-case (values 1 2))"),
    ("handler-case-catches", "(handler-case (error \"boom\") (error () 'caught))"),
    ("handler-case-variable", "(handler-case (error \"boom ~a\" 42) "
                              "(error (c) (princ-to-string c)))"),
    ("handler-case-first-match", "(handler-case (error 'type-error :datum 1 :expected-type 'string)"
                                 " (type-error () 'type) (error () 'error))"),
    ("handler-case-later-match", "(handler-case (error \"x\") (type-error () 'type) "
                                 "(error () 'error))"),
    ("handler-case-no-match", "(handler-case (error \"x\") (type-error () 'type))"),
    ("handler-case-user-condition", MY_ERROR + "(handler-case (error 'my-error :code 7) "
                                               "(my-error (c) (code c)))"),
    ("handler-case-unwinds-first", "(let ((log nil)) (handler-case (unwind-protect "
                                   "(error \"x\") (push 'cleanup log)) (error () (push 'handler "
                                   "log))) log)"),
    ("handler-case-clause-body", "(handler-case (error \"x\") (error (c) (declare (ignore c)) "
                                 "(princ 'a) 'b))"),
    ("handler-case-clause-empty", "(handler-case (error \"x\") (error ()))"),
    ("handler-case-nested", "(handler-case (handler-case (error \"inner\") (type-error () 'no)) "
                            "(error (c) (list 'outer (princ-to-string c))))"),
    ("handler-case-rethrow", "(handler-case (handler-case (error \"a\") (error () (error \"b\")))"
                             " (error (c) (princ-to-string c)))"),
    ("handler-case-signal", "(handler-case (progn (signal 'simple-condition) 'done) "
                            "(condition () 'caught))"),
    ("handler-case-warning", "(handler-case (warn \"w\") (warning () 'warned))"),
    ("handler-case-division", "(handler-case (/ 1 0) (division-by-zero () 'div) "
                              "(arithmetic-error () 'arith))"),
    ("handler-case-block-nil", "(block nil (handler-case (return 'returned) (error () 'no)))"),
    ("handler-case-no-error", "(handler-case (values 1 2) (error () 'e) (:no-error (a b) "
                              "(list a b)))"),
    ("handler-case-no-error-skipped", "(handler-case (error \"x\") (error () 'e) "
                                      "(:no-error (a) (list a)))"),
    ("handler-case-no-error-first", "(handler-case (floor 7 2) (:no-error (q r) (list r q)) "
                                    "(error () 'e))"),
    ("handler-case-no-error-rest", "(handler-case (values 1 2 3) (:no-error (&rest all) all))"),
    ("handler-case-no-error-not-protected", "(handler-case (handler-case 1 (error () 'inner) "
                                            "(:no-error (x) (error \"in no-error ~a\" x))) "
                                            "(error (c) (princ-to-string c)))"),
    ("ignore-errors-value", "(ignore-errors (+ 1 2))"),
    ("ignore-errors-values", "(multiple-value-list (ignore-errors (values 1 2)))"),
    ("ignore-errors-error", "(multiple-value-bind (value condition) (ignore-errors "
                            "(error \"boom\")) (list value (princ-to-string condition)))"),
    ("ignore-errors-body", "(ignore-errors (princ 1) (princ 2) 3)"),
    ("ignore-errors-not-warnings", "(handler-case (ignore-errors (warn \"w\") 'after) "
                                   "(warning () 'warned))"),
    ("ignore-errors-empty", "(ignore-errors)"),
    ("assert-passes", "(assert (= 1 1))"),
    ("assert-fails-message", "(handler-case (assert (eq 'a 'b)) (error (c) (princ-to-string c)))"),
    ("assert-datum", "(let ((x 1)) (assert (> x 2) (x) \"x is ~a\" x))"),
    ("assert-condition-datum", MY_ERROR + "(handler-case (assert nil () 'my-error :code 3) "
                                          "(my-error (c) (code c)))"),
    ("assert-once", "(let ((n 0)) (assert (progn (incf n) t)) n)"),
    ("check-type-passes", "(let ((x 1)) (check-type x integer))"),
    ("check-type-fails", "(let ((x \"s\")) (check-type x integer))"),
    ("check-type-string", "(let ((x 1.5)) (check-type x integer \"an integer\"))"),
    ("check-type-compound", "(let ((x 5)) (check-type x (or string symbol)))"),
    ("check-type-place", "(let ((l (list 1 'a))) (check-type (cadr l) symbol) 'ok)"),
    ("check-type-caught", "(handler-case (let ((x 'a)) (check-type x number)) "
                          "(type-error (c) (list (type-error-datum c) "
                          "(type-error-expected-type c))))"),
]] + [
    # SBCL's own message also lists the values of the test's variables; ours is the plain one.
    Case("assert-fails", "(let ((x 1)) (assert (> x 2)))",
         "(error \"The assertion ~S failed.\" '(> x 2))"),
    Case("assert-places", "(let ((x 1)) (assert (> x 2) (x)))",
         "(error \"The assertion ~S failed.\" '(> x 2))"),
]


SUITE = DifferentialSuite("conditions", CASES)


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
