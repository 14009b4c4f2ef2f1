"""Reading a source file's text, with an `unreadable-file` diagnostic instead of an exception."""

from __future__ import annotations

from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, error


def read_source_text(path: str, diagnostics: list[Diagnostic]) -> str | None:
    """The UTF-8 text of `path` (a byte-order mark dropped), or None after reporting why not."""
    try:
        return Path(path).read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as problem:
        diagnostics.append(error("unreadable-file", f"not UTF-8 text (invalid byte at offset "
                                 f"{problem.start}): expected a Lisp source file", file=path))
    except OSError as problem:
        diagnostics.append(error("unreadable-file", f"cannot read the file: {problem.strerror}",
                                 file=path))
    return None
