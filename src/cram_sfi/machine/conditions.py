"""define-condition, make-condition, and how conditions are created from `error`/`signal` data."""

from __future__ import annotations

from functools import partial

from cram_sfi.lisp.data import NIL, Cons, Symbol, cl_symbol, impl_symbol, iter_list, keyword
from cram_sfi.machine import nodes as n
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.values import ConditionClass, ConditionObject, SlotSpec

FORMAT_CONTROL = keyword("FORMAT-CONTROL")
FORMAT_ARGUMENTS = keyword("FORMAT-ARGUMENTS")


def compile_define_condition(compiler, form: Cons, scope,
                             primitive: str = "%DEFINE-CONDITION") -> n.Node:
    """(define-condition name (parent...) (slot...) option...) -> a %DEFINE-CONDITION call
    (defclass too, with %DEFCLASS).

    The slot initforms are compiled into thunks, passed as arguments after the form itself."""
    from cram_sfi.machine.compiler import CompileError, _proper, _thunk_info

    parts = _proper(form.cdr, form)
    if len(parts) < 2 or not isinstance(parts[0], Symbol):
        raise CompileError(f"{form.car.name}: expected ({form.car.name.lower()} name "
                           "(parents...) (slots...) options...)")
    thunks = []
    for slot in _proper(parts[2], form) if len(parts) > 2 else []:
        options = _proper(slot.cdr, form) if isinstance(slot, Cons) else []
        initform = _option(options, "INITFORM")
        if initform is not None:
            thunks.append(n.Lambda(_thunk_info(compiler.compile(initform, scope), form), form))
    for option in parts[3:]:
        if isinstance(option, Cons) and option.car is keyword("REPORT") \
                and not isinstance(option.cdr.car, str):
            thunks.append(compiler.compile(_function_form(option.cdr.car), scope))
    return n.Call(impl_symbol(primitive), (n.Const(form), *thunks), form)


def _function_form(value: object) -> object:
    from cram_sfi.lisp.data import lisp_list

    if isinstance(value, Symbol):
        return lisp_list([cl_symbol("FUNCTION"), value])
    if isinstance(value, Cons) and value.car is cl_symbol("LAMBDA"):
        return lisp_list([cl_symbol("FUNCTION"), value])
    return value


def _option(options: list, name: str) -> object | None:
    for key, value in zip(options[0::2], options[1::2], strict=False):
        if isinstance(key, Symbol) and key.is_keyword and key.name == name:
            return value
    return None


def _options(options: list, name: str) -> list:
    return [value for key, value in zip(options[0::2], options[1::2], strict=False)
            if isinstance(key, Symbol) and key.is_keyword and key.name == name]


def define_condition(image, form: Cons, thunks: tuple) -> Symbol:
    """Run-time part of define-condition: build the class and its slot readers."""
    parts = list(iter_list(form.cdr))
    name = parts[0]
    parents = [p for p in iter_list(parts[1])] if len(parts) > 1 else []
    remaining = list(thunks)
    slots = []
    for slot in iter_list(parts[2]) if len(parts) > 2 else []:
        slot_name = slot.car if isinstance(slot, Cons) else slot
        options = list(iter_list(slot.cdr)) if isinstance(slot, Cons) else []
        initform = remaining.pop(0) if _option(options, "INITFORM") is not None else None
        readers = tuple(_options(options, "READER") + _options(options, "ACCESSOR"))
        slots.append(SlotSpec(slot_name, tuple(_options(options, "INITARG")), initform, readers))
    report, default_initargs = None, ()
    for option in parts[3:]:
        if isinstance(option, Cons) and option.car is keyword("REPORT"):
            report = option.cdr.car if isinstance(option.cdr.car, str) else remaining.pop(0)
        elif isinstance(option, Cons) and option.car is keyword("DEFAULT-INITARGS"):
            default_initargs = tuple(_pairs(list(iter_list(option.cdr))))
    cls = image.define_condition_class(name, parents, tuple(slots), report, default_initargs)
    for spec in slots:
        for reader in spec.readers:
            from cram_sfi.machine.image import slot_reader

            image.functions[reader] = slot_reader(reader, spec.name)
    return cls.name


