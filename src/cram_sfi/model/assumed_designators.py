"""Designators nothing is known of: an opaque symbolic value the plan uses as a designator.

The analysed plan's arguments are fully symbolic (docs/semantics.md) and a reasoning subroutine
may return anything, so they are opaque values. Real plans take designators as arguments and
read them (`desig:desig-prop-value`, `desig:reference`, `exe:perform` ...). An opaque value
that the plan uses as a designator is taken to BE one: an assumption about the plan's input,
like the worst case of an unknown Prolog predicate, recorded per path and reported
(`assumed_designators`, docs/report.md).

- **Materialising.** The first designator use of an opaque value (see docs/model.md for the
  list) assumes it is a designator: a non-NIL object of no other built-in type (the path
  condition says so, so that `null`, `consp`... agree), with its own chain links in the heap.
  The association lives in the heap under `DesignatorOf(value)`, keyed by the symbolic
  variable, so forked states each have their own and states stay immutable; the same value
  always denotes the same designator afterwards. A value this path knows is NIL, or of another
  type, is no designator (the use signals TYPE-ERROR, as for any other non-designator).
- **Plans only ever see the opaque value**, never the designator object behind it: designator
  functions that return that designator (`current-desig`, `first-desig`, ...) return the value
  itself, so `eq` holds between the value and what the chain gives back.
- **Properties are anything.** `(desig-prop-value d key)` is a fresh opaque value per
  (designator, key), the same at every read, kept in the designator's `Description` (a heap
  cell shared with its copies and successors, which have the same description). Such a value
  is named after the designator and the key (`?OBJECT.LOCATION!7`), and may be used as a
  designator in turn. `desig:properties` is an opaque value too (after the entries a copy
  overrides). A Prolog `spec:property` query reads the same values; a property that reads as
  NIL may be absent or present with the value NIL (a choice, kept).
- **The kind is unknown** (the designator prints as `#<DESIGNATOR ?OBJECT!1>`) until
  `exe:perform` chooses it (runtime.py): every action or motion the model and the grounding
  rules know, or none of them; the choice is kept in the description.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, replace

import immutables
import z3

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, impl_symbol, iter_list, keyword, lisp_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.state import TraceEvent
from cram_sfi.machine.values import IncompletePath, Location
from cram_sfi.model.designators import Designator, Links
from cram_sfi.solver.terms import TRUTHY, TYPE_PREDICATES, Sym, type_predicate

UNKNOWN_KIND = keyword("UNKNOWN")
# The labels of the values this path assumed to be designators, with where each was first
# used as one: a sorted tuple of (label, span) pairs (for the report).
ASSUMED = impl_symbol("*ASSUMED-DESIGNATORS*")
_SUFFIX = re.compile(r"![0-9]+$")
_NOT_IN_NAMES = re.compile(r"[\s()|]")


@dataclass(frozen=True, slots=True)
class AssumedDesignator(Designator):
    """A designator nothing is known of. `stands_for` is the opaque value it is (None for a
    copy or successor of one, which plans hold as this object); `description` is the heap
    cell of its `Description`; `label` names the value it comes from (`?OBJECT!1`)."""

    stands_for: Sym | None = None
    description: Location | None = None
    label: str = ""

    def type_name(self) -> str | None:
        value = self.property(keyword("TYPE"))  # only an entry a copy was given is known
        return value.name if isinstance(value, Symbol) and value is not NIL else None

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        given = f" {prin1_to_string(self.properties, pretty=False)}" \
            if self.properties is not NIL else ""
        return f"#<DESIGNATOR {self.label}{given}>"


@dataclass(frozen=True, slots=True)
class AssumedProperty:
    value: Sym
    present: bool | None = None  # for a value that is NIL: is the property there at all?


@dataclass(frozen=True, slots=True)
class Description:
    """What is known of an assumed designator's description (shared by its copies)."""

    properties: immutables.Map = immutables.Map()  # key -> AssumedProperty, as read
    kind: Symbol | None = None                      # :ACTION or :MOTION once performed
    rest: Sym | None = None                         # what desig:properties returns


