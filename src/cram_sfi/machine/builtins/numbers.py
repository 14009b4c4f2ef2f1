"""Numbers: arithmetic with CL float contagion, comparison, rounding, irrational functions.

Integers are `int`, ratios `Fraction`, double-floats `float`, single-floats `SingleFloat`.
Contagion follows SBCL: rational op rational is exact; a rational meeting a float is converted to
that float's format, the way SBCL 2.2.9 converts it (see `to_single`, `to_double`); single
meeting double gives double. Float operations are computed in double precision and rounded to the
result format (the same as computing in single precision for + - * / and sqrt, since a double
holds more than twice a single's digits). Like SBCL by default, overflow, division by zero and
invalid operations signal conditions instead of producing infinities or NaNs.

Complex numbers are `Complex(real, imag)`, built by `make_complex` (a rational complex with a
zero imaginary part is that rational; a float part makes both parts floats of one format).
Arithmetic on them works part by part with the same contagion; the irrational functions compute
on Python complex doubles and round the parts to the result's format. Reals outside a real
function's domain give SBCL's complex results (`(sqrt -4)` is #C(0.0 2.0), `(asin 2)`
#C(1.5707964 -1.3169578)).
"""

from __future__ import annotations

import cmath
import math
import operator
from collections.abc import Callable
from fractions import Fraction
from itertools import pairwise

from cram_sfi.lisp.data import (
    NIL,
    Complex,
    SingleFloat,
    T,
    as_bool,
    cl_symbol,
    lisp_list,
    make_ratio,
)
from cram_sfi.machine.builtins.random_states import RandomState
from cram_sfi.machine.builtins.registry import Builtin, LispError, Values, builtin, type_error

REAL_TYPES = (int, Fraction, float)
NUMBER_TYPES_PYTHON = (int, Fraction, float, Complex)
NON_REAL_NUMBER_TYPES = frozenset({cl_symbol("NUMBER"), cl_symbol("COMPLEX")})
RATIONAL_TYPES = (int, Fraction)
SINGLE_MANTISSA_BITS = 24
DOUBLE_MANTISSA_BITS = 53
SINGLE_LOWEST_EXPONENT = -149   # exponent of the least subnormal single-float
FIXNUM_LIMIT = 1 << 62          # SBCL x86-64: fixnums are 63-bit signed
LOG2_E = 1.4426950408889634
# The modules of the number functions (CONSTANTP counts calls of them on constants as constant).
NUMBER_MODULES = frozenset({__name__, f"{__package__}.bits", f"{__package__}.floats"})


def is_number_builtin(function: Builtin) -> bool:
    return function.function.__module__ in NUMBER_MODULES


# --- checks -------------------------------------------------------------------------------------

def require_number(value: object) -> object:
    if not isinstance(value, NUMBER_TYPES_PYTHON):
        raise type_error(value, "NUMBER")
    return value


def require_real(value: object) -> object:
    if not isinstance(value, REAL_TYPES):
        raise type_error(value, "REAL")
    return value


def require_integer(value: object) -> int:
    if type(value) is not int:
        raise type_error(value, "INTEGER")
    return value


def require_rational(value: object) -> int | Fraction:
    if not isinstance(value, RATIONAL_TYPES):
        raise type_error(value, "RATIONAL")
    return value


def division_by_zero(function_name: str) -> LispError:
    return LispError("DIVISION-BY-ZERO", f"arithmetic error DIVISION-BY-ZERO signalled by "
                                         f"{function_name}")


def zero_divisor_error(dividend: object, in_floats: bool, function_name: str) -> LispError:
    """Dividing by zero; 0/0 in floats is an invalid operation, as SBCL's traps report it."""
    if in_floats and dividend == 0:
        return LispError("FLOATING-POINT-INVALID-OPERATION",
                         f"arithmetic error FLOATING-POINT-INVALID-OPERATION signalled by "
                         f"{function_name}")
    return division_by_zero(function_name)


def overflow() -> LispError:
    return LispError("FLOATING-POINT-OVERFLOW", "arithmetic error FLOATING-POINT-OVERFLOW "
                                                "signalled")


# --- conversions --------------------------------------------------------------------------------

def canonical(value: Fraction) -> int | Fraction:
    """A ratio with denominator 1 is the integer."""
    return value.numerator if value.denominator == 1 else value


def to_double(value: object) -> float:
    """A real as a double-float, converted as SBCL converts it."""
    if type(value) is float:
        return value
    if type(value) is Fraction:
        return _float_from_ratio(value, DOUBLE_MANTISSA_BITS)
    try:
        return float(value)
    except OverflowError:
        raise overflow() from None


