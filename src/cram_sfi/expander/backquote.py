"""Backquote: the reader's (QUASIQUOTE x), (UNQUOTE x) and (UNQUOTE-SPLICING x) markers
expanded into LIST, LIST*, CONS, APPEND, VECTOR and QUOTE forms.

Nested backquotes count depth: a comma belongs to the innermost backquote, and an inner
backquote's template comes out as data (again QUASIQUOTE/UNQUOTE lists, expanded when that data
is evaluated as code). A `,@` in the last position shares the spliced list, as CL allows.
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    NIL,
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Cons,
    LispVector,
    Symbol,
    cl_symbol,
    lisp_list,
)

from .forms import QUOTE, call, form, quoted
from .syntax import MacroEnvironment, Malformed, arguments, macro

MARKERS = (QUASIQUOTE, UNQUOTE, UNQUOTE_SPLICING)
LIST, LIST_STAR, CONS, APPEND, VECTOR = map(cl_symbol, ("LIST", "LIST*", "CONS", "APPEND",
                                                        "VECTOR"))


@macro("QUASIQUOTE", QUASIQUOTE)
def quasiquote(whole: Cons, env: MacroEnvironment) -> object:
    """`template

    Builds the template, evaluating each `,form` and splicing each `,@form`.
    """
    (template,) = arguments(whole, 1, 1)
    return _template(whole, template, 1)


@macro("UNQUOTE", UNQUOTE)
def unquote(whole: Cons, env: MacroEnvironment) -> object:
    """,form

    Only valid inside a backquote template.
    """
    raise Malformed(whole, "a comma is only valid inside a backquote")


@macro("UNQUOTE-SPLICING", UNQUOTE_SPLICING)
def unquote_splicing(whole: Cons, env: MacroEnvironment) -> object:
    """,@form

    Only valid inside a backquote template.
    """
    raise Malformed(whole, "a comma is only valid inside a backquote")


def _marker_argument(template: Cons) -> object:
    """x from (QUASIQUOTE x), (UNQUOTE x) or (UNQUOTE-SPLICING x)."""
    if not (isinstance(template.cdr, Cons) and template.cdr.cdr is NIL):
        raise Malformed(template)
    return template.cdr.car


def _template(origin: Cons, template: object, depth: int) -> object:
    """A form building `template` at backquote `depth` (1: commas here are evaluated)."""
    if not _has_unquote(template, depth):
        return quoted(origin, template)
    if isinstance(template, LispVector):
        return _vector(origin, _template(origin, lisp_list(template.items), depth))
    if template.car in MARKERS:
        return _marked(origin, template, depth)
    return _list_template(origin, template, depth)


def _marked(origin: Cons, template: Cons, depth: int) -> object:
    """A comma or an inner backquote: evaluate it here, or keep it as data one level down."""
    argument = _marker_argument(template)
    if template.car is QUASIQUOTE:
        inner = _template(origin, argument, depth + 1)
    elif depth > 1:
        inner = _template(origin, argument, depth - 1)
    elif template.car is UNQUOTE:
        return argument
    else:
        raise Malformed(template, "`,@form` is only valid inside a list")
    return _cons_onto(origin, quoted(origin, template.car), _cons_onto(origin, inner, None))


def _list_template(origin: Cons, template: Cons, depth: int) -> object:
    """The elements, each one item or a spliced `,@form`, then the tail (a dotted `. ,form`)."""
    segments: list[tuple[bool, object]] = []
    cell: object = template
    while isinstance(cell, Cons) and (cell is template or cell.car not in MARKERS):
        element = cell.car
        if isinstance(element, Cons) and element.car is UNQUOTE_SPLICING and depth == 1:
            segments.append((True, _marker_argument(element)))
        elif depth == 2 and _is_comma_of_splice(element):
            segments.append((True, _commas_around_each(origin, element)))
        else:
            segments.append((False, _template(origin, element, depth)))
        cell = cell.cdr
    if isinstance(cell, Cons) and cell.car is UNQUOTE_SPLICING and depth == 1:
        raise Malformed(cell, "`,@form` is not allowed after a dot")
    built = None if cell is NIL else _template(origin, cell, depth)
    for spliced, segment in reversed(segments):
        built = _append_onto(origin, segment, built) if spliced else _cons_onto(origin, segment,
                                                                                  built)
    return built


def _is_comma_of_splice(element: object) -> bool:
    """`,,@form` or `,@,@form` in an inner backquote's list: (UNQUOTE (UNQUOTE-SPLICING x))."""
    return isinstance(element, Cons) and element.car in (UNQUOTE, UNQUOTE_SPLICING) \
        and isinstance(element.cdr, Cons) and isinstance(element.cdr.car, Cons) \
        and element.cdr.car.car is UNQUOTE_SPLICING


def _commas_around_each(origin: Cons, element: Cons) -> object:
    """For `,,@form` in an inner template: the list form's items, each under the inner comma
    (`(,,@(list a b))` builds `(,a ,b)`, as CLHS 2.4.6 has it)."""
    item = Symbol("ITEM")
    comma = call(origin, "LIST", quoted(origin, element.car), item)
    function = call(origin, "FUNCTION", call(origin, "LAMBDA", lisp_list([item]), comma))
    return call(origin, "MAPCAR", function, _marker_argument(element.cdr.car))


def _cons_onto(origin: Cons, item: object, rest: object | None) -> object:
    """A form for (item . rest) (rest None is NIL), folding constants and merging LIST forms."""
    if _is_constant_form(item) and (rest is None or _is_constant_form(rest)):
        tail = NIL if rest is None else _constant_value(rest)
        return quoted(origin, Cons(_constant_value(item), tail))
    if rest is None:
        return call(origin, "LIST", item)
    if isinstance(rest, Cons) and rest.car in (LIST, LIST_STAR):
        return form(origin, rest.car, item, tail=rest.cdr)
    if isinstance(rest, Cons) and rest.car is CONS:
        return form(origin, LIST_STAR, item, tail=rest.cdr)
    return call(origin, "CONS", item, rest)


def _append_onto(origin: Cons, spliced: object, rest: object | None) -> object:
    """A form appending the list `spliced` to rest (shared when it is the last segment)."""
    if rest is None:
        return spliced
    if isinstance(rest, Cons) and rest.car is APPEND:
        return form(origin, APPEND, spliced, tail=rest.cdr)
    return call(origin, "APPEND", spliced, rest)


def _vector(origin: Cons, items: object) -> object:
    """A form building a simple vector from the list form `items`."""
    if isinstance(items, Cons) and items.car is LIST:
        return form(origin, VECTOR, tail=items.cdr)
    return call(origin, "APPLY", call(origin, "FUNCTION", VECTOR), items)


def _is_constant_form(value: object) -> bool:
    """Quoted data or a self-evaluating atom (what `quoted` returns)."""
    if isinstance(value, Cons):
        return value.car is QUOTE
    return quoted(None, value) is value


def _constant_value(value: object) -> object:
    return value.cdr.car if isinstance(value, Cons) else value


def _has_unquote(template: object, depth: int) -> bool:
    """Does a comma in `template` belong to the backquote at `depth`?"""
    if isinstance(template, LispVector):
        return any(_has_unquote(item, depth) for item in template.items)
    if not isinstance(template, Cons):
        return False
    if template.car in MARKERS and isinstance(template.cdr, Cons):
        change = 1 if template.car is QUASIQUOTE else -1
        if depth + change == 0:
            return True
        return _has_unquote(template.cdr.car, depth + change)
    return _has_unquote(template.car, depth) or _has_unquote(template.cdr, depth)
