"""Fingerprints of the live part of a state (DESIGN.md decision 6).

A fingerprint is a canonical serialisation of what the rest of the execution can still reach:
the next node, the value being delivered, the environment, the continuation, dynamic bindings,
handler clusters, the current call site, the heap cells reachable from all of these plus the
global variables, the histories of reachable conditions (for findings), and the path condition
projected onto the symbolic variables reachable from the rest.

Objects with identity (conses, frames, closures, conditions, designators, heap locations,
symbolic variables) are numbered in the order the traversal first meets them, so two states
that differ only in the names chosen for fresh cells and symbols, or in what is dead, have
equal fingerprints. Fingerprints are tuples: a cache hit is decided by equality, so a hash
collision can never prune a path.
"""

from __future__ import annotations

import re
from fractions import Fraction
from functools import partial

import immutables

from cram_sfi.lisp.data import Char, Cons, LispVector, Symbol
from cram_sfi.machine.nodes import Node
from cram_sfi.machine.state import State
from cram_sfi.machine.values import Location
from cram_sfi.solver import _slice
from cram_sfi.solver.terms import Sym

_ATOMIC = (int, float, Fraction, str, bool, Char, type(None))
_VARIABLE = re.compile(r"[^\s()]+![0-9]+")


class _Canonicaliser:
    def __init__(self, state: State):
        self.state = state
        self.tokens: list = []
        self.numbers: dict[int, int] = {}
        self.keep_alive: list = []      # ids are only unique while the objects live
        self.variables: dict[str, int] = {}
        self.pending: list = []

    def fingerprint(self) -> tuple:
        state = self.state
        self.push(state.node is None, state.site, state.env, state.kont, state.dyn,
                  state.handlers)
        if state.node is None:
            self.push(state.value, state.mv)
        else:
            self.push(state.node)
        self.push(*_global_cells(state.heap))
        self.run()
        self.tokens.append("|path")
        self.tokens.extend(self.path_tokens())
        return tuple(self.tokens)

    # -- traversal (iterative: continuations and lists can be long) ---------------------------

    def push(self, *items: object) -> None:
        self.pending.extend(reversed(items))

    def run(self) -> None:
        pending, tokens = self.pending, self.tokens
        while pending:
            item = pending.pop()
            if isinstance(item, _ATOMIC) and type(item) is not Location:
                tokens.append(item)
            elif type(item) is Symbol:
                tokens.append(item)
            else:
                self.visit(item)

    def first_visit(self, item: object) -> bool:
        """Number `item` on its first visit (True) or emit a reference to it (False)."""
        key = id(item)
        number = self.numbers.get(key)
        if number is not None:
            self.tokens.append(("ref", number))
            return False
        self.numbers[key] = len(self.numbers)
        self.keep_alive.append(item)
        return True

    def visit(self, item: object) -> None:
        kind = type(item)
        if kind is tuple:
            self.tokens.append(("tuple", len(item)))
            self.push(*item)
        elif kind is Location:
            if self.first_visit(item):
                self.tokens.append("cell")
                self.push(self.state.heap.get(item))
        elif kind is Sym:
            self.tokens.append(("sym", item.sort, self.renamed(item)))
        elif kind is Cons:
            if self.first_visit(item):
                self.tokens.append("cons")
                self.push(item.car, item.cdr)
        elif isinstance(item, Node) or kind.__name__ in _BY_IDENTITY:
            self.tokens.append(("id", id(item)))   # code and native functions never change
        elif kind is immutables.Map:
            self.visit_map(item)
        elif kind is partial:
            self.tokens.append(("partial", id(item.func)))
            self.push(item.args)
        else:
            self.visit_object(item)

    def visit_map(self, item: immutables.Map) -> None:
        entries = sorted(item.items(), key=lambda pair: _sort_key(pair[0]))
        self.tokens.append(("map", len(entries)))
        for key, value in entries:
            self.push(key, value)

    def visit_object(self, item: object) -> None:
        if not self.first_visit(item):
            return
        kind = type(item)
        self.tokens.append(kind.__name__)
        if kind.__name__ == "ConditionObject":
            self.push(_sorted_slots(item.slots), self.state.histories.get(item))
            self.tokens.append(("class", id(item.cls)))
        elif kind.__name__ == "HashContents":
            self.push(tuple(sorted(item.entries.values(), key=lambda entry: entry[0])))
        elif kind is LispVector:
            self.push(item.items)
        else:
            self.push(*(getattr(item, name) for name in _fields(kind)))

    # -- symbolic variables and the path condition ----------------------------------------------

    def renamed(self, value: Sym) -> str:
        text = value.term.sexpr() if len(value.variables) != 1 or value.name == "" \
            else value.name
        return _VARIABLE.sub(lambda found: self.variable(found.group(0)), text)

    def variable(self, name: str) -> str:
        number = self.variables.get(name)
        if number is None:
            number = self.variables[name] = len(self.variables)
        return f"v{number}"

    def path_tokens(self) -> list:
        live = frozenset(self.variables)
        tokens = []
        for constraint in reversed(_slice(self.state.path, live)):
            atom = constraint.atom
            if atom is not None:
                tokens.append((atom.op, self.variable(atom.variable), atom.constant))
            else:
                tokens.append(_VARIABLE.sub(lambda found: self.variable(found.group(0)),
                                            constraint.term.sexpr()))
        return tokens


_BY_IDENTITY = frozenset({"NativeFunction", "Primitive", "Builtin", "LambdaInfo",
                          "ConditionClass", "Scope", "Package", "function",
                          "builtin_function_or_method", "method", "Image"})


def _fields(kind: type) -> list[str]:
    names: list[str] = []
    for cls in kind.__mro__:
        slots = getattr(cls, "__slots__", ())
        names.extend(name for name in ((slots,) if isinstance(slots, str) else slots)
                     if name != "__weakref__")
    return names


def _sorted_slots(slots: dict) -> tuple:
    return tuple(item for key in sorted(slots, key=_sort_key) for item in (key, slots[key]))


def _sort_key(key: object) -> tuple:
    if type(key) is Symbol:
        return (0, key.package.name if key.package else "", key.name)
    return (1, repr(key))


def _global_cells(heap: immutables.Map) -> list:
    """Global variable values and symbol plists: any code may read them."""
    cells = [(key, value) for key, value in heap.items() if type(key) is not Location]
    cells.sort(key=lambda cell: _sort_key(cell[0]))
    return [item for cell in cells for item in cell]


def fingerprint(state: State) -> tuple:
    return _Canonicaliser(state).fingerprint()

