"""Lazy initialisation: a value of unknown shape takes one when an operation first needs it.

An unknown function's result, an assumed global, a property nothing is known of: each is an
opaque symbolic object, which can be anything. When such a value reaches an operation that
must look inside it (generalised symbolic execution, Khurshid, Pasareanu and Visser, TACAS
2003), the path forks over the shapes that operation tells apart, and the operation runs again
on each:

- a list (`car`, `mapcar`, `endp`, ...): NIL, or a cons of two fresh unknown values;
- a cons: a cons of two fresh unknown values;
- a sequence: NIL or a cons, as for a list;
- a number (`+`, `<`, `atan`, ...): a fresh real; an integer (`nth`, `ash`, ...): a fresh
  integer;
- a function (`funcall`): a function nobody defined (any result, like an unknown function);
- a hash table (`gethash`, ...): a table whose entries are unknown (builtins/hash_tables.py).

Which shape an argument needs is what SBCL declares for it (argument_shapes.txt, recorded
from SBCL by tools/record-argument-shapes.lisp); a builtin that finds an unknown value where it
needs a value of some type asks for that shape (`registry.type_error`). The operation is
assumed to get a value of the type it needs, as for an assumed designator: taking the value to
be of another type would make every use of an unknown result a false TYPE-ERROR. Only a shape
the path already rules out (the value is known to be NIL, or of another type) is not taken;
if none is left, the operation signals its TYPE-ERROR.

A shape is a per-path fact in the heap (under `SHAPES`, by the variable's name), so forked
states keep their own and the same value has the same shape on the rest of its path. The path
condition records the choice (NIL or not, the type predicates asked of the value), so tests
made before and after agree. Lazily made structure is bounded: a value made inside a shape
has a depth one more than its container, and a shape deeper than `MAX_DEPTH` ends the path as
incomplete, saying where; so does the rest of a lazily made list after `MAX_LENGTH` elements.
The length bound is small because a walk down an unknown list forks at every element and
the paths multiply (2^n for `find` with a `:key`): the state cache does not merge them, since
the list's first cons stays reachable from the walk's own variables.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from fractions import Fraction
from importlib import resources

import immutables
import z3

from cram_sfi.lisp.data import NIL, Cons, cl_symbol, substituted
from cram_sfi.machine.nodes import Node
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import LITERALS, TRUTHY, TYPE_PREDICATES, Sym

MAX_DEPTH = 8     # lazily made structure nested deeper ends the path as incomplete
MAX_LENGTH = 4    # so does a lazily made list longer than this (see the docstring)


class NeedsShape(Exception):
    """Raised where an operation needs `value` (an opaque object) to be of `shape_class`
    ("LIST", "CONS", "SEQUENCE", "NUMBER", "INTEGER" or "FUNCTION"); `operation` names it.
    `length` is how long a lazily made list may grow for it: an operation that knows how many
    elements it needs (a destructuring pattern) walks no further, so MAX_LENGTH, the bound of
    open-ended walks, is not its bound."""

    def __init__(self, value: Sym, shape_class: str, operation: str = "",
                 cases: tuple = (), length: int = MAX_LENGTH):
        super().__init__(f"{operation}: an unknown value needs the shape of a {shape_class}")
        self.value = value
        self.shape_class = shape_class
        self.operation = operation
        self.cases = cases or _CASES[shape_class]  # "INSTANCE": given by the dispatch
        self.length = max(length, MAX_LENGTH)


@dataclass(frozen=True, slots=True)
class Shape:
    value: object  # NIL, a Cons, a numeric Sym, a function value; None: no shape yet
    depth: int     # how deep in lazily made structure: 0 outside any shape
    position: int = 0  # for the rest of a lazily made list: how many conses precede it


class _ShapesKey:
    """The heap key of the table of shapes (variable name -> Shape)."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "SHAPES"


SHAPES = _ShapesKey()


