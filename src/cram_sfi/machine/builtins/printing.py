"""The printing builtins: PRIN1, PRINC, PRINT, TERPRI, FRESH-LINE, WRITE-STRING, WRITE-LINE and
the -TO-STRING functions.

Output goes to the machine (`ctx.write_output`); the only streams are T and NIL (both the
standard output). Where a line starts matters to FRESH-LINE and to the pretty printer: it is
asked of the machine through `output_column` (column 0 if the machine cannot tell).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, T
from cram_sfi.lisp.printer import write_to_string
from cram_sfi.machine.builtins.arrays import resolved
from cram_sfi.machine.builtins.format import output_column, print_pretty
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    parse_keywords,
    type_error,
)


def _check_stream(stream: object) -> None:
    if stream is not NIL and stream is not T:
        raise type_error(stream, "STREAM")


def _print(ctx: BuiltinContext, obj: object, escape: bool) -> None:
    ctx.write_output(write_to_string(resolved(ctx.heap_get, obj), escape=escape,
                                     package=ctx.current_package(), column=output_column(ctx),
                                     pretty=print_pretty(ctx)))


@builtin("PRIN1-TO-STRING", context=True)
def prin1_to_string(ctx: BuiltinContext, obj: object) -> str:
    return write_to_string(resolved(ctx.heap_get, obj), escape=True, package=ctx.current_package(),
                           pretty=print_pretty(ctx))


@builtin("PRINC-TO-STRING", context=True)
def princ_to_string(ctx: BuiltinContext, obj: object) -> str:
    return write_to_string(resolved(ctx.heap_get, obj), escape=False, package=ctx.current_package(),
                           pretty=print_pretty(ctx))


@builtin("WRITE-TO-STRING", context=True)
def write_to_string_builtin(ctx: BuiltinContext, obj: object, *keywords: object) -> str:
    """(write-to-string object &key ...): printed as by PRIN1; the keywords are ignored."""
    return write_to_string(resolved(ctx.heap_get, obj), escape=True, package=ctx.current_package(),
                           pretty=print_pretty(ctx))


@builtin("PRIN1", context=True)
def prin1(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    _check_stream(stream)
    _print(ctx, obj, escape=True)
    return obj


@builtin("PRINC", context=True)
def princ(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    _check_stream(stream)
    _print(ctx, obj, escape=False)
    return obj


@builtin("PRINT", context=True)
def lisp_print(ctx: BuiltinContext, obj: object, stream: object = NIL) -> object:
    """(print object): a newline, the object as by PRIN1, then a space."""
    _check_stream(stream)
    ctx.write_output("\n")
    ctx.write_output(write_to_string(resolved(ctx.heap_get, obj), escape=True,
                                     package=ctx.current_package(), pretty=print_pretty(ctx)))
    ctx.write_output(" ")
    return obj


@builtin("TERPRI", context=True)
def terpri(ctx: BuiltinContext, stream: object = NIL) -> object:
    _check_stream(stream)
    ctx.write_output("\n")
    return NIL


@builtin("FRESH-LINE", context=True)
def fresh_line(ctx: BuiltinContext, stream: object = NIL) -> object:
    """A newline unless the output is at the start of a line; T if it wrote one."""
    _check_stream(stream)
    if output_column(ctx) == 0:
        return NIL
    ctx.write_output("\n")
    return T


@builtin("WRITE-STRING", context=True)
def write_string(ctx: BuiltinContext, string: object, stream: object = NIL,
                 *keywords: object) -> object:
    """(write-string string &optional stream &key start end)"""
    ctx.write_output(_string_part(string, stream, keywords, "WRITE-STRING"))
    return string


@builtin("WRITE-LINE", context=True)
def write_line(ctx: BuiltinContext, string: object, stream: object = NIL,
               *keywords: object) -> object:
    """(write-line string &optional stream &key start end): the string, then a newline."""
    ctx.write_output(_string_part(string, stream, keywords, "WRITE-LINE") + "\n")
    return string


def _string_part(string: object, stream: object, keywords: tuple[object, ...],
                 function_name: str) -> str:
    if not isinstance(string, str):
        raise type_error(string, "STRING")
    _check_stream(stream)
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