def to_single(value: object) -> SingleFloat:
    """A real as a single-float, converted as SBCL converts it: a fixnum is rounded to nearest
    even, a bignum goes through a double-float first (so it may be rounded twice), and a ratio
    goes through SBCL's FLOAT-RATIO (see `_float_from_ratio`)."""
    if type(value) is SingleFloat:
        return value
    if isinstance(value, float):
        return checked_single(value)
    if type(value) is Fraction:
        return checked_single(_float_from_ratio(value, SINGLE_MANTISSA_BITS))
    if -FIXNUM_LIMIT <= value < FIXNUM_LIMIT:
        return SingleFloat(_nearest_single_integer(value))
    return checked_single(to_double(value))


def _nearest_single_integer(value: int) -> int:
    """The integer nearest to `value` that has at most 24 significant bits, ties to even."""
    magnitude = abs(value)
    shift = magnitude.bit_length() - SINGLE_MANTISSA_BITS
    if shift <= 0:
        return value
    quotient, remainder = magnitude >> shift, magnitude & ((1 << shift) - 1)
    half = 1 << (shift - 1)
    if remainder > half or (remainder == half and quotient & 1):
        quotient += 1
    return (quotient << shift) * (1 if value > 0 else -1)


def _float_from_ratio(value: Fraction, digits: int) -> float:
    """SBCL's FLOAT-RATIO: `digits` bits and a guard bit from num/den. When the numerator is
    much longer than the denominator its low bits are shifted away before the division, so a
    result just above a midpoint can be rounded down: SBCL 2.2.9 does this, and so do we."""
    numerator, denominator = abs(value.numerator), value.denominator
    twos = (denominator & -denominator).bit_length() - 1
    denominator >>= twos
    delta = denominator.bit_length() - numerator.bit_length()
    shift = delta + digits + 1
    scaled = numerator << shift if shift >= 0 else numerator >> -shift
    scale = -twos - delta
    while True:
        bits, remainder = divmod(scaled, denominator)
        if bits.bit_length() - digits == 1:
            break
        scaled >>= 1
        scale += 1
    if bits & 1 and (remainder or bits & 2):
        bits += 1
    bits >>= 1
    if bits.bit_length() > digits:
        bits, scale = bits >> 1, scale + 1
    try:
        magnitude = math.ldexp(bits, scale - digits)
    except OverflowError:
        raise overflow() from None
    return magnitude if value > 0 else -magnitude


def checked_double(value: float) -> float:
    if not math.isfinite(value):
        raise overflow()
    return value


def checked_single(value: float) -> SingleFloat:
    single = SingleFloat(value)
    if not math.isfinite(single):
        raise overflow()
    return single


def float_format(a: object, b: object) -> type | None:
    """The float format of a result from `a` and `b`: float, SingleFloat, or None (rational)."""
    if type(a) is float or type(b) is float:
        return float
    if type(a) is SingleFloat or type(b) is SingleFloat:
        return SingleFloat
    return None


def in_format(value: object, format_: type) -> float:
    return to_double(value) if format_ is float else to_single(value)


def finish(value: float, format_: type) -> float:
    """A computed float result rounded to `format_`, overflow signalled."""
    return checked_double(value) if format_ is float else checked_single(value)


def same_format(value: float, like: float) -> float:
    """`value` (a plain float) in the format of the float `like`."""
    return checked_single(value) if type(like) is SingleFloat else checked_double(value)


# --- arithmetic ---------------------------------------------------------------------------------

def _combine(a: object, b: object, operation: Callable[[object, object], object]) -> object:
    """`operation` on two numbers with contagion."""
    require_number(a)
    require_number(b)
    if type(a) is Complex or type(b) is Complex:
        return COMPLEX_OPERATIONS[operation](parts(a), parts(b))
    format_ = float_format(a, b)
    if format_ is None:
        result = operation(a, b)
        return canonical(result) if type(result) is Fraction else result
    return finish(operation(in_format(a, format_), in_format(b, format_)), format_)


def add2(a: object, b: object) -> object:
    if type(a) is int and type(b) is int:
        return a + b
    if type(a) is float and type(b) is float:
        return checked_double(a + b)
    return _combine(a, b, operator.add)


def subtract2(a: object, b: object) -> object:
    if type(a) is int and type(b) is int:
        return a - b
    if type(a) is float and type(b) is float:
        return checked_double(a - b)
    return _combine(a, b, operator.sub)