@dataclass(frozen=True, slots=True, eq=False)
class DesignatorOf:
    """The heap key of what the opaque `value` is as a designator: its AssumedDesignator, or
    NIL when this path decided that it is none (`designator-p` answered NIL). Equal for
    every Sym of the same variable."""

    value: Sym

    def __eq__(self, other: object) -> bool:
        return type(other) is DesignatorOf and other.value.name == self.value.name

    def __hash__(self) -> int:
        return hash(("designator-of", self.value.name))

    def __repr__(self) -> str:
        return f"DesignatorOf({self.value.name})"


# -- what a value is -------------------------------------------------------------------------

def is_opaque(value: object) -> bool:
    """An opaque symbolic object of its own (a lone variable): what can stand for anything."""
    return type(value) is Sym and value.sort == "object" and value.literal \
        and len(value.variables) == 1


def known_designator(heap, value: object) -> Designator | None:
    """The designator an opaque value stands for on this path, if it was materialised."""
    if not is_opaque(value):
        return None
    known = heap.get(DesignatorOf(value))
    return known if isinstance(known, Designator) else None


def designator_of_variable(heap, name: str) -> object | None:
    """What the heap says the opaque variable `name` is as a designator: its
    AssumedDesignator, NIL (decided to be none), or None (nothing yet). For the state cache:
    this is part of what a live variable is, and nothing else reaches it (the DesignatorOf
    cells are no global variables: a dead variable's designator is dead too)."""
    return heap.get(_designator_key(name))


@functools.lru_cache(maxsize=65536)
def _designator_key(name: str) -> DesignatorOf:
    """The DesignatorOf key of a variable, by name (fingerprints ask for every live one)."""
    return DesignatorOf(_Named(name))


def visible(designator: Designator) -> object:
    """What plans hold for `designator`: the opaque value it stands for, or itself."""
    if type(designator) is AssumedDesignator and designator.stands_for is not None:
        return designator.stands_for
    return designator


def designator_of(m, value: object) -> Designator | None:
    """The designator `value` is, assuming an opaque value is one at its first designator
    use; None when it is none (any other value; an opaque value this path knows is NIL, of
    another type, or decided not to be a designator)."""
    if isinstance(value, Designator):
        return value
    if not is_opaque(value):
        return None
    key = DesignatorOf(value)
    known = m.heap.get(key)
    if known is not None:
        return known if isinstance(known, Designator) else None
    condition = _designator_condition(m, value)
    if not _feasible(m, condition):
        return None
    return _assume(m, value, condition)


def nil_or_designator(m, value: object, then) -> None:
    """For the NIL-safe functions (current-desig, newest-effective-designator): deliver
    `then(designator)` for a designator, NIL for anything else; an opaque value that may be
    NIL or a designator forks into both."""
    if isinstance(value, Designator) or not is_opaque(value) \
            or m.heap.get(DesignatorOf(value)) is not None:
        designator = designator_of(m, value)
        _deliver(m, then(designator) if designator is not None else NIL)
        return
    from cram_sfi.machine.symbolic import negate, truth_of

    is_nil = negate(truth_of(value))
    condition = _designator_condition(m, value)
    if not _feasible(m, is_nil) or not _feasible(m, condition):
        designator = designator_of(m, value)
        _deliver(m, then(designator) if designator is not None else NIL)
        return
    saved = _registers(m)
    designator = _assume(m, value, condition)
    as_designator = _snapshot(m, then(designator))
    _restore(m, saved)
    m.path = m.path.add(is_nil)
    m.fork_outcomes([as_designator, _snapshot(m, NIL)])


def designator_p(m, value: object) -> None:
    """desig:designator-p: decided for anything but an opaque value of which nothing is
    known yet, which forks: it is a designator (assumed, as at a designator use), or not
    (kept, so that designator uses of it signal TYPE-ERROR on that path)."""
    if not is_opaque(value) or m.heap.get(DesignatorOf(value)) is not None:
        _deliver(m, T if designator_of(m, value) is not None else NIL)
        return
    condition = _designator_condition(m, value)
    if not _feasible(m, condition):
        _deliver(m, NIL)
        return
    saved = _registers(m)
    _assume(m, value, condition)
    yes = _snapshot(m, T)
    _restore(m, saved)
    m.heap = m.heap.set(DesignatorOf(value), NIL)
    m.record(TraceEvent("assume", f"{value.name} is assumed not to be a designator",
                        _site_span(m)))
    m.fork_outcomes([yes, _snapshot(m, NIL)])


