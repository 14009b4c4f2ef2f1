"""What a token means: numbers (CLHS 2.3.1, read base 10) and case folding (readtable :upcase)."""

from __future__ import annotations

import math
import re
from fractions import Fraction

from cram_sfi.lisp.data import SingleFloat, make_ratio

NUMBER_START = frozenset("0123456789+-.")

_NUMBER = re.compile(
    r"""(?P<integer>[+-]?[0-9]+)\.?
      | (?P<numerator>[+-]?[0-9]+)/(?P<denominator>[0-9]+)
      | (?P<float>[+-]?(?:[0-9]*\.[0-9]+(?:(?P<marker1>[esfdlESFDL])[+-]?[0-9]+)?
                        |[0-9]+(?:\.[0-9]*)?(?P<marker2>[esfdlESFDL])[+-]?[0-9]+))""",
    re.VERBOSE,
)
_DOUBLE_MARKERS = frozenset("dDlL")
_RADIX_DIGITS = {2: "01", 8: "0-7", 16: "0-9a-fA-F"}


class TokenError(Exception):
    """A token with number syntax that denotes no number (`1/0`, `1e999`)."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def parse_number(token: str) -> int | Fraction | float | None:
    """The number `token` denotes, or None when it is not number syntax."""
    match = _NUMBER.fullmatch(token)
    if match is None:
        return None
    if match["integer"] is not None:
        return int(match["integer"])
    if match["numerator"] is not None:
        return _ratio(int(match["numerator"]), int(match["denominator"]), token)
    return _float(token, match["marker1"] or match["marker2"])


def _ratio(numerator: int, denominator: int, token: str) -> int | Fraction:
    if denominator == 0:
        raise TokenError(f"division by zero in the ratio {token}: expected a non-zero denominator")
    return make_ratio(numerator, denominator)


def _float(token: str, marker: str | None) -> float:
    text = token if marker is None else token.replace(marker, "e")
    value = float(text) if marker in _DOUBLE_MARKERS else SingleFloat(float(text))
    if math.isinf(value):
        kind = "double-float" if marker in _DOUBLE_MARKERS else "single-float"
        raise TokenError(f"the float {token} is too large for a {kind}")
    return value


def parse_radix_rational(token: str, radix: int) -> int | Fraction:
    """The rational `token` denotes in `radix` (for `#x`, `#b`, `#o`)."""
    digits = _RADIX_DIGITS[radix]
    if re.fullmatch(f"[+-]?[{digits}]+(?:/[{digits}]+)?", token) is None:
        raise TokenError(f"{token!r} is not a rational in base {radix}: "
                         f"expected digits {digits.replace('-', '..')}")
    numerator, _, denominator = token.partition("/")
    if not denominator:
        return int(numerator, radix)
    return _ratio(int(numerator, radix), int(denominator, radix), token)


def fold_case(token: str) -> str:
    """`token` upcased character by character (a character whose upper case is longer stays)."""
    folded = token.upper()
    if len(folded) == len(token):
        return folded
    return "".join(fold_char(char) for char in token)


def fold_char(char: str) -> str:
    upper = char.upper()
    return upper if len(upper) == 1 else char
