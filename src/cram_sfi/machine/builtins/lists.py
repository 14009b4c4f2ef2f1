"""Conses and lists: accessors, construction, property and association lists, list sets.

Conses are immutable, so RPLACA and RPLACD signal an error, and NCONC is APPEND, except while
the sources load, when they change conses in place (`BuiltinContext.change_cons`). MEMBER, ASSOC,
RASSOC and SUBST accept :TEST with a known test symbol (see `predicates.test_function`); the
SFI-IMPL:%... forms take the test as an optional positional argument. The list-set functions
return their elements in SBCL's order.
"""

from __future__ import annotations

import zlib

from cram_sfi.lisp.data import NIL, Cons, T, as_bool, cl_symbol, lisp_list
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.builtins.arrays import with_copies
from cram_sfi.machine.builtins.heap_arrays import HeapArray, snapshot
from cram_sfi.machine.builtins.predicates import is_eq, is_eql, test_function
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.builtins.sequences import Test, list_items, sequence_options

# --- accessors ----------------------------------------------------------------------------------


@builtin("CAR")
def car(value: object) -> object:
    if isinstance(value, Cons):
        return value.car
    if value is NIL:
        return NIL
    raise type_error(value, "LIST")


@builtin("CDR")
def cdr(value: object) -> object:
    if isinstance(value, Cons):
        return value.cdr
    if value is NIL:
        return NIL
    raise type_error(value, "LIST")


def _define_cxr(path: str) -> None:
    """C<path>R, where `path` is a string of A and D applied from right to left."""
    steps = [car if letter == "A" else cdr for letter in reversed(path)]

    def accessor(value: object) -> object:
        for step in steps:
            value = step(value)
        return value

    accessor.__name__ = f"c{path.lower()}r"
    builtin(f"C{path}R")(accessor)


def _paths(length: int) -> list[str]:
    if length == 0:
        return [""]
    return [letter + rest for letter in "AD" for rest in _paths(length - 1)]


for _length in (2, 3, 4):
    for _path in _paths(_length):
        _define_cxr(_path)


@builtin("FIRST")
def first(value: object) -> object:
    return car(value)


@builtin("REST")
def rest(value: object) -> object:
    return cdr(value)


def _define_ordinal(name: str, index: int) -> None:
    def ordinal(value: object) -> object:
        return car(nthcdr(index, value))

    ordinal.__name__ = name.lower()
    builtin(name)(ordinal)


for _index, _name in enumerate(("SECOND", "THIRD", "FOURTH", "FIFTH", "SIXTH", "SEVENTH",
                                "EIGHTH", "NINTH", "TENTH"), start=1):
    _define_ordinal(_name, _index)


def _require_index(index: object) -> int:
    if type(index) is not int or index < 0:
        raise type_error(index, "UNSIGNED-BYTE")
    return index


@builtin("NTHCDR")
def nthcdr(index: object, value: object) -> object:
    for _ in range(_require_index(index)):
        if not isinstance(value, Cons):
            if value is NIL:
                return NIL
            raise type_error(value, "LIST")
        value = value.cdr
    return value


@builtin("NTH")
def nth(index: object, value: object) -> object:
    return car(nthcdr(index, value))


def _conses(value: object) -> tuple[list[Cons], object]:
    """The conses of a (possibly dotted) list, and the atom ending it."""
    cells = []
    while isinstance(value, Cons):
        cells.append(value)
        value = value.cdr
    return cells, value


def _require_list(value: object) -> object:
    if value is not NIL and not isinstance(value, Cons):
        raise type_error(value, "LIST")
    return value


@builtin("LAST")
def last(value: object, count: object = 1) -> object:
    cells, tail = _conses(_require_list(value))
    count = _require_index(count)
    if count == 0:
        return tail
    return value if count >= len(cells) else cells[-count]


@builtin("BUTLAST")
def butlast(value: object, count: object = 1) -> object:
    cells, _ = _conses(_require_list(value))
    kept = len(cells) - _require_index(count)
    return lisp_list(cell.car for cell in cells[:max(kept, 0)])


@builtin("LIST-LENGTH")
def list_length(value: object) -> int:
    return len(list_items(value))


@builtin("ENDP")
def endp(value: object) -> object:
    return T if _require_list(value) is NIL else NIL


@builtin("LISTP")
def listp(value: object) -> object:
    return T if value is NIL or isinstance(value, Cons) else NIL


@builtin("CONSP")
def consp(value: object) -> object:
    return T if isinstance(value, Cons) else NIL


@builtin("ATOM")
def atom(value: object) -> object:
    return NIL if isinstance(value, Cons) else T


# --- construction -------------------------------------------------------------------------------

@builtin("CONS")
def cons(car_value: object, cdr_value: object) -> Cons:
    return Cons(car_value, cdr_value)


@builtin("LIST")
def make_lisp_list(*items: object) -> object:
    return lisp_list(items)


@builtin("LIST*")
def list_star(item: object, *more: object) -> object:
    """(list* a b ... tail): the items consed onto the last argument."""
    items = (item, *more)
    return lisp_list(items[:-1], items[-1])