def unknown_designator(m, base: str) -> Sym:
    """A fresh value that is a designator nothing is known of (what a motion the model says
    returns a designator gave back): a fact of the model, not an assumption on the input."""
    value = m.fresh("object", base)
    _designate(m, value, _designator_condition(m, value))
    return value


def _designate(m, value: Sym, condition: Sym) -> AssumedDesignator:
    m.path = m.path.add(condition)
    links = m.allocate(Links())
    description = m.allocate(Description())
    designator = AssumedDesignator(UNKNOWN_KIND, NIL, keyword("A"), links, value, description,
                                   value.name)
    m.heap = m.heap.set(DesignatorOf(value), designator)
    return designator


def _assume(m, value: Sym, condition: Sym) -> AssumedDesignator:
    designator = _designate(m, value, condition)
    span = _site_span(m)
    label = base_name(value.name)
    recorded = m.globals.get(ASSUMED, ())
    if all(known != label for known, _ in recorded):
        m.globals = m.globals.set(ASSUMED, tuple(sorted((*recorded, (label, span)),
                                                  key=lambda entry: entry[0])))
    m.record(TraceEvent("assume", f"{value.name} is assumed to be a designator", span))
    return designator


def _designator_condition(m, value: Sym) -> Sym:
    """'value is a designator': non-NIL, not a literal, and of no other built-in type that
    this path asked about (a type test asked later is decided: symbolic.py). Only what the
    path says of the value enters, so the condition does not depend on what other analyses
    asked before."""
    term = value.term
    is_designator = type_predicate("DESIGNATOR-P", lambda v: isinstance(v, Designator))
    facts = [TRUTHY(term), is_designator(term)]
    for predicate, test in _predicates_asked(m.path, value):
        if predicate is is_designator:
            continue
        try:
            answer = test(_SAMPLE)
        except LispError:  # a type no designator can be asked about: left open
            continue
        facts.append(predicate(term) if answer else z3.Not(predicate(term)))
    return Sym(z3.And(*facts), "bool", value.variables)


def _predicates_asked(path, value: Sym) -> list[tuple]:
    """The type predicates (solver/terms.py) that constraints of the path on `value` use."""
    if value.name not in path.variables():
        return []
    by_name = {predicate.name(): (predicate, test)
               for predicate, test in TYPE_PREDICATES.values()}
    found: dict[str, tuple] = {}
    for constraint in path:
        if value.name not in constraint.variables:
            continue
        stack = [constraint.term]
        while stack:
            term = stack.pop()
            if z3.is_app(term):
                name = term.decl().name()
                if name in by_name:
                    found[name] = by_name[name]
                stack.extend(term.children())
    return [found[name] for name in sorted(found)]


_SAMPLE = Designator(UNKNOWN_KIND, NIL, keyword("A"), Location(0))


def _feasible(m, condition: Sym) -> bool:
    """Can `condition` hold on this path? A variable the path says nothing of can be
    anything (no solver call)."""
    known = m.path.variables()
    if not any(name in known for name in condition.variables):
        return True
    return m.solver.feasible(m.path, condition)


# -- properties -------------------------------------------------------------------------------

def property_value(m, designator: Designator, key: object) -> object:
    """(desig-prop-value designator key)."""
    if type(designator) is not AssumedDesignator:
        return designator.property(key)
    for entry in iter_list(designator.properties):
        if isinstance(entry, Cons) and entry.car is key:
            return entry.cdr.car if isinstance(entry.cdr, Cons) else NIL
    return _assumed_property(m, designator, key).value


def _assumed_property(m, designator: AssumedDesignator, key: object) -> AssumedProperty:
    if not isinstance(key, Symbol):
        raise IncompletePath("a property of a designator nothing is known of, with a key "
                             "that is not a symbol")
    description = m.heap[designator.description]
    known = description.properties.get(key)
    if known is None:
        name = f"{base_name(designator.label)}.{_NOT_IN_NAMES.sub('-', key.name)}"
        known = AssumedProperty(m.fresh("object", name))
        _describe(m, designator, properties=description.properties.set(key, known))
    return known


