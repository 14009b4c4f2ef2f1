"""Functions that drive the machine: calling, values, conditions, definitions, symbols.

Each takes `(m, args, node)` and leaves its value in the registers (or continues the machine
with a tail call), like a node's eval. Builtins that only compute a value live in `builtins/`.
"""

from __future__ import annotations

from functools import partial

from cram_sfi.lisp.data import (
    NIL,
    Cons,
    Package,
    Pathname,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    is_list,
    iter_list,
    lisp_list,
)
from cram_sfi.machine.builtins.numbers import number_subtypep, number_type_of
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.constant_forms import is_constant_form
from cram_sfi.machine.nodes import Apply, UserCall
from cram_sfi.machine.shapes import NeedsShape, shaped, take_shape
from cram_sfi.machine.state import TraceEvent
from cram_sfi.machine.streams import LispStream
from cram_sfi.machine.symbolic import numeric_type_condition
from cram_sfi.machine.values import Closure, ConditionObject, NativeFunction
from cram_sfi.reader.readtable import Readtable
from cram_sfi.solver.terms import Sym, is_opaque

PRIMITIVES: dict[str, object] = {}


def primitive(name: str, min_args: int = 0, max_args: int | None = None):
    def register(function):
        from cram_sfi.machine.machine import Primitive

        PRIMITIVES[name] = Primitive(name, function, min_args, max_args)
        return function
    return register


def _return(m, value: object) -> None:
    m.value = value
    m.mv = None


def _continue(m, value: object) -> None:
    """A ContinueWith target that just delivers the value."""
    _return(m, value)


# -- calling ------------------------------------------------------------------------------------

@primitive("FUNCALL", 1)
def funcall(m, args, node) -> None:
    m.apply(_function_designator(m, args[0]), tuple(args[1:]), node)


@primitive("APPLY", 1)
def apply_(m, args, node) -> None:
    spread = args[-1]
    if not is_list(spread):
        raise LispError("TYPE-ERROR", "APPLY: the last argument must be a list", DATUM=spread,
                        EXPECTED_TYPE=cl_symbol("LIST"))
    m.apply(_function_designator(m, args[0]), (*args[1:-1], *iter_list(spread)), node)


def _function_designator(m, value: object) -> object:
    if isinstance(value, Symbol):
        function = m.image.functions.get(value)
        if function is None:
            return m.image.function_object(value)
        return function
    return value


@primitive("VALUES")
def values(m, args, node) -> None:
    m.value = args[0] if args else NIL
    m.mv = tuple(args)


@primitive("VALUES-LIST", 1, 1)
def values_list(m, args, node) -> None:
    items = tuple(iter_list(args[0]))
    m.value = items[0] if items else NIL
    m.mv = items


@primitive("EVAL", 1, 1)
def eval_(m, args, node) -> None:
    m.env = ()
    m.node = m.image.compile_toplevel(args[0], None, m)


# -- conditions ---------------------------------------------------------------------------------

@primitive("SIGNAL", 1)
def signal(m, args, node) -> None:
    from cram_sfi.machine.conditions import coerce_to_condition

    coerce_to_condition(m, args[0], list(args[1:]), "SIMPLE-CONDITION",
                        partial(_signal_condition, False))


@primitive("ERROR", 1)
def error(m, args, node) -> None:
    from cram_sfi.machine.conditions import coerce_to_condition

    coerce_to_condition(m, args[0], list(args[1:]), "SIMPLE-ERROR",
                        partial(_signal_condition, True))


def _signal_condition(is_error: bool, m, condition) -> None:
    """Signal, unless *break-on-signals* names a type of the condition: then the debugger."""
    if m.special_is_bound(_BREAK_ON_SIGNALS):
        break_type = m.special_value(_BREAK_ON_SIGNALS)
        if break_type is not NIL and m.image.typep(m, condition, break_type):
            m.apply(m.image.functions[cl_symbol("INVOKE-DEBUGGER")], (condition,))
            return
    m.signal(condition, is_error)


