"""The pretty printer's interface: pprint dispatch tables and the PPRINT- functions.

cram-sfi's printer lays out lists as SBCL's initial dispatch table does (lisp/printer.py). A
table made by COPY-PPRINT-DISPATCH keeps the entries SET-PPRINT-DISPATCH gives it (in the
heap: each path its own), and PPRINT-DISPATCH answers from them; the printer itself does not
call them.
"""

from __future__ import annotations

from dataclasses import dataclass

import immutables

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, lisp_list
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.builtins.format import print_pretty
from cram_sfi.machine.builtins.output_streams import output_stream
from cram_sfi.machine.builtins.printing import write_object
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    type_error,
)

PRINT_PPRINT_DISPATCH = cl_symbol("*PRINT-PPRINT-DISPATCH*")


@dataclass(frozen=True, slots=True)
class PprintDispatchTable:
    """A pprint dispatch table; its entries, type specifier -> (function, priority), are the
    heap value at `location`."""

    location: object

    def lisp_print(self, escape: bool) -> str:
        return "#<PPRINT-DISPATCH-TABLE>"


def _table(ctx: BuiltinContext, table: object) -> PprintDispatchTable:
    if table is None:
        table = ctx.special_value(PRINT_PPRINT_DISPATCH)
    if type(table) is not PprintDispatchTable:
        raise type_error(table, "SB-PRETTY::PPRINT-DISPATCH-TABLE")
    return table


@builtin("COPY-PPRINT-DISPATCH", context=True)
def copy_pprint_dispatch(ctx: BuiltinContext, table: object = None) -> PprintDispatchTable:
    """(copy-pprint-dispatch &optional table): a copy of `table` (the current table when not
    given, the initial one when NIL)."""
    if table is NIL:
        return PprintDispatchTable(ctx.allocate(immutables.Map()))
    return PprintDispatchTable(ctx.allocate(ctx.heap_get(_table(ctx, table).location)))


@builtin("SET-PPRINT-DISPATCH", context=True)
def set_pprint_dispatch(ctx: BuiltinContext, type_spec: object, function: object,
                        priority: object = 0, table: object = None) -> object:
    """(set-pprint-dispatch type-specifier function &optional priority table): NIL as the
    function removes the entry."""
    if isinstance(priority, bool) or not isinstance(priority, int | float):
        raise type_error(priority, "REAL")
    target = _table(ctx, table)
    entries = ctx.heap_get(target.location)
    key = _spec_key(type_spec)
    if function is NIL:
        entries = entries.delete(key) if key in entries else entries
    else:
        entries = entries.set(key, (type_spec, function, priority))
    ctx.heap_set(target.location, entries)
    return NIL


def _spec_key(type_spec: object) -> object:
    """Type specifiers as dictionary keys: lists by their elements."""
    if isinstance(type_spec, Cons):
        return tuple(_spec_key(part) for part in type_spec)
    return type_spec


@builtin("SFI-IMPL:%PPRINT-ENTRIES", context=True)
def pprint_entries(ctx: BuiltinContext, table: object = None) -> object:
    """The entries of a table as a list of (type-specifier function priority), highest
    priority first (PPRINT-DISPATCH, in the prelude, tests the types)."""
    entries = sorted(ctx.heap_get(_table(ctx, table).location).values(),
                     key=lambda entry: -entry[2])
    return lisp_list(lisp_list(entry) for entry in entries)


# --- printing lists -----------------------------------------------------------------------------
# Outside a logical block that must break lines, a list prints on one line: the elements as
# by WRITE, separated by spaces, in parentheses when colon-p is true.

