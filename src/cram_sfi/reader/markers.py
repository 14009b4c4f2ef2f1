"""What reading a form can give besides an object."""

from __future__ import annotations


class _Marker:
    def __init__(self, name: str):
        self.name = name

    def __repr__(self) -> str:
        return self.name


EOF = _Marker("EOF")  # what `Reader.read` returns when only blanks and comments are left
SKIP = _Marker("SKIP")  # no object: a comment, a form skipped by #+/#-, a macro of no values
DOT = _Marker("DOT")  # a lone `.` token, meaningful only inside a list
MISSING = _Marker("MISSING")
