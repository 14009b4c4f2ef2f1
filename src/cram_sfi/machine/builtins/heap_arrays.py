"""Arrays that are not simple: adjustable, with a fill pointer, or displaced.

Such an array may be shared and changed in place (`vector-push-extend` on a buffer that several
functions hold), so it cannot be an immutable value like a simple vector. A `HeapArray` is a
handle naming a heap location, as a hash table is; the location holds an immutable
`ArrayContents`, so a forked machine state sees its own contents. What never changes (the
element type, the rank, whether there is a fill pointer) is kept in the handle, so type tests
need no heap.

Builtins that only read a sequence need not know these arrays: `registry.type_error` of a
`HeapArray` raises `HeapArgument`, and the machine calls the builtin again with each heap array
replaced by `snapshot`, a simple array of its active elements.
"""

from __future__ import annotations

from dataclasses import dataclass

from cram_sfi.lisp.data import BitVector, Char, LispArray, LispVector, Symbol, cl_symbol

CHARACTER = cl_symbol("CHARACTER")
BASE_CHAR = cl_symbol("BASE-CHAR")
BIT = cl_symbol("BIT")


@dataclass(frozen=True, slots=True)
class HeapArray:
    """A non-simple array: where its contents are, and what it holds (an upgraded element
    type), its rank, whether it has a fill pointer."""

    location: int
    element_type: object
    rank: int
    has_fill_pointer: bool

    @property
    def is_string(self) -> bool:
        return self.rank == 1 and self.element_type in (CHARACTER, BASE_CHAR)

    @property
    def is_bit_vector(self) -> bool:
        return self.rank == 1 and self.element_type is BIT

    def lisp_print(self, escape: bool) -> str:
        return f"#<{type_name(self)} {{{self.location:X}}}>"


@dataclass(frozen=True, slots=True)
class ArrayContents:
    """dimensions: a tuple of sizes; items: every element in row-major order; fill_pointer: the
    active length of a vector with one, else None; displaced: (target, offset) or None."""

    dimensions: tuple[int, ...]
    items: tuple[object, ...]
    fill_pointer: int | None = None
    displaced: tuple[object, int] | None = None

    def active_items(self) -> tuple[object, ...]:
        if self.fill_pointer is None:
            return self.items
        return self.items[:self.fill_pointer]


def type_name(array: HeapArray) -> str:
    if array.is_string:
        return "(VECTOR CHARACTER)"
    if array.is_bit_vector:
        return "BIT-VECTOR"
    kind = "VECTOR" if array.rank == 1 else "ARRAY"
    element = array.element_type
    return f"({kind} {element.name if isinstance(element, Symbol) else 'T'})"


def simple_copy(array: HeapArray, contents: ArrayContents) -> object:
    """A simple array equal to `array` as a reader sees it: its active elements, of its kind."""
    items = contents.active_items()
    if array.rank != 1:
        return LispArray(contents.dimensions, items, array.element_type)
    if array.is_string:
        return "".join(item.char for item in items)
    if array.is_bit_vector:
        return BitVector(items)
    return LispVector(items)


def snapshot(heap_get, array: HeapArray) -> object:
    """`simple_copy` of the array's current contents (`heap_get`: the machine's heap reader)."""
    return simple_copy(array, heap_get(array.location))


def element_default(element_type: object) -> object:
    """What MAKE-ARRAY fills an array with when no initial element is given (as SBCL does)."""
    return Char(0) if element_type in (CHARACTER, BASE_CHAR) else 0
