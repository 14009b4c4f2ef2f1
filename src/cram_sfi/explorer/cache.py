"""Fingerprints of the live part of a state (DESIGN.md decision 6).

A fingerprint is a canonical form of what the rest of the execution can still reach: the next
node, the value being delivered, the environment, the continuation, dynamic bindings, handler
clusters, the heap cells reachable from all of these plus the global
variables, the histories of reachable conditions (they decide findings), and the path
condition projected onto the symbolic variables still reachable.

Immutable structure (frames, environments, closures, conses) is described by its shape: a
small integer interned per distinct structure, memoised per object, so the parts a state shares
with the states before it (most of its continuation) cost nothing to describe again. What has
identity or changes, heap cells (`Location`), symbolic variables and conditions, is numbered in
the order the description first meets it, so states that differ only in the names of fresh
cells and symbols, or in what is dead, get equal fingerprints. Structures with the same shape
and contents are taken as interchangeable: `eq` on two equal but distinct lists is the one
thing this cannot tell apart (plan code does not compare lists with `eq`).

Fingerprints are tuples of integers and atoms; a cache hit is decided by equality of the whole
fingerprint, so a hash collision can never prune a path.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable
from fractions import Fraction
from functools import partial

import immutables

from cram_sfi.lisp.data import Char, Cons, LispVector, Span, Symbol
from cram_sfi.machine.nodes import Apply, Node, SummaryFrame, TagbodyFrame
from cram_sfi.machine.shapes import CallAgain, shape_of_variable
from cram_sfi.machine.state import State
from cram_sfi.machine.values import Closure, ConditionObject, Location
from cram_sfi.model.assumed_designators import designator_of_variable
from cram_sfi.model.designators import Links, chain_view
from cram_sfi.solver import _slice
from cram_sfi.solver.terms import Sym

_VARIABLE = re.compile(r"[^\s()|]+![0-9]+")
_VARIABLE_SPLIT = re.compile(r"([^\s()|]+![0-9]+)")
_BY_IDENTITY = frozenset({"Builtin", "LambdaInfo",
                          "ConditionClass", "StandardClass", "StructureClass", "BuiltInClass",
                          "Method", "GenericFunction", "Scope", "Package", "function",
                          "builtin_function_or_method", "method", "Image", "Halt"})
_CALLS_AGAIN = frozenset({CallAgain, Apply})
_ATOM_TYPES = (int, float, str, bool, type(None), Symbol, Span, Fraction, Char)
# Leaves worth remembering by identity: symbolic values (printing their term is costly) and
# objects as lasting as the program (memoising passing numbers and strings would keep them all)
_LASTING_LEAVES = frozenset({Sym, Symbol, bool, type(None)})


class Fingerprinter:
    """Makes fingerprints for the states of one exploration (it keeps its memo across them)."""

    def __init__(self, baseline_globals: immutables.Map, image=None):
        self.shapes: dict[tuple, int] = {}          # structure -> its number
        self.memo: dict[int, tuple] = {}            # id(object) -> (object, shape, free)
        self.fields: dict[type, Callable[[object], tuple]] = {}  # type -> its slots' reader
        # (id(condition), id(history)) -> (condition, history, contents): keeps both alive
        self.conditions: dict[tuple[int, int], tuple] = {}
        self.constraint_texts: dict[int, tuple] = {}  # id(constraint) -> (it, its segments)
        self.tuples: dict[tuple, tuple] = {}  # ids of the parts -> the tuple (see `lasting`)
        self.atoms: dict[type, dict] = {}  # type -> atom -> its leaf description
        self.globals_parts: dict[int, tuple] = {}  # id(globals) -> (them, `globals_changed`)
        self.free_shape = self.intern(("free",))
        self.baseline = baseline_globals
        self.image = image
        self.inert_globals = self._inert_globals(baseline_globals)

    # -- the fingerprint of a state ------------------------------------------------------------

    def fingerprint(self, state: State) -> tuple:
        value_part = (state.value, state.mv) if state.node is None else (state.node,)
        # The call site is left out: the next call of the analysed code replaces it before
        # anything is signalled there, so states that differ only in it have one future.
        root = (state.node is None, state.env, state.kont, state.dyn, state.handlers,
                value_part, self.globals_changed(state.globals))
        try:
            shape, free = self.shape_of(root)
            return (shape, *self.describe_free(state, list(free)))
        except _Cycle:
            return ("not cached", id(state), state)  # unique: this state is explored

    def call_key(self, state: State, closure: object, args: tuple) -> tuple | None:
        """The fingerprint of what a call in `state` can read (summaries.py): the function,
        its arguments, the dynamic bindings and the changed global variables, with the heap
        cells and the path condition they reach; None when it cannot be described."""
        root = ("call", closure, args, state.dyn, self.globals_changed(state.globals))
        try:
            shape, free = self.shape_of(root)
            return (shape, *self.describe_free(state, list(free)))
        except _Cycle:
            return None

    def globals_changed(self, globals_: immutables.Map) -> tuple:
        """The global cells that may differ from the baseline, as one tuple per map (states
        share their globals for long stretches, so its shape is made once)."""
        known = self.globals_parts.get(id(globals_))
        if known is None:
            changed = tuple(
                item for key, value in sorted(globals_.items(), key=_cell_order)
                if not (key in self.inert_globals and self.baseline.get(key) is value)
                for item in (key, value))
            known = self.globals_parts[id(globals_)] = (globals_, changed)
        return known[1]

    def describe_free(self, state: State, free: list) -> tuple:
        """What the numbered objects are: cell contents, conditions' histories, variables;
        then the path condition over the variables, all in terms of their numbers."""
        index = {_identity(item): position for position, item in enumerate(free)}
        parts: list = []
        variables: dict[str, int] = {}
        chains: dict[object, list[tuple[int, int]]] = {}
        position = 0
        while position < len(free):
            item = free[position]
            if type(item) is Location:
                contents = self.cell_contents(state.heap, item, position, chains)
            elif type(item) is ConditionObject:
                contents = self.condition_contents(item, state.histories.get(item))
            else:  # a symbolic variable: its number is its name
                variables[item[1]] = position
                known = designator_of_variable(state.heap, item[1])
                shape = shape_of_variable(state.heap, item[1])
                if known is None and shape is None:
                    parts.append(("var", position))
                    position += 1
                    continue
                # live exactly as long as the variable
                contents = known if shape is None else (known, *shape)
            shape, inner = self.shape_of(contents)
            wiring = []
            for other in inner:
                key = _identity(other)
                if key not in index:
                    index[key] = len(free)
                    free.append(other)
                wiring.append(index[key])
            parts.append((shape, tuple(wiring)))
            position += 1
        parts.append(_chain_orders(chains))
        parts.append(self.path_part(state, variables))
        return tuple(parts)

    def path_part(self, state: State, variables: dict[str, int]) -> tuple:
        live = frozenset(variables)
        rendered = []
        for constraint in reversed(_slice(state.path, live)):
            atom = constraint.atom
            if atom is not None:
                rendered.append((atom.op, _renamed(atom.variable, variables), atom.constant))
            else:
                segments = self.segments_of(constraint)
                rendered.append("".join(
                    _renamed(segment, variables) if index % 2 else segment
                    for index, segment in enumerate(segments)))
        return tuple(rendered)

    def segments_of(self, constraint: object) -> list[str]:
        """A constraint's text split into text and variable names (text first, then
        alternating): printing z3 terms is costly and the same constraints recur."""
        known = self.constraint_texts.get(id(constraint))
        if known is None:
            segments = _VARIABLE_SPLIT.split(constraint.term.sexpr())
            known = self.constraint_texts[id(constraint)] = (constraint, segments)
        return known[1]

    def cell_contents(self, heap: immutables.Map, location: Location, number: int,
                      chains: dict[object, list[tuple[int, int]]]) -> object:
        """What a heap cell holds; for a designator's links, what can still be observed of
        its chain (the order of the chain's numbered members is added by `_chain_orders`)."""
        value = heap.get(location)
        if type(value) is Links:
            observed = self.image is None or self.image.chain_history_observed
            view = chain_view(heap, location, observed)
            if view is not None:
                if view.chain is not None:
                    chains.setdefault(view.chain, []).append((view.position, number))
                return self.lasting(view.observed)
        return value

    def lasting(self, parts: tuple) -> tuple:
        """One tuple for all equal tuples of these parts (compared by identity), so that its
        shape is made once."""
        key = tuple(map(id, parts))
        known = self.tuples.get(key)
        if known is None:
            known = self.tuples[key] = parts
        return known

    def condition_contents(self, condition: ConditionObject, history: object) -> tuple:
        """A condition's class, slots and history, as one tuple per condition and history
        (conditions do not change, so their description is made once)."""
        key = (id(condition), id(history))
        known = self.conditions.get(key)
        if known is None:
            contents = (id(condition.cls), _sorted_slots(condition.slots), history)
            known = self.conditions[key] = (condition, history, contents)
        return known[2]

    # -- shapes ---------------------------------------------------------------------------------

    def shape_of(self, root: object) -> tuple[int, tuple]:
        """(shape number, numbered objects in order of first occurrence) of `root`."""
        memo = self.memo
        cached = memo.get(id(root))
        if cached is not None:
            return cached[1], cached[2]
        # (item, its children once they are on the stack, or None on the first visit)
        stack: list[tuple[object, tuple | None]] = [(root, None)]
        # id -> (shape, numbered objects); _PENDING while its children are being described
        # (met again then, it is its own descendant: compose raises _Cycle)
        results: dict[int, tuple] = {}
        pop, push = stack.pop, stack.append
        while stack:
            item, children = pop()
            key = id(item)
            if children is not None:
                described = results[key] = self.compose(item, children, memo, results)
                memo[key] = (item, *described)
                continue
            if key in memo or key in results:
                continue
            leaf = self.leaf(item)
            if leaf is not None:
                results[key] = leaf
                if type(item) in _LASTING_LEAVES or isinstance(item, Node):
                    memo[key] = (item, *leaf)  # objects that live as long as the program
                continue
            results[key] = _PENDING
            children = self.children(item)
            push((item, children))
            for child in reversed(children):
                child_key = id(child)
                if child_key not in memo and child_key not in results:
                    push((child, None))
        cached = memo.get(id(root))
        return (cached[1], cached[2]) if cached is not None else results[id(root)]

    def leaf(self, item: object) -> tuple[int, tuple] | None:
        kind = type(item)
        if kind is Location or kind is ConditionObject:  # before atoms: a Location is an int
            return self.free_shape, (item,)
        if kind in _ATOM_TYPES or isinstance(item, int | float):
            of_kind = self.atoms.get(kind)
            if of_kind is None:
                of_kind = self.atoms[kind] = {}  # per type: 1, 1.0 and True are equal keys
            known = of_kind.get(item)
            if known is None:
                known = of_kind[item] = (self.intern(("atom", kind.__name__, item)), ())
            return known
        if kind is Sym:
            return self.symbolic_leaf(item)
        if kind in _CALLS_AGAIN:  # made per fork, holding the arguments: described by them
            return None
        if isinstance(item, Node) or kind.__name__ in _BY_IDENTITY:
            return self.intern(("id", id(item))), ()
        return None

    def symbolic_leaf(self, value: Sym) -> tuple[int, tuple]:
        if value.fresh:  # a lone variable: no need to print its term
            return self.intern(("sym", value.sort, "variable")), (("var", value.name),)
        names: list[str] = []

        def placeholder(found) -> str:
            name = found.group(0)
            if name not in names:
                names.append(name)
            return f"#{names.index(name)}"

        template = _VARIABLE.sub(placeholder, value.term.sexpr())
        return (self.intern(("sym", value.sort, template)),
                tuple(("var", name) for name in names))

    def children(self, item: object) -> tuple:
        kind = type(item)
        if kind is tuple:
            return item
        if kind is Closure:
            return _closure_parts(item)
        if kind is TagbodyFrame:  # its rib holds the frame itself: describe the rib's parent
            return (item.node, item.env[0], item.dyn, item.handlers, item.next)
        if kind is SummaryFrame:  # a call being summarised: no part of its future
            return (item.next,)
        if kind is Cons:
            return (item.car, item.cdr)
        if kind is immutables.Map:
            return tuple(x for pair in sorted(item.items(), key=_cell_order) for x in pair)
        if kind is partial:
            return (item.func, item.args)
        if kind is LispVector:
            return item.items
        if kind.__name__ == "HashContents":
            return (*sorted(item.entries.values(), key=lambda entry: entry[0]), item.guessed)
        read = self.fields.get(kind)
        if read is None:
            read = self.fields[kind] = _slot_reader(kind)
        return read(item)

    def compose(self, item: object, children: tuple, memo: dict, results: dict) -> tuple:
        """A structure's (shape, numbered objects) from its children's. The first child with
        numbered objects passes them on in its order, so it needs no wiring (its shape says
        how many it has) and no index of them unless a later child has some too."""
        free: tuple | list = ()
        seen: dict[object, int] | None = None
        parts = [type(item).__name__]
        for child in children:
            known = memo.get(id(child))
            if known is not None:
                shape, child_free = known[1], known[2]
            else:
                described = results[id(child)]
                if described is _PENDING:
                    raise _Cycle
                shape, child_free = described
            if not child_free:
                parts.append(shape)
                continue
            if not free:
                free = child_free
                parts.append(shape)
                continue
            if seen is None:
                free = list(free)
                seen = {_identity(numbered): number for number, numbered in enumerate(free)}
            wiring = []
            for numbered in child_free:
                key = numbered if type(numbered) is tuple else id(numbered)  # `_identity`
                number = seen.get(key)
                if number is None:
                    number = seen[key] = len(free)
                    free.append(numbered)
                wiring.append(number)
            parts.append((shape, tuple(wiring)))
        return self.intern(tuple(parts)), tuple(free)

    def intern(self, structure: tuple) -> int:
        number = self.shapes.get(structure)
        if number is None:
            number = self.shapes[structure] = len(self.shapes)
        return number

    def _inert_globals(self, globals_: immutables.Map) -> set:
        """Global variables whose baseline value reaches nothing that can change."""
        inert = set()
        for key, value in globals_.items():
            try:
                _, free = self.shape_of(value)
            except _Cycle:  # a circular list (#1=(a . #1#)): not inert, fingerprinted per state
                continue
            if not free:
                inert.add(key)
        return inert


class _Cycle(Exception):
    """The state's graph has a cycle these descriptions do not cover (it is not cached)."""


_PENDING = (-1, ())


def _closure_parts(closure: Closure) -> tuple:
    """A closure of labels sits in its own environment rib: describe that rib by its parent
    and the functions in it, which is all it holds."""
    rib = closure.env
    if rib and any(slot is closure for slot in rib[1:]):
        return (closure.info, "labels", rib[0], tuple(getattr(f, "info", f) for f in rib[1:]))
    return (closure.info, rib)


def _chain_orders(chains: dict[object, list[tuple[int, int]]]) -> tuple:
    """For each chain with several described members, their numbers, oldest first."""
    return tuple(tuple(number for _, number in sorted(members))
                 for members in chains.values() if len(members) > 1)


def _identity(item: object) -> object:
    return item if type(item) is tuple else id(item)


def _renamed(name: str, variables: dict[str, int]) -> str:
    return f"v{variables[name]}" if name in variables else f"dead:{name}"


def _slot_reader(kind: type) -> Callable[[object], tuple]:
    """A function from an object of `kind` to the tuple of its slots' values."""
    names = _slot_names(kind)
    if len(names) >= 2:
        return operator.attrgetter(*names)
    if names:
        read_one = operator.attrgetter(names[0])
        return lambda item: (read_one(item),)
    return lambda item: ()


def _slot_names(kind: type) -> tuple[str, ...]:
    names: list[str] = []
    for cls in kind.__mro__:
        slots = getattr(cls, "__slots__", ())
        names.extend(name for name in ((slots,) if isinstance(slots, str) else slots)
                     if name != "__weakref__")
    return tuple(names)


def _sorted_slots(slots: dict) -> tuple:
    return tuple(item for key in sorted(slots, key=_sort_key) for item in (key, slots[key]))


def _sort_key(key: object) -> tuple:
    if type(key) is Symbol:
        return (0, key.package.name if key.package else "", key.name)
    return (1, repr(key))


def _cell_order(cell: tuple) -> tuple:
    return _sort_key(cell[0])
