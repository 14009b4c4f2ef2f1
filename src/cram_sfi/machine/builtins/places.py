"""Functional updates for the places SETF writes to (conses and vectors are immutable here).

`(setf (car x) v)` is expanded into `(setq x (sfi-impl::with-car x v))`: each function returns a
fresh structure equal to the old one except at the place (see cram_sfi.expander.places).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, LispVector, iter_list, lisp_list
from cram_sfi.machine.builtins.registry import builtin, type_error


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


@builtin("SFI-IMPL:WITH-ELT")
def with_elt(sequence: object, new: object, index: int) -> object:
    if isinstance(sequence, str):
        from cram_sfi.lisp.data import Char

        if not isinstance(new, Char):
            raise type_error(new, "CHARACTER")
        return sequence[:index] + new.char + sequence[index + 1:]
    if isinstance(sequence, LispVector):
        return with_aref(sequence, new, index)
    if sequence is NIL or isinstance(sequence, Cons):
        return with_nth(sequence, new, index)
    raise type_error(sequence, "SEQUENCE")


@builtin("SFI-IMPL:WITH-AREF")
def with_aref(array: object, new: object, *subscripts: int) -> object:
    if isinstance(array, str) and len(subscripts) == 1:
        return with_elt(array, new, subscripts[0])
    if not isinstance(array, LispVector) or len(subscripts) != 1:
        raise type_error(array, "SIMPLE-VECTOR")
    (index,) = subscripts
    if not 0 <= index < len(array.items):
        raise type_error(index, "INDEX")
    items = list(array.items)
    items[index] = new
    return LispVector(items)
