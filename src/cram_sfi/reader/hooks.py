"""What the reader asks of whoever loads the code: read-time evaluation and user read macros.

The reader is below the machine (it never runs code itself); a loader that can run code passes
an object with these methods. Without one, `#.`, user macro characters and `#S` are errors.
"""

from __future__ import annotations

from typing import Protocol

from cram_sfi.lisp.data import Span


class ReaderHooks(Protocol):
    def read_eval(self, form: object, span: Span) -> object:
        """The value of `form` for `#.form` (raises ReaderError where it cannot be had)."""

    def call_reader_macro(self, function: object, stream: object, arguments: tuple,
                          span: Span) -> tuple:
        """The values of a user reader macro function called on `stream` and `arguments` (the
        character, and for a dispatch macro the numeric argument): () for no object."""

    def make_structure(self, name: object, initargs: list, span: Span) -> object:
        """The structure `#S(name initarg value ...)` reads as."""
