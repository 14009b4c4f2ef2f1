"""Designators (R18, R19): descriptions of actions, motions, locations and objects.

A `Designator` is immutable: its kind, its property list and its identity (a heap key). What
changes over a run (the successor chain of `equate`/`next-solution`, whether it was referenced,
the value it resolved to) lives in the heap under its identity, so forked states each see their
own.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from cram_sfi.lisp.data import NIL, Cons, Symbol, iter_list, keyword, lisp_list
from cram_sfi.machine.builtins.registry import LispError


@dataclass(frozen=True, slots=True)
class Designator:
    kind: Symbol            # :action :motion :location :object :human
    properties: object      # Lisp list of (key value...) lists
    quantifier: Symbol      # :a or :all
    identity: int           # heap key of its Links

    def property(self, key: Symbol) -> object:
        for entry in iter_list(self.properties):
            if isinstance(entry, Cons) and entry.car is key:
                rest = entry.cdr
                return rest.car if isinstance(rest, Cons) else NIL
        return NIL

    def type_name(self) -> str | None:
        value = self.property(keyword("TYPE"))
        return value.name if isinstance(value, Symbol) and value is not NIL else None

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<{self.kind.name}-DESIGNATOR {prin1_to_string(self.properties, pretty=False)}>"


@dataclass(frozen=True, slots=True)
class Links:
    """The changing part of a designator, kept in the heap."""

    successor: Designator | None = None
    predecessor: Designator | None = None
    effective: bool = False
    data: object = None     # what `reference` resolved it to (None: not yet)
    solution: int = 0       # for an action designator: which grounding of its description
                            # `data` is (0: the first; next-solution counts on)


def make_designator(m, kind: Symbol, properties: object, quantifier: Symbol) -> Designator:
    if not isinstance(kind, Symbol) or not kind.is_keyword:
        raise LispError("TYPE-ERROR", "MAKE-DESIGNATOR: the kind must be a keyword", DATUM=kind)
    _check_properties(properties)
    identity = m.allocate(Links())
    return Designator(kind, properties, quantifier, identity)


def _check_properties(properties: object) -> None:
    for entry in iter_list(properties):
        if not isinstance(entry, Cons):
            raise LispError("SIMPLE-ERROR", "a designator property must be a (key value) list",
                            DATUM=entry)


def links(m, designator: Designator) -> Links:
    return m.heap[designator.identity]


def set_links(m, designator: Designator, **changes: object) -> None:
    m.heap = m.heap.set(designator.identity, replace(links(m, designator), **changes))


def equate(m, parent: Designator, child: Designator) -> None:
    """Make `child` the newest designator of `parent`'s chain. Like CRAM's, designators of one
    chain cannot be equated (that would close the chain into a cycle)."""
    newest = current(m, parent)
    if newest is current(m, child):
        raise LispError("SIMPLE-ERROR", "Cannot equate designators that are already equal.")
    set_links(m, newest, successor=child)
    set_links(m, child, predecessor=newest)


def current(m, designator: Designator) -> Designator:
    """The newest designator in the chain `designator` belongs to."""
    while True:
        successor = links(m, designator).successor
        if successor is None:
            return designator
        designator = successor


def newest_effective(m, designator: Designator) -> object:
    """The newest designator of the chain that was referenced, or NIL."""
    candidate: Designator | None = current(m, designator)
    while candidate is not None:
        if links(m, candidate).effective:
            return candidate
        candidate = links(m, candidate).predecessor
    return NIL


def copy_designator(m, designator: Designator, new_description: object) -> Designator:
    properties = designator.properties
    if new_description is not NIL:
        overridden = {entry.car for entry in iter_list(new_description) if isinstance(entry, Cons)}
        kept = [entry for entry in iter_list(properties)
                if not (isinstance(entry, Cons) and entry.car in overridden)]
        properties = lisp_list([*iter_list(new_description), *kept])
    return make_designator(m, designator.kind, properties, designator.quantifier)


def designator_argument(value: object, function: str) -> Designator:
    if not isinstance(value, Designator):
        raise LispError("TYPE-ERROR", f"{function}: not a designator", DATUM=value)
    return value


@dataclass(frozen=True, slots=True)
class ChainView:
    """What can still be observed of a designator and the chain it belongs to."""

    observed: tuple      # its own reference, and the chain's first, newest and newest
                         # referenced member
    chain: object        # the identity of the chain's first member (None: order unobserved)
    position: int        # its place in the chain (only the order of observed members counts)


def chain_view(heap, identity, history_observed: bool = True) -> ChainView | None:
    """The view of the designator whose links are at `identity`, or None when its chain is
    not a simple list (then all of its links count).

    Plans reach the other members of a chain only through `current-desig` (the newest
    member), `first-desig` (the oldest) and `newest-effective-designator` (the newest
    referenced one). A member that none of these return and that nothing else holds is never
    observed again, so whether and to what it was referenced does not matter, nor how many
    such members there are: only the order of the members that can still be observed. While
    no code has called the last two (`history_observed` false), the older members and the
    order do not matter either.
    """
    own = heap[identity]
    newer = _walk(heap, identity, "successor", "predecessor")
    older = _walk(heap, identity, "predecessor", "successor") if history_observed else []
    if older is None or newer is None:
        return None
    newest = newer[-1] if newer else "self"
    if not history_observed:
        return ChainView(("chain", own.effective, own.data, own.solution, newest), None, 0)

    def referenced(member) -> bool:
        return heap[member.identity].effective

    newest_referenced = next((m for m in reversed(newer) if referenced(m)), None)
    if newest_referenced is None:
        newest_referenced = "self" if own.effective else \
            next((m for m in older if referenced(m)), None)
    first = older[-1] if older else "self"
    observed = ("chain", own.effective, own.data, own.solution, first, newest,
                newest_referenced)
    return ChainView(observed, older[-1].identity if older else identity, len(older))


def _walk(heap, identity, forward: str, back: str) -> list | None:
    """The designators reached from `identity` along `forward` links, nearest first; None
    if one of them does not link `back` to the one before it."""
    reached: list = []
    while (following := getattr(heap[identity], forward)) is not None:
        linked_back = getattr(heap[following.identity], back)
        if linked_back is None or linked_back.identity != identity or len(reached) > len(heap):
            return None
        reached.append(following)
        identity = following.identity
    return reached
