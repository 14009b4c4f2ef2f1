"""Strings and characters: designators, comparison, case, trimming, character predicates.

Strings are Python `str`, characters `Char`. Case conversion maps a character only when its
upper and lower case forms map back to each other one to one (as SBCL does for nearly every
character; SBCL additionally maps titlecase digraphs such as U+01C5, which stay unchanged here).
Case-insensitive comparisons fold to lower case, like SBCL's CHAR-LESSP.
"""

from __future__ import annotations

import unicodedata
from collections.abc import Callable
from itertools import pairwise

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    LispVector,
    Symbol,
    as_bool,
    cl_symbol,
    iter_list,
    lisp_list,
)
from cram_sfi.lisp.printer import char_name
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    Values,
    builtin,
    parse_keywords,
    type_error,
)

CHAR_CODE_LIMIT = 0x110000
WHITESPACE = " \t\n\r\f\v"


# --- checks and designators ---------------------------------------------------------------------

def require_string(value: object) -> str:
    if type(value) is not str:
        raise type_error(value, "STRING")
    return value


def require_char(value: object) -> Char:
    if type(value) is not Char:
        raise type_error(value, "CHARACTER")
    return value


def string_designator(value: object) -> str:
    """The string named by a string designator: a string, a symbol or a character."""
    if type(value) is str:
        return value
    if type(value) is Symbol:
        return value.name
    if type(value) is Char:
        return value.char
    raise type_error(value, "STRING")


def bounding_indices(length: int, start: object, end: object) -> tuple[int, int]:
    """Validated :start and :end (NIL meaning the length) for a sequence of `length` items."""
    end = length if end is NIL else end
    if type(start) is not int or type(end) is not int or not 0 <= start <= end <= length:
        raise LispError("TYPE-ERROR", f"The bounding indices {start} and {end} are bad for a "
                                      f"sequence of length {length}.",
                        DATUM=end, EXPECTED_TYPE=lisp_list([cl_symbol("INTEGER"), 0, length]))
    return start, end


def index_error(index: object, length: int) -> LispError:
    """The TYPE-ERROR for an index outside a sequence of `length` items."""
    return LispError("TYPE-ERROR", f"Invalid index {index}, should be a non-negative integer "
                                   f"below {length}.",
                     DATUM=index,
                     EXPECTED_TYPE=lisp_list([cl_symbol("INTEGER"), 0, lisp_list([length])]))


def _bounded_string(value: object, start: object, end: object) -> tuple[str, int, int]:
    string = string_designator(value)
    return (string, *bounding_indices(len(string), start, end))


@builtin("STRING")
def lisp_string(value: object) -> str:
    return string_designator(value)


@builtin("STRINGP")
def stringp(value: object) -> object:
    return as_bool(type(value) is str or (type(value) is HeapArray and value.is_string))


@builtin("SIMPLE-STRING-P")
def simple_string_p(value: object) -> object:
    return as_bool(type(value) is str)


@builtin("CHARACTERP")
def characterp(value: object) -> object:
    return as_bool(type(value) is Char)


# --- character case -----------------------------------------------------------------------------

def upcase(char: str) -> str:
    upper = char.upper()
    return upper if len(upper) == 1 and upper.lower() == char else char


def downcase(char: str) -> str:
    lower = char.lower()
    return lower if len(lower) == 1 and lower.upper() == char else char


def char_equal_fold(char: Char) -> int:
    """The code a case-insensitive comparison uses for `char`."""
    return ord(downcase(char.char))


@builtin("CHAR-UPCASE")
def char_upcase(char: object) -> Char:
    return Char(ord(upcase(require_char(char).char)))


@builtin("CHAR-DOWNCASE")
def char_downcase(char: object) -> Char:
    return Char(ord(downcase(require_char(char).char)))


@builtin("UPPER-CASE-P")
def upper_case_p(char: object) -> object:
    text = require_char(char).char
    return as_bool(downcase(text) != text)


@builtin("LOWER-CASE-P")
def lower_case_p(char: object) -> object:
    text = require_char(char).char
    return as_bool(upcase(text) != text)


@builtin("BOTH-CASE-P")
def both_case_p(char: object) -> object:
    text = require_char(char).char
    return as_bool(upcase(text) != text or downcase(text) != text)


# --- character classes --------------------------------------------------------------------------

def digit_weight(char: str, radix: int) -> int | None:
    """The weight of `char` as a digit in `radix`, or None (Unicode decimal digits count)."""
    if char.isascii():
        weight = int(char, 36) if char.isalnum() else None
    else:
        weight = unicodedata.decimal(char, None)
    return weight if weight is not None and weight < radix else None


