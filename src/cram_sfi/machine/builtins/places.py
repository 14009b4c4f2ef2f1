"""Functional updates for the places SETF writes to (conses and vectors are immutable here).

`(setf (car x) v)` is expanded into `(setq x (sfi-impl::with-car x v))`: each function returns a
fresh structure equal to the old one except at the place (see cram_sfi.expander.places). Arrays
that are not simple are changed in place and returned (arrays.py: WITH-AREF).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, T, iter_list, lisp_list
from cram_sfi.machine.builtins.arrays import is_vector, sequence_elements, with_aref
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.registry import BuiltinContext, Values, builtin, type_error
from cram_sfi.machine.builtins.strings import index_error


@builtin("SFI-IMPL:WITH-CAR")
def with_car(cons: object, new: object) -> Cons:
    if not isinstance(cons, Cons):
        raise type_error(cons, "CONS")
    return Cons(new, cons.cdr)


@builtin("SFI-IMPL:WITH-CDR")
def with_cdr(cons: object, new: object) -> Cons:
    if not isinstance(cons, Cons):
        raise type_error(cons, "CONS")
    return Cons(cons.car, new)


@builtin("SFI-IMPL:WITH-NTHCDR")
def with_nthcdr(items: object, new: object, n: int) -> object:
    if n == 0:
        return new
    if not isinstance(items, Cons):
        raise type_error(items, "CONS")
    return Cons(items.car, with_nthcdr(items.cdr, new, n - 1))


@builtin("SFI-IMPL:WITH-NTH")
def with_nth(items: object, new: object, n: int) -> object:
    head: list[object] = []
    tail = items
    for _ in range(n):
        if not isinstance(tail, Cons):
            raise type_error(items, "CONS")
        head.append(tail.car)
        tail = tail.cdr
    if not isinstance(tail, Cons):
        raise type_error(tail, "CONS")
    return lisp_list(head, Cons(new, tail.cdr))


@builtin("SFI-IMPL:WITH-GETF")
def with_getf(plist: object, new: object, indicator: object) -> object:
    items = list(iter_list(plist))
    for index in range(0, len(items) - 1, 2):
        if items[index] is indicator:
            items[index + 1] = new
            return lisp_list(items)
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
        return with_nth(sequence, new, index)
    if type(sequence) is HeapArray and sequence.rank == 1:
        size = len(sequence_elements(ctx, sequence))
        if type(index) is not int or not 0 <= index < size:
            raise index_error(index, size)
    elif not is_vector(sequence):
        raise type_error(sequence, "SEQUENCE")
    return with_aref(ctx, sequence, new, index)