def multiply2(a: object, b: object) -> object:
    if type(a) is int and type(b) is int:
        return a * b
    if type(a) is float and type(b) is float:
        return checked_double(a * b)
    return _combine(a, b, operator.mul)


def divide2(a: object, b: object) -> object:
    require_number(a)
    require_number(b)
    if b == 0:
        raise zero_divisor_error(a, float_format(a, b) is not None, "/")
    if type(a) is int and type(b) is int:
        return make_ratio(a, b)
    return _combine(a, b, _exact_or_float_divide)


def _exact_or_float_divide(a: object, b: object) -> object:
    return a / b if isinstance(a, float) else Fraction(a) / b


# --- complex numbers ----------------------------------------------------------------------------

def make_complex(real: object, imag: object) -> object:
    """The complex number real + imag i in canonical form."""
    format_ = float_format(real, imag)
    if format_ is None:
        return real if imag == 0 else Complex(real, imag)
    return Complex(in_format(real, format_), in_format(imag, format_))


def parts(number: object) -> tuple[object, object]:
    """(real part, imaginary part); a real's imaginary part is an exact 0."""
    return (number.real, number.imag) if type(number) is Complex else (number, 0)


def _complex_add(x: tuple, y: tuple) -> object:
    return make_complex(add2(x[0], y[0]), add2(x[1], y[1]))


def _complex_subtract(x: tuple, y: tuple) -> object:
    return make_complex(subtract2(x[0], y[0]), subtract2(x[1], y[1]))


def _complex_multiply(x: tuple, y: tuple) -> object:
    (a, b), (c, d) = x, y
    return make_complex(subtract2(multiply2(a, c), multiply2(b, d)),
                        add2(multiply2(a, d), multiply2(b, c)))


def _complex_divide(x: tuple, y: tuple) -> object:
    (a, b), (c, d) = x, y
    if c == 0 and d == 0:
        raise zero_divisor_error(0, float_format(c, d) is not None, "/")
    if d == 0:
        return make_complex(divide2(a, c), divide2(b, c))
    denominator = add2(multiply2(c, c), multiply2(d, d))
    return make_complex(divide2(add2(multiply2(a, c), multiply2(b, d)), denominator),
                        divide2(subtract2(multiply2(b, c), multiply2(a, d)), denominator))


COMPLEX_OPERATIONS = {operator.add: _complex_add, operator.sub: _complex_subtract,
                      operator.mul: _complex_multiply, _exact_or_float_divide: _complex_divide}


def complex_format(number: object) -> type:
    """The float format of a float result from `number`: double if it has a double part."""
    return float if float in map(type, parts(number)) else SingleFloat


def to_python_complex(number: object) -> complex:
    real, imag = parts(number)
    return complex(to_double(real), to_double(imag))


def from_python_complex(value: complex, format_: type) -> Complex:
    """A computed complex result with its parts rounded to `format_` (always a complex)."""
    return Complex(finish(value.real, format_), finish(value.imag, format_))


def number_type_of(value: object) -> object | None:
    """TYPE-OF of a complex number or a random state as SBCL answers it, e.g.
    (COMPLEX (INTEGER 1 2)) for #C(1 2); None for other values."""
    if type(value) is RandomState:
        return cl_symbol("RANDOM-STATE")
    if type(value) is not Complex:
        return None
    part_types = {int: "INTEGER", Fraction: "RATIONAL", SingleFloat: "SINGLE-FLOAT",
                  float: "DOUBLE-FLOAT"}
    kind = part_types[type(value.real)] if type(value.real) is type(value.imag) \
        else "RATIONAL"
    low, high = sorted((value.real, value.imag))
    return lisp_list([cl_symbol("COMPLEX"), lisp_list([cl_symbol(kind), low, high])])


@builtin("COMPLEX")
def lisp_complex(real: object, imag: object = 0) -> object:
    return make_complex(require_real(real), require_real(imag))


@builtin("COMPLEXP")
def complexp(value: object) -> object:
    return as_bool(type(value) is Complex)


@builtin("REALPART")
def lisp_realpart(number: object) -> object:
    return parts(require_number(number))[0]


@builtin("IMAGPART")
def lisp_imagpart(number: object) -> object:
    """A real's imaginary part is (* 0 real): 0, or a zero of its float format."""
    if type(require_number(number)) is Complex:
        return number.imag
    return multiply2(0, number)


@builtin("CONJUGATE")
def lisp_conjugate(number: object) -> object:
    if type(require_number(number)) is Complex:
        return Complex(number.real, negate(number.imag))
    return number


