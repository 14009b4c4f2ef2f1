"""Property-based tests: random arithmetic and equality compared with SBCL in one batch per
example, and algebraic properties of EQUAL and EQUALP."""

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cram_sfi.lisp.data import Char, Cons, LispVector, PackageRegistry, SingleFloat, Symbol
from cram_sfi.machine.builtins.lists import copy_tree
from cram_sfi.machine.builtins.predicates import is_equal, is_equalp
from test_builtins_support import (
    SBCL,
    Reader,
    needs_sbcl,
    outcomes_agree,
    python_outcome,
    sbcl_outcomes,
)

BATCH = settings(max_examples=8, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

integers = st.one_of(st.integers(-20, 20), st.integers(-10 ** 30, 10 ** 30))
ratios = st.builds(Fraction, st.integers(-10 ** 12, 10 ** 12), st.integers(1, 10 ** 12)) \
    .map(lambda value: value.numerator if value.denominator == 1 else value)
# Subnormal inputs are left out: SBCL 2.2.9 reads some subnormal literals one ulp off.
singles = st.floats(width=32, allow_nan=False, allow_infinity=False,
                    allow_subnormal=False).map(SingleFloat)
doubles = st.floats(allow_nan=False, allow_infinity=False, allow_subnormal=False)
reals = st.one_of(integers, ratios, singles, doubles)


def lisp_text(value: object) -> str:
    """Lisp source text that SBCL reads back as exactly `value`."""
    if isinstance(value, float):
        return _float_text(value)
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, Char):
        return f"#\\{value.char}"
    if isinstance(value, Symbol):
        return (":" if value.is_keyword else "") + value.name
    if isinstance(value, LispVector):
        return "#(" + " ".join(map(lisp_text, value.items)) + ")"
    return _cons_text(value)


def _float_text(value: float) -> str:
    marker = "f" if type(value) is SingleFloat else "d"
    mantissa, _, exponent = repr(float(value)).partition("e")
    return f"{mantissa}{marker}{int(exponent or 0)}"


def _cons_text(value: Cons) -> str:
    parts = []
    while isinstance(value, Cons):
        parts.append(lisp_text(value.car))
        value = value.cdr
    tail = "" if isinstance(value, Symbol) and value.name == "NIL" else f" . {lisp_text(value)}"
    return "(" + " ".join(parts) + tail + ")"


def _assert_same_as_sbcl(forms: list[str]) -> None:
    for form, expected in zip(forms, sbcl_outcomes(forms), strict=True):
        actual = python_outcome(form)
        assert outcomes_agree(actual, expected), f"{form}\n  cram-sfi: {actual}\n  SBCL: {expected}"


# --- arithmetic ---------------------------------------------------------------------------------

operations = st.sampled_from(["+", "-", "*", "/", "floor", "round", "truncate", "ceiling", "<",
                              "="])
calls = st.tuples(operations, reals, reals)


@pytest.mark.skipif(SBCL is None, reason=needs_sbcl)
@BATCH
@given(st.lists(calls, min_size=80, max_size=80))
def test_random_arithmetic_agrees_with_sbcl(batch):
    _assert_same_as_sbcl([f"({name} {lisp_text(a)} {lisp_text(b)})" for name, a, b in batch])


@pytest.mark.skipif(SBCL is None, reason=needs_sbcl)
@BATCH
@given(st.lists(st.tuples(st.sampled_from(["floor", "round", "float", "rationalize", "abs",
                                           "1+", "sqrt", "exp", "sin"]), reals),
                min_size=80, max_size=80))
def test_random_unary_numeric_functions_agree_with_sbcl(batch):
    forms = [f"({name} {lisp_text(value)})" for name, value in batch
             if not (name == "sqrt" and value < 0)]
    _assert_same_as_sbcl(forms)


# --- equality -----------------------------------------------------------------------------------

_registry = PackageRegistry()
leaves = st.one_of(st.integers(-3, 3), st.sampled_from([Fraction(1, 2), Fraction(-3, 4)]),
                   st.sampled_from([SingleFloat(0.5), SingleFloat(1.0), SingleFloat(-0.0)]),
                   st.sampled_from([0.5, 1.0, 0.0]),
                   st.sampled_from("aAbB").map(lambda char: Char(ord(char))),
                   st.text("aAbB", max_size=3),
                   st.sampled_from(["A", "B", ":K", "NIL"]).map(
                       lambda name: Reader(_registry).read(name)))
data = st.recursive(leaves, lambda children: st.one_of(
    st.lists(children, max_size=3).map(lambda items: Reader(_registry).read(
        "(" + " ".join(map(lisp_text, items)) + ")")),
    st.tuples(children, children).map(lambda pair: Cons(*pair)),
    st.lists(children, max_size=3).map(LispVector)), max_leaves=8)


def variant(value: object, how: str) -> object:
    """A structural copy of `value`, with case or number types changed by `how`."""
    if isinstance(value, Cons):
        return Cons(variant(value.car, how), variant(value.cdr, how))
    if isinstance(value, LispVector):
        return LispVector(variant(item, how) for item in value.items)
    if how == "upcase" and isinstance(value, str):
        return value.upper()
    if how == "upcase" and isinstance(value, Char):
        return Char(ord(value.char.upper()))
    if how == "float" and type(value) is int:
        return SingleFloat(value)
    return value


pairs = st.one_of(st.tuples(data, data),
                  st.builds(lambda value, how: (value, variant(value, how)), data,
                            st.sampled_from(["same", "upcase", "float"])))


@pytest.mark.skipif(SBCL is None, reason=needs_sbcl)
@BATCH
@given(st.lists(pairs, min_size=80, max_size=80))
def test_random_equal_and_equalp_agree_with_sbcl(batch):
    _assert_same_as_sbcl([f"(list (equal '{lisp_text(a)} '{lisp_text(b)}) "
                          f"(equalp '{lisp_text(a)} '{lisp_text(b)}))" for a, b in batch])


@given(data)
def test_a_tree_is_equal_to_its_copy(value):
    assert is_equal(value, copy_tree(value))


@given(pairs)
def test_equal_implies_equalp(pair):
    a, b = pair
    assert not is_equal(a, b) or is_equalp(a, b)


@given(pairs)
def test_equalp_is_symmetric(pair):
    a, b = pair
    assert is_equalp(a, b) == is_equalp(b, a)
