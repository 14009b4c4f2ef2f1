"""FORMAT: Common Lisp's format directives, with the output of SBCL 2.2.9.

`format_to_string` parses a control string into directives (nested for ~[ ~{ ~( ~<), then
interprets them over the arguments, writing to an output that knows its column (for ~&, ~T
and for where the pretty printer breaks ~A and ~S output). Floats go through the digit
generator of the printer, with SBCL's FLONUM-TO-STRING, ~F, ~E, ~G and ~$ rules on top.

~<...~:> logical blocks are written on one line (FORMAT's output is no pretty-printing
stream). Not supported: ~/function/ (it raises a SIMPLE-ERROR).
"""

from __future__ import annotations

import functools
import math
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from functools import partial

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    Package,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    lisp_list,
    list_items,
)
from cram_sfi.lisp.printer import (
    DEFAULT_VARIABLES,
    LOG10_2,
    NotReadable,
    PrintVariables,
    char_downcase,
    char_name,
    char_upcase,
    float_digits,
    integer_digits,
    write_to_string,
)
from cram_sfi.machine.builtins.arrays import extend_string
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.output_streams import output_stream
from cram_sfi.machine.builtins.registry import (
    Builtin,
    BuiltinContext,
    LispError,
    builtin,
    type_error,
)
from cram_sfi.machine.values import NativeFunction


def format_to_string(control: str, args: list, package: Package | None = None, *,
                     column: int = 0, pretty: bool = True,
                     variables: PrintVariables = DEFAULT_VARIABLES) -> str:
    """`(format nil control . args)`; `column` is where the output starts on its line,
    `pretty` is *print-pretty*, `variables` the other printer variables."""
    output = _Output(column)
    _Interpreter(package, output, pretty, variables=variables).run_control(control,
                                                                           _Args(list(args)))
    return output.text()


def check_format(control: str, args: list, package: Package | None = None) -> None:
    """Signal what `(format nil control . args)` would signal, without printing the
    arguments (for text nobody reads: printing is most of FORMAT's cost, and cannot fail)."""
    _Interpreter(package, _Output(0), printing=False).run_control(control, _Args(list(args)))


@builtin("FORMAT", context=True)
def lisp_format(ctx: BuiltinContext, destination: object, control: object, *args: object):
    """(format destination control &rest args): destination NIL returns the string; T is
    *standard-output*; a string with a fill pointer is appended to; else it is the stream to
    write to. The control is a string, or a
    function FORMATTER made."""
    from cram_sfi.machine.structures import printable

    if not isinstance(control, str):
        control = formatter_control(control)
    args = tuple(printable(ctx.heap_get, arg, ctx.current_package()) for arg in args)
    if destination is NIL or type(destination) is HeapArray:
        output = _Output(0)
        _interpret(ctx, output, control, _Args(list(args)))
        if destination is NIL:
            return output.text()
        extend_string(ctx, destination, output.text())  # a string with a fill pointer
        return NIL
    format_to_stream(ctx, output_stream(ctx, NIL if destination is T else destination),
                     control, list(args))
    return NIL


def format_to_stream(ctx: BuiltinContext, stream, control: str, args: list) -> list:
    """Interpret `control` over `args`, writing to `stream`; the arguments left unused."""
    output = _Output(stream.column(ctx))
    remaining = _Args(args)
    _interpret(ctx, output, control, remaining)
    stream.write(ctx, output.text())
    return args[remaining.position:]


def _interpret(ctx: BuiltinContext, output: _Output, control: str, args: _Args) -> None:
    interpreter = _Interpreter(ctx.current_package(), output, print_pretty(ctx),
                               variables=print_variables(ctx))
    try:
        interpreter.run_control(control, args)
    except NotReadable as error:
        raise print_not_readable(error.obj) from None


def print_not_readable(obj: object) -> LispError:
    """The PRINT-NOT-READABLE error for `obj` (*print-readably* is true)."""
    return LispError("PRINT-NOT-READABLE", f"{write_to_string(obj, escape=True)} cannot be "
                     "printed readably.", OBJECT=obj)


@builtin("SFI-IMPL:%MAKE-FORMATTER")
def make_formatter(control: object) -> NativeFunction:
    """(formatter control): a function of (stream &rest arguments) that FORMATs the control
    string to the stream and returns the arguments it did not use. FORMAT knows it by its
    name and reads the control string back."""
    if not isinstance(control, str):
        raise type_error(control, "STRING")
    _parsed(control)  # a bad control string is an error here, as when SBCL compiles it
    return NativeFunction(FORMATTER, Builtin(FORMATTER_NAME, partial(_formatter_call, control),
                                             1, None, True, False))


FORMATTER_NAME = "SFI-IMPL:FORMATTER"
FORMATTER = impl_symbol("FORMATTER")


def _formatter_call(control: str, ctx: BuiltinContext, stream: object, *args: object):
    return lisp_list(format_to_stream(ctx, output_stream(ctx, stream), control, list(args)))


def formatter_control(control: object) -> str:
    """The control string of a function FORMATTER made; anything else is a TYPE-ERROR."""
    implementation = getattr(control, "implementation", None)
    if type(control) is NativeFunction and type(implementation) is Builtin \
            and implementation.symbol_name == FORMATTER_NAME:
        return implementation.function.args[0]
    raise type_error(control, "STRING")


@builtin("SFI-IMPL:LOG-MESSAGE", context=True)
def log_message(ctx: BuiltinContext, level: object, logger: object, control: object,
                *args: object):
    """roslisp's ros-info & co.: the message goes to the ROS log, not to the program's output,
    and nothing reads it back; it is checked as FORMAT would read it (a bad control string or a
    missing argument is an error, as on the robot), not printed."""
    if not isinstance(control, str):
        raise type_error(control, "STRING")
    check_format(control, list(args), ctx.current_package())
    return NIL


def print_pretty(ctx: BuiltinContext) -> bool:
    """*print-pretty* as the machine has it (SBCL's default, T, if it cannot tell)."""
    pretty = getattr(ctx, "print_pretty", None)
    return pretty() if callable(pretty) else True


_VARIABLE_SYMBOLS = {name: cl_symbol(f"*PRINT-{name}*") for name in
                     ("BASE", "RADIX", "CASE", "GENSYM", "LENGTH", "LEVEL", "READABLY",
                      "RIGHT-MARGIN")}


