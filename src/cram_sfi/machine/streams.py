"""Lisp streams: the base class every stream object of the machine derives from (defined in
the lisp layer, so that the reader's stream derives from it too)."""

from __future__ import annotations

from cram_sfi.lisp.streams import LispStream

__all__ = ["LispStream"]