_BREAK_ON_SIGNALS = cl_symbol("*BREAK-ON-SIGNALS*")


# WARN, CERROR, INVOKE-DEBUGGER and BREAK are in the prelude (02-restarts.lisp): they offer
# restarts.

@primitive("SFI-IMPL:%ENTER-DEBUGGER", 1, 1)
def enter_debugger(m, args, node) -> None:
    """The debugger (INVOKE-DEBUGGER, in the prelude, calls it after the hook): the condition
    escapes."""
    m.stop_escaped(args[0])


@primitive("MAKE-CONDITION", 1)
def make_condition(m, args, node) -> None:
    from cram_sfi.machine.conditions import make_condition as make

    cls = m.image.condition_class(args[0])
    make(m, cls, list(args[1:]), _continue)


@primitive("TYPEP", 2, 3)
def typep(m, args, node) -> None:
    value, type_spec = args[0], args[1]
    if type(value) is Sym and value.sort == "object" and isinstance(type_spec, Symbol) \
            and not _assumed_designator(m, value):
        _return(m, _symbolic_typep(m, value, type_spec))
        return
    if type(value) is Sym and value.sort in ("int", "real"):
        answer = numeric_type_condition(value, type_spec)
        if answer is not None:
            _return(m, answer)
            return
    _return(m, T if m.image.typep(m, value, type_spec) else NIL)


def _assumed_designator(m, value: Sym) -> bool:
    """The path assumed the opaque value to be a designator (types.py then decides)."""
    from cram_sfi.model.assumed_designators import known_designator

    return known_designator(m.heap, value) is not None


def _symbolic_typep(m, value: Sym, type_spec: Symbol) -> Sym:
    """Whether an opaque value is of a type: a choice the path records."""
    from cram_sfi.solver.terms import type_predicate

    image = m.image

    def test(concrete: object) -> bool:
        return image.typep(m, concrete, type_spec)

    predicate = type_predicate(f"TYPEP-{type_spec.qualified_name()}", test)
    return Sym(predicate(value.term), "bool", value.variables)


@primitive("SFI-IMPL:%CHECK-TYPE", 2, 2)
def check_type(m, args, node) -> None:
    """(the type value): a value not of the type is a TYPE-ERROR, as SBCL checks it."""
    value, value_type = args
    if type(value) is not Sym and not m.image.typep(m, value, value_type):
        raise LispError("TYPE-ERROR", "The value is not of the declared type", DATUM=value,
                        EXPECTED_TYPE=value_type)
    _return(m, value)


@primitive("TYPE-OF", 1, 1)
def type_of(m, args, node) -> None:
    from cram_sfi.machine.builtins.arrays import array_type_of, is_other_array
    from cram_sfi.machine.clos import Instance
    from cram_sfi.machine.values import ConditionObject

    value = args[0]
    if isinstance(value, ConditionObject | Instance):
        _return(m, value.cls.name)
    elif is_other_array(value):
        _return(m, array_type_of(m, value))
    else:
        _return(m, _type_of_builtin(value))


_FIXNUM_MAX = 4611686018427387903


def _type_of_builtin(value: object) -> object:
    """What SBCL's TYPE-OF answers for the built-in kinds of object."""
    from fractions import Fraction

    from cram_sfi.lisp.data import Char, LispVector, SingleFloat

    if isinstance(value, Symbol):
        if value is NIL:
            return cl_symbol("NULL")
        if value is T:
            return cl_symbol("BOOLEAN")
        return cl_symbol("KEYWORD") if value.is_keyword else cl_symbol("SYMBOL")
    if isinstance(value, bool) or not isinstance(value, int | float | Fraction | str | Cons
                                                 | Char | LispVector):
        return _other_type_name(value)
    if isinstance(value, Cons):
        return cl_symbol("CONS")
    if isinstance(value, int):
        return _integer_type(value)
    if isinstance(value, Fraction):
        return cl_symbol("RATIO")
    if isinstance(value, float):
        return cl_symbol("SINGLE-FLOAT" if isinstance(value, SingleFloat) else "DOUBLE-FLOAT")
    if isinstance(value, str):
        return lisp_list([cl_symbol("SIMPLE-ARRAY"), cl_symbol("CHARACTER"),
                          lisp_list([len(value)])])
    if isinstance(value, Char):
        return cl_symbol("STANDARD-CHAR" if value.code == 10 or 32 <= value.code < 127
                         else "CHARACTER")
    return lisp_list([cl_symbol("SIMPLE-VECTOR"), len(value.items)])


