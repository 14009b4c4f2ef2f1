"""Ordinary lambda lists at run time: binding the arguments of a call to a new rib.

The compiler turns a lambda list into a LambdaInfo whose `steps` are the rib slots in order
(required, optional, rest, key, aux; a supplied-p variable takes the slot after its parameter).
Binding walks the steps; a default form that is not simple suspends the walk in a BindFrame
while the machine evaluates it, with the partial rib as its environment.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cram_sfi.lisp.data import NIL, Symbol, T
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.nodes import Frame, RestoreDynamic


@dataclass(eq=False, slots=True)
class VariableBinding:
    """A variable bound by a binding form; `boxed` once any setq assigns it (set at compile
    time, before the code runs), so its rib slot holds a heap location instead of the value."""

    symbol: Symbol
    special: bool = False
    boxed: bool = False


@dataclass(frozen=True, slots=True)
class Step:
    kind: str                       # "required" "optional" "rest" "key" "aux"
    binding: VariableBinding
    default: object = None          # Node or None (NIL)
    supplied: VariableBinding | None = None
    keyword: Symbol | None = None


@dataclass(eq=False, slots=True)
class LambdaInfo:
    name: object
    steps: tuple[Step, ...]
    body: object = None             # Node, set after the body is compiled
    min_args: int = 0
    max_args: int | None = 0        # None: &rest or &key
    has_keys: bool = False
    allow_other_keys: bool = False
    form: object = None
    keywords: frozenset = field(default_factory=frozenset)
    fast: bool = False              # only required, lexical, unboxed parameters
    user: bool = False              # written in the analysed sources (not the prelude)
    declared_types: dict = field(default_factory=dict)  # parameter -> declared type
    # its calls may be summarised (Image.summarise): replayed from an earlier equal call
    summarised: bool = False

    def display_name(self) -> str:
        return self.name.name if isinstance(self.name, Symbol) else "LAMBDA"

    def span(self):
        """The source position of the function: its form, or the first positioned form of
        its body (macro-made lambdas, such as failure handlers, carry the user's body)."""
        pos = getattr(self.form, "pos", None)
        return pos if pos is not None else _first_span(self.body)

    def finish(self) -> None:
        """Compute the fast-path flag once the body (and so every setq) is compiled."""
        self.fast = all(step.kind == "required" and not step.binding.special
                        and not step.binding.boxed for step in self.steps)


def bind_arguments(m, closure, args: tuple) -> None:
    info = closure.info
    count = len(args)
    if count < info.min_args or (info.max_args is not None and count > info.max_args):
        raise LispError("PROGRAM-ERROR",
                        f"invalid number of arguments to {info.display_name()}: {count}")
    keys = _keyword_arguments(info, args) if info.has_keys else None
    continue_binding(m, closure, args, keys, (closure.env,), 0, m.dyn, 0)


def _keyword_arguments(info: LambdaInfo, args: tuple) -> dict[Symbol, object]:
    start = sum(1 for step in info.steps if step.kind in ("required", "optional"))
    tail = args[start:]
    if len(tail) % 2:
        raise LispError("PROGRAM-ERROR",
                        f"odd number of &KEY arguments to {info.display_name()}")
    found: dict[Symbol, object] = {}
    for key, value in zip(tail[0::2], tail[1::2], strict=True):
        found.setdefault(key, value)
    if not info.allow_other_keys and found.get(_ALLOW_OTHER_KEYS, NIL) is NIL:
        unknown = [k for k in found if k not in info.keywords and k is not _ALLOW_OTHER_KEYS]
        if unknown:
            raise LispError("PROGRAM-ERROR",
                            f"unknown &KEY argument {_name(unknown[0])} to {info.display_name()}")
    return found


def _name(key: object) -> str:
    return f":{key.name}" if isinstance(key, Symbol) else repr(key)


def continue_binding(m, closure, args, keys, rib: tuple, index: int, saved_dyn,
                     position: int) -> None:
    """Bind steps[index:], `position` being the next positional argument."""
    steps = closure.info.steps
    while index < len(steps):
        step = steps[index]
        kind = step.kind
        if kind == "required":
            rib = (*rib, m.bind_slot(step.binding, args[position]))
            position += 1
        elif kind == "rest":
            from cram_sfi.lisp.data import lisp_list

            rib = (*rib, m.bind_slot(step.binding, lisp_list(args[position:])))
        else:
            present, value = _argument_for(step, args, keys, position)
            if kind == "optional" and present:
                position += 1
            if not present and step.default is not None:
                if not step.default.simple:
                    m.kont = BindFrame(closure, args, keys, rib, index, saved_dyn, position,
                                       m.kont)
                    m.env = rib
                    m.node = step.default
                    return
                m.env = rib
                value = step.default.value_in(m)
            rib = _bind_with_supplied(m, step, rib, value, present)
        index += 1
    m.env = rib
    if m.dyn is not saved_dyn:
        m.kont = RestoreDynamic(saved_dyn, m.kont)
    m.node = closure.info.body


def _argument_for(step: Step, args: tuple, keys, position: int) -> tuple[bool, object]:
    if step.kind == "optional":
        return (True, args[position]) if position < len(args) else (False, NIL)
    if step.kind == "key":
        if step.keyword in keys:
            return True, keys[step.keyword]
        return False, NIL
    return False, NIL  # aux: always its init form


def _bind_with_supplied(m, step: Step, rib: tuple, value: object, present: bool) -> tuple:
    rib = (*rib, m.bind_slot(step.binding, value))
    if step.supplied is not None:
        rib = (*rib, m.bind_slot(step.supplied, T if present else NIL))
    return rib


class BindFrame(Frame):
    """A default form of a lambda list is being evaluated; then binding goes on."""

    __slots__ = ("closure", "args", "keys", "rib", "index", "saved_dyn", "position")

    def __init__(self, closure, args, keys, rib, index, saved_dyn, position, next_frame):
        self.closure = closure
        self.args = args
        self.keys = keys
        self.rib = rib
        self.index = index
        self.saved_dyn = saved_dyn
        self.position = position
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        step = self.closure.info.steps[self.index]
        rib = _bind_with_supplied(m, step, self.rib, m.value, False)
        continue_binding(m, self.closure, self.args, self.keys, rib, self.index + 1,
                         self.saved_dyn, self.position)


def _allow_other_keys_symbol() -> Symbol:
    from cram_sfi.lisp.data import keyword

    return keyword("ALLOW-OTHER-KEYS")


_ALLOW_OTHER_KEYS = _allow_other_keys_symbol()


def _first_span(node: object, depth: int = 0):
    """The span of the first node under `node` whose form was read from source."""
    if node is None or depth > 6:
        return None
    pos = getattr(getattr(node, "form", None), "pos", None)
    if pos is not None:
        return pos
    for attribute in ("body", "then", "protected", "first"):
        child = getattr(node, attribute, None)
        if isinstance(child, tuple):
            child = child[0] if child else None
        found = _first_span(child, depth + 1)
        if found is not None:
            return found
    return None