@builtin("MAKE-LIST")
def make_list(size: object, *keywords: object) -> object:
    options = parse_keywords(keywords, ("INITIAL-ELEMENT",), "MAKE-LIST")
    return lisp_list([options.get("INITIAL-ELEMENT", NIL)] * _require_index(size))


@builtin("APPEND")
def append(*lists: object) -> object:
    """A fresh copy of every argument but the last, which is shared (and may be any object)."""
    if not lists:
        return NIL
    items: list[object] = []
    for each in lists[:-1]:
        items.extend(list_items(each))
    return lisp_list(items, lists[-1])


@builtin("NCONC", context=True)
def nconc(ctx: BuiltinContext, *lists: object) -> object:
    """APPEND, where conses are immutable; while the sources load, the last cdr of each list
    is changed to the next list, in place."""
    for each in lists[:-1]:
        list_items(each)  # the lists APPEND takes, checked before anything is changed
    result, end = NIL, None
    for position, each in enumerate(lists):
        if each is NIL and position < len(lists) - 1:
            continue
        if end is None:
            result = each
        elif not ctx.change_cons(end, end.car, each):
            return append(*lists)
        if isinstance(each, Cons):
            end = each
            while isinstance(end.cdr, Cons):
                end = end.cdr
    return result


@builtin("REVAPPEND")
def revappend(value: object, tail: object) -> object:
    return lisp_list(list_items(value)[::-1], tail)


@builtin("NRECONC")
def nreconc(value: object, tail: object) -> object:
    return revappend(value, tail)


@builtin("COPY-LIST")
def copy_list(value: object) -> object:
    cells, tail = _conses(_require_list(value))
    return lisp_list((cell.car for cell in cells), tail)


@builtin("COPY-TREE")
def copy_tree(value: object) -> object:
    if not isinstance(value, Cons):
        return value
    cells, tail = _conses(value)
    return lisp_list((copy_tree(cell.car) for cell in cells), tail)


@builtin("COPY-ALIST")
def copy_alist(value: object) -> object:
    """A new alist whose pairs are new conses (elements that are not conses are kept)."""
    cells, tail = _conses(_require_list(value))
    return lisp_list((Cons(cell.car.car, cell.car.cdr) if isinstance(cell.car, Cons)
                      else cell.car for cell in cells), tail)


@builtin("NBUTLAST")
def nbutlast(value: object, count: object = 1) -> object:
    return butlast(value, count)


@builtin("SXHASH", context=True)
def sxhash(ctx: BuiltinContext, value: object) -> int:
    """A non-negative fixnum, equal for EQUAL objects (the same in every run: from the
    printed form, which EQUAL objects share; a string with a fill pointer is printed as its
    contents, as EQUAL compares it)."""
    def copy_of(array: HeapArray) -> object:
        return snapshot(ctx.heap_get, array) if array.is_string else array

    printed = prin1_to_string(with_copies(value, copy_of), pretty=False)
    return zlib.crc32(printed.encode("utf-8"))


@builtin("LDIFF")
def ldiff(value: object, tail: object) -> object:
    """The elements of `value` before its tail `tail` (all of them if `tail` is not one)."""
    cells, end = _conses(_require_list(value))
    for index, cell in enumerate(cells):
        if cell is tail:
            return lisp_list(each.car for each in cells[:index])
    return lisp_list((cell.car for cell in cells), NIL if is_eql(end, tail) else end)


@builtin("TAILP")
def tailp(tail: object, value: object) -> object:
    cells, end = _conses(_require_list(value))
    return as_bool(any(cell is tail for cell in cells) or is_eql(end, tail))


def _immutable_conses(function_name: str) -> LispError:
    return LispError("SIMPLE-ERROR", f"{function_name}: destructive modification of conses is "
                                     "not supported (conses are immutable in cram-sfi)")


@builtin("RPLACA", context=True)
def rplaca(ctx: BuiltinContext, cell: object, value: object) -> object:
    if not isinstance(cell, Cons):
        raise type_error(cell, "CONS")
    if not ctx.change_cons(cell, value, cell.cdr):
        raise _immutable_conses("RPLACA")
    return cell


@builtin("RPLACD", context=True)
def rplacd(ctx: BuiltinContext, cell: object, value: object) -> object:
    if not isinstance(cell, Cons):
        raise type_error(cell, "CONS")
    if not ctx.change_cons(cell, cell.car, value):
        raise _immutable_conses("RPLACD")
    return cell


# --- property and association lists -------------------------------------------------------------

@builtin("GETF")
def getf(plist: object, indicator: object, default: object = NIL) -> object:
    cell = plist
    while isinstance(cell, Cons):
        if not isinstance(cell.cdr, Cons):
            break
        if is_eq(cell.car, indicator):
            return cell.cdr.car
        cell = cell.cdr.cdr
    if cell is not NIL:
        raise LispError("TYPE-ERROR", "GETF: malformed property list", DATUM=plist,
                        EXPECTED_TYPE=cl_symbol("LIST"))
    return default


