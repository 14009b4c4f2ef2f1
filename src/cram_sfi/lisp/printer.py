"""The Lisp printer: the text of PRIN1 and PRINC, byte for byte as SBCL 2.2.9 prints it.

SBCL's defaults shape every line of this module: *print-pretty* is T (lists and vectors go
through the pretty printer and break before column 80), *print-base* is 10, *print-case* is
:upcase, *read-default-float-format* is single-float, *print-miser-width* and *print-lines* are
NIL, and *package* is the package given by the caller.

Atoms are printed by one function per type. Conses and vectors are printed by block printers,
one per pprint-dispatch entry of SBCL (`pprint-fill`, `pprint-let`, `pprint-defun`, ...): each
is a generator that writes text, conditional newlines and indentation to a sink and yields the
sub-objects to print, so an explicit stack drives them and nesting depth is not bounded by
Python's recursion limit. Output first goes to a one-line sink (plain data takes a shorter way
still); only when it does not fit on the line, or meets a mandatory newline, is it printed
again through the layout engine: a port of SBCL's pretty stream (Waters' XP algorithm), down
to when its buffer is flushed, which decides whether a space survives at a line break.

Symbols outside COMMON-LISP are taken to be unbound functions (SBCL lays out a call to a bound
function differently once it needs more than one line).
"""

from __future__ import annotations

import bisect
import math
import struct
import unicodedata
from collections import deque
from collections.abc import Callable, Iterator
from fractions import Fraction
from functools import lru_cache, partial

from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    NIL,
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    BitVector,
    Char,
    Complex,
    Cons,
    LispArray,
    LispVector,
    Package,
    Pathname,
    SingleFloat,
    Symbol,
    cl_symbol,
)
from cram_sfi.lisp.pathnames import namestring

LINE_LENGTH = 80  # SBCL's default right margin for streams that know no line length


def _make_default_package() -> Package:
    package = Package("COMMON-LISP-USER", nicknames=["CL-USER"])
    package.use_list.append(COMMON_LISP)
    return package


# *package* when the caller gives none: a CL-USER that uses only COMMON-LISP. Every
# registry's COMMON-LISP-USER counts as this one: its symbols print without a prefix.
DEFAULT_PACKAGE = _make_default_package()


def prin1_to_string(obj: object, package: Package | None = None, pretty: bool = True) -> str:
    """`obj` printed with escapes, as `prin1-to-string` with *package* = `package`."""
    return write_to_string(obj, escape=True, package=package, pretty=pretty)


def princ_to_string(obj: object, package: Package | None = None, pretty: bool = True) -> str:
    """`obj` printed without escapes, as `princ-to-string` with *package* = `package`."""
    return write_to_string(obj, escape=False, package=package, pretty=pretty)


class PrintVariables:
    """The printer control variables that change printed text, SBCL's defaults unless given:
    *print-base* `base`, *print-radix* `radix`, *print-case* `case` ("UPCASE", "DOWNCASE" or
    "CAPITALIZE"), *print-gensym* `gensym`, *print-length* `length` and *print-level* `level`
    (None for NIL), *print-readably* `readably`, *print-right-margin* `right_margin` (None:
    the stream's line length, 80)."""

    __slots__ = ("base", "radix", "case", "gensym", "length", "level", "readably",
                 "right_margin")

    def __init__(self, base: int = 10, radix: bool = False, case: str = "UPCASE",
                 gensym: bool = True, length: int | None = None, level: int | None = None,
                 readably: bool = False, right_margin: int | None = None):
        self.base = base
        self.radix = radix
        self.case = case
        self.gensym = gensym
        self.length = length
        self.level = level
        self.readably = readably
        self.right_margin = right_margin


DEFAULT_VARIABLES = PrintVariables()


class NotReadable(Exception):
    """*print-readably* is true and `obj` has no readable printed form."""

    def __init__(self, obj: object):
        super().__init__(repr(obj))
        self.obj = obj


def write_to_string(obj: object, *, escape: bool, package: Package | None = None,
                    column: int = 0, base: int | None = None, pretty: bool = True,
                    variables: PrintVariables = DEFAULT_VARIABLES) -> str:
    """`obj` printed as if written to a stream whose cursor is at `column`.

    The column decides where the pretty printer breaks lines; `base`, when given, is
    *print-base* with *print-radix* NIL (FORMAT's ~D, ~X and friends print through it).
    `pretty` is *print-pretty*: without it, lists print on one line and (quote x) is not
    abbreviated.
    """
    options = _Options(escape, package or DEFAULT_PACKAGE, variables, base)
    text = _atom_text(obj, options)
    if text is not None:
        return text
    if not pretty:
        return _plain_text(obj, options)
    return _pretty_text(obj, options, column)


def is_circular(obj: object) -> bool:
    """Whether `obj` contains itself (read from `#1=(a . #1#)`): printing it with
    *print-circle* NIL would not end."""
    on_path: set[int] = set()
    done: set[int] = set()
    pending: list[tuple[object, bool]] = [(obj, False)]
    while pending:
        item, leaving = pending.pop()
        if leaving:
            on_path.discard(id(item))
            done.add(id(item))
            continue
        if not isinstance(item, (Cons, LispVector, LispArray)) or id(item) in done:
            continue
        if id(item) in on_path:
            return True
        on_path.add(id(item))
        pending.append((item, True))
        children = (item.car, item.cdr) if isinstance(item, Cons) else item.items
        pending.extend((child, False) for child in children)
    return False


def _plain_text(obj: object, options: _Options) -> str:
    """The printer with *print-pretty* NIL: one line, no reader abbreviations."""
    parts: list[str] = []
    pending: list[tuple[object, int]] = [(obj, 0)]
    length, level = options.length, options.level
    while pending:
        item, depth = pending.pop()
        if type(item) is _Text:
            parts.append(item.text)
            continue
        text = _atom_text(item, options)
        if text is not None:
            parts.append(text)
            continue
        if level is not None and depth >= level:
            parts.append("#")
            continue
        if type(item) is LispArray:
            parts.append(_array_text(item, options))
            continue
        elements, tail, opening = _plain_elements(item)
        closing: list[object] = [_Text(")")]
        if length is not None and len(elements) > length:
            elements, tail = elements[:length], None
            closing = [_Text(" ..." if length else "...")] + closing
        elif tail is not None:
            closing = [_Text(" . "), tail, *closing]
        sequence: list[object] = [_Text(opening)]
        for index, element in enumerate(elements):
            if index:
                sequence.append(_Text(" "))
            sequence.append(element)
        pending.extend((part, depth + 1) for part in reversed(sequence + closing))
    return "".join(parts)


class _Text:
    """Literal output text in the plain printer's work list."""

    __slots__ = ("text",)

    def __init__(self, text: str):
        self.text = text


def _plain_elements(obj: object) -> tuple[list, object, str]:
    """The elements of a list or vector, its dotted tail (None when proper) and the opener."""
    if isinstance(obj, LispVector):
        return list(obj.items), None, "#("
    elements = []
    while isinstance(obj, Cons):
        elements.append(obj.car)
        obj = obj.cdr
    return elements, (None if obj is NIL else obj), "("


class _Options:
    __slots__ = ("escape", "package", "base", "radix", "case", "gensym", "length", "level",
                 "readably", "margin")

    def __init__(self, escape: bool, package: Package, variables: PrintVariables,
                 base: int | None):
        self.escape = escape
        self.package = package
        self.base = variables.base if base is None else base
        self.radix = variables.radix and base is None
        self.case = variables.case
        self.gensym = variables.gensym
        self.length = variables.length
        self.level = variables.level
        self.readably = variables.readably
        margin = variables.right_margin
        self.margin = LINE_LENGTH if margin is None else margin


# --- atoms --------------------------------------------------------------------------------


def _atom_text(obj: object, options: _Options) -> str | None:
    """The printed text of an atom; None for a cons or a vector."""
    printer = _ATOM_PRINTERS.get(type(obj))
    if printer is not None:
        return printer(obj, options)
    if isinstance(obj, (Cons, LispVector, LispArray)):
        return None
    return _other_atom_text(obj, options)


def _other_atom_text(obj: object, options: _Options) -> str:
    lisp_print = getattr(obj, "lisp_print", None)
    if lisp_print is not None:
        text = lisp_print(options.escape)
        if options.readably and text.startswith("#<"):
            raise NotReadable(obj)
        return text
    if isinstance(obj, int):
        return _integer_text(int(obj), options)
    if isinstance(obj, float):
        return _float_text(float(obj), single=False)
    if isinstance(obj, str):
        return _string_text(str(obj), options)
    return f"#<PYTHON-OBJECT {obj!r}>"


def _integer_text(n: int, options: _Options) -> str:
    if options.radix:
        return _radix_text(n, options.base)
    return integer_digits(n, options.base)


def _radix_text(number: int | Fraction, base: int) -> str:
    """A rational as *print-radix* T writes it: 12. in base 10, #x1F, #3r12, #10r1/2."""
    if type(number) is int:
        if base == 10:
            return integer_digits(number) + "."
        digits = integer_digits(number, base)
    else:
        digits = (integer_digits(number.numerator, base) + "/"
                  + integer_digits(number.denominator, base))
    prefix = {2: "#b", 8: "#o", 16: "#x"}.get(base, f"#{base}r")
    return prefix + digits


def integer_digits(n: int, base: int = 10) -> str:
    """`n` in `base` (2 to 36), upper-case digits, a leading minus sign when negative."""
    if base == 10:
        try:
            return str(n)
        except ValueError:  # more digits than Python converts at once
            return _long_decimal(n)
    if n < 0:
        return "-" + integer_digits(-n, base)
    if base in _POWER_OF_TWO_FORMATS:
        return format(n, _POWER_OF_TWO_FORMATS[base])
    digits = []
    while True:
        n, digit = divmod(n, base)
        digits.append(_DIGIT_CHARS[digit])
        if not n:
            return "".join(reversed(digits))


_POWER_OF_TWO_FORMATS = {2: "b", 8: "o", 16: "X"}
_DIGIT_CHARS = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def _long_decimal(n: int) -> str:
    if n < 0:
        return "-" + _long_decimal(-n)
    half = n.bit_length() * 3 // 20  # about half the number of decimal digits
    high, low = divmod(n, 10 ** half)
    return integer_digits(high) + integer_digits(low).rjust(half, "0")


def _ratio_text(q: Fraction, options: _Options) -> str:
    if options.radix:
        return _radix_text(q, options.base)
    return (integer_digits(q.numerator, options.base) + "/"
            + integer_digits(q.denominator, options.base))


def _double_text(x: float, options: _Options) -> str:
    return _float_text(x, single=False)


def _single_text(x: float, options: _Options) -> str:
    return _float_text(x, single=True)


def _float_text(x: float, single: bool) -> str:
    if math.isinf(x):
        return ("#.SB-EXT:" + ("SINGLE" if single else "DOUBLE") + "-FLOAT-"
                + ("NEGATIVE" if x < 0 else "POSITIVE") + "-INFINITY")
    if math.isnan(x):
        quiet = struct.unpack("<Q", struct.pack("<d", x))[0] >> 51 & 1
        return ("#<" + ("SINGLE" if single else "DOUBLE") + "-FLOAT "
                + ("quiet" if quiet else "trapping") + " NaN>")
    sign = "-" if math.copysign(1.0, x) < 0 else ""
    if x == 0:
        return sign + ("0.0" if single else "0.0d0")
    exponent, digits = float_digits(abs(x), single)
    return sign + _free_format(exponent, digits, single)