@builtin("PHASE")
def lisp_phase(number: object) -> float:
    """The angle of `number`: (atan imagpart realpart); pi for a negative real, else 0."""
    if type(require_number(number)) is Complex:
        return lisp_atan(number.imag, number.real)
    angle = math.pi if number < 0 else 0.0
    return finish(angle, float if type(number) is float else SingleFloat)


@builtin("CIS")
def lisp_cis(radians: object) -> Complex:
    require_real(radians)
    format_ = float if type(radians) is float else SingleFloat
    angle = to_double(radians)
    return Complex(finish(math.cos(angle), format_), finish(math.sin(angle), format_))


@builtin("UPGRADED-COMPLEX-PART-TYPE")
def upgraded_complex_part_type(typespec: object, environment: object = NIL) -> object:
    """SBCL keeps every real type as it is (so does this: it does not canonicalise them)."""
    if typespec in NON_REAL_NUMBER_TYPES:
        raise LispError("SIMPLE-ERROR", f"{typespec.name} is not a subtype of REAL")
    return typespec


@builtin("+")
def lisp_add(*numbers: object) -> object:
    if len(numbers) == 2:
        return add2(numbers[0], numbers[1])
    return _fold(numbers, add2, 0)


@builtin("*")
def lisp_multiply(*numbers: object) -> object:
    if len(numbers) == 2:
        return multiply2(numbers[0], numbers[1])
    return _fold(numbers, multiply2, 1)


def _fold(numbers: tuple[object, ...], operation: Callable, identity: int) -> object:
    if not numbers:
        return identity
    result = require_number(numbers[0])
    for number in numbers[1:]:
        result = operation(result, number)
    return result


@builtin("-")
def lisp_subtract(number: object, *more: object) -> object:
    """(- number) negates; (- a b ...) subtracts from left to right."""
    if len(more) == 1:
        return subtract2(number, more[0])
    if not more:
        return negate(number)
    return _fold((number, *more), subtract2, 0)


@builtin("/")
def lisp_divide(number: object, *more: object) -> object:
    """(/ number) is the reciprocal; (/ a b ...) divides from left to right."""
    if not more:
        return divide2(1, number)
    return _fold((number, *more), divide2, 1)


def negate(number: object) -> object:
    require_number(number)
    if type(number) is SingleFloat:
        return SingleFloat(-number)
    if type(number) is Complex:
        return Complex(negate(number.real), negate(number.imag))
    return -number


@builtin("1+")
def one_plus(number: object) -> object:
    return add2(number, 1)


@builtin("1-")
def one_minus(number: object) -> object:
    return subtract2(number, 1)


@builtin("ABS")
def lisp_abs(number: object) -> object:
    require_number(number)
    if type(number) is SingleFloat:
        return SingleFloat(abs(number))
    if type(number) is Complex:
        return finish(abs(to_python_complex(number)), complex_format(number))
    return abs(number)


# --- comparison ---------------------------------------------------------------------------------

def _compare_chain(numbers: tuple[object, ...], test: Callable, check: Callable) -> object:
    for number in numbers:
        check(number)
    return as_bool(all(test(a, b) for a, b in pairwise(numbers)))


def number_equal(a: object, b: object) -> bool:
    """=: complex numbers part by part (#C(1.0 0.0) = 1)."""
    if type(a) is Complex or type(b) is Complex:
        return parts(a)[0] == parts(b)[0] and parts(a)[1] == parts(b)[1]
    return a == b


@builtin("=")
def lisp_num_equal(number: object, *more: object) -> object:
    if len(more) == 1 and type(number) is int and type(more[0]) is int:
        return T if number == more[0] else NIL
    return _compare_chain((number, *more), number_equal, require_number)


@builtin("/=")
def lisp_num_not_equal(number: object, *more: object) -> object:
    numbers = (number, *more)
    for each in numbers:
        require_number(each)
    distinct = all(not number_equal(a, b) for index, a in enumerate(numbers)
                   for b in numbers[index + 1:])
    return as_bool(distinct)


def _define_order(name: str, test: Callable[[object, object], bool]) -> None:
    def compare(number: object, *more: object) -> object:
        if len(more) == 1 and type(number) is int and type(more[0]) is int:
            return T if test(number, more[0]) else NIL
        return _compare_chain((number, *more), test, require_real)

    compare.__name__ = f"lisp_{test.__name__}"
    builtin(name)(compare)


for _name, _test in (("<", operator.lt), (">", operator.gt), ("<=", operator.le),
                     (">=", operator.ge)):
    _define_order(_name, _test)


