"""Sequences (proper lists, strings, simple vectors): access, copying, conversion, and the
first-order forms of FIND, POSITION, COUNT, REMOVE, SUBSTITUTE, REMOVE-DUPLICATES and SEARCH.

The CL functions accept the keywords :TEST (one of the tests `predicates.test_function` knows),
:FROM-END, :START, :END and :COUNT (and :KEY NIL); any other test or key is signalled as
unsupported, for the Lisp definitions to handle. The SFI-IMPL:%... forms take positional
arguments, `(sfi-impl:%find item sequence &optional test from-end)`, for the Lisp fast path.
DELETE is REMOVE and NREVERSE is REVERSE, except on non-simple vectors, which NREVERSE, REPLACE
and FILL change in place: conses and simple vectors are immutable.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    BitVector,
    Char,
    Cons,
    LispVector,
    Symbol,
    as_bool,
    cl_symbol,
    keyword,
    lisp_list,
)
from cram_sfi.machine.builtins.arrays import (
    sequence_elements,
    set_fill_pointer,
    store_active_items,
    vector_element,
    vector_length,
)
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.numbers import REAL_TYPES, to_double, to_single
from cram_sfi.machine.builtins.predicates import ATOMIC_TYPES, builtin_typep, test_function
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.builtins.strings import bounding_indices, character, index_error

Test = Callable[[object, object], bool]


# --- items of sequences -------------------------------------------------------------------------

def list_items(value: object) -> list[object]:
    """The elements of a proper list; a dotted list or a non-list is a TYPE-ERROR."""
    items = []
    cell = value
    while isinstance(cell, Cons):
        items.append(cell.car)
        cell = cell.cdr
    if cell is not NIL:
        raise type_error(value, "LIST")
    return items


def sequence_items(value: object) -> Sequence[object]:
    if value is NIL or isinstance(value, Cons):
        return list_items(value)
    if type(value) is str:
        return [Char(ord(char)) for char in value]
    if type(value) is LispVector or type(value) is BitVector:
        return value.items
    raise type_error(value, "SEQUENCE")


def string_from_items(items: Sequence[object]) -> str:
    for item in items:
        if type(item) is not Char:
            raise type_error(item, "CHARACTER")
    return "".join(item.char for item in items)


def like(sequence: object, items: Sequence[object]) -> object:
    """A new sequence of the same kind as `sequence` holding `items`."""
    if type(sequence) is str:
        return string_from_items(items)
    if type(sequence) is LispVector:
        return LispVector(items)
    if type(sequence) is BitVector:
        return BitVector(items)
    return lisp_list(items)


@builtin("LENGTH", context=True, pure=True)
def length(ctx: BuiltinContext, sequence: object) -> int:
    if type(sequence) is str:
        return len(sequence)
    if type(sequence) is LispVector:
        return len(sequence.items)
    count = 0
    cell = sequence
    while isinstance(cell, Cons):
        count += 1
        cell = cell.cdr
    if cell is not NIL:
        if type(sequence) is HeapArray:
            return vector_length(ctx, sequence)
        if type(sequence) is BitVector:
            return len(sequence.items)
        raise type_error(sequence, "LIST" if count else "SEQUENCE")
    return count


@builtin("ELT", context=True, pure=True)
def elt(ctx: BuiltinContext, sequence: object, index: object) -> object:
    """(elt sequence index): of a vector with a fill pointer, an active element."""
    if type(sequence) is HeapArray:
        return vector_element(ctx, sequence, index)
    items = sequence_items(sequence)
    if type(index) is not int or not 0 <= index < len(items):
        raise index_error(index, len(items))
    return items[index]


@builtin("SUBSEQ")
def subseq(sequence: object, start: object, end: object = NIL) -> object:
    if type(sequence) is str:
        first, last = bounding_indices(len(sequence), start, end)
        return sequence[first:last]
    items = sequence_items(sequence)
    first, last = bounding_indices(len(items), start, end)
    return like(sequence, items[first:last])


@builtin("COPY-SEQ")
def copy_seq(sequence: object) -> object:
    return like(sequence, sequence_items(sequence))


@builtin("REVERSE")
def reverse(sequence: object) -> object:
    if type(sequence) is str:
        return sequence[::-1]
    return like(sequence, sequence_items(sequence)[::-1])


@builtin("NREVERSE", context=True)
def nreverse(ctx: BuiltinContext, sequence: object) -> object:
    """A non-simple vector is reversed in place; other sequences are immutable: REVERSE."""
    if type(sequence) is HeapArray:
        return _store_items(ctx, sequence, _elements(ctx, sequence)[::-1])
    return reverse(sequence)


# --- vectors ------------------------------------------------------------------------------------

@builtin("VECTOR")
def vector(*items: object) -> LispVector:
    return LispVector(items)


@builtin("SIMPLE-VECTOR-P")
def simple_vector_p(value: object) -> object:
    return as_bool(type(value) is LispVector)


@builtin("SVREF")
def svref(vector: object, index: object) -> object:
    if type(vector) is not LispVector:
        raise type_error(vector, "SIMPLE-VECTOR")
    items = vector.items
    if type(index) is not int or not 0 <= index < len(items):
        raise index_error(index, len(items))
    return items[index]


_STRING_ELEMENT_TYPES = {"CHARACTER", "BASE-CHAR", "STANDARD-CHAR"}


# --- conversion ---------------------------------------------------------------------------------

_SEQUENCE_KINDS = {"LIST": "list", "CONS": "list", "STRING": "string", "SIMPLE-STRING": "string",
                   "BASE-STRING": "string", "SIMPLE-BASE-STRING": "string", "VECTOR": "vector",
                   "SIMPLE-VECTOR": "vector", "ARRAY": "vector", "SIMPLE-ARRAY": "vector",
                   "BIT-VECTOR": "bits", "SIMPLE-BIT-VECTOR": "bits"}


def _sequence_kind(type_spec: object) -> str | None:
    """"list", "string", "bits" or "vector" for a sequence type specifier, else None."""
    if isinstance(type_spec, Cons):
        head, arguments = type_spec.car, type_spec.cdr
        element = arguments.car if isinstance(arguments, Cons) else cl_symbol("*")
        if head in (cl_symbol("VECTOR"), cl_symbol("SIMPLE-ARRAY"), cl_symbol("ARRAY")):
            if isinstance(element, Symbol) and element.name in _STRING_ELEMENT_TYPES:
                return "string"
            if element is cl_symbol("BIT"):
                return "bits"
        type_spec = head
    if isinstance(type_spec, Symbol) and type_spec.package is COMMON_LISP:
        return _SEQUENCE_KINDS.get(type_spec.name)
    return None


def _as_kind(kind: str, items: Sequence[object]) -> object:
    if kind == "list":
        return lisp_list(items)
    if kind == "string":
        return string_from_items(items)
    if kind == "bits":
        for item in items:
            if type(item) is not int or item not in (0, 1):
                raise type_error(item, "BIT")
        return BitVector(items)
    return LispVector(items)


@builtin("CONCATENATE")
def concatenate(result_type: object, *sequences: object) -> object:
    kind = _sequence_kind(result_type)
    if kind is None:
        raise _unsupported_type("CONCATENATE", result_type)
    if kind == "string" and all(type(each) is str for each in sequences):
        return "".join(sequences)
    items: list[object] = []
    for sequence in sequences:
        items.extend(sequence_items(sequence))
    return _as_kind(kind, items)


_FLOAT_CONVERSIONS = {"FLOAT": to_single, "SINGLE-FLOAT": to_single, "SHORT-FLOAT": to_single,
                      "DOUBLE-FLOAT": to_double, "LONG-FLOAT": to_double}


@builtin("COERCE")
def coerce(value: object, result_type: object) -> object:
    """COERCE to the sequence types, CHARACTER and the float types."""
    if builtin_typep(value, result_type):
        return value
    kind = _sequence_kind(result_type)
    if kind is not None:
        return _as_kind(kind, sequence_items(value))
    name = result_type.name if isinstance(result_type, Symbol) \
        and result_type.package is COMMON_LISP else None
    if name in _FLOAT_CONVERSIONS:
        if not isinstance(value, REAL_TYPES):
            raise type_error(value, "REAL")
        return _FLOAT_CONVERSIONS[name](value)
    if name == "CHARACTER":
        return character(value)
    if name in ATOMIC_TYPES:
        raise type_error(value, name)
    raise _unsupported_type("COERCE", result_type)


def _unsupported_type(function_name: str, type_spec: object) -> LispError:
    shown = type_spec.qualified_name() if isinstance(type_spec, Symbol) else "a compound type"
    return LispError("SIMPLE-ERROR", f"{function_name}: the result type {shown} is not "
                                     "supported")


# --- keyword arguments of the searching functions ----------------------------------------------

def sequence_options(keywords: tuple[object, ...], function_name: str,
                     supported: tuple[str, ...]) -> dict[str, object]:
    """Keyword arguments, rejecting the valid CL ones that the native version cannot handle."""
    options = parse_keywords(keywords, (*supported, "TEST", "TEST-NOT", "KEY"), function_name)
    if "TEST-NOT" in options or options.get("KEY", NIL) is not NIL:
        rejected = "TEST-NOT" if "TEST-NOT" in options else "KEY"
        raise LispError("SIMPLE-ERROR", f"{function_name}: :{rejected} is not supported by the "
                                        "native version")
    return options


def _bounds(options: dict[str, object], size: int) -> tuple[int, int]:
    return bounding_indices(size, options.get("START", 0), options.get("END", NIL))


def _flag(options: dict[str, object], name: str) -> bool:
    return options.get(name, NIL) is not NIL


def _count_limit(count: object) -> int | None:
    if count is NIL:
        return None
    if type(count) is not int:
        raise type_error(count, "INTEGER")
    return max(count, 0)


# --- searching cores: Python sequences of items in, Python results out ------------------------

def _scan_order(start: int, end: int, from_end: bool) -> range:
    return range(end - 1, start - 1, -1) if from_end else range(start, end)


def position_of(item: object, items: Sequence[object], test: Test, start: int, end: int,
                from_end: bool) -> int | None:
    for index in _scan_order(start, end, from_end):
        if test(item, items[index]):
            return index
    return None


def _matching_indices(item: object, items: Sequence[object], test: Test, start: int, end: int,
                      from_end: bool, limit: int | None) -> set[int]:
    matches = set()
    for index in _scan_order(start, end, from_end):
        if limit is not None and len(matches) >= limit:
            break
        if test(item, items[index]):
            matches.add(index)
    return matches


def duplicate_free(items: Sequence[object], test: Test, start: int, end: int,
                   from_end: bool) -> list[object]:
    """Without the earlier of two matching items in [start, end) (the later one if from_end)."""
    kept = list(items[:start])
    for index in range(start, end):
        if from_end:
            repeated = any(test(items[other], items[index]) for other in range(start, index))
        else:
            repeated = any(test(items[index], items[other]) for other in range(index + 1, end))
        if not repeated:
            kept.append(items[index])
    return kept + list(items[end:])


def subsequence_position(pattern: Sequence[object], items: Sequence[object], test: Test,
                         start: int, end: int, from_end: bool) -> int | None:
    size = len(pattern)
    for index in _scan_order(start, end - size + 1, from_end):
        if all(test(pattern[offset], items[index + offset]) for offset in range(size)):
            return index
    return None


def mismatch_index(items1: Sequence[object], items2: Sequence[object], test: Test,
                   from_end: bool) -> int | None:
    """Where two item sequences first differ (from_end: one past where they last differ)."""
    if from_end:
        items1, items2 = items1[::-1], items2[::-1]
    same = 0
    for a, b in zip(items1, items2, strict=False):
        if not test(a, b):
            break
        same += 1
    if same == len(items1) == len(items2):
        return None
    return len(items1) - same if from_end else same


# --- FIND, POSITION, COUNT, REMOVE, SUBSTITUTE, REMOVE-DUPLICATES -------------------------------

def _find(item: object, sequence: object, test: Test, options: dict[str, object]) -> object:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    index = position_of(item, items, test, start, end, _flag(options, "FROM-END"))
    return NIL if index is None else items[index]


def _position(item: object, sequence: object, test: Test, options: dict[str, object]) -> object:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    index = position_of(item, items, test, start, end, _flag(options, "FROM-END"))
    return NIL if index is None else index


def _count(item: object, sequence: object, test: Test, options: dict[str, object]) -> int:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    return sum(1 for index in range(start, end) if test(item, items[index]))


def _remove(item: object, sequence: object, test: Test, options: dict[str, object]) -> object:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    removed = _matching_indices(item, items, test, start, end, _flag(options, "FROM-END"),
                                _count_limit(options.get("COUNT", NIL)))
    if not removed:
        return sequence
    return like(sequence, [each for index, each in enumerate(items) if index not in removed])


def _substitute(new: object, old: object, sequence: object, test: Test,
                options: dict[str, object]) -> object:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    replaced = _matching_indices(old, items, test, start, end, _flag(options, "FROM-END"),
                                 _count_limit(options.get("COUNT", NIL)))
    return like(sequence, [new if index in replaced else each
                           for index, each in enumerate(items)])


def _remove_duplicates(sequence: object, test: Test, options: dict[str, object]) -> object:
    items = sequence_items(sequence)
    start, end = _bounds(options, len(items))
    return like(sequence, duplicate_free(items, test, start, end, _flag(options, "FROM-END")))


def _search(pattern: object, sequence: object, test: Test, options: dict[str, object]) -> object:
    pattern_items = sequence_items(pattern)
    items = sequence_items(sequence)
    start1, end1 = bounding_indices(len(pattern_items), options.get("START1", 0),
                                    options.get("END1", NIL))
    start2, end2 = bounding_indices(len(items), options.get("START2", 0),
                                    options.get("END2", NIL))
    index = subsequence_position(pattern_items[start1:end1], items, test, start2, end2,
                                 _flag(options, "FROM-END"))
    return NIL if index is None else index


_ITEM_KEYWORDS = ("FROM-END", "START", "END")
_COUNTED_KEYWORDS = ("FROM-END", "START", "END", "COUNT")


def _define_item_function(name: str, core: Callable, supported: tuple[str, ...]) -> None:
    """The CL function NAME (item sequence &key ...) over `core`."""
    def with_keywords(item: object, sequence: object, *keywords: object) -> object:
        options = sequence_options(keywords, name, supported)
        return core(item, sequence, test_function(options.get("TEST", NIL), name), options)

    with_keywords.__name__ = name.lower().replace("-", "_")
    builtin(name)(with_keywords)


def _define_positional_function(name: str, core: Callable) -> None:
    """SFI-IMPL:%NAME (item sequence &optional test from-end) over `core`."""
    def positional(item: object, sequence: object, test: object = NIL,
                   from_end: object = NIL) -> object:
        return core(item, sequence, test_function(test, name), {"FROM-END": from_end})

    positional.__name__ = f"impl_{name.lower()}"
    builtin(f"SFI-IMPL:%{name}")(positional)


for _name, _core, _supported in (("FIND", _find, _ITEM_KEYWORDS),
                                 ("POSITION", _position, _ITEM_KEYWORDS),
                                 ("COUNT", _count, _ITEM_KEYWORDS),
                                 ("REMOVE", _remove, _COUNTED_KEYWORDS),
                                 ("DELETE", _remove, _COUNTED_KEYWORDS),
                                 ("SEARCH", _search, ("FROM-END", "START1", "END1", "START2",
                                                      "END2"))):
    _define_item_function(_name, _core, _supported)
    _define_positional_function(_name, _core)


@builtin("SUBSTITUTE")
def substitute(new: object, old: object, sequence: object, *keywords: object) -> object:
    options = sequence_options(keywords, "SUBSTITUTE", _COUNTED_KEYWORDS)
    return _substitute(new, old, sequence, test_function(options.get("TEST", NIL), "SUBSTITUTE"),
                       options)


@builtin("SFI-IMPL:%SUBSTITUTE")
def impl_substitute(new: object, old: object, sequence: object, test: object = NIL) -> object:
    return _substitute(new, old, sequence, test_function(test, "SUBSTITUTE"), {})


@builtin("REMOVE-DUPLICATES")
def remove_duplicates(sequence: object, *keywords: object) -> object:
    options = sequence_options(keywords, "REMOVE-DUPLICATES", _ITEM_KEYWORDS)
    test = test_function(options.get("TEST", NIL), "REMOVE-DUPLICATES")
    return _remove_duplicates(sequence, test, options)


@builtin("SFI-IMPL:%REMOVE-DUPLICATES")
def impl_remove_duplicates(sequence: object, test: object = NIL, from_end: object = NIL) -> object:
    return _remove_duplicates(sequence, test_function(test, "REMOVE-DUPLICATES"),
                              {"FROM-END": from_end})


@builtin("SFI-IMPL:%MISMATCH")
def impl_mismatch(sequence1: object, sequence2: object, test: object = NIL,
                  from_end: object = NIL) -> object:
    index = mismatch_index(sequence_items(sequence1), sequence_items(sequence2),
                           test_function(test, "MISMATCH"), from_end is not NIL)
    return NIL if index is None else index


# --- destructive functions: a non-simple array is changed in place, others are rebuilt --------

def _store_items(ctx: BuiltinContext, sequence: object, items: Sequence[object]) -> object:
    """`sequence` holding `items` (as many as it has active elements): changed in place when it
    is a non-simple vector, else a new sequence of its kind (conses and simple vectors are
    immutable)."""
    if type(sequence) is HeapArray:
        store_active_items(ctx, sequence, items)
        return sequence
    return like(sequence, items)


def _elements(ctx: BuiltinContext, sequence: object) -> Sequence[object]:
    if type(sequence) is HeapArray:
        return sequence_elements(ctx, sequence)
    return sequence_items(sequence)


@builtin("REPLACE", context=True)
def replace(ctx: BuiltinContext, target: object, source: object, *keywords: object) -> object:
    """(replace target source &key start1 end1 start2 end2): the elements of `target` in
    [start1, end1) replaced by those of `source` from start2, as many as both have."""
    options = parse_keywords(keywords, ("START1", "END1", "START2", "END2"), "REPLACE")
    items, source_items = list(_elements(ctx, target)), _elements(ctx, source)
    start1, end1 = bounding_indices(len(items), options.get("START1", 0),
                                    options.get("END1", NIL))
    start2, end2 = bounding_indices(len(source_items), options.get("START2", 0),
                                    options.get("END2", NIL))
    count = min(end1 - start1, end2 - start2)
    items[start1:start1 + count] = source_items[start2:start2 + count]
    return _store_items(ctx, target, items)


@builtin("SFI-IMPL:WITH-SUBSEQ", context=True)
def with_subseq(ctx: BuiltinContext, sequence: object, new: object, start: object,
                end: object = NIL) -> object:
    """(setf (subseq sequence start end) new): the sequence with [start, end) replaced by the
    elements of `new`, as many as both have (see REPLACE)."""
    return replace(ctx, sequence, new, keyword("START1"), start, keyword("END1"), end)


@builtin("FILL", context=True)
def fill(ctx: BuiltinContext, sequence: object, item: object, *keywords: object) -> object:
    """(fill sequence item &key start end)"""
    options = parse_keywords(keywords, ("START", "END"), "FILL")
    items = list(_elements(ctx, sequence))
    start, end = bounding_indices(len(items), options.get("START", 0), options.get("END", NIL))
    items[start:end] = [item] * (end - start)
    return _store_items(ctx, sequence, items)


@builtin("SFI-IMPL:STORE-ELEMENTS", context=True)
def store_elements(ctx: BuiltinContext, sequence: object, items: object) -> object:
    """The sequence holding the elements of the list `items` (for SORT, NREVERSE, MAP-INTO):
    see REPLACE."""
    return _store_items(ctx, sequence, list_items(items))


@builtin("SFI-IMPL:KEEP-ELEMENTS", context=True)
def keep_elements(ctx: BuiltinContext, sequence: object, kept: object) -> object:
    """What DELETE returns: a vector with a fill pointer holding the elements kept (its fill
    pointer set to their number), else `kept` (what REMOVE returned)."""
    if type(sequence) is not HeapArray or not sequence.has_fill_pointer:
        return kept
    items = _elements(ctx, kept)
    store_active_items(ctx, sequence, items)
    set_fill_pointer(ctx, sequence, len(items))
    return sequence


@builtin("MAKE-SEQUENCE")
def make_sequence(result_type: object, size: object, *keywords: object) -> object:
    """(make-sequence result-type size &key initial-element)"""
    options = parse_keywords(keywords, ("INITIAL-ELEMENT",), "MAKE-SEQUENCE")
    kind = _sequence_kind(result_type)
    if kind is None:
        raise _unsupported_type("MAKE-SEQUENCE", result_type)
    if type(size) is not int or size < 0:
        raise type_error(size, "UNSIGNED-BYTE")
    default = Char(0) if kind == "string" else NIL if kind == "list" else 0
    return _as_kind(kind, [options.get("INITIAL-ELEMENT", default)] * size)