def _free_format(exponent: int, digits: str, single: bool) -> str:
    """0.DIGITS * 10^exponent the way PRINT writes it: fixed notation from 1e-3 to 1e7."""
    if -3 < exponent < 8:
        if exponent > 0:
            text = digits[:exponent].ljust(exponent, "0") + "." + (digits[exponent:] or "0")
        else:
            text = "0." + "0" * -exponent + digits
        return text if single else text + "d0"
    mantissa = digits[0] + "." + (digits[1:] or "0")
    return mantissa + ("e" if single else "d") + str(exponent - 1)


# (log 2d0 10) as SBCL computes it: (log 10) of the integer 10 is a single-float. Only used
# to estimate the decimal exponent.
LOG10_2 = math.log(2.0) / float(SingleFloat(math.log(10.0)))


def float_digits(x: float, single: bool, position: int | None = None,
                 relative: bool = False) -> tuple[int, str]:
    """The decimal digits of the positive float `x`: (k, digits) with x ~ 0.digits * 10^k.

    Without `position`, the shortest digits that read back as `x` (Burger and Dybvig's
    free-format algorithm, as SBCL's FLONUM-TO-DIGITS runs it). With `position`, digits are
    rounded at that decimal position (relative to the first digit if `relative`), as FORMAT's
    ~F and ~E use them. Zero gives (0, "0").
    """
    if x == 0:
        return 0, "0"
    significand, exponent, precision, min_exponent = _decode_float(x, single)
    r, s, m_plus, m_minus = _digit_generator_start(significand, exponent, precision,
                                                   min_exponent)
    if position is not None:
        return _fixed_digits(r, s, m_plus, m_minus, position, relative)
    even = significand % 2 == 0
    estimate = math.ceil((exponent + significand.bit_length() - 1) * LOG10_2 - 1e-10)
    if estimate >= 0:
        s *= 10 ** estimate
    else:
        scale = 10 ** -estimate
        r, m_plus, m_minus = r * scale, m_plus * scale, m_minus * scale
    if r + m_plus > s or (even and r + m_plus == s):
        estimate += 1
        s *= 10
    return estimate, _generate_digits(r, s, m_plus, m_minus, even, even)


def _decode_float(x: float, single: bool) -> tuple[int, int, int, int]:
    """(significand, exponent, precision, minimum exponent) as SBCL's digit generator sees x.

    A subnormal significand is shifted left to fill the full precision, as SBCL does before
    generating digits (so SBCL prints more digits for subnormals than needed to read them back).
    """
    if single:
        bits = struct.unpack("<I", struct.pack("<f", x))[0]
        fraction, biased, precision, bias, min_exponent = (bits & 0x7FFFFF, bits >> 23 & 0xFF,
                                                           24, 150, -148)
    else:
        bits = struct.unpack("<Q", struct.pack("<d", x))[0]
        fraction, biased, precision, bias, min_exponent = (bits & (1 << 52) - 1,
                                                           bits >> 52 & 0x7FF, 53, 1075, -1073)
    if biased:
        return fraction | 1 << (precision - 1), biased - bias, precision, min_exponent
    shift = precision - fraction.bit_length()
    return fraction << shift, 1 - bias - shift, precision, min_exponent


def _digit_generator_start(f: int, e: int, precision: int,
                           min_exponent: int) -> tuple[int, int, int, int]:
    """Burger and Dybvig's initial r, s, m+ and m- for f * 2^e."""
    boundary = f == 1 << (precision - 1)  # the gap below f is half the gap above it
    if e >= 0:
        step = 1 << e
        if not boundary:
            return f * step * 2, 2, step, step
        return f * step * 4, 4, step * 2, step
    if e == min_exponent or not boundary:
        return f * 2, 1 << (1 - e), 1, 1
    return f * 4, 1 << (2 - e), 2, 1


def _fixed_digits(r, s, m_plus, m_minus, position: int, relative: bool) -> tuple[int, str]:
    if relative:
        k, scale = 0, 1
        while s * scale < r + m_plus:
            k += 1
            scale *= 10
        if r + Fraction(s * _power_of_ten(k - position), 2) < s * scale:
            position = k - position
        else:
            position = k - position - 1
    half_unit = Fraction(s * _power_of_ten(position), 2)
    m_minus, m_plus = max(m_minus, half_unit), max(m_plus, half_unit)
    k = 0
    while r + m_plus >= s:  # SBCL leaves both ends inclusive once a position is given
        s *= 10
        k += 1
    while r > m_minus and (r + m_plus) * 10 < s:
        k -= 1
        r, m_plus, m_minus = r * 10, m_plus * 10, m_minus * 10
    return k, _generate_digits(r, s, m_plus, m_minus, True, True)


def _power_of_ten(n: int) -> int | Fraction:
    return 10 ** n if n >= 0 else Fraction(1, 10 ** -n)


def _generate_digits(r, s, m_plus, m_minus, low_ok: bool, high_ok: bool) -> str:
    digits = []
    while True:
        digit, r = divmod(r * 10, s)
        m_plus *= 10
        m_minus *= 10
        low_done = r < m_minus or (low_ok and r == m_minus)
        high_done = r + m_plus > s or (high_ok and r + m_plus == s)
        if low_done or high_done:
            break
        digits.append(_DIGIT_CHARS[digit])
    if high_done and (not low_done or r * 2 >= s):
        digit += 1
    digits.append(_DIGIT_CHARS[digit])
    return "".join(digits)


def _string_text(s: str, options: _Options) -> str:
    if not options.escape:
        return s
    if '"' in s or "\\" in s:
        s = s.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + s + '"'


def _char_text(ch: Char, options: _Options) -> str:
    code = ch.code
    if not options.escape:
        return chr(code)
    if 32 <= code < 127:  # standard graphic characters print as themselves, even #\Space
        return "#\\" + chr(code)
    return "#\\" + char_name(code)


def char_name(code: int) -> str:
    """SBCL's CHAR-NAME of the character `code` (every character has one in SBCL)."""
    if code < 256 and code in _LOW_CHAR_NAMES:
        return _LOW_CHAR_NAMES[code]
    if code == 0x1F5CF:  # SBCL renames this one: its Unicode name is "PAGE", taken by #\Page
        return "UNICODE_PAGE"
    name = unicodedata.name(chr(code), None) if _known_to_sbcl(code) else None
    return name.replace(" ", "_") if name else f"U{code:X}"


def _known_to_sbcl(code: int) -> bool:
    """Whether SBCL 2.2.9's Unicode tables name `code` (Python's may be newer)."""
    if code < 256:
        return True
    index = bisect.bisect_right(_SBCL_NAMED_STARTS, code) - 1
    return index >= 0 and code <= _SBCL_NAMED_ENDS[index]


# --- symbols ------------------------------------------------------------------------------


def _symbol_text(symbol: Symbol, options: _Options) -> str:
    pieces = _symbol_pieces(symbol, options)
    return pieces[0][0] if len(pieces) == 1 else "".join(text for text, _ in pieces)


def _symbol_pieces(symbol: Symbol, options: _Options) -> list[tuple[str, bool]]:
    """A symbol's printed text in the pieces SBCL writes (see `_atom_pieces`)."""
    name = symbol.name
    case = options.case
    if not options.escape:
        return [(name if case == "UPCASE" else _cased(name, case), False)]
    package = symbol.package
    base = options.base
    if package is KEYWORD:
        return [(":", True), _token_piece(name, case, base)]
    if package is None:
        if not options.gensym:
            return [_token_piece(name, case, base)]
        return [("#:", False), _token_piece(name, case, base)]
    current = options.package
    if (package is current or current.find_symbol(name) is symbol
            or current is DEFAULT_PACKAGE and package.name == "COMMON-LISP-USER"):
        return [_token_piece(name, case, base)]
    marker = ":" if package.external.get(name) is symbol else "::"
    return [_token_piece(package.name, case, base), (marker, False),
            _token_piece(name, case, base)]


def _token_piece(name: str, case: str = "UPCASE", base: int = 10) -> tuple[str, bool]:
    token = _token(name)
    if base > 10 and len(token) == len(name) and _reads_as_number(name, base):
        token = "|" + name + "|"
    if len(token) != len(name):
        return token, True  # SBCL writes an escaped name char by char
    return (token if case == "UPCASE" else _cased(token, case)), False


def _reads_as_number(name: str, base: int) -> bool:
    """Whether `name` reads as an integer or a ratio in `base` (above 10, where letters are
    digits; the base-10 forms are escaped by `_token`)."""
    body = name[1:] if name[:1] in "+-" else name
    parts = body.split("/")
    return len(parts) <= 2 and all(part and all(ch in _DIGIT_CHARS[:base] for ch in part)
                                   for part in parts)


def _cased(name: str, case: str) -> str:
    """A symbol name as *print-case* writes it (the readtable's case being :upcase): DOWNCASE
    lowers every letter; CAPITALIZE lowers the upper-case letters inside words."""
    if case == "DOWNCASE":
        return "".join(map(char_downcase, name))
    letters = []
    in_word = False
    for ch in name:
        letters.append(char_downcase(ch) if in_word and _is_upper(ch) else ch)
        in_word = ch.isalnum()
    return "".join(letters)


@lru_cache(maxsize=1 << 16)
def _token(name: str) -> str:
    """A symbol or package name as the reader must see it: in |...| when it needs escapes."""
    if _needs_escapes(name):
        return "|" + name.replace("\\", "\\\\").replace("|", "\\|") + "|"
    return name


def _needs_escapes(name: str) -> bool:
    # SBCL's readtable normalizes symbol names to NFKC; a name that is not would read back
    # as another symbol.
    return not unicodedata.is_normalized("NFKC", name) or _reads_otherwise(name)


# Character classes of SBCL's SYMBOL-QUOTEP (for *print-base* 10 and readtable-case :upcase).
_DIGIT, _UPPER, _LOWER, _SIGN, _EXTENSION, _DOT, _SLASH, _OTHER, _FUNNY = range(9)


def _make_low_classes() -> list[int]:
    classes = [_FUNNY] * 160
    for ch in "!@$%&*=~[]{}?<>":
        classes[ord(ch)] = _OTHER
    for code in range(10):
        classes[ord("0") + code] = _DIGIT
    for code in range(26):
        classes[ord("A") + code] = _UPPER
        classes[ord("a") + code] = _LOWER
    for chars, cls in (("+-", _SIGN), ("^_", _EXTENSION), (".", _DOT), ("/", _SLASH)):
        for ch in chars:
            classes[ord(ch)] = cls
    return classes


_LOW_CLASSES = _make_low_classes()


def _char_class(ch: str) -> int:
    code = ord(ch)
    if code < 160:
        return _LOW_CLASSES[code]
    if _is_upper(ch):
        return _UPPER
    if _is_lower(ch):
        return _LOWER
    return _OTHER


def _is_upper(ch: str) -> bool:
    """SBCL's UPPER-CASE-P: a letter with a one-to-one lower-case partner SBCL knows."""
    if ch < "\x80":
        return "A" <= ch <= "Z"
    lower = ch.lower()
    return (len(lower) == 1 and lower != ch and lower.upper() == ch
            and _is_known_letter(ch) and _known_to_sbcl(ord(lower)))


def _is_lower(ch: str) -> bool:
    """SBCL's LOWER-CASE-P (see `_is_upper`)."""
    if ch < "\x80":
        return "a" <= ch <= "z"
    upper = ch.upper()
    return (len(upper) == 1 and upper != ch and upper.lower() == ch
            and _is_known_letter(ch) and _known_to_sbcl(ord(upper)))


def _is_known_letter(ch: str) -> bool:
    return unicodedata.category(ch)[0] == "L" and _known_to_sbcl(ord(ch))