def print_variables(ctx: BuiltinContext, given: dict[str, object] | None = None
                    ) -> PrintVariables:
    """The printer variables' current values (SBCL's defaults if the machine cannot tell),
    overridden by `given` (WRITE's keyword arguments, by name without the stars)."""
    read = getattr(ctx, "special_value", None)
    if read is None and not given:
        return DEFAULT_VARIABLES
    values = {name: (given[name] if given and name in given else
                     read(symbol) if read is not None else _DEFAULTS[name])
              for name, symbol in _VARIABLE_SYMBOLS.items()}
    base = values["BASE"]
    if isinstance(base, bool) or not isinstance(base, int) or not 2 <= base <= 36:
        raise type_error(base, "INTEGER")
    case = values["CASE"]
    return PrintVariables(base=base, radix=values["RADIX"] is not NIL,
                          case=case.name if isinstance(case, Symbol) else "UPCASE",
                          gensym=values["GENSYM"] is not NIL,
                          length=_limit(values["LENGTH"]), level=_limit(values["LEVEL"]),
                          readably=values["READABLY"] is not NIL,
                          right_margin=_limit(values["RIGHT-MARGIN"]))


_DEFAULTS = {"BASE": 10, "RADIX": NIL, "CASE": NIL, "GENSYM": T, "LENGTH": NIL, "LEVEL": NIL,
             "READABLY": NIL, "RIGHT-MARGIN": NIL}


def _limit(value: object) -> int | None:
    if value is NIL:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise type_error(value, "UNSIGNED-BYTE")
    return value


# --- parsing ----------------------------------------------------------------------------------


@dataclass
class _Directive:
    char: str  # upper case
    colon: bool
    atsign: bool
    params: list[tuple[int, object]]  # (offset in the control string, value)
    start: int  # offset of the tilde
    end: int  # offset after the directive character


@dataclass
class _Group:
    """A directive with a body: ~[...~] ~{...~} ~(...~) ~<...~>, split at ~; into clauses."""

    directive: _Directive
    clauses: list[list[object]] = field(default_factory=list)
    separators: list[_Directive] = field(default_factory=list)
    close: _Directive | None = None


class _ParameterSource:
    """A parameter given as V (the next argument) or # (the number of arguments left)."""

    def __init__(self, name: str):
        self.name = name


_ARG, _REMAINING = _ParameterSource("V"), _ParameterSource("#")
_OPENERS = {"[": "]", "{": "}", "(": ")", "<": ">"}
# Skipped after ~newline: SBCL's whitespace[1] (no-break space is not among them).
_FORMAT_WHITESPACE = frozenset(" \t\n\r\f\b")


def _starts_parameter(ch: str) -> bool:
    return "0" <= ch <= "9" or ch in "+-vV#'"


class _Parser:
    def __init__(self, control: str):
        self.control = control

    def parse(self) -> list[object]:
        return self.group(self.tokenize(), 0, None)[0]

    def tokenize(self) -> list[object]:
        control = self.control
        tokens: list[object] = []
        index = 0
        while index < len(control):
            tilde = control.find("~", index)
            if tilde < 0:
                tokens.append(control[index:])
                break
            if tilde > index:
                tokens.append(control[index:tilde])
            directive = self.directive(tilde)
            index = directive.end
            if directive.char == "\n":
                index = self.newline_directive(directive, tokens)
            else:
                tokens.append(directive)
        return tokens

    def newline_directive(self, directive: _Directive, tokens: list[object]) -> int:
        """~newline: drop the newline and the whitespace after it (~:newline keeps the
        whitespace, ~@newline keeps the newline)."""
        if directive.colon and directive.atsign:
            raise self.error("Cannot specify both colon and at-sign for this directive",
                             directive.end - 1)
        if directive.atsign:
            tokens.append("\n")
        index = directive.end
        if not directive.colon:
            while index < len(self.control) and self.control[index] in _FORMAT_WHITESPACE:
                index += 1
        return index

    def directive(self, start: int) -> _Directive:
        """The directive whose tilde is at `start`: parameters, modifiers, character."""
        posn, params = self.parameters(start)
        colon = atsign = False
        while (ch := self.char_at(posn, start)) in ":@":
            if ch == ":" and colon or ch == "@" and atsign:
                raise self.error("Too many colons supplied" if ch == ":"
                                 else "Too many at-signs supplied", posn)
            colon, atsign = colon or ch == ":", atsign or ch == "@"
            posn += 1
        if _starts_parameter(ch) or ch == ",":
            raise self.error("Parameters found after modifiers", posn)
        end = posn + 1
        if ch == "/":  # ~/package:function/
            end = self.control.find("/", end) + 1
            if not end:
                raise self.error("No matching closing slash", posn)
        return _Directive(ch.upper(), colon, atsign, params, start, end)

    def parameters(self, start: int) -> tuple[int, list[tuple[int, object]]]:
        """The comma-separated parameters after the tilde at `start`, and where they end."""
        control = self.control
        posn = start + 1
        params: list[tuple[int, object]] = []
        while True:
            ch = self.char_at(posn, start)
            if ch == ",":
                params.append((posn, None))
                posn += 1
                continue
            if not _starts_parameter(ch):
                # after a comma there is one more parameter, empty ("~5,a" has two)
                if posn > start + 1 and control[posn - 1] == ",":
                    params.append((posn - 1, None))
                return posn, params
            value, end = self.parameter(posn, start)
            params.append((posn, value))
            if self.char_at(end, start) != ",":
                return end, params
            posn = end + 1

    def parameter(self, posn: int, start: int) -> tuple[object, int]:
        """A parameter starting at `posn`: a number, 'c, V or #, and where it ends."""
        ch = self.control[posn]
        if ch in "vV":
            return _ARG, posn + 1
        if ch == "#":
            return _REMAINING, posn + 1
        if ch == "'":
            return self.char_at(posn + 1, start), posn + 2
        return self.integer_param(posn)

    def char_at(self, posn: int, start: int) -> str:
        if posn >= len(self.control):
            raise self.error("String ended before directive was found", start)
        return self.control[posn]

    def integer_param(self, posn: int) -> tuple[int | None, int]:
        control = self.control
        end = posn + 1 if control[posn] in "+-" else posn
        while end < len(control) and control[end].isdigit() and control[end] < "\x80":
            end += 1
        digits = control[posn:end]
        return (int(digits) if digits not in "+-" else None), end

    def group(self, tokens: list[object], index: int,
              opener: _Directive | None) -> tuple[list[object], int]:
        """The nodes of `tokens` from `index` up to the closer of `opener`."""
        nodes: list[object] = []
        while index < len(tokens):
            token = tokens[index]
            index += 1
            if not isinstance(token, _Directive):
                nodes.append(token)
            elif token.char in _OPENERS:
                group, index = self.group_body(tokens, index, token)
                nodes.append(group)
            elif token.char in ")]}>;" and opener is not None:
                return nodes, index - 1
            elif token.char in ")]}>;":
                raise self.unmatched(token)
            else:
                nodes.append(token)
        if opener is not None:
            raise self.error(_UNCLOSED[opener.char], opener.start + 1)
        return nodes, index

    def group_body(self, tokens: list[object], index: int,
                   opener: _Directive) -> tuple[_Group, int]:
        group = _Group(opener)
        closer_char = _OPENERS[opener.char]
        while True:
            clause, index = self.group(tokens, index, opener)
            group.clauses.append(clause)
            token = tokens[index]
            index += 1
            if token.char == closer_char:
                group.close = token
                return group, index
            if token.char != ";" or opener.char not in "[<":
                raise self.unmatched(token)
            group.separators.append(token)

    def unmatched(self, directive: _Directive) -> LispError:
        return self.error(_UNOPENED[directive.char], directive.end - 1)

    def error(self, complaint: str, offset: int) -> LispError:
        return format_error(complaint, self.control, offset)


