"""Equality (EQ, EQL, EQUAL, EQUALP), test designators, and the built-in type specifiers.

EQ is EQL here: numbers and characters that are EQL are also EQ (SBCL agrees for fixnums,
single-floats and characters; for equal bignums, ratios and double-floats SBCL's EQ may be false).
Hash tables are EQUALP only when they are the same table (CL compares their contents).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction

from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    BitVector,
    Char,
    Complex,
    Cons,
    LispArray,
    LispVector,
    Package,
    Pathname,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    iter_list,
    lisp_list,
)
from cram_sfi.machine.builtins.arrays import is_array, is_vector, upgraded_element_type
from cram_sfi.machine.builtins.hash_tables import HashTable
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.numbers import (
    FIXNUM_LIMIT,
    NUMBER_TYPES_PYTHON,
    REAL_TYPES,
    number_equal,
    require_number,
)
from cram_sfi.machine.builtins.random_states import RandomState
from cram_sfi.machine.builtins.registry import LispError, builtin, type_error
from cram_sfi.machine.builtins.strings import (
    char_equal_fold,
    downcase,
    require_char,
    string_designator,
)
from cram_sfi.reader.readtable import Readtable

# --- equality -----------------------------------------------------------------------------------

def is_eql(a: object, b: object) -> bool:
    if a is b:
        return True
    kind = type(a)
    if kind is not type(b):
        return False
    if kind is float or kind is SingleFloat:
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    return (kind is int or kind is Fraction) and a == b \
        or kind is Complex and is_eql(a.real, b.real) and is_eql(a.imag, b.imag)


is_eq = is_eql


def is_equal(a: object, b: object) -> bool:
    """EQUAL: conses and strings by structure, everything else by EQL."""
    while True:
        if a is b:
            return True
        if isinstance(a, Cons):
            if not (isinstance(b, Cons) and is_equal(a.car, b.car)):
                return False
            a, b = a.cdr, b.cdr
            continue
        if type(a) is str:
            if type(b) is HeapArray and b.is_string:
                raise type_error(b, "SIMPLE-STRING")  # compared again with a simple copy
            return type(b) is str and a == b
        if type(a) is HeapArray and a.is_string and _is_string(b):
            raise type_error(a, "SIMPLE-STRING")
        if type(a) is Pathname:
            return type(b) is Pathname and all(
                is_equal(getattr(a, part), getattr(b, part)) for part in _PATHNAME_PARTS)
        return is_eql(a, b)


_PATHNAME_PARTS = ("host", "device", "directory", "name", "type", "version")


def is_equalp(a: object, b: object) -> bool:
    """EQUALP: numbers by =, characters and strings ignoring case, vectors element-wise."""
    while True:
        if a is b:
            return True
        if isinstance(a, Cons):
            if not (isinstance(b, Cons) and is_equalp(a.car, b.car)):
                return False
            a, b = a.cdr, b.cdr
            continue
        if isinstance(a, NUMBER_TYPES_PYTHON):
            return isinstance(b, NUMBER_TYPES_PYTHON) and number_equal(a, b)
        if type(a) is Char:
            return type(b) is Char and char_equal_fold(a) == char_equal_fold(b)
        if type(a) is str and type(b) is str:
            return len(a) == len(b) and _fold(a) == _fold(b)
        if type(a) is HeapArray or type(b) is HeapArray:
            # compared by contents: the machine calls EQUALP again with a simple copy
            raise type_error(a if type(a) is HeapArray else b, "SIMPLE-ARRAY")
        if _is_vector(a):
            return _is_vector(b) and _vectors_equalp(a, b)
        return is_eql(a, b)


def _fold(text: str) -> str:
    return "".join(map(downcase, text))


def _is_vector(value: object) -> bool:
    return type(value) is str or type(value) is LispVector


def _vector_items(vector: str | LispVector) -> tuple[object, ...]:
    if type(vector) is str:
        return tuple(Char(ord(char)) for char in vector)
    return vector.items


def _vectors_equalp(a: str | LispVector, b: str | LispVector) -> bool:
    items_a, items_b = _vector_items(a), _vector_items(b)
    return len(items_a) == len(items_b) and all(map(is_equalp, items_a, items_b))


@builtin("EQ")
def lisp_eq(a: object, b: object) -> object:
    return T if a is b or is_eql(a, b) else NIL


@builtin("EQL")
def lisp_eql(a: object, b: object) -> object:
    return T if is_eql(a, b) else NIL


@builtin("EQUAL")
def lisp_equal(a: object, b: object) -> object:
    return T if is_equal(a, b) else NIL


@builtin("EQUALP", context=True, pure=True)
def lisp_equalp(ctx, a: object, b: object) -> object:
    """Structures are EQUALP when of the same class with EQUALP slots (which live in the heap:
    see structures.comparable)."""
    from cram_sfi.machine.structures import comparable

    def heap_get(location: int) -> object:
        return ctx.heap_get(location)

    return T if is_equalp(comparable(heap_get, a), comparable(heap_get, b)) else NIL


@builtin("NOT")
def lisp_not(value: object) -> object:
    return T if value is NIL else NIL


@builtin("NULL")
def lisp_null(value: object) -> object:
    return T if value is NIL else NIL


@builtin("IDENTITY")
def identity(value: object) -> object:
    return value


# --- test designators ---------------------------------------------------------------------------

def _string_test(a: object, b: object) -> bool:
    return string_designator(a) == string_designator(b)


def _string_test_ignoring_case(a: object, b: object) -> bool:
    return _fold(string_designator(a)) == _fold(string_designator(b))


def _char_test(a: object, b: object) -> bool:
    return require_char(a) is require_char(b)


def _char_test_ignoring_case(a: object, b: object) -> bool:
    return char_equal_fold(require_char(a)) == char_equal_fold(require_char(b))


def _number_test(a: object, b: object) -> bool:
    return require_number(a) == require_number(b)


TEST_FUNCTIONS: dict[Symbol, Callable[[object, object], bool]] = {
    cl_symbol("EQ"): is_eq,
    cl_symbol("EQL"): is_eql,
    cl_symbol("EQUAL"): is_equal,
    cl_symbol("EQUALP"): is_equalp,
    cl_symbol("STRING="): _string_test,
    cl_symbol("CHAR="): _char_test,
    cl_symbol("STRING-EQUAL"): _string_test_ignoring_case,
    cl_symbol("CHAR-EQUAL"): _char_test_ignoring_case,
    cl_symbol("="): _number_test,
}


def test_function(designator: object, function_name: str) -> Callable[[object, object], bool]:
    """The two-argument test named by `designator` (NIL: EQL), a symbol or a function object
    carrying `lisp_function_name`; any other test is for the Lisp definition to handle."""
    if designator is NIL:
        return is_eql
    test = TEST_FUNCTIONS.get(getattr(designator, "lisp_function_name", designator))
    if test is None:
        raise LispError("SIMPLE-ERROR",
                        f"{function_name}: the native version only supports the tests EQ, "
                        "EQL, EQUAL, EQUALP, STRING=, STRING-EQUAL, CHAR=, CHAR-EQUAL and =, "
                        f"not {_describe(designator)}")
    return test


def _describe(value: object) -> str:
    return value.qualified_name() if isinstance(value, Symbol) else f"a {type(value).__name__}"


# --- type specifiers ----------------------------------------------------------------------------

def _is_list(value: object) -> bool:
    return value is NIL or isinstance(value, Cons)


def _is_standard_char(value: object) -> bool:
    return type(value) is Char and (31 < value.code < 127 or value.code == 10)


def _is_string(value: object) -> bool:
    return type(value) is str or (type(value) is HeapArray and value.is_string)


NUMBER_TYPES: dict[str, Callable[[object], bool]] = {
    "NUMBER": lambda value: isinstance(value, NUMBER_TYPES_PYTHON),
    "REAL": lambda value: isinstance(value, REAL_TYPES),
    "RATIONAL": lambda value: isinstance(value, (int, Fraction)),
    "INTEGER": lambda value: type(value) is int,
    "SIGNED-BYTE": lambda value: type(value) is int,
    "FIXNUM": lambda value: type(value) is int and -FIXNUM_LIMIT <= value < FIXNUM_LIMIT,
    "BIGNUM": lambda value: type(value) is int and not -FIXNUM_LIMIT <= value < FIXNUM_LIMIT,
    "UNSIGNED-BYTE": lambda value: type(value) is int and value >= 0,
    "BIT": lambda value: type(value) is int and 0 <= value <= 1,
    "RATIO": lambda value: type(value) is Fraction,
    "FLOAT": lambda value: isinstance(value, float),
    "SINGLE-FLOAT": lambda value: type(value) is SingleFloat,
    "SHORT-FLOAT": lambda value: type(value) is SingleFloat,
    "DOUBLE-FLOAT": lambda value: type(value) is float,
    "LONG-FLOAT": lambda value: type(value) is float,
    "COMPLEX": lambda value: type(value) is Complex,
    "RANDOM-STATE": lambda value: type(value) is RandomState,
    # SBCL's own integer types named by CL symbols
    "FLOAT-DIGITS": lambda value: type(value) is int and 0 <= value < 54,
    "FLOAT-RADIX": lambda value: value == 2 and type(value) is int,
    "ARRAY-RANK": lambda value: type(value) is int and 0 <= value < 129,
    "ARRAY-TOTAL-SIZE": lambda value: type(value) is int and 0 <= value < FIXNUM_LIMIT - 3,
    "CHAR-CODE": lambda value: type(value) is int and 0 <= value < 1114112,
}

ATOMIC_TYPES: dict[str, Callable[[object], bool]] = {
    "T": lambda value: True,
    "NIL": lambda value: False,
    "ATOM": lambda value: not isinstance(value, Cons),
    "LIST": _is_list,
    "CONS": lambda value: isinstance(value, Cons),
    "NULL": lambda value: value is NIL,
    "SYMBOL": lambda value: type(value) is Symbol,
    "KEYWORD": lambda value: type(value) is Symbol and value.is_keyword,
    "BOOLEAN": lambda value: value is T or value is NIL,
    **NUMBER_TYPES,
    "CHARACTER": lambda value: type(value) is Char,
    "BASE-CHAR": lambda value: type(value) is Char and value.code < 128,
    "STANDARD-CHAR": _is_standard_char,
    "STRING": _is_string,
    "SIMPLE-STRING": lambda value: type(value) is str,
    "VECTOR": is_vector,
    "ARRAY": is_array,
    "SIMPLE-ARRAY": lambda value: is_array(value) and type(value) is not HeapArray,
    "SIMPLE-VECTOR": lambda value: type(value) is LispVector,
    "BIT-VECTOR": lambda value: type(value) is BitVector or (type(value) is HeapArray
                                                             and value.is_bit_vector),
    "SIMPLE-BIT-VECTOR": lambda value: type(value) is BitVector,
    "SEQUENCE": lambda value: _is_list(value) or is_vector(value),
    "HASH-TABLE": lambda value: type(value) is HashTable,
    "PACKAGE": lambda value: type(value) is Package,
    "READTABLE": lambda value: type(value) is Readtable,
}

NUMERIC_RANGE_TYPES = ("INTEGER", "RATIONAL", "REAL", "FLOAT", "SINGLE-FLOAT", "DOUBLE-FLOAT",
                       "SHORT-FLOAT", "LONG-FLOAT")


def builtin_typep(value: object, type_spec: object) -> bool | None:
    """Whether `value` is of the built-in type `type_spec`; None when this module cannot tell
    (FUNCTION, SATISFIES, classes, conditions, user-defined types)."""
    if isinstance(type_spec, Symbol):
        if type_spec.package is not COMMON_LISP:
            return None
        check = ATOMIC_TYPES.get(type_spec.name)
        return None if check is None else check(value)
    if isinstance(type_spec, Cons) and isinstance(type_spec.car, Symbol) \
            and type_spec.car.package is COMMON_LISP:
        return _compound_typep(value, type_spec.car.name, list(iter_list(type_spec.cdr)))
    return None


def _compound_typep(value: object, head: str, arguments: list[object]) -> bool | None:
    if head == "OR":
        return _any_of(builtin_typep(value, each) for each in arguments)
    if head == "AND":
        return _all_of(builtin_typep(value, each) for each in arguments)
    if head == "NOT" and len(arguments) == 1:
        inner = builtin_typep(value, arguments[0])
        return None if inner is None else not inner
    if head == "MEMBER":
        return any(is_eql(value, each) for each in arguments)
    if head == "EQL" and len(arguments) == 1:
        return is_eql(value, arguments[0])
    if head == "CONS":
        return _cons_typep(value, arguments)
    if head in NUMBER_TYPE_HEADS:
        return _number_typep(value, head, arguments)
    if head in _ARRAY_TYPE_PARAMETERS:
        return _array_typep(value, head, arguments)
    return None


# (head element-type dimensions), (head size) or (head element-type size)
_ARRAY_TYPE_PARAMETERS = {"ARRAY": "element dimensions", "SIMPLE-ARRAY": "element dimensions",
                          "VECTOR": "element size", "SIMPLE-VECTOR": "size", "STRING": "size",
                          "SIMPLE-STRING": "size", "BIT-VECTOR": "size",
                          "SIMPLE-BIT-VECTOR": "size"}


def _array_typep(value: object, head: str, arguments: list[object]) -> bool | None:
    """Compound array types: (array element-type dimensions), (vector element-type size),
    (string size), ...; None for the size of an array that is not simple (it is in the heap)."""
    if not ATOMIC_TYPES[head](value):
        return False
    star = cl_symbol("*")
    parameters = _ARRAY_TYPE_PARAMETERS[head].split()
    given = dict(zip(parameters, arguments, strict=False))
    element = given.get("element", star)
    if element is not star and upgraded_element_type(element) != _element_type_of(value):
        return False
    shape = given.get("dimensions", star)
    if "size" in given and given["size"] is not star:
        shape = lisp_list([given["size"]])
    if shape is star:
        return True
    rank = value.rank if type(value) is HeapArray else len(_simple_dimensions(value))
    wanted = shape if type(shape) is int else len(list(iter_list(shape)))
    if rank != wanted:
        return False
    if type(shape) is int:
        return True
    if type(value) is HeapArray:
        return None
    return all(size is star or size == actual
               for size, actual in zip(iter_list(shape), _simple_dimensions(value), strict=True))


def _element_type_of(array: object) -> object:
    if type(array) is str:
        return cl_symbol("CHARACTER")
    if type(array) is BitVector:
        return cl_symbol("BIT")
    if type(array) is LispVector:
        return T
    return array.element_type


def _simple_dimensions(array: object) -> tuple[int, ...]:
    if type(array) is str:
        return (len(array),)
    if type(array) is LispArray:
        return array.dimensions
    return (len(array.items),)


def _any_of(answers) -> bool | None:
    unknown = False
    for answer in answers:
        if answer:
            return True
        unknown = unknown or answer is None
    return None if unknown else False


def _all_of(answers) -> bool | None:
    unknown = False
    for answer in answers:
        if answer is False:
            return False
        unknown = unknown or answer is None
    return None if unknown else True


def _cons_typep(value: object, arguments: list[object]) -> bool | None:
    if not isinstance(value, Cons):
        return False
    star = cl_symbol("*")
    parts = [builtin_typep(part, spec) if spec is not star else True
             for part, spec in zip((value.car, value.cdr), arguments, strict=False)]
    return _all_of(parts)


NUMBER_TYPE_HEADS = frozenset({*NUMERIC_RANGE_TYPES, "MOD", "SIGNED-BYTE", "UNSIGNED-BYTE",
                               "COMPLEX"})


def _number_typep(value: object, head: str, arguments: list[object]) -> bool | None:
    """(mod n), (signed-byte s), (unsigned-byte s), (complex part-type) and the ranges
    (integer low high), (float low high), ... with `*` or missing for no limit."""
    star = cl_symbol("*")
    size = arguments[0] if arguments else star
    if head == "MOD":
        return type(value) is int and 0 <= value < size
    if head == "SIGNED-BYTE":
        if type(value) is not int:
            return False
        return size is star or -(1 << (size - 1)) <= value < 1 << (size - 1)
    if head == "UNSIGNED-BYTE":
        return type(value) is int and 0 <= value and (size is star or value < 1 << size)
    if head == "COMPLEX":
        if type(value) is not Complex:
            return False
        return True if size is star else _all_of(builtin_typep(part, size)
                                                 for part in (value.real, value.imag))
    return _range_typep(value, head, arguments)


def _range_typep(value: object, head: str, bounds: list[object]) -> bool | None:
    if not ATOMIC_TYPES[head](value):
        return False
    low, high = (bounds + [cl_symbol("*")] * 2)[:2]
    return _at_least(value, low) and _below(value, high)


def _at_least(value: object, bound: object) -> bool:
    if bound is cl_symbol("*"):
        return True
    if isinstance(bound, Cons):
        return value > bound.car
    return value >= bound


def _below(value: object, bound: object) -> bool:
    if bound is cl_symbol("*"):
        return True
    if isinstance(bound, Cons):
        return value < bound.car
    return value <= bound