def char_upcase(ch: str) -> str:
    """SBCL's CHAR-UPCASE of a one-character string."""
    return ch.upper() if _is_lower(ch) else ch


def char_downcase(ch: str) -> str:
    """SBCL's CHAR-DOWNCASE of a one-character string."""
    return ch.lower() if _is_upper(ch) else ch


# SYMBOL-QUOTEP is an automaton that recognizes potential numbers (CLHS 2.3.1.1); a name it
# accepts, or one with a lower-case or "funny" character, must be escaped. A transition says
# where to go on a character class and what the name ending right after that character means:
# _ESCAPE_UNLESS_SIGN (a potential number, unless it ends in a sign) or _PLAIN (no escapes).
# In the _ANY_NAME state the name is no number: only its remaining characters matter.
(_START, _DOT_FOUND, _START_STUFF, _START_MARKER, _START_DOT_STUFF, _START_DOT_MARKER,
 _DOT_DIGIT, _DOT_MARKER, _DIGITS, _MARKER, _ANY_NAME) = range(11)
_ESCAPE_UNLESS_SIGN, _PLAIN = True, False


def _make_transitions() -> list[dict[int, tuple[int, bool]]]:
    def on(classes: tuple[int, ...], state: int, end: bool) -> dict[int, tuple[int, bool]]:
        return {cls: (state, end) for cls in classes}

    to_any = on((_OTHER,), _ANY_NAME, _PLAIN)
    start = {**on((_DIGIT,), _DIGITS, _ESCAPE_UNLESS_SIGN),
             **on((_UPPER, _OTHER, _SLASH), _ANY_NAME, _PLAIN),
             **on((_DOT,), _DOT_FOUND, _ESCAPE_UNLESS_SIGN),
             **on((_SIGN, _EXTENSION), _START_STUFF, _PLAIN)}
    dot_found = {**on((_UPPER,), _START_DOT_MARKER, _PLAIN),
                 **on((_DIGIT,), _DOT_DIGIT, _ESCAPE_UNLESS_SIGN), **to_any,
                 **on((_EXTENSION, _SLASH, _SIGN), _START_DOT_STUFF, _PLAIN),
                 **on((_DOT,), _DOT_FOUND, _ESCAPE_UNLESS_SIGN)}
    start_stuff = {**on((_DIGIT,), _DIGITS, _ESCAPE_UNLESS_SIGN), **to_any,
                   **on((_UPPER,), _START_MARKER, _PLAIN),
                   **on((_DOT,), _START_DOT_STUFF, _PLAIN),
                   **on((_SIGN, _EXTENSION, _SLASH), _START_STUFF, _PLAIN)}
    start_dot_stuff = {**on((_UPPER, _SIGN, _EXTENSION, _DOT, _SLASH), _START_DOT_STUFF, _PLAIN),
                       **on((_DIGIT,), _DOT_DIGIT, _ESCAPE_UNLESS_SIGN), **to_any}
    dot_digit = {**on((_UPPER,), _DOT_MARKER, _ESCAPE_UNLESS_SIGN),
                 **on((_DIGIT, _SIGN, _EXTENSION, _DOT, _SLASH), _DOT_DIGIT, _ESCAPE_UNLESS_SIGN),
                 **to_any}
    digits = {**on((_DIGIT, _EXTENSION, _SLASH, _SIGN), _DIGITS, _ESCAPE_UNLESS_SIGN),
              **to_any, **on((_UPPER,), _MARKER, _ESCAPE_UNLESS_SIGN),
              **on((_DOT,), _DOT_DIGIT, _ESCAPE_UNLESS_SIGN)}
    # A number marker (a letter) may not be followed by another letter.
    second_letter = on((_UPPER,), _ANY_NAME, _PLAIN)
    table = [{}] * 11
    table[_START], table[_DOT_FOUND], table[_START_STUFF] = start, dot_found, start_stuff
    table[_START_MARKER] = {**start_stuff, **second_letter}
    table[_START_DOT_STUFF] = start_dot_stuff
    table[_START_DOT_MARKER] = {**start_dot_stuff, **second_letter}
    table[_DOT_DIGIT], table[_DOT_MARKER] = dot_digit, {**dot_digit, **second_letter}
    table[_DIGITS], table[_MARKER] = digits, {**digits, **second_letter}
    return table


_TRANSITIONS = _make_transitions()


def _reads_otherwise(name: str) -> bool:
    """Whether the reader would not read `name`, unescaped, as a symbol of that name."""
    state = _START
    last = len(name) - 1
    for index, ch in enumerate(name):
        cls = _char_class(ch)
        step = _TRANSITIONS[state].get(cls)
        if step is None:
            return True
        state, end = step
        if index == last:
            return end is _ESCAPE_UNLESS_SIGN and cls != _SIGN
        if state == _ANY_NAME:
            return any(_char_class(c) in (_LOWER, _FUNNY) for c in name[index + 1:])
    return True  # the empty name


# --- complex numbers, arrays of rank other than 1, bit vectors, pathnames -----------------


def _complex_text(z: Complex, options: _Options) -> str:
    return f"#C({_atom_text(z.real, options)} {_atom_text(z.imag, options)})"


def _bit_vector_text(bits: BitVector, options: _Options) -> str:
    return "#*" + "".join("1" if bit else "0" for bit in bits.items)


def _array_text(array: LispArray, options: _Options) -> str:
    """`#2A((1 2) (3 4))`: the rank, then the contents nested by dimension, on one line."""
    prefix = f"#{len(array.dimensions)}A"
    if not array.dimensions:
        return prefix + _plain_text(array.items[0], options)
    return prefix + _nested_contents(array.dimensions, array.items, options)


def _nested_contents(dimensions: tuple[int, ...], items: tuple, options: _Options) -> str:
    """Row-major `items` as nested lists of `dimensions` (an empty one prints as ())."""
    if len(dimensions) == 1:
        return "(" + " ".join(_plain_text(item, options) for item in items) + ")"
    first, rest = dimensions[0], dimensions[1:]
    stride = math.prod(rest)
    return "(" + " ".join(
        _nested_contents(rest, items[index * stride:(index + 1) * stride], options)
        for index in range(first)) + ")"


def _pathname_text(pathname: Pathname, options: _Options) -> str:
    text = namestring(pathname)
    return "#P" + _string_text(text, options) if options.escape else text


_ATOM_PRINTERS: dict[type, Callable[[object, _Options], str]] = {
    int: _integer_text,
    Fraction: _ratio_text,
    float: _double_text,
    SingleFloat: _single_text,
    str: _string_text,
    Char: _char_text,
    Symbol: _symbol_text,
    Complex: _complex_text,
    BitVector: _bit_vector_text,
    Pathname: _pathname_text,
}


def _atom_pieces(obj: object, text: str, options: _Options) -> list[tuple[str, bool]]:
    """The printed text of an atom cut as SBCL writes it: (piece, written char by char).

    The difference shows when SBCL's pretty printer flushes a full buffer: it does so on
    writing a character, or after writing a string, and text flushed before a line break
    keeps its trailing spaces.
    """
    kind = type(obj)
    if kind is Symbol:
        return _symbol_pieces(obj, options)
    if options.radix and (kind is int or kind is Fraction):
        return [(text, False)]
    if kind is int:
        return _integer_pieces(obj, options.base)
    if kind is Fraction:
        return (_integer_pieces(obj.numerator, options.base) + [("/", True)]
                + _integer_pieces(obj.denominator, options.base))
    if kind is float or kind is SingleFloat:
        return _float_pieces(text)
    if kind is str and options.escape:
        if len(text) != len(obj) + 2:  # escapes inside: quoted char by char
            return [(text, True)]
        return [('"', True), (obj, False), ('"', True)]
    if kind is Char:
        if not options.escape:
            return [(text, True)]
        return [("#\\", False), (text[2:], len(text) == 3)]
    return [(text, False)]


def _integer_pieces(n: int, base: int) -> list[tuple[str, bool]]:
    if n < 0:
        return [("-", True)] + _integer_pieces(-n, base)
    # a word-sized integer goes out as one string (digit by digit below base 10)
    return [(integer_digits(n, base), n >> 64 != 0 or base < 10)]


def _float_pieces(text: str) -> list[tuple[str, bool]]:
    if text[0] == "#":  # an infinity or a NaN
        return [(text, False)]
    pieces = [("-", True)] if text[0] == "-" else []
    body = text[len(pieces):]
    if body in ("0.0", "0.0d0"):
        return pieces + [("0.0", False)] + ([("d", True), ("0", False)] if body[3:] else [])
    marker = max(body.find("e"), body.find("d"))
    if marker < 0:
        return pieces + [(body, True)]
    exponent = body[marker + 1:]
    pieces.append((body[:marker + 1], True))
    if exponent[0] == "-":
        pieces.append(("-", True))
        exponent = exponent[1:]
    return pieces + [(exponent, False)]


# --- the pretty printer: requests, block printers and the driver ---------------------------

# Conditional newline kinds, and the other operations the layout engine queues.
LINEAR, FILL, MISER, MANDATORY, LITERAL = "linear", "fill", "miser", "mandatory", "literal"
_BLOCK_START, _BLOCK_END = "block-start", "block-end"
_INDENT_BLOCK, _INDENT_CURRENT = "indent-block", "indent-current"
_SECTION_STARTS = frozenset((LINEAR, FILL, MISER, MANDATORY, LITERAL, _BLOCK_START))


class _Sub:
    """Request: print `obj` in a logical block laid out by `body` (a block printer).

    A block over a list prints anything but a list as a plain object (as
    PPRINT-LOGICAL-BLOCK does); `quote_sugar` False prints quote forms as plain lists inside.
    """

    __slots__ = ("body", "obj", "prefix", "suffix", "over_list", "quote_sugar")

    def __init__(self, body: Callable, obj: object, prefix: str = "(", suffix: str = ")",
                 over_list: bool = True, quote_sugar: bool | None = None):
        self.body = body
        self.obj = obj
        self.prefix = prefix
        self.suffix = suffix
        self.over_list = over_list
        self.quote_sugar = quote_sugar


class _Prefixed:
    """Request: write `prefix` ("'", "#'", "`", "," or ",@"), then print `obj`."""

    __slots__ = ("prefix", "obj")

    def __init__(self, prefix: str, obj: object):
        self.prefix = prefix
        self.obj = obj


class _DottedTail:
    """What popping a dotted list yields: the block prints ". tail" and ends."""

    __slots__ = ("tail",)

    def __init__(self, tail: object):
        self.tail = tail


def _singleton(x: object) -> bool:
    return type(x) is Cons and x.cdr is NIL


def _is_sugar_form(cons: Cons) -> bool:
    """A comma form or a backquote form: printed with its sigil, never as list elements.

    (SBCL's commas are not conses at all; a backquote in a cdr would read as another form.)
    """
    head = cons.car
    return ((head is UNQUOTE or head is UNQUOTE_SPLICING or head is QUASIQUOTE)
            and _singleton(cons.cdr))


def _is_block_list(obj: object) -> bool:
    return obj is NIL or (type(obj) is Cons and not _is_sugar_form(obj))