_UNCLOSED = {"[": "No corresponding close bracket", "{": "No corresponding close brace",
             "(": "No corresponding close paren", "<": "No corresponding close bracket"}
_UNOPENED = {"]": "No corresponding open bracket", "}": "No corresponding open brace",
             ")": "no corresponding open paren", ">": "No corresponding open bracket",
             ";": "~; not contained within either ~[...~] or ~<...~>"}


def format_error(complaint: str, control: str, offset: int) -> LispError:
    """SBCL's FORMAT-ERROR report: the complaint, the control string, a caret under `offset`."""
    message = f"error in FORMAT: {complaint}\n  {control}\n  {' ' * offset}^"
    return LispError("ERROR", message)  # SBCL's FORMAT-ERROR is an ERROR, not a SIMPLE-ERROR


# --- interpretation ---------------------------------------------------------------------------


class _Args:
    """The arguments a directive list consumes: all of them and how many are used."""

    __slots__ = ("items", "position")

    def __init__(self, items: list[object]):
        self.items = items
        self.position = 0

    def remaining(self) -> int:
        return len(self.items) - self.position

    def next(self) -> object:
        item = self.items[self.position]
        self.position += 1
        return item


class _UpAndOut(Exception):
    """~^ with nothing left: ends the innermost iteration (or the whole FORMAT)."""


class _UpUpAndOut(Exception):
    """~:^ with no sublists left: ends the enclosing ~:{ iteration."""


class _Output:
    """Text written so far, its column, and the ~( case conversions in effect."""

    def __init__(self, column: int):
        self.parts: list[str] = []
        self.column = column
        self.converters: list[_CaseConverter] = []

    def write(self, text: str) -> None:
        if not text:
            return
        for converter in reversed(self.converters):
            text = converter.convert(text)
        self.parts.append(text)
        newline = text.rfind("\n")
        self.column = len(text) - newline - 1 if newline >= 0 else self.column + len(text)

    def text(self) -> str:
        return "".join(self.parts)


class _CaseConverter:
    """~( ~): downcase, ~:( capitalize words, ~@( capitalize the first word, ~:@( upcase."""

    def __init__(self, kind: str):
        self.kind = kind
        self.in_word = False  # capitalizing: inside a word; capitalizing first: done

    def convert(self, text: str) -> str:
        return "".join(self.convert_char(ch) for ch in text)

    def convert_char(self, ch: str) -> str:
        if self.kind == "upcase":
            return char_upcase(ch)
        if self.kind == "downcase":
            return char_downcase(ch)
        if not _is_alphanumeric(ch):
            if self.kind == "capitalize":
                self.in_word = False
            return ch
        if self.in_word:
            return char_downcase(ch)
        self.in_word = True
        return char_upcase(ch)


def _is_alphanumeric(ch: str) -> bool:
    if ch < "\x80":
        return ch.isalnum()
    category = unicodedata.category(ch)
    return category[0] == "L" or category == "Nd"


@functools.lru_cache(maxsize=4096)
def _parsed(control: str) -> list[object]:
    """The directives of a control string (plans log with the same few strings over and
    over; the interpreter does not change what the parser made)."""
    return _Parser(control).parse()


class _Interpreter:
    def __init__(self, package: Package | None, output: _Output, pretty: bool = True,
                 printing: bool = True, variables: PrintVariables = DEFAULT_VARIABLES):
        self.package = package
        self.variables = variables
        self.output = output
        self.pretty = pretty
        self.printing = printing  # False: ~A and ~S print nothing (see `check_format`)
        self.control = ""
        self.outside_args: list[_Args | None] = []  # the sublists left, in each ~:{

    def run_control(self, control: str, args: _Args) -> None:
        """Interpret a control string; a ~^ at its top level ends it."""
        saved, self.control = self.control, control
        try:
            self.run(_parsed(control), args)
        except _UpAndOut:
            pass
        finally:
            self.control = saved

    def run(self, nodes: list[object], args: _Args) -> None:
        for node in nodes:
            if isinstance(node, str):
                self.output.write(node)
            elif isinstance(node, _Group):
                _GROUPS[node.directive.char](self, node, args)
            else:
                interpret = _DIRECTIVES.get(node.char)
                if interpret is None:
                    name = char_name(ord(node.char))
                    raise self.error(f"Unknown format directive (character: {name})",
                                     node.end - 1)
                interpret(self, node, args)

    def error(self, complaint: str, offset: int) -> LispError:
        return format_error(complaint, self.control, offset)

    def next_arg(self, directive: _Directive, args: _Args) -> object:
        if not args.remaining():
            raise self.error("No more arguments", directive.end - 1)
        return args.next()

    def params(self, directive: _Directive, args: _Args, *defaults: object) -> list[object]:
        """The directive's parameters, defaults filled in (SBCL's INTERPRET-BIND-DEFAULTS)."""
        if len(directive.params) > len(defaults):
            offset = directive.params[len(defaults)][0]
            raise self.error(f"Too many parameters, expected no more than {len(defaults)}",
                             offset)
        values = list(defaults)
        for index, (offset, value) in enumerate(directive.params):
            if value is _ARG:
                if not args.remaining():
                    raise self.error("No more arguments", offset)
                value = _param_value(args.next())
                values[index] = defaults[index] if value is NIL else value
            elif value is _REMAINING:
                values[index] = args.remaining()
            elif value is not None:
                values[index] = value
        return values

    def write(self, text: str) -> None:
        self.output.write(text)

    def print_object(self, obj: object, escape: bool) -> None:
        """PRINC or PRIN1 to the output, breaking lines relative to its column."""
        if not self.printing:
            return
        self.write(write_to_string(obj, escape=escape, package=self.package,
                                   column=self.output.column, pretty=self.pretty,
                                   variables=self.variables))

    def object_text(self, obj: object, escape: bool, base: int | None = None) -> str:
        """PRINC-TO-STRING or PRIN1-TO-STRING (a fresh stream: column 0)."""
        return write_to_string(obj, escape=escape, package=self.package, base=base,
                               pretty=self.pretty, variables=self.variables)

    def check_modifier(self, directive: _Directive, colon: bool = False,
                       atsign: bool = False) -> None:
        for name, forbidden in (("colon", colon), ("at-sign", atsign)):
            if forbidden:
                raise self.error(f"The {name} modifier cannot be used with this directive.",
                                 directive.end - 1)


