"""Which forms CONSTANTP calls constant: SBCL's answers, folding calls as its compiler does.

A form is constant when it is self-evaluating, a constant variable (NIL, T, keywords and
DEFCONSTANTs), a QUOTE form, a PROGN, IF or THE of constant forms, or a call of a builtin with
no side effect on constant forms that folds: the call succeeds and returns no fresh list,
string or vector (those SBCL does not fold: `(list 1)`, `(reverse '(1))`, `(string 'x)`),
except that BYTE's byte specifiers (conses) fold.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, LispVector, Symbol, T, cl_symbol, is_list, iter_list
from cram_sfi.machine.builtins.registry import Builtin, LispError, Values
from cram_sfi.machine.values import NativeFunction

NOT_CONSTANT = object()
QUOTE, PROGN, IF, THE = (cl_symbol(name) for name in ("QUOTE", "PROGN", "IF", "THE"))


def is_constant_form(image, form: object) -> bool:
    return constant_value(image, form) is not NOT_CONSTANT


def constant_value(image, form: object) -> object:
    """The value of a constant form, or NOT_CONSTANT."""
    if isinstance(form, Symbol):
        if form is NIL or form is T or form.is_keyword:
            return form
        return image.constants.get(form, NOT_CONSTANT)
    if not isinstance(form, Cons):
        return form
    if not is_list(form.cdr):
        return NOT_CONSTANT
    head, arguments = form.car, list(iter_list(form.cdr))
    if head is QUOTE:
        return arguments[0] if len(arguments) == 1 else NOT_CONSTANT
    if head is THE:
        return constant_value(image, arguments[1]) if len(arguments) == 2 else NOT_CONSTANT
    values = [constant_value(image, argument) for argument in arguments]
    if NOT_CONSTANT in values:
        return NOT_CONSTANT
    if head is PROGN:
        return values[-1] if values else NIL
    if head is IF:
        return _if_value(values)
    return _folded_call(image.functions.get(head) if isinstance(head, Symbol) else None, values)


def _if_value(values: list[object]) -> object:
    if not 2 <= len(values) <= 3:
        return NOT_CONSTANT
    return values[1] if values[0] is not NIL else (values[2] if len(values) == 3 else NIL)


def _folded_call(function: object, values: list[object]) -> object:
    builtin = function.implementation if isinstance(function, NativeFunction) else None
    if not isinstance(builtin, Builtin) or not builtin.pure or len(values) < builtin.min_args \
            or (builtin.max_args is not None and len(values) > builtin.max_args):
        return NOT_CONSTANT
    try:
        result = builtin.function(_LITERALS, *values) if builtin.context \
            else builtin.function(*values)
    except LispError:
        return NOT_CONSTANT
    if isinstance(result, Values):
        result = result.items[0] if result.items else NIL
    if isinstance(result, Cons | str | LispVector) and builtin.symbol_name != "BYTE":
        return NOT_CONSTANT
    return result


class _LiteralsOnly:
    """The context a pure builtin is folded with: literal arguments have no heap."""

    def heap_get(self, location: int) -> object:
        raise LispError("SIMPLE-ERROR", "no heap while folding constants")


_LITERALS = _LiteralsOnly()
