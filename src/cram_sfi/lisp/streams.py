"""Lisp streams: the base class every stream object derives from (the reader's and the
machine's; machine/streams.py re-exports it)."""

from __future__ import annotations


class LispStream:
    """A stream (STREAMP). Subclasses say whether they are input and/or output streams."""

    __slots__ = ()
    is_input = False
    is_output = False