def property_entries(m, designator: AssumedDesignator, key: object) -> None:
    """The entries (key value) the designator may have for `key`, for Prolog's
    spec:property: one, or none when the property's value is NIL and the property is
    absent (a choice, kept: a property that reads as NIL may be there or not)."""
    for entry in iter_list(designator.properties):
        if isinstance(entry, Cons) and entry.car is key:
            _deliver(m, lisp_list([entry]))
            return
    known = _assumed_property(m, designator, key)
    present = lisp_list([lisp_list([key, known.value])])
    if known.present is not None:
        _deliver(m, present if known.present else NIL)
        return
    from cram_sfi.machine.symbolic import negate, truth_of

    is_nil = negate(truth_of(known.value))
    if not _feasible(m, is_nil):
        _deliver(m, present)
        return
    description = m.heap[designator.description]
    saved = _registers(m)
    m.path = m.path.add(is_nil)
    _describe(m, designator, properties=description.properties.set(
        key, replace(known, present=False)))
    absent = _snapshot(m, NIL)
    _restore(m, saved)
    m.fork_outcomes([absent, _snapshot(m, present)])  # in PROVE-ANYHOW's order


def properties(m, designator: Designator) -> object:
    """desig:properties: an assumed designator's are anything (an opaque value), after the
    entries a copy was given."""
    if type(designator) is not AssumedDesignator:
        return designator.properties
    description = m.heap[designator.description]
    rest = description.rest
    if rest is None:
        rest = m.fresh("object", f"{base_name(designator.label)}.PROPERTIES")
        _describe(m, designator, rest=rest)
    return lisp_list(list(iter_list(designator.properties)), rest)


def copy(m, designator: AssumedDesignator, new_description: object) -> AssumedDesignator:
    """A new designator with the same description (the same cell: what is read of one is
    read of the other), but the entries of `new_description` first."""
    given = list(iter_list(new_description))
    overridden = {entry.car for entry in given if isinstance(entry, Cons)}
    kept = [entry for entry in iter_list(designator.properties)
            if not (isinstance(entry, Cons) and entry.car in overridden)]
    for entry in given:
        if not isinstance(entry, Cons):
            raise LispError("SIMPLE-ERROR", "a designator property must be a (key value) list",
                            DATUM=entry)
    return AssumedDesignator(designator.kind, lisp_list([*given, *kept]), designator.quantifier,
                             m.allocate(Links()), None, designator.description,
                             designator.label)


def kind(m, designator: AssumedDesignator) -> Symbol | None:
    """:ACTION or :MOTION once a perform chose it, else None."""
    return m.heap[designator.description].kind


def with_kind(heap, designator: AssumedDesignator, chosen: Symbol):
    return heap.set(designator.description,
                    replace(heap[designator.description], kind=chosen))


def _describe(m, designator: AssumedDesignator, **changes: object) -> None:
    m.heap = m.heap.set(designator.description,
                        replace(m.heap[designator.description], **changes))


# -- for reports -------------------------------------------------------------------------------

def assumed_labels(state) -> tuple:
    """((label, span), ...): the values the path assumed to be designators, by label (the
    variable's name without its number: `?OBJECT`), with where each was first used as one."""
    return state.globals.get(ASSUMED, ())


def base_name(name: str) -> str:
    return _SUFFIX.sub("", name)


# -- helpers -----------------------------------------------------------------------------------

class _Named:
    """Stands for a Sym of variable `name` in a lookup (DesignatorOf compares only names)."""

    __slots__ = ("name",)

    def __init__(self, name: str):
        self.name = name


def _site_span(m):
    form = getattr(m.site, "form", None)
    return getattr(form, "pos", None)


def _deliver(m, value: object) -> None:
    m.value = value
    m.mv = None


def _registers(m) -> tuple:
    return (m.heap, m.globals, m.path, m.trace, m.next_location, m.next_symbol)


def _restore(m, saved: tuple) -> None:
    m.heap, m.globals, m.path, m.trace, m.next_location, m.next_symbol = saved


def _snapshot(m, value: object):
    from cram_sfi.machine.nodes import Const

    return m.snapshot(node=Const(value), mv=None)
