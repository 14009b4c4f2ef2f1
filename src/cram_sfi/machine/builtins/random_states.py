"""Random states. RANDOM's numbers are the worst case, any number in range (machine/host.py),
so a random state has no contents: every one stands for whatever state the host might have."""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, T, as_bool
from cram_sfi.machine.builtins.registry import builtin, type_error


class RandomState:
    """A RANDOM-STATE object (opaque: none holds anything the analysis could see)."""

    __slots__ = ()

    def lisp_print(self, escape: bool) -> str:
        return "#<RANDOM-STATE>"


def require_random_state(value: object) -> RandomState:
    if type(value) is not RandomState:
        raise type_error(value, "RANDOM-STATE")
    return value


@builtin("MAKE-RANDOM-STATE", pure=False)
def make_random_state(state: object = NIL) -> RandomState:
    """(make-random-state [state]): a copy of `state` (NIL: of *random-state*), or a fresh
    state (T)."""
    if state is not NIL and state is not T:
        require_random_state(state)
    return RandomState()


@builtin("RANDOM-STATE-P")
def random_state_p(value: object) -> object:
    return as_bool(type(value) is RandomState)