@builtin("MAX")
def lisp_max(number: object, *more: object) -> object:
    """The first of the greatest arguments, unconverted (as SBCL returns it)."""
    result = require_real(number)
    for each in more:
        if require_real(each) > result:
            result = each
    return result


@builtin("MIN")
def lisp_min(number: object, *more: object) -> object:
    result = require_real(number)
    for each in more:
        if require_real(each) < result:
            result = each
    return result


# --- predicates ---------------------------------------------------------------------------------

@builtin("NUMBERP")
def numberp(value: object) -> object:
    return as_bool(isinstance(value, NUMBER_TYPES_PYTHON))


@builtin("REALP")
def realp(value: object) -> object:
    return as_bool(isinstance(value, REAL_TYPES))


@builtin("RATIONALP")
def rationalp(value: object) -> object:
    return as_bool(isinstance(value, RATIONAL_TYPES))


@builtin("INTEGERP")
def integerp(value: object) -> object:
    return as_bool(type(value) is int)


@builtin("FLOATP")
def floatp(value: object) -> object:
    return as_bool(isinstance(value, float))


@builtin("ZEROP")
def zerop(number: object) -> object:
    return as_bool(number_equal(require_number(number), 0))


@builtin("PLUSP")
def plusp(number: object) -> object:
    return as_bool(require_real(number) > 0)


@builtin("MINUSP")
def minusp(number: object) -> object:
    return as_bool(require_real(number) < 0)


@builtin("EVENP")
def evenp(number: object) -> object:
    return as_bool(require_integer(number) % 2 == 0)


@builtin("ODDP")
def oddp(number: object) -> object:
    return as_bool(require_integer(number) % 2 == 1)


# --- rounding -----------------------------------------------------------------------------------

def truncate2(number: object, divisor: object) -> tuple[int, object]:
    """Quotient rounded toward zero and remainder, with SBCL's float steps."""
    require_real(number)
    require_real(divisor)
    format_ = float_format(number, divisor)
    if format_ is None:
        if divisor == 0:
            raise division_by_zero("TRUNCATE")
        quotient, remainder = divmod(number, divisor)
        if remainder != 0 and (number < 0) != (divisor < 0):
            quotient, remainder = quotient + 1, remainder - divisor
        return int(quotient), _canonical_rational(remainder)
    if type(divisor) is int and divisor == 1:
        quotient = math.trunc(number)
        return quotient, same_format(number - quotient, number)
    return _float_truncate(in_format(number, format_), in_format(divisor, format_), format_)


def _canonical_rational(value: int | Fraction) -> int | Fraction:
    return canonical(value) if type(value) is Fraction else value


def _float_truncate(number: float, divisor: float, format_: type) -> tuple[int, float]:
    """SBCL: q = (truncate (/ n d)), r = (- n (* (float q) d)), each step in `format_`."""
    if divisor == 0:
        raise zero_divisor_error(number, True, "TRUNCATE")
    quotient = math.trunc(finish(number / divisor, format_))
    product = finish(in_format(quotient, format_) * divisor, format_)
    return quotient, finish(number - product, format_)


def floor_pair(number: object, divisor: object) -> tuple[int, object]:
    quotient, remainder = truncate2(number, divisor)
    if remainder != 0 and (number > 0 if divisor < 0 else number < 0):
        return quotient - 1, add2(remainder, divisor)
    return quotient, remainder


def ceiling_pair(number: object, divisor: object) -> tuple[int, object]:
    quotient, remainder = truncate2(number, divisor)
    if remainder != 0 and (number < 0 if divisor < 0 else number > 0):
        return quotient + 1, subtract2(remainder, divisor)
    return quotient, remainder


def round_pair(number: object, divisor: object) -> tuple[int, object]:
    """Round to nearest, ties to even, as SBCL computes it."""
    if type(divisor) is int and divisor == 1 and isinstance(require_real(number), float):
        quotient = round(number)
        return quotient, same_format(number - quotient, number)
    quotient, remainder = truncate2(number, divisor)
    if remainder == 0:
        return quotient, remainder
    threshold = divide2(lisp_abs(divisor), 2)
    if remainder > threshold or (remainder == threshold and quotient % 2):
        step = -1 if divisor < 0 else 1
    elif remainder < -threshold or (remainder == -threshold and quotient % 2):
        step = 1 if divisor < 0 else -1
    else:
        return quotient, remainder
    return quotient + step, subtract2(remainder, multiply2(step, divisor))


@builtin("TRUNCATE")
def lisp_truncate(number: object, divisor: object = 1) -> Values:
    return Values(truncate2(number, divisor))


