"""Lists: recorded SBCL cases, and the documented deviations."""

import pytest

from cram_sfi.lisp.data import NIL, Cons, lisp_list
from cram_sfi.machine.builtins.lists import append, car, copy_list
from test_builtins_support import check_case, python_outcome, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("lists"), ids=lambda case: case.form)
def test_list_builtin_agrees_with_sbcl(case):
    check_case(case)


@pytest.mark.parametrize("form", ["(rplaca '(1 2) 3)", "(rplacd '(1 2) 3)"])
def test_destructive_cons_modification_is_refused(form):
    assert python_outcome(form) == ["error", "SIMPLE-ERROR"]


@pytest.mark.parametrize("form", ["(member 1 '(1) :key 'car)", "(assoc 1 '((1)) :test-not 'eql)",
                                  "(member 1 '(1) :test #'<)"])
def test_function_arguments_are_left_to_the_lisp_definitions(form):
    assert python_outcome(form) == ["error", "SIMPLE-ERROR"]


def test_append_shares_its_last_argument():
    tail = lisp_list([3, 4])
    assert append(lisp_list([1, 2]), tail).cdr.cdr is tail


def test_copy_list_makes_new_conses():
    original = lisp_list([1, 2])
    copy = copy_list(original)
    assert copy is not original and copy.cdr is not original.cdr


def test_car_of_nil_is_nil():
    assert car(NIL) is NIL and car(Cons(1, 2)) == 1
