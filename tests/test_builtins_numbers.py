"""Numbers: recorded SBCL cases, and the documented deviations."""

from fractions import Fraction

import pytest

from cram_sfi.lisp.data import SingleFloat, complex_literal
from cram_sfi.machine.builtins.numbers import add2, lisp_add, make_complex, to_single
from test_builtins_support import check_case, comparable, python_outcome, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("numbers"), ids=lambda case: case.form)
def test_number_builtin_agrees_with_sbcl(case):
    check_case(case)


def test_adding_two_fixnums_takes_the_integer_fast_path():
    assert add2(2, 3) == 5 and type(add2(2, 3)) is int


def test_ratio_sum_with_denominator_one_is_an_integer():
    result = lisp_add(Fraction(1, 2), Fraction(1, 2))
    assert result == 1 and type(result) is int


def test_single_float_sum_stays_single():
    assert type(lisp_add(SingleFloat(1.5), 2)) is SingleFloat


def test_fixnum_to_single_rounds_once_to_nearest_even():
    # 2**60 + 2**36 + 1 lies just above a midpoint of singles: rounding through a double
    # would land on the midpoint and go down to 2**60.
    assert to_single(2 ** 60 + 2 ** 36 + 1) == 2 ** 60 + 2 ** 37


def test_bignum_to_single_rounds_through_a_double_like_sbcl():
    assert to_single(2 ** 100 + 2 ** 76 + 1) == 2 ** 100


def test_ratio_to_single_loses_shifted_out_bits_like_sbcl():
    # SBCL 2.2.9 converts 227257161/2 (= 113628580.5) to 113628576.0, not the nearest
    # single 113628584.0.
    assert to_single(Fraction(227257161, 2)) == 113628576.0


def test_an_integer_too_long_for_any_heap_signals_a_storage_condition():
    assert python_outcome("(ash 1 (expt 10 12))") == ["error", "STORAGE-CONDITION"]
    assert python_outcome("(dpb 1 (byte 1 (expt 10 12)) 0)") == ["error", "STORAGE-CONDITION"]


def test_ldb_of_a_huge_byte_of_a_small_positive_integer_is_the_integer():
    assert python_outcome("(ldb (byte (expt 10 12) 0) 5)") == ["values", [["integer", 5]]]


def test_an_exact_power_too_long_for_any_heap_signals_a_storage_condition():
    assert python_outcome("(expt 2 (expt 10 12))") == ["error", "STORAGE-CONDITION"]
    assert python_outcome("(expt 1/3 (- (expt 10 12)))") == ["error", "STORAGE-CONDITION"]


@pytest.mark.parametrize("parts", [(1, 0), (1, 2), (Fraction(1, 2), -3), (SingleFloat(1.5), 0),
                                   (1, SingleFloat(2.0)), (Fraction(1, 4), 2.0),
                                   (SingleFloat(1.0), 2.5)])
def test_complex_literals_read_as_the_arithmetic_builds_complex_numbers(parts):
    literal, built = complex_literal(*parts), make_complex(*parts)
    assert comparable(literal) == comparable(built)