def _param_value(value: object) -> object:
    """A V parameter: characters become one-character strings, as written ones are."""
    return value.char if isinstance(value, Char) else value


def _check_integer(value: object) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise type_error(value, "INTEGER")
    return value


def _check_char(value: object) -> str:
    if isinstance(value, str) and len(value) == 1:
        return value
    raise type_error(value, "CHARACTER")


def _write_field(interp: _Interpreter, text: str, mincol, colinc, minpad, padchar,
                 pad_left: bool) -> None:
    """SBCL's FORMAT-WRITE-FIELD: pad `text` to at least `mincol` columns."""
    if colinc is not None and _check_integer(colinc) <= 0:
        raise interp.error(f"The value of colinc is {colinc}, should be a positive integer",
                           0)
    if mincol is not None and _check_integer(mincol) < 0:
        raise interp.error(
            f"The value of mincol is {mincol}, should be a non-negative integer", 0)
    padchar = _check_char(padchar)
    minpad = _check_integer(minpad)
    padding = padchar * max(minpad, 0)
    if mincol is not None and colinc is not None:
        chars = len(text) + max(minpad, 0)
        while chars < mincol:
            padding += padchar * colinc
            chars += colinc
    interp.write(padding + text if pad_left else text + padding)


# --- ~A ~S ~W ~C -------------------------------------------------------------------------------