def _require_radix(radix: object) -> int:
    if type(radix) is not int or not 2 <= radix <= 36:
        raise type_error(radix, "INTEGER")
    return radix


@builtin("DIGIT-CHAR-P")
def digit_char_p(char: object, radix: object = 10) -> object:
    weight = digit_weight(require_char(char).char, _require_radix(radix))
    return NIL if weight is None else weight


@builtin("DIGIT-CHAR")
def digit_char(weight: object, radix: object = 10) -> object:
    if type(weight) is not int or weight < 0:
        raise type_error(weight, "UNSIGNED-BYTE")
    if weight >= _require_radix(radix):
        return NIL
    return Char(ord("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"[weight]))


@builtin("ALPHA-CHAR-P")
def alpha_char_p(char: object) -> object:
    return as_bool(require_char(char).char.isalpha())


@builtin("ALPHANUMERICP")
def alphanumericp(char: object) -> object:
    text = require_char(char).char
    return as_bool(text.isalpha() or unicodedata.category(text) == "Nd")


@builtin("GRAPHIC-CHAR-P")
def graphic_char_p(char: object) -> object:
    code = require_char(char).code
    return as_bool(31 < code < 127 or code > 159)


@builtin("CHAR-CODE")
def char_code(char: object) -> int:
    return require_char(char).code


@builtin("CODE-CHAR")
def code_char(code: object) -> Char:
    if type(code) is not int or not 0 <= code < CHAR_CODE_LIMIT:
        raise type_error(code, "INTEGER")
    return Char(code)


@builtin("CHAR-INT")
def char_int(char: object) -> int:
    return require_char(char).code


@builtin("STANDARD-CHAR-P")
def standard_char_p(char: object) -> object:
    code = require_char(char).code
    return as_bool(31 < code < 127 or code == 10)


@builtin("CHARACTER")
def character(value: object) -> Char:
    """(character designator): a character, or the one character of a string or symbol name."""
    text = string_designator(value)
    if len(text) != 1:
        raise type_error(value, "CHARACTER")
    return Char(ord(text))


@builtin("CHAR-NAME")
def lisp_char_name(char: object) -> str:
    """SBCL's name: a control character's short name (Nul, Tab, Rubout...), else the Unicode
    name with underscores."""
    return char_name(require_char(char).code)


# Names NAME-CHAR knows besides those CHAR-NAME gives (SBCL's).
_CHAR_NAME_ALIASES = {"LINEFEED": 10, "LF": 10, "NULL": 0, "ESCAPE": 27, "ALTMODE": 27,
                      "DEL": 127, "DELETE": 127, "BS": 8, "CR": 13, "SP": 32}
_LOW_CHAR_CODES = {char_name(code).upper(): code for code in range(256)}


def _code_named(name: str) -> int | None:
    upper = name.upper()
    code = _CHAR_NAME_ALIASES.get(upper, _LOW_CHAR_CODES.get(upper))
    if code is not None:
        return code
    if len(upper) > 1 and upper[0] == "U":
        digits = upper[2:] if upper[1] == "+" else upper[1:]
        if digits and all(digit in "0123456789ABCDEF" for digit in digits):
            code = int(digits, 16)
            return code if code < CHAR_CODE_LIMIT else None
    if " " in name:
        return None
    try:
        code = ord(unicodedata.lookup(name.replace("_", " ")))
    except KeyError:
        return None
    return code if char_name(code).upper() == upper else None


@builtin("NAME-CHAR")
def name_char(name: object) -> object:
    """(name-char name): the character of that name (case does not matter), else NIL."""
    code = _code_named(string_designator(name))
    return NIL if code is None else Char(code)


# --- character comparison -----------------------------------------------------------------------

def _define_char_comparison(name: str, key: Callable[[Char], int],
                            test: Callable[[int, int], bool]) -> None:
    def compare(char: object, *more: object) -> object:
        codes = [key(require_char(each)) for each in (char, *more)]
        return as_bool(all(test(a, b) for a, b in pairwise(codes)))

    builtin(name)(compare)


def _define_char_distinct(name: str, key: Callable[[Char], int]) -> None:
    def all_distinct(char: object, *more: object) -> object:
        codes = [key(require_char(each)) for each in (char, *more)]
        return as_bool(len(set(codes)) == len(codes))

    builtin(name)(all_distinct)


def _char_code_of(char: Char) -> int:
    return char.code


for _suffix, _test in (("=", int.__eq__), ("<", int.__lt__), (">", int.__gt__),
                       ("<=", int.__le__), (">=", int.__ge__)):
    _define_char_comparison(f"CHAR{_suffix}", _char_code_of, _test)
