"""The Lisp reader: text -> forms, each with its source span.

The syntax is a readtable's (the standard one unless the caller gives another, see
readtable.py). A list read from source carries `pos` (its span) on its first cons and `car_pos`
(the element's span) on every cons. The reader never runs code itself: `#.`, `#S` and macro
characters defined by Lisp functions go through the caller's hooks (hooks.py), and are errors
without them. Feature expressions (`#+`, `#-`) are tested against a feature set. The `#`
syntaxes are in sharpsign.py.
"""

from __future__ import annotations

import difflib
import re
from bisect import bisect_right
from collections.abc import Callable, Iterator
from functools import partial

from cram_sfi.diagnostics import Diagnostic, warning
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
    Package,
    PackageRegistry,
    Span,
    Symbol,
    cl_symbol,
)
from cram_sfi.reader.errors import ReaderError
from cram_sfi.reader.features import DEFAULT_FEATURES
from cram_sfi.reader.hooks import ReaderHooks
from cram_sfi.reader.markers import DOT, EOF, MISSING, SKIP
from cram_sfi.reader.packages import apply_in_package, find_or_create_package, operator_name
from cram_sfi.reader.readtable import (
    STANDARD_READTABLE,
    Readtable,
    ReadtableCase,
    StandardMacro,
    Syntax,
)
from cram_sfi.reader.sharpsign import SharpSignSyntax
from cram_sfi.reader.tokens import (
    NUMBER_START,
    TokenError,
    case_folder,
    is_mixed_case,
    parse_number,
)

__all__ = ["EOF", "Reader", "read_all"]

_NEWLINE = re.compile("\n")
_STRING = re.compile(r'"((?:[^"\\]|\\.)*+)"', re.DOTALL)
_STRING_ESCAPE = re.compile(r"\\(.)", re.DOTALL)
_BLOCK_COMMENT_MARK = re.compile(r"#\||\|#")
_INVALID_NAMES = {"\b": "Backspace", "\x7f": "Rubout"}
_BACKSLASH = frozenset("\\")
_LOCKED_PACKAGES = (COMMON_LISP, KEYWORD, SFI_IMPL)
_DIGIT_LETTERS = "abcdefghijklmnopqrstuvwxyz"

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


class _SyntaxClasses:
    """What the reader derives from a readtable's syntax types: the patterns that find blanks
    and plain tokens fast, and the character sets that end or escape a token."""

    def __init__(self, readtable: Readtable):
        syntax = readtable.syntax
        of = {kind: "".join(sorted(char for char, k in syntax.items() if k is kind))
              for kind in Syntax}
        line_comments = "".join(sorted(
            char for char, function in readtable.macros.items()
            if isinstance(function, StandardMacro) and function.name == "read_line_comment"))
        blank = [f"[{re.escape(of[Syntax.WHITESPACE])}]++"] if of[Syntax.WHITESPACE] else []
        if line_comments:
            blank.append(f"[{re.escape(line_comments)}][^\\n]*+")
        self.blank = re.compile(f"(?:{'|'.join(blank)})*+" if blank else "")
        breaks = (of[Syntax.WHITESPACE] + of[Syntax.TERMINATING_MACRO] + of[Syntax.SINGLE_ESCAPE]
                  + of[Syntax.MULTIPLE_ESCAPE] + of[Syntax.INVALID])
        self.plain_token = re.compile(f"[^{re.escape(breaks)}]*" if breaks else ".*", re.DOTALL)
        self.token_end = frozenset(of[Syntax.WHITESPACE] + of[Syntax.TERMINATING_MACRO])
        self.whitespace = frozenset(of[Syntax.WHITESPACE])
        self.single_escapes = frozenset(of[Syntax.SINGLE_ESCAPE])
        self.multiple_escapes = frozenset(of[Syntax.MULTIPLE_ESCAPE])
        sharp = readtable.dispatch.get("#", {}).get("|")
        self.block_comments = isinstance(sharp, StandardMacro) and (
            sharp.name == "read_block_comment")