class _Cursor:
    """The elements of a list as a block printer consumes them (PPRINT-POP); `left` is how
    many more *print-length* allows (None: any number)."""

    __slots__ = ("original", "rest", "left")

    def __init__(self, original: object, left: int | None = None):
        self.original = original
        self.rest = original
        self.left = left

    def exhausted(self) -> bool:
        return self.rest is NIL

    def pop(self) -> object:
        """The next element, a `_DottedTail` when the list goes on as a non-list, or
        `_ELLIPSIS` when *print-length* elements were popped."""
        rest = self.rest
        if type(rest) is Cons:
            head = rest.car
            if (head is not UNQUOTE and head is not UNQUOTE_SPLICING and head is not QUASIQUOTE
                    or not _singleton(rest.cdr)):  # _is_sugar_form, inlined: printing is hot
                if self.left is not None:
                    if not self.left:
                        self.rest = NIL
                        return _ELLIPSIS
                    self.left -= 1
                self.rest = rest.cdr
                return head
        return NIL if rest is NIL else _DottedTail(rest)


_ELLIPSIS = _Text("...")  # what PPRINT-POP writes past *print-length*, ending the block


def _sub(body: Callable, popped: object) -> object:
    """Request a block over a popped element (unless popping hit a dotted tail or the
    *print-length*)."""
    return popped if type(popped) is _DottedTail or popped is _ELLIPSIS else _Sub(body, popped)


Body = Callable[["_Sink", _Cursor], Iterator[object]]


def _fill_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-fill: elements separated by fill newlines
    if items.exhausted():
        return
    while True:
        yield items.pop()
        if items.exhausted():
            return
        out.space()
        out.newline(FILL)


def _linear_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-linear, pprint-progn: elements separated by linear newlines
    if items.exhausted():
        return
    while True:
        yield items.pop()
        if items.exhausted():
            return
        out.space()
        out.newline(LINEAR)


def _rest_separated(out: _Sink, items: _Cursor, kind: str) -> Iterator[object]:
    """`~@{ ~_~W~}` and the like: each remaining element after a space and a newline."""
    while not items.exhausted():
        out.space()
        out.newline(kind)
        yield items.pop()


def _rest_joined(out: _Sink, items: _Cursor, kind: str) -> Iterator[object]:
    """`~@{~W~^ ~_~}` and the like: remaining elements with a space and a newline between."""
    while not items.exhausted():
        yield items.pop()
        if items.exhausted():
            return
        out.space()
        out.newline(kind)


def _fun_call_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # (f arg ...): "~:<~^~W~^ ~:_~:I~@{~W~^ ~:_~}~:>"
    yield from _call_head(out, items)
    if not items.exhausted():
        yield from _rest_joined(out, items, FILL)


def _spread_fun_call_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-spread-fun-call: "~:<~^~W~^ ~:_~:I~@{~W~^ ~:@_~}~:>"
    yield from _call_head(out, items)
    if not items.exhausted():
        yield from _rest_joined(out, items, MANDATORY)


def _call_head(out: _Sink, items: _Cursor) -> Iterator[object]:
    """`~^~W~^ ~:_~:I`: the operator, then indentation at the first argument."""
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(FILL)
    out.indent(_INDENT_CURRENT, 0)


def _block_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # (block name . body), (when test . body): "~:<~^~W~^~3I ~:_~W~1I~@{ ~_~W~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(FILL)
    yield items.pop()
    out.indent(_INDENT_BLOCK, 1)
    yield from _rest_separated(out, items, LINEAR)


def _two_header_body(first_kind: str, out: _Sink, items: _Cursor) -> Iterator[object]:
    # prog2, multiple-value-bind (first_kind FILL) and progv (LINEAR):
    # "~:<~^~W~^~3I ~:_~W~^ ~_~W~^~1I~@{ ~_~W~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(first_kind)
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(LINEAR)
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 1)
    yield from _rest_separated(out, items, LINEAR)


def _lambda_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^~3I ~:_~/SB-PRETTY:PPRINT-LAMBDA-LIST/~1I~@{ ~_~W~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(FILL)
    yield _sub(_lambda_list_body, items.pop())
    out.indent(_INDENT_BLOCK, 1)
    yield from _rest_separated(out, items, LINEAR)


_OPTIONAL_MARKERS = frozenset(cl_symbol(name) for name in ("&OPTIONAL", "&AUX"))
_REQUIRED_MARKERS = frozenset(cl_symbol(name) for name in ("&REST", "&BODY"))
_KEY_MARKER = cl_symbol("&KEY")


def _lambda_list_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-lambda-list: parameters grouped by the lambda-list keyword before them
    state = _REQUIRED_MARKERS
    first = True
    while not items.exhausted():
        if not first:
            out.space()
        first = False
        parameter = items.pop()
        if type(parameter) is _DottedTail:
            yield parameter
            return
        if parameter in _OPTIONAL_MARKERS or parameter in _REQUIRED_MARKERS:
            state = _OPTIONAL_MARKERS if parameter in _OPTIONAL_MARKERS else _REQUIRED_MARKERS
            out.newline(LINEAR)
        elif parameter is _KEY_MARKER:
            state = _KEY_MARKER
            out.newline(LINEAR)
        else:
            out.newline(FILL)
        if state is _REQUIRED_MARKERS:
            yield _Sub(_linear_body, parameter)
        else:
            yield _Sub(partial(_optional_parameter_body, state is _KEY_MARKER), parameter)


def _optional_parameter_body(keyword: bool, out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield _sub(_fill_body, items.pop()) if keyword else items.pop()
    yield from _rest_separated(out, items, LINEAR)


def _let_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^ ~@_~:<~@{~:<~^~W~@{ ~_~W~}~:>~^ ~_~}~:>~1I~^~:@_~@{~W~^ ~_~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MISER)
    yield _sub(_bindings_body, items.pop())
    out.indent(_INDENT_BLOCK, 1)
    if items.exhausted():
        return
    out.newline(MANDATORY)
    yield from _rest_joined(out, items, LINEAR)


def _bindings_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    while not items.exhausted():
        yield _sub(_binding_body, items.pop())
        if items.exhausted():
            return
        out.space()
        out.newline(LINEAR)


def _binding_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    yield from _rest_separated(out, items, LINEAR)


def _flet_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^ ~@_~:<~@{~:<...~:>~^ ~_~}~:>~1I~@:_~@{~W~^ ~_~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MISER)
    yield _sub(_local_functions_body, items.pop())
    out.indent(_INDENT_BLOCK, 1)
    out.newline(MANDATORY)
    yield from _rest_joined(out, items, LINEAR)


def _local_functions_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    while not items.exhausted():
        yield _sub(_local_function_body, items.pop())
        if items.exhausted():
            return
        out.space()
        out.newline(LINEAR)


def _local_function_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~^~W~^~3I ~:_~/SB-PRETTY:PPRINT-LAMBDA-LIST/~1I~:@_~@{~W~^ ~_~}"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(FILL)
    yield _sub(_lambda_list_body, items.pop())
    out.indent(_INDENT_BLOCK, 1)
    out.newline(MANDATORY)
    yield from _rest_joined(out, items, LINEAR)


def _function_name_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # (flet foo) and the like, as function names: elements separated by spaces only
    if items.exhausted():
        return
    yield items.pop()
    while not items.exhausted():
        out.space()
        yield items.pop()


def _setq_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-setq: variable-value pairs, a pair per line when they do not fit on one
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    pairs = items.original.cdr
    if type(pairs) is not Cons:
        out.write(". ")
    out.newline(MISER)
    yield _Sub(_setq_pairs_body, pairs, "", "")


def _setq_pairs_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    while True:
        out.indent(_INDENT_BLOCK, 2)
        yield items.pop()
        if items.exhausted():
            return
        out.space()
        out.newline(FILL)
        out.indent(_INDENT_BLOCK, 0)
        yield items.pop()
        if items.exhausted():
            return
        out.space()
        out.newline(MANDATORY)


def _tagbody_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    yield from _tagbody_rest(out, items)


def _tagbody_rest(out: _Sink, items: _Cursor) -> Iterator[object]:
    """pprint-tagbody-guts: tags at the block's indentation, forms one column further."""
    while not items.exhausted():
        out.space()
        form = items.pop()
        if type(form) is _DottedTail:
            yield form
            return
        out.indent(_INDENT_BLOCK, 1 if _is_compound_form(form) else 0)
        out.newline(LINEAR)
        yield form


def _is_compound_form(form: object) -> bool:
    """Not an atom to SBCL: a cons, backquote forms included (only its commas are atoms)."""
    return type(form) is Cons and not (_is_sugar_form(form) and form.car is not QUASIQUOTE)


def _case_body(clause_body: Body, out: _Sink, items: _Cursor) -> Iterator[object]:
    # case: "~:<~^~W~^ ~3I~:_~W~1I~@{ ~_~:<~^~:/SB-PRETTY:PPRINT-FILL/~^~@{ ~_~W~}~:>~}~:>"
    # (typecase: the same with "~:<~^~W~^~@{ ~_~W~}~:>" clauses)
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_BLOCK, 3)
    out.newline(FILL)
    yield items.pop()
    out.indent(_INDENT_BLOCK, 1)
    while not items.exhausted():
        out.space()
        out.newline(LINEAR)
        yield _sub(clause_body, items.pop())


def _case_clause_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield _sub(_fill_body, items.pop())
    yield from _rest_separated(out, items, LINEAR)


def _typecase_clause_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    yield from _rest_separated(out, items, LINEAR)


def _defun_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^ ~@_~:I~W~^ ~:_~/SB-PRETTY:PPRINT-LAMBDA-LIST/~1I~@{ ~_~W~}~:>"
    yield from _definition_name(out, items)
    if items.exhausted():
        return
    yield from _definition_rest(out, items)


def _defmethod_with_qualifier_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^ ~@_~:I~W~^ ~W~^ ~:_~/SB-PRETTY:PPRINT-LAMBDA-LIST/~1I~@{ ~_~W~}~:>"
    yield from _definition_name(out, items)
    if items.exhausted():
        return
    out.space()
    yield items.pop()
    if items.exhausted():
        return
    yield from _definition_rest(out, items)


def _definition_name(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MISER)
    out.indent(_INDENT_CURRENT, 0)
    yield items.pop()


def _definition_rest(out: _Sink, items: _Cursor) -> Iterator[object]:
    out.space()
    out.newline(FILL)
    yield _sub(_lambda_list_body, items.pop())
    out.indent(_INDENT_BLOCK, 1)
    yield from _rest_separated(out, items, LINEAR)


def _defpackage_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~W~^ ~3I~:_~W~^~1I~@{~:@_~:<~^~W~^ ~:I~@_~@{~W~^ ~_~}~:>~}~:>"
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_BLOCK, 3)
    out.newline(FILL)
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 1)
    while not items.exhausted():
        out.newline(MANDATORY)
        yield _sub(_package_option_body, items.pop())


def _package_option_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_CURRENT, 0)
    out.newline(MISER)
    yield from _rest_joined(out, items, LINEAR)


def _destructuring_bind_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^~3I ~_~:/SB-PRETTY:PPRINT-LAMBDA-LIST/~^ ~_~W~^~1I~@{ ~_~W~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(LINEAR)
    yield _sub(_lambda_list_body, items.pop())
    if items.exhausted():
        return
    out.space()
    out.newline(LINEAR)
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 1)
    yield from _rest_separated(out, items, LINEAR)


def _do_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-do: the variable clauses one per line, then the end test, then a tagbody
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_CURRENT, 0)
    yield _sub(_do_variables_body, items.pop())
    if items.exhausted():
        return
    out.space()
    out.newline(LINEAR)
    yield _sub(_linear_body, items.pop())
    yield from _tagbody_rest(out, items)


def _do_variables_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~@{~:<~^~W~^ ~@_~:I~W~@{ ~_~W~}~:>~^~:@_~}"
    while not items.exhausted():
        yield _sub(_do_variable_body, items.pop())
        if items.exhausted():
            return
        out.newline(MANDATORY)