@builtin("FLOOR")
def lisp_floor(number: object, divisor: object = 1) -> Values:
    return Values(floor_pair(number, divisor))


@builtin("CEILING")
def lisp_ceiling(number: object, divisor: object = 1) -> Values:
    return Values(ceiling_pair(number, divisor))


@builtin("ROUND")
def lisp_round(number: object, divisor: object = 1) -> Values:
    return Values(round_pair(number, divisor))


@builtin("MOD")
def lisp_mod(number: object, divisor: object) -> object:
    return floor_pair(number, divisor)[1]


@builtin("REM")
def lisp_rem(number: object, divisor: object) -> object:
    return truncate2(number, divisor)[1]


# --- integers -----------------------------------------------------------------------------------

@builtin("GCD")
def lisp_gcd(*integers: object) -> int:
    return math.gcd(*(require_integer(each) for each in integers))


@builtin("LCM")
def lisp_lcm(*integers: object) -> int:
    return math.lcm(*(require_integer(each) for each in integers))


@builtin("ISQRT")
def lisp_isqrt(integer: object) -> int:
    if type(integer) is not int or integer < 0:
        raise type_error(integer, "UNSIGNED-BYTE")
    return math.isqrt(integer)


@builtin("SIGNUM")
def lisp_signum(number: object) -> object:
    require_number(number)
    if type(number) is Complex:
        return divide2(number, lisp_abs(number))
    if isinstance(number, float):
        return number if number == 0 else same_format(math.copysign(1.0, number), number)
    return (number > 0) - (number < 0)


@builtin("NUMERATOR")
def lisp_numerator(rational: object) -> int:
    return require_rational(rational).numerator


@builtin("DENOMINATOR")
def lisp_denominator(rational: object) -> int:
    return require_rational(rational).denominator


# --- float and rational conversion --------------------------------------------------------------

@builtin("FLOAT")
def lisp_float(number: object, prototype: object = None) -> float:
    require_real(number)
    if prototype is None:
        return number if isinstance(number, float) else to_single(number)
    if not isinstance(prototype, float):
        raise type_error(prototype, "FLOAT")
    return in_format(number, type(prototype))


@builtin("RATIONAL")
def lisp_rational(number: object) -> int | Fraction:
    if isinstance(require_real(number), float):
        return canonical(Fraction(number))
    return number


@builtin("RATIONALIZE")
def lisp_rationalize(number: object) -> int | Fraction:
    """The simplest rational that reads back as the same float (SBCL's interval)."""
    if not isinstance(require_real(number), float):
        return number
    mantissa, exponent = integer_decode(number)
    if mantissa == 0 or exponent >= 0:
        return int(number)
    scale = 1 << (1 - exponent)
    simplest = _simplest_between(Fraction(2 * abs(mantissa) - 1, scale),
                                 Fraction(2 * abs(mantissa) + 1, scale))
    return canonical(simplest if mantissa > 0 else -simplest)


def integer_decode(number: float) -> tuple[int, int]:
    """Signed integer mantissa and exponent, with the format's precision (INTEGER-DECODE-FLOAT)."""
    if number == 0:
        return 0, 0
    single = type(number) is SingleFloat
    precision, lowest = (SINGLE_MANTISSA_BITS, SINGLE_LOWEST_EXPONENT) if single \
        else (DOUBLE_MANTISSA_BITS, -1074)
    exponent = max(math.frexp(number)[1] - precision, lowest)
    return int(math.ldexp(number, -exponent)), exponent


def _simplest_between(low: Fraction, high: Fraction) -> Fraction:
    """The rational with the smallest denominator strictly between 0 < low < high."""
    ceiling = math.ceil(low)
    if ceiling < high:
        return Fraction(ceiling)
    whole = ceiling - 1
    return whole + 1 / _simplest_between(1 / (high - whole), 1 / (low - whole))


# --- irrational functions -----------------------------------------------------------------------

def _real_function(function: Callable[[float], float], number: object,
                   complex_function: Callable[[complex], complex] | None = None) -> object:
    """SBCL's pattern: computed on a double; the result is single unless the argument was a
    double (a rational argument is converted straight to double, as SBCL 2.2.9 does). A
    complex argument goes to `complex_function`."""
    require_number(number)
    if type(number) is Complex:
        return _complex_function(complex_function, number)
    try:
        result = function(to_double(number))
    except OverflowError:
        raise overflow() from None
    return checked_double(result) if type(number) is float else checked_single(result)