def _print_list(ctx: BuiltinContext, stream: object, obj: object, colon: object,
                separate) -> object:
    target = output_stream(ctx, stream)
    if obj is not NIL and not isinstance(obj, Cons):
        write_object(ctx, obj, target)
        return NIL
    start = target.column(ctx)
    if colon is not NIL:
        target.write(ctx, "(")
        start += 1
    cell = obj
    while isinstance(cell, Cons):
        write_object(ctx, cell.car, target)
        cell = cell.cdr
        if isinstance(cell, Cons):
            separate(target, start)
    if cell is not NIL:
        target.write(ctx, " . ")
        write_object(ctx, cell, target)
    if colon is not NIL:
        target.write(ctx, ")")
    return NIL


@builtin("PPRINT-FILL", context=True)
def pprint_fill(ctx: BuiltinContext, stream: object, obj: object, colon: object = T,
                atsign: object = NIL) -> object:
    """(pprint-fill stream object &optional colon-p at-sign-p)"""
    return _print_list(ctx, stream, obj, colon, lambda target, start: target.write(ctx, " "))


@builtin("PPRINT-LINEAR", context=True)
def pprint_linear(ctx: BuiltinContext, stream: object, obj: object, colon: object = T,
                  atsign: object = NIL) -> object:
    """(pprint-linear stream object &optional colon-p at-sign-p)"""
    return _print_list(ctx, stream, obj, colon, lambda target, start: target.write(ctx, " "))


@builtin("PPRINT-TABULAR", context=True)
def pprint_tabular(ctx: BuiltinContext, stream: object, obj: object, colon: object = T,
                   atsign: object = NIL, tabsize: object = 16) -> object:
    """(pprint-tabular stream object &optional colon-p at-sign-p tabsize): with
    *print-pretty*, each element after the first starts at a multiple of `tabsize` columns
    from the first."""
    if isinstance(tabsize, bool) or not isinstance(tabsize, int) or tabsize < 0:
        raise type_error(tabsize, "UNSIGNED-BYTE")
    pretty = print_pretty(ctx)

    def separate(target, start: int) -> None:
        target.write(ctx, " ")
        if tabsize and pretty:
            target.write(ctx, " " * (-(target.column(ctx) - start) % tabsize))

    return _print_list(ctx, stream, obj, colon, separate)


# --- the directives of logical blocks: they act only on pretty-printing streams, and no
# stream of the machine is one (PPRINT-LOGICAL-BLOCK, in the prelude, writes directly)

def _check_kind(kind: object, kinds: tuple[str, ...], type_name: str) -> None:
    if not (isinstance(kind, Symbol) and kind.is_keyword and kind.name in kinds):
        shown = prin1_to_string(kind, pretty=False)
        raise LispError("SIMPLE-TYPE-ERROR", f"{shown} is not of type {type_name}",
                        DATUM=kind, EXPECTED_TYPE=NIL)


@builtin("PPRINT-NEWLINE", context=True)
def pprint_newline(ctx: BuiltinContext, kind: object, stream: object = NIL) -> object:
    """(pprint-newline kind &optional stream)"""
    _check_kind(kind, ("LINEAR", "FILL", "MISER", "MANDATORY"),
                "(MEMBER :LINEAR :FILL :MISER :MANDATORY)")
    output_stream(ctx, stream)
    return NIL


@builtin("PPRINT-INDENT", context=True)
def pprint_indent(ctx: BuiltinContext, relative_to: object, n: object,
                  stream: object = NIL) -> object:
    """(pprint-indent relative-to n &optional stream)"""
    _check_kind(relative_to, ("BLOCK", "CURRENT"), "(MEMBER :BLOCK :CURRENT)")
    output_stream(ctx, stream)
    return NIL


@builtin("PPRINT-TAB", context=True)
def pprint_tab(ctx: BuiltinContext, kind: object, colnum: object, colinc: object,
               stream: object = NIL) -> object:
    """(pprint-tab kind colnum colinc &optional stream)"""
    _check_kind(kind, ("LINE", "SECTION", "LINE-RELATIVE", "SECTION-RELATIVE"),
                "(MEMBER :LINE :SECTION :LINE-RELATIVE :SECTION-RELATIVE)")
    output_stream(ctx, stream)
    return NIL
