"""The Lisp reader: text -> forms, each with its source span (CPL.md section 1).

Standard syntax, readtable case :upcase. A list read from source carries `pos` (its span) on its
first cons and `car_pos` (the element's span) on every cons. Nothing is ever evaluated: `#.` is an
error. Feature expressions (`#+`, `#-`) are tested against a feature set.
"""

from __future__ import annotations

import re
from bisect import bisect_right
from collections.abc import Callable, Iterator

from cram_sfi.diagnostics import Diagnostic
from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    NIL,
    QUASIQUOTE,
    SFI_IMPL,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Char,
    Cons,
    LispVector,
    Package,
    PackageRegistry,
    Span,
    Symbol,
    cl_symbol,
)
from cram_sfi.reader.errors import ReaderError
from cram_sfi.reader.features import DEFAULT_FEATURES, FeatureError, feature_matches
from cram_sfi.reader.packages import apply_in_package, find_or_create_package, operator_name
from cram_sfi.reader.tokens import (
    NUMBER_START,
    TokenError,
    fold_case,
    fold_char,
    parse_number,
    parse_radix_rational,
)


class _Marker:
    def __init__(self, name: str):
        self.name = name

    def __repr__(self) -> str:
        return self.name


EOF = _Marker("EOF")  # what `Reader.read` returns when only blanks and comments are left
_SKIP = _Marker("SKIP")  # a `#+`/`#-` form whose feature test failed: no object
_DOT = _Marker("DOT")  # a lone `.` token, meaningful only inside a list
_MISSING = _Marker("MISSING")

_NEWLINE = re.compile("\n")
_BLANK = re.compile(r"(?:[ \t\n\r\f]++|;[^\n]*+)*+")
_PLAIN_TOKEN = re.compile(r"[^ \t\n\r\f\"'(),;`\\|\b\x7f]*")
_STRING = re.compile(r'"((?:[^"\\]|\\.)*+)"', re.DOTALL)
_STRING_ESCAPE = re.compile(r"\\(.)", re.DOTALL)
_BLOCK_COMMENT_MARK = re.compile(r"#\||\|#")
_DIGITS = re.compile(r"[0-9]*")
_TOKEN_END = frozenset(" \t\n\r\f\"'(),;`")
_INVALID_CONSTITUENTS = {"\b": "Backspace", "\x7f": "Rubout"}
_LOCKED_PACKAGES = (COMMON_LISP, KEYWORD, SFI_IMPL)

_CHARACTER_NAMES = {
    "space": 32, "newline": 10, "tab": 9, "return": 13, "linefeed": 10, "page": 12,
    "backspace": 8, "rubout": 127, "nul": 0, "escape": 27,
}

_new_object = object.__new__
_SET_FILE, _SET_LINE, _SET_COLUMN, _SET_END_LINE, _SET_END_COLUMN = (
    Span.file.__set__, Span.line.__set__, Span.column.__set__, Span.end_line.__set__,
    Span.end_column.__set__)


def _make_span(file: str, line: int, column: int, end_line: int, end_column: int) -> Span:
    """`Span(file, line, column, end_line, end_column)`, without the frozen dataclass's slow
    `__init__` (the reader makes one per form and sub-form; this is a tenth of its time)."""
    span = _new_object(Span)
    _SET_FILE(span, file)
    _SET_LINE(span, line)
    _SET_COLUMN(span, column)
    _SET_END_LINE(span, end_line)
    _SET_END_COLUMN(span, end_column)
    return span


_QUOTE = cl_symbol("QUOTE")
_FUNCTION = cl_symbol("FUNCTION")