def _complex_function(function: Callable[[complex], complex], number: Complex) -> Complex:
    try:
        result = function(to_python_complex(number))
    except (OverflowError, ValueError):
        raise overflow() from None
    return from_python_complex(result, complex_format(number))


def _complex_result(real: float, imag: float, like: object) -> Complex:
    """A complex result of a real function of `like` (double parts if it is a double)."""
    format_ = float if type(like) is float else SingleFloat
    return Complex(finish(real, format_), finish(imag, format_))


def _define_function(name: str, function: Callable[[float], float],
                     complex_function: Callable[[complex], complex]) -> None:
    def apply(number: object) -> object:
        return _real_function(function, number, complex_function)

    apply.__name__ = f"lisp_{name.lower()}"
    builtin(name)(apply)


for _name, _function, _complex in (("EXP", math.exp, cmath.exp), ("SIN", math.sin, cmath.sin),
                                   ("COS", math.cos, cmath.cos), ("TAN", math.tan, cmath.tan),
                                   ("SINH", math.sinh, cmath.sinh),
                                   ("COSH", math.cosh, cmath.cosh),
                                   ("TANH", math.tanh, cmath.tanh),
                                   ("ASINH", math.asinh, cmath.asinh)):
    _define_function(_name, _function, _complex)


@builtin("ASIN")
def lisp_asin(number: object) -> object:
    """Beyond [-1, 1]: pi/2 - i acosh(x), and its mirror image below -1 (CL's branch cuts)."""
    if type(number) is not Complex and not -1 <= require_real(number) <= 1:
        magnitude = math.acosh(abs(to_double(number)))
        sign = 1 if number > 0 else -1
        return _complex_result(sign * math.pi / 2, -sign * magnitude, number)
    return _real_function(math.asin, number, cmath.asin)


@builtin("ACOS")
def lisp_acos(number: object) -> object:
    """Beyond [-1, 1]: i acosh(x) above 1, pi - i acosh(-x) below -1."""
    if type(number) is not Complex and not -1 <= require_real(number) <= 1:
        magnitude = math.acosh(abs(to_double(number)))
        if number > 0:
            return _complex_result(0.0, magnitude, number)
        return _complex_result(math.pi, -magnitude, number)
    return _real_function(math.acos, number, cmath.acos)


@builtin("ACOSH")
def lisp_acosh(number: object) -> object:
    """Below 1: i acos(x) down to -1, acosh(-x) + i pi below."""
    if type(number) is not Complex and require_real(number) < 1:
        value = to_double(number)
        if value >= -1:
            return _complex_result(0.0, math.acos(value), number)
        return _complex_result(math.acosh(-value), math.pi, number)
    return _real_function(math.acosh, number, cmath.acosh)


@builtin("ATANH")
def lisp_atanh(number: object) -> object:
    """Beyond [-1, 1]: atanh(1/x) + i pi/2; at 1 and -1 a division by zero."""
    if type(number) is not Complex and not -1 < require_real(number) < 1:
        if abs(number) == 1:
            raise division_by_zero("ATANH")
        value = to_double(number)
        return _complex_result(math.atanh(1 / value), math.pi / 2, number)
    return _real_function(math.atanh, number, cmath.atanh)


@builtin("ATAN")
def lisp_atan(y: object, x: object = None) -> object:
    if x is None:
        return _real_function(math.atan, y, cmath.atan)
    require_real(y)
    require_real(x)
    result = math.atan2(to_double(y), to_double(x))
    return result if float_format(y, x) is float else SingleFloat(result)


@builtin("SQRT")
def lisp_sqrt(number: object) -> object:
    if type(require_number(number)) is Complex:
        return _complex_function(cmath.sqrt, number)
    if number < 0:
        return _complex_result(0.0, math.sqrt(-to_double(number)), number)
    if isinstance(number, float):
        return same_format(math.sqrt(number), number)
    return checked_single(math.sqrt(to_double(number)))


@builtin("LOG")
def lisp_log(number: object, base: object = None) -> object:
    require_number(number)
    if base is None:
        return _log1(number)
    require_number(base)
    if number_equal(base, 0):
        return 0.0 if float_format(number, base) is float else SingleFloat(0.0)
    if number_equal(number, 0):
        raise division_by_zero("LOG")
    if type(number) is Complex or type(base) is Complex or number < 0 or base < 0:
        return divide2(_log1(number), _log1(base))
    return _log_in_base(number, base)