@builtin("ACONS")
def acons(key: object, datum: object, alist: object) -> Cons:
    return Cons(Cons(key, datum), alist)


@builtin("PAIRLIS")
def pairlis(keys: object, data: object, alist: object = NIL) -> object:
    key_items, data_items = list_items(keys), list_items(data)
    if len(key_items) != len(data_items):
        raise LispError("SIMPLE-ERROR", "PAIRLIS: the lists of keys and data are of unequal "
                                        "length")
    for key, datum in zip(key_items, data_items, strict=True):
        alist = Cons(Cons(key, datum), alist)
    return alist


def member_tail(item: object, value: object, test: Test) -> object:
    cell = _require_list(value)
    while isinstance(cell, Cons):
        if test(item, cell.car):
            return cell
        cell = cell.cdr
    if cell is not NIL:
        raise type_error(cell, "LIST")
    return NIL


def _association(item: object, alist: object, test: Test, use_car: bool) -> object:
    cell = alist
    while isinstance(cell, Cons):
        pair = cell.car
        if isinstance(pair, Cons):
            if test(item, pair.car if use_car else pair.cdr):
                return pair
        elif pair is not NIL:
            raise type_error(pair, "LIST")
        cell = cell.cdr
    if cell is not NIL:
        raise type_error(alist, "LIST")
    return NIL


def _keyword_test(keywords: tuple[object, ...], function_name: str) -> Test:
    if not keywords:
        return is_eql
    options = sequence_options(keywords, function_name, ())
    return test_function(options.get("TEST", NIL), function_name)


@builtin("MEMBER")
def member(item: object, value: object, *keywords: object) -> object:
    return member_tail(item, value, _keyword_test(keywords, "MEMBER"))


@builtin("ASSOC")
def assoc(item: object, alist: object, *keywords: object) -> object:
    return _association(item, alist, _keyword_test(keywords, "ASSOC"), use_car=True)


@builtin("RASSOC")
def rassoc(item: object, alist: object, *keywords: object) -> object:
    return _association(item, alist, _keyword_test(keywords, "RASSOC"), use_car=False)


@builtin("SUBST")
def subst(new: object, old: object, tree: object, *keywords: object) -> object:
    return _substituted_tree(new, old, tree, _keyword_test(keywords, "SUBST"))


def _substituted_tree(new: object, old: object, tree: object, test: Test) -> object:
    if test(old, tree):
        return new
    if not isinstance(tree, Cons):
        return tree
    return Cons(_substituted_tree(new, old, tree.car, test),
                _substituted_tree(new, old, tree.cdr, test))


@builtin("SFI-IMPL:%MEMBER")
def impl_member(item: object, value: object, test: object = NIL) -> object:
    return member_tail(item, value, test_function(test, "MEMBER"))


@builtin("SFI-IMPL:%ASSOC")
def impl_assoc(item: object, alist: object, test: object = NIL) -> object:
    return _association(item, alist, test_function(test, "ASSOC"), use_car=True)


@builtin("SFI-IMPL:%RASSOC")
def impl_rassoc(item: object, alist: object, test: object = NIL) -> object:
    return _association(item, alist, test_function(test, "RASSOC"), use_car=False)


# --- lists as sets ------------------------------------------------------------------------------

def _contains(items: list[object], item: object, test: Test) -> bool:
    return any(test(item, each) for each in items)


@builtin("SFI-IMPL:%ADJOIN")
def impl_adjoin(item: object, value: object, test: object = NIL) -> object:
    if _contains(list_items(value), item, test_function(test, "ADJOIN")):
        return value
    return Cons(item, value)


@builtin("SFI-IMPL:%UNION")
def impl_union(list1: object, list2: object, test: object = NIL) -> object:
    """SBCL 2.2.9's order: the elements of the longer list (list1 on a tie) missing from the
    shorter one, last first, onto the shorter one."""
    items1, items2 = list_items(list1), list_items(list2)
    check = test_function(test, "UNION")
    short, short_items, long_items = (list1, items1, items2) if len(items1) < len(items2) \
        else (list2, items2, items1)
    result = short
    for item in long_items:
        if not _contains(short_items, item, check):
            result = Cons(item, result)
    return result


@builtin("SFI-IMPL:%INTERSECTION")
def impl_intersection(list1: object, list2: object, test: object = NIL) -> object:
    """SBCL's order: the common elements of list1, last first."""
    items2 = list_items(list2)
    check = test_function(test, "INTERSECTION")
    common = [item for item in list_items(list1) if _contains(items2, item, check)]
    return lisp_list(common[::-1])


@builtin("SFI-IMPL:%SET-DIFFERENCE")
def impl_set_difference(list1: object, list2: object, test: object = NIL) -> object:
    """SBCL's order: the elements of list1 missing from list2, last first (list1 itself when
    list2 is empty)."""
    items2 = list_items(list2)
    if not items2:
        return _require_list(list1)
    check = test_function(test, "SET-DIFFERENCE")
    missing = [item for item in list_items(list1) if not _contains(items2, item, check)]
    return lisp_list(missing[::-1])