for _name, _test in (("CHAR-EQUAL", int.__eq__), ("CHAR-LESSP", int.__lt__),
                     ("CHAR-GREATERP", int.__gt__), ("CHAR-NOT-GREATERP", int.__le__),
                     ("CHAR-NOT-LESSP", int.__ge__)):
    _define_char_comparison(_name, char_equal_fold, _test)
_define_char_distinct("CHAR/=", _char_code_of)
_define_char_distinct("CHAR-NOT-EQUAL", char_equal_fold)


# --- string access and construction -------------------------------------------------------------

def _string_index(string: object, index: object) -> Char:
    text = require_string(string)
    if type(index) is not int or not 0 <= index < len(text):
        raise index_error(index, len(text))
    return Char(ord(text[index]))


@builtin("CHAR", context=True, pure=True)
def lisp_char(ctx: BuiltinContext, string: object, index: object) -> Char:
    """(char string index): of a string with a fill pointer, any character (as AREF)."""
    if type(string) is HeapArray and string.is_string:
        items = ctx.heap_get(string.location).items
        if type(index) is not int or not 0 <= index < len(items):
            raise index_error(index, len(items))
        return items[index]
    return _string_index(string, index)


@builtin("SCHAR")
def lisp_schar(string: object, index: object) -> Char:
    return _string_index(string, index)


@builtin("MAKE-STRING")
def make_string(size: object, *keywords: object) -> str:
    """(make-string size &key initial-element element-type); the default fill is #\\Nul."""
    options = parse_keywords(keywords, ("INITIAL-ELEMENT", "ELEMENT-TYPE"), "MAKE-STRING")
    if type(size) is not int or size < 0:
        raise type_error(size, "UNSIGNED-BYTE")
    fill = require_char(options.get("INITIAL-ELEMENT", Char(0)))
    return fill.char * size


# --- string comparison --------------------------------------------------------------------------

_COMPARISON_KEYWORDS = ("START1", "END1", "START2", "END2")


def _compared_parts(string1: object, string2: object, keywords: tuple[object, ...],
                    name: str) -> tuple[str, int, str]:
    """The two compared substrings, and the offset of the first within its string."""
    options = parse_keywords(keywords, _COMPARISON_KEYWORDS, name)
    text1, start1, end1 = _bounded_string(string1, options.get("START1", 0),
                                          options.get("END1", NIL))
    text2, start2, end2 = _bounded_string(string2, options.get("START2", 0),
                                          options.get("END2", NIL))
    return text1[start1:end1], start1, text2[start2:end2]


def _mismatch(part1: str, part2: str) -> int:
    """Index of the first difference of two strings (the shorter length if one is a prefix)."""
    for index, (a, b) in enumerate(zip(part1, part2, strict=False)):
        if a != b:
            return index
    return min(len(part1), len(part2))


def _fold_string(text: str) -> str:
    return "".join(downcase(char) for char in text)


def _define_string_comparison(name: str, folded: bool,
                              holds: Callable[[str, str, int], bool]) -> None:
    """A string comparison returning the mismatch index (offset in string1) or NIL.

    `holds(part1, part2, mismatch)` says whether the relation holds at the first mismatch.
    """
    def compare(string1: object, string2: object, *keywords: object) -> object:
        part1, offset, part2 = _compared_parts(string1, string2, keywords, name)
        if folded:
            part1, part2 = _fold_string(part1), _fold_string(part2)
        mismatch = _mismatch(part1, part2)
        return offset + mismatch if holds(part1, part2, mismatch) else NIL

    builtin(name)(compare)


def _less_at(part1: str, part2: str, index: int) -> bool:
    if index == len(part1):
        return index < len(part2)
    return index < len(part2) and part1[index] < part2[index]


def _greater_at(part1: str, part2: str, index: int) -> bool:
    return _less_at(part2, part1, index)


def _different_at(part1: str, part2: str, index: int) -> bool:
    return index < len(part1) or index < len(part2)


def _not_greater_at(part1: str, part2: str, index: int) -> bool:
    return not _greater_at(part1, part2, index)


def _not_less_at(part1: str, part2: str, index: int) -> bool:
    return not _less_at(part1, part2, index)


for _name, _folded, _holds in (
        ("STRING/=", False, _different_at), ("STRING<", False, _less_at),
        ("STRING>", False, _greater_at), ("STRING<=", False, _not_greater_at),
        ("STRING>=", False, _not_less_at), ("STRING-NOT-EQUAL", True, _different_at),
        ("STRING-LESSP", True, _less_at), ("STRING-GREATERP", True, _greater_at),
        ("STRING-NOT-GREATERP", True, _not_greater_at),
        ("STRING-NOT-LESSP", True, _not_less_at)):
    _define_string_comparison(_name, _folded, _holds)