def _do_variable_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MISER)
    out.indent(_INDENT_CURRENT, 0)
    yield items.pop()
    yield from _rest_separated(out, items, LINEAR)


def _dolist_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-dolist: (dolist (var list) . tagbody)
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.indent(_INDENT_BLOCK, 3)
    out.space()
    out.newline(FILL)
    yield _sub(_dolist_header_body, items.pop())
    yield from _tagbody_rest(out, items)


def _dolist_header_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~^~W~^ ~:_~:I~W~@{ ~_~W~}"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(FILL)
    out.indent(_INDENT_CURRENT, 0)
    yield items.pop()
    yield from _rest_separated(out, items, LINEAR)


def _prog_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MISER)
    yield _sub(_fill_body, items.pop())
    yield from _tagbody_rest(out, items)


_LOOP_CLAUSE_NAMES = frozenset(
    "AND WITH FOR INITIALLY FINALLY DO DOING COLLECT COLLECTING APPEND APPENDING NCONC "
    "NCONCING COUNT COUNTING SUM SUMMING MAXIMIZE MAXIMIZING MINIMIZE MINIMIZING IF WHEN "
    "UNLESS END WHILE UNTIL REPEAT ALWAYS NEVER THEREIS".split())


def _extended_loop_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-extended-loop: every clause keyword (of any package) starts a line
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_CURRENT, 0)
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    while True:
        thing = items.pop()
        if type(thing) is Symbol and thing.name in _LOOP_CLAUSE_NAMES:
            out.newline(MANDATORY)
        yield thing
        if items.exhausted():
            return
        out.space()


def _if_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    # "~:<~^~W~^ ~:I~W~^ ~:@_~@{~W~^ ~:@_~}~:>"
    if items.exhausted():
        return
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.indent(_INDENT_CURRENT, 0)
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    out.newline(MANDATORY)
    yield from _rest_joined(out, items, MANDATORY)


def _macro_call_body(indentation: int, out: _Sink, items: _Cursor) -> Iterator[object]:
    # pprint-call-form for a macro with &body: the arguments before the body each on a line
    # (the first next to the name), then the body forms each on a line
    yield items.pop()
    if items.exhausted():
        return
    out.space()
    for index in range(indentation):
        if index:
            out.indent(_INDENT_BLOCK, 3)
            out.newline(MANDATORY)
        yield items.pop()
        if items.exhausted():
            return
    out.indent(_INDENT_BLOCK, 1)
    out.newline(MANDATORY)
    while True:
        yield items.pop()
        if items.exhausted():
            return
        out.newline(MANDATORY)


def _vector_body(out: _Sink, items: _Cursor) -> Iterator[object]:
    for index, item in enumerate(items.original.items):
        if index:
            out.write(" ")  # FORMAT " ~:_": a string
            out.newline(FILL)
        if items.left is not None and index >= items.left:
            yield _ELLIPSIS
            return
        yield item


def _array_request(array: LispArray) -> object:
    """`#2A((1 2) (3 4))`: rows break all together (linear), elements of a row fill lines."""
    rank = len(array.dimensions)
    if rank == 0:
        return _Prefixed("#0A", array.items[0])
    return _Sub(_array_level_body, (array.dimensions, array.items), f"#{rank}A(", ")",
                over_list=False)


def _array_level_body(out: _Sink, contents: _Cursor) -> Iterator[object]:
    """One level of an array's contents: (dimensions, row-major items) in `contents`."""
    dimensions, items = contents.original
    if len(dimensions) == 1:
        for index, item in enumerate(items):
            if index:
                out.write(" ")
                out.newline(FILL)
            yield item
        return
    rest = dimensions[1:]
    stride = math.prod(rest)
    for index in range(dimensions[0]):
        if index:
            out.write(" ")
            out.newline(LINEAR)
        yield _Sub(_array_level_body, (rest, items[index * stride:(index + 1) * stride]),
                   over_list=False)


# --- dispatch: which block printer prints a cons (SBCL's initial pprint-dispatch table) ----


def _request_for(obj: Cons | LispVector | LispArray, quote_sugar: bool) -> object:
    if type(obj) is LispVector:
        return _Sub(_vector_body, obj, "#(", ")", over_list=False)
    if type(obj) is LispArray:
        return _array_request(obj)
    head = obj.car
    if type(head) is Symbol:
        printer = _CONS_PRINTERS.get(head)
        if printer is not None:
            return printer(obj, quote_sugar)
        if head.package is COMMON_LISP and head.name not in _CL_UNBOUND:
            return _call_form_request(obj, head)
    return _Sub(_fill_body, obj)


def _call_form_request(obj: Cons, head: Symbol) -> _Sub:
    indentation = _CL_BODY_MACROS.get(head.name)
    if indentation is None:
        return _Sub(_fun_call_body, obj)
    return _Sub(partial(_macro_call_body, indentation), obj)


_QUOTE_SIGILS = {cl_symbol("QUOTE"): "'", cl_symbol("FUNCTION"): "#'", QUASIQUOTE: "`"}


def _quote_request(obj: Cons, quote_sugar: bool) -> object:
    if _singleton(obj.cdr) and (quote_sugar or obj.car is QUASIQUOTE):
        return _Prefixed(_QUOTE_SIGILS[obj.car], obj.cdr.car)
    return _Sub(_fill_body, obj)


def _comma_request(obj: Cons, quote_sugar: bool) -> object:
    if _singleton(obj.cdr):
        return _Prefixed("," if obj.car is UNQUOTE else ",@", obj.cdr.car)
    return _Sub(_fill_body, obj)


def _declare_request(obj: Cons, quote_sugar: bool) -> _Sub:
    # (declare (function f)) must not print as (declare #'f)
    return _Sub(_spread_fun_call_body, obj, quote_sugar=False)


def _flet_request(obj: Cons, quote_sugar: bool) -> _Sub:
    rest = obj.cdr
    if (type(rest) is Cons and type(rest.cdr) is Cons
            and rest.cdr.car is not KEYWORD.intern("IN")):
        return _Sub(_flet_body, obj)
    return _Sub(_function_name_body, obj)


def _defmethod_request(obj: Cons, quote_sugar: bool) -> _Sub:
    rest = obj.cdr
    if type(rest) is Cons and type(rest.cdr) is Cons and type(rest.cdr.car) is Cons:
        return _Sub(_defun_body, obj)
    return _Sub(_defmethod_with_qualifier_body, obj)


def _loop_request(obj: Cons, quote_sugar: bool) -> _Sub:
    clauses = obj.cdr
    if type(clauses) is not Cons or type(clauses.car) is Cons:
        return _Sub(_spread_fun_call_body, obj)
    return _Sub(_extended_loop_body, obj)


def _body_request(body: Body) -> Callable[[Cons, bool], _Sub]:
    return lambda obj, quote_sugar: _Sub(body, obj)


def _make_cons_printers() -> dict[Symbol, Callable[[Cons, bool], object]]:
    by_names = [
        ("LAMBDA", _body_request(_lambda_body)),
        ("DECLARE DECLAIM", _declare_request),
        ("BLOCK CATCH RETURN-FROM THROW EVAL-WHEN MULTIPLE-VALUE-CALL MULTIPLE-VALUE-PROG1 "
         "UNWIND-PROTECT DEFCONSTANT DEFPARAMETER DEFSTRUCT DEFVAR MULTIPLE-VALUE-SETQ PROG1 "
         "PPRINT-LOGICAL-BLOCK PRINT-UNREADABLE-OBJECT UNLESS WHEN WITH-COMPILATION-UNIT "
         "WITH-SIMPLE-RESTART WITH-HASH-TABLE-ITERATOR WITH-PACKAGE-ITERATOR "
         "WITH-INPUT-FROM-STRING WITH-OUTPUT-TO-STRING WITH-OPEN-FILE WITH-OPEN-STREAM",
         _body_request(_block_body)),
        ("FLET LABELS MACROLET", _flet_request),
        ("FUNCTION QUOTE", _quote_request),
        ("IF", _body_request(_if_body)),
        ("LET LET* SYMBOL-MACROLET", _body_request(_let_body)),
        ("LOCALLY PROGN STEP TIME WITH-STANDARD-IO-SYNTAX", _body_request(_linear_body)),
        ("PROGV", _body_request(partial(_two_header_body, LINEAR))),
        ("PROG2 MULTIPLE-VALUE-BIND", _body_request(partial(_two_header_body, FILL))),
        ("SETQ PSETQ SETF PSETF", _body_request(_setq_body)),
        ("TAGBODY", _body_request(_tagbody_body)),
        ("CASE CCASE ECASE", _body_request(partial(_case_body, _case_clause_body))),
        ("CTYPECASE ETYPECASE TYPECASE",
         _body_request(partial(_case_body, _typecase_clause_body))),
        ("DEFINE-MODIFY-MACRO DEFINE-SETF-EXPANDER DEFMACRO DEFSETF DEFTYPE DEFUN",
         _body_request(_defun_body)),
        ("DEFMETHOD", _defmethod_request),
        ("DEFPACKAGE", _body_request(_defpackage_body)),
        ("DESTRUCTURING-BIND", _body_request(_destructuring_bind_body)),
        ("DO DO*", _body_request(_do_body)),
        ("DO-ALL-SYMBOLS DO-EXTERNAL-SYMBOLS DO-SYMBOLS DOLIST DOTIMES",
         _body_request(_dolist_body)),
        ("LOOP", _loop_request),
        ("PROG PROG*", _body_request(_prog_body)),
    ]
    printers = {cl_symbol(name): printer for names, printer in by_names
                for name in names.split()}
    printers[QUASIQUOTE] = _quote_request
    printers[UNQUOTE] = printers[UNQUOTE_SPLICING] = _comma_request
    return printers


# --- the driver: runs block printers with an explicit stack --------------------------------


class _Frame:
    __slots__ = ("body", "suffix", "closing", "restore_sugar")

    def __init__(self, body: Iterator[object], suffix: str, restore_sugar: bool | None):
        self.body = body
        self.suffix = suffix
        self.closing = False  # a dotted tail was printed: the block ends
        self.restore_sugar = restore_sugar


class _Driver:
    """Prints one object to a sink, running the block printers without recursion."""

    def __init__(self, options: _Options, sink: _Sink):
        self.options = options
        self.sink = sink
        self.quote_sugar = True  # SBCL's *pprint-quote-with-syntactic-sugar*
        self.stack: list[_Frame] = []

    def run(self, obj: object) -> None:
        stack, sink = self.stack, self.sink
        self.start(obj)
        while stack and not sink.gave_up:
            frame = stack[-1]
            request = None if frame.closing else next(frame.body, None)
            if request is None:
                stack.pop()
                sink.end_block(frame.suffix)
                if frame.restore_sugar is not None:
                    self.quote_sugar = frame.restore_sugar
                continue
            if type(request) is _DottedTail:
                sink.write(". ")
                frame.closing = True
                request = request.tail
            elif request is _ELLIPSIS:
                sink.write(request.text)
                frame.closing = True
                continue
            self.start(request)

    def start(self, request: object) -> None:
        """Print an atom, or open the block (or prefix) a request or a compound object needs."""
        sink = self.sink
        while True:
            kind = type(request)
            printer = _ATOM_PRINTERS.get(kind)
            if printer is not None:  # the common case first
                sink.write_atom(request, printer(request, self.options), self.options)
                return
            if kind is Cons or kind is LispVector or kind is LispArray:
                request = _request_for(request, self.quote_sugar)
                continue
            if kind is _Sub:
                if request.over_list and not _is_block_list(request.obj):
                    request = request.obj
                    continue
                self.open_block(request)
                return
            if kind is _Prefixed:
                sink.write(request.prefix)
                sink.comma_pending = request.prefix == ","
                request = request.obj
                continue
            text = _atom_text(request, self.options)
            if text is not None:
                sink.write_atom(request, text, self.options)
                return
            request = _request_for(request, self.quote_sugar)  # a subclass of Cons

    def open_block(self, request: _Sub) -> None:
        level = self.options.level
        if level is not None and len(self.stack) >= level:
            self.sink.write("#")
            return
        restore = None
        if request.quote_sugar is not None:
            restore, self.quote_sugar = self.quote_sugar, request.quote_sugar
        self.sink.start_block(request.prefix)
        body = request.body(self.sink, _Cursor(request.obj, self.options.length))
        self.stack.append(_Frame(body, request.suffix, restore))


