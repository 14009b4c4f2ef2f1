"""What only the host can answer: random numbers, the clock, sleeping.

Each answer is the worst case: a fresh symbolic value that may be any answer the host could
give, constrained to its range in the path condition (docs/semantics.md).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL
from cram_sfi.machine.builtins.numbers import REAL_TYPES
from cram_sfi.machine.builtins.random_states import require_random_state
from cram_sfi.machine.builtins.registry import type_error
from cram_sfi.machine.primitives import primitive
from cram_sfi.machine.symbolic import SYMBOLIC
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import Sym


def fresh_in_range(m, sort: str, name: str, low: object, high: object = None,
                   high_included: bool = True) -> Sym:
    """A fresh symbolic number with low <= it (and it <= high, or < high), on this path."""
    value = m.fresh(sort, name)
    m.path = m.path.add(SYMBOLIC[">="](value, low))
    if high is not None:
        m.path = m.path.add(SYMBOLIC["<=" if high_included else "<"](value, high))
    return value


def _deliver(m, value: object) -> None:
    m.value = value
    m.mv = None


@primitive("RANDOM", 1, 2)
def random(m, args, node) -> None:
    """(random limit [state]): any integer in [0, limit), or any real for a float limit."""
    limit = args[0]
    if len(args) == 2:
        require_random_state(args[1])
    if type(limit) is Sym:
        raise IncompletePath("RANDOM of a symbolic limit")
    if limit == 1 and type(limit) is int:
        _deliver(m, 0)  # the only answer
        return
    if type(limit) is int and limit > 0:
        sort = "int"
    elif isinstance(limit, float) and limit > 0:
        sort = "real"
    else:
        raise type_error(limit, "(OR (INTEGER 1) (FLOAT (0.0)))")
    _deliver(m, fresh_in_range(m, sort, "RANDOM", 0, limit, high_included=False))


def _define_clock(name: str) -> None:
    def read_clock(m, args, node) -> None:
        _deliver(m, fresh_in_range(m, "int", name, 0))

    read_clock.__name__ = name.lower().replace("-", "_")
    primitive(name, 0, 0)(read_clock)


for _clock in ("GET-UNIVERSAL-TIME", "GET-INTERNAL-REAL-TIME", "GET-INTERNAL-RUN-TIME"):
    _define_clock(_clock)


# GET-DECODED-TIME's values: (name, low, high) of each integer field; then daylight-p and zone.
DECODED_FIELDS = (("SECOND", 0, 59), ("MINUTE", 0, 59), ("HOUR", 0, 23), ("DATE", 1, 31),
                  ("MONTH", 1, 12), ("YEAR", 1900, None), ("DAY", 0, 6))


@primitive("GET-DECODED-TIME", 0, 0)
def get_decoded_time(m, args, node) -> None:
    """Nine values, each any the host could give (a date is not checked against its month)."""
    fields = [fresh_in_range(m, "int", name, low, high) for name, low, high in DECODED_FIELDS]
    daylight = m.fresh("bool", "DAYLIGHT-P")
    zone = fresh_in_range(m, "real", "TIME-ZONE", -24, 24)
    m.mv = (*fields, daylight, zone)
    m.value = fields[0]


@primitive("SLEEP", 1, 1)
def sleep(m, args, node) -> None:
    """(sleep seconds): returns NIL at once."""
    seconds = args[0]
    if type(seconds) is not Sym and not (isinstance(seconds, REAL_TYPES) and seconds >= 0):
        raise type_error(seconds, "(REAL 0)")
    _deliver(m, NIL)
