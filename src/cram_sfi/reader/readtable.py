"""Readtables (CLHS 2.1.1): the syntax type of each character, macro characters and their
functions, dispatch tables, and the readtable case.

A macro function is either a `StandardMacro` (one of the reader's own: reading `(`, `'`, `#(`,
...) or a Lisp function, which the reader calls through its hooks. A readtable is changed in
place (SET-MACRO-CHARACTER and friends); `version` counts the changes, so that a reader knows
when to rebuild what it derived from it.
"""

from __future__ import annotations

from enum import Enum


class Syntax(Enum):
    WHITESPACE = "whitespace"
    TERMINATING_MACRO = "terminating macro"
    NON_TERMINATING_MACRO = "non-terminating macro"
    SINGLE_ESCAPE = "single escape"
    MULTIPLE_ESCAPE = "multiple escape"
    CONSTITUENT = "constituent"
    INVALID = "invalid"  # a constituent that cannot appear in a token unescaped


class StandardMacro:
    """One of the reader's own macro functions, named as the reader method that implements it."""

    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name

    def lisp_print(self, escape: bool) -> str:
        return f"#<FUNCTION SB-IMPL::{self.name.upper().replace('_', '-')}>"

    def __repr__(self) -> str:
        return f"<StandardMacro {self.name}>"


class ReadtableCase(Enum):
    UPCASE = "UPCASE"
    DOWNCASE = "DOWNCASE"
    PRESERVE = "PRESERVE"
    INVERT = "INVERT"


class Readtable:
    """Syntax types (characters not listed are constituents), macro functions, dispatch tables
    (sub-characters stored upper-cased) and the case."""

    __slots__ = ("syntax", "macros", "dispatch", "case", "version")

    def __init__(self) -> None:
        self.syntax: dict[str, Syntax] = {}
        self.macros: dict[str, object] = {}
        self.dispatch: dict[str, dict[str, object]] = {}
        self.case = ReadtableCase.UPCASE
        self.version = 0

    def lisp_print(self, escape: bool) -> str:
        return "#<READTABLE>"

    def syntax_of(self, char: str) -> Syntax:
        return self.syntax.get(char, Syntax.CONSTITUENT)

    def copy(self, into: Readtable | None = None) -> Readtable:
        """A copy of this readtable (COPY-READTABLE), written into `into` when given."""
        target = into if into is not None else Readtable()
        target.syntax = dict(self.syntax)
        target.macros = dict(self.macros)
        target.dispatch = {char: dict(table) for char, table in self.dispatch.items()}
        target.case = self.case
        target.version += 1
        return target

    # (set-macro-character char function &optional non-terminating-p)
    def set_macro_character(self, char: str, function: object, non_terminating: bool) -> None:
        self.syntax[char] = (Syntax.NON_TERMINATING_MACRO if non_terminating
                             else Syntax.TERMINATING_MACRO)
        self.macros[char] = function
        self.dispatch.pop(char, None)
        self.version += 1

    def get_macro_character(self, char: str) -> tuple[object, bool] | None:
        """(function, non-terminating-p) of a macro character, None for any other."""
        function = self.macros.get(char)
        if function is None:
            return None
        return function, self.syntax_of(char) is Syntax.NON_TERMINATING_MACRO

    def make_dispatch_macro_character(self, char: str, non_terminating: bool) -> None:
        self.set_macro_character(char, StandardMacro("read_dispatch"), non_terminating)
        self.dispatch[char] = {}

    def set_dispatch_macro_character(self, char: str, sub_char: str, function: object) -> None:
        """Raises KeyError when `char` is not a dispatch macro character."""
        self.dispatch[char][sub_char.upper()] = function
        self.version += 1

    def get_dispatch_macro_character(self, char: str, sub_char: str) -> object:
        """The function (or None); raises KeyError when `char` is not a dispatch character."""
        return self.dispatch[char].get(sub_char.upper())

    def remove_dispatch_function(self, char: str, sub_char: str) -> None:
        self.dispatch[char].pop(sub_char.upper(), None)
        self.version += 1

    # (set-syntax-from-char to-char from-char &optional to-readtable from-readtable)
    def set_syntax_from_char(self, to_char: str, from_char: str, source: Readtable) -> None:
        syntax = source.syntax.get(from_char)
        if syntax is None:
            self.syntax.pop(to_char, None)
        else:
            self.syntax[to_char] = syntax
        function = source.macros.get(from_char)
        if function is None:
            self.macros.pop(to_char, None)
        else:
            self.macros[to_char] = function
        table = source.dispatch.get(from_char)
        if table is None:
            self.dispatch.pop(to_char, None)
        else:
            self.dispatch[to_char] = dict(table)
        self.version += 1

    def set_case(self, case: ReadtableCase) -> None:
        self.case = case
        self.version += 1


_WHITESPACE = "\t\n\f\r "
_TERMINATING = {
    '"': "read_string", "'": "read_quote", "(": "read_list", ")": "read_close",
    ",": "read_comma", ";": "read_line_comment", "`": "read_backquote",
}
_SHARP_SIGN = {
    "\\": "read_character", "'": "read_function", "(": "read_vector", "*": "read_bit_vector",
    ":": "read_uninterned", ".": "read_eval", "A": "read_array", "B": "read_radix",
    "C": "read_complex", "O": "read_radix", "P": "read_pathname", "R": "read_radix",
    "S": "read_structure", "X": "read_radix", "+": "read_feature_conditional",
    "-": "read_feature_conditional", "=": "read_label", "#": "read_label_reference",
    "|": "read_block_comment",
}


def standard_readtable() -> Readtable:
    """A fresh readtable with the standard syntax (CLHS 2.1.4)."""
    readtable = Readtable()
    for char in _WHITESPACE:
        readtable.syntax[char] = Syntax.WHITESPACE
    for char, name in _TERMINATING.items():
        readtable.syntax[char] = Syntax.TERMINATING_MACRO
        readtable.macros[char] = StandardMacro(name)
    readtable.syntax["\\"] = Syntax.SINGLE_ESCAPE
    readtable.syntax["|"] = Syntax.MULTIPLE_ESCAPE
    readtable.syntax["\b"] = Syntax.INVALID
    readtable.syntax["\x7f"] = Syntax.INVALID
    readtable.make_dispatch_macro_character("#", non_terminating=True)
    for sub_char, name in _SHARP_SIGN.items():
        readtable.dispatch["#"][sub_char] = StandardMacro(name)
    readtable.version = 0
    return readtable


STANDARD_READTABLE = standard_readtable()  # never changed: the default, and COPY-READTABLE NIL's