def _integer_type(value: int) -> object:
    if value in (0, 1):
        return cl_symbol("BIT")
    if 0 <= value <= _FIXNUM_MAX:
        return lisp_list([cl_symbol("INTEGER"), 0, _FIXNUM_MAX])
    if -_FIXNUM_MAX - 1 <= value < 0:
        return cl_symbol("FIXNUM")
    if value > _FIXNUM_MAX:
        return lisp_list([cl_symbol("INTEGER"), _FIXNUM_MAX + 1])
    return cl_symbol("BIGNUM")


def _other_type_name(value: object) -> object:
    if isinstance(value, Closure | NativeFunction):
        return cl_symbol("COMPILED-FUNCTION")
    number_type = number_type_of(value)
    if number_type is not None:
        return number_type
    if isinstance(value, LispStream):
        return cl_symbol(value.class_names[0])
    if isinstance(value, Pathname):
        return cl_symbol("LOGICAL-PATHNAME" if isinstance(value.host, str) else "PATHNAME")
    if isinstance(value, Package):
        return cl_symbol("PACKAGE")
    if isinstance(value, Readtable):
        return cl_symbol("READTABLE")
    name = type(value).__name__
    return cl_symbol("HASH-TABLE") if name == "HashTable" else cl_symbol("T")


@primitive("SUBTYPEP", 2, 3)
def subtypep(m, args, node) -> None:
    from cram_sfi.machine.types import subtypep as answer

    number_answer = number_subtypep(args[0], args[1])
    if number_answer is not None:
        result, certain = number_answer, True
    else:
        result, certain = answer(m.image, m, args[0], args[1])
    m.value = T if result else NIL
    m.mv = (m.value, T if certain else NIL)


# -- symbols and global definitions ------------------------------------------------------------

@primitive("SYMBOL-VALUE", 1, 1)
def symbol_value(m, args, node) -> None:
    _return(m, m.special_value(_symbol(args[0])))


@primitive("SET", 2, 2)
def set_(m, args, node) -> None:
    m.set_special(_symbol(args[0]), args[1])
    _return(m, args[1])


@primitive("BOUNDP", 1, 1)
def boundp(m, args, node) -> None:
    symbol = _symbol(args[0])
    bound = m.special_is_bound(symbol) or symbol in m.image.constants \
        or symbol is NIL or symbol is T or symbol.is_keyword
    _return(m, T if bound else NIL)


@primitive("CONSTANTP", 1, 2)
def constantp(m, args, node) -> None:
    """(constantp form [environment])"""
    _return(m, T if is_constant_form(m.image, args[0]) else NIL)


@primitive("MAKUNBOUND", 1, 1)
def makunbound(m, args, node) -> None:
    symbol = _symbol(args[0])
    m.make_special_unbound(symbol)
    _return(m, symbol)


@primitive("FBOUNDP", 1, 1)
def fboundp(m, args, node) -> None:
    from cram_sfi.machine.compiler import function_key
    from cram_sfi.machine.language import is_fbound

    _return(m, T if is_fbound(m.image, function_key(args[0])) else NIL)


