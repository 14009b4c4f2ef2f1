"""Floats: their parts (DECODE-FLOAT and friends), SCALE-FLOAT, and rounding to floats
(FFLOOR, FCEILING, FTRUNCATE, FROUND).

Single-floats have 24 significant bits, double-floats 53, both in radix 2; subnormal floats
have fewer (FLOAT-PRECISION), as in SBCL.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from cram_sfi.lisp.data import SingleFloat
from cram_sfi.machine.builtins.numbers import (
    DOUBLE_MANTISSA_BITS,
    SINGLE_MANTISSA_BITS,
    ceiling_pair,
    float_format,
    floor_pair,
    in_format,
    integer_decode,
    require_real,
    round_pair,
    same_format,
    truncate2,
)
from cram_sfi.machine.builtins.registry import Values, builtin, type_error


def require_float(value: object) -> float:
    if not isinstance(value, float):
        raise type_error(value, "FLOAT")
    return value


def float_digits(number: float) -> int:
    return SINGLE_MANTISSA_BITS if type(number) is SingleFloat else DOUBLE_MANTISSA_BITS


def _sign(number: float) -> float:
    """1.0 or -1.0 in the format of `number`, by its sign bit."""
    return same_format(math.copysign(1.0, number), number)


@builtin("FLOAT-RADIX")
def lisp_float_radix(number: object) -> int:
    require_float(number)
    return 2


@builtin("FLOAT-DIGITS")
def lisp_float_digits(number: object) -> int:
    return float_digits(require_float(number))


@builtin("FLOAT-PRECISION")
def lisp_float_precision(number: object) -> int:
    """The significant bits: none for zero, fewer than FLOAT-DIGITS for a subnormal."""
    if require_float(number) == 0:
        return 0
    return abs(integer_decode(number)[0]).bit_length()


@builtin("FLOAT-SIGN")
def lisp_float_sign(number: object, magnitude: object = None) -> float:
    """(float-sign float [float-2]): |float-2| (default 1) with the sign of `float`."""
    require_float(number)
    if magnitude is None:
        return _sign(number)
    signed = math.copysign(require_float(magnitude), number)
    return same_format(signed, 1.0 if float_format(number, magnitude) is float else magnitude)


@builtin("DECODE-FLOAT")
def lisp_decode_float(number: object) -> Values:
    """Significand in [1/2, 1) (0 for zero), exponent and sign, the floats in its format."""
    significand, exponent = math.frexp(abs(require_float(number)))
    return Values((same_format(significand, number), exponent, _sign(number)))


@builtin("INTEGER-DECODE-FLOAT")
def lisp_integer_decode_float(number: object) -> Values:
    mantissa, exponent = integer_decode(require_float(number))
    return Values((abs(mantissa), exponent, -1 if math.copysign(1.0, number) < 0 else 1))


@builtin("SCALE-FLOAT")
def lisp_scale_float(number: object, power: object) -> float:
    require_float(number)
    if type(power) is not int:
        raise type_error(power, "INTEGER")
    try:
        scaled = math.ldexp(number, max(min(power, 1 << 16), -(1 << 16)))
    except OverflowError:
        scaled = math.inf
    return same_format(scaled, number)


# --- rounding to floats -------------------------------------------------------------------------

def _float_rounding(name: str, pair: Callable[[object, object], tuple[int, object]],
                    signed_zero: bool) -> None:
    """F<name>: <name>'s quotient as a float (in the arguments' float format, single for
    rationals) and its remainder. With `signed_zero` a zero float quotient has the sign of
    number/divisor, as SBCL's FFLOOR, FCEILING and FTRUNCATE give it (not FROUND); a zero
    float remainder is +0.0 (number minus quotient)."""
    def apply(number: object, divisor: object = 1) -> Values:
        quotient, remainder = pair(require_real(number), require_real(divisor))
        format_ = float_format(number, divisor)
        result = in_format(quotient, format_ or SingleFloat)
        if format_ is None:
            return Values((result, remainder))
        if signed_zero and quotient == 0 and _negative(number) != _negative(divisor):
            result = same_format(-0.0, result)
        return Values((result, remainder if remainder != 0 else same_format(0.0, remainder)))

    apply.__name__ = f"lisp_f{name.lower()}"
    builtin(f"F{name}")(apply)


def _negative(number: object) -> bool:
    return math.copysign(1.0, number) < 0


for _name, _pair, _signed_zero in (("FLOOR", floor_pair, True), ("CEILING", ceiling_pair, True),
                                   ("TRUNCATE", truncate2, True), ("ROUND", round_pair, False)):
    _float_rounding(_name, _pair, _signed_zero)
