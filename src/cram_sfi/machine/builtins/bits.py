"""Integers as bits: the LOG* functions, ASH, BOOLE, and byte specifiers with LDB and DPB.

Integers are in two's complement with infinitely many sign bits, as Python's `int` already is.
A byte specifier is the cons (size . position), as SBCL makes it, so `(byte 8 0)` is a CONS.
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from functools import reduce

from cram_sfi.lisp.data import NIL, Cons, T, as_bool
from cram_sfi.machine.builtins.numbers import require_integer
from cram_sfi.machine.builtins.registry import builtin, type_error


def require_index(value: object) -> int:
    """A non-negative integer (an UNSIGNED-BYTE: a bit index, a shift inside a byte)."""
    if type(value) is not int or value < 0:
        raise type_error(value, "UNSIGNED-BYTE")
    return value


# --- logical operations -------------------------------------------------------------------------

def _define_variadic(name: str, combine: Callable[[int, int], int], identity: int) -> None:
    def apply(*integers: object) -> int:
        return reduce(combine, map(require_integer, integers), identity)

    apply.__name__ = f"lisp_{name.lower()}"
    builtin(name)(apply)


def _eqv(a: int, b: int) -> int:
    return ~(a ^ b)


for _name, _combine, _identity in (("LOGAND", operator.and_, -1), ("LOGIOR", operator.or_, 0),
                                   ("LOGXOR", operator.xor, 0), ("LOGEQV", _eqv, -1)):
    _define_variadic(_name, _combine, _identity)


# BOOLE's operations, by the value of their BOOLE-* constant (SBCL numbers them 0 to 15).
BOOLE_OPERATIONS: tuple[Callable[[int, int], int], ...] = (
    lambda a, b: 0,              # BOOLE-CLR
    lambda a, b: -1,             # BOOLE-SET
    lambda a, b: a,              # BOOLE-1
    lambda a, b: b,              # BOOLE-2
    lambda a, b: ~a,             # BOOLE-C1
    lambda a, b: ~b,             # BOOLE-C2
    operator.and_,               # BOOLE-AND
    operator.or_,                # BOOLE-IOR
    operator.xor,                # BOOLE-XOR
    _eqv,                        # BOOLE-EQV
    lambda a, b: ~(a & b),       # BOOLE-NAND
    lambda a, b: ~(a | b),       # BOOLE-NOR
    lambda a, b: ~a & b,         # BOOLE-ANDC1
    lambda a, b: a & ~b,         # BOOLE-ANDC2
    lambda a, b: ~a | b,         # BOOLE-ORC1
    lambda a, b: a | ~b,         # BOOLE-ORC2
)
BOOLE_CONSTANTS = ("CLR", "SET", "1", "2", "C1", "C2", "AND", "IOR", "XOR", "EQV", "NAND", "NOR",
                   "ANDC1", "ANDC2", "ORC1", "ORC2")


def _define_binary(name: str, operation: Callable[[int, int], int]) -> None:
    def apply(a: object, b: object) -> int:
        return operation(require_integer(a), require_integer(b))

    apply.__name__ = f"lisp_{name.lower()}"
    builtin(name)(apply)


for _suffix in ("NAND", "NOR", "ANDC1", "ANDC2", "ORC1", "ORC2"):
    _define_binary(f"LOG{_suffix}", BOOLE_OPERATIONS[BOOLE_CONSTANTS.index(_suffix)])


@builtin("BOOLE")
def lisp_boole(op: object, a: object, b: object) -> int:
    """(boole op integer-1 integer-2): `op` is the value of one of the BOOLE-* constants."""
    if type(op) is not int or not 0 <= op < len(BOOLE_OPERATIONS):
        raise type_error(op, "(UNSIGNED-BYTE 4)")
    return BOOLE_OPERATIONS[op](require_integer(a), require_integer(b))


@builtin("LOGNOT")
def lisp_lognot(integer: object) -> int:
    return ~require_integer(integer)


@builtin("LOGTEST")
def lisp_logtest(a: object, b: object) -> object:
    return as_bool(require_integer(a) & require_integer(b) != 0)


@builtin("LOGBITP")
def lisp_logbitp(index: object, integer: object) -> object:
    return as_bool(require_integer(integer) >> require_index(index) & 1)


@builtin("LOGCOUNT")
def lisp_logcount(integer: object) -> int:
    """The number of one bits of a non-negative integer, of zero bits of a negative one."""
    value = require_integer(integer)
    return (value if value >= 0 else ~value).bit_count()


@builtin("INTEGER-LENGTH")
def lisp_integer_length(integer: object) -> int:
    value = require_integer(integer)
    return (value if value >= 0 else ~value).bit_length()


@builtin("ASH")
def lisp_ash(integer: object, count: object) -> int:
    value, shift = require_integer(integer), require_integer(count)
    return value << shift if shift >= 0 else value >> -shift


# --- bytes --------------------------------------------------------------------------------------

@builtin("BYTE")
def lisp_byte(size: object, position: object) -> Cons:
    """(byte size position): the byte specifier (size . position)."""
    return Cons(require_index(size), require_index(position))


def byte_spec(bytespec: object) -> tuple[int, int]:
    """(size, position) of a byte specifier."""
    if not (isinstance(bytespec, Cons) and type(bytespec.car) is int
            and type(bytespec.cdr) is int):
        raise type_error(bytespec, "CONS")
    return require_index(bytespec.car), require_index(bytespec.cdr)


@builtin("BYTE-SIZE")
def lisp_byte_size(bytespec: object) -> int:
    return byte_spec(bytespec)[0]


@builtin("BYTE-POSITION")
def lisp_byte_position(bytespec: object) -> int:
    return byte_spec(bytespec)[1]


def field_mask(bytespec: object) -> int:
    """The byte's bits set, in their place."""
    size, position = byte_spec(bytespec)
    return ((1 << size) - 1) << position


@builtin("LDB")
def lisp_ldb(bytespec: object, integer: object) -> int:
    size, position = byte_spec(bytespec)
    return require_integer(integer) >> position & ((1 << size) - 1)


@builtin("LDB-TEST")
def lisp_ldb_test(bytespec: object, integer: object) -> object:
    return T if lisp_ldb(bytespec, integer) else NIL


@builtin("MASK-FIELD")
def lisp_mask_field(bytespec: object, integer: object) -> int:
    return require_integer(integer) & field_mask(bytespec)


@builtin("DEPOSIT-FIELD")
def lisp_deposit_field(newbyte: object, bytespec: object, integer: object) -> int:
    mask = field_mask(bytespec)
    return require_integer(integer) & ~mask | require_integer(newbyte) & mask


@builtin("DPB")
def lisp_dpb(newbyte: object, bytespec: object, integer: object) -> int:
    position = byte_spec(bytespec)[1]
    return lisp_deposit_field(require_integer(newbyte) << position, bytespec, integer)


# The helpers of the places (ldb bytespec place) and (mask-field bytespec place): the new
# integer, from the old one and the value stored (see expander/places.py).

@builtin("SFI-IMPL:WITH-LDB")
def with_ldb(integer: object, new: object, bytespec: object) -> int:
    return lisp_dpb(new, bytespec, integer)


@builtin("SFI-IMPL:WITH-MASK-FIELD")
def with_mask_field(integer: object, new: object, bytespec: object) -> int:
    return lisp_deposit_field(new, bytespec, integer)
