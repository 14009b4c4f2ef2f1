"""Symbols and packages: recorded SBCL cases, and the context-dependent behaviours."""

import pytest

from cram_sfi.lisp.data import NIL, keyword
from cram_sfi.machine.builtins.symbols import gensym, intern
from test_builtins_support import FakeContext, check_case, python_outcome, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("symbols"), ids=lambda case: case.form)
def test_symbol_builtin_agrees_with_sbcl(case):
    check_case(case)


def test_gensym_names_count_up_from_the_machine_counter():
    context = FakeContext()
    first, second = gensym(context), gensym(context, "TEMP")
    assert (first.name, second.name) == ("G0", "TEMP1")
    assert first.package is None


def test_gensym_with_an_integer_does_not_advance_the_counter():
    context = FakeContext()
    assert gensym(context, 7).name == "G7"
    assert context.gensym_counter == 0


def test_intern_creates_then_finds_the_symbol():
    context = FakeContext()
    created = intern(context, "SFI-NEW")
    found = intern(context, "SFI-NEW")
    assert created.items[1] is NIL
    assert found.items == (created.items[0], keyword("INTERNAL"))
    assert created.items[0].package is context.current_package()


def test_gensym_prefix_must_be_a_string():
    assert python_outcome("(gensym 'x)") == ["error", "TYPE-ERROR"]
