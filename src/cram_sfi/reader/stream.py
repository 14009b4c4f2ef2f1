"""The stream a Lisp reader macro function reads from: the text at the reader's position.

Its READ-CHAR, PEEK-CHAR, UNREAD-CHAR, READ and READ-DELIMITED-LIST go on in the same text, so
the reader resumes after what the function consumed.
"""

from __future__ import annotations

from cram_sfi.lisp.streams import LispStream


class ReaderStream(LispStream):
    """An input stream over the text a Reader is reading (`reader`)."""

    __slots__ = ("reader",)
    is_input = True

    def __init__(self, reader):
        self.reader = reader

    def lisp_print(self, escape: bool) -> str:
        return "#<SB-IMPL::STRING-INPUT-STREAM>"
