"""Lisp streams: the output streams (the base class every stream derives from, the reader's
too, is in lisp/streams.py and re-exported here).

A stream object is an immutable value. What changes while a program writes (the text of a
string output stream, whether a stream is open) lives in the state's heap at the stream's
`location`, so every forked state sees its own. The terminal streams (the program's standard
output, error output and input) have no location: their output is the machine's own output
(`ctx.write_output`), and they are always open.

Writing takes a `BuiltinContext` (the machine during a builtin call): `stream.write(ctx, text)`;
`stream.column(ctx)` is where the cursor is on its line (FRESH-LINE, ~&, the pretty printer).
"""

from __future__ import annotations

from dataclasses import dataclass

from cram_sfi.lisp.data import NIL, Char, Symbol, T, cl_symbol, keyword, lisp_list
from cram_sfi.lisp.errors import LispError
from cram_sfi.lisp.streams import CLOSED, LispStream

__all__ = ["CLOSED", "LispStream"]


def special(ctx, symbol: Symbol) -> object:
    """The current value of a special variable, as the machine has it."""
    return ctx.special_value(symbol)


@dataclass(frozen=True, slots=True)
class TerminalStream(LispStream):
    """One of the program's standard streams (SBCL's fd-streams *stdin*, *stdout*, *stderr*):
    output goes to the machine's output."""

    name: str
    is_input: bool
    is_output: bool
    class_names = ("FILE-STREAM", "STREAM")
    external_format = lisp_list([keyword("UTF-8"), keyword("REPLACEMENT"), Char(0xFFFD)])

    def write(self, ctx, text: str) -> None:
        if not self.is_output:
            LispStream.write(self, ctx, text)
        ctx.write_output(text)

    def column(self, ctx) -> int:
        column = getattr(ctx, "output_column", None)
        return column() if callable(column) else 0

    def lisp_print(self, escape: bool) -> str:
        return f"#<FD-STREAM for \"{self.name}\">"


@dataclass(frozen=True, slots=True)
class StringOutputStream(LispStream):
    """MAKE-STRING-OUTPUT-STREAM: the text written so far is the heap value at `location`."""

    location: object
    is_output = True
    class_names = ("STRING-STREAM", "STREAM")
    external_format = NIL

    def write(self, ctx, text: str) -> None:
        self.check_open(ctx)
        ctx.heap_set(self.location, ctx.heap_get(self.location) + text)

    def column(self, ctx) -> int:
        text = ctx.heap_get(self.location)
        return 0 if text is CLOSED else len(text) - text.rfind("\n") - 1

    def take_text(self, ctx) -> str:
        """GET-OUTPUT-STREAM-STRING: the text so far, and the stream starts empty again."""
        text = ctx.heap_get(self.location)
        if text is CLOSED:
            return ""
        ctx.heap_set(self.location, "")
        return text

    def position(self, ctx) -> int:
        text = ctx.heap_get(self.location)
        return 0 if text is CLOSED else len(text)


@dataclass(frozen=True, slots=True)
class FileStream(LispStream):
    """A stream OPEN made (no file exists to a plan): an output file stream counts what is
    written to it, then drops it (the heap value is the count); an input one reads an empty
    file. `direction` is :INPUT, :OUTPUT, :IO or :PROBE."""

    pathname: object
    location: object
    direction: object
    element_type: object
    class_names = ("FILE-STREAM", "STREAM")

    @property
    def is_input(self) -> bool:
        return self.direction.name in ("INPUT", "IO")

    @property
    def is_output(self) -> bool:
        return self.direction.name in ("OUTPUT", "IO")

    def write(self, ctx, text: str) -> None:
        if not self.is_output:
            LispStream.write(self, ctx, text)
        self.check_open(ctx)
        ctx.heap_set(self.location, ctx.heap_get(self.location) + len(text))

    def position(self, ctx) -> int:
        written = ctx.heap_get(self.location)
        return 0 if written is CLOSED else written

    def lisp_print(self, escape: bool) -> str:
        return "#<FILE-STREAM>"


@dataclass(frozen=True, slots=True)
class BroadcastStream(LispStream):
    """MAKE-BROADCAST-STREAM: output goes to every one of `streams`."""

    streams: tuple
    location: object
    is_output = True
    class_names = ("BROADCAST-STREAM", "STREAM")

    def write(self, ctx, text: str) -> None:
        self.check_open(ctx)
        for stream in self.streams:
            stream.write(ctx, text)

    def column(self, ctx) -> int:
        return self.streams[-1].column(ctx) if self.streams else 0

    @property
    def element_type(self) -> object:
        return self.streams[-1].element_type if self.streams else T


@dataclass(frozen=True, slots=True)
class SynonymStream(LispStream):
    """MAKE-SYNONYM-STREAM: every operation goes to the current value of `symbol` (so it
    may be an input or output stream: which one, only its target can tell)."""

    symbol: Symbol
    location: object
    is_input = True
    is_output = True
    class_names = ("SYNONYM-STREAM", "STREAM")

    def target(self, ctx) -> LispStream:
        stream = special(ctx, self.symbol)
        if not isinstance(stream, LispStream):
            raise LispError("TYPE-ERROR", f"The value of {self.symbol.name} is not a stream",
                            DATUM=stream, EXPECTED_TYPE=cl_symbol("STREAM"))
        return stream

    def write(self, ctx, text: str) -> None:
        self.check_open(ctx)
        self.target(ctx).write(ctx, text)

    def column(self, ctx) -> int:
        return self.target(ctx).column(ctx)

    def lisp_print(self, escape: bool) -> str:
        return f"#<SYNONYM-STREAM :SYMBOL {self.symbol.name}>"


@dataclass(frozen=True, slots=True)
class TwoWayStream(LispStream):
    """MAKE-TWO-WAY-STREAM (and, with `echo`, MAKE-ECHO-STREAM): input comes from `input`,
    output goes to `output`."""

    input: LispStream
    output: LispStream
    location: object
    echo: bool = False
    is_input = True
    is_output = True

    @property
    def class_names(self) -> tuple[str, ...]:
        if self.echo:
            return ("ECHO-STREAM", "TWO-WAY-STREAM", "STREAM")
        return ("TWO-WAY-STREAM", "STREAM")

    def write(self, ctx, text: str) -> None:
        self.check_open(ctx)
        self.output.write(ctx, text)

    def column(self, ctx) -> int:
        return self.output.column(ctx)


@dataclass(frozen=True, slots=True)
class ConcatenatedStream(LispStream):
    """MAKE-CONCATENATED-STREAM: input from each of its streams in turn (an input stream
    only; reading is the input streams' business). The streams not yet exhausted are the
    heap value at `location`, a tuple (SBCL drops each one as it runs out)."""

    location: object
    is_input = True
    class_names = ("CONCATENATED-STREAM", "STREAM")

    def streams(self, ctx) -> tuple:
        streams = ctx.heap_get(self.location)
        return () if streams is CLOSED else streams


STDIN = TerminalStream("standard input", True, False)
STDOUT = TerminalStream("standard output", False, True)
STDERR = TerminalStream("standard error", False, True)
