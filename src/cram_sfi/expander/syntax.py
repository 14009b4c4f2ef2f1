"""What every transformer shares: the environment it expands in, the table it registers in, and
the shape checks whose failures become `MacroSyntaxError`s quoting the macro's syntax."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol

from .errors import MacroSyntaxError


class MacroEnvironment(Protocol):
    """What the machine lends a transformer while it expands one form."""

    def macroexpand_1(self, form: object) -> tuple[object, bool]:
        """Expand `form` once (user macros, standard macros, local macrolets, symbol macros)."""
        ...

    def gensym(self, prefix: str = "G") -> Symbol:
        """A fresh uninterned symbol."""
        ...

    def setf_expansion(self, place: Cons) -> object:
        """How the program defines the place `place` (DEFSETF, DEFINE-SETF-EXPANDER): None
        (it does not), another place form it stands for, or the five values of
        GET-SETF-EXPANSION as a tuple (temporaries, values, stores, store form, access form)."""
        ...


Transformer = Callable[[Cons, MacroEnvironment], object]

MACROS: dict[Symbol, Transformer] = {}

DECLARE = cl_symbol("DECLARE")


class Malformed(Exception):
    """Raised by a transformer: `culprit` (a part of the form) has the wrong shape.

    `macro` turns it into a MacroSyntaxError: "NAME: detail" if a detail is given, else
    "NAME: expected <syntax>" with the syntax from the transformer's docstring.
    """

    def __init__(self, culprit: object, detail: str | None = None):
        super().__init__(detail)
        self.culprit = culprit
        self.detail = detail


def macro(name: str, symbol: Symbol | None = None) -> Callable[[Transformer], Transformer]:
    """Register the decorated transformer for CL:`name` (or `symbol`).

    The first line of its docstring is the syntax quoted by its error messages.
    """

    def register(transformer: Transformer) -> Transformer:
        syntax = (transformer.__doc__ or name).splitlines()[0]

        def expand(form: Cons, env: MacroEnvironment) -> object:
            try:
                return transformer(form, env)
            except Malformed as problem:
                message = problem.detail or f"expected {syntax}"
                raise MacroSyntaxError(_offender(problem.culprit, form),
                                       f"{name}: {message}") from None

        expand.__doc__ = transformer.__doc__
        expand.__name__ = transformer.__name__
        MACROS[symbol or cl_symbol(name)] = expand
        return transformer

    return register


def _offender(culprit: object, form: Cons) -> object:
    """The culprit if it is a list with a position, else the whole form."""
    return culprit if isinstance(culprit, Cons) and culprit.pos is not None else form


def proper_items(value: object, culprit: object = None) -> list[object]:
    """The elements of the proper list `value`; anything else is malformed."""
    items = []
    cell = value
    while isinstance(cell, Cons):
        items.append(cell.car)
        cell = cell.cdr
    if cell is not NIL:
        raise Malformed(value if culprit is None else culprit)
    return items


def arguments(form: Cons, minimum: int = 0, maximum: int | None = None) -> list[object]:
    """The forms after the operator, checked to number between `minimum` and `maximum`."""
    items = proper_items(form.cdr, form)
    if len(items) < minimum or (maximum is not None and len(items) > maximum):
        raise Malformed(form)
    return items


def expect(condition: bool, culprit: object, detail: str | None = None) -> None:
    if not condition:
        raise Malformed(culprit, detail)


def is_variable(value: object) -> bool:
    """A symbol that can be bound: not a keyword, T or NIL."""
    return isinstance(value, Symbol) and not value.is_keyword and value not in (T, NIL)


def is_declaration(value: object) -> bool:
    return isinstance(value, Cons) and value.car is DECLARE


def split_declarations(body: list[object]) -> tuple[list[object], list[object]]:
    """(the leading DECLARE forms, the rest of the body)."""
    count = 0
    while count < len(body) and is_declaration(body[count]):
        count += 1
    return body[:count], body[count:]


def symbol_named(value: object, *names: str) -> bool:
    """`value` is a symbol, of any package, whose name is one of `names` (LOOP keywords)."""
    return isinstance(value, Symbol) and value.name in names


def pairs(items: list[object], culprit: object) -> list[tuple[object, object]]:
    """[(a, b), (c, d)] from [a, b, c, d]; an odd count is malformed."""
    expect(len(items) % 2 == 0, culprit)
    return list(zip(items[::2], items[1::2], strict=True))

