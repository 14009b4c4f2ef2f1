"""Building expansions: the symbols they use and list builders that keep source positions.

Every list an expansion builds carries the span of the macro form it came from (`pos`) and, for
each element that is itself a read list, that element's span (`car_pos`), so errors found later in
an expansion still point into the user's source.
"""

from __future__ import annotations

from fractions import Fraction

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    LispVector,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    span_of,
)

from .syntax import is_declaration

QUOTE = cl_symbol("QUOTE")

# The SFI-IMPL functions expansions call (places.py and loop.py say what each does).
IMPL = {name: impl_symbol(name) for name in (
    "PUTHASH", "SET-SLOT-VALUE", "WITH-CAR", "WITH-CDR", "WITH-NTH", "WITH-NTHCDR",
    "WITH-GETF", "WITH-ELT", "WITH-AREF", "WITH-ROW-MAJOR-AREF", "WITHOUT-PROPERTY",
    "HASH-TABLE-PAIRS", "WITH-LDB", "WITH-MASK-FIELD", "%PACKAGE-SYMBOLS")}


def form(origin: object, *items: object, tail: object = NIL) -> object:
    """The list of `items` (ending in `tail`), positioned at the macro form `origin`.

    Each cell gets `origin`'s span; an element that is a read list gives its own span as the
    cell's `car_pos`, and the operator (first element) defaults to `origin`'s operator span.
    """
    span = span_of(origin)
    result = tail
    for index in reversed(range(len(items))):
        item = items[index]
        item_span = span_of(item)
        if index == 0 and item_span is None and isinstance(origin, Cons):
            item_span = origin.car_pos
        result = Cons(item, result, span, item_span)
    return result


def call(origin: object, operator: str | Symbol, *arguments: object) -> object:
    """`(operator arguments...)`; a string operator names a CL symbol."""
    head = cl_symbol(operator) if isinstance(operator, str) else operator
    return form(origin, head, *arguments)


def quoted(origin: object, value: object) -> object:
    """`'value`, or `value` itself when it evaluates to itself."""
    return value if is_self_evaluating(value) else call(origin, "QUOTE", value)


def progn(origin: object, body: list[object]) -> object:
    """One form evaluating `body` in order: NIL, the single form, or `(progn body...)`."""
    if not body:
        return NIL
    if len(body) == 1:
        return body[0]
    return call(origin, "PROGN", *body)


def let(origin: object, operator: str, bindings: list[tuple[Symbol, object]],
        body: list[object]) -> object:
    """`(let ((var value)...) body...)` (or LET*); just the body when it binds and declares
    nothing."""
    if not bindings and not any(is_declaration(item) for item in body):
        return progn(origin, body)
    binding_list = form(origin, *(form(origin, var, value) for var, value in bindings))
    return call(origin, operator, binding_list, *body)


def is_self_evaluating(value: object) -> bool:
    """Numbers, strings, characters, vectors, keywords, T and NIL evaluate to themselves."""
    if isinstance(value, Symbol):
        return value.is_keyword or value in (T, NIL)
    return isinstance(value, (int, float, Fraction, str, Char, LispVector))


def is_constant(value: object) -> bool:
    """A form whose value cannot change and whose evaluation has no effect."""
    return is_self_evaluating(value) or (isinstance(value, Cons) and value.car is QUOTE)

