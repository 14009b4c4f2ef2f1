"""What the Lisp of SBCL's own packages (prelude/06-sbcl.lisp) cannot write itself: floats'
infinities, what a function or a class knows of itself, and the views of a readtable that
SBCL's internals give (named-readtables reads them). The operations the machine does
not model are in machine/sbcl.py.
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    lisp_list,
)
from cram_sfi.machine.builtins.registry import builtin, type_error
from cram_sfi.machine.values import Closure, ConditionClass, NativeFunction
from cram_sfi.reader.readtable import Readtable, StandardMacro


@builtin("SFI-IMPL:%INFINITY")
def infinity(format_name: object, sign: object) -> float:
    """(%infinity 'single-float|'double-float sign): the infinity of that sign."""
    value = float("inf") if sign > 0 else float("-inf")
    return SingleFloat(value) if format_name is cl_symbol("SINGLE-FLOAT") else value


def _require_float(value: object) -> float:
    if not isinstance(value, float):
        raise type_error(value, "FLOAT")
    return value


@builtin("SB-EXT:FLOAT-INFINITY-P")
def float_infinity_p(value: object) -> Symbol:
    number = _require_float(value)
    return T if number in (float("inf"), float("-inf")) else NIL


@builtin("SB-EXT:FLOAT-NAN-P")
def float_nan_p(value: object) -> Symbol:
    number = _require_float(value)
    return T if number != number else NIL


@builtin("SFI-IMPL:%FUN-NAME")
def fun_name(function: object) -> object:
    """A function's name, (SETF name) for a setf function, NIL for an anonymous one; for one
    of the reader's own macro functions, the name of its reader method as a string."""
    if isinstance(function, StandardMacro):
        return function.name.upper().replace("_", "-")
    if not isinstance(function, Closure | NativeFunction):
        raise type_error(function, "FUNCTION")
    name = function.lisp_function_name
    if isinstance(name, tuple):
        return lisp_list([cl_symbol("SETF"), name[1]])
    return NIL if name is None else name


@builtin("SB-INTROSPECT:FUNCTION-LAMBDA-LIST")
def function_lambda_list(function: object) -> object:
    """(sb-introspect:function-lambda-list function): the parameters of a function written in
    Lisp, without their default forms; NIL for a native one."""
    if isinstance(function, NativeFunction):
        return NIL
    if not isinstance(function, Closure):
        raise type_error(function, "FUNCTION")
    items: list[object] = []
    mode = "required"
    for step in function.info.steps:
        if step.kind == "aux":
            break
        if step.kind != mode:
            mode = step.kind
            items.append(cl_symbol("&" + mode.upper()))
        variable = step.binding.symbol
        if step.kind == "key" and step.keyword.name != variable.name:
            items.append(lisp_list([lisp_list([step.keyword, variable])]))
        else:
            items.append(variable)
    if function.info.allow_other_keys:
        items.append(cl_symbol("&ALLOW-OTHER-KEYS"))
    return lisp_list(items)


@builtin("SFI-IMPL:%CLASS-SLOTS-AND-INITARGS")
def class_slots_and_initargs(cls: object) -> object:
    """The names of the slots of a class (its own and inherited ones), and their initargs:
    a list of (name . initargs)."""
    if not hasattr(cls, "all_slots"):
        raise type_error(cls, "CLASS")
    return lisp_list([Cons(slot.name, lisp_list(slot.initargs)) for slot in cls.all_slots()])


@builtin("SFI-IMPL:%CONDITION-CLASS-P")
def condition_class_p(value: object) -> Symbol:
    return T if isinstance(value, ConditionClass) else NIL



def _require_readtable(readtable: object) -> Readtable:
    if not isinstance(readtable, Readtable):
        raise type_error(readtable, "READTABLE")
    return readtable


@builtin("SFI-IMPL:%READTABLE-MACROS")
def readtable_macros(readtable: object) -> object:
    """The macro characters of a readtable and their functions: a list of (char . function)."""
    table = _require_readtable(readtable)
    return lisp_list([Cons(Char(ord(char)), function)
                      for char, function in sorted(table.macros.items())])


@builtin("SFI-IMPL:%READTABLE-DISPATCH-TABLES")
def readtable_dispatch_tables(readtable: object) -> object:
    """The dispatch tables of a readtable: a list of (char (sub-char . function)...)."""
    table = _require_readtable(readtable)
    return lisp_list([Cons(Char(ord(char)),
                           lisp_list([Cons(Char(ord(sub)), function)
                                      for sub, function in sorted(subs.items())]))
                      for char, subs in sorted(table.dispatch.items())])