class _TailsKey:
    """The heap key of the count of `tails_taken`."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "TAILS"


TAILS = _TailsKey()
_NO_SHAPES: immutables.Map = immutables.Map()


def shaped(heap: immutables.Map, value: object) -> object:
    """`value` as this path knows it: the shape of an opaque value that has one, else itself."""
    if type(value) is Sym and value.fresh:
        table = heap.get(SHAPES)
        if table is not None:
            known = table.get(value.name)
            if known is not None and known.value is not None:
                return known.value
    return value


def shaped_arguments(heap: immutables.Map, args: tuple) -> tuple:
    """The arguments of a call as this path knows them (see `shaped`)."""
    if SHAPES not in heap:
        return args
    return tuple(shaped(heap, arg) for arg in args)


def shaped_deeply(heap: immutables.Map, value: object) -> object:
    """`value` with every shaped opaque value inside its conses replaced by its shape (for an
    operation that met a shaped value inside a structure it was given). Conses that hold no
    shaped value are kept, so is the identity of a list that holds none."""
    return substituted(value, lambda part: shaped(heap, part))


def shape_of_variable(heap: immutables.Map, name: str) -> tuple | None:
    """For the state cache, what a live variable is as far as its shape goes: its shape and
    depth. Not its position in a list: a loop down a lazily made list then meets its own
    earlier state (see `tails_taken`)."""
    known = heap.get(SHAPES, _NO_SHAPES).get(name)
    if known is None or (known.value is None and not known.depth):
        return None
    return (known.value, known.depth)


# -- which shape an argument needs ----------------------------------------------------------

@functools.cache
def _argument_shapes() -> dict[str, tuple[tuple[str, ...], str | None]]:
    """Function name -> (shapes of its positional arguments, shape of its &rest ones)."""
    table: dict[str, tuple[tuple[str, ...], str | None]] = {}
    text = resources.files("cram_sfi.machine.builtins").joinpath("argument_shapes.txt")
    for line in text.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith(";"):
            continue
        name, *shapes = line.split()
        rest = None
        if "&REST" in shapes:
            index = shapes.index("&REST")
            shapes, rest = shapes[:index], shapes[index + 1]
        table[name] = (tuple(shapes), rest)
    return table


def needed_shape(function_name: str, position: int) -> str | None:
    """The shape class the standard function needs at argument `position` (None: any value,
    or a function SBCL declares nothing of)."""
    known = _argument_shapes().get(function_name)
    if known is None:
        return None
    positional, rest = known
    shape = positional[position] if position < len(positional) else rest
    return None if shape in (None, "T") else shape


# -- taking a shape --------------------------------------------------------------------------

_LIST_SHAPES = ("NIL", "CONS")
_CASES = {"LIST": _LIST_SHAPES, "NULL": ("NIL",), "SEQUENCE": _LIST_SHAPES, "CONS": ("CONS",),
          "NUMBER": ("REAL",), "INTEGER": ("INTEGER",), "FUNCTION": ("FUNCTION",),
          "HASH-TABLE": ("HASH-TABLE",)}


_INTEGER_TYPES = frozenset({"INTEGER", "UNSIGNED-BYTE", "FIXNUM", "BIT", "SIGNED-BYTE",
                            "INDEX", "ARRAY-INDEX"})
_NUMBER_TYPES = frozenset({"NUMBER", "REAL", "FLOAT", "RATIONAL", "DOUBLE-FLOAT",
                           "SINGLE-FLOAT", "SHORT-FLOAT", "LONG-FLOAT", "RATIO"})


def shape_class_of_type(type_name: str) -> str | None:
    """The shape a value of type `type_name` (as a builtin's TYPE-ERROR names it: "LIST",
    "(UNSIGNED-BYTE 4)", ...) takes, None where no shape is made for it (strings, symbols...)."""
    head = type_name.strip("()").split()[0] if type_name.strip("()") else type_name
    if head in _CASES:
        return head
    if head in _INTEGER_TYPES:
        return "INTEGER"
    if head in _NUMBER_TYPES:
        return "NUMBER"
    return None


def make_shape(m, value: Sym, case: str, place: Shape) -> tuple[object, dict[str, Shape]]:
    """A new shape for `value` (which is at `place`) of the given case, and the places of the
    values made in it: an element is one level deeper than its list, the rest of the list is
    at the list's own level, one position further."""
    label = _label(value)
    if case == "NIL":
        return NIL, {}
    if case == "CONS":
        first, rest = m.fresh("object", f"{label}.car"), m.fresh("object", f"{label}.cdr")
        return Cons(first, rest), {first.name: Shape(None, place.depth + 1),
                                   rest.name: Shape(None, place.depth, place.position + 1)}
    if case == "REAL":
        return m.fresh("real", f"{label}.number"), {}
    if case == "INTEGER":
        return m.fresh("int", f"{label}.integer"), {}
    if case == "FUNCTION":
        return m.image.unknown_function_value(label), {}
    if case == "HASH-TABLE":
        from cram_sfi.machine.builtins.hash_tables import OPEN_CONTENTS, HashTable

        return HashTable(m.allocate(OPEN_CONTENTS), cl_symbol("EQUAL")), {}
    if type(case) is tuple:  # ("INSTANCE", a class or None)
        from cram_sfi.machine.clos import Instance, unknown_subclass

        cls = unknown_subclass(m.image, case[1])
        return Instance(cls, m.allocate(immutables.Map())), {}
    raise ValueError(case)