@primitive("FDEFINITION", 1, 1)
def fdefinition(m, args, node) -> None:
    from cram_sfi.machine.compiler import function_key

    function = m.image.functions.get(function_key(args[0]))
    if function is None:
        raise LispError("UNDEFINED-FUNCTION", "The function is undefined.", NAME=args[0])
    _return(m, function)


PRIMITIVES["SYMBOL-FUNCTION"] = PRIMITIVES["FDEFINITION"]


@primitive("FMAKUNBOUND", 1, 1)
def fmakunbound(m, args, node) -> None:
    from cram_sfi.machine.compiler import function_key

    m.image.functions.pop(function_key(args[0]), None)
    _return(m, args[0])


@primitive("FUNCTIONP", 1, 1)
def functionp(m, args, node) -> None:
    _return(m, T if isinstance(args[0], Closure | NativeFunction) else NIL)


@primitive("MACRO-FUNCTION", 1, 2)
def macro_function(m, args, node) -> None:
    from cram_sfi.machine.language import macro_function as lookup

    _return(m, lookup(m.image, args[0]))


@primitive("MACROEXPAND-1", 1, 2)
def macroexpand_1(m, args, node) -> None:
    expansion, expanded = _expand_once(m, args)
    m.value = expansion
    m.mv = (expansion, T if expanded else NIL)


@primitive("MACROEXPAND", 1, 2)
def macroexpand(m, args, node) -> None:
    form, any_expanded = args[0], False
    while True:
        form, expanded = _expand_once(m, (form, *args[1:]))
        if not expanded:
            break
        any_expanded = True
    m.value = form
    m.mv = (form, T if any_expanded else NIL)


def _expand_once(m, args) -> tuple[object, bool]:
    from cram_sfi.machine.compiler import Scope

    compiler = m.image.get_compiler()
    compiler.machine = m
    scope = args[1] if len(args) > 1 and isinstance(args[1], Scope) else None
    return compiler.macroexpand_1(args[0], scope)


def _symbol(value: object) -> Symbol:
    if not isinstance(value, Symbol):
        raise LispError("TYPE-ERROR", "not a symbol", DATUM=value,
                        EXPECTED_TYPE=cl_symbol("SYMBOL"))
    return value


@primitive("GET", 2, 3)
def get(m, args, node) -> None:
    plist = m.globals.get(("plist", _symbol(args[0])), NIL)
    items = list(iter_list(plist))
    for key, value in zip(items[0::2], items[1::2], strict=False):
        if key is args[1]:
            _return(m, value)
            return
    _return(m, args[2] if len(args) > 2 else NIL)


@primitive("SYMBOL-PLIST", 1, 1)
def symbol_plist(m, args, node) -> None:
    _return(m, m.globals.get(("plist", _symbol(args[0])), NIL))


def _set_get(m, args, node) -> None:
    value, symbol, indicator = args[0], _symbol(args[1]), args[2]
    items = list(iter_list(m.globals.get(("plist", symbol), NIL)))
    for index in range(0, len(items) - 1, 2):
        if items[index] is indicator:
            items[index + 1] = value
            break
    else:
        items = [indicator, value, *items]
    m.globals = m.globals.set(("plist", symbol), lisp_list(items))
    _return(m, value)


@primitive("PROCLAIM", 1, 1)
def proclaim(m, args, node) -> None:
    declaration = args[0]
    if isinstance(declaration, Cons) and declaration.car is cl_symbol("SPECIAL"):
        m.image.specials.update(s for s in iter_list(declaration.cdr) if isinstance(s, Symbol))
    _return(m, NIL)


# -- definitions (what the compiler emits for definers) ----------------------------------------

@primitive("SFI-IMPL:%DEFUN", 2, 2)
def define_function(m, args, node) -> None:
    m.image.define_function(args[0], args[1])
    _return(m, args[0] if isinstance(args[0], Symbol) else lisp_list([cl_symbol("SETF"),
                                                                       args[0][1]]))


@primitive("SFI-IMPL:%DEFMACRO", 2, 2)
def define_macro(m, args, node) -> None:
    m.image.macros[args[0]] = args[1]
    _return(m, args[0])


