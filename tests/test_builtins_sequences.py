"""Sequences: recorded SBCL cases, and the documented deviations."""

import pytest

from cram_sfi.lisp.data import LispVector
from cram_sfi.machine.builtins.sequences import copy_seq
from test_builtins_support import check_case, python_outcome, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("sequences"), ids=lambda case: case.form)
def test_sequence_builtin_agrees_with_sbcl(case):
    check_case(case)


@pytest.mark.parametrize("form", ["(find 1 '(1) :key 'car)", "(remove 1 '(1) :test-not 'eql)",
                                  "(position 1 '(1) :test 'my-test)",
                                  "(sfi-impl:%find 1 '(1) 'my-test)"])
def test_unsupported_test_or_key_is_left_to_the_lisp_definitions(form):
    assert python_outcome(form) == ["error", "SIMPLE-ERROR"]


def test_function_object_names_a_known_test():
    assert python_outcome("(find \"a\" '(\"a\") :test #'equal)") == \
        ["values", [["string", "a"]]]


@pytest.mark.parametrize("form", ["(coerce '(1) 'my-type)", "(coerce 'car 'function)",
                                  "(concatenate 'cons-cell '(1))"])
def test_unknown_result_types_are_unsupported(form):
    assert python_outcome(form) == ["error", "SIMPLE-ERROR"]


def test_copy_seq_of_vector_is_a_new_vector():
    vector = LispVector((1, 2))
    assert copy_seq(vector) is not vector