def _label(value: Sym) -> str:
    """The value's name without the numbers that make it unique (`PROPS!3.cdr!7` ->
    `PROPS`): fresh values made from it are numbered anew."""
    return _REST_OF_LIST.sub("", _NUMBERING.sub("", value.name))


_NUMBERING = re.compile(r"![0-9]+")
_REST_OF_LIST = re.compile(r"(\.cdr)+$")  # the rest of L's rest is named as L's rest


_SAMPLES = {"NIL": NIL, "CONS": Cons(NIL, NIL), "REAL": 0.5, "INTEGER": 1}


def shape_constraint(value: Sym, case: str, shape: object, involved: bool) -> Sym:
    """'`value` has this shape', for the path condition. The value's truth always (an `if` on
    the value itself reads it); when the path already says something of the value
    (`involved`), also the type predicates asked so far and its equality with the literals
    it was compared with."""
    term = value.term
    clauses = [z3.Not(TRUTHY(term)) if case == "NIL" else TRUTHY(term)]
    variables = set(value.variables)
    if involved:
        sample = _SAMPLES.get(case, shape) if type(case) is str else shape
        for predicate, test in TYPE_PREDICATES.values():
            clauses.append(predicate(term) if test(sample) else z3.Not(predicate(term)))
        for literal, literal_value in LITERALS.values():
            if case in ("REAL", "INTEGER") and _is_number(literal_value):
                clauses.append(z3.Implies(term == literal, _eql_number(shape, literal_value)))
                variables |= shape.variables
            elif case != "NIL":
                clauses.append(term != literal)
    condition = clauses[0] if len(clauses) == 1 else z3.And(*clauses)
    return Sym(condition, "bool", frozenset(variables))


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _eql_number(shape: Sym, number: int | float) -> z3.BoolRef:
    """'The numeric shape is eql to `number`': an integer shape only to an integer, a real
    one (a float) only to a float, as EQL compares types too."""
    if (shape.sort == "int") != isinstance(number, int):
        return z3.BoolVal(False)
    return shape.term == (z3.IntVal(number) if shape.sort == "int"
                          else z3.RealVal(Fraction(number)))


def with_shape(heap: immutables.Map, value: Sym, shape: object, place: Shape,
               inner: dict[str, Shape]) -> immutables.Map:
    table = heap.get(SHAPES, _NO_SHAPES).mutate()
    table[value.name] = Shape(shape, place.depth, place.position)
    for name, inner_place in inner.items():
        table[name] = inner_place
    if type(shape) is Cons and place.position:
        heap = heap.set(TAILS, heap.get(TAILS, 0) + 1)
    return heap.set(SHAPES, table.finish())


def tails_taken(heap: immutables.Map) -> int:
    """How often this path took a lazily made list's rest to be a cons: a loop whose every
    round takes one more walks a list, which is finite, and is no run that never ends."""
    return heap.get(TAILS, 0)


def place_of(heap: immutables.Map, value: Sym) -> Shape:
    return heap.get(SHAPES, _NO_SHAPES).get(value.name) or _OUTSIDE


_OUTSIDE = Shape(None, 0)


def take_shape(m, need: NeedsShape, retry, heap: immutables.Map) -> None:
    """Fork over the shapes `need.value` may take, each successor running `retry` again (a
    node) with the heap it had before the operation (`heap`: the operation may have changed
    the registers' heap before it found the value)."""
    value = need.value
    place = place_of(heap, value)
    operation = need.operation or "an operation"
    if place.depth >= MAX_DEPTH:
        raise IncompletePath(f"{operation} needs the shape of a value {place.depth} levels "
                             f"deep in lazily made structure (the bound is {MAX_DEPTH})")
    if place.position > need.length:
        raise IncompletePath(f"{operation} needs the rest of a lazily made list after "
                             f"{place.position} elements (the bound is {need.length})")
    involved = value.name in m.path.domains or value.name in m.path.complex_variables
    successors = []
    for case in need.cases:
        m.heap = heap
        shape, inner = make_shape(m, value, case, place)
        condition = shape_constraint(value, case, shape, involved)
        if involved and not m.solver.feasible(m.path, condition):
            continue
        successors.append(m.snapshot(node=retry, path=m.path.add(condition),
                                     heap=with_shape(m.heap, value, shape, place, inner)))
    if not successors:  # the path knows the value is of another type
        from cram_sfi.machine.builtins.registry import plain_type_error

        raise plain_type_error(value, need.shape_class)
    m.fork_outcomes(successors)


class CallAgain(Node):
    """Calls a builtin again, once the value of unknown shape it met has taken one."""

    __slots__ = ("builtin", "args")

    def __init__(self, builtin, args: tuple):
        self.builtin = builtin
        self.args = args
        self.form = None

    def eval(self, m) -> None:
        m.call_builtin(self.builtin, self.args)

