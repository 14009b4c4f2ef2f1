"""Lisp streams: the base class every stream object derives from (the reader's and the
machine's; machine/streams.py re-exports it).

A stream object is an immutable value; what changes while a program uses it lives in the
state's heap at the stream's `location` (see machine/streams.py). Its methods take the machine
during a builtin call (`ctx`).
"""

from __future__ import annotations

from cram_sfi.lisp.data import cl_symbol, keyword
from cram_sfi.lisp.errors import LispError

CLOSED = keyword("CLOSED")  # the heap value of a closed stream


class LispStream:
    """A stream (STREAMP). Subclasses say whether they are input and/or output streams, and
    name their classes, most specific first (all of them COMMON-LISP classes)."""

    __slots__ = ()
    is_input = False
    is_output = False
    class_names: tuple[str, ...] = ("STREAM",)
    element_type: object = cl_symbol("CHARACTER")
    external_format: object = keyword("DEFAULT")

    def write(self, ctx, text: str) -> None:
        raise LispError("SIMPLE-TYPE-ERROR",
                        f"{self.lisp_print(True)} is not a character output stream.",
                        DATUM=self, EXPECTED_TYPE=cl_symbol("STREAM"))

    def column(self, ctx) -> int:
        return 0

    def is_open(self, ctx) -> bool:
        location = getattr(self, "location", None)
        return location is None or ctx.heap_get(location) is not CLOSED

    def close(self, ctx) -> None:
        location = getattr(self, "location", None)
        if location is not None:
            ctx.heap_set(location, CLOSED)

    def check_open(self, ctx) -> None:
        if not self.is_open(ctx):
            raise LispError("STREAM-ERROR", f"{self.lisp_print(True)} is closed", STREAM=self)

    def lisp_print(self, escape: bool) -> str:
        return f"#<{self.class_names[0]}>"
