"""Arrays: MAKE-ARRAY, AREF, dimensions, fill pointers, adjusting, and bit arrays.

Simple arrays are immutable values: strings (`str`), simple vectors (`LispVector`), simple bit
vectors (`BitVector`) and arrays of another rank (`LispArray`); SETF of an element rebuilds them
(`with_aref`). An array made adjustable, with a fill pointer or displaced is a `HeapArray`
whose contents live in the heap (see heap_arrays.py), changed in place. A displaced array is a
copy of the part of its target it covers, made when it is created: a change to one of them is
not seen in the other.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Sequence

from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    BitVector,
    Char,
    Cons,
    LispArray,
    LispVector,
    Symbol,
    T,
    as_bool,
    cl_symbol,
    iter_list,
    lisp_list,
)
from cram_sfi.machine.builtins.heap_arrays import (
    BASE_CHAR,
    BIT,
    CHARACTER,
    ArrayContents,
    HeapArray,
    element_default,
    snapshot,
)
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    HeapArgument,
    LispError,
    Values,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.builtins.strings import index_error
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import Sym

ARRAY_DIMENSION_LIMIT = 4611686018427387901  # SBCL's on 64 bits


# --- element types ------------------------------------------------------------------------------

_UNSIGNED_WIDTHS = (1, 2, 4, 7, 8, 15, 16, 31, 32, 62, 63, 64)
_SIGNED_WIDTHS = (8, 16, 32, 64)
_FIXNUM_BITS = 62


def upgraded_element_type(spec: object) -> object:
    """The element type SBCL makes arrays of for `spec` (UPGRADED-ARRAY-ELEMENT-TYPE)."""
    if isinstance(spec, Symbol):
        name = spec.name if spec.package is COMMON_LISP else None
        if name == "CHARACTER":
            return CHARACTER
        if name == "STANDARD-CHAR":
            return BASE_CHAR
        if name in ("BASE-CHAR", "BIT", "FIXNUM", "SINGLE-FLOAT", "DOUBLE-FLOAT"):
            return spec
        if name == "SHORT-FLOAT":
            return cl_symbol("SINGLE-FLOAT")
        if name == "LONG-FLOAT":
            return cl_symbol("DOUBLE-FLOAT")
        return T
    if isinstance(spec, Cons) and isinstance(spec.car, Symbol):
        return _upgraded_integer_type(spec.car.name, list(iter_list(spec.cdr)))
    return T


def _upgraded_integer_type(head: str, arguments: list[object]) -> object:
    star = cl_symbol("*")
    if head == "MOD" and arguments and type(arguments[0]) is int:
        return _integer_range_type(0, arguments[0] - 1)
    if head in ("UNSIGNED-BYTE", "SIGNED-BYTE"):
        width = arguments[0] if arguments and arguments[0] is not star else None
        if type(width) is not int:
            return T
        if head == "UNSIGNED-BYTE":
            return _integer_range_type(0, 2 ** width - 1)
        return _integer_range_type(-2 ** (width - 1), 2 ** (width - 1) - 1)
    if head == "INTEGER" and len(arguments) == 2 and all(type(a) is int for a in arguments):
        return _integer_range_type(*arguments)
    return T


def _integer_range_type(low: int, high: int) -> object:
    if low >= 0:
        for width in _UNSIGNED_WIDTHS:
            if high < 2 ** width:
                if width == 1:
                    return BIT
                return lisp_list([cl_symbol("UNSIGNED-BYTE"), width])
        return T
    for width in _SIGNED_WIDTHS:
        if -2 ** (width - 1) <= low and high < 2 ** (width - 1):
            if width == 64 and -2 ** _FIXNUM_BITS <= low and high < 2 ** _FIXNUM_BITS:
                return cl_symbol("FIXNUM")
            return lisp_list([cl_symbol("SIGNED-BYTE"), width])
    return T


def _is_character_type(element_type: object) -> bool:
    return element_type is CHARACTER or element_type is BASE_CHAR


@builtin("UPGRADED-ARRAY-ELEMENT-TYPE")
def upgraded_array_element_type(spec: object, environment: object = NIL) -> object:
    return upgraded_element_type(spec)


# --- a uniform view of any array ----------------------------------------------------------------

def array_view(ctx: BuiltinContext, array: object
               ) -> tuple[tuple[int, ...], Sequence[object], object]:
    """(dimensions, items in row-major order, element type) of an array of any kind."""
    kind = type(array)
    if kind is str:
        return (len(array),), [Char(ord(char)) for char in array], CHARACTER
    if kind is LispVector:
        return (len(array.items),), array.items, T
    if kind is BitVector:
        return (len(array.items),), array.items, BIT
    if kind is LispArray:
        return array.dimensions, array.items, array.element_type
    if kind is HeapArray:
        contents = ctx.heap_get(array.location)
        return contents.dimensions, contents.items, array.element_type
    raise type_error(array, "ARRAY")


def _contents(ctx: BuiltinContext, array: HeapArray) -> ArrayContents:
    return ctx.heap_get(array.location)


def _require_vector(ctx: BuiltinContext, vector: object) -> HeapArray:
    """A vector with a fill pointer (a simple vector is the error SBCL signals)."""
    if type(vector) is not HeapArray or not vector.has_fill_pointer:
        raise LispError("TYPE-ERROR", "The value is not an array with a fill pointer.",
                        DATUM=vector, EXPECTED_TYPE=lisp_list([cl_symbol("AND"),
                                                               cl_symbol("VECTOR"),
                                                               lisp_list([cl_symbol("NOT"),
                                                                          cl_symbol(
                                                                              "SIMPLE-ARRAY")])]))
    return vector


def row_major_index(dimensions: tuple[int, ...], subscripts: Sequence[object]) -> int:
    if len(subscripts) != len(dimensions):
        raise LispError("SIMPLE-ERROR", f"Wrong number of subscripts, {len(subscripts)}, for "
                                        f"array of rank {len(dimensions)}.")
    index = 0
    for subscript, size in zip(subscripts, dimensions, strict=True):
        if type(subscript) is not int or not 0 <= subscript < size:
            raise index_error(subscript, size)
        index = index * size + subscript
    return index


def check_element(element_type: object, value: object) -> None:
    """A TYPE-ERROR unless an array of `element_type` can hold `value` (a symbolic value in a
    string or bit array ends the path as incomplete)."""
    if element_type is not T and type(value) is Sym:
        raise IncompletePath(f"a symbolic value stored in an array of {element_type.name}")
    if _is_character_type(element_type) and type(value) is not Char:
        raise type_error(value, "CHARACTER")
    if element_type is BIT and value not in (0, 1):
        raise type_error(value, "BIT")


# --- construction -------------------------------------------------------------------------------

_MAKE_ARRAY_KEYWORDS = ("ELEMENT-TYPE", "INITIAL-ELEMENT", "INITIAL-CONTENTS", "ADJUSTABLE",
                        "FILL-POINTER", "DISPLACED-TO", "DISPLACED-INDEX-OFFSET")


@builtin("MAKE-ARRAY", context=True)
def make_array(ctx: BuiltinContext, dimensions: object, *keywords: object) -> object:
    """(make-array dimensions &key element-type initial-element initial-contents adjustable
    fill-pointer displaced-to displaced-index-offset)"""
    options = parse_keywords(keywords, _MAKE_ARRAY_KEYWORDS, "MAKE-ARRAY")
    sizes = array_dimensions_of(dimensions)
    element_type = upgraded_element_type(options.get("ELEMENT-TYPE", T))
    fill_pointer = _initial_fill_pointer(options.get("FILL-POINTER", NIL), sizes)
    target = options.get("DISPLACED-TO", NIL)
    if target is not NIL:
        displaced = (target, options.get("DISPLACED-INDEX-OFFSET", 0))
        items = _displaced_items(ctx, *displaced, math.prod(sizes))
    else:
        displaced = None
        items = _initial_items(ctx, options, sizes, element_type)
    if options.get("ADJUSTABLE", NIL) is NIL and fill_pointer is None and displaced is None:
        return simple_array(sizes, items, element_type)
    contents = ArrayContents(sizes, tuple(items), fill_pointer, displaced)
    return HeapArray(ctx.allocate(contents), element_type, len(sizes), fill_pointer is not None)


def simple_array(sizes: tuple[int, ...], items: Sequence[object], element_type: object
                 ) -> object:
    """The immutable array of these dimensions and items."""
    if len(sizes) != 1:
        return LispArray(sizes, items, element_type)
    if _is_character_type(element_type):
        return "".join(item.char for item in items)
    if element_type is BIT:
        return BitVector(items)
    return LispVector(items)


def array_dimensions_of(dimensions: object) -> tuple[int, ...]:
    sizes = tuple(iter_list(dimensions)) if dimensions is NIL or isinstance(dimensions, Cons) \
        else (dimensions,)
    for size in sizes:
        if type(size) is not int or not 0 <= size < ARRAY_DIMENSION_LIMIT:
            raise type_error(size, "UNSIGNED-BYTE")
    return sizes


def _initial_items(ctx: BuiltinContext, options: dict[str, object], sizes: tuple[int, ...],
                   element_type: object) -> list[object]:
    if "INITIAL-CONTENTS" in options:
        items = _flattened_contents(ctx, options["INITIAL-CONTENTS"], sizes)
    else:
        items = [options.get("INITIAL-ELEMENT", element_default(element_type))] \
            * math.prod(sizes)
    for item in items:
        check_element(element_type, item)
    return items


def _flattened_contents(ctx: BuiltinContext, contents: object, sizes: tuple[int, ...]
                        ) -> list[object]:
    """The items of nested :initial-contents, `len(sizes)` levels deep, in row-major order."""
    if not sizes:
        return [contents]
    items = sequence_elements(ctx, contents)
    if len(items) != sizes[0]:
        raise LispError("SIMPLE-ERROR", f"There are {len(items)} elements in the "
                                        f":INITIAL-CONTENTS, but the corresponding axis has "
                                        f"{sizes[0]}.")
    flat: list[object] = []
    for item in items:
        flat.extend(_flattened_contents(ctx, item, sizes[1:]))
    return flat


def vector_length(ctx: BuiltinContext, vector: HeapArray) -> int:
    """The length of a non-simple vector: its fill pointer, else its size."""
    if vector.rank != 1:
        raise type_error(vector, "SEQUENCE")
    contents = _contents(ctx, vector)
    fill = contents.fill_pointer
    return contents.dimensions[0] if fill is None else fill


def vector_element(ctx: BuiltinContext, vector: HeapArray, index: object) -> object:
    """ELT of a non-simple vector: an element below its length."""
    size = vector_length(ctx, vector)
    if type(index) is not int or not 0 <= index < size:
        raise index_error(index, size)
    return _contents(ctx, vector).items[index]


def sequence_elements(ctx: BuiltinContext, sequence: object) -> Sequence[object]:
    """The active elements of any sequence (a heap vector's up to its fill pointer)."""
    if sequence is NIL or isinstance(sequence, Cons):
        return list(iter_list(sequence))
    if type(sequence) is HeapArray and sequence.rank == 1:
        return _contents(ctx, sequence).active_items()
    dimensions, items, _ = array_view(ctx, sequence)
    if len(dimensions) != 1:
        raise type_error(sequence, "SEQUENCE")
    return items


def _initial_fill_pointer(fill_pointer: object, sizes: tuple[int, ...]) -> int | None:
    if fill_pointer is NIL:
        return None
    if len(sizes) != 1:
        raise LispError("SIMPLE-ERROR", "Only vectors can have fill pointers.")
    if fill_pointer is T:
        return sizes[0]
    if type(fill_pointer) is not int or not 0 <= fill_pointer <= sizes[0]:
        raise LispError("SIMPLE-ERROR", f"Can't supply a value for :FILL-POINTER "
                                        f"({fill_pointer}) that is larger than the total "
                                        f"size of the vector ({sizes[0]}).")
    return fill_pointer


def _displaced_items(ctx: BuiltinContext, target: object, offset: object, size: int
                     ) -> Sequence[object]:
    """The `size` items of `target` from `offset` (a displaced array's, when it is made)."""
    _, items, _ = array_view(ctx, target)
    if type(offset) is not int or offset < 0 or offset + size > len(items):
        raise LispError("SIMPLE-ERROR", f"The :DISPLACED-TO array is too small: {len(items)} "
                                        f"elements, {size} needed from offset {offset}.")
    return items[offset:offset + size]


# --- access -------------------------------------------------------------------------------------

@builtin("AREF", context=True, pure=True)
def aref(ctx: BuiltinContext, array: object, *subscripts: object) -> object:
    """(aref array subscript...): a vector's element by index (a fill pointer is ignored)."""
    kind = type(array)
    if len(subscripts) == 1:
        index = subscripts[0]
        if kind is str:
            if type(index) is int and 0 <= index < len(array):
                return Char(ord(array[index]))
            raise index_error(index, len(array))
        if kind is LispVector:
            items = array.items
            if type(index) is int and 0 <= index < len(items):
                return items[index]
            raise index_error(index, len(items))
    dimensions, items, _ = array_view(ctx, array)
    return items[row_major_index(dimensions, subscripts)]


@builtin("ROW-MAJOR-AREF", context=True)
def row_major_aref(ctx: BuiltinContext, array: object, index: object) -> object:
    _, items, _ = array_view(ctx, array)
    if type(index) is not int or not 0 <= index < len(items):
        raise index_error(index, len(items))
    return items[index]


@builtin("SFI-IMPL:WITH-ROW-MAJOR-AREF", context=True)
def with_row_major_aref(ctx: BuiltinContext, array: object, new: object, index: object
                        ) -> object:
    """The array with element `index` in row-major order set to `new` (a heap array is changed
    in place; a simple one is rebuilt)."""
    dimensions, items, element_type = array_view(ctx, array)
    if type(index) is not int or not 0 <= index < len(items):
        raise index_error(index, len(items))
    check_element(element_type, new)
    changed = (*items[:index], new, *items[index + 1:])
    if type(array) is HeapArray:
        contents = _contents(ctx, array)
        ctx.heap_set(array.location, ArrayContents(dimensions, changed, contents.fill_pointer,
                                                   contents.displaced))
        return array
    return simple_array(dimensions, changed, element_type)


@builtin("SFI-IMPL:WITH-AREF", context=True)
def with_aref(ctx: BuiltinContext, array: object, new: object, *subscripts: object) -> object:
    """(setf (aref array subscript...) new): the changed array (see WITH-ROW-MAJOR-AREF)."""
    dimensions, _, _ = array_view(ctx, array)
    return with_row_major_aref(ctx, array, new, row_major_index(dimensions, subscripts))


def store_active_items(ctx: BuiltinContext, vector: HeapArray, items: Sequence[object]) -> None:
    """Replace the first elements of a non-simple vector by `items`."""
    for item in items:
        check_element(vector.element_type, item)
    contents = _contents(ctx, vector)
    changed = (*items, *contents.items[len(items):])
    ctx.heap_set(vector.location, ArrayContents(contents.dimensions, changed,
                                                contents.fill_pointer, contents.displaced))


@builtin("ARRAY-ROW-MAJOR-INDEX", context=True)
def array_row_major_index(ctx: BuiltinContext, array: object, *subscripts: object) -> int:
    dimensions, _, _ = array_view(ctx, array)
    return row_major_index(dimensions, subscripts)


@builtin("ARRAY-IN-BOUNDS-P", context=True)
def array_in_bounds_p(ctx: BuiltinContext, array: object, *subscripts: object) -> object:
    dimensions, _, _ = array_view(ctx, array)
    if len(subscripts) != len(dimensions):
        raise LispError("SIMPLE-ERROR", f"Wrong number of subscripts, {len(subscripts)}, for "
                                        f"array of rank {len(dimensions)}.")
    for subscript in subscripts:
        if type(subscript) is not int:
            raise type_error(subscript, "INTEGER")
    return as_bool(all(0 <= subscript < size
                       for subscript, size in zip(subscripts, dimensions, strict=True)))


# --- what an array is ---------------------------------------------------------------------------

def is_array(value: object) -> bool:
    return type(value) in (str, LispVector, BitVector, LispArray, HeapArray)


def is_other_array(value: object) -> bool:
    """An array that is neither a string nor a simple vector."""
    kind = type(value)
    return kind is BitVector or kind is LispArray or kind is HeapArray


def is_vector(value: object) -> bool:
    kind = type(value)
    return kind is str or kind is LispVector or kind is BitVector \
        or (kind is HeapArray and value.rank == 1)


@builtin("ARRAYP")
def arrayp(value: object) -> object:
    return as_bool(is_array(value))


@builtin("VECTORP")
def vectorp(value: object) -> object:
    return as_bool(is_vector(value))


@builtin("BIT-VECTOR-P")
def bit_vector_p(value: object) -> object:
    return as_bool(type(value) is BitVector or (type(value) is HeapArray
                                                and value.is_bit_vector))


@builtin("SIMPLE-BIT-VECTOR-P")
def simple_bit_vector_p(value: object) -> object:
    return as_bool(type(value) is BitVector)


@builtin("ARRAY-RANK", context=True)
def array_rank(ctx: BuiltinContext, array: object) -> int:
    dimensions, _, _ = array_view(ctx, array)
    return len(dimensions)


@builtin("ARRAY-DIMENSIONS", context=True)
def array_dimensions(ctx: BuiltinContext, array: object) -> object:
    dimensions, _, _ = array_view(ctx, array)
    return lisp_list(dimensions)


@builtin("ARRAY-DIMENSION", context=True)
def array_dimension(ctx: BuiltinContext, array: object, axis: object) -> int:
    dimensions, _, _ = array_view(ctx, array)
    if type(axis) is not int or not 0 <= axis < len(dimensions):
        raise LispError("SIMPLE-ERROR", f"Axis number {axis} is too big; the array has rank "
                                        f"{len(dimensions)}.")
    return dimensions[axis]


@builtin("ARRAY-TOTAL-SIZE", context=True)
def array_total_size(ctx: BuiltinContext, array: object) -> int:
    dimensions, _, _ = array_view(ctx, array)
    return math.prod(dimensions)


@builtin("ARRAY-ELEMENT-TYPE", context=True)
def array_element_type(ctx: BuiltinContext, array: object) -> object:
    _, _, element_type = array_view(ctx, array)
    return element_type


@builtin("ARRAY-DISPLACEMENT", context=True)
def array_displacement(ctx: BuiltinContext, array: object) -> Values:
    """The array displaced to and the offset (NIL and 0 if it is not displaced)."""
    array_view(ctx, array)
    displaced = _contents(ctx, array).displaced if type(array) is HeapArray else None
    return Values(displaced if displaced is not None else (NIL, 0))


@builtin("ADJUSTABLE-ARRAY-P", context=True)
def adjustable_array_p(ctx: BuiltinContext, array: object) -> object:
    """Every array that is not simple is adjustable (as in SBCL)."""
    array_view(ctx, array)
    return as_bool(type(array) is HeapArray)


@builtin("ARRAY-HAS-FILL-POINTER-P", context=True)
def array_has_fill_pointer_p(ctx: BuiltinContext, array: object) -> object:
    array_view(ctx, array)
    return as_bool(type(array) is HeapArray and array.has_fill_pointer)


# --- fill pointers ------------------------------------------------------------------------------

@builtin("FILL-POINTER", context=True)
def fill_pointer(ctx: BuiltinContext, vector: object) -> int:
    return _contents(ctx, _require_vector(ctx, vector)).fill_pointer


@builtin("SFI-IMPL:SET-FILL-POINTER", context=True)
def set_fill_pointer(ctx: BuiltinContext, vector: object, new: object) -> int:
    """(setf (fill-pointer vector) new) => new"""
    contents = _contents(ctx, _require_vector(ctx, vector))
    if type(new) is not int or not 0 <= new <= len(contents.items):
        raise LispError("SIMPLE-ERROR", f"The new fill pointer, {new}, is larger than the "
                                        f"length of the vector ({len(contents.items)}).")
    _set_contents(ctx, vector, contents.items, new)
    return new


def _set_contents(ctx: BuiltinContext, vector: HeapArray, items: tuple[object, ...],
                  fill: int | None) -> None:
    old = _contents(ctx, vector)
    dimensions = (len(items),) if vector.rank == 1 else old.dimensions
    ctx.heap_set(vector.location, ArrayContents(dimensions, items, fill, old.displaced))


@builtin("VECTOR-PUSH", context=True)
def vector_push(ctx: BuiltinContext, new: object, vector: object) -> object:
    """(vector-push new vector): the index stored at, NIL if the vector is full."""
    contents = _contents(ctx, _require_vector(ctx, vector))
    fill = contents.fill_pointer
    if fill >= len(contents.items):
        return NIL
    check_element(vector.element_type, new)
    _set_contents(ctx, vector, (*contents.items[:fill], new, *contents.items[fill + 1:]),
                  fill + 1)
    return fill


@builtin("VECTOR-PUSH-EXTEND", context=True)
def vector_push_extend(ctx: BuiltinContext, new: object, vector: object,
                       extension: object = NIL) -> int:
    """(vector-push-extend new vector &optional extension): a full vector grows by `extension`
    elements, by default by its size (at least 1), as SBCL's does."""
    contents = _contents(ctx, _require_vector(ctx, vector))
    fill, items = contents.fill_pointer, contents.items
    check_element(vector.element_type, new)
    if fill >= len(items):
        if extension is NIL:
            extension = max(len(items), 1)
        elif type(extension) is not int or extension < 1:
            raise type_error(extension, "UNSIGNED-BYTE")
        items = items + (element_default(vector.element_type),) * extension
    _set_contents(ctx, vector, (*items[:fill], new, *items[fill + 1:]), fill + 1)
    return fill


@builtin("VECTOR-POP", context=True)
def vector_pop(ctx: BuiltinContext, vector: object) -> object:
    contents = _contents(ctx, _require_vector(ctx, vector))
    fill = contents.fill_pointer
    if fill == 0:
        raise LispError("SIMPLE-ERROR", "There is nothing left to pop.")
    _set_contents(ctx, vector, contents.items, fill - 1)
    return contents.items[fill - 1]


def extend_string(ctx: BuiltinContext, string: object, text: str) -> None:
    """Append `text` to a string with a fill pointer, as VECTOR-PUSH-EXTEND would."""
    if type(string) is not HeapArray or not string.is_string:
        raise LispError("TYPE-ERROR", "The value is not a string with a fill pointer.",
                        DATUM=string, EXPECTED_TYPE=cl_symbol("STRING"))
    for char in text:
        vector_push_extend(ctx, Char(ord(char)), string)


# --- adjusting ----------------------------------------------------------------------------------

@builtin("ADJUST-ARRAY", context=True)
def adjust_array(ctx: BuiltinContext, array: object, dimensions: object,
                 *keywords: object) -> object:
    """(adjust-array array dimensions &key element-type initial-element initial-contents
    fill-pointer displaced-to displaced-index-offset): an adjustable array is changed and
    returned; a simple one gives a new simple array."""
    options = parse_keywords(keywords, ("ELEMENT-TYPE", *_MAKE_ARRAY_KEYWORDS[1:]),
                             "ADJUST-ARRAY")
    old_dimensions, old_items, element_type = array_view(ctx, array)
    sizes = array_dimensions_of(dimensions)
    if len(sizes) != len(old_dimensions):
        raise LispError("SIMPLE-ERROR", f"The number of dimensions is not equal to the rank "
                                        f"of the array ({len(old_dimensions)}).")
    if options.get("DISPLACED-TO", NIL) is not NIL:
        items = _displaced_items(ctx, options["DISPLACED-TO"],
                                 options.get("DISPLACED-INDEX-OFFSET", 0), math.prod(sizes))
    elif "INITIAL-CONTENTS" in options:
        items = _flattened_contents(ctx, options["INITIAL-CONTENTS"], sizes)
    else:
        default = options.get("INITIAL-ELEMENT", element_default(element_type))
        items = _resized_items(old_dimensions, old_items, sizes, default)
    for item in items:
        check_element(element_type, item)
    fill = _adjusted_fill_pointer(ctx, array, options.get("FILL-POINTER", NIL), sizes)
    if type(array) is not HeapArray:
        return simple_array(sizes, items, element_type)
    displaced = None if options.get("DISPLACED-TO", NIL) is NIL \
        else (options["DISPLACED-TO"], options.get("DISPLACED-INDEX-OFFSET", 0))
    ctx.heap_set(array.location, ArrayContents(sizes, tuple(items), fill, displaced))
    return array


def _resized_items(old_dimensions: tuple[int, ...], old_items: Sequence[object],
                   sizes: tuple[int, ...], default: object) -> list[object]:
    """Each element whose subscripts are in both shapes keeps its place; the rest is new."""
    items = []
    for index in range(math.prod(sizes)):
        subscripts, rest = [], index
        for size in reversed(sizes):
            rest, subscript = divmod(rest, size)
            subscripts.append(subscript)
        subscripts.reverse()
        if all(s < old for s, old in zip(subscripts, old_dimensions, strict=True)):
            items.append(old_items[row_major_index(old_dimensions, subscripts)])
        else:
            items.append(default)
    return items


def _adjusted_fill_pointer(ctx: BuiltinContext, array: object, requested: object,
                           sizes: tuple[int, ...]) -> int | None:
    has_fill_pointer = type(array) is HeapArray and array.has_fill_pointer
    if requested is NIL:
        if not has_fill_pointer:
            return None
        fill = _contents(ctx, array).fill_pointer
        if fill > sizes[0]:
            raise LispError("SIMPLE-ERROR", f"The fill pointer, {fill}, is larger than the new "
                                            f"length of the vector ({sizes[0]}).")
        return fill
    if not has_fill_pointer:
        raise LispError("SIMPLE-ERROR", "Can't supply a fill pointer to ADJUST-ARRAY for an "
                                        "array without one.")
    return _initial_fill_pointer(requested, sizes)


# --- bit arrays ---------------------------------------------------------------------------------

def _require_bit_array(ctx: BuiltinContext, array: object) -> tuple:
    dimensions, items, element_type = array_view(ctx, array)
    if element_type is not BIT:
        raise type_error(array, "BIT-VECTOR" if len(dimensions) == 1 else "ARRAY")
    return dimensions, items


@builtin("BIT", context=True)
def bit(ctx: BuiltinContext, array: object, *subscripts: object) -> int:
    dimensions, items = _require_bit_array(ctx, array)
    return items[row_major_index(dimensions, subscripts)]


@builtin("SBIT", context=True)
def sbit(ctx: BuiltinContext, array: object, *subscripts: object) -> int:
    return bit(ctx, array, *subscripts)


_BIT_OPERATIONS = {
    "BIT-AND": lambda a, b: a & b, "BIT-IOR": lambda a, b: a | b,
    "BIT-XOR": lambda a, b: a ^ b, "BIT-EQV": lambda a, b: 1 - (a ^ b),
    "BIT-NAND": lambda a, b: 1 - (a & b), "BIT-NOR": lambda a, b: 1 - (a | b),
    "BIT-ANDC1": lambda a, b: (1 - a) & b, "BIT-ANDC2": lambda a, b: a & (1 - b),
    "BIT-ORC1": lambda a, b: (1 - a) | b, "BIT-ORC2": lambda a, b: a | (1 - b),
}


def _bit_result(ctx: BuiltinContext, array: object, result: object,
                dimensions: tuple[int, ...], items: list[int]) -> object:
    """A fresh bit array (result NIL), the first argument (T) or the given one, holding
    `items`; a simple one given is rebuilt."""
    if result is NIL:
        return simple_array(dimensions, items, BIT)
    target = array if result is T else result
    target_dimensions, _ = _require_bit_array(ctx, target)
    if target_dimensions != dimensions:
        raise LispError("SIMPLE-ERROR", "The bit arrays do not have the same dimensions.")
    if type(target) is HeapArray:
        old = _contents(ctx, target)
        ctx.heap_set(target.location, ArrayContents(dimensions, tuple(items),
                                                    old.fill_pointer, old.displaced))
        return target
    return simple_array(dimensions, items, BIT)


def _define_bit_operation(name: str, operation) -> None:
    def bit_operation(ctx: BuiltinContext, array1: object, array2: object,
                      result: object = NIL) -> object:
        dimensions, items1 = _require_bit_array(ctx, array1)
        dimensions2, items2 = _require_bit_array(ctx, array2)
        if dimensions != dimensions2:
            raise LispError("SIMPLE-ERROR", f"{name}: the bit arrays do not have the same "
                                            "dimensions.")
        items = [operation(a, b) for a, b in zip(items1, items2, strict=True)]
        return _bit_result(ctx, array1, result, dimensions, items)

    bit_operation.__name__ = name.lower().replace("-", "_")
    builtin(name, context=True)(bit_operation)


for _name, _operation in _BIT_OPERATIONS.items():
    _define_bit_operation(_name, _operation)


@builtin("BIT-NOT", context=True)
def bit_not(ctx: BuiltinContext, array: object, result: object = NIL) -> object:
    dimensions, items = _require_bit_array(ctx, array)
    return _bit_result(ctx, array, result, dimensions, [1 - item for item in items])


def resolved(heap_get, value: object) -> object:
    """`value` with each non-simple array in it, at any depth of conses and simple vectors,
    replaced by a simple copy (for printing); `value` itself when it holds none. `heap_get`
    reads the heap (a machine's `heap_get`)."""
    copies: dict[HeapArray, object] = {}

    def copy_of(array: HeapArray) -> object:
        if array not in copies:
            copies[array] = snapshot(heap_get, array)  # what an array inside itself shows
            copies[array] = with_copies(copies[array], copy_of)
        return copies[array]

    return with_copies(value, copy_of)


def array_type_of(ctx: BuiltinContext, array: object) -> object:
    """TYPE-OF of a bit vector, an array of rank other than 1 or a non-simple array, as
    SBCL's: (SIMPLE-BIT-VECTOR 3), (SIMPLE-ARRAY T (2 3)), (VECTOR T 3), ..."""
    dimensions, _, element_type = array_view(ctx, array)
    if type(array) is BitVector:
        return lisp_list([cl_symbol("SIMPLE-BIT-VECTOR"), dimensions[0]])
    if type(array) is LispArray:
        return lisp_list([cl_symbol("SIMPLE-ARRAY"), element_type, lisp_list(dimensions)])
    if array.rank != 1:
        return lisp_list([cl_symbol("ARRAY"), element_type, lisp_list(dimensions)])
    if element_type is BIT:
        return lisp_list([cl_symbol("BIT-VECTOR"), dimensions[0]])
    if element_type is BASE_CHAR:
        return lisp_list([cl_symbol("BASE-STRING"), dimensions[0]])
    return lisp_list([cl_symbol("VECTOR"), element_type, dimensions[0]])


def array_class_names(array: object) -> list[str]:
    """The built-in classes of a bit vector, an array of rank other than 1 or a non-simple
    array, most specific first (for method dispatch)."""
    if type(array) is BitVector:
        return ["SIMPLE-BIT-VECTOR", "BIT-VECTOR", "VECTOR", "SIMPLE-ARRAY", "ARRAY",
                "SEQUENCE"]
    if type(array) is LispArray:
        return ["SIMPLE-ARRAY", "ARRAY"]
    if array.rank != 1:
        return ["ARRAY"]
    if array.is_string:
        return ["STRING", "VECTOR", "ARRAY", "SEQUENCE"]
    if array.is_bit_vector:
        return ["BIT-VECTOR", "VECTOR", "ARRAY", "SEQUENCE"]
    return ["VECTOR", "ARRAY", "SEQUENCE"]


def call_with_copies(heap_get, function, args: tuple, error: HeapArgument) -> object:
    """Call `function` again with `args`, after it raised `error` for a non-simple array it
    does not take: with a simple copy of that array wherever it is in the arguments (in
    conses and simple vectors too), until it takes what it is given (each array is copied
    once, so the copies of one array are one object)."""
    copies: dict[HeapArray, object] = {}
    while True:
        datum = error.slots["DATUM"]
        if datum in copies:
            raise error
        copies[datum] = snapshot(heap_get, datum)
        try:
            return function(*(with_copies(arg, lambda array: copies.get(array, array))
                              for arg in args))
        except HeapArgument as again:
            error = again


def with_copies(value: object, copy_of: Callable[[HeapArray], object]) -> object:
    """`value` with each non-simple array in it, at any depth of conses and simple vectors,
    replaced by `copy_of(array)`; `value` itself when that changes nothing."""
    kind = type(value)
    if kind is HeapArray:
        return copy_of(value)
    if kind is Cons:
        cells, tail = [], value
        while type(tail) is Cons:
            cells.append(tail.car)
            tail = tail.cdr
        items = [with_copies(item, copy_of) for item in cells]
        new_tail = with_copies(tail, copy_of)
        unchanged = new_tail is tail and all(map(operator.is_, items, cells))
        return value if unchanged else lisp_list(items, new_tail)
    if kind is LispVector:
        items = [with_copies(item, copy_of) for item in value.items]
        return value if all(map(operator.is_, items, value.items)) else LispVector(items)
    return value
