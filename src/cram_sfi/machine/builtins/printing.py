"""The printing builtins: PRIN1, PRINC, PRINT, PPRINT, WRITE, TERPRI, FRESH-LINE,
WRITE-STRING, WRITE-LINE and the -TO-STRING functions.

They write to an output stream designator (see output_streams.py), with the printer variables
as the machine has them (`print_variables`); WRITE and WRITE-TO-STRING take them as keywords
too. Where a line starts matters to FRESH-LINE and to the pretty printer: it is asked of the
stream, only when the pretty printer is on.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, T, cl_symbol
from cram_sfi.lisp.printer import NotReadable, PrintVariables, write_to_string
from cram_sfi.machine.builtins.format import (
    print_not_readable,
    print_pretty,
    print_variables,
)
from cram_sfi.machine.builtins.output_streams import output_stream
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    Values,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.streams import LispStream

# WRITE's keywords: those that change what cram-sfi prints, and the rest (accepted, ignored:
# *print-circle*, *print-lines*, the miser width and the dispatch table shape only the layout
# of what SBCL's pretty printer prints, or circular structure that the machine cannot build)
_PRINT_ESCAPE = cl_symbol("*PRINT-ESCAPE*")
_VARIABLE_KEYWORDS = ("BASE", "RADIX", "CASE", "GENSYM", "LENGTH", "LEVEL", "READABLY",
                      "RIGHT-MARGIN")
_WRITE_KEYWORDS = (*_VARIABLE_KEYWORDS, "ESCAPE", "PRETTY", "ARRAY", "CIRCLE", "LINES",
                   "MISER-WIDTH", "PPRINT-DISPATCH")


def object_text(ctx: BuiltinContext, obj: object, escape: bool, *, pretty: bool,
                variables: PrintVariables, column: int = 0) -> str:
    """`obj` printed; *print-readably* makes an unreadable object a PRINT-NOT-READABLE.
    Structures and arrays that live in the heap print what the heap holds of them."""
    from cram_sfi.machine.structures import printable

    obj = printable(ctx.heap_get, obj, ctx.current_package())
    try:
        return write_to_string(obj, escape=escape, package=ctx.current_package(),
                               column=column, pretty=pretty, variables=variables)
    except NotReadable as error:
        raise print_not_readable(error.obj) from None


def _print(ctx: BuiltinContext, obj: object, stream: LispStream, escape: bool,
           pretty: bool | None = None) -> None:
    pretty = print_pretty(ctx) if pretty is None else pretty
    variables = print_variables(ctx)
    if not escape and variables.readably:  # PRINC binds *print-readably* to NIL
        variables = _not_readably(variables)
    column = stream.column(ctx) if pretty else 0
    stream.write(ctx, object_text(ctx, obj, escape or variables.readably, pretty=pretty,
                                  variables=variables, column=column))


def _not_readably(variables: PrintVariables) -> PrintVariables:
    return PrintVariables(variables.base, variables.radix, variables.case, variables.gensym,
                          variables.length, variables.level, readably=False,
                          right_margin=variables.right_margin)


@builtin("PRIN1-TO-STRING", context=True)
def prin1_to_string(ctx: BuiltinContext, obj: object) -> str:
    return object_text(ctx, obj, True, pretty=print_pretty(ctx),
                       variables=print_variables(ctx))


@builtin("PRINC-TO-STRING", context=True)
def princ_to_string(ctx: BuiltinContext, obj: object) -> str:
    return object_text(ctx, obj, False, pretty=print_pretty(ctx),
                       variables=_not_readably(print_variables(ctx)))


@builtin("WRITE-TO-STRING", context=True)
def write_to_string_builtin(ctx: BuiltinContext, obj: object, *keywords: object) -> str:
    """(write-to-string object &key escape base radix case ...): as WRITE to a string."""
    given = parse_keywords(keywords, _WRITE_KEYWORDS, "WRITE-TO-STRING")
    return _write_text(ctx, obj, given, 0)


@builtin("WRITE", context=True)
def write(ctx: BuiltinContext, obj: object, *keywords: object) -> object:
    """(write object &key stream escape base radix case ...): printed with the printer
    variables the keywords give, the others as they are."""
    given = parse_keywords(keywords, ("STREAM", *_WRITE_KEYWORDS), "WRITE")
    stream = output_stream(ctx, given.pop("STREAM", NIL))
    pretty = _given_pretty(ctx, given)
    stream.write(ctx, _write_text(ctx, obj, given, stream.column(ctx) if pretty else 0))
    return obj


def write_object(ctx: BuiltinContext, obj: object, stream: LispStream) -> None:
    """`obj` written to `stream` as by WRITE, with the printer variables as they are."""
    pretty = print_pretty(ctx)
    stream.write(ctx, _write_text(ctx, obj, {}, stream.column(ctx) if pretty else 0))


def _given_pretty(ctx: BuiltinContext, given: dict[str, object]) -> bool:
    return given["PRETTY"] is not NIL if "PRETTY" in given else print_pretty(ctx)


def _write_text(ctx: BuiltinContext, obj: object, given: dict[str, object],
                column: int) -> str:
    variables = print_variables(ctx, given)
    if "ESCAPE" in given:
        escape = given["ESCAPE"] is not NIL
    else:
        read = getattr(ctx, "special_value", None)
        escape = read is None or read(_PRINT_ESCAPE) is not NIL
    return object_text(ctx, obj, escape or variables.readably,
                       pretty=_given_pretty(ctx, given), variables=variables, column=column)


@builtin("PRIN1", context=True)
def prin1(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    _print(ctx, obj, output_stream(ctx, stream), escape=True)
    return obj


@builtin("PRINC", context=True)
def princ(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    _print(ctx, obj, output_stream(ctx, stream), escape=False)
    return obj


@builtin("PRINT", context=True)
def lisp_print(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    """(print object &optional stream): a newline, the object as by PRIN1, then a space."""
    target = output_stream(ctx, stream)
    target.write(ctx, "\n")
    _print(ctx, obj, target, escape=True)
    target.write(ctx, " ")
    return obj


@builtin("PPRINT", context=True)
def pprint(ctx: BuiltinContext, obj: object, stream: object = NIL) -> Values:
    """(pprint object &optional stream): a newline, then the object as by PRIN1 with
    *print-pretty* T; no values."""
    target = output_stream(ctx, stream)
    target.write(ctx, "\n")
    _print(ctx, obj, target, escape=True, pretty=True)
    return Values(())


@builtin("TERPRI", context=True)
def terpri(ctx: BuiltinContext, stream: object = NIL) -> object:
    output_stream(ctx, stream).write(ctx, "\n")
    return NIL


@builtin("FRESH-LINE", context=True)
def fresh_line(ctx: BuiltinContext, stream: object = NIL) -> object:
    """A newline unless the output is at the start of a line; T if it wrote one."""
    target = output_stream(ctx, stream)
    if target.column(ctx) == 0:
        return NIL
    target.write(ctx, "\n")
    return T


@builtin("WRITE-STRING", context=True)
def write_string(ctx: BuiltinContext, string: object, stream: object = NIL,
                 *keywords: object) -> object:
    """(write-string string &optional stream &key start end)"""
    text = _string_part(string, keywords, "WRITE-STRING")
    output_stream(ctx, stream).write(ctx, text)
    return string


@builtin("WRITE-LINE", context=True)
def write_line(ctx: BuiltinContext, string: object, stream: object = NIL,
               *keywords: object) -> object:
    """(write-line string &optional stream &key start end): the string, then a newline."""
    text = _string_part(string, keywords, "WRITE-LINE")
    output_stream(ctx, stream).write(ctx, text + "\n")
    return string


def _string_part(string: object, keywords: tuple[object, ...], function_name: str) -> str:
    if not isinstance(string, str):
        raise type_error(string, "STRING")
    bounds = parse_keywords(keywords, ("START", "END"), function_name)
    start = bounds.get("START", 0)
    end = bounds.get("END", NIL)
    end = len(string) if end is NIL else end
    for index in (start, end):
        if isinstance(index, bool) or not isinstance(index, int):
            raise type_error(index, "INTEGER")
    if not 0 <= start <= end <= len(string):
        raise LispError("TYPE-ERROR", f"The bounding indices {start} and {end} are bad for a "
                                      f"sequence of length {len(string)}")
    return string[start:end]
