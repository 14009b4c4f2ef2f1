"""Summaries of calls: a call of a summarised function (Image.summarise) whose inputs equal
those of an earlier call that ran closed is replayed from that call's outcome, not run again.

The inputs of a call are what its fingerprint describes (cache.Fingerprinter.call_key): the
function with what it closed over, the arguments, the dynamic bindings, the global variables
that differ from the baseline, the heap cells reachable from all of these, and the path
condition over the symbolic variables they reach. A call ran closed when, between its entry
and its normal return, the path did not fork and nothing was signalled (Machine.
spoil_summaries), and the call changed nothing that existed before it: no global, no older
heap cell, no path condition, no trace, no output, no fresh symbolic value. What it did is
then a function of its inputs: its values, and the heap cells it made. Replaying makes those
cells again under new locations and gives the values, with each object of the earlier call's
inputs replaced by the object at the same place among the new call's inputs (found by the
path that leads to it from the function and its arguments), so that EQ still holds between a
value and the argument it came from.

The Prolog engine's queries are such calls: the grounding of an action designator runs
CRAM's rules for hundreds of thousands of machine steps, and a plan grounds designators with
equal descriptions on many paths (searching on the real fetch-and-deliver plans: nine tenths
of its steps were groundings).
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import immutables

from cram_sfi.lisp.data import Char, Cons, Span, Symbol
from cram_sfi.machine.lambda_lists import LambdaInfo
from cram_sfi.machine.nodes import Node, SummaryFrame
from cram_sfi.machine.values import Closure, ConditionObject, Location, NativeFunction
from cram_sfi.model.designators import Links
from cram_sfi.solver.terms import Sym

_ATOMS = (int, float, str, bool, type(None), Symbol, Span, Fraction, Char)


class Recording:
    """A call being summarised: its key and the state it was entered in."""

    __slots__ = ("key", "entry", "root", "spoiled")

    def __init__(self, key: tuple, entry, root: tuple):
        self.key = key
        self.entry = entry
        self.root = root          # (closure, arguments): where paths to its inputs start
        self.spoiled = False      # it forked or signalled (Machine.spoil_summaries)


class CallSummaries:
    """The summaries of one exploration (the Machine's `summaries`)."""

    def __init__(self, fingerprinter):
        self.fingerprinter = fingerprinter  # () -> the exploration's Fingerprinter
        # key -> Summary, or None: calls with these inputs do not run closed
        self.table: dict[tuple, Summary | None] = {}
        self.replayed = 0
        self.recorded = 0  # SummaryFrames pushed (none: no call is being summarised)

    def enter(self, m, closure: Closure, args: tuple) -> bool:
        entry = m.snapshot()
        fingerprinter = self.fingerprinter()
        key = fingerprinter.call_key(entry, closure, args)
        if key is None:
            return False
        if key in self.table:
            summary = self.table[key]
            if summary is not None and summary.replay(m, (closure, args),
                                                      fingerprinter.children):
                self.replayed += 1
                return True
            return False
        m.kont = SummaryFrame(Recording(key, entry, (closure, args)), m.kont)
        self.recorded += 1
        return False

    def leave(self, m, recording: Recording) -> None:
        if recording.key not in self.table:  # else another path's call was first
            self.table[recording.key] = summary_of(m, recording,
                                                   self.fingerprinter().children)


# -- what a closed call did ---------------------------------------------------------------------

class _Unsummarisable(Exception):
    """The call's outcome holds something a replay cannot make again."""


def summary_of(m, recording: Recording, children) -> Summary | None:
    """The summary of a call that returned normally now, or None when it did not run closed."""
    entry = recording.entry
    if recording.spoiled or not _unchanged(m, entry):
        return None
    fresh = _fresh_cells(m.heap, entry)
    if fresh is None:
        return None
    maker = _Templates(_Paths(recording.root, entry.heap, children), entry.next_location)
    try:
        value = maker.template(m.value)
        values = maker.template(m.mv)
        cells = maker.cells(fresh)
    except (_Unsummarisable, RecursionError):
        return None
    paths = maker.paths
    return Summary(tuple(paths.found_paths), tuple(type(item) for item in paths.found),
                   value, values, cells, m.next_location - entry.next_location)


def _unchanged(m, entry) -> bool:
    """Nothing but the heap (new cells) and the values differ from the call's entry."""
    return (m.globals is entry.globals and m.path is entry.path and m.trace is entry.trace
            and m.output is entry.output and m.histories is entry.histories
            and m.dyn is entry.dyn and m.handlers is entry.handlers
            and m.next_symbol == entry.next_symbol
            and m.unknown_functions == entry.unknown_functions)


def _fresh_cells(heap, entry) -> dict | None:
    """The cells of `heap` made since `entry`; None when an older one changed."""
    old = entry.heap
    if heap is old:
        return {}
    fresh, kept = {}, 0
    for location, contents in heap.items():
        before = old.get(location, _ABSENT)
        if before is _ABSENT:
            if type(location) is not Location or location <= entry.next_location:
                return None
            fresh[location] = contents
        elif before is not contents:
            return None
        else:
            kept += 1
    if kept != len(old):  # an older cell was made unbound
        return None
    return fresh


_ABSENT = object()


class _Paths:
    """Where the objects of a call's inputs are: the path of child positions that leads to
    each from (closure, arguments), through heap cells (-1: the cell's contents); found
    breadth first, so each has its shortest path."""

    def __init__(self, root: tuple, heap, children):
        self.heap = heap
        self.children = children
        self.paths: dict[int, tuple] = {id(root): ()}
        self.objects: list[object] = [root]   # keeps the visited alive (ids stay unique)
        self.frontier = [root]
        self.found_paths: list[tuple] = []
        self.found: list[object] = []
        self.numbers: dict[int, int] = {}

    def number(self, item: object) -> int | None:
        """The number of `item` among the inputs the summary refers to, or None when it is
        not one of the call's inputs."""
        key = id(item)
        number = self.numbers.get(key)
        if number is not None:
            return number
        path = self._path(key)
        if path is None:
            return None
        number = self.numbers[key] = len(self.found_paths)
        self.found_paths.append(path)
        self.found.append(item)
        return number

    def _path(self, key: int) -> tuple | None:
        while key not in self.paths and self.frontier:
            self._expand()
        return self.paths.get(key)

    def _expand(self) -> None:
        frontier, self.frontier = self.frontier, []
        for item in frontier:
            path = self.paths[id(item)]
            if type(item) is Location:
                contents = self.heap.get(item)
                # a designator's links are described by what can be observed of its chain,
                # not as they are: the same path need not lead to the same place in another
                # call with equal inputs
                if contents is not None and type(contents) is not Links:
                    self._add(contents, (*path, -1))
            elif type(item) not in _LEAVES and not isinstance(item, Node):
                for position, child in enumerate(self.children(item)):
                    self._add(child, (*path, position))

    def _add(self, item: object, path: tuple) -> None:
        if (type(item) not in _ATOMS or type(item) is Location) and id(item) not in self.paths:
            self.paths[id(item)] = path
            self.objects.append(item)
            self.frontier.append(item)


# Objects that live as long as the program: a summary refers to them as they are.
_CONSTANTS = frozenset({NativeFunction, LambdaInfo})
# What paths do not look into: values whose parts are no objects of the state.
_LEAVES = frozenset({Sym, ConditionObject, *_CONSTANTS})


def follow(root: tuple, path: tuple, heap, children) -> object:
    """The object at `path` from `root` (see _Paths)."""
    item = root
    for position in path:
        if position == -1:
            item = heap.get(item, _ABSENT) if type(item) is Location else _ABSENT
        elif type(item) in _LEAVES or type(item) in _ATOMS or isinstance(item, Node):
            item = _ABSENT
        else:
            parts = children(item)
            item = parts[position] if position < len(parts) else _ABSENT
        if item is _ABSENT:
            raise _Unsummarisable
    return item


# -- templates: the values and cells of a summary, in terms of its inputs -----------------------

@dataclasses.dataclass(frozen=True, slots=True)
class _Input:
    number: int          # the object at this input's path


@dataclasses.dataclass(frozen=True, slots=True)
class _Made:
    offset: int          # the location this many after the entry's last


@dataclasses.dataclass(frozen=True, slots=True, eq=False)
class _Build:
    make: object         # (parts...) -> the object
    parts: tuple


_TEMPLATE_TYPES = (_Input, _Made, _Build)


class _Templates:
    def __init__(self, paths: _Paths, base: int):
        self.paths = paths
        self.base = base
        self.made: dict[int, object] = {}
        self.kept: list[object] = []  # the objects described (their ids stay unique)
        self.reached: list[Location] = []  # the cells made by the call that the values reach

    def cells(self, fresh: dict) -> tuple:
        """(offset, template of the contents) of each cell made by the call that its values
        reach (the others, such as the cells of its own variables, nobody can read again)."""
        cells, done = [], 0
        while done < len(self.reached):
            location = self.reached[done]
            done += 1
            cells.append((location - self.base, self.template(fresh[location])))
        return tuple(sorted(cells, key=lambda cell: cell[0]))

    def template(self, item: object) -> object:
        kind = type(item)
        if kind in _ATOMS and kind is not Location:
            return item
        known = self.made.get(id(item))
        if known is not None:
            return known
        self.kept.append(item)
        number = self.paths.number(item)
        if number is not None:
            made: object = _Input(number)
        elif kind is Location:
            if item <= self.base:
                raise _Unsummarisable  # an older cell not reachable from the inputs
            made = _Made(item - self.base)
            self.reached.append(item)
        else:
            made = self._structure(item)
        self.made[id(item)] = made
        return made

    def _structure(self, item: object) -> object:
        kind = type(item)
        if isinstance(item, Node) or kind in _CONSTANTS:
            return item
        if kind is Sym or kind is ConditionObject:
            # a symbolic term or a condition the call made: it names the call's own variables
            raise _Unsummarisable
        if kind is Cons:
            return self._rebuilt(item, (item.car, item.cdr),
                                 lambda car, cdr: Cons(car, cdr, item.pos, item.car_pos))
        if kind is tuple:
            return self._rebuilt(item, item, lambda *parts: parts)
        if kind is Closure:
            return self._rebuilt(item, (item.env,), lambda env: Closure(item.info, env))
        if kind is immutables.Map:
            pairs = tuple(part for pair in item.items() for part in pair)
            return self._rebuilt(item, pairs, lambda *parts: immutables.Map(
                zip(parts[::2], parts[1::2], strict=True)))
        if dataclasses.is_dataclass(item) and kind.__dataclass_params__.frozen:
            names = [f.name for f in dataclasses.fields(item)]
            return self._rebuilt(item, tuple(getattr(item, name) for name in names),
                                 lambda *parts: dataclasses.replace(
                                     item, **dict(zip(names, parts, strict=True))))
        raise _Unsummarisable  # symbolic terms made by the call, conditions, mutable objects

    def _rebuilt(self, item: object, parts: tuple, make) -> object:
        templates = tuple(self.template(part) for part in parts)
        if all(new is old for new, old in zip(templates, parts, strict=True)):
            return item  # refers to nothing of this call: the same object will do
        return _Build(make, templates)


@dataclasses.dataclass(frozen=True, slots=True)
class Summary:
    paths: tuple         # of each input the outcome refers to, its path from the root
    kinds: tuple         # ... and its type
    value: object        # templates (see _Templates)
    values: object       # of the multiple values, or None
    cells: tuple         # (offset, template of the contents) of each cell the call made
    locations: int       # how many locations the call used

    def replay(self, m, root: tuple, children) -> bool:
        """Give the call's outcome in the machine `m`; False when an input the outcome
        refers to is not where it was (then the call runs)."""
        try:
            inputs = [follow(root, path, m.heap, children) for path in self.paths]
        except _Unsummarisable:
            return False
        if any(type(item) is not kind for item, kind in zip(inputs, self.kinds, strict=True)):
            return False
        base = m.next_location
        made: dict[int, object] = {}

        def instance(template: object) -> object:
            kind = type(template)
            if kind not in _TEMPLATE_TYPES:
                return template
            known = made.get(id(template))
            if known is None:
                if kind is _Input:
                    known = inputs[template.number]
                elif kind is _Made:
                    known = Location(base + template.offset)
                else:
                    known = template.make(*map(instance, template.parts))
                made[id(template)] = known
            return known

        heap = m.heap
        for offset, contents in self.cells:
            heap = heap.set(Location(base + offset), instance(contents))
        m.heap = heap
        m.next_location = base + self.locations
        m.value = instance(self.value)
        m.mv = instance(self.values)
        return True