def _pairs(items: list) -> list[tuple]:
    return list(zip(items[0::2], items[1::2], strict=False))


def make_condition(m, cls: ConditionClass, initargs: list, then) -> None:
    """Make an instance of `cls` from `:initarg value ...`, evaluating initforms of the slots
    not given; continue with `then(m, condition)`. Initargs no slot declares are accepted and
    ignored (R8); the format control and arguments of simple conditions are kept."""
    given, slots, pending = initial_slots(cls, initargs, "MAKE-CONDITION")
    for key in (FORMAT_CONTROL, FORMAT_ARGUMENTS):
        if key in given:
            slots.setdefault(key, given[key])
    fill_initforms(m, slots, pending, partial(_condition_made, cls, then))


def _condition_made(cls, then, m, slots: dict) -> None:
    then(m, ConditionObject(cls, slots))


def initial_slots(cls, initargs: list, operator: str) -> tuple[dict, dict, tuple]:
    """The initargs given (the first of a repeated one wins, then the class's default
    initargs), the slots they fill, and the slots still to fill from their initforms."""
    if len(initargs) % 2:
        raise LispError("PROGRAM-ERROR", f"odd number of initargs to {operator}")
    given: dict[Symbol, object] = {}
    for key, value in zip(initargs[0::2], initargs[1::2], strict=True):
        given.setdefault(key, value)
    for ancestor in cls.precedence:
        for key, value in ancestor.default_initargs:
            given.setdefault(key, value)
    slots: dict[Symbol, object] = {}
    pending = []
    for spec in cls.all_slots():
        supplied = next((given[k] for k in spec.initargs if k in given), _MISSING)
        if supplied is not _MISSING:
            slots[spec.name] = supplied
        elif spec.initform is not None:
            pending.append(spec)
    return given, slots, tuple(pending)


_MISSING = object()


def fill_initforms(m, slots: dict, pending: tuple, then) -> None:
    """Evaluate the initforms of the `pending` slots in order; then `then(m, slots)`."""
    if not pending:
        then(m, slots)
        return
    m.call_function(pending[0].initform, (), partial(_initform_done, slots, pending, then))


def _initform_done(slots, pending, then, m, value) -> None:
    fill_initforms(m, {**slots, pending[0].name: value}, pending[1:], then)


def coerce_to_condition(m, datum: object, arguments: list, default_type: str, then) -> None:
    """The condition `error`/`signal`/`warn` signal for their arguments (CLHS 9.1.2.1)."""
    image = m.image
    if isinstance(datum, ConditionObject):
        then(m, datum)
    elif isinstance(datum, Symbol):
        cls = image.condition_classes.get(datum)
        if cls is None:
            raise LispError("TYPE-ERROR", f"{datum.qualified_name()} does not name a condition "
                            "class", DATUM=datum)
        make_condition(m, cls, arguments, then)
    elif isinstance(datum, str):
        from cram_sfi.lisp.data import lisp_list

        cls = image.condition_classes[cl_symbol(default_type)]
        then(m, ConditionObject(cls, {FORMAT_CONTROL: datum,
                                      FORMAT_ARGUMENTS: lisp_list(arguments)}))
    else:
        raise LispError("TYPE-ERROR", "not a condition designator", DATUM=datum)


def condition_report(condition: ConditionObject) -> str:
    """The text `princ` shows for a condition (format control and arguments, or a report
    string)."""
    from cram_sfi.machine.builtins.format import format_to_string

    control = condition.slots.get(FORMAT_CONTROL)
    if isinstance(control, str):
        arguments = list(iter_list(condition.slots.get(FORMAT_ARGUMENTS, NIL)))
        try:
            return format_to_string(control, arguments, pretty=False)
        except LispError:
            return control
    for cls in condition.cls.precedence:
        if isinstance(cls.report, str):
            return cls.report
    from cram_sfi.lisp.printer import prin1_to_string

    return f"Condition {prin1_to_string(condition.cls.name)} was signalled."