@primitive("SFI-IMPL:%DEFVAR", 3, 3)
def define_variable(m, args, node) -> None:
    symbol, initial, always = args
    m.image.specials.add(symbol)
    if always is NIL and symbol in m.globals:
        _return(m, symbol)
        return
    m.call_function(initial, (), partial(_store_global, symbol))


def _store_global(symbol: Symbol, m, value: object) -> None:
    m.globals = m.globals.set(symbol, value)
    _return(m, symbol)


@primitive("SFI-IMPL:%DEFCONSTANT", 2, 2)
def define_constant(m, args, node) -> None:
    symbol, value = args
    m.image.constants[symbol] = value
    m.globals = m.globals.set(symbol, value)
    _return(m, symbol)


@primitive("SFI-IMPL:%DEFINE-CONDITION", 1)
def define_condition(m, args, node) -> None:
    from cram_sfi.machine.conditions import define_condition as define

    _return(m, define(m.image, args[0], tuple(args[1:])))


@primitive("SFI-IMPL:%IN-PACKAGE", 1, 1)
def in_package(m, args, node) -> None:
    from cram_sfi.loader import apply_in_package

    package = apply_in_package(lisp_list([cl_symbol("IN-PACKAGE"), args[0]]),
                               m.image.registry, None)
    m.set_special(cl_symbol("*PACKAGE*"), package)
    _return(m, package)


@primitive("SFI-IMPL:%DEFPACKAGE", 1, 1)
def define_package(m, args, node) -> None:
    from cram_sfi.loader import apply_defpackage

    _return(m, apply_defpackage(args[0], m.image.registry, args[0].pos))


@primitive("SFI-IMPL:%WITH-POSITION", 2, 2)
def with_position(m, args, node) -> None:
    """For macros: give a form made by the macro the source position of another form (a
    failure-handling clause's handler is reported at the clause)."""
    form, like = args
    if isinstance(form, Cons) and isinstance(like, Cons) and like.pos is not None:
        form.pos = like.pos
    _return(m, form)


# -- destructuring checks (see destructuring.py) ------------------------------------------------

@primitive("SFI-IMPL:%CHECK-DESTRUCTURING", 3, 3)
def check_destructuring(m, args, node) -> None:
    value, minimum, maximum = args
    value = shaped(m.heap, value)
    count, tail = 0, value
    while isinstance(tail, Cons):
        count += 1
        tail = shaped(m.heap, tail.cdr)
    if is_opaque(tail) and (maximum is NIL or count <= maximum) and minimum is not NIL:
        # a value of unknown shape destructured is taken to fit the pattern (as any other
        # operation takes it to be of the type it needs): the elements it must have, then
        # the end of the list or more elements where the pattern allows them
        if count < minimum:
            shape_class = "CONS"
        elif maximum is NIL:
            _return(m, NIL)
            return
        else:
            shape_class = "LIST" if count < maximum else "NULL"
        again = Apply(m.image.functions[impl_symbol("%CHECK-DESTRUCTURING")], args)
        need = NeedsShape(tail, shape_class, "DESTRUCTURING-BIND",
                          length=minimum if maximum is NIL else maximum)
        take_shape(m, need, again, m.heap)
        return
    too_short = count < minimum
    too_long = maximum is not NIL and (count > maximum or tail is not NIL)
    if too_short or too_long or (not is_list(value)):
        raise LispError("ERROR", f"error while parsing arguments to DESTRUCTURING-BIND: "
                        f"{count} elements, expected at least {minimum}")
    _return(m, NIL)


