"""The `#` syntaxes of the standard readtable (CLHS 2.4.8), as methods of the Reader.

Each reads from just after its sub-character and takes (start, sub-character, numeric argument
or None). Under *read-suppress* (a form skipped by `#+`/`#-`) each reads its text and gives NIL
without checking it, as SBCL does.
"""

from __future__ import annotations

import re
from fractions import Fraction

from cram_sfi.lisp.data import (
    KEYWORD,
    NIL,
    BitVector,
    Char,
    Complex,
    Cons,
    LispArray,
    LispVector,
    SingleFloat,
    Span,
    Symbol,
    cl_symbol,
    list_items,
)
from cram_sfi.lisp.pathnames import parse_namestring
from cram_sfi.reader.characters import name_char
from cram_sfi.reader.errors import ReaderError
from cram_sfi.reader.features import FeatureError, feature_matches
from cram_sfi.reader.markers import SKIP
from cram_sfi.reader.tokens import NUMBER_START, TokenError, parse_radix_rational

_DIGITS = re.compile(r"[0-9]*")
_FUNCTION = cl_symbol("FUNCTION")
_RADIXES = {"B": 2, "O": 8, "X": 16}


class _Label:
    """The stand-in for the object of `#n=` while that object is being read."""

    __slots__ = ("number", "used")

    def __init__(self, number: int):
        self.number = number
        self.used = False