def _pretty_text(obj: object, options: _Options, column: int) -> str:
    if type(obj) is Cons and options.length is None and options.level is None:
        parts: list[str] = []
        if _plain_parts(obj, options, parts, 0):
            text = "".join(parts)
            if len(text) <= options.margin - column and "\n" not in text:
                return text
    line = _LineSink(options.margin - column)
    _Driver(options, line).run(obj)
    if not line.gave_up:
        return "".join(line.parts)
    layout = _LayoutSink(column, options.margin)
    _Driver(options, layout).run(obj)
    return layout.finish()


def _plain_parts(cell: Cons, options: _Options, parts: list[str], depth: int) -> bool:
    """The one-line text of plain data: proper lists of atoms and of such lists, whose heads
    have no printer of their own (so any block printer would only put spaces between the
    elements). False, with `parts` unfinished, for anything else.

    A shortcut for the most common case; the driver gives the same text, more slowly.
    """
    head = cell.car
    if type(head) is Symbol and (head in _CONS_PRINTERS or head.package is COMMON_LISP
                                 and head.name in _CL_BODY_MACROS):
        return False
    parts.append("(")
    while True:
        item = cell.car
        printer = _ATOM_PRINTERS.get(type(item))
        if printer is not None:
            parts.append(printer(item, options))
        elif type(item) is not Cons or depth > 50 or not _plain_parts(item, options, parts,
                                                                       depth + 1):
            return False
        cell = cell.cdr
        if cell is NIL:
            parts.append(")")
            return True
        if type(cell) is not Cons or _is_sugar_form(cell):
            return False
        parts.append(" ")


# --- sinks ---------------------------------------------------------------------------------


class _Sink:
    """Where block printers write: text, conditional newlines, indentation, logical blocks."""

    def __init__(self) -> None:
        self.gave_up = False
        self.comma_pending = False  # after ",": a following "." or "@" needs a space

    def write(self, text: str, chars: bool = False) -> None:
        """Write `text` as one string, or (`chars`) character by character."""
        if self.comma_pending and text:
            self.comma_pending = False
            if text[0] in ".@":
                self.put(" ", True)
        self.put(text, chars)

    def space(self) -> None:
        """The space block printers write between elements (SBCL writes a character)."""
        self.write(" ", True)

    def write_atom(self, obj: object, text: str, options: _Options) -> None:
        self.write(text)

    def put(self, text: str, chars: bool) -> None:
        raise NotImplementedError

    def newline(self, kind: str) -> None:
        raise NotImplementedError

    def indent(self, kind: str, amount: int) -> None:
        raise NotImplementedError

    def start_block(self, prefix: str) -> None:
        raise NotImplementedError

    def end_block(self, suffix: str) -> None:
        raise NotImplementedError


class _LineSink(_Sink):
    """Everything on one line, giving up as soon as that cannot be the layout's result."""

    def __init__(self, room: int):
        super().__init__()
        self.parts: list[str] = []
        self.room = room

    def put(self, text: str, chars: bool) -> None:
        self.parts.append(text)
        self.room -= len(text)
        if self.room < 0 or "\n" in text:
            self.gave_up = True

    def write_atom(self, obj: object, text: str, options: _Options) -> None:
        if self.comma_pending:
            self.write(text)
            return
        self.parts.append(text)  # `put`, inlined: printing is hot
        self.room -= len(text)
        if self.room < 0 or "\n" in text:
            self.gave_up = True

    def space(self) -> None:
        self.parts.append(" ")
        self.room -= 1
        if self.room < 0:
            self.gave_up = True

    def newline(self, kind: str) -> None:
        if kind is MANDATORY:
            self.gave_up = True

    def indent(self, kind: str, amount: int) -> None:
        pass

    def start_block(self, prefix: str) -> None:
        self.write(prefix)

    def end_block(self, suffix: str) -> None:
        self.write(suffix)


class _Op:
    """An operation queued by the layout engine until it can decide where lines break."""

    __slots__ = ("kind", "posn", "depth", "section_end", "block_end", "amount")

    def __init__(self, kind: str, posn: int, depth: int = 0, amount: int = 0):
        self.kind = kind
        self.posn = posn  # position in the output stream, counting every character written
        self.depth = depth
        self.section_end: _Op | None = None
        self.block_end: _Op | None = None
        self.amount = amount


class _Block:
    """A logical block that has been laid out over more than one line."""

    __slots__ = ("start_column", "indentation", "section_start_line")

    def __init__(self, start_column: int, indentation: int, section_start_line: int):
        self.start_column = start_column
        self.indentation = indentation
        self.section_start_line = section_start_line


