"""A machine state: an immutable snapshot of the registers, forked in O(1).

Every field is an immutable value or a persistent structure (tuples, linked frames,
`immutables.Map`), so a snapshot shares everything with the state it came from.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import immutables

from cram_sfi.solver import PathCondition


@dataclass(frozen=True, slots=True)
class TraceEvent:
    """One step of a witness: an injected outcome, a handler decision, a failure."""

    kind: str            # "inject" "plan" "signal" "handler" "declines" "retries" ...
    # the text, or (function, *arguments) that makes it: most events never reach a witness,
    # so the frequent ones are only worded when a report asks
    message: object
    span: object = None  # data.Span of the source form, when known
    # the condition a signal or handler event is about; the symbolic value an inject returned
    subject: object = None
    # a second source position: the `go` (the `cpl:retry`) of a handler that retries
    place: object = None

    @property
    def text(self) -> str:
        message = self.message
        return message if type(message) is str else message[0](*message[1:])


class State(NamedTuple):
    """A named tuple, not a frozen dataclass: the machine makes one at every fork, outcome
    and checkpoint, and a tuple is made four times faster."""

    node: object            # the node to evaluate next, or None: deliver `value` to `kont`
    value: object
    mv: tuple | None        # all values when the last form returned several, else None
    env: tuple              # lexical environment: (parent, value0, value1, ...)
    kont: object            # the continuation: a linked chain of frames
    dyn: immutables.Map     # special variable -> heap key of its current binding
    handlers: object        # the active handler clusters (linked), or None
    heap: immutables.Map    # heap key (a Location, mostly) -> value
    # global variable -> value, ("plist", symbol) -> plist (the model's per-path records,
    # such as the assumed designators, are global variables too): apart from the heap, so
    # that fingerprints need not scan the heap for them
    globals: immutables.Map
    next_location: int
    next_symbol: int
    path: PathCondition
    trace: object           # linked (event, older) chain, newest first, or None
    output: object          # linked (text, older) chain of what the program wrote, or None
    unknown_functions: frozenset
    site: object = None     # the analysed code's call being executed (a UserCall node)
    # condition -> (origin span, spans of the handlers that took it): what a finding is
    histories: immutables.Map = immutables.Map()

    def with_changes(self, **changes: object) -> State:
        return self._replace(**changes)


def empty_state() -> State:
    from cram_sfi.machine.nodes import HALT

    return State(node=None, value=None, mv=None, env=(), kont=HALT, dyn=immutables.Map(),
                 handlers=None, heap=immutables.Map(), globals=immutables.Map(),
                 next_location=0, next_symbol=0, path=PathCondition(), trace=None, output=None,
                 unknown_functions=frozenset())


def linked_items(chain: object) -> list:
    """The items of a (item, older) chain, oldest first."""
    items = []
    while chain is not None:
        item, chain = chain
        items.append(item)
    items.reverse()
    return items
