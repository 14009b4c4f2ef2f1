"""The one exception reading raises: input that is not readable Lisp."""

from __future__ import annotations

from cram_sfi.diagnostics import InputError, error
from cram_sfi.lisp.data import Span


class ReaderError(InputError):
    """Unreadable text at `span`; `str()` is `file:line:col: error: message`."""

    def __init__(self, message: str, span: Span):
        super().__init__(error("reader-error", message, span))
        self.message = message
        self.span = span

    def __str__(self) -> str:
        return f"{self.span}: error: {self.message}"