@primitive("SFI-IMPL:%CHECK-KEYS", 3, 3)
def check_keys(m, args, node) -> None:
    plist, allowed, allow_other = args
    items = list(iter_list(plist))
    if len(items) % 2:
        raise LispError("ERROR", "odd number of elements in keyword/value list")
    known = set(iter_list(allowed))
    keys = items[0::2]
    allow = allow_other is not NIL or any(
        k.name == "ALLOW-OTHER-KEYS" and v is not NIL
        for k, v in zip(keys, items[1::2], strict=True) if isinstance(k, Symbol))
    unknown = [k for k in keys if k not in known and not (
        isinstance(k, Symbol) and k.name == "ALLOW-OTHER-KEYS" and k.is_keyword)]
    if unknown and not allow:
        raise LispError("ERROR", "unknown keyword in destructuring")
    _return(m, NIL)


@primitive("SFI-IMPL:%KEY-TAIL", 2, 2)
def key_tail(m, args, node) -> None:
    tail, key = args
    while isinstance(tail, Cons) and isinstance(tail.cdr, Cons):
        if tail.car is key:
            _return(m, tail)
            return
        tail = tail.cdr.cdr
    _return(m, NIL)


# -- the sfi package: symbolic values written in Lisp -------------------------------------------

def _symbolic_name(args, default: str) -> str:
    return args[0] if args and isinstance(args[0], str) else default


def _return_chosen(m, args, node, sort: str, default: str) -> None:
    """A fresh symbolic value of `sort`: the worst case chooses it, as it chooses an atomic
    action's outcome, so a call written in the analysed sources (not cram-sfi's prelude) is a
    witness step (the report shows the value the witness path takes: `sfi:sym-int "x"
    returns 0`)."""
    name = _symbolic_name(args, default)
    value = m.fresh(sort, name)
    if type(node) is UserCall and node.form.pos is not None:
        label = node.name.qualified_name().lower()
        if args and isinstance(args[0], str):
            label += f' "{name}"'
        m.record(TraceEvent("inject", (_chosen_text, label, value), node.form.pos, value))
    _return(m, value)


def _chosen_text(label: str, value: Sym) -> str:
    from cram_sfi.lisp.printer import prin1_to_string

    return f"{label} returns {prin1_to_string(value, pretty=False)}"


@primitive("SFI:SYM-INT", 0, 1)
def sym_int(m, args, node) -> None:
    _return_chosen(m, args, node, "int", "INT")


@primitive("SFI:SYM-REAL", 0, 1)
def sym_real(m, args, node) -> None:
    _return_chosen(m, args, node, "real", "REAL")


@primitive("SFI:SYM-BOOL", 0, 1)
def sym_bool(m, args, node) -> None:
    _return_chosen(m, args, node, "bool", "BOOL")


@primitive("SFI:SYM-VALUE", 0, 1)
def sym_value(m, args, node) -> None:
    _return_chosen(m, args, node, "object", "VALUE")


@primitive("SFI:ASSUME", 1, 1)
def assume(m, args, node) -> None:
    """Keep only the executions where the condition holds (an infeasible path just ends)."""
    condition = args[0]
    if condition is NIL:
        m.stop_infeasible()
    if type(condition) is Sym:
        from cram_sfi.machine.symbolic import truth_of

        truth = truth_of(condition)
        if not m.solver.feasible(m.path, truth):
            m.stop_infeasible()
        m.path = m.path.add(truth)
    _return(m, T)


@primitive("SFI:SYMBOLIC-P", 1, 1)
def symbolic_p(m, args, node) -> None:
    """Is the value symbolic (for prelude code that must not look into one)?"""
    _return(m, T if type(args[0]) is Sym else NIL)


@primitive("SFI:CHECKPOINT", 0, 0)
def checkpoint(m, args, node) -> None:
    """A user checkpoint: offer the state to the cache here."""
    _return(m, NIL)
    m.checkpoint()


def unknown_function_primitive(name: object):
    from cram_sfi.machine.machine import Primitive

    def call(m, args, node) -> None:
        m.call_unknown(name, args)

    label = name.name if isinstance(name, Symbol) else str(name)
    return Primitive(label, call, 0, None)


