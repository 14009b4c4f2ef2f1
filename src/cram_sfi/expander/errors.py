"""The error a standard macro raises when a use of it has the wrong shape."""

from __future__ import annotations

from cram_sfi.lisp.data import Span, span_of


class MacroSyntaxError(Exception):
    """A malformed macro use: `form` is the offending form, `message` quotes the expected shape.

    `form` is the innermost offending list that has a source position (else the whole macro form),
    so `form.pos` (also `self.pos`) gives file:line:col for forms read from source.
    """

    def __init__(self, form: object, message: str):
        super().__init__(message)
        self.form = form
        self.message = message

    @property
    def pos(self) -> Span | None:
        return span_of(self.form)

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}" if self.pos else self.message