@builtin("STRING=")
def string_equal_case(string1: object, string2: object, *keywords: object) -> object:
    if not keywords and type(string1) is str and type(string2) is str:
        return as_bool(string1 == string2)
    part1, _, part2 = _compared_parts(string1, string2, keywords, "STRING=")
    return as_bool(part1 == part2)


@builtin("STRING-EQUAL")
def string_equal_ignoring_case(string1: object, string2: object, *keywords: object) -> object:
    part1, _, part2 = _compared_parts(string1, string2, keywords, "STRING-EQUAL")
    return as_bool(_fold_string(part1) == _fold_string(part2))


# --- case conversion ----------------------------------------------------------------------------

def _define_case_conversion(name: str, convert: Callable[[str], str]) -> None:
    def convert_string(string: object, *keywords: object) -> str:
        options = parse_keywords(keywords, ("START", "END"), name)
        text, start, end = _bounded_string(string, options.get("START", 0),
                                           options.get("END", NIL))
        return text[:start] + convert(text[start:end]) + text[end:]

    builtin(name)(convert_string)


def _upcase_string(text: str) -> str:
    return "".join(upcase(char) for char in text)


def _capitalize_string(text: str) -> str:
    """Each word (a run of alphanumeric characters) with its first character upcased."""
    result = []
    in_word = False
    for char in text:
        word_char = char.isalpha() or unicodedata.category(char) == "Nd"
        result.append(downcase(char) if in_word else upcase(char))
        in_word = word_char
    return "".join(result)


for _name, _convert in (("STRING-UPCASE", _upcase_string), ("STRING-DOWNCASE", _fold_string),
                        ("STRING-CAPITALIZE", _capitalize_string)):
    _define_case_conversion(_name, _convert)


# --- trimming -----------------------------------------------------------------------------------

def _char_bag(bag: object) -> set[str]:
    if type(bag) is str:
        return set(bag)
    if type(bag) is LispVector:
        items = bag.items
    elif bag is NIL or type(bag) is Cons:
        items = tuple(iter_list(bag))
    else:
        raise type_error(bag, "SEQUENCE")
    return {each.char for each in items if type(each) is Char}


def _trim(bag: object, string: object, left: bool, right: bool) -> str:
    chars = _char_bag(bag)
    text = string_designator(string)
    start, end = 0, len(text)
    while left and start < end and text[start] in chars:
        start += 1
    while right and end > start and text[end - 1] in chars:
        end -= 1
    return text[start:end]


@builtin("STRING-TRIM")
def string_trim(bag: object, string: object) -> str:
    return _trim(bag, string, left=True, right=True)


@builtin("STRING-LEFT-TRIM")
def string_left_trim(bag: object, string: object) -> str:
    return _trim(bag, string, left=True, right=False)


@builtin("STRING-RIGHT-TRIM")
def string_right_trim(bag: object, string: object) -> str:
    return _trim(bag, string, left=False, right=True)


# --- parsing ------------------------------------------------------------------------------------

@builtin("PARSE-INTEGER")
def parse_integer(string: object, *keywords: object) -> Values:
    """(parse-integer string &key start end radix junk-allowed) => integer, index."""
    options = parse_keywords(keywords, ("START", "END", "RADIX", "JUNK-ALLOWED"),
                             "PARSE-INTEGER")
    text = require_string(string)
    start, end = bounding_indices(len(text), options.get("START", 0), options.get("END", NIL))
    radix = _require_radix(options.get("RADIX", 10))
    index = _skip_whitespace(text, start, end)
    sign = 1
    if index < end and text[index] in "+-":
        sign = -1 if text[index] == "-" else 1
        index += 1
    value, digits_end = _read_digits(text, index, end, radix)
    if options.get("JUNK-ALLOWED", NIL) is not NIL:
        return Values((NIL if digits_end == index else sign * value, digits_end))
    if digits_end == index or _skip_whitespace(text, digits_end, end) != end:
        raise LispError("PARSE-ERROR", f"junk in string {text!r}")
    return Values((sign * value, end))


def _skip_whitespace(text: str, index: int, end: int) -> int:
    while index < end and text[index] in WHITESPACE:
        index += 1
    return index


def _read_digits(text: str, index: int, end: int, radix: int) -> tuple[int, int]:
    value = 0
    while index < end:
        weight = digit_weight(text[index], radix)
        if weight is None:
            break
        value = value * radix + weight
        index += 1
    return value, index

