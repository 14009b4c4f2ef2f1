"""Output streams: string output streams, broadcast, synonym, two-way, echo and concatenated
streams, and the functions that write to a stream or ask about one (see machine/streams.py).

An output stream designator is a stream, NIL (*standard-output*) or T (*terminal-io*).
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    LispVector,
    Symbol,
    T,
    as_bool,
    cl_symbol,
    iter_list,
    lisp_list,
)
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.builtins.predicates import ATOMIC_TYPES
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.streams import (
    STDERR,
    STDIN,
    STDOUT,
    BroadcastStream,
    ConcatenatedStream,
    FileStream,
    LispStream,
    StringOutputStream,
    SynonymStream,
    TerminalStream,
    TwoWayStream,
)

STANDARD_OUTPUT = cl_symbol("*STANDARD-OUTPUT*")
TERMINAL_IO = cl_symbol("*TERMINAL-IO*")

ATOMIC_TYPES.update({
    "STREAM": lambda value: isinstance(value, LispStream),
    "STRING-STREAM": lambda value: "STRING-STREAM" in _classes(value),
    "FILE-STREAM": lambda value: "FILE-STREAM" in _classes(value),
    "BROADCAST-STREAM": lambda value: type(value) is BroadcastStream,
    "CONCATENATED-STREAM": lambda value: type(value) is ConcatenatedStream,
    "SYNONYM-STREAM": lambda value: type(value) is SynonymStream,
    "TWO-WAY-STREAM": lambda value: type(value) is TwoWayStream,  # echo streams too, in SBCL
    "ECHO-STREAM": lambda value: type(value) is TwoWayStream and value.echo,
})


def _classes(value: object) -> tuple[str, ...]:
    return value.class_names if isinstance(value, LispStream) else ()


def require_stream(value: object) -> LispStream:
    if not isinstance(value, LispStream):
        raise type_error(value, "STREAM")
    return value


def output_stream(ctx: BuiltinContext, designator: object) -> LispStream:
    """The stream an output stream designator names (the terminal for NIL and T, when the
    context has no variables: a builtin's test)."""
    if designator is NIL or designator is T:
        read = getattr(ctx, "special_value", None)
        if read is None:
            return STDOUT
        return require_stream(read(STANDARD_OUTPUT if designator is NIL else TERMINAL_IO))
    return require_stream(designator)


def _require_output_stream(value: object) -> LispStream:
    if not (isinstance(value, LispStream) and value.is_output):
        shown = prin1_to_string(value, pretty=False)
        raise LispError("TYPE-ERROR", f"The value {shown} is not of type "
                                      "(SATISFIES OUTPUT-STREAM-P)",
                        DATUM=value, EXPECTED_TYPE=NIL)
    return value


def _require_input_stream(value: object) -> LispStream:
    if not (isinstance(value, LispStream) and value.is_input):
        shown = prin1_to_string(value, pretty=False)
        raise LispError("TYPE-ERROR", f"The value {shown} is not of type "
                                      "(SATISFIES INPUT-STREAM-P)",
                        DATUM=value, EXPECTED_TYPE=NIL)
    return value


# --- making streams -----------------------------------------------------------------------------

@builtin("MAKE-STRING-OUTPUT-STREAM", context=True)
def make_string_output_stream(ctx: BuiltinContext, *keywords: object) -> StringOutputStream:
    """(make-string-output-stream &key element-type)"""
    parse_keywords(keywords, ("ELEMENT-TYPE",), "MAKE-STRING-OUTPUT-STREAM")
    return StringOutputStream(ctx.allocate(""))


@builtin("GET-OUTPUT-STREAM-STRING", context=True)
def get_output_stream_string(ctx: BuiltinContext, stream: object) -> str:
    """The text written to the string output stream since the last call; it starts empty."""
    if type(stream) is not StringOutputStream:
        raise type_error(stream, "STRING-STREAM")
    return stream.take_text(ctx)


@builtin("MAKE-BROADCAST-STREAM", context=True)
def make_broadcast_stream(ctx: BuiltinContext, *streams: object) -> BroadcastStream:
    return BroadcastStream(tuple(_require_output_stream(s) for s in streams), ctx.allocate(T))


@builtin("MAKE-CONCATENATED-STREAM", context=True)
def make_concatenated_stream(ctx: BuiltinContext, *streams: object) -> ConcatenatedStream:
    return ConcatenatedStream(ctx.allocate(tuple(_require_input_stream(s) for s in streams)))


@builtin("MAKE-SYNONYM-STREAM", context=True)
def make_synonym_stream(ctx: BuiltinContext, symbol: object) -> SynonymStream:
    if type(symbol) is not Symbol:
        raise type_error(symbol, "SYMBOL")
    return SynonymStream(symbol, ctx.allocate(T))


@builtin("MAKE-TWO-WAY-STREAM", context=True)
def make_two_way_stream(ctx: BuiltinContext, input_stream: object,
                        output: object) -> TwoWayStream:
    return TwoWayStream(_require_input_stream(input_stream), _require_output_stream(output),
                        ctx.allocate(T))


@builtin("MAKE-ECHO-STREAM", context=True)
def make_echo_stream(ctx: BuiltinContext, input_stream: object, output: object) -> TwoWayStream:
    return TwoWayStream(_require_input_stream(input_stream), _require_output_stream(output),
                        ctx.allocate(T), echo=True)


# --- accessors ----------------------------------------------------------------------------------

def _component(stream: object, kind: type, type_name: str) -> object:
    if type(stream) is not kind or (kind is TwoWayStream
                                    and stream.echo != (type_name == "ECHO-STREAM")):
        raise type_error(stream, type_name)
    return stream


@builtin("BROADCAST-STREAM-STREAMS")
def broadcast_stream_streams(stream: object) -> object:
    return lisp_list(_component(stream, BroadcastStream, "BROADCAST-STREAM").streams)


@builtin("CONCATENATED-STREAM-STREAMS", context=True)
def concatenated_stream_streams(ctx: BuiltinContext, stream: object) -> object:
    return lisp_list(_component(stream, ConcatenatedStream, "CONCATENATED-STREAM").streams(ctx))


@builtin("SFI-IMPL:SET-CONCATENATED-STREAM-STREAMS", context=True)
def set_concatenated_stream_streams(ctx: BuiltinContext, streams: object,
                                    stream: object) -> object:
    """(setf (concatenated-stream-streams stream) streams)"""
    concatenated = _component(stream, ConcatenatedStream, "CONCATENATED-STREAM")
    ctx.heap_set(concatenated.location, tuple(_require_input_stream(s)
                                              for s in iter_list(streams)))
    return streams


@builtin("SYNONYM-STREAM-SYMBOL")
def synonym_stream_symbol(stream: object) -> Symbol:
    return _component(stream, SynonymStream, "SYNONYM-STREAM").symbol


@builtin("TWO-WAY-STREAM-INPUT-STREAM")
def two_way_stream_input_stream(stream: object) -> LispStream:
    return _component(stream, TwoWayStream, "TWO-WAY-STREAM").input


@builtin("TWO-WAY-STREAM-OUTPUT-STREAM")
def two_way_stream_output_stream(stream: object) -> LispStream:
    return _component(stream, TwoWayStream, "TWO-WAY-STREAM").output


@builtin("ECHO-STREAM-INPUT-STREAM")
def echo_stream_input_stream(stream: object) -> LispStream:
    return _component(stream, TwoWayStream, "ECHO-STREAM").input


@builtin("ECHO-STREAM-OUTPUT-STREAM")
def echo_stream_output_stream(stream: object) -> LispStream:
    return _component(stream, TwoWayStream, "ECHO-STREAM").output


# --- questions ----------------------------------------------------------------------------------

@builtin("STREAMP")
def streamp(value: object) -> object:
    return as_bool(isinstance(value, LispStream))


def _resolved(ctx: BuiltinContext, stream: object) -> LispStream:
    stream = require_stream(stream)
    while type(stream) is SynonymStream:
        stream = require_stream(stream.target(ctx))
    return stream


@builtin("INPUT-STREAM-P", context=True)
def input_stream_p(ctx: BuiltinContext, stream: object) -> object:
    return as_bool(_resolved(ctx, stream).is_input)


@builtin("OUTPUT-STREAM-P", context=True)
def output_stream_p(ctx: BuiltinContext, stream: object) -> object:
    return as_bool(_resolved(ctx, stream).is_output)


@builtin("INTERACTIVE-STREAM-P")
def interactive_stream_p(stream: object) -> object:
    """NIL: no stream of a plan has a user behind it (SBCL says NIL for its own when its
    output is not a terminal)."""
    require_stream(stream)
    return NIL


@builtin("OPEN-STREAM-P", context=True)
def open_stream_p(ctx: BuiltinContext, stream: object) -> object:
    return as_bool(require_stream(stream).is_open(ctx))


@builtin("STREAM-ELEMENT-TYPE", context=True)
def stream_element_type(ctx: BuiltinContext, stream: object) -> object:
    return _resolved(ctx, stream).element_type


@builtin("STREAM-EXTERNAL-FORMAT", context=True)
def stream_external_format(ctx: BuiltinContext, stream: object) -> object:
    return _resolved(ctx, stream).external_format


@builtin("CLOSE", context=True)
def close(ctx: BuiltinContext, stream: object, *keywords: object) -> object:
    """(close stream &key abort): T; a closed stream can no longer be written."""
    parse_keywords(keywords, ("ABORT",), "CLOSE")
    require_stream(stream).close(ctx)
    return T


@builtin("FILE-POSITION", context=True)
def file_position(ctx: BuiltinContext, stream: object, position: object = None) -> object:
    """(file-position stream &optional position): how much was written to a string or file
    stream (0 for the others); setting a position is refused (NIL)."""
    position_of = getattr(require_stream(stream), "position", None)
    if position is not None:
        return NIL
    return position_of(ctx) if position_of is not None else 0


@builtin("FILE-LENGTH", context=True)
def file_length(ctx: BuiltinContext, stream: object) -> object:
    """(file-length stream): the characters written to a file stream; 0 for a broadcast."""
    if type(stream) is BroadcastStream:
        return 0
    if type(stream) is not FileStream:
        raise type_error(stream, "FILE-STREAM")
    return stream.position(ctx)


@builtin("FILE-STRING-LENGTH")
def file_string_length(stream: object, thing: object) -> object:
    """The octets `thing` (a string or character) takes in a file stream's UTF-8, as SBCL
    counts for its default external format; NIL for the other streams, as in SBCL."""
    if not isinstance(require_stream(stream), FileStream | TerminalStream):
        return NIL
    if type(thing) is Char:
        return len(thing.char.encode("utf-8", "surrogatepass"))
    if type(thing) is str:
        return len(thing.encode("utf-8", "surrogatepass"))
    raise type_error(thing, "STRING")


# --- writing ------------------------------------------------------------------------------------

@builtin("WRITE-CHAR", context=True)
def write_char(ctx: BuiltinContext, char: object, stream: object = NIL) -> Char:
    if type(char) is not Char:
        raise type_error(char, "CHARACTER")
    output_stream(ctx, stream).write(ctx, char.char)
    return char


@builtin("WRITE-SEQUENCE", context=True)
def write_sequence(ctx: BuiltinContext, sequence: object, stream: object,
                   *keywords: object) -> object:
    """(write-sequence sequence stream &key start end): a sequence of characters."""
    bounds = parse_keywords(keywords, ("START", "END"), "WRITE-SEQUENCE")
    if type(sequence) is str:
        items: list = list(sequence)
    elif isinstance(sequence, LispVector):
        items = list(sequence.items)
    elif sequence is NIL or type(sequence) is Cons:
        items = list(iter_list(sequence))
    else:
        raise type_error(sequence, "SEQUENCE")
    start, end = bounds.get("START", 0), bounds.get("END", NIL)
    end = len(items) if end is NIL else end
    for index in (start, end):
        if isinstance(index, bool) or not isinstance(index, int):
            raise type_error(index, "UNSIGNED-BYTE")
    if not 0 <= start <= end <= len(items):
        raise LispError("TYPE-ERROR", f"The bounding indices {start} and {end} are bad for a "
                                      f"sequence of length {len(items)}")
    chosen = items[start:end]
    text = [item if type(item) is str else _character(item) for item in chosen]
    output_stream(ctx, stream).write(ctx, "".join(text))
    return sequence


def _character(item: object) -> str:
    if type(item) is not Char:
        raise type_error(item, "CHARACTER")
    return item.char


@builtin("WRITE-BYTE", context=True)
def write_byte(ctx: BuiltinContext, byte: object, stream: object) -> object:
    """No stream of a plan is a binary output stream but a file opened for bytes."""
    target = require_stream(stream)
    if type(target) is not FileStream or target.element_type is cl_symbol("CHARACTER"):
        raise LispError("SIMPLE-TYPE-ERROR",
                        f"{target.lisp_print(True)} is not a binary output stream.",
                        DATUM=target, EXPECTED_TYPE=cl_symbol("STREAM"))
    target.write(ctx, "\0")
    return byte


# Output reaches its stream at once: there is nothing to wait for or to drop.

@builtin("FINISH-OUTPUT", context=True)
def finish_output(ctx: BuiltinContext, stream: object = NIL) -> object:
    output_stream(ctx, stream)
    return NIL


@builtin("FORCE-OUTPUT", context=True)
def force_output(ctx: BuiltinContext, stream: object = NIL) -> object:
    output_stream(ctx, stream)
    return NIL


@builtin("CLEAR-OUTPUT", context=True)
def clear_output(ctx: BuiltinContext, stream: object = NIL) -> object:
    output_stream(ctx, stream)
    return NIL


@builtin("SFI-IMPL:%STANDARD-STREAM")
def standard_stream(kind: object) -> LispStream:
    """The fd-stream *stdin* (:input), *stdout* (:output) or *stderr* (:error)."""
    return {"INPUT": STDIN, "OUTPUT": STDOUT, "ERROR": STDERR}[kind.name]


@builtin("SFI-IMPL:%OUTPUT-STREAM", context=True)
def output_stream_builtin(ctx: BuiltinContext, designator: object) -> LispStream:
    """The stream an output stream designator names (for macros of the prelude)."""
    return output_stream(ctx, designator)