def _format_aesthetic(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~mincol,colinc,minpad,padcharA (and ~S): PRINC (PRIN1) the argument, ~:A prints NIL as ()
    escape = directive.char == "S"
    if directive.params:
        mincol, colinc, minpad, padchar = interp.params(directive, args, 0, 1, 0, " ")
        arg = interp.next_arg(directive, args)
        text = "()" if directive.colon and arg is NIL else interp.object_text(arg, escape)
        _write_field(interp, text, mincol, colinc, minpad, padchar, directive.atsign)
        return
    arg = interp.next_arg(directive, args)
    if directive.colon and arg is NIL:
        interp.write("()")
    else:
        interp.print_object(arg, escape)


def _format_write(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    interp.params(directive, args)
    interp.print_object(interp.next_arg(directive, args), True)


def _format_character(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~C the character, ~:C its name unless it prints, ~@C as #\x
    interp.params(directive, args)
    arg = interp.next_arg(directive, args)
    if not isinstance(arg, Char):
        raise interp.error(f"{interp.object_text(arg, True)} is not of type CHARACTER.",
                           directive.end - 1)
    if directive.colon:
        code = arg.code
        printing = 32 < code < 127 or code > 159
        interp.write(arg.char if printing else _capitalize(char_name(code)))
    elif directive.atsign:
        interp.print_object(arg, True)
    else:
        interp.write(arg.char)


def _capitalize(text: str) -> str:
    converter = _CaseConverter("capitalize")
    return converter.convert(text)


# --- ~D ~B ~O ~X ~R -----------------------------------------------------------------------------


def _format_integer(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    base = _INTEGER_BASES[directive.char]
    if not (directive.colon or directive.atsign or directive.params):
        interp.write(write_to_string(interp.next_arg(directive, args), escape=False,
                                     package=interp.package, column=interp.output.column,
                                     base=base, pretty=interp.pretty,
                                     variables=interp.variables))
        return
    mincol, padchar, commachar, interval = interp.params(directive, args, 0, " ", ",", 3)
    _print_integer(interp, interp.next_arg(directive, args), directive, base, mincol,
                   padchar, commachar, interval)


_INTEGER_BASES = {"D": 10, "B": 2, "O": 8, "X": 16}


def _print_integer(interp: _Interpreter, number: object, directive: _Directive, base: int,
                   mincol, padchar, commachar, interval) -> None:
    """SBCL's FORMAT-PRINT-INTEGER; anything but an integer is just PRINC'd."""
    if isinstance(number, bool) or not isinstance(number, int):
        interp.write(write_to_string(number, escape=False, package=interp.package,
                                     column=interp.output.column, base=base,
                                     pretty=interp.pretty, variables=interp.variables))
        return
    text = integer_digits(abs(number), base)
    if directive.colon:
        text = _add_commas(text, _check_char(commachar), _check_integer(interval))
    if number < 0:
        text = "-" + text
    elif directive.atsign:
        text = "+" + text
    _write_field(interp, text, mincol, 1, 0, padchar, True)


def _add_commas(digits: str, commachar: str, interval: int) -> str:
    first = (len(digits) - 1) % interval + 1
    groups = [digits[:first]] + [digits[i:i + interval]
                                 for i in range(first, len(digits), interval)]
    return commachar.join(groups)


def _format_radix(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~nR in base n, ~R English, ~:R ordinal English, ~@R Roman, ~:@R old Roman
    base, mincol, padchar, commachar, interval = interp.params(directive, args, None, 0, " ",
                                                               ",", 3)
    arg = interp.next_arg(directive, args)
    if base is not None:
        _print_integer(interp, arg, directive, _check_integer(base), mincol, padchar,
                       commachar, interval)
        return
    if isinstance(arg, bool) or not isinstance(arg, int):
        raise interp.error(f"{interp.object_text(arg, True)} is not of type INTEGER.",
                           directive.end - 1)
    if directive.atsign:
        interp.write(_roman(arg, old=directive.colon))
    else:
        interp.write(_ordinal(arg) if directive.colon else _cardinal(arg))


_ONES = ("", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine")
_TEENS = ("ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen",
          "seventeen", "eighteen", "nineteen")
_TENS = ("", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety")
_PERIODS = ("", " thousand", " million", " billion", " trillion", " quadrillion",
            " quintillion", " sextillion", " septillion", " octillion", " nonillion",
            " decillion", " undecillion", " duodecillion", " tredecillion",
            " quattuordecillion", " quindecillion", " sexdecillion", " septendecillion",
            " octodecillion", " novemdecillion", " vigintillion")
_ORDINAL_ONES = ("", "first", "second", "third", "fourth", "fifth", "sixth", "seventh",
                 "eighth", "ninth")
_ORDINAL_TENS = ("", "tenth", "twentieth", "thirtieth", "fortieth", "fiftieth", "sixtieth",
                 "seventieth", "eightieth", "ninetieth")


def _cardinal(n: int) -> str:
    if n == 0:
        return "zero"
    if n < 0:
        return "negative " + _cardinal_positive(-n, n)
    return _cardinal_positive(n, n)


def _cardinal_positive(n: int, original: int) -> str:
    groups = []
    while n:
        n, group = divmod(n, 1000)
        groups.append(group)
    if len(groups) > len(_PERIODS):
        raise LispError("SIMPLE-ERROR",
                        f"Number too large to print in English: {_with_commas(original)}")
    words = [_small_cardinal(group) + _PERIODS[period]
             for period, group in reversed(list(enumerate(groups))) if group]
    return " ".join(words)


def _with_commas(n: int) -> str:
    return ("-" if n < 0 else "") + _add_commas(str(abs(n)), ",", 3)


def _small_cardinal(n: int) -> str:
    hundreds, rest = divmod(n, 100)
    words = [_ONES[hundreds] + " hundred"] if hundreds else []
    if rest:
        tens, ones = divmod(rest, 10)
        if tens > 1:
            words.append(_TENS[tens] + ("-" + _ONES[ones] if ones else ""))
        elif tens == 1:
            words.append(_TEENS[ones])
        else:
            words.append(_ONES[ones])
    return " ".join(words)


def _ordinal(n: int) -> str:
    prefix = "negative " if n < 0 else ""
    number = abs(n)
    top, bottom = divmod(number, 100)
    text = _cardinal(number - bottom) if top else ""
    if top and bottom:
        text += " "
    tens, ones = divmod(bottom, 10)
    if bottom == 12:
        text += "twelfth"
    elif tens == 1:
        text += _TEENS[ones] + "th"
    elif tens == 0 and ones:
        text += _ORDINAL_ONES[ones]
    elif ones == 0 and tens:
        text += _ORDINAL_TENS[tens]
    elif bottom:
        text += _TENS[tens] + "-" + _ORDINAL_ONES[ones]
    elif number:
        text += "th"
    else:
        text += "zeroth"
    return prefix + text


_ROMAN = ((1000, "M"), (500, "D"), (100, "C"), (50, "L"), (10, "X"), (5, "V"), (1, "I"))
_ROMAN_SUBTRACTIVE = ((1000, "M", 100, "C"), (500, "D", 100, "C"), (100, "C", 10, "X"),
                      (50, "L", 10, "X"), (10, "X", 1, "I"), (5, "V", 1, "I"), (1, "I", 0, ""))


def _roman(n: int, old: bool) -> str:
    limit = 5000 if old else 4000
    if not 0 < n < limit:
        kind = "old Roman" if old else "Roman"
        raise LispError("SIMPLE-ERROR",
                        f"Number too large to print in {kind} numerals: {_with_commas(n)}")
    digits = []
    if old:
        for value, letter in _ROMAN:
            count, n = divmod(n, value)
            digits.append(letter * count)
        return "".join(digits)
    for value, letter, sub_value, sub_letter in _ROMAN_SUBTRACTIVE:
        count, n = divmod(n, value)
        digits.append(letter * count)
        if sub_value and n >= value - sub_value:
            digits.append(sub_letter + letter)
            n -= value - sub_value
    return "".join(digits)


def _format_plural(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~P "s" unless the argument is 1, ~:P the previous argument, ~@P "y" or "ies"
    interp.params(directive, args)
    if directive.colon:
        if args.position == 0:
            raise interp.error("No previous argument", directive.end - 1)
        arg = args.items[args.position - 1]
    else:
        arg = interp.next_arg(directive, args)
    one = type(arg) is int and arg == 1
    if directive.atsign:
        interp.write("y" if one else "ies")
    elif not one:
        interp.write("s")


# --- ~F ~E ~G ~$ ------------------------------------------------------------------------------


def _float_of(number: object) -> tuple[float, bool] | None:
    """(value, single) for a float, a rational as SBCL coerces it to single-float, else None."""
    if isinstance(number, SingleFloat):
        return float(number), True
    if isinstance(number, float):
        return number, False
    if isinstance(number, (int, Fraction)) and not isinstance(number, bool):
        return float(rational_to_single(number)), True
    return None


def rational_to_single(q: int | Fraction) -> SingleFloat:
    """The single-float nearest to the rational `q`, ties to even (SBCL's COERCE)."""
    if q == 0:
        return SingleFloat(0.0)
    magnitude = abs(Fraction(q))
    exponent = magnitude.numerator.bit_length() - magnitude.denominator.bit_length()
    if Fraction(2) ** exponent > magnitude:
        exponent -= 1
    shift = max(exponent - 23, -149)
    mantissa = round(magnitude / Fraction(2) ** shift)
    return SingleFloat(math.copysign(math.ldexp(mantissa, shift), q))


def _sign_bit(value: float) -> bool:
    return math.copysign(1.0, value) < 0


def _format_fixed(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~w,d,k,overflowchar,padcharF
    interp.check_modifier(directive, colon=directive.colon)
    w, d, k, ovf, pad = interp.params(directive, args, None, None, None, None, " ")
    number = interp.next_arg(directive, args)
    value = _float_of(number)
    if value is None:
        _write_field(interp, interp.object_text(number, False), w, 1, 0, pad, False)
    else:
        _fixed(interp, value, w, d, k, ovf, pad, directive.atsign)


def _fixed(interp: _Interpreter, value: tuple[float, bool], w, d, k, ovf, pad,
           atsign: bool) -> bool:
    """SBCL's FORMAT-FIXED-AUX; whether the field overflowed."""
    x, single = value
    if not math.isfinite(x):
        interp.print_object(SingleFloat(x) if single else x, True)
        return False
    negative = _sign_bit(x)
    spaceleft = w
    if w is not None and (atsign or negative):
        spaceleft -= 1
    text, lpoint, tpoint = _flonum_to_string(abs(x), single, spaceleft, d, k)
    if d == 0:
        tpoint = False
    if w is not None:
        spaceleft, lpoint, tpoint = _optional_zeros(spaceleft, text, lpoint, tpoint)
    if w is not None and spaceleft < 0 and ovf is not None:
        interp.write(_check_char(ovf) * w)
        return True
    padding = _check_char(pad) * spaceleft if w is not None else ""
    sign = "-" if negative else "+" if atsign else ""
    interp.write(padding + sign + ("0" if lpoint else "") + text + ("0" if tpoint else ""))
    return False


def _optional_zeros(spaceleft: int, text: str, lpoint: bool,
                    tpoint: bool) -> tuple[int, bool, bool]:
    """The room left in a field of `spaceleft` for `text` and for the zero before a leading
    point (which wins, if the text has to show a digit) and after a trailing point."""
    spaceleft -= len(text)
    if lpoint:
        if spaceleft > 0 or tpoint:
            spaceleft -= 1
        else:
            lpoint = False
    if tpoint:
        if spaceleft > 0:
            spaceleft -= 1
        else:
            tpoint = False
    return spaceleft, lpoint, tpoint


def _flonum_to_string(x: float, single: bool, width=None, fdigits=None, scale=None,
                      fmin=None) -> tuple[str, bool, bool]:
    """SBCL's FLONUM-TO-STRING: x >= 0 in fixed notation, e.g. ".5" or "12.".

    (text, whether it starts with the point, whether it ends with it).
    """
    scale_or_0, fmin_or_0 = scale or 0, fmin or 0
    if fdigits is not None:
        exponent, digits = float_digits(x, single, min(-(fdigits + scale_or_0), -fmin_or_0))
    elif width is not None and width > 1:
        by_width = float_digits(x, single, max(1, width - 1 + min(scale_or_0, 0)), True)
        by_fmin = float_digits(x, single, -(fmin_or_0 + scale_or_0))
        exponent, digits = by_width if len(by_width[1]) >= len(by_fmin[1]) else by_fmin
    else:
        exponent, digits = float_digits(x, single)
    if x != 0:
        exponent += scale_or_0
    if exponent > 0:
        whole = min(len(digits), exponent)
        text = digits[:whole] + "0" * (exponent - len(digits)) + "." + digits[whole:]
        if fdigits is not None:
            text += "0" * (fdigits - (len(digits) - whole))
    else:
        shown = digits
        if fdigits is not None:
            end = min(len(digits), max(fmin_or_0, fdigits + exponent))
            if end < 0:  # SBCL writes the digits up to this end, and fails
                raise LispError("TYPE-ERROR", f"The bounding indices 0 and {end} are bad for "
                                f"a sequence of length {len(digits)}")
            shown = digits[:end]
        text = "." + "0" * -exponent + shown
        if fdigits is not None:
            text += "0" * (fdigits + exponent - len(digits))
    return text, text[0] == ".", text[-1] == "."


def _format_exponential(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~w,d,e,k,overflowchar,padchar,exptcharE
    interp.check_modifier(directive, colon=directive.colon)
    w, d, e, k, ovf, pad, mark = interp.params(directive, args, None, None, None, 1, None,
                                               " ", None)
    number = interp.next_arg(directive, args)
    value = _float_of(number)
    if value is None:
        _write_field(interp, interp.object_text(number, False), w, 1, 0, pad, False)
    else:
        _exponential(interp, value, w, d, e, k, ovf, pad, mark, directive.atsign)


def _exponential(interp: _Interpreter, value: tuple[float, bool], w, d, e, k, ovf, pad,
                 mark, atsign: bool) -> None:
    """SBCL's FORMAT-EXP-AUX."""
    x, single = value
    if not math.isfinite(x):
        interp.print_object(SingleFloat(x) if single else x, True)
        return
    negative = _sign_bit(x)
    scaled, exponent = _scale_exponent(abs(x), single)
    if scaled == 1.0:
        k -= 1
    exponent -= k
    exponent_text = str(abs(exponent))
    exponent_length = max(len(exponent_text), e) if e is not None else len(exponent_text)
    spaceleft = None
    if w is not None:
        spaceleft = w - 2 - exponent_length - (1 if atsign or negative else 0)
    if w is not None and ovf is not None and e is not None and exponent_length > e:
        interp.write(_check_char(ovf) * w)
        return
    fdigits = (d + 1 - k if k > 0 else d) if d is not None else None
    fmin = 1 if k < 0 else fdigits
    text, lpoint, tpoint = _flonum_to_string(scaled, single, spaceleft, fdigits, k, fmin)
    if fdigits == 0:
        tpoint = False
    if w is not None:
        spaceleft, lpoint, tpoint = _optional_zeros(spaceleft, text, lpoint, tpoint)
    if w is not None and spaceleft < 0 and ovf is not None:
        interp.write(_check_char(ovf) * w)
        return
    padding = _check_char(pad) * spaceleft if w is not None else ""
    sign = "-" if negative else "+" if atsign else ""
    marker = _check_char(mark) if mark is not None else ("e" if single else "d")
    zeros = "0" * (e - len(exponent_text)) if e is not None else ""
    interp.write(padding + sign + ("0" if lpoint else "") + text + ("0" if tpoint else "")
                 + marker + ("-" if exponent < 0 else "+") + zeros + exponent_text)


def _scale_exponent(x: float, single: bool) -> tuple[float, int]:
    """SBCL's SCALE-EXPONENT: (z, e) with x ~ z * 10^e, 0.1 <= z < 1, computed in doubles
    (so not exactly); z is rounded back to single-float for a single."""
    if x == 0:
        return 0.0, 1
    exponent = math.frexp(x)[1]
    ex = round(exponent * LOG10_2)
    if ex < 0:
        if x < 2.2250738585072014e-308:  # subnormal: scale in two steps to avoid overflow
            x = x * 1.0e16 * _power_of_ten(-ex - 16)
        else:
            x = x * 10.0 * _power_of_ten(-ex - 1)
    else:
        x = x / 10.0 / _power_of_ten(ex - 1)
    divisor, y = 10.0, x
    while not y < 1.0:
        y = x / divisor
        divisor *= 10.0
        ex += 1
    multiplier, z = 10.0, y
    while not z >= 0.1:
        z = y * multiplier
        multiplier *= 10.0
        ex -= 1
    return (float(SingleFloat(z)) if single else z), ex


def _power_of_ten(n: int) -> float:
    return 10.0 ** n


def _format_general(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~w,d,e,k,overflowchar,padchar,exptcharG: ~F when it fits the magnitude, else ~E
    interp.check_modifier(directive, colon=directive.colon)
    w, d, e, k, ovf, pad, mark = interp.params(directive, args, None, None, None, None,
                                               None, " ", None)
    number = interp.next_arg(directive, args)
    value = _float_of(number)
    if value is None:
        _write_field(interp, interp.object_text(number, False), w, 1, 0, pad, False)
        return
    x, single = value
    if not math.isfinite(x):
        interp.print_object(SingleFloat(x) if single else x, True)
        return
    magnitude = _scale_exponent(abs(x), single)[1]
    if d is None:
        text = _flonum_to_string(abs(x), single)[0]
        d = max(1 if len(text) == 1 else len(text) - 1, min(magnitude, 7))
    exponent_width = e + 2 if e is not None else 4
    width = w - exponent_width if w is not None else None
    fraction_digits = d - magnitude
    if 0 <= fraction_digits <= d:
        overflowed = _fixed(interp, value, width, fraction_digits, None, ovf, pad,
                            directive.atsign)
        interp.write((_check_char(ovf) if overflowed else " ") * exponent_width)
    else:
        _exponential(interp, value, w, d, e, 1 if k is None else k, ovf, pad, mark,
                     directive.atsign)


def _format_dollars(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~d,n,w,padchar$: d fraction digits, at least n integer digits, width w
    d, n, w, pad = interp.params(directive, args, 2, 1, 0, " ")
    number = interp.next_arg(directive, args)
    value = _float_of(number)
    if value is None:
        _write_field(interp, interp.object_text(number, False), w, 1, 0, " ", True)
        return
    x, single = value
    sign = "-" if _sign_bit(x) else "+" if directive.atsign else ""
    text, _, _ = _flonum_to_string(abs(x), single, None, d)
    point = text.index(".")
    padding = _check_char(pad) * (w - len(sign) - max(n, point) - 1 - d)
    zeros = "0" * (n - point)
    interp.write(sign + padding + zeros + text if directive.colon
                 else padding + sign + zeros + text)


# --- layout: ~% ~& ~| ~~ ~T ~* ~? ----------------------------------------------------------------


def _repeat(text: str) -> Callable[[_Interpreter, _Directive, _Args], None]:
    def interpret(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
        interp.check_modifier(directive, colon=directive.colon, atsign=directive.atsign)
        (count,) = interp.params(directive, args, 1)
        interp.write(text * _check_integer(count))

    return interpret


def _format_fresh_line(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~n&: a newline unless at the start of a line, then n-1 more
    interp.check_modifier(directive, colon=directive.colon, atsign=directive.atsign)
    (count,) = interp.params(directive, args, 1)
    if _check_integer(count) > 0:
        interp.write(("\n" if interp.output.column else "") + "\n" * (count - 1))


def _format_tabulate(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~colnum,colincT to a column, ~colrel,colinc@T relative; ~:T only in logical blocks
    if directive.colon:
        interp.params(directive, args, 1, 1)
        return
    first, colinc = (_check_integer(value) for value in interp.params(directive, args, 1, 1))
    column = interp.output.column
    if directive.atsign:
        if colinc > 0:
            spaces = -(-(column + first) // colinc) * colinc - column
        else:
            spaces = first
    elif column < first:
        spaces = first - column
    else:
        spaces = colinc - (column - first) % colinc if colinc else 0
    interp.write(" " * spaces)


def _format_goto(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~n* skip n arguments, ~n:* back up n, ~n@* go to argument n
    interp.check_modifier(directive, atsign=directive.colon and directive.atsign)
    if directive.atsign:
        (target,) = interp.params(directive, args, 0)
    else:
        (count,) = interp.params(directive, args, 1)
        if not directive.colon:
            for _ in range(_check_integer(count)):
                interp.next_arg(directive, args)
            return
        target = args.position - _check_integer(count)
    if not 0 <= _check_integer(target) <= len(args.items):
        raise interp.error(f"Index {target} is out of bounds. It should have been between 0 "
                           f"and {len(args.items)}.", directive.end - 1)
    args.position = target


def _format_recursive(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~? a control string and a list of arguments, ~@? a control string using ours
    interp.check_modifier(directive, colon=directive.colon)
    interp.params(directive, args)
    control = interp.next_arg(directive, args)
    if not isinstance(control, str):
        raise type_error(control, "STRING")
    if directive.atsign:
        interp.run_control(control, args)
    else:
        interp.run_control(control, _Args(_proper_list(interp.next_arg(directive, args))))


def _proper_list(value: object) -> list[object]:
    if value is not NIL and not isinstance(value, Cons):
        raise type_error(value, "LIST")
    items = list_items(value)
    tail = value
    for _ in items:
        tail = tail.cdr
    if tail is not NIL:
        raise type_error(value, "LIST")
    return items


def _format_up_and_out(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~^ exits when no arguments remain (~:^ when no sublists remain); with parameters,
    # when one is 0, two are equal, or three are in order
    interp.check_modifier(directive, atsign=directive.atsign)
    if directive.colon and not (interp.outside_args and interp.outside_args[-1]):
        raise interp.error("Attempt to use ~:^ outside a ~:{...~} construct",
                           directive.end - 1)
    first, second, third = interp.params(directive, args, None, None, None)
    if third is not None:
        leave = first <= second <= third
    elif second is not None:
        leave = first == second
    elif first is not None:
        leave = first == 0
    elif directive.colon:
        leave = not interp.outside_args[-1].remaining()
    else:
        leave = not args.remaining()
    if leave:
        raise _UpUpAndOut() if directive.colon else _UpAndOut()


def _format_ignored(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    # ~_ and ~I only act on pretty-printing streams, which FORMAT's string output is not
    if directive.char == "I":
        interp.check_modifier(directive, atsign=directive.atsign)
        interp.params(directive, args, 0)
    else:
        interp.params(directive, args)


def _format_unsupported(interp: _Interpreter, directive: _Directive, args: _Args) -> None:
    raise interp.error(f"~{directive.char} is not supported by cram-sfi", directive.end - 1)


# --- groups: ~[ ~{ ~( ~< --------------------------------------------------------------------------


def _format_conditional(interp: _Interpreter, group: _Group, args: _Args) -> None:
    # ~[clause0~;clause1~:;default~]  ~:[false~;true~]  ~@[when-true~]
    directive = group.directive
    interp.check_modifier(directive, atsign=directive.colon and directive.atsign)
    clauses = group.clauses
    if directive.atsign:
        if len(clauses) > 1:
            raise interp.error("Can only specify one section", directive.end - 1)
        interp.params(directive, args)
        if interp.next_arg(directive, args) is not NIL:
            args.position -= 1
            interp.run(clauses[0], args)
        return
    if directive.colon:
        if len(clauses) != 2:
            raise interp.error("Must specify exactly two sections", directive.end - 1)
        interp.params(directive, args)
        interp.run(clauses[1] if interp.next_arg(directive, args) is not NIL else clauses[0],
                   args)
        return
    (index,) = interp.params(directive, args, _NEXT_ARG)
    if index is _NEXT_ARG:
        index = interp.next_arg(directive, args)
    has_default = bool(group.separators) and group.separators[-1].colon
    choices = clauses[:-1] if has_default else clauses
    if isinstance(index, bool) or not isinstance(index, int):
        raise interp.error(
            f"The argument to ~[ is not an integer: {interp.object_text(index, False)}",
            directive.end - 1)
    if 0 <= index < len(choices):
        interp.run(choices[index], args)
    elif has_default:
        interp.run(clauses[-1], args)


_NEXT_ARG = object()  # ~[ without a parameter selects by the next argument


def _format_iteration(interp: _Interpreter, group: _Group, args: _Args) -> None:
    # ~{body~} over a list, ~:{ over sublists, ~@{ over the remaining arguments, ~:@{ over
    # the remaining arguments as sublists; ~:} runs the body at least once; an empty body
    # takes the control string from the arguments
    directive = group.directive
    (max_count,) = interp.params(directive, args, None)
    body: list[object] | str = group.clauses[0]
    if not body:
        body = interp.next_arg(directive, args)
        if not isinstance(body, str):
            raise type_error(body, "STRING")
    source = args if directive.atsign else _Args(_proper_list(interp.next_arg(directive,
                                                                              args)))
    ends_iteration = _UpUpAndOut if directive.colon else _UpAndOut
    interp.outside_args.append(source if directive.colon else None)
    try:
        _iterate(interp, body, source, directive, max_count, group.close.colon)
    except ends_iteration:
        pass
    finally:
        interp.outside_args.pop()


def _iterate(interp: _Interpreter, body: list[object] | str, source: _Args,
             directive: _Directive, max_count: int | None, at_least_once: bool) -> None:
    """The loop of ~{: `body` is directives, or a control string (run as by ~?)."""
    while True:
        if not at_least_once and not source.remaining():
            return
        if max_count is not None:
            max_count -= 1
            if max_count < 0:
                return
        if directive.colon:
            sublist = _Args(_proper_list(interp.next_arg(directive, source)))
            try:
                _run_body(interp, body, sublist)
            except _UpAndOut:
                pass
        else:
            _run_body(interp, body, source)
        if at_least_once and not source.remaining():
            return


def _run_body(interp: _Interpreter, body: list[object] | str, args: _Args) -> None:
    if isinstance(body, str):
        interp.run_control(body, args)
    else:
        interp.run(body, args)


def _format_case(interp: _Interpreter, group: _Group, args: _Args) -> None:
    directive = group.directive
    interp.params(directive, args)
    if directive.colon:
        kind = "upcase" if directive.atsign else "capitalize"
    else:
        kind = "capitalize-first" if directive.atsign else "downcase"
    converters = interp.output.converters
    converters.append(_CaseConverter(kind))
    try:
        interp.run(group.clauses[0], args)
    finally:
        converters.pop()


def _format_justification(interp: _Interpreter, group: _Group, args: _Args) -> None:
    # ~mincol,colinc,minpad,padchar<segment~;segment~> (~:< pads before, ~@< after);
    # a first segment ended by ~:; is written before, on a new line, if the text overflows
    directive = group.directive
    if group.close.colon:
        _format_logical_block(interp, group, args)
        return
    mincol, colinc, minpad, padchar = interp.params(directive, args, 0, 1, 0, " ")
    segments = list(group.clauses)
    prefix = None
    extra_space, line_length = 0, 72
    strings: list[str] = []
    try:
        if group.separators and group.separators[0].colon:
            extra_space, line_length = interp.params(group.separators[0], args, 0, 72)
            prefix = _segment_text(interp, segments.pop(0), args)
        for segment in segments:
            strings.append(_segment_text(interp, segment, args))
    except _UpAndOut:
        pass
    _justify(interp, strings, prefix, extra_space, line_length, directive, mincol, colinc,
             minpad, padchar)


def _format_logical_block(interp: _Interpreter, group: _Group, args: _Args) -> None:
    # ~<prefix~;body~;suffix~:>: the pretty printer's logical block, written on one line (no
    # stream is a pretty-printing stream, so its ~_ and ~I do nothing); ~:< has the prefix
    # "(" and the suffix ")"; ~@< takes all the remaining arguments, else one list argument
    directive, clauses = group.directive, group.clauses
    if len(clauses) > 3:
        raise interp.error("No more than three segments in a logical block",
                           group.separators[2].start)
    prefix, suffix = ("(", ")") if directive.colon else ("", "")
    if len(clauses) > 1:
        prefix = _literal_text(interp, clauses[0], group.separators[0])
    if len(clauses) > 2:
        suffix = _literal_text(interp, clauses[2], group.separators[1])
    body = clauses[1] if len(clauses) > 1 else clauses[0]
    if directive.atsign:
        _logical_block_body(interp, prefix, body, suffix, args)
        args.position = len(args.items)
        return
    argument = interp.next_arg(directive, args)
    if argument is not NIL and not isinstance(argument, Cons):
        interp.print_object(argument, True)
        return
    _logical_block_body(interp, prefix, body, suffix, _Args(list_items(argument)))


def _logical_block_body(interp: _Interpreter, prefix: str, body: list[object], suffix: str,
                        args: _Args) -> None:
    interp.write(prefix)
    try:
        interp.run(body, args)
    except _UpAndOut:
        pass
    interp.write(suffix)


def _literal_text(interp: _Interpreter, clause: list[object], separator: _Directive) -> str:
    """A logical block's prefix or suffix: text, without directives."""
    if not all(isinstance(node, str) for node in clause):
        raise interp.error("A logical block's prefix and suffix must be text",
                           separator.start)
    return "".join(clause)


def _segment_text(interp: _Interpreter, segment: list[object], args: _Args) -> str:
    saved, interp.output = interp.output, _Output(0)
    try:
        interp.run(segment, args)
        return interp.output.text()
    finally:
        interp.output = saved


def _justify(interp: _Interpreter, strings: list[str], prefix: str | None, extra_space: int,
             line_length: int, directive: _Directive, mincol, colinc, minpad,
             padchar) -> None:
    """SBCL's FORMAT-JUSTIFICATION."""
    pad_left, pad_right = directive.colon, directive.atsign
    gaps = len(strings) - 1 + pad_left + pad_right
    chars = gaps * minpad + sum(len(text) for text in strings)
    length = (mincol + -(-(chars - mincol) // colinc) * colinc) if chars > mincol else mincol
    padding = length - chars + gaps * minpad
    padchar = _check_char(padchar)
    if prefix is not None and interp.output.column + length + extra_space > line_length:
        interp.write(prefix)
    pieces = []

    def pad() -> None:
        nonlocal padding, gaps
        width = padding if gaps == 0 else padding // gaps
        padding -= width
        gaps -= 1
        pieces.append(padchar * width)

    if pad_left or (not pad_right and len(strings) == 1):
        pad()
    for index, text in enumerate(strings):
        if index:
            pad()
        pieces.append(text)
    if pad_right:
        pad()
    interp.write("".join(pieces))


_DIRECTIVES = {
    "A": _format_aesthetic, "S": _format_aesthetic, "W": _format_write,
    "C": _format_character, "D": _format_integer, "B": _format_integer, "O": _format_integer,
    "X": _format_integer, "R": _format_radix, "P": _format_plural, "F": _format_fixed,
    "E": _format_exponential, "G": _format_general, "$": _format_dollars,
    "%": _repeat("\n"), "&": _format_fresh_line, "|": _repeat("\f"), "~": _repeat("~"),
    "T": _format_tabulate, "*": _format_goto, "?": _format_recursive,
    "^": _format_up_and_out, "_": _format_ignored, "I": _format_ignored,
    "/": _format_unsupported,
}
_GROUPS = {"[": _format_conditional, "{": _format_iteration, "(": _format_case,
           "<": _format_justification}
