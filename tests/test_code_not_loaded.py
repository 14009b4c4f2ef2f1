"""Code of a system not found: a package that uses a package nobody defined may have read
that package's names as its own (their exports are unknown), so its unbound variables are
assumed, and a data type such a package names is a class nobody defined."""

from __future__ import annotations

from cram_sfi.explorer import Session, evaluate_in_session

USES_A_SYSTEM_NOT_FOUND = """\
(defpackage :world-plans (:use :cl :physics-lib))
(in-package :world-plans)
(defun frame () *fixed-frame*)
(defun pose-p (x) (typep x 'physics-lib:pose))
(defun unbound-here () *never-defined*)
"""

SELF_CONTAINED = """\
(defpackage :own-plans (:use :cl))
(in-package :own-plans)
(defun unbound-here () *never-defined*)
"""


def outcomes(source: str, expression: str) -> list[str]:
    session = Session()
    session.load_text(source, "plans.lisp")
    result = evaluate_in_session(session, expression, assume_unknown=True)
    return [o.printed for o in result.outcomes]


def test_a_variable_of_a_package_using_one_nobody_defined_is_assumed_to_have_any_value():
    (outcome,) = outcomes(USES_A_SYSTEM_NOT_FOUND, "(world-plans::frame)")
    assert outcome.startswith("#<SYMBOLIC *FIXED-FRAME*")


def test_a_variable_of_a_self_contained_package_that_nobody_binds_is_unbound():
    assert outcomes(SELF_CONTAINED, "(own-plans::unbound-here)") == [
        "COMMON-LISP:UNBOUND-VARIABLE"]


def test_a_data_type_of_a_system_not_found_holds_of_no_value_the_path_knows():
    assert outcomes(USES_A_SYSTEM_NOT_FOUND,
                    "(list (world-plans::pose-p 1) (world-plans::pose-p \"pose\"))") == [
        "(NIL NIL)"]


def test_a_data_type_of_a_system_not_found_is_a_choice_for_an_unknown_value():
    assert sorted(outcomes(USES_A_SYSTEM_NOT_FOUND,
                           "(if (world-plans::pose-p (physics-lib:make-pose)) :pose :other)")) \
        == [":OTHER", ":POSE"]
