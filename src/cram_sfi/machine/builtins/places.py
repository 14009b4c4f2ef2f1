"""Functional updates for the places SETF writes to (conses and vectors are immutable here).

`(setf (car x) v)` is expanded into `(setq x (sfi-impl::with-car x v))`: each function returns a
fresh structure equal to the old one except at the place (see cram_sfi.expander.places). Arrays
that are not simple are changed in place and returned (arrays.py: WITH-AREF). While the sources
load, the list functions change the list in place and return it (`BuiltinContext.change_cons`).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, T, iter_list, lisp_list
from cram_sfi.machine.builtins.arrays import is_vector, vector_element, with_aref
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.registry import BuiltinContext, Values, builtin, type_error


@builtin("SFI-IMPL:WITH-CAR", context=True)
def with_car(ctx: BuiltinContext, cons: object, new: object) -> Cons:
    if not isinstance(cons, Cons):
        raise type_error(cons, "CONS")
    if ctx.change_cons(cons, new, cons.cdr):
        return cons
    return Cons(new, cons.cdr)


@builtin("SFI-IMPL:WITH-CDR", context=True)
def with_cdr(ctx: BuiltinContext, cons: object, new: object) -> Cons:
    if not isinstance(cons, Cons):
        raise type_error(cons, "CONS")
    if ctx.change_cons(cons, cons.car, new):
        return cons
    return Cons(cons.car, new)


@builtin("SFI-IMPL:WITH-NTHCDR", context=True)
def with_nthcdr(ctx: BuiltinContext, items: object, new: object, n: int) -> object:
    if n == 0:
        return new
    before = _nthcdr_cons(items, n - 1)
    if ctx.change_cons(before, before.car, new):
        return items
    return _rebuilt(items, n - 1, Cons(before.car, new))


@builtin("SFI-IMPL:WITH-NTH", context=True)
def with_nth(ctx: BuiltinContext, items: object, new: object, n: int) -> object:
    cell = _nthcdr_cons(items, n, whole=True)
    if ctx.change_cons(cell, new, cell.cdr):
        return items
    return _rebuilt(items, n, Cons(new, cell.cdr))


def _nthcdr_cons(items: object, n: int, whole: bool = False) -> Cons:
    """The cons (nthcdr n items); a TYPE-ERROR if the list is shorter, of the tail that is no
    cons (of the list itself, `whole`, before the nth)."""
    tail = items
    for _ in range(n):
        if not isinstance(tail, Cons):
            raise type_error(items if whole else tail, "CONS")
        tail = tail.cdr
    if not isinstance(tail, Cons):
        raise type_error(tail, "CONS")
    return tail


def _rebuilt(items: object, n: int, rest: Cons) -> object:
    """The first `n` elements of `items`, fresh, before `rest`."""
    head: list[object] = []
    for item in iter_list(items):
        if len(head) == n:
            break
        head.append(item)
    return lisp_list(head, rest)


@builtin("SFI-IMPL:WITH-GETF", context=True)
def with_getf(ctx: BuiltinContext, plist: object, new: object, indicator: object) -> object:
    cell = plist
    index = 0
    while isinstance(cell, Cons) and isinstance(cell.cdr, Cons):
        if cell.car is indicator:
            value = cell.cdr
            if ctx.change_cons(value, new, value.cdr):
                return plist
            return _rebuilt(plist, index + 1, Cons(new, value.cdr))
        cell = cell.cdr.cdr
        index += 2
    return Cons(indicator, Cons(new, plist))


@builtin("SFI-IMPL:WITHOUT-PROPERTY")
def without_property(plist: object, indicator: object) -> Values:
    """(remf place indicator): the plist without the first `indicator` and its value, and T if
    there was one (else the plist itself and NIL)."""
    items = list(iter_list(plist))
    for index in range(0, len(items) - 1, 2):
        if items[index] is indicator:
            return Values((lisp_list(items[:index] + items[index + 2:]), T))
    return Values((plist, NIL))


@builtin("SFI-IMPL:WITH-ELT", context=True)
def with_elt(ctx: BuiltinContext, sequence: object, new: object, index: object) -> object:
    """The sequence with element `index` set to `new`: a list is rebuilt, a vector as by
    WITH-AREF (an index at or beyond a fill pointer is out of bounds)."""
    if sequence is NIL or isinstance(sequence, Cons):
        return with_nth(ctx, sequence, new, index)
    if type(sequence) is HeapArray and sequence.rank == 1:
        vector_element(ctx, sequence, index)  # an index beyond the fill pointer is an error
    elif not is_vector(sequence):
        raise type_error(sequence, "SEQUENCE")
    return with_aref(ctx, sequence, new, index)
