"""Numbers: recorded SBCL cases, and the documented deviations."""

from fractions import Fraction

import pytest

from cram_sfi.lisp.data import SingleFloat
from cram_sfi.machine.builtins.numbers import add2, lisp_add, to_single
from test_builtins_support import check_case, recorded_cases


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