class Reader:
    """Reads the forms of one text in turn; `.package` is the package symbols are read in."""

    def __init__(self, text: str, file: str, registry: PackageRegistry,
                 package: Package | None = None, features: frozenset[str] = DEFAULT_FEATURES):
        self.text = text
        self.file = file
        self.registry = registry
        self.package = package if package is not None else registry.cl_user
        self.features = features
        self.last_span: Span | None = None
        self.diagnostics: list[Diagnostic] = []  # warnings (packages created on first use)
        self._pos = 0
        self._end = len(text)
        self._line_starts = [0] + [match.end() for match in _NEWLINE.finditer(text)]
        self._object_start = 0  # where the object read last starts
        self._backquote_depth = 0
        self._suppress = 0  # > 0 while skipping a form for a failed feature test
        self._macros: dict[str, Callable[[], object]] = {
            "(": self._read_list, ")": self._unmatched_close, "'": self._read_quote,
            "`": self._read_backquote, ",": self._read_comma, '"': self._read_string,
            "#": self._read_dispatch,
        }
        self._dispatch_macros: dict[str, Callable[[int, str], object]] = {
            "'": self._read_function, "(": self._read_vector, "\\": self._read_character,
            ":": self._read_uninterned, "+": self._read_feature_conditional,
            "-": self._read_feature_conditional, ".": self._refuse_read_eval,
        }
        for letter, radix in (("x", 16), ("b", 2), ("o", 8)):
            self._dispatch_macros[letter] = self._read_radix(radix)
            self._dispatch_macros[letter.upper()] = self._read_radix(radix)

    def __iter__(self) -> Iterator[object]:
        while (form := self.read()) is not EOF:
            yield form

    def read(self) -> object:
        """The next top-level form, or `EOF`. Raises ReaderError on unreadable text."""
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                return EOF
            start = self._pos
            value = self._read_nested_form(start)
            if value is _SKIP:
                continue
            if value is _DOT:
                raise self._dot_context_error()
            self.last_span = self._span(self._object_start, self._pos)
            return value

    def _read_nested_form(self, start: int) -> object:
        try:
            return self._read_form()
        except RecursionError:
            raise self._error("forms are nested too deeply to read", start, start + 1) from None

    # -- positions and errors ------------------------------------------------------------------

    def _span(self, start: int, end: int) -> Span:
        starts = self._line_starts
        line = bisect_right(starts, start)
        line_start = starts[line - 1]
        if line < len(starts) and end >= starts[line]:
            end_line = bisect_right(starts, end, line)
            return _make_span(self.file, line, start - line_start, end_line,
                              end - starts[end_line - 1])
        return _make_span(self.file, line, start - line_start, line, end - line_start)

    def _error(self, message: str, start: int, end: int) -> ReaderError:
        return ReaderError(message, self._span(start, end))

    def _dot_context_error(self) -> ReaderError:
        return self._error("a lone '.' is only allowed inside a list, before its last element",
                           self._object_start, self._pos)

    # -- blanks and comments -------------------------------------------------------------------

    def _skip_blank(self) -> None:
        """Skip whitespace, `;` comments and (nested) `#| |#` comments."""
        text = self.text
        pos = _BLANK.match(text, self._pos).end()
        while text.startswith("#|", pos):
            pos = _BLANK.match(text, self._skip_block_comment(pos)).end()
        self._pos = pos

    def _skip_block_comment(self, start: int) -> int:
        depth = 0
        for mark in _BLOCK_COMMENT_MARK.finditer(self.text, start):
            depth += 1 if mark.group() == "#|" else -1
            if depth == 0:
                return mark.end()
        raise self._error("end of file inside a #| comment: expected |#", start, start + 2)

    # -- forms ---------------------------------------------------------------------------------

    def _read_form(self) -> object:
        """At a non-blank character: the next object, or _SKIP, or _DOT."""
        macro = self._macros.get(self.text[self._pos])
        return macro() if macro is not None else self._read_token()

    def _read_object(self, after: str, start: int) -> object:
        """The next object (forms skipped by `#+`/`#-` do not count); `after` says what needs it."""
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                raise self._error(f"end of file {after}: expected a form", start, self._pos)
            if self.text[self._pos] == ")":
                raise self._error(f"')' {after}: expected a form", self._pos, self._pos + 1)
            value = self._read_form()
            if value is _DOT:
                raise self._dot_context_error()
            if value is not _SKIP:
                return value

    def _unmatched_close(self) -> object:
        raise self._error("unmatched ')': no list is open here", self._pos, self._pos + 1)

    # (a b c), (a . b)
    def _read_list(self) -> object:
        start = self._pos
        self._pos += 1
        items, spans, tail = self._read_elements(start, allow_dot=True)
        self._object_start = start
        if not items:
            return NIL
        result = tail
        for index in range(len(items) - 1, -1, -1):
            result = Cons(items[index], result, None, spans[index])
        result.pos = self._span(start, self._pos)
        return result

    def _read_elements(self, start: int, allow_dot: bool) -> tuple[list, list, object]:
        """Elements up to the closing ')', their spans, and the dotted tail (or NIL)."""
        items: list[object] = []
        spans: list[Span] = []
        text = self.text
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                raise self._error("end of file inside a list that starts here: expected ')'",
                                  start, start + 1)
            if text[self._pos] == ")":
                self._pos += 1
                return items, spans, NIL
            value = self._read_form()
            if value is _SKIP:
                continue
            if value is _DOT:
                if not allow_dot:
                    raise self._error("a '.' cannot appear inside #( ): expected elements only",
                                      self._object_start, self._pos)
                if not items:
                    raise self._error("nothing before '.' in a list: expected an element",
                                      self._object_start, self._pos)
                return items, spans, self._read_dotted_tail(start)
            items.append(value)
            spans.append(self._span(self._object_start, self._pos))

    def _read_dotted_tail(self, start: int) -> object:
        """After `.` in a list: exactly one object, then ')'."""
        tail = _MISSING
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                raise self._error("end of file inside a list that starts here: expected ')'",
                                  start, start + 1)
            if self.text[self._pos] == ")":
                if tail is _MISSING:
                    raise self._error("nothing after '.' in a list: expected one element",
                                      self._pos, self._pos + 1)
                self._pos += 1
                return tail
            value = self._read_form()
            if value is _SKIP:
                continue
            if tail is not _MISSING or value is _DOT:
                raise self._error("more than one element after '.' in a list: expected ')'",
                                  self._object_start, self._pos)
            tail = value

    # 'x -> (QUOTE x)
    def _read_quote(self) -> object:
        return self._read_wrapped(_QUOTE, 1, "after '")

    # `x -> (SFI-IMPL::QUASIQUOTE x)
    def _read_backquote(self) -> object:
        self._backquote_depth += 1
        form = self._read_wrapped(QUASIQUOTE, 1, "after `")
        self._backquote_depth -= 1
        return form

    # ,x -> (SFI-IMPL::UNQUOTE x); ,@x and ,.x -> (SFI-IMPL::UNQUOTE-SPLICING x)
    def _read_comma(self) -> object:
        start = self._pos
        splicing = self.text.startswith((",@", ",."), start)
        width = 2 if splicing else 1
        if self._backquote_depth == 0 and not self._suppress:
            raise self._error("comma is not inside a backquote", start, start + width)
        self._backquote_depth -= 1
        operator = UNQUOTE_SPLICING if splicing else UNQUOTE
        form = self._read_wrapped(operator, width, f"after {self.text[start:start + width]}")
        self._backquote_depth += 1
        return form

    def _read_wrapped(self, operator: Symbol, width: int, after: str) -> Cons:
        """(operator object) for a prefix of `width` characters followed by an object."""
        start = self._pos
        self._pos += width
        value = self._read_object(after, start)
        inner = Cons(value, NIL, None, self._span(self._object_start, self._pos))
        self._object_start = start
        return Cons(operator, inner, self._span(start, self._pos), self._span(start, start + width))

    # "text", with \ escaping the next character
    def _read_string(self) -> object:
        start = self._pos
        match = _STRING.match(self.text, start)
        if match is None:
            raise self._error('end of file inside a string that starts here: expected \'"\'',
                              start, start + 1)
        self._pos = match.end()
        self._object_start = start
        body = match.group(1)
        return _STRING_ESCAPE.sub(r"\1", body) if "\\" in body else body

    # -- tokens: symbols and numbers -----------------------------------------------------------

    def _read_token(self) -> object:
        start = self._pos
        end = _PLAIN_TOKEN.match(self.text, start).end()
        if end < self._end and self.text[end] not in _TOKEN_END:
            folded, markers, end = self._scan_escaped_token(start)
            self._pos = end
            self._object_start = start
            return NIL if self._suppress else self._symbol(folded, markers, start)
        self._pos = end
        self._object_start = start
        if self._suppress:
            return NIL
        return self._plain_token(self.text[start:end], start)

    def _plain_token(self, token: str, start: int) -> object:
        if token[0] in NUMBER_START:
            number = self._number(token, start)
            if number is not None:
                return number
            if not token.strip("."):
                if token == ".":
                    return _DOT
                raise self._error(f"the token {token} has only dots: "
                                  f"expected a symbol or number", start, self._pos)
        markers = [index for index, char in enumerate(token) if char == ":"] if ":" in token else []
        return self._symbol(fold_case(token), markers, start)

    def _number(self, token: str, start: int) -> object:
        try:
            return parse_number(token)
        except TokenError as problem:
            raise self._error(problem.message, start, self._pos) from None

    def _scan_token(self, start: int) -> tuple[str, list[int], str | None, int]:
        """(case-folded text, unescaped colon positions, raw text if nothing is escaped, end)."""
        end = _PLAIN_TOKEN.match(self.text, start).end()
        if end < self._end and self.text[end] not in _TOKEN_END:
            folded, markers, end = self._scan_escaped_token(start)
            return folded, markers, None, end
        raw = self.text[start:end]
        markers = [index for index, char in enumerate(raw) if char == ":"]
        return fold_case(raw), markers, raw, end

    def _scan_escaped_token(self, start: int) -> tuple[str, list[int], int]:
        """A token with `\\x` or `|...|` escapes: (folded text, unescaped colon positions, end)."""
        text = self.text
        chars: list[str] = []
        markers: list[int] = []
        pos = start
        while pos < self._end and text[pos] not in _TOKEN_END:
            char = text[pos]
            if char == "\\":
                if pos + 1 >= self._end:
                    raise self._error("end of file after \\ in a token: expected a character",
                                      pos, pos + 1)
                chars.append(text[pos + 1])
                pos += 2
            elif char == "|":
                pos = self._scan_multiple_escape(pos, chars)
            elif char in _INVALID_CONSTITUENTS:
                raise self._error(f"invalid character {_INVALID_CONSTITUENTS[char]} in a token: "
                                  f"escape it with \\ or |...|", pos, pos + 1)
            else:
                if char == ":":
                    markers.append(len(chars))
                chars.append(fold_char(char))
                pos += 1
        return "".join(chars), markers, pos

    def _scan_multiple_escape(self, start: int, chars: list[str]) -> int:
        """Append the characters of `|...|` at `start` to `chars`; the position after it."""
        text = self.text
        pos = start + 1
        while pos < self._end:
            char = text[pos]
            if char == "|":
                return pos + 1
            if char == "\\":
                pos += 1
                if pos >= self._end:
                    break
            chars.append(text[pos])
            pos += 1
        raise self._error("end of file inside |...| in a symbol that starts here: expected '|'",
                          start, start + 1)

    def _symbol(self, folded: str, markers: list[int], start: int) -> Symbol:
        """The symbol a token names: `name`, `:name`, `pkg:name` or `pkg::name`."""
        if not markers:
            return self._intern(self.package, folded, start, external=False)
        first, last = markers[0], markers[-1]
        if len(markers) > 2 or last - first > 1:
            raise self._error(f"too many colons in the symbol {self.text[start:self._pos]}: "
                              f"expected name, :name, package:name or package::name",
                              start, self._pos)
        name = folded[last + 1:]
        if not name:
            raise self._error(f"no symbol name after the colon in {self.text[start:self._pos]}: "
                              f"expected package:name", start, self._pos)
        if first == 0:
            return KEYWORD.intern(name)
        package = find_or_create_package(self.registry, folded[:first],
                                         self._span(start, self._pos), self.diagnostics)
        return self._intern(package, name, start, external=len(markers) == 1)

    def _intern(self, package: Package, name: str, start: int, external: bool) -> Symbol:
        """`name` in `package`; `package:name` also makes it external there (as it must be)."""
        symbol = package.find_symbol(name)
        if symbol is None:
            if package is COMMON_LISP:
                raise self._error(f"COMMON-LISP has no symbol named {name}", start, self._pos)
            symbol = package.intern(name)
        exported = package.external.get(name) is symbol
        if external and not exported and package not in _LOCKED_PACKAGES:
            package.export(symbol)
        return symbol

    # -- # dispatch ----------------------------------------------------------------------------

    def _read_dispatch(self) -> object:
        start = self._pos
        argument_end = _DIGITS.match(self.text, start + 1).end()
        if argument_end >= self._end:
            raise self._error("end of file after #: expected a dispatch character such as "
                              "#' #( #\\ #: #+", start, argument_end)
        sub_char = self.text[argument_end]
        self._pos = argument_end + 1
        macro = self._dispatch_macros.get(sub_char)
        if argument_end > start + 1 or macro is None:
            return self._unknown_dispatch(start, self.text[start:self._pos])
        return macro(start, sub_char)

    def _unknown_dispatch(self, start: int, syntax: str) -> object:
        if self._suppress:
            self._read_object(f"after {syntax}", start)
            return NIL
        raise self._error(f"unknown # syntax {syntax}: expected #' #( #\\ #: #x #b #o #+ #- "
                          f"or #| |#", start, self._pos)

    def _refuse_read_eval(self, start: int, sub_char: str) -> object:
        if self._suppress:
            return self._unknown_dispatch(start, "#.")
        raise self._error("#. (read-time evaluation) is refused: cram-sfi never runs code "
                          "while reading; write the value itself", start, self._pos)

    # #'f -> (FUNCTION f)
    def _read_function(self, start: int, sub_char: str) -> object:
        self._pos = start
        return self._read_wrapped(_FUNCTION, 2, "after #'")

    # #(a b c) -> a simple vector
    def _read_vector(self, start: int, sub_char: str) -> object:
        items, _spans, _tail = self._read_elements(start + 1, allow_dot=False)
        self._object_start = start
        return LispVector(items)

    # #\a, #\Space
    def _read_character(self, start: int, sub_char: str) -> object:
        first = self._pos
        if first >= self._end:
            raise self._error("end of file after #\\: expected a character", start, first)
        self._pos = _PLAIN_TOKEN.match(self.text, first + 1).end()
        self._object_start = start
        token = self.text[first:self._pos]
        if self._suppress:
            return NIL
        if len(token) == 1:
            return Char(ord(token))
        code = _CHARACTER_NAMES.get(token.lower())
        if code is None:
            raise self._error(f"unknown character name #\\{token}: expected one character or "
                              f"one of Space, Newline, Tab, Return, Linefeed, Page, Backspace, "
                              f"Rubout, Nul, Escape", start, self._pos)
        return Char(code)

    # #:name -> an uninterned symbol
    def _read_uninterned(self, start: int, sub_char: str) -> object:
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

    # #x1F, #b101, #o17 -> rationals
    def _read_radix(self, radix: int) -> Callable[[int, str], object]:
        def read_in_radix(start: int, sub_char: str) -> object:
            _folded, _markers, raw, self._pos = self._scan_token(self._pos)
            self._object_start = start
            if self._suppress:
                return NIL
            if raw is None:
                raw = self.text[start + 2:self._pos]
            try:
                return parse_radix_rational(raw, radix)
            except TokenError as problem:
                raise self._error(f"#{sub_char}: {problem.message}", start, self._pos) from None
        return read_in_radix

    # #+feature form, #-feature form
    def _read_feature_conditional(self, start: int, sub_char: str) -> object:
        expression, expression_span = self._read_feature_expression(start, sub_char)
        try:
            matches = feature_matches(expression, self.features)
        except FeatureError as problem:
            raise ReaderError(f"#{sub_char}: {problem.message}", expression_span) from None
        after = f"after #{sub_char} and its feature expression"
        if matches == (sub_char == "+"):
            return self._read_object(after, start)
        self._suppress += 1
        self._read_object(after, start)
        self._suppress -= 1
        return _SKIP

    def _read_feature_expression(self, start: int, sub_char: str) -> tuple[object, Span]:
        """The expression after #+ / #-, read in the KEYWORD package (and never suppressed)."""
        saved_package, saved_suppress = self.package, self._suppress
        self.package, self._suppress = KEYWORD, 0
        try:
            expression = self._read_object(f"after #{sub_char}", start)
        finally:
            self.package, self._suppress = saved_package, saved_suppress
        return expression, self._span(self._object_start, self._pos)


def read_all(text: str, file: str, registry: PackageRegistry, package: Package | None = None,
             features: frozenset[str] = DEFAULT_FEATURES) -> list[object]:
    """Every top-level form of `text`, switching package at each `(in-package ...)`."""
    reader = Reader(text, file, registry, package, features)
    forms = []
    for form in reader:
        forms.append(form)
        if operator_name(form) == "IN-PACKAGE":
            reader.package = apply_in_package(form, registry, reader.last_span, reader.diagnostics)
    return forms