def _log1(number: object) -> object:
    """The natural logarithm; of a negative real, log|x| + i pi."""
    if type(number) is Complex:
        return _complex_function(cmath.log, number)
    if number == 0:
        raise division_by_zero("LOG")
    if number < 0:
        magnitude = _log1(negate(number))
        return Complex(magnitude, same_format(math.pi, magnitude))
    if isinstance(number, float):
        return same_format(math.log(number), number)
    if type(number) is Fraction and Fraction(3, 4) <= number <= Fraction(5, 4):
        return checked_single(math.log1p(to_double(number - 1)))
    return checked_single(_rational_log2(number) / LOG2_E)


def _log_in_base(number: object, base: object) -> float:
    """(log number base) for positive reals, by SBCL's argument-type cases."""
    number_is_rational = isinstance(number, RATIONAL_TYPES)
    if number_is_rational and isinstance(base, RATIONAL_TYPES):
        return checked_single(_quotient(_rational_log2(number), _rational_log2(base)))
    if number_is_rational:
        return same_format(_quotient(_rational_log2(number), math.log2(base)), base)
    if isinstance(base, RATIONAL_TYPES):
        return same_format(_quotient(math.log2(number), _rational_log2(base)), number)
    return divide2(_log1(number), _log1(base))


def _quotient(dividend: float, divisor: float) -> float:
    if divisor == 0:
        raise division_by_zero("LOG")
    return dividend / divisor


def _rational_log2(value: int | Fraction) -> float:
    if type(value) is Fraction:
        return _integer_log2(value.numerator) - _integer_log2(value.denominator)
    return _integer_log2(value)


def _integer_log2(value: int) -> float:
    """log2 of a positive integer, from its leading 53 bits when it is too big for a double."""
    length = value.bit_length()
    if length < 53:
        return math.log2(value)
    leading = value >> (length - 53)
    return length + math.log2(math.ldexp(leading, -53))


@builtin("EXPT")
def lisp_expt(base: object, power: object) -> object:
    require_number(base)
    require_number(power)
    if number_equal(power, 0):
        if number_equal(base, 0) and isinstance(parts(power)[0], float):
            raise LispError("ARITHMETIC-ERROR", f"(EXPT {base} {power}): argument out of domain")
        return add2(multiply2(base, power), 1)
    if type(power) is int and isinstance(base, RATIONAL_TYPES):
        return _exact_expt(base, power)
    if type(power) is int and type(base) is Complex and isinstance(base.real, RATIONAL_TYPES):
        return _complex_integer_expt(base, power)
    if base == 0 and type(base) is int and parts(power)[0] > 0:
        return 0
    if type(base) is Complex or type(power) is Complex:
        return _complex_expt(base, power)
    return _float_expt(to_double(base), to_double(power), _expt_format(base, power))


def _complex_integer_expt(base: Complex, power: int) -> object:
    """Exactly, by repeated squaring (a float complex goes through exp and log, as in SBCL)."""
    if power < 0:
        return divide2(1, _complex_integer_expt(base, -power))
    result: object = 1
    while power:
        if power & 1:
            result = multiply2(result, base)
        base, power = multiply2(base, base), power >> 1
    return result


def _complex_expt(base: object, power: object) -> Complex:
    """exp(power log base)."""
    format_ = float if float in (*map(type, parts(base)), *map(type, parts(power))) \
        else SingleFloat
    if number_equal(base, 0):
        return from_python_complex(0j, format_)
    try:
        result = cmath.exp(to_python_complex(power) * cmath.log(to_python_complex(base)))
    except OverflowError:
        raise overflow() from None
    return from_python_complex(result, format_)


def _exact_expt(base: int | Fraction, power: int) -> int | Fraction:
    if base == 0 and power < 0:
        raise division_by_zero("EXPT")
    if type(base) is int and power >= 0:
        return base ** power
    return canonical(Fraction(base) ** power)


def _expt_format(base: object, power: object) -> type:
    if type(power) is float or type(base) is float:
        return float
    return SingleFloat


def _float_expt(x: float, y: float, format_: type) -> float:
    """SBCL's REAL-EXPT: pow on doubles, with the signs of negative bases worked out first."""
    odd_integer_power = y.is_integer() and abs(y) < 2 ** 53 and int(y) % 2 == 1
    if x < 0 or math.copysign(1.0, x) < 0:
        if not y.is_integer():
            return from_python_complex(cmath.exp(y * cmath.log(x)), format_)
        magnitude = _float_expt(-x, y, format_)
        return negate(magnitude) if odd_integer_power else magnitude
    if x == 0:
        if y < 0:
            raise division_by_zero("EXPT")
        return finish(0.0, format_)
    try:
        return finish(math.pow(x, y), format_)
    except OverflowError:
        raise overflow() from None