def _set_symbol_plist(m, args, node) -> None:
    value, symbol = args[0], _symbol(args[1])
    m.globals = m.globals.set(("plist", symbol), value)
    _return(m, value)


def _set_fdefinition(m, args, node) -> None:
    """(setf (fdefinition name) function): defines the function, as DEFUN does."""
    from cram_sfi.machine.compiler import function_key

    m.image.define_function(function_key(args[1]), args[0])
    _return(m, args[0])


def _set_macro_function(m, args, node) -> None:
    """(setf (macro-function name) function): defines the macro, as DEFMACRO does."""
    m.image.macros[_symbol(args[1])] = args[0]
    _return(m, args[0])


def _set_find_class(m, args, node) -> None:
    """(setf (find-class name) class): names the class (NIL removes the name)."""
    name = _symbol(args[1])
    if args[0] is NIL:
        m.image.classes.pop(name, None)
    else:
        m.image.classes[name] = args[0]
    _return(m, args[0])


def _set_class_name(m, args, node) -> None:
    args[1].name = _symbol(args[0])
    _return(m, args[0])


def _setf_primitives() -> dict[str, object]:
    from cram_sfi.machine.machine import Primitive

    return {"GET": Primitive("(SETF GET)", _set_get, 3, 4),
            "SYMBOL-PLIST": Primitive("(SETF SYMBOL-PLIST)", _set_symbol_plist, 2, 2),
            "FDEFINITION": Primitive("(SETF FDEFINITION)", _set_fdefinition, 2, 2),
            "SYMBOL-FUNCTION": Primitive("(SETF SYMBOL-FUNCTION)", _set_fdefinition, 2, 2),
            "MACRO-FUNCTION": Primitive("(SETF MACRO-FUNCTION)", _set_macro_function, 2, 3),
            "FIND-CLASS": Primitive("(SETF FIND-CLASS)", _set_find_class, 2, 4),
            "CLASS-NAME": Primitive("(SETF CLASS-NAME)", _set_class_name, 2, 2)}


# Functions named (setf NAME), by NAME in COMMON-LISP.
SETF_PRIMITIVES = _setf_primitives()


# -- tasks and nondeterminism (CPL) -------------------------------------------------------------

@primitive("SFI-IMPL:%IN-NEW-TASK", 2, 2)
def in_new_task(m, args, node) -> None:
    """Call the thunk with no handlers active: a task sees only its own (R14)."""
    from cram_sfi.machine.nodes import Checkpoint, RestoreHandlers

    m.kont = RestoreHandlers(m.handlers, Checkpoint(m.kont))
    m.handlers = None
    m.apply(args[1], ())


@primitive("SFI-IMPL:%CHOOSE", 1, 1)
def choose(m, args, node) -> None:
    """Any one element of the list: one successor state per element."""
    from cram_sfi.machine.nodes import Const

    items = list(iter_list(args[0]))
    if not items:
        m.stop_infeasible()
    m.fork_outcomes([m.snapshot(node=Const(item), mv=None) for item in items])


# -- CLOS (see clos.py) -------------------------------------------------------------------------

@primitive("SFI-IMPL:%DEFCLASS", 1)
def define_class(m, args, node) -> None:
    from cram_sfi.machine.clos import define_class as define

    _return(m, define(m.image, args[0], tuple(args[1:])))


@primitive("SFI-IMPL:%DEFGENERIC", 1, 2)
def define_generic(m, args, node) -> None:
    """(%defgeneric 'name ['(combination-name option...)])"""
    from cram_sfi.machine.clos import generic_function
    from cram_sfi.machine.compiler import function_key

    generic = generic_function(m.image, function_key(args[0]))
    generic.combination = (args[1].car, args[1].cdr) if len(args) > 1 else None
    _return(m, m.image.functions[function_key(args[0])])


