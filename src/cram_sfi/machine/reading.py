"""Reading on the machine: input streams, READ and its friends, readtables, and the reader hooks
that let the reader run Lisp code (`#.`, macro characters defined by Lisp functions, `#S`).

A string input stream names a heap cell holding its text and position, so forked states each
read on from where they are. The stream a reader macro function gets (reader/stream.py) reads
the text its reader is reading. Readtables are changed in place, like the image's definitions:
programs change them while loading, before any exploration forks.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    LispVector,
    Package,
    Span,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.lisp.streams import LispStream
from cram_sfi.machine.builtins.registry import LispError, parse_keywords, type_error
from cram_sfi.machine.conditions import FORMAT_CONTROL
from cram_sfi.machine.image import ExpansionError
from cram_sfi.machine.primitives import primitive
from cram_sfi.machine.values import IncompletePath
from cram_sfi.reader import DEFAULT_FEATURES, EOF, Reader, ReaderError
from cram_sfi.reader.readtable import (
    STANDARD_READTABLE,
    Readtable,
    ReadtableCase,
    Syntax,
)
from cram_sfi.reader.stream import ReaderStream
from cram_sfi.solver.terms import Sym

_COLLECT_VALUES = impl_symbol("CALL-COLLECTING-VALUES")
_CALL_SUPPRESSED = impl_symbol("CALL-WITH-READ-SUPPRESS")
_EVAL = cl_symbol("EVAL")
_VARIABLES = {name: cl_symbol(name) for name in (
    "*STANDARD-INPUT*", "*READTABLE*", "*READ-BASE*", "*READ-DEFAULT-FLOAT-FORMAT*",
    "*READ-EVAL*", "*READ-SUPPRESS*", "*FEATURES*", "*PACKAGE*")}


# -- the hooks ----------------------------------------------------------------------------------

class ReaderEscape(ReaderError):
    """A Lisp condition escaped code the reader ran; `condition` is it."""

    def __init__(self, message: str, span: Span, condition: object):
        super().__init__(message, span)
        self.condition = condition


class ReaderIncomplete(ReaderError):
    """Code the reader ran forked or met a limit; `incomplete` says why."""

    def __init__(self, message: str, span: Span, incomplete: IncompletePath):
        super().__init__(message, span)
        self.incomplete = incomplete


class MachineReaderHooks:
    """ReaderHooks that run Lisp code: `run(function, args)` calls a function to completion
    on one path and gives its values (a tuple); it raises ExpansionError when a condition
    escapes, as Image.run_concretely does."""

    def __init__(self, image, run: Callable[[object, tuple], tuple]):
        self.image = image
        self.run = run

    def read_eval(self, form: object, span: Span) -> object:
        """The value of `#.form`; refused when it is known only at run time (a symbolic
        value: an unknown function's result, the host's clock, ...): source code holds data."""
        values = self._call(self.image.functions[_EVAL], (form,), span, "#.")
        value = values[0] if values else NIL
        if _holds_symbolic(value):
            raise ReaderError("#. needs a value known only at run time (a function nobody "
                              "defines, or the host, gave it): cram-sfi cannot read it", span)
        return value

    def call_reader_macro(self, function: object, stream: object, arguments: tuple,
                          span: Span) -> tuple:
        """Called with *read-suppress* true when the reader is skipping a form."""
        if isinstance(stream, ReaderStream) and stream.reader.suppress:
            suppressed = self.image.functions[_CALL_SUPPRESSED]
            return self._call(suppressed, (function, stream, *arguments), span,
                              "the reader macro")
        return self._call(function, (stream, *arguments), span, "the reader macro")

    def make_structure(self, name: object, initargs: list, span: Span) -> object:
        """#S(name slot value ...): the structure's constructor MAKE-name, called with the
        slot names as keywords."""
        constructor = name.package.find_symbol("MAKE-" + name.name) if name.package else None
        function = self.image.functions.get(constructor)
        if function is None:
            raise ReaderError(f"#S: no structure {name.qualified_name()} with a constructor "
                              f"MAKE-{name.name} is defined", span)
        arguments = [keyword(item.name) if index % 2 == 0 and isinstance(item, Symbol) else item
                     for index, item in enumerate(initargs)]
        values = self._call(function, tuple(arguments), span, "#S")
        return values[0] if values else NIL

    def _call(self, function: object, args: tuple, span: Span, what: str) -> tuple:
        try:
            return self.run(function, args)
        except ExpansionError as escaped:
            condition = escaped.condition
            control = condition.slots.get(FORMAT_CONTROL)
            said = f": {control}" if isinstance(control, str) else ""
            raise ReaderEscape(f"{what} signalled {condition.cls.name.name} while "
                               f"reading{said}", span, condition) from None
        except IncompletePath as incomplete:
            raise ReaderIncomplete(f"{what} could not be run to its end on one path while "
                                   f"reading: {incomplete}", span, incomplete) from None


def _holds_symbolic(value: object) -> bool:
    """Whether a symbolic value is in `value` (through conses and simple vectors)."""
    pending = [value]
    while pending:
        item = pending.pop()
        if type(item) is Sym:
            return True
        if isinstance(item, Cons):
            pending.extend((item.car, item.cdr))
        elif isinstance(item, LispVector):
            pending.extend(item.items)
    return False


def state_hooks(image, solver, owner) -> MachineReaderHooks:
    """Hooks that run code on `owner.state` (a Session's, say) and keep what it changes there:
    what a loader reading and evaluating form by form hands to its Reader."""
    from cram_sfi.machine.machine import Machine

    def run(function: object, args: tuple) -> tuple:
        m = Machine(image, solver, owner.state)
        values = image.run_concretely(m, image.functions[_COLLECT_VALUES], (function, *args),
                                      "reading")
        owner.state = m.snapshot()
        return tuple(iter_list(values))

    return MachineReaderHooks(image, run)


def machine_hooks(m) -> MachineReaderHooks:
    """Hooks that run code on a copy of machine `m`'s state (its heap effects are kept)."""
    image = m.image

    def run(function: object, args: tuple) -> tuple:
        collect = image.functions[_COLLECT_VALUES]
        return tuple(iter_list(image.run_concretely(m, collect, (function, *args), "reading")))

    return MachineReaderHooks(image, run)


# -- streams ------------------------------------------------------------------------------------

@dataclass(frozen=True, slots=True)
class StringInputStream(LispStream):
    """A string input stream: its heap cell holds (text, position, end)."""

    location: object
    is_input = True

    def lisp_print(self, escape: bool) -> str:
        return "#<SB-IMPL::STRING-INPUT-STREAM>"


class _Input:
    """One input stream for one call: characters, and a Reader at its position."""

    def __init__(self, m, stream: object):
        self.m = m
        self.stream = stream
        if isinstance(stream, ReaderStream):
            self.reader = stream.reader
            self.text, self.position, self.end = None, 0, 0
        else:
            self.reader = None
            self.text, self.position, self.end = m.heap_get(stream.location)

    def read_char(self) -> str | None:
        if self.reader is not None:
            return self.reader.read_char()
        if self.position >= self.end:
            return None
        self.position += 1
        return self.text[self.position - 1]

    def peek_char(self) -> str | None:
        if self.reader is not None:
            return self.reader.peek_char()
        return self.text[self.position] if self.position < self.end else None

    @property
    def whitespace(self) -> frozenset[str]:
        """The whitespace of the readtable in use (what PEEK-CHAR T skips)."""
        if self.reader is not None:
            return self.reader.whitespace
        readtable = _readtable(self.m, self.m.special_value(_VARIABLES["*READTABLE*"]))
        return frozenset(char for char, kind in readtable.syntax.items()
                         if kind is Syntax.WHITESPACE)

    def unread_char(self) -> None:
        if self.reader is not None:
            self.reader.unread_char()
        elif self.position > 0:
            self.position -= 1

    def read_object(self, recursive: bool, preserve_whitespace: bool) -> object:
        """The next object, or EOF (a Lisp reader error is raised as ReaderError)."""
        if self.reader is not None:
            saved = self.reader.hooks
            self.reader.hooks = machine_hooks(self.m)
            try:
                return self.reader.read_next(recursive, preserve_whitespace)
            finally:
                self.reader.hooks = saved
        reader = machine_reader(self.m, self.text, self.position, self.end)
        value = reader.read_next(recursive, preserve_whitespace)
        self.position = reader.position
        return value

    def read_delimited(self, close: str) -> list:
        if self.reader is not None:
            return self.reader.read_delimited(close)
        reader = machine_reader(self.m, self.text, self.position, self.end)
        items = reader.read_delimited(close)
        self.position = reader.position
        return items

    def save(self) -> None:
        if self.reader is None:
            self.m.heap_set(self.stream.location, (self.text, self.position, self.end))


def machine_reader(m, text: str, start: int, end: int) -> Reader:
    """A Reader over `text[start:end]` with the program's reader variables and hooks."""
    reader = Reader(text, "string", m.registry(), start=start, end=end)
    configure_reader(reader, m)
    reader.hooks = machine_hooks(m)
    return reader


def configure_reader(reader: Reader, m) -> None:
    """Give `reader` the values machine `m` has for *package*, *readtable*, *read-base*,
    *read-default-float-format*, *read-eval*, *read-suppress* and *features* (a loader does
    this before each top-level form: the forms before may have changed them)."""
    readtable = m.special_value(_VARIABLES["*READTABLE*"])
    if not isinstance(readtable, Readtable):
        raise type_error(readtable, "READTABLE")
    base = m.special_value(_VARIABLES["*READ-BASE*"])
    if not isinstance(base, int) or not 2 <= base <= 36:
        raise LispError("TYPE-ERROR", f"*READ-BASE* is {base!r}: expected an integer from 2 "
                        f"to 36", DATUM=base, EXPECTED_TYPE=NIL)
    float_format = m.special_value(_VARIABLES["*READ-DEFAULT-FLOAT-FORMAT*"])
    package = m.special_value(_VARIABLES["*PACKAGE*"]) if m.special_is_bound(
        _VARIABLES["*PACKAGE*"]) else m.current_package()
    if not isinstance(package, Package):
        raise type_error(package, "PACKAGE")
    reader.package = package
    reader.readtable = readtable
    reader.read_base = base
    reader.double_floats = float_format in (cl_symbol("DOUBLE-FLOAT"), cl_symbol("LONG-FLOAT"))
    reader.read_eval = m.special_value(_VARIABLES["*READ-EVAL*"]) is not NIL
    reader.suppress = m.special_value(_VARIABLES["*READ-SUPPRESS*"]) is not NIL
    reader.features = _features(m)


def _features(m) -> frozenset[str]:
    symbol = _VARIABLES["*FEATURES*"]
    if not m.special_is_bound(symbol):
        return DEFAULT_FEATURES
    return frozenset(item.name for item in iter_list(m.special_value(symbol))
                     if isinstance(item, Symbol))


def _input_stream(m, designator: object) -> object:
    """The stream a stream designator names: NIL and T are *standard-input* (the plan has no
    terminal, so *terminal-io* reads as it does)."""
    stream = m.special_value(_VARIABLES["*STANDARD-INPUT*"]) if designator in (NIL, T) \
        else designator
    if not isinstance(stream, (StringInputStream, ReaderStream)):
        raise type_error(stream, "STREAM")
    return stream


def _end_of_file(stream: object) -> LispError:
    return LispError("END-OF-FILE", "end of file on a string input stream", STREAM=stream)


def _eof_result(m, stream: object, eof_error: object, eof_value: object) -> None:
    if eof_error is not NIL:
        raise _end_of_file(stream)
    m.value, m.mv = eof_value, None


def _signal_reader_error(m, problem: ReaderError, stream: object) -> None:
    """A reader error while READ reads: the condition that escaped code it ran, END-OF-FILE
    for an object cut short by the end, READER-ERROR otherwise (a fork in code it ran leaves
    the path incomplete)."""
    if isinstance(problem, ReaderIncomplete):
        raise problem.incomplete
    if isinstance(problem, ReaderEscape):
        m.signal(problem.condition, True)
        return
    kind = "END-OF-FILE" if problem.message.startswith("end of file") else "READER-ERROR"
    m.signal_lisp_error(LispError(kind, problem.message, STREAM=stream))


def _optional(args: tuple, index: int, default: object) -> object:
    return args[index] if len(args) > index else default


def _return(m, value: object) -> None:
    m.value, m.mv = value, None


# -- characters and lines -----------------------------------------------------------------------

# (read-char &optional stream eof-error-p eof-value recursive-p)
@primitive("READ-CHAR", 0, 4)
def read_char(m, args, node) -> None:
    stream = _input_stream(m, _optional(args, 0, NIL))
    source = _Input(m, stream)
    char = source.read_char()
    if char is None:
        _eof_result(m, stream, _optional(args, 1, T), _optional(args, 2, NIL))
        return
    source.save()
    _return(m, Char(ord(char)))


# (read-char-no-hang &optional stream eof-error-p eof-value recursive-p): input never waits
@primitive("READ-CHAR-NO-HANG", 0, 4)
def read_char_no_hang(m, args, node) -> None:
    read_char(m, args, node)


# (peek-char &optional peek-type stream eof-error-p eof-value recursive-p)
@primitive("PEEK-CHAR", 0, 5)
def peek_char(m, args, node) -> None:
    peek_type = _optional(args, 0, NIL)
    stream = _input_stream(m, _optional(args, 1, NIL))
    source = _Input(m, stream)
    char = source.peek_char()
    while char is not None and _skipped_by_peek(peek_type, char, source.whitespace):
        source.read_char()
        char = source.peek_char()
    if char is None:
        _eof_result(m, stream, _optional(args, 2, T), _optional(args, 3, NIL))
        return
    source.save()
    _return(m, Char(ord(char)))


def _skipped_by_peek(peek_type: object, char: str, whitespace: frozenset[str]) -> bool:
    if peek_type is NIL:
        return False
    if isinstance(peek_type, Char):
        return char != peek_type.char
    return char in whitespace


# (unread-char character &optional stream)
@primitive("UNREAD-CHAR", 1, 2)
def unread_char(m, args, node) -> None:
    if not isinstance(args[0], Char):
        raise type_error(args[0], "CHARACTER")
    source = _Input(m, _input_stream(m, _optional(args, 1, NIL)))
    source.unread_char()
    source.save()
    _return(m, NIL)


# (read-line &optional stream eof-error-p eof-value recursive-p) => line, missing-newline-p
@primitive("READ-LINE", 0, 4)
def read_line(m, args, node) -> None:
    stream = _input_stream(m, _optional(args, 0, NIL))
    source = _Input(m, stream)
    chars: list[str] = []
    char = source.read_char()
    if char is None:
        _eof_result(m, stream, _optional(args, 1, T), _optional(args, 2, NIL))
        m.mv = (m.value, T)
        return
    while char is not None and char != "\n":
        chars.append(char)
        char = source.read_char()
    source.save()
    m.value = "".join(chars)
    m.mv = (m.value, T if char is None else NIL)


# (read-byte stream &optional eof-error-p eof-value): no binary input stream exists (no file
# can be opened for input)
@primitive("READ-BYTE", 1, 3)
def read_byte(m, args, node) -> None:
    stream = _input_stream(m, args[0])
    raise LispError("SIMPLE-TYPE-ERROR", f"{prin1_to_string(stream)} is not a binary input "
                    f"stream.", DATUM=stream, EXPECTED_TYPE=NIL)


# (listen &optional stream)
@primitive("LISTEN", 0, 1)
def listen(m, args, node) -> None:
    source = _Input(m, _input_stream(m, _optional(args, 0, NIL)))
    _return(m, T if source.peek_char() is not None else NIL)


# (clear-input &optional stream): nothing is buffered
@primitive("CLEAR-INPUT", 0, 1)
def clear_input(m, args, node) -> None:
    _input_stream(m, _optional(args, 0, NIL))
    _return(m, NIL)


# -- objects ------------------------------------------------------------------------------------

# (read &optional stream eof-error-p eof-value recursive-p)
@primitive("READ", 0, 4)
def read(m, args, node) -> None:
    _read(m, args, preserve_whitespace=False)


# (read-preserving-whitespace &optional stream eof-error-p eof-value recursive-p)
@primitive("READ-PRESERVING-WHITESPACE", 0, 4)
def read_preserving_whitespace(m, args, node) -> None:
    _read(m, args, preserve_whitespace=True)


def _read(m, args: tuple, preserve_whitespace: bool) -> None:
    stream = _input_stream(m, _optional(args, 0, NIL))
    source = _Input(m, stream)
    recursive = _optional(args, 3, NIL) is not NIL
    try:
        value = source.read_object(recursive, preserve_whitespace)
    except ReaderError as problem:
        _signal_reader_error(m, problem, stream)
        return
    source.save()
    if value is EOF:
        _eof_result(m, stream, _optional(args, 1, T), _optional(args, 2, NIL))
        return
    _return(m, value)


# (read-delimited-list char &optional stream recursive-p)
@primitive("READ-DELIMITED-LIST", 1, 3)
def read_delimited_list(m, args, node) -> None:
    if not isinstance(args[0], Char):
        raise type_error(args[0], "CHARACTER")
    stream = _input_stream(m, _optional(args, 1, NIL))
    source = _Input(m, stream)
    try:
        items = source.read_delimited(args[0].char)
    except ReaderError as problem:
        _signal_reader_error(m, problem, stream)
        return
    source.save()
    _return(m, lisp_list(items))


# (read-from-string string &optional eof-error-p eof-value &key start end preserve-whitespace)
#   => object, position
@primitive("READ-FROM-STRING", 1)
def read_from_string(m, args, node) -> None:
    text = args[0]
    if not isinstance(text, str):
        raise type_error(text, "STRING")
    eof_error, eof_value = _optional(args, 1, T), _optional(args, 2, NIL)
    options = parse_keywords(args[3:], ("START", "END", "PRESERVE-WHITESPACE"),
                             "READ-FROM-STRING")
    start, end = _bounds(text, options.get("START", 0), options.get("END", NIL))
    stream = StringInputStream(m.allocate((text, start, end)))
    source = _Input(m, stream)
    try:
        value = source.read_object(False, options.get("PRESERVE-WHITESPACE", NIL) is not NIL)
    except ReaderError as problem:
        _signal_reader_error(m, problem, stream)
        return
    if value is EOF:
        _eof_result(m, stream, eof_error, eof_value)
        value = m.value
    m.value = value
    m.mv = (value, source.position)


def _bounds(text: str, start: object, end: object) -> tuple[int, int]:
    stop = len(text) if end is NIL else end
    if not (isinstance(start, int) and isinstance(stop, int) and 0 <= start <= stop <= len(text)):
        raise LispError("TYPE-ERROR", f"the bounds {start!r} and {end!r} are not within a "
                        f"string of length {len(text)}", DATUM=start, EXPECTED_TYPE=NIL)
    return start, stop


# (make-string-input-stream string &optional start end)
@primitive("MAKE-STRING-INPUT-STREAM", 1, 3)
def make_string_input_stream(m, args, node) -> None:
    if not isinstance(args[0], str):
        raise type_error(args[0], "STRING")
    start, end = _bounds(args[0], _optional(args, 1, 0), _optional(args, 2, NIL))
    _return(m, StringInputStream(m.allocate((args[0], start, end))))


# (sfi-impl::string-input-stream-position stream): for WITH-INPUT-FROM-STRING's :index
@primitive("SFI-IMPL:STRING-INPUT-STREAM-POSITION", 1, 1)
def string_input_stream_position(m, args, node) -> None:
    if not isinstance(args[0], StringInputStream):
        raise type_error(args[0], "STRING-STREAM")
    _return(m, m.heap_get(args[0].location)[1])


# -- readtables ---------------------------------------------------------------------------------

def _readtable(m, designator: object) -> Readtable:
    """The readtable argument: NIL is the standard readtable (read only)."""
    if designator is NIL:
        return STANDARD_READTABLE
    if not isinstance(designator, Readtable):
        raise type_error(designator, "READTABLE")
    return designator


def _current_readtable(m, args: tuple, index: int) -> Readtable:
    if len(args) > index:
        readtable = _readtable(m, args[index])
    else:
        readtable = _readtable(m, m.special_value(_VARIABLES["*READTABLE*"]))
    if readtable is STANDARD_READTABLE:
        raise LispError("SIMPLE-ERROR", "the standard readtable cannot be changed: change a "
                        "copy (copy-readtable)")
    return readtable


def _character(value: object) -> str:
    if not isinstance(value, Char):
        raise type_error(value, "CHARACTER")
    return value.char


# (copy-readtable &optional from-readtable to-readtable)
@primitive("COPY-READTABLE", 0, 2)
def copy_readtable(m, args, node) -> None:
    source = (_readtable(m, args[0]) if args
              else _readtable(m, m.special_value(_VARIABLES["*READTABLE*"])))
    target = _optional(args, 1, NIL)
    _return(m, source.copy(None if target is NIL else _readtable(m, target)))


@primitive("READTABLEP", 1, 1)
def readtablep(m, args, node) -> None:
    _return(m, T if isinstance(args[0], Readtable) else NIL)


@primitive("READTABLE-CASE", 1, 1)
def readtable_case(m, args, node) -> None:
    _return(m, keyword(_readtable(m, args[0]).case.value))


# (setf (readtable-case readtable) mode)
@primitive("SFI-IMPL:SET-READTABLE-CASE", 2, 2)
def set_readtable_case(m, args, node) -> None:
    readtable, mode = _current_readtable(m, args, 0), args[1]
    names = {case.value for case in ReadtableCase}
    if not (isinstance(mode, Symbol) and mode.is_keyword and mode.name in names):
        raise type_error(mode, "(MEMBER :UPCASE :DOWNCASE :PRESERVE :INVERT)")
    readtable.set_case(ReadtableCase(mode.name))
    _return(m, mode)


# (set-macro-character char new-function &optional non-terminating-p readtable) => T
@primitive("SET-MACRO-CHARACTER", 2, 4)
def set_macro_character(m, args, node) -> None:
    readtable = _current_readtable(m, args, 3)
    readtable.set_macro_character(_character(args[0]), args[1],
                                  _optional(args, 2, NIL) is not NIL)
    _return(m, T)


# (get-macro-character char &optional readtable) => function, non-terminating-p
@primitive("GET-MACRO-CHARACTER", 1, 2)
def get_macro_character(m, args, node) -> None:
    readtable = _readtable(m, _optional(args, 1, m.special_value(_VARIABLES["*READTABLE*"])))
    found = readtable.get_macro_character(_character(args[0]))
    if found is None:
        m.value, m.mv = NIL, (NIL, NIL)
        return
    function, non_terminating = found
    m.value = function
    m.mv = (function, T if non_terminating else NIL)


# (make-dispatch-macro-character char &optional non-terminating-p readtable) => T
@primitive("MAKE-DISPATCH-MACRO-CHARACTER", 1, 3)
def make_dispatch_macro_character(m, args, node) -> None:
    readtable = _current_readtable(m, args, 2)
    readtable.make_dispatch_macro_character(_character(args[0]),
                                            _optional(args, 1, NIL) is not NIL)
    _return(m, T)


def _dispatch_table_error(char: str) -> LispError:
    return LispError("SIMPLE-ERROR", f"{char!r} is not a dispatching macro character")


# (set-dispatch-macro-character disp-char sub-char new-function &optional readtable) => T
@primitive("SET-DISPATCH-MACRO-CHARACTER", 3, 4)
def set_dispatch_macro_character(m, args, node) -> None:
    readtable = _current_readtable(m, args, 3)
    char, sub_char = _character(args[0]), _character(args[1])
    if sub_char.isdigit():
        raise LispError("SIMPLE-ERROR", f"the sub-character {sub_char!r} is a decimal digit")
    try:
        if args[2] is NIL:
            readtable.remove_dispatch_function(char, sub_char)
        else:
            readtable.set_dispatch_macro_character(char, sub_char, args[2])
    except KeyError:
        raise _dispatch_table_error(char) from None
    _return(m, T)


# (get-dispatch-macro-character disp-char sub-char &optional readtable)
@primitive("GET-DISPATCH-MACRO-CHARACTER", 2, 3)
def get_dispatch_macro_character(m, args, node) -> None:
    readtable = _readtable(m, _optional(args, 2, m.special_value(_VARIABLES["*READTABLE*"])))
    char, sub_char = _character(args[0]), _character(args[1])
    try:
        function = readtable.get_dispatch_macro_character(char, sub_char)
    except KeyError:
        raise _dispatch_table_error(char) from None
    _return(m, NIL if function is None or sub_char.isdigit() else function)


# (set-syntax-from-char to-char from-char &optional to-readtable from-readtable) => T
@primitive("SET-SYNTAX-FROM-CHAR", 2, 4)
def set_syntax_from_char(m, args, node) -> None:
    target = _current_readtable(m, args, 2)
    source = _readtable(m, _optional(args, 3, NIL))
    target.set_syntax_from_char(_character(args[0]), _character(args[1]), source)
    _return(m, T)


# (sfi-impl::standard-readtable-copy): the initial value of *readtable*
@primitive("SFI-IMPL:STANDARD-READTABLE-COPY", 0, 0)
def standard_readtable_copy(m, args, node) -> None:
    _return(m, STANDARD_READTABLE.copy())
