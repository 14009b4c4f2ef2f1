"""How native builtins are declared, called and how they report Lisp errors.

A builtin is a Python function over Lisp values (see `cram_sfi.lisp.data`). It receives the Lisp
arguments positionally, keyword arguments included as they appear (`:test`, `x`, ...): use
`parse_keywords`. It returns one Lisp value, or `Values(...)` for multiple values.

Builtins never call back into Lisp (no closures as arguments): functions that take a function
(`mapcar`, `member :test`, `sort`, ...) are written in the Lisp prelude instead.

A builtin that needs the machine (the heap, the output stream, the package registry) is declared
with `context=True` and receives a `BuiltinContext` as its first argument.

A Lisp error is reported by raising `LispError`; the machine turns it into a condition signalled at
the call site, which handlers see. Arity is checked by the machine from the Python signature.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from cram_sfi.lisp.data import COMMON_LISP, NIL, Symbol
from cram_sfi.lisp.errors import LispError
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.solver.terms import is_opaque


class HeapArgument(LispError):
    """A TYPE-ERROR for a non-simple array (`heap_arrays.HeapArray`) given to a builtin that
    does not take one: the machine calls the builtin again with a simple copy of the array
    (a builtin must raise it before any side effect)."""


class DeferToLisp(Exception):
    """Raised by a builtin (before any side effect) for arguments only Lisp code can handle
    (a hash table with a test written in Lisp): the machine calls the Lisp function
    `function_name` ("PKG:NAME") with the same arguments instead."""

    def __init__(self, function_name: str):
        super().__init__(function_name)
        self.function_name = function_name


def type_error(datum: object, expected_type: str) -> Exception:
    """The TYPE-ERROR for `datum` not being of `expected_type` (a CL type name). For a value
    of unknown shape, instead: the request that it take a shape of that type (see
    machine/shapes.py), or, for a type no shape is made for, the end of the path as
    incomplete (the value may well be of that type: an error would be a false finding)."""
    if is_opaque(datum):
        from cram_sfi.machine.shapes import NeedsShape, shape_class_of_type
        from cram_sfi.machine.values import IncompletePath

        shape_class = shape_class_of_type(expected_type)
        if shape_class is None:
            return IncompletePath(f"a value of unknown shape where a {expected_type} is needed")
        return NeedsShape(datum, shape_class)
    end = _unknown_end(datum)
    if end is not datum and expected_type in ("LIST", "SEQUENCE", "CONS"):
        from cram_sfi.machine.shapes import NeedsShape

        return NeedsShape(end, "LIST")
    return plain_type_error(datum, expected_type)


def _unknown_end(datum: object) -> object:
    """A list that ends in a value of unknown shape is not known to be improper: that value is
    what must take a shape (the rest of a list: a list)."""
    from cram_sfi.lisp.data import Cons

    if type(datum) is not Cons:
        return datum
    tail = datum
    while type(tail) is Cons:
        tail = tail.cdr
    return tail if is_opaque(tail) else datum


def plain_type_error(datum: object, expected_type: str) -> LispError:
    """The TYPE-ERROR for `datum` not being of `expected_type`, whatever `datum` is."""
    from cram_sfi.lisp.data import cl_symbol
    from cram_sfi.lisp.printer import prin1_to_string

    error_class = HeapArgument if type(datum) is HeapArray else LispError
    return error_class(
        "TYPE-ERROR",
        f"The value {prin1_to_string(datum, pretty=False)} is not of type {expected_type}",
        DATUM=datum,
        EXPECTED_TYPE=cl_symbol(expected_type) if expected_type in COMMON_LISP.external
        else NIL,
    )


@dataclass(frozen=True, slots=True)
class Values:
    """Multiple values returned by a builtin; `Values(())` is no value (reads as NIL)."""

    items: tuple[object, ...]


class BuiltinContext(Protocol):
    """What a `context=True` builtin may use of the machine during one call."""

    def heap_get(self, location: int) -> object: ...
    def heap_set(self, location: int, value: object) -> None: ...
    def allocate(self, value: object) -> int: ...
    def write_output(self, text: str) -> None: ...
    def current_package(self): ...
    def registry(self): ...
    def gensym_counter_next(self) -> int: ...
    def fresh(self, sort: str, base: str) -> object: ...


@dataclass(frozen=True, slots=True)
class Builtin:
    symbol_name: str          # "CAR" (COMMON-LISP) or "PKG:NAME"
    function: Callable[..., object]
    min_args: int
    max_args: int | None      # None: any number (a *args parameter)
    context: bool
    # Its result depends on its arguments alone (no side effect): it may be constant-folded. A
    # pure builtin with a context uses it only to read arrays that live in the heap, which
    # literal arguments never are.
    pure: bool

    def lisp_name(self) -> str:
        return self.symbol_name


BUILTINS: dict[str, Builtin] = {}


def builtin(name: str, *, context: bool = False, pure: bool | None = None) -> Callable:
    """Register the decorated function as the Lisp function `name`."""

    def register(function: Callable[..., object]) -> Callable[..., object]:
        min_args, max_args = _arity(function, skip=1 if context else 0)
        if name in BUILTINS:
            raise ValueError(f"builtin {name} defined twice")
        BUILTINS[name] = Builtin(name, function, min_args, max_args, context,
                                 (not context) if pure is None else pure)
        return function

    return register


def _arity(function: Callable[..., object], skip: int) -> tuple[int, int | None]:
    parameters = list(inspect.signature(function).parameters.values())[skip:]
    required = sum(1 for p in parameters
                   if p.kind == p.POSITIONAL_OR_KEYWORD and p.default is p.empty)
    if any(p.kind == p.VAR_POSITIONAL for p in parameters):
        return required, None
    return required, sum(1 for p in parameters if p.kind == p.POSITIONAL_OR_KEYWORD)


def parse_keywords(args: tuple[object, ...] | list[object], allowed: tuple[str, ...],
                   function_name: str) -> dict[str, object]:
    """Keyword arguments `:name value ...` as {"NAME": value}; unknown or odd ones are errors."""
    if len(args) % 2:
        raise LispError("PROGRAM-ERROR", f"odd number of keyword arguments to {function_name}")
    result: dict[str, object] = {}
    for key, value in zip(args[0::2], args[1::2], strict=True):
        if not (isinstance(key, Symbol) and key.is_keyword and key.name in allowed):
            raise LispError("PROGRAM-ERROR",
                            f"unknown keyword argument {key!r} to {function_name}")
        result.setdefault(key.name, value)
    return result
