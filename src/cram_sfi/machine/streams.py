"""Lisp streams: the base class every stream object of the machine derives from."""

from __future__ import annotations


class LispStream:
    """A stream (STREAMP). Subclasses say whether they are input and/or output streams."""

    __slots__ = ()
    is_input = False
    is_output = False