class Reader(SharpSignSyntax):
    """Reads the forms of one text in turn; `.package` is the package symbols are read in and
    `.readtable` the syntax (both may change between forms)."""

    def __init__(self, text: str, file: str, registry: PackageRegistry,
                 package: Package | None = None, features: frozenset[str] = DEFAULT_FEATURES,
                 *, readtable: Readtable | None = None, hooks: ReaderHooks | None = None,
                 read_base: int = 10, double_floats: bool = False, read_eval: bool = True,
                 suppress: bool = False, start: int = 0, end: int | None = None):
        self.text = text
        self.file = file
        self.registry = registry
        self.package = package if package is not None else registry.cl_user
        self.features = features
        self.readtable = readtable if readtable is not None else STANDARD_READTABLE
        self.hooks = hooks
        self.read_base = read_base  # (sets _number_start too)
        self.double_floats = double_floats  # *read-default-float-format* is double-float
        self.read_eval = read_eval
        self.last_span: Span | None = None
        self.diagnostics: list[Diagnostic] = []  # warnings (packages created on first use)
        self._pos = start
        self._end = len(text) if end is None else end
        self._line_starts = [0] + [match.end() for match in _NEWLINE.finditer(text)]
        self._object_start = start  # where the object read last starts
        self._backquote_depth = 0
        self._suppress = 1 if suppress else 0  # > 0 while skipping a form (#+/#-, or asked)
        self._labels: dict[int, object] = {}  # #n= objects of the current top-level form
        self._synced: tuple[Readtable, int] | None = None
        self._sync_readtable()

    def __iter__(self) -> Iterator[object]:
        while (form := self.read()) is not EOF:
            yield form

    @property
    def position(self) -> int:
        """Where in the text the next character to read is."""
        return self._pos

    @property
    def read_base(self) -> int:
        """*read-base*: the radix of integers and ratios."""
        return self._read_base

    @read_base.setter
    def read_base(self, base: int) -> None:
        self._read_base = base
        letters = _DIGIT_LETTERS[:max(base - 10, 0)]
        self._number_start = NUMBER_START | frozenset(letters + letters.upper())

    @property
    def suppress(self) -> bool:
        """*read-suppress*: objects are read without being made (NIL instead)."""
        return self._suppress > 0

    @suppress.setter
    def suppress(self, flag: bool) -> None:
        self._suppress = 1 if flag else 0

    def read(self) -> object:
        """The next top-level form, or `EOF`. Raises ReaderError on unreadable text."""
        self._sync_readtable()
        self._labels = {}
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                return EOF
            start = self._pos
            value = self._read_nested_form(start)
            if value is SKIP:
                continue
            if value is DOT:
                raise self._dot_context_error()
            self.last_span = self._span(self._object_start, self._pos)
            return value

    def _read_nested_form(self, start: int) -> object:
        try:
            return self._read_form()
        except RecursionError:
            raise self._error("forms are nested too deeply to read", start, start + 1) from None

    # -- the readtable -------------------------------------------------------------------------

    def _sync_readtable(self) -> None:
        """Rebuild what is derived from the readtable when it changed since the last form."""
        readtable = self.readtable
        if self._synced is not None and self._synced[0] is readtable and (
                self._synced[1] == readtable.version):
            return
        self._synced = (readtable, readtable.version)
        self._classes = classes = _syntax_classes(readtable)
        # The hot paths' patterns, one attribute away.
        self._match_blank = classes.blank.match
        self._match_plain_token = classes.plain_token.match
        self._token_end = classes.token_end
        self._block_comments = classes.block_comments
        self._fold = case_folder(readtable.case)
        self._macros: dict[str, Callable[[], object]] = {
            char: self._macro_reader(char, function)
            for char, function in readtable.macros.items()}
        self._dispatch_tables = {
            char: {sub_char: self._dispatch_reader(function)
                   for sub_char, function in table.items()}
            for char, table in readtable.dispatch.items()}

    def _macro_reader(self, char: str, function: object) -> Callable[[], object]:
        if not isinstance(function, StandardMacro):
            return partial(self._call_user_macro, function, char)
        if function.name == "read_dispatch":
            return partial(self._read_dispatch, char)
        return getattr(self, "_" + function.name)

    def _dispatch_reader(self, function: object) -> Callable[[int, str, int | None], object]:
        if isinstance(function, StandardMacro):
            return getattr(self, "_" + function.name)
        return partial(self._call_user_dispatch_macro, function)

    def _call_user_macro(self, function: object, char: str) -> object:
        start = self._pos
        self._pos += 1
        return self._call_hook_macro(function, (Char(ord(char)),), start)

    def _call_user_dispatch_macro(self, function: object, start: int, sub_char: str,
                                  argument: int | None) -> object:
        arguments = (Char(ord(sub_char)), NIL if argument is None else argument)
        return self._call_hook_macro(function, arguments, start)

    def _call_hook_macro(self, function: object, arguments: tuple, start: int) -> object:
        """The object a Lisp macro function returns (SKIP for no values); it reads on from
        this reader's position through a stream."""
        from cram_sfi.reader.stream import ReaderStream

        syntax = self.text[start:self._pos]
        if self.hooks is None:
            raise self._error(f"{syntax} is a macro character defined by a Lisp function: "
                              f"reading it needs a loader that runs code", start, self._pos)
        values = self.hooks.call_reader_macro(function, ReaderStream(self), arguments,
                                              self._span(start, self._pos))
        self._sync_readtable()
        self._object_start = start
        if not values:
            return SKIP
        return NIL if self._suppress else values[0]

    # -- reading for a stream (a Lisp function reading on from here) ----------------------------

    def read_char(self) -> str | None:
        """The next character (consumed), None at the end."""
        if self._pos >= self._end:
            return None
        self._pos += 1
        return self.text[self._pos - 1]

    def peek_char(self) -> str | None:
        return self.text[self._pos] if self._pos < self._end else None

    def unread_char(self) -> None:
        if self._pos > 0:
            self._pos -= 1

    @property
    def whitespace(self) -> frozenset[str]:
        """The characters of syntax type whitespace (what PEEK-CHAR T skips)."""
        return self._classes.whitespace

    def read_next(self, recursive: bool, preserve_whitespace: bool) -> object:
        """The next object for READ on a stream over this text, or EOF; a recursive read keeps
        the #n= labels of the object being read around it."""
        self._sync_readtable()
        if not recursive:
            self._labels = {}
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                return EOF
            value = self._read_nested_form(self._pos)
            if value is DOT:
                raise self._dot_context_error()
            if value is SKIP:
                continue
            if not recursive and not preserve_whitespace and self._pos < self._end and (
                    self.text[self._pos] in self._classes.whitespace):
                self._pos += 1
            self.last_span = self._span(self._object_start, self._pos)
            return value

    def read_delimited(self, close: str) -> list[object]:
        """The objects up to the character `close` (consumed): READ-DELIMITED-LIST."""
        start = self._pos
        items, _spans, _tail = self._read_elements(start, "in read-delimited-list", close)
        return items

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
        text, end = self.text, self._end
        match_blank = self._match_blank
        pos = match_blank(text, self._pos, end).end()
        if self._block_comments:
            while text.startswith("#|", pos, end):
                pos = match_blank(text, self._skip_block_comment(pos, pos + 2), end).end()
        self._pos = pos

    def _skip_block_comment(self, start: int, body: int) -> int:
        """The position after the comment whose `#|` is at `start` and its text at `body`."""
        depth = 1
        for mark in _BLOCK_COMMENT_MARK.finditer(self.text, body, self._end):
            depth += 1 if mark.group() == "#|" else -1
            if depth == 0:
                return mark.end()
        raise self._error("end of file inside a #| comment: expected |#", start, start + 2)

    # ; comment (when `;` is met other than among blanks: a character given its syntax)
    def _read_line_comment(self) -> object:
        newline = self.text.find("\n", self._pos)
        self._pos = self._end if newline < 0 else newline
        return SKIP

    # -- forms ---------------------------------------------------------------------------------

    def _read_form(self) -> object:
        """At a non-blank character: the next object, or SKIP, or DOT."""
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
            if value is DOT:
                raise self._dot_context_error()
            if value is not SKIP:
                return value

    def _read_close(self) -> object:
        raise self._error("unmatched ')': no list is open here", self._pos, self._pos + 1)

    # (a b c), (a . b)
    def _read_list(self) -> object:
        start = self._pos
        self._pos += 1
        items, spans, tail = self._read_elements(start)
        self._object_start = start
        if not items or self._suppress:
            return NIL
        result = tail
        for index in range(len(items) - 1, -1, -1):
            result = Cons(items[index], result, None, spans[index])
        result.pos = self._span(start, self._pos)
        return result

    def _read_elements(self, start: int, no_dot: str | None = None,
                       close: str = ")") -> tuple[list, list, object]:
        """Elements up to the closing `close`, their spans, and the dotted tail (or NIL);
        `no_dot` says where the elements are when a dot is not allowed among them."""
        items: list[object] = []
        spans: list[Span] = []
        text = self.text
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                raise self._error(f"end of file inside a list that starts here: "
                                  f"expected '{close}'", start, start + 1)
            if text[self._pos] == close:
                self._pos += 1
                return items, spans, NIL
            value = self._read_form()
            if value is SKIP:
                continue
            if value is DOT:
                if no_dot is not None:
                    raise self._error(f"a '.' cannot appear {no_dot}: expected elements only",
                                      self._object_start, self._pos)
                if not items:
                    raise self._error("nothing before '.' in a list: expected an element",
                                      self._object_start, self._pos)
                return items, spans, self._read_dotted_tail(start)
            items.append(value)
            spans.append(self._span(self._object_start, self._pos))

    def _read_dotted_tail(self, start: int) -> object:
        """After `.` in a list: exactly one object, then ')'."""
        tail = MISSING
        while True:
            self._skip_blank()
            if self._pos >= self._end:
                raise self._error("end of file inside a list that starts here: expected ')'",
                                  start, start + 1)
            if self.text[self._pos] == ")":
                if tail is MISSING:
                    raise self._error("nothing after '.' in a list: expected one element",
                                      self._pos, self._pos + 1)
                self._pos += 1
                return tail
            value = self._read_form()
            if value is SKIP:
                continue
            if tail is not MISSING or value is DOT:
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
        if self.text[start] != '"' or self._classes.single_escapes != _BACKSLASH:
            return self._read_other_string(start, self.text[start])
        match = _STRING.match(self.text, start, self._end)
        if match is None:
            raise self._error('end of file inside a string that starts here: expected \'"\'',
                              start, start + 1)
        self._pos = match.end()
        self._object_start = start
        body = match.group(1)
        return _STRING_ESCAPE.sub(r"\1", body) if "\\" in body else body

    def _read_other_string(self, start: int, delimiter: str) -> str:
        """A string delimited by another character given the syntax of `"`, or with other
        single escape characters than `\\`."""
        text, escapes = self.text, self._classes.single_escapes
        chars: list[str] = []
        pos = start + 1
        while pos < self._end:
            char = text[pos]
            if char == delimiter:
                self._pos = pos + 1
                self._object_start = start
                return "".join(chars)
            if char in escapes:
                pos += 1
                if pos >= self._end:
                    break
                char = text[pos]
            chars.append(char)
            pos += 1
        raise self._error(f"end of file inside a string that starts here: expected "
                          f"{delimiter!r}", start, start + 1)

    # -- tokens: symbols and numbers -----------------------------------------------------------

    def _read_token(self) -> object:
        start = self._pos
        end = self._match_plain_token(self.text, start, self._end).end()
        if end < self._end and self.text[end] not in self._token_end:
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
        if token[0] in self._number_start:
            number = self._number(token, start)
            if number is not None:
                return number
            if not token.strip("."):
                if token == ".":
                    return DOT
                raise self._error(f"the token {token} has only dots: "
                                  f"expected a symbol or number", start, self._pos)
        markers = [index for index, char in enumerate(token) if char == ":"] if ":" in token else []
        return self._symbol(self._fold(token), markers, start)

    def _number(self, token: str, start: int) -> object:
        try:
            return parse_number(token, self.read_base, self.double_floats)
        except TokenError as problem:
            raise self._error(problem.message, start, self._pos) from None

    def _scan_token(self, start: int) -> tuple[str, list[int], str | None, int]:
        """(case-folded text, unescaped colon positions, raw text if nothing is escaped, end)."""
        end = self._match_plain_token(self.text, start, self._end).end()
        if end < self._end and self.text[end] not in self._token_end:
            folded, markers, end = self._scan_escaped_token(start)
            return folded, markers, None, end
        raw = self.text[start:end]
        markers = [index for index, char in enumerate(raw) if char == ":"]
        return self._fold(raw), markers, raw, end

    def _scan_escaped_token(self, start: int) -> tuple[str, list[int], int]:
        """A token with `\\x` or `|...|` escapes: (folded text, unescaped colon positions, end)."""
        text = self.text
        classes = self._classes
        chars: list[str] = []
        escaped: list[bool] = []
        markers: list[int] = []
        pos = start
        while pos < self._end and text[pos] not in classes.token_end:
            char = text[pos]
            if char in classes.single_escapes:
                if pos + 1 >= self._end:
                    raise self._error("end of file after \\ in a token: expected a character",
                                      pos, pos + 1)
                chars.append(text[pos + 1])
                escaped.append(True)
                pos += 2
            elif char in classes.multiple_escapes:
                pos = self._scan_multiple_escape(pos, chars, escaped)
            elif self.readtable.syntax_of(char) is Syntax.INVALID:
                name = _INVALID_NAMES.get(char, repr(char))
                raise self._error(f"invalid character {name} in a token: "
                                  f"escape it with \\ or |...|", pos, pos + 1)
            else:
                if char == ":":
                    markers.append(len(chars))
                chars.append(char)
                escaped.append(False)
                pos += 1
        return self._fold_escaped(chars, escaped), markers, pos

    def _fold_escaped(self, chars: list[str], escaped: list[bool]) -> str:
        """The token's text with the readtable case applied to its unescaped characters."""
        case = self.readtable.case
        if case is ReadtableCase.PRESERVE:
            return "".join(chars)
        if case is ReadtableCase.INVERT:
            plain = "".join(char for char, quoted in zip(chars, escaped, strict=True)
                            if not quoted)
            if is_mixed_case(plain):
                return "".join(chars)
        return "".join(char if quoted else self._fold(char)
                       for char, quoted in zip(chars, escaped, strict=True))

    def _scan_multiple_escape(self, start: int, chars: list[str], escaped: list[bool]) -> int:
        """Append the characters of `|...|` at `start` to `chars`; the position after it."""
        text = self.text
        classes = self._classes
        pos = start + 1
        while pos < self._end:
            char = text[pos]
            if char in classes.multiple_escapes:
                return pos + 1
            if char in classes.single_escapes:
                pos += 1
                if pos >= self._end:
                    break
            chars.append(text[pos])
            escaped.append(True)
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
            if not package.placeholder:
                note = self._not_external(package, name, start)
                if note is not None:
                    self.diagnostics.append(note)
            package.export(symbol)
        return symbol

    def _not_external(self, package: Package, name: str, start: int) -> Diagnostic | None:
        """SBCL's reader rejects `pkg:name` when `name` is not external in `pkg`; we go on,
        but say so. Of a cram-sfi substitute, only when a close external name suggests a typo:
        the substitute may lack an export the real package has (None: no note)."""
        close = difflib.get_close_matches(name, sorted(package.external), n=1, cutoff=0.8)
        if package.substitute and not close:
            return None
        hint = f"; did you mean {package.name}:{close[0]}?" if close else ""
        return warning("not-external", f"{name} is not an external symbol of the package "
                       f"{package.name} (SBCL's reader rejects "
                       f"{self.text[start:self._pos]}){hint}", self._span(start, self._pos))


_CLASSES_CACHE: dict[tuple, _SyntaxClasses] = {}


def _syntax_classes(readtable: Readtable) -> _SyntaxClasses:
    """The syntax classes of `readtable`, shared by every readtable with the same syntax."""
    sharp = readtable.dispatch.get("#", {}).get("|")
    key = (frozenset(readtable.syntax.items()),
           frozenset(char for char, function in readtable.macros.items()
                     if isinstance(function, StandardMacro)
                     and function.name == "read_line_comment"),
           isinstance(sharp, StandardMacro) and sharp.name == "read_block_comment")
    classes = _CLASSES_CACHE.get(key)
    if classes is None:
        classes = _CLASSES_CACHE[key] = _SyntaxClasses(readtable)
    return classes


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