class _LayoutSink(_Sink):
    """SBCL's pretty stream: Waters' XP layout with a queue of pending operations.

    A section is the output from a conditional newline (or a block start) to the next
    conditional newline at the same or an outer depth; when a newline must be decided, the
    engine checks whether its section ends within the line. Decisions are made in order, as
    soon as they can be (when a newline is queued), exactly when SBCL makes them.
    """

    def __init__(self, column: int, margin: int = LINE_LENGTH):
        super().__init__()
        self.margin = margin
        self.lines: list[str] = []
        self.buffer = ""  # text not yet output, starting at column `buffer_column`
        self.capacity = 128  # the size SBCL's buffer would have: it is flushed when full
        self.buffer_posn = 0  # stream position of buffer[0]
        self.buffer_column = column
        self.line_number = 0
        self.blocks = [_Block(0, 0, 0)]
        self.queue: deque[_Op] = deque()
        self.pending_blocks: list[_Op] = []  # queued block starts whose block is still open
        self.open_sections: list[list[_Op]] = []  # by depth: section starts not yet ended

    def finish(self) -> str:
        self.maybe_output(force=False)
        return "".join(self.lines) + self.buffer

    def posn(self) -> int:
        return self.buffer_posn + len(self.buffer)

    def column(self, posn: int) -> int:
        return self.buffer_column + posn - self.buffer_posn

    def write_atom(self, obj: object, text: str, options: _Options) -> None:
        for piece, chars in _atom_pieces(obj, text, options):
            self.write(piece, chars)

    def put(self, text: str, chars: bool) -> None:
        first, *more = text.split("\n")
        self.fill(first, chars)
        for line in more:
            self.newline(LITERAL)
            self.fill(line, chars)

    def fill(self, text: str, chars: bool) -> None:
        """Add text to the buffer, making room as SBCL's PRETTY-SOUT (or PRETTY-OUT) does."""
        if not text:
            return
        start = 0
        while start < len(text):
            count = min(self.make_room(len(text) - start), len(text) - start)
            self.buffer += text[start:start + count]
            start += count
        if not chars:
            self.make_room(0)  # PRETTY-SOUT asks for room once more after its last chunk

    def make_room(self, wanted: int) -> int:
        """SBCL's ENSURE-SPACE-IN-BUFFER: a full buffer longer than a line is flushed."""
        while len(self.buffer) >= self.capacity:
            if len(self.buffer) <= self.margin:
                self.capacity = max(self.capacity * 2, self.capacity + wanted * 5 // 4)
                break
            if not self.maybe_output(force=False):
                self.output_partial_line()
        return self.capacity - len(self.buffer)

    def output_partial_line(self) -> None:
        count = self.queue[0].posn - self.buffer_posn if self.queue else len(self.buffer)
        self.lines.append(self.buffer[:count])
        self.buffer = self.buffer[count:]
        self.buffer_posn += count
        self.buffer_column += count

    def newline(self, kind: str) -> None:
        op = _Op(kind, self.posn(), len(self.pending_blocks))
        self.end_sections(op)
        self.open_section(op)
        self.queue.append(op)
        self.maybe_output(force=kind is MANDATORY or kind is LITERAL)

    def indent(self, kind: str, amount: int) -> None:
        self.queue.append(_Op(kind, self.posn(), amount=amount))

    def start_block(self, prefix: str) -> None:
        self.write(prefix)
        op = _Op(_BLOCK_START, self.posn(), len(self.pending_blocks))
        self.open_section(op)
        self.queue.append(op)
        self.pending_blocks.append(op)

    def end_block(self, suffix: str) -> None:
        start = self.pending_blocks.pop()
        start.block_end = op = _Op(_BLOCK_END, self.posn())
        self.queue.append(op)
        self.write(suffix)

    def open_section(self, op: _Op) -> None:
        sections = self.open_sections
        while len(sections) <= op.depth:
            sections.append([])
        sections[op.depth].append(op)

    def end_sections(self, newline: _Op) -> None:
        """A newline ends every open section at its depth or deeper."""
        sections = self.open_sections
        for depth in range(newline.depth, len(sections)):
            for op in sections[depth]:
                op.section_end = newline
        del sections[newline.depth:]

    def maybe_output(self, force: bool) -> bool:
        """Decide queued operations in order, until one cannot be decided yet.

        Whether a line was output.
        """
        queue = self.queue
        output_any = False
        while queue:
            op = queue[0]
            kind = op.kind
            if kind is _BLOCK_START:
                fits = self.fits(op.section_end, force)
                if fits is None:
                    return output_any
                queue.popleft()
                if fits:  # the whole block goes on this line: nothing in it needs deciding
                    while queue.popleft() is not op.block_end:
                        pass
                else:
                    self.start_multiline_block(self.column(op.posn))
            elif kind is _BLOCK_END:
                queue.popleft()
                self.blocks.pop()
            elif kind is _INDENT_BLOCK or kind is _INDENT_CURRENT:
                queue.popleft()
                self.set_indentation(op)
            else:
                breaks = self.newline_breaks(op, force)
                if breaks is None:
                    return output_any
                queue.popleft()
                if breaks:
                    self.output_line(op)
                    output_any = True
        return output_any

    def fits(self, section_end: _Op | None, force: bool) -> bool | None:
        """Whether a section ends within the line; None while that is not known yet."""
        if section_end is not None:
            return self.column(section_end.posn) <= self.margin
        if force or self.column(self.posn()) > self.margin:
            return False
        return None

    def newline_breaks(self, op: _Op, force: bool) -> bool | None:
        if op.kind is FILL:
            if self.line_number > self.blocks[-1].section_start_line:
                return True  # the preceding section took more than one line
            fits = self.fits(op.section_end, force)
            return None if fits is None else not fits
        # A linear newline is only reached in a block that did not fit on its line; miser
        # newlines never break (*print-miser-width* is NIL).
        return op.kind is not MISER

    def start_multiline_block(self, column: int) -> None:
        self.blocks.append(_Block(column, max(0, column), self.line_number))

    def set_indentation(self, op: _Op) -> None:
        block = self.blocks[-1]
        base = block.start_column if op.kind is _INDENT_BLOCK else self.column(op.posn)
        block.indentation = max(0, base + op.amount)

    def output_line(self, newline: _Op) -> None:
        consumed = newline.posn - self.buffer_posn
        literal = newline.kind is LITERAL
        line = self.buffer[:consumed]
        self.lines.append(line if literal else line.rstrip(" "))
        self.lines.append("\n")
        self.line_number += 1
        block = self.blocks[-1]
        indentation = 0 if literal else block.indentation
        self.buffer = " " * indentation + self.buffer[consumed:]
        if len(self.buffer) > self.capacity:
            self.capacity = max(self.capacity * 2,
                                self.capacity + (len(self.buffer) - self.capacity) * 5 // 4)
        self.buffer_posn += consumed - indentation
        self.buffer_column = 0
        if not literal:
            block.section_start_line = self.line_number


_CONS_PRINTERS = _make_cons_printers()


# --- data taken from SBCL 2.2.9 --------------------------------------------------------------

# The external COMMON-LISP symbols that are not FBOUNDP (every other one is).
_CL_UNBOUND = frozenset("""
    &ALLOW-OTHER-KEYS &AUX &BODY &ENVIRONMENT &KEY &OPTIONAL &REST &WHOLE ** ***
    *BREAK-ON-SIGNALS* *COMPILE-FILE-PATHNAME* *COMPILE-FILE-TRUENAME* *COMPILE-PRINT*
    *COMPILE-VERBOSE* *DEBUG-IO* *DEBUGGER-HOOK* *DEFAULT-PATHNAME-DEFAULTS* *ERROR-OUTPUT*
    *FEATURES* *GENSYM-COUNTER* *LOAD-PATHNAME* *LOAD-PRINT* *LOAD-TRUENAME* *LOAD-VERBOSE*
    *MACROEXPAND-HOOK* *MODULES* *PACKAGE* *PRINT-ARRAY* *PRINT-BASE* *PRINT-CASE* *PRINT-CIRCLE*
    *PRINT-ESCAPE* *PRINT-GENSYM* *PRINT-LENGTH* *PRINT-LEVEL* *PRINT-LINES* *PRINT-MISER-WIDTH*
    *PRINT-PPRINT-DISPATCH* *PRINT-PRETTY* *PRINT-RADIX* *PRINT-READABLY* *PRINT-RIGHT-MARGIN*
    *QUERY-IO* *RANDOM-STATE* *READ-BASE* *READ-DEFAULT-FLOAT-FORMAT* *READ-EVAL* *READ-SUPPRESS*
    *READTABLE* *STANDARD-INPUT* *STANDARD-OUTPUT* *TERMINAL-IO* *TRACE-OUTPUT* ++ +++ // ///
    ARITHMETIC-ERROR ARRAY ARRAY-DIMENSION-LIMIT ARRAY-RANK-LIMIT ARRAY-TOTAL-SIZE-LIMIT BASE-CHAR
    BASE-STRING BIGNUM BIT-VECTOR BOOLE-1 BOOLE-2 BOOLE-AND BOOLE-ANDC1 BOOLE-ANDC2 BOOLE-C1
    BOOLE-C2 BOOLE-CLR BOOLE-EQV BOOLE-IOR BOOLE-NAND BOOLE-NOR BOOLE-ORC1 BOOLE-ORC2 BOOLE-SET
    BOOLE-XOR BOOLEAN BROADCAST-STREAM BUILT-IN-CLASS CALL-ARGUMENTS-LIMIT CALL-NEXT-METHOD
    CELL-ERROR CHAR-CODE-LIMIT CLASS COMPILATION-SPEED COMPILED-FUNCTION COMPILER-MACRO
    CONCATENATED-STREAM CONDITION CONTROL-ERROR DEBUG DECLARATION DECLARE DIVISION-BY-ZERO
    DOUBLE-FLOAT DOUBLE-FLOAT-EPSILON DOUBLE-FLOAT-NEGATIVE-EPSILON DYNAMIC-EXTENT ECHO-STREAM
    END-OF-FILE EXTENDED-CHAR FILE-ERROR FILE-STREAM FIXNUM FLOATING-POINT-INEXACT
    FLOATING-POINT-INVALID-OPERATION FLOATING-POINT-OVERFLOW FLOATING-POINT-UNDERFLOW FTYPE
    GENERIC-FUNCTION HASH-TABLE IGNORABLE IGNORE INLINE INTEGER INTERNAL-TIME-UNITS-PER-SECOND
    KEYWORD LAMBDA-LIST-KEYWORDS LAMBDA-PARAMETERS-LIMIT LEAST-NEGATIVE-DOUBLE-FLOAT
    LEAST-NEGATIVE-LONG-FLOAT LEAST-NEGATIVE-NORMALIZED-DOUBLE-FLOAT
    LEAST-NEGATIVE-NORMALIZED-LONG-FLOAT LEAST-NEGATIVE-NORMALIZED-SHORT-FLOAT
    LEAST-NEGATIVE-NORMALIZED-SINGLE-FLOAT LEAST-NEGATIVE-SHORT-FLOAT LEAST-NEGATIVE-SINGLE-FLOAT
    LEAST-POSITIVE-DOUBLE-FLOAT LEAST-POSITIVE-LONG-FLOAT LEAST-POSITIVE-NORMALIZED-DOUBLE-FLOAT
    LEAST-POSITIVE-NORMALIZED-LONG-FLOAT LEAST-POSITIVE-NORMALIZED-SHORT-FLOAT
    LEAST-POSITIVE-NORMALIZED-SINGLE-FLOAT LEAST-POSITIVE-SHORT-FLOAT LEAST-POSITIVE-SINGLE-FLOAT
    LONG-FLOAT LONG-FLOAT-EPSILON LONG-FLOAT-NEGATIVE-EPSILON MAKE-METHOD METHOD
    METHOD-COMBINATION MOST-NEGATIVE-DOUBLE-FLOAT MOST-NEGATIVE-FIXNUM MOST-NEGATIVE-LONG-FLOAT
    MOST-NEGATIVE-SHORT-FLOAT MOST-NEGATIVE-SINGLE-FLOAT MOST-POSITIVE-DOUBLE-FLOAT
    MOST-POSITIVE-FIXNUM MOST-POSITIVE-LONG-FLOAT MOST-POSITIVE-SHORT-FLOAT
    MOST-POSITIVE-SINGLE-FLOAT MULTIPLE-VALUES-LIMIT NEXT-METHOD-P NIL NOTINLINE NUMBER OPTIMIZE
    OTHERWISE PACKAGE PACKAGE-ERROR PARSE-ERROR PI PRINT-NOT-READABLE PROGRAM-ERROR RANDOM-STATE
    RATIO READER-ERROR READTABLE REAL RESTART SAFETY SATISFIES SEQUENCE SERIOUS-CONDITION
    SHORT-FLOAT SHORT-FLOAT-EPSILON SHORT-FLOAT-NEGATIVE-EPSILON SIGNED-BYTE SIMPLE-ARRAY
    SIMPLE-BASE-STRING SIMPLE-BIT-VECTOR SIMPLE-CONDITION SIMPLE-ERROR SIMPLE-STRING
    SIMPLE-TYPE-ERROR SIMPLE-VECTOR SIMPLE-WARNING SINGLE-FLOAT SINGLE-FLOAT-EPSILON
    SINGLE-FLOAT-NEGATIVE-EPSILON SPACE SPECIAL SPEED STANDARD STANDARD-CHAR STANDARD-CLASS
    STANDARD-GENERIC-FUNCTION STANDARD-METHOD STANDARD-OBJECT STORAGE-CONDITION STREAM
    STREAM-ERROR STRING-STREAM STRUCTURE STRUCTURE-CLASS STRUCTURE-OBJECT STYLE-WARNING SYMBOL
    SYNONYM-STREAM T TWO-WAY-STREAM TYPE TYPE-ERROR UNBOUND-SLOT UNBOUND-VARIABLE
    UNDEFINED-FUNCTION UNSIGNED-BYTE VARIABLE WARNING
""".split())

# COMMON-LISP macros with &BODY: how many arguments come before the body
# (SB-PRETTY::MACRO-INDENTATION).
_CL_BODY_MACROS = {name: int(count) for name, count in (entry.split(":") for entry in """
    CASE:1 CCASE:1 CTYPECASE:1 DEFGENERIC:2 DEFINE-COMPILER-MACRO:2 DEFINE-CONDITION:3
    DEFINE-METHOD-COMBINATION:1 DEFINE-SETF-EXPANDER:2 DEFMACRO:2 DEFTYPE:2 DEFUN:2
    DESTRUCTURING-BIND:2 DO:2 DO*:2 DO-ALL-SYMBOLS:1 DO-EXTERNAL-SYMBOLS:1 DO-SYMBOLS:1 DOLIST:1
    DOTIMES:1 ECASE:1 ETYPECASE:1 HANDLER-BIND:1 LAMBDA:1 MULTIPLE-VALUE-BIND:2
    PPRINT-LOGICAL-BLOCK:1 PRINT-UNREADABLE-OBJECT:1 PROG:1 PROG*:1 PROG1:1 PROG2:2 RESTART-BIND:1
    RESTART-CASE:1 TYPECASE:1 UNLESS:1 WHEN:1 WITH-ACCESSORS:2 WITH-COMPILATION-UNIT:1
    WITH-CONDITION-RESTARTS:2 WITH-HASH-TABLE-ITERATOR:1 WITH-INPUT-FROM-STRING:1 WITH-OPEN-FILE:1
    WITH-OPEN-STREAM:1 WITH-OUTPUT-TO-STRING:1 WITH-PACKAGE-ITERATOR:1 WITH-SIMPLE-RESTART:1
    WITH-SLOTS:2 WITH-STANDARD-IO-SYNTAX:0
""".split())}

# The names of characters 0-32 and 127-159 (the others below 256 are their Unicode names).
_LOW_CHAR_NAMES = dict(zip(list(range(33)) + list(range(127, 160)), """
    Nul Soh Stx Etx Eot Enq Ack Bel Backspace Tab Newline Vt Page Return So Si Dle Dc1 Dc2 Dc3 Dc4
    Nak Syn Etb Can Em Sub Esc Fs Gs Rs Us Space Rubout C80 C81 Break-Permitted No-Break-Permitted
    C84 Next-Line Start-Selected-Area End-Selected-Area Character-Tabulation-Set
    Character-Tabulation-With-Justification Line-Tabulation-Set Partial-Line-Forward
    Partial-Line-Backward Reverse-Linefeed Single-Shift-Two Single-Shift-Three
    Device-Control-String Private-Use-One Private-Use-Two Set-Transmit-State Cancel-Character
    Message-Waiting Start-Guarded-Area End-Guarded-Area Start-String C99
    Single-Character-Introducer Control-Sequence-Introducer String-Terminator
    Operating-System-Command Privacy-Message Application-Program-Command
""".split(), strict=True))


def _parse_ranges(text: str) -> tuple[list[int], list[int]]:
    starts, ends = [], []
    for entry in text.split():
        first, _, last = entry.partition("-")
        starts.append(int(first, 16))
        ends.append(int(last or first, 16))
    return starts, ends


# The code points from 256 up that SBCL's Unicode tables name (others are named U<hex>).
_SBCL_NAMED_STARTS, _SBCL_NAMED_ENDS = _parse_ranges("""
    100-377 37A-37F 384-38A 38C 38E-3A1 3A3-52F 531-556 559-55F 561-587 589-58A 58D-58F 591-5C7
    5D0-5EA 5F0-5F4 600-61C 61E-70D 70F-74A 74D-7B1 7C0-7FA 800-82D 830-83E 840-85B 85E 860-86A
    8A0-8B4 8B6-8BD 8D4-983 985-98C 98F-990 993-9A8 9AA-9B0 9B2 9B6-9B9 9BC-9C4 9C7-9C8 9CB-9CE
    9D7 9DC-9DD 9DF-9E3 9E6-9FD A01-A03 A05-A0A A0F-A10 A13-A28 A2A-A30 A32-A33 A35-A36 A38-A39
    A3C A3E-A42 A47-A48 A4B-A4D A51 A59-A5C A5E A66-A75 A81-A83 A85-A8D A8F-A91 A93-AA8 AAA-AB0
    AB2-AB3 AB5-AB9 ABC-AC5 AC7-AC9 ACB-ACD AD0 AE0-AE3 AE6-AF1 AF9-AFF B01-B03 B05-B0C B0F-B10
    B13-B28 B2A-B30 B32-B33 B35-B39 B3C-B44 B47-B48 B4B-B4D B56-B57 B5C-B5D B5F-B63 B66-B77
    B82-B83 B85-B8A B8E-B90 B92-B95 B99-B9A B9C B9E-B9F BA3-BA4 BA8-BAA BAE-BB9 BBE-BC2 BC6-BC8
    BCA-BCD BD0 BD7 BE6-BFA C00-C03 C05-C0C C0E-C10 C12-C28 C2A-C39 C3D-C44 C46-C48 C4A-C4D
    C55-C56 C58-C5A C60-C63 C66-C6F C78-C83 C85-C8C C8E-C90 C92-CA8 CAA-CB3 CB5-CB9 CBC-CC4
    CC6-CC8 CCA-CCD CD5-CD6 CDE CE0-CE3 CE6-CEF CF1-CF2 D00-D03 D05-D0C D0E-D10 D12-D44 D46-D48
    D4A-D4F D54-D63 D66-D7F D82-D83 D85-D96 D9A-DB1 DB3-DBB DBD DC0-DC6 DCA DCF-DD4 DD6 DD8-DDF
    DE6-DEF DF2-DF4 E01-E3A E3F-E5B E81-E82 E84 E87-E88 E8A E8D E94-E97 E99-E9F EA1-EA3 EA5 EA7
    EAA-EAB EAD-EB9 EBB-EBD EC0-EC4 EC6 EC8-ECD ED0-ED9 EDC-EDF F00-F47 F49-F6C F71-F97 F99-FBC
    FBE-FCC FCE-FDA 1000-10C5 10C7 10CD 10D0-1248 124A-124D 1250-1256 1258 125A-125D 1260-1288
    128A-128D 1290-12B0 12B2-12B5 12B8-12BE 12C0 12C2-12C5 12C8-12D6 12D8-1310 1312-1315 1318-135A
    135D-137C 1380-1399 13A0-13F5 13F8-13FD 1400-169C 16A0-16F8 1700-170C 170E-1714 1720-1736
    1740-1753 1760-176C 176E-1770 1772-1773 1780-17DD 17E0-17E9 17F0-17F9 1800-180E 1810-1819
    1820-1877 1880-18AA 18B0-18F5 1900-191E 1920-192B 1930-193B 1940 1944-196D 1970-1974 1980-19AB
    19B0-19C9 19D0-19DA 19DE-1A1B 1A1E-1A5E 1A60-1A7C 1A7F-1A89 1A90-1A99 1AA0-1AAD 1AB0-1ABE
    1B00-1B4B 1B50-1B7C 1B80-1BF3 1BFC-1C37 1C3B-1C49 1C4D-1C88 1CC0-1CC7 1CD0-1CF9 1D00-1DF9
    1DFB-1F15 1F18-1F1D 1F20-1F45 1F48-1F4D 1F50-1F57 1F59 1F5B 1F5D 1F5F-1F7D 1F80-1FB4 1FB6-1FC4
    1FC6-1FD3 1FD6-1FDB 1FDD-1FEF 1FF2-1FF4 1FF6-1FFE 2000-2064 2066-2071 2074-208E 2090-209C
    20A0-20BF 20D0-20F0 2100-218B 2190-2426 2440-244A 2460-2B73 2B76-2B95 2B98-2BB9 2BBD-2BC8
    2BCA-2BD2 2BEC-2BEF 2C00-2C2E 2C30-2C5E 2C60-2CF3 2CF9-2D25 2D27 2D2D 2D30-2D67 2D6F-2D70
    2D7F-2D96 2DA0-2DA6 2DA8-2DAE 2DB0-2DB6 2DB8-2DBE 2DC0-2DC6 2DC8-2DCE 2DD0-2DD6 2DD8-2DDE
    2DE0-2E49 2E80-2E99 2E9B-2EF3 2F00-2FD5 2FF0-2FFB 3000-303F 3041-3096 3099-30FF 3105-312E
    3131-318E 3190-31BA 31C0-31E3 31F0-321E 3220-32FE 3300-33FF 4DC0-4DFF A000-A48C A490-A4C6
    A4D0-A62B A640-A6F7 A700-A7AE A7B0-A7B7 A7F7-A82B A830-A839 A840-A877 A880-A8C5 A8CE-A8D9
    A8E0-A8FD A900-A953 A95F-A97C A980-A9CD A9CF-A9D9 A9DE-A9FE AA00-AA36 AA40-AA4D AA50-AA59
    AA5C-AAC2 AADB-AAF6 AB01-AB06 AB09-AB0E AB11-AB16 AB20-AB26 AB28-AB2E AB30-AB65 AB70-ABED
    ABF0-ABF9 AC00-D7A3 D7B0-D7C6 D7CB-D7FB F900-FA6D FA70-FAD9 FB00-FB06 FB13-FB17 FB1D-FB36
    FB38-FB3C FB3E FB40-FB41 FB43-FB44 FB46-FBC1 FBD3-FD3F FD50-FD8F FD92-FDC7 FDF0-FDFD FE00-FE19
    FE20-FE52 FE54-FE66 FE68-FE6B FE70-FE74 FE76-FEFC FEFF FF01-FFBE FFC2-FFC7 FFCA-FFCF FFD2-FFD7
    FFDA-FFDC FFE0-FFE6 FFE8-FFEE FFF9-FFFD 10000-1000B 1000D-10026 10028-1003A 1003C-1003D
    1003F-1004D 10050-1005D 10080-100FA 10100-10102 10107-10133 10137-1018E 10190-1019B 101A0
    101D0-101FD 10280-1029C 102A0-102D0 102E0-102FB 10300-10323 1032D-1034A 10350-1037A
    10380-1039D 1039F-103C3 103C8-103D5 10400-1049D 104A0-104A9 104B0-104D3 104D8-104FB
    10500-10527 10530-10563 1056F 10600-10736 10740-10755 10760-10767 10800-10805 10808
    1080A-10835 10837-10838 1083C 1083F-10855 10857-1089E 108A7-108AF 108E0-108F2 108F4-108F5
    108FB-1091B 1091F-10939 1093F 10980-109B7 109BC-109CF 109D2-10A03 10A05-10A06 10A0C-10A13
    10A15-10A17 10A19-10A33 10A38-10A3A 10A3F-10A47 10A50-10A58 10A60-10A9F 10AC0-10AE6
    10AEB-10AF6 10B00-10B35 10B39-10B55 10B58-10B72 10B78-10B91 10B99-10B9C 10BA9-10BAF
    10C00-10C48 10C80-10CB2 10CC0-10CF2 10CFA-10CFF 10E60-10E7E 11000-1104D 11052-1106F
    1107F-110C1 110D0-110E8 110F0-110F9 11100-11134 11136-11143 11150-11176 11180-111CD
    111D0-111DF 111E1-111F4 11200-11211 11213-1123E 11280-11286 11288 1128A-1128D 1128F-1129D
    1129F-112A9 112B0-112EA 112F0-112F9 11300-11303 11305-1130C 1130F-11310 11313-11328
    1132A-11330 11332-11333 11335-11339 1133C-11344 11347-11348 1134B-1134D 11350 11357
    1135D-11363 11366-1136C 11370-11374 11400-11459 1145B 1145D 11480-114C7 114D0-114D9
    11580-115B5 115B8-115DD 11600-11644 11650-11659 11660-1166C 11680-116B7 116C0-116C9
    11700-11719 1171D-1172B 11730-1173F 118A0-118F2 118FF 11A00-11A47 11A50-11A83 11A86-11A9C
    11A9E-11AA2 11AC0-11AF8 11C00-11C08 11C0A-11C36 11C38-11C45 11C50-11C6C 11C70-11C8F
    11C92-11CA7 11CA9-11CB6 11D00-11D06 11D08-11D09 11D0B-11D36 11D3A 11D3C-11D3D 11D3F-11D47
    11D50-11D59 12000-12399 12400-1246E 12470-12474 12480-12543 13000-1342E 14400-14646
    16800-16A38 16A40-16A5E 16A60-16A69 16A6E-16A6F 16AD0-16AED 16AF0-16AF5 16B00-16B45
    16B50-16B59 16B5B-16B61 16B63-16B77 16B7D-16B8F 16F00-16F44 16F50-16F7E 16F8F-16F9F
    16FE0-16FE1 18800-18AF2 1B000-1B11E 1B170-1B2FB 1BC00-1BC6A 1BC70-1BC7C 1BC80-1BC88
    1BC90-1BC99 1BC9C-1BCA3 1D000-1D0F5 1D100-1D126 1D129-1D1E8 1D200-1D245 1D300-1D356
    1D360-1D371 1D400-1D454 1D456-1D49C 1D49E-1D49F 1D4A2 1D4A5-1D4A6 1D4A9-1D4AC 1D4AE-1D4B9
    1D4BB 1D4BD-1D4C3 1D4C5-1D505 1D507-1D50A 1D50D-1D514 1D516-1D51C 1D51E-1D539 1D53B-1D53E
    1D540-1D544 1D546 1D54A-1D550 1D552-1D6A5 1D6A8-1D7CB 1D7CE-1DA8B 1DA9B-1DA9F 1DAA1-1DAAF
    1E000-1E006 1E008-1E018 1E01B-1E021 1E023-1E024 1E026-1E02A 1E800-1E8C4 1E8C7-1E8D6
    1E900-1E94A 1E950-1E959 1E95E-1E95F 1EE00-1EE03 1EE05-1EE1F 1EE21-1EE22 1EE24 1EE27
    1EE29-1EE32 1EE34-1EE37 1EE39 1EE3B 1EE42 1EE47 1EE49 1EE4B 1EE4D-1EE4F 1EE51-1EE52 1EE54
    1EE57 1EE59 1EE5B 1EE5D 1EE5F 1EE61-1EE62 1EE64 1EE67-1EE6A 1EE6C-1EE72 1EE74-1EE77
    1EE79-1EE7C 1EE7E 1EE80-1EE89 1EE8B-1EE9B 1EEA1-1EEA3 1EEA5-1EEA9 1EEAB-1EEBB 1EEF0-1EEF1
    1F000-1F02B 1F030-1F093 1F0A0-1F0AE 1F0B1-1F0BF 1F0C1-1F0CF 1F0D1-1F0F5 1F100-1F10C
    1F110-1F12E 1F130-1F16B 1F170-1F1AC 1F1E6-1F202 1F210-1F23B 1F240-1F248 1F250-1F251
    1F260-1F265 1F300-1F6D4 1F6E0-1F6EC 1F6F0-1F6F8 1F700-1F773 1F780-1F7D4 1F800-1F80B
    1F810-1F847 1F850-1F859 1F860-1F887 1F890-1F8AD 1F900-1F90B 1F910-1F93E 1F940-1F94C
    1F950-1F96B 1F980-1F997 1F9C0 1F9D0-1F9E6 2F800-2FA1D E0001 E0020-E007F E0100-E01EF
""")
