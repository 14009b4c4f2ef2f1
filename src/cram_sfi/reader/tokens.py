"""What a token means: numbers (CLHS 2.3.1, in any *read-base*) and the readtable case."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from fractions import Fraction

from cram_sfi.lisp.data import SingleFloat, make_ratio
from cram_sfi.reader.readtable import ReadtableCase

NUMBER_START = frozenset("0123456789+-.")

_NUMBER = re.compile(
    r"""(?P<integer>[+-]?[0-9]+)\.?
      | (?P<numerator>[+-]?[0-9]+)/(?P<denominator>[0-9]+)
      | (?P<float>[+-]?(?:[0-9]*\.[0-9]+(?:(?P<marker1>[esfdlESFDL])[+-]?[0-9]+)?
                        |[0-9]+(?:\.[0-9]*)?(?P<marker2>[esfdlESFDL])[+-]?[0-9]+))""",
    re.VERBOSE,
)
_DOUBLE_MARKERS = frozenset("dDlL")



class TokenError(Exception):
    """A token with number syntax that denotes no number (`1/0`, `1e999`)."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


_DECIMAL_INTEGER = re.compile(r"[+-]?[0-9]+\.")
_DIGIT_CHARS = "0123456789abcdefghijklmnopqrstuvwxyz"
_LONG = 4000  # digits: Python refuses to convert more than 4300 decimal digits at once


def parse_number(token: str, base: int = 10,
                 double_floats: bool = False) -> int | Fraction | float | None:
    """The number `token` denotes in read base `base`, or None when it is not number syntax.
    `double_floats`: *read-default-float-format* is double-float (else single-float)."""
    if base != 10:
        rational = _rational_in_base(token, base)
        if rational is not None:
            return rational
    match = _NUMBER.fullmatch(token)
    if match is None or (base != 10 and match["float"] is None):
        return None  # in another base, only floats are decimal (and integers with a point)
    if match["integer"] is not None:
        return integer(match["integer"], 10)
    if match["numerator"] is not None:
        return _ratio(integer(match["numerator"], 10), integer(match["denominator"], 10), token)
    return _float(token, match["marker1"] or match["marker2"], double_floats)


def _rational_in_base(token: str, base: int) -> int | Fraction | None:
    if _DECIMAL_INTEGER.fullmatch(token):
        return integer(token[:-1], 10)
    digits = _DIGIT_CHARS[:base]
    numerator, slash, denominator = token.partition("/")
    unsigned = numerator[1:] if numerator[:1] in ("+", "-") else numerator
    if not _all_digits(unsigned, digits):
        return None
    if not slash:
        return integer(numerator, base)
    if not _all_digits(denominator, digits):
        return None
    return _ratio(integer(numerator, base), integer(denominator, base), token)


def _all_digits(text: str, digits: str) -> bool:
    return bool(text) and all(char in digits for char in text.lower())


def integer(text: str, base: int) -> int:
    """`int(text, base)`, also for more digits than Python converts in one go."""
    if len(text) <= _LONG:
        return int(text, base)
    sign, digits = (-1, text[1:]) if text[0] == "-" else (1, text.lstrip("+"))
    return sign * _long_integer(digits, base)


def _long_integer(digits: str, base: int) -> int:
    if len(digits) <= _LONG:
        return int(digits, base)
    low = len(digits) // 2
    return _long_integer(digits[:-low], base) * base ** low + _long_integer(digits[-low:], base)


def _ratio(numerator: int, denominator: int, token: str) -> int | Fraction:
    if denominator == 0:
        raise TokenError(f"division by zero in the ratio {token}: expected a non-zero denominator")
    return make_ratio(numerator, denominator)


def _float(token: str, marker: str | None, double_floats: bool) -> float:
    text = token if marker is None else token.replace(marker, "e")
    double = marker in _DOUBLE_MARKERS or (double_floats and marker in (None, "e", "E"))
    value = float(text) if double else SingleFloat(float(text))
    if math.isinf(value):
        kind = "double-float" if double else "single-float"
        raise TokenError(f"the float {token} is too large for a {kind}")
    return value


def parse_radix_rational(token: str, radix: int) -> int | Fraction:
    """The rational `token` denotes in `radix` (for `#x`, `#b`, `#o`, `#nR`)."""
    digits = _DIGIT_CHARS[:radix]
    numerator, slash, denominator = token.partition("/")
    unsigned = numerator[1:] if numerator[:1] in ("+", "-") else numerator
    if not _all_digits(unsigned, digits) or (slash and not _all_digits(denominator, digits)):
        shown = digits if radix <= 10 else f"0-9 and a-{digits[-1]}"
        raise TokenError(f"{token!r} is not a rational in base {radix}: expected digits {shown}")
    numerator, _, denominator = token.partition("/")
    if not denominator:
        return integer(numerator, radix)
    return _ratio(integer(numerator, radix), integer(denominator, radix), token)


def fold_case(token: str) -> str:
    """`token` upcased character by character (a character whose upper case is longer stays)."""
    folded = token.upper()
    if len(folded) == len(token):
        return folded
    return "".join(fold_char(char) for char in token)


def fold_char(char: str) -> str:
    upper = char.upper()
    return upper if len(upper) == 1 else char


def fold_downcase(token: str) -> str:
    folded = token.lower()
    if len(folded) == len(token):
        return folded
    return "".join(down if len(down := char.lower()) == 1 else char for char in token)


def is_mixed_case(token: str) -> bool:
    """Whether `token` has both upper- and lower-case letters (:invert then preserves it)."""
    return token != token.upper() and token != token.lower()


def fold_invert(token: str) -> str:
    """:invert: a token of one case is inverted, a mixed-case one kept."""
    if is_mixed_case(token):
        return token
    return fold_downcase(token) if token != token.lower() else fold_case(token)


def case_folder(case: ReadtableCase) -> Callable[[str], str]:
    """What the readtable case does to the unescaped characters of a token."""
    return {ReadtableCase.UPCASE: fold_case, ReadtableCase.DOWNCASE: fold_downcase,
            ReadtableCase.PRESERVE: str, ReadtableCase.INVERT: fold_invert}[case]
