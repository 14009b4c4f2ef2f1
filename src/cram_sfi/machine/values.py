"""Run-time values that exist only inside the machine: functions, conditions, symbolic values."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from cram_sfi.lisp.data import Symbol

if TYPE_CHECKING:
    from cram_sfi.machine.compiler import LambdaInfo


class Location(int):
    """A heap key made by allocation (a boxed variable, a hash table, a designator's links).
    Its own type, so that fingerprints can tell a location from an integer value."""

    __slots__ = ()


class Closure:
    """A function made by `lambda`: its compiled lambda and the environment it closed over."""

    __slots__ = ("info", "env")

    def __init__(self, info: LambdaInfo, env: tuple):
        self.info = info
        self.env = env

    @property
    def lisp_function_name(self) -> object:
        return self.info.name

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        name = self.info.name
        label = prin1_to_string(name) if name is not None else "LAMBDA"
        return f"#<FUNCTION {label}>"


@dataclass(frozen=True, slots=True)
class NativeFunction:
    """A function implemented in Python (a builtin or a machine primitive), as a Lisp value."""

    name: Symbol
    implementation: object  # registry.Builtin or a machine primitive

    @property
    def lisp_function_name(self) -> Symbol:
        return self.name

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<FUNCTION {prin1_to_string(self.name)}>"


@dataclass(eq=False, slots=True)
class ConditionClass:
    """A condition type from `define-condition` (or a standard one)."""

    name: Symbol
    parents: tuple[ConditionClass, ...]
    slots: tuple[SlotSpec, ...] = ()
    precedence: tuple[ConditionClass, ...] = ()
    report: object = None  # a string, a function, or None
    default_initargs: tuple[tuple[Symbol, object], ...] = ()
    slots_in_order: tuple[SlotSpec, ...] | None = field(default=None, repr=False)

    def is_subclass_of(self, other: ConditionClass) -> bool:
        return other in self.precedence

    def all_slots(self) -> tuple[SlotSpec, ...]:
        """Slots of this class and its superclasses, most specific first, one per name
        (made once: a class and its precedence list do not change, redefining makes a new
        class)."""
        if self.slots_in_order is None:
            seen: dict[Symbol, SlotSpec] = {}
            for cls in self.precedence:
                for slot in cls.slots:
                    seen.setdefault(slot.name, slot)
            self.slots_in_order = tuple(seen.values())
        return self.slots_in_order


@dataclass(frozen=True, slots=True)
class SlotSpec:
    name: Symbol
    initargs: tuple[Symbol, ...] = ()
    initform: object = None  # None: no initform; else a zero-argument function value
    readers: tuple[Symbol, ...] = ()


class ConditionObject:
    """An instance of a condition class. Slots are fixed at creation (conditions are immutable)."""

    __slots__ = ("cls", "slots")

    def __init__(self, cls: ConditionClass, slots: dict[Symbol, object]):
        self.cls = cls
        self.slots = slots

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        if not escape:
            from cram_sfi.machine.conditions import condition_report

            return condition_report(self)
        return f"#<{prin1_to_string(self.cls.name)}>"


@dataclass(frozen=True, slots=True)
class MultipleValues:
    """Used only inside the machine's value register protocol (see Machine.mv)."""

    items: tuple[object, ...]


class IncompletePath(Exception):
    """Raised inside a step when the machine cannot go on faithfully (an unsupported use);
    the run loop ends the path as incomplete with this reason."""

    def __init__(self, reason: str):
        super().__init__(reason)
        self.reason = reason