class SharpSignSyntax:
    """`#` dispatch for the Reader (mixed into it; uses its position, errors and objects)."""

    # -- dispatch ------------------------------------------------------------------------------

    def _read_dispatch(self, char: str) -> object:
        start = self._pos
        argument_end = _DIGITS.match(self.text, start + 1, self._end).end()
        if argument_end >= self._end:
            raise self._error(f"end of file after {char}: expected a dispatch character such "
                              f"as #' #( #\\ #: #+", start, argument_end)
        sub_char = self.text[argument_end]
        argument = int(self.text[start + 1:argument_end]) if argument_end > start + 1 else None
        self._pos = argument_end + 1
        macro = self._dispatch_tables[char].get(sub_char.upper())
        if macro is None:
            return self._unknown_dispatch(start, self.text[start:self._pos])
        return macro(start, sub_char, argument)

    def _unknown_dispatch(self, start: int, syntax: str) -> object:
        if self._suppress:
            self._read_object(f"after {syntax}", start)
            return NIL
        raise self._error(f"unknown # syntax {syntax}: no dispatch function is defined for it",
                          start, self._pos)

    def _suppressed_object(self, start: int, syntax: str) -> object:
        """Under *read-suppress*: read the object after `syntax`, give NIL."""
        self._read_object(f"after {syntax}", start)
        self._object_start = start
        return NIL

    # #| comment |#, where blanks are not being skipped (after a numeric argument, say)
    def _read_block_comment(self, start: int, sub_char: str, argument: int | None) -> object:
        self._pos = self._skip_block_comment(start, self._pos)
        return SKIP

    # #'f -> (FUNCTION f)
    def _read_function(self, start: int, sub_char: str, argument: int | None) -> object:
        width = self._pos - start
        self._pos = start
        return self._read_wrapped(_FUNCTION, width, "after #'")

    # #(a b c) -> a simple vector; #3(a b) -> #(A B B)
    def _read_vector(self, start: int, sub_char: str, argument: int | None) -> object:
        items, _spans, _tail = self._read_elements(start + 1, "inside #( )")
        self._object_start = start
        if self._suppress:
            return NIL
        return LispVector(self._filled(items, argument, start, "#("))

    def _filled(self, items: list, length: int | None, start: int, syntax: str) -> list:
        """`items` padded with their last to `length` (#n( and #n*)."""
        if length is None or length == len(items):
            return items
        if len(items) > length:
            raise self._error(f"{syntax} has {len(items)} elements, more than its length "
                              f"{length}", start, self._pos)
        if not items:
            raise self._error(f"{syntax} of length {length} has no element to fill it with",
                              start, self._pos)
        return items + [items[-1]] * (length - len(items))

    # #*1011 -> a bit vector
    def _read_bit_vector(self, start: int, sub_char: str, argument: int | None) -> object:
        token_start = self._pos
        _folded, _markers, raw, self._pos = self._scan_token(token_start)
        self._object_start = start
        if self._suppress:
            return NIL
        if raw is None or raw.strip("01"):
            raise self._error(f"#* is followed by {self.text[token_start:self._pos]!r}: "
                              f"expected only 0 and 1", start, self._pos)
        bits = self._filled([int(bit) for bit in raw], argument, start, "#*")
        return BitVector(bits)

    # #\a, #\Space, #\U+41
    def _read_character(self, start: int, sub_char: str, argument: int | None) -> object:
        first = self._pos
        if first >= self._end:
            raise self._error("end of file after #\\: expected a character", start, first)
        self._pos = self._classes.plain_token.match(self.text, first + 1, self._end).end()
        self._object_start = start
        token = self.text[first:self._pos]
        if self._suppress:
            return NIL
        if len(token) == 1:
            return Char(ord(token))
        code = name_char(token)
        if code is None:
            raise self._error(f"unknown character name #\\{token}: expected one character, "
                              f"a name such as Space, Newline, Tab or Esc, U+ and a hexadecimal "
                              f"code, or a Unicode name such as LATIN_SMALL_LETTER_A",
                              start, self._pos)
        return Char(code)

    # #:name -> an uninterned symbol
    def _read_uninterned(self, start: int, sub_char: str, argument: int | None) -> object:
        folded, markers, raw, self._pos = self._scan_token(self._pos)
        self._object_start = start
        if self._suppress:
            return NIL
        if markers:
            raise self._error(f"the symbol after #: has a package marker: "
                              f"{self.text[start:self._pos]}", start, self._pos)
        if raw and raw[0] in NUMBER_START and self._number(raw, start) is not None:
            raise self._error(f"the symbol after #: looks like a number: {raw}: "
                              f"escape it, as in #:|{raw}|", start, self._pos)
        return Symbol(folded)

    # #x1F, #b101, #o17, #36rZZ -> rationals
    def _read_radix(self, start: int, sub_char: str, argument: int | None) -> object:
        token_start = self._pos
        _folded, _markers, raw, self._pos = self._scan_token(token_start)
        self._object_start = start
        if self._suppress:
            return NIL
        radix = _RADIXES.get(sub_char.upper(), argument)
        syntax = self.text[start:self._pos]
        if radix is None or not 2 <= radix <= 36:
            raise self._error(f"{syntax}: #R needs a radix from 2 to 36, as in #16r1F",
                              start, self._pos)
        if raw is None:
            raw = self.text[token_start:self._pos]
        try:
            return parse_radix_rational(raw, radix)
        except TokenError as problem:
            raise self._error(f"#{sub_char}: {problem.message}", start, self._pos) from None

    # #C(real imag) -> a complex number
    def _read_complex(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#C")
        parts = self._read_object("after #C", start)
        self._object_start = start
        items = list_items(parts) if isinstance(parts, Cons) else []
        if len(items) != 2 or not all(_is_real(item) for item in items):
            raise self._error("#C must be followed by a list of two reals, as in #C(1 2)",
                              start, self._pos)
        return make_complex(items[0], items[1])

    # #P"/a/b.lisp" -> a pathname
    def _read_pathname(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#P")
        namestring = self._read_object("after #P", start)
        self._object_start = start
        if not isinstance(namestring, str):
            raise self._error("#P must be followed by a namestring, as in #P\"/tmp/a.lisp\"",
                              start, self._pos)
        return parse_namestring(namestring)

    # #2A((1 2) (3 4)) -> an array of rank 2; #1A(1 2) is the vector #(1 2)
    def _read_array(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#A")
        if argument is None:
            raise self._error("#A needs the rank, as in #2A((1 2) (3 4))", start, self._pos)
        contents = self._read_object(f"after #{argument}A", start)
        self._object_start = start
        try:
            dimensions, items = array_contents(contents, argument)
        except ValueError as problem:
            raise self._error(f"#{argument}A: {problem}", start, self._pos) from None
        if argument == 1:
            return LispVector(items)
        return LispArray(dimensions, items)

    # #S(name slot value ...) -> a structure, made by the hooks
    def _read_structure(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#S")
        form = self._read_object("after #S", start)
        self._object_start = start
        span = self._span(start, self._pos)
        if not isinstance(form, Cons) or not isinstance(form.car, Symbol):
            raise ReaderError("#S must be followed by a list that starts with a structure "
                              "name, as in #S(point :x 1)", span)
        if self.hooks is None:
            raise ReaderError("#S needs a loader that knows the structure types: it cannot be "
                              "read here", span)
        return self.hooks.make_structure(form.car, list_items(form.cdr), span)

    # #.form -> the value of form, from the hooks
    def _read_eval(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#.")
        if self.hooks is None or not self.read_eval:
            why = ("*read-eval* is false" if self.hooks is not None
                   else "read-time evaluation needs a loader that runs code")
            raise self._error(f"#. is refused here: {why}", start, self._pos)
        form = self._read_object("after #.", start)
        self._object_start = start
        return self.hooks.read_eval(form, self._span(start, self._pos))

    # #n=object, #n#: shared and circular structure
    def _read_label(self, start: int, sub_char: str, argument: int | None) -> object:
        if self._suppress:
            return self._suppressed_object(start, "#=")
        if argument is None:
            raise self._error("#= needs a label number, as in #1=(a . #1#)", start, self._pos)
        if argument in self._labels:
            raise self._error(f"the label #{argument}= is defined twice", start, self._pos)
        label = _Label(argument)
        self._labels[argument] = label
        value = self._read_object(f"after #{argument}=", start)
        self._object_start = start
        if value is label:
            raise self._error(f"#{argument}= is defined as itself", start, self._pos)
        self._labels[argument] = value
        if label.used:
            _replace_label(value, label, value)
        return value

    def _read_label_reference(self, start: int, sub_char: str, argument: int | None) -> object:
        self._object_start = start
        if self._suppress:
            return NIL
        if argument is None or argument not in self._labels:
            raise self._error(f"#{'' if argument is None else argument}# refers to no label "
                              f"defined before it with #n=", start, self._pos)
        value = self._labels[argument]
        if isinstance(value, _Label):
            value.used = True
        return value

    # #+feature form, #-feature form
    def _read_feature_conditional(self, start: int, sub_char: str,
                                  argument: int | None) -> object:
        expression, expression_span = self._read_feature_expression(start, sub_char)
        try:
            matches = feature_matches(expression, self.features)
        except FeatureError as problem:
            raise ReaderError(f"#{sub_char}: {problem.message}", expression_span) from None
        after = f"after #{sub_char} and its feature expression"
        if matches == (sub_char == "+"):
            return self._read_object(after, start)
        self._suppress += 1
        try:
            self._read_object(after, start)
        finally:
            self._suppress -= 1
        return SKIP

    def _read_feature_expression(self, start: int, sub_char: str) -> tuple[object, Span]:
        """The expression after #+ / #-, read in the KEYWORD package (and never suppressed)."""
        saved_package, saved_suppress = self.package, self._suppress
        self.package, self._suppress = KEYWORD, 0
        try:
            expression = self._read_object(f"after #{sub_char}", start)
        finally:
            self.package, self._suppress = saved_package, saved_suppress
        return expression, self._span(self._object_start, self._pos)


def _is_real(value: object) -> bool:
    return isinstance(value, (int, float, Fraction))


def make_complex(real: object, imag: object) -> object:
    """The number #C(real imag) reads as: a rational when both are rational and imag is 0;
    else both parts of one type (floats contaminate: the wider float format wins)."""
    floats = [part for part in (real, imag) if isinstance(part, float)]
    if not floats:
        return real if imag == 0 else Complex(real, imag)
    single = all(isinstance(part, SingleFloat) for part in floats)
    convert = SingleFloat if single else float
    return Complex(convert(real), convert(imag))


def array_contents(contents: object, rank: int) -> tuple[tuple[int, ...], tuple]:
    """The dimensions and row-major items of `#rankA contents` (ValueError when the nesting
    does not have that shape)."""
    if rank == 0:
        return (), (contents,)
    dimensions = []
    level = contents
    for _ in range(rank):
        elements = _sequence_items(level)
        dimensions.append(len(elements))
        level = elements[0] if elements else NIL
    items: list[object] = []
    _flatten(contents, dimensions, items)
    return tuple(dimensions), tuple(items)


def _flatten(contents: object, dimensions: list[int], items: list) -> None:
    elements = _sequence_items(contents)
    if len(elements) != dimensions[0]:
        raise ValueError(f"the contents are not of dimensions {tuple(dimensions)}: a sequence "
                         f"of {len(elements)} where {dimensions[0]} were expected")
    if len(dimensions) == 1:
        items.extend(elements)
        return
    for element in elements:
        _flatten(element, dimensions[1:], items)


def _sequence_items(value: object) -> list:
    if value is NIL or isinstance(value, Cons):
        return list_items(value)
    if isinstance(value, (LispVector, BitVector)):
        return list(value.items)
    if isinstance(value, str):
        return [Char(ord(char)) for char in value]
    raise ValueError("the contents must be nested sequences (lists, vectors or strings)")


def _replace_label(root: object, label: _Label, value: object) -> None:
    """Put `value` where `label` stands in the structure read from `root` (conses and arrays
    read here are patched: nothing else has seen them yet)."""
    seen: set[int] = set()
    pending = [root]
    while pending:
        item = pending.pop()
        if id(item) in seen:
            continue
        seen.add(id(item))
        if isinstance(item, Cons):
            if item.car is label:
                item.car = value
            else:
                pending.append(item.car)
            if item.cdr is label:
                item.cdr = value
            else:
                pending.append(item.cdr)
        elif isinstance(item, (LispVector, LispArray)):
            if any(element is label for element in item.items):
                item.items = tuple(value if element is label else element
                                   for element in item.items)
            pending.extend(item.items)

