"""Equality and type predicates: recorded SBCL cases, and builtin_typep's unknown answers."""

import pytest

from cram_sfi.lisp.data import PackageRegistry, cl_symbol
from cram_sfi.machine.builtins.predicates import builtin_typep, is_eq
from test_builtins_support import Reader, check_case, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("predicates"), ids=lambda case: case.form)
def test_predicate_builtin_agrees_with_sbcl(case):
    check_case(case)


def _type(text):
    return Reader(PackageRegistry()).read(text)


@pytest.mark.parametrize("type_text", ["function", "(satisfies evenp)", "my-struct",
                                       "(or string (satisfies evenp))", "(not my-struct)",
                                       "(and integer my-struct)",
                                       "compiled-function"])
def test_typep_leaves_undecidable_types_to_the_machine(type_text):
    assert builtin_typep(1, _type(type_text)) is None


@pytest.mark.parametrize("type_text", ["(or integer (satisfies evenp))",
                                       "(and string (satisfies evenp))"])
def test_typep_decides_compound_types_when_one_part_suffices(type_text):
    assert builtin_typep(1, _type(type_text)) is (type_text.startswith("(or"))


def test_eq_treats_equal_numbers_as_eq():
    # Documented deviation: EQ is EQL (SBCL may answer NIL for equal bignums).
    assert is_eq(2 ** 100, 2 ** 100)
    assert builtin_typep(1, cl_symbol("FIXNUM")) is True