@primitive("SFI-IMPL:%DEFMETHOD", 4, 5)
def define_method(m, args, node) -> None:
    """(%defmethod 'name 'qualifiers specializers function ['lambda-list])"""
    from cram_sfi.machine.clos import add_method
    from cram_sfi.machine.compiler import function_key

    name, qualifiers, specializers, function = args[:4]
    _return(m, add_method(m.image, function_key(name), list(iter_list(qualifiers)),
                          list(iter_list(specializers)), function, *args[4:]))


@primitive("MAKE-INSTANCE", 1)
def make_instance(m, args, node) -> None:
    """A class nobody defined (from a library not loaded) gives any value, like an unknown
    function. A class with a superclass nobody defined (forward-referenced: a class of a
    library not loaded) makes an instance, whose slots from that superclass are unknown (see
    clos.slot_value)."""
    from cram_sfi.machine.clos import find_class
    from cram_sfi.machine.clos import make_instance as make

    name = args[0]
    if isinstance(name, Symbol) and name not in m.image.classes \
            and name not in m.image.condition_classes:
        m.call_unknown(("CLASS", name), args)
        return
    cls = find_class(m.image, name)
    if cls in m.image.forward_classes:
        m.call_unknown(("CLASS", cls.name), args)
        return
    make(m, cls, list(args[1:]), partial(_initialize, tuple(args[1:])))


@primitive("SFI-IMPL:NO-NEXT-METHOD", 2, 2)
def no_next_method(m, args, node) -> None:
    """No next method (or no primary one) for `arguments`: an error, unless one of them is an
    instance of a class with an undefined superclass, whose library may define the method
    (then the call is one of an unknown function)."""
    from cram_sfi.machine.clos import of_unknown_class

    message, arguments = args
    arguments = tuple(iter_list(arguments))
    if of_unknown_class(m, arguments):
        m.call_unknown(("METHOD", impl_symbol("NEXT-METHOD")), arguments)
        return
    raise LispError("SIMPLE-ERROR", message)


def _initialize(initargs: tuple, m, instance) -> None:
    initialize = m.image.functions[cl_symbol("INITIALIZE-INSTANCE")]
    m.call_function(initialize, (instance, *initargs), partial(_deliver_instance, instance))


def _deliver_instance(instance, m, value) -> None:
    _return(m, instance)


@primitive("SLOT-VALUE", 2, 2)
def slot_value(m, args, node) -> None:
    from cram_sfi.machine.clos import slot_value as read

    _return(m, read(m, args[0], _symbol(args[1])))


@primitive("SFI-IMPL:SET-SLOT-VALUE", 3, 3)
def set_slot_value(m, args, node) -> None:
    from cram_sfi.machine.clos import set_slot_value as write

    write(m, args[0], _symbol(args[1]), args[2])
    _return(m, args[2])


@primitive("SLOT-BOUNDP", 2, 2)
def slot_boundp(m, args, node) -> None:
    from cram_sfi.machine.clos import Instance

    instance, slot = args
    bound = isinstance(instance, Instance) and _symbol(slot) in m.heap[instance.location]
    _return(m, T if bound else NIL)


@primitive("CLASS-OF", 1, 1)
def class_of(m, args, node) -> None:
    from cram_sfi.machine.clos import Instance, class_precedence_names

    value = args[0]
    if isinstance(value, Instance | ConditionObject):
        _return(m, value.cls)
        return
    name = class_precedence_names(m.image, value)[0]
    _return(m, m.image.classes.get(name) or name)


@primitive("CLASS-NAME", 1, 1)
def class_name(m, args, node) -> None:
    value = args[0]
    _return(m, value if isinstance(value, Symbol) else value.name)


@primitive("FIND-CLASS", 1, 3)
def find_class_(m, args, node) -> None:
    from cram_sfi.machine.clos import find_class

    name = args[0]
    if len(args) > 1 and args[1] is NIL and name not in m.image.classes \
            and name not in m.image.condition_classes:
        _return(m, NIL)
        return
    _return(m, find_class(m.image, name))


