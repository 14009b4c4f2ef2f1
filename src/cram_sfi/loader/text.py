"""Reading a source file's text, with an `unreadable-file` diagnostic instead of an exception."""

from __future__ import annotations

from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, error
from cram_sfi.lisp.data import Span


def read_source_text(path: str, diagnostics: list[Diagnostic]) -> str | None:
    """The UTF-8 text of `path` (a byte-order mark dropped), or None after reporting why not."""
    try:
        return Path(path).read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as problem:
        byte = problem.object[problem.start]
        diagnostics.append(error("unreadable-file", f"not UTF-8 text (the byte 0x{byte:02x} "
                                 f"here is no UTF-8): expected a Lisp source file",
                                 _span_at(path, problem.object, problem.start)))
    except OSError as problem:
        diagnostics.append(error("unreadable-file", f"cannot read the file: {problem.strerror}",
                                 file=path))
    return None


def _span_at(path: str, data: bytes, offset: int) -> Span:
    """Where byte `offset` of `data` is, as a line and a column in characters (everything
    before it decoded, as far as it is UTF-8)."""
    before = data[:offset].decode("utf-8-sig", errors="replace")
    line = before.count("\n") + 1
    column = len(before) - (before.rfind("\n") + 1)
    return Span(path, line, column, line, column + 1)
