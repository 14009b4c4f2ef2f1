"""The model at run time: designator functions, exe:perform, and worst-case injection.

Injection forks directly (DESIGN.md decision 4): an atomic action with failures F1..Fn has n+1
successor states, success (with a fresh symbolic result) and one per failure; the choice is
recorded in the trace, not in the solver.
"""

from __future__ import annotations

from functools import partial

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, keyword
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.machine import Primitive, display_name
from cram_sfi.machine.nodes import Const, Node, UserCall
from cram_sfi.machine.state import TraceEvent
from cram_sfi.machine.values import ConditionObject, NativeFunction
from cram_sfi.model import Model, PlanMapping, WorstCase
from cram_sfi.model.designators import (
    Designator,
    Links,
    copy_designator,
    current,
    designator_argument,
    equate,
    links,
    make_designator,
    newest_effective,
)

ACTION = keyword("ACTION")


class SignalFailure(Node):
    """Signals an injected failure (as `error`: a task's handler always takes it)."""

    __slots__ = ("condition",)

    def __init__(self, condition: ConditionObject):
        self.condition = condition
        self.form = None

    def eval(self, m) -> None:
        m.signal(self.condition, True)


# -- installing ---------------------------------------------------------------------------------

def install_runtime(image) -> None:
    """Designator functions and exe:perform (before any user code is loaded)."""
    desig = image.registry.find("CRAM-DESIGNATORS")
    for name, (function, low, high) in _DESIGNATOR_FUNCTIONS.items():
        package, _, symbol_name = name.rpartition(":")
        symbol = (desig.intern(symbol_name) if package == "DESIG"
                  else image.symbol_for(name))
        image.functions[symbol] = NativeFunction(symbol, Primitive(symbol_name, function,
                                                                   low, high))
    perform_symbol = image.registry.find("CRAM-EXECUTIVE").intern("PERFORM")
    image.functions[perform_symbol] = NativeFunction(perform_symbol,
                                                     Primitive("PERFORM", perform, 1, 1))


def install_model(image, model: Model) -> None:
    """Replace the functions the model declares by their worst case."""
    image.model = model
    for symbol, worst in model.functions.items():
        primitive = Primitive(symbol.name, partial(call_worst_case, worst, symbol), 0, None)
        image.functions[symbol] = NativeFunction(symbol, primitive)


# -- designator functions -----------------------------------------------------------------------

def _return(m, value: object) -> None:
    m.value = value
    m.mv = None


def _make(m, args, node) -> None:
    kind, properties = args[0], args[1]
    quantifier = args[2] if len(args) > 2 else keyword("A")
    _return(m, make_designator(m, kind, properties, quantifier))


def _prop_value(m, args, node) -> None:
    designator = designator_argument(args[0], "DESIG-PROP-VALUE")
    _return(m, designator.property(args[1]))


def _properties(m, args, node) -> None:
    _return(m, designator_argument(args[0], "PROPERTIES").properties)


def _copy(m, args, node) -> None:
    designator = designator_argument(args[0], "COPY-DESIGNATOR")
    options = dict(zip(args[1::2], args[2::2], strict=False))
    _return(m, copy_designator(m, designator, options.get(keyword("NEW-DESCRIPTION"), NIL)))


def _equate(m, args, node) -> None:
    parent = designator_argument(args[0], "EQUATE")
    child = designator_argument(args[1], "EQUATE")
    equate(m, parent, child)
    _return(m, child)


def _current(m, args, node) -> None:
    designator = args[0]
    _return(m, current(m, designator) if isinstance(designator, Designator) else NIL)


def _first(m, args, node) -> None:
    designator = designator_argument(args[0], "FIRST-DESIG")
    while links(m, designator).predecessor is not None:
        designator = links(m, designator).predecessor
    _return(m, designator)


def _newest_effective(m, args, node) -> None:
    designator = args[0]
    _return(m, newest_effective(m, designator) if isinstance(designator, Designator) else NIL)


def _is_designator(m, args, node) -> None:
    _return(m, T if isinstance(args[0], Designator) else NIL)


def _effective(m, args, node) -> None:
    designator = designator_argument(args[0], "EFFECTIVE")
    _return(m, T if links(m, designator).effective else NIL)


def _desig_equal(m, args, node) -> None:
    first, second = (designator_argument(a, "DESIG-EQUAL") for a in args)
    same_chain = current(m, first) is current(m, second)
    _return(m, T if same_chain else NIL)


def _special_variable_p(m, args, node) -> None:
    symbol = args[0]
    _return(m, T if isinstance(symbol, Symbol) and symbol in m.image.specials else NIL)


_DESIGNATOR_FUNCTIONS = {
    "SFI-IMPL:%MAKE-DESIGNATOR": (_make, 2, 3),
    "DESIG:DESIG-PROP-VALUE": (_prop_value, 2, 2),
    "DESIG:PROPERTIES": (_properties, 1, 1),
    "DESIG:DESCRIPTION": (_properties, 1, 1),
    "DESIG:COPY-DESIGNATOR": (_copy, 1, 3),
    "DESIG:EQUATE": (_equate, 2, 2),
    "DESIG:CURRENT-DESIG": (_current, 1, 1),
    "DESIG:FIRST-DESIG": (_first, 1, 1),
    "DESIG:NEWEST-EFFECTIVE-DESIGNATOR": (_newest_effective, 1, 1),
    "DESIG:DESIGNATOR-P": (_is_designator, 1, 1),
    "DESIG:EFFECTIVE": (_effective, 1, 1),
    "DESIG:DESIG-EQUAL": (_desig_equal, 2, 2),
    "SFI-IMPL:%SPECIAL-VARIABLE-P": (_special_variable_p, 1, 1),
    "SFI-IMPL:%DEF-FACT-GROUP": (lambda m, args, node: _define_fact_group(m, *args), 3, 3),
}


def _define_fact_group(m, name: Symbol, predicates: object, rules: object) -> None:
    """Keep the rules of a fact group for grounding actions (R20)."""
    m.image.fact_groups[name] = (predicates, rules)
    _return(m, name)


# -- perform ------------------------------------------------------------------------------------

def perform(m, args, node) -> None:
    """(exe:perform designator): runs as a child task (R15)."""
    designator = args[0]
    body = NativeFunction(m.image.symbol_for("SFI-IMPL:PERFORM-BODY"),
                          Primitive("PERFORM", partial(_perform_body, designator, node), 0, 0))
    task = m.image.functions[m.image.symbol_for("SFI-IMPL:CALL-AS-TASK")]
    m.apply(task, (m.image.symbol_for("SFI-IMPL:PERFORM"), body), node)


def _perform_body(designator: object, call: Node | None, m, args, node) -> None:
    _at_call(m, call)
    if not isinstance(designator, Designator):
        raise LispError("TYPE-ERROR", "EXE:PERFORM: not a designator", DATUM=designator)
    model: Model = m.image.model
    kind, type_name = designator.kind.name, designator.type_name()
    worst = model.atomic_designator(kind, type_name)
    if worst is not None:
        inject(m, worst, designator, call, f"perform {kind.lower()} {_lower(type_name)}")
        return
    if designator.kind is ACTION and type_name in model.plans:
        _call_plan(m, model.plans[type_name], designator, call)
        return
    if designator.kind is not ACTION:
        _reference_failure(m, designator, call)
        return
    grounder = m.image.functions[m.image.symbol_for("SFI-IMPL:ACTION-GROUNDING")]
    m.call_function(grounder, (designator,), partial(_perform_grounding, designator, call))


def _perform_grounding(designator: Designator, call: Node | None, m, grounding: object) -> None:
    """R20: call the first grounding (function argument...) of the action designator."""
    from cram_sfi.lisp.data import iter_list

    if grounding is NIL:
        _reference_failure(m, designator, call)
        return
    if not (isinstance(grounding, Cons) and isinstance(grounding.car, Symbol)):
        raise LispError("SIMPLE-ERROR", "EXE:PERFORM: an action grounding must be a list "
                        "(function argument...)", DATUM=grounding)
    m.record(TraceEvent("plan", f"perform action {_lower(designator.type_name())} -> "
                                f"{grounding.car.qualified_name()}", _span(call)))
    m.call_global(grounding.car, tuple(iter_list(grounding.cdr)), call)


def _lower(name: str | None) -> str:
    return name.lower() if name else "(no type)"


def _call_plan(m, mapping: PlanMapping, designator: Designator, call) -> None:
    arguments = [designator.property(key) for key in mapping.arguments]
    for argument, key in mapping.keywords:
        arguments += [argument, designator.property(key)]
    m.record(TraceEvent("plan", f"perform action {mapping.action_type.lower()} -> "
                                f"{mapping.function.qualified_name()}", _span(call)))
    m.call_global(mapping.function, tuple(arguments), call)


def _at_call(m, call: Node | None) -> None:
    """What perform signals comes from the perform call (code run in between, such as a
    grounding rule's lisp-fun, may have moved the call site)."""
    if isinstance(call, UserCall):
        m.site = call


def _reference_failure(m, designator: Designator, call) -> None:
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.machine.conditions import FORMAT_ARGUMENTS, FORMAT_CONTROL

    cls = m.image.condition_class(m.image.registry.find("CRAM-EXECUTIVE")
                                  .intern("DESIGNATOR-REFERENCE-FAILURE"))
    described = prin1_to_string(designator, pretty=False)
    message = f"no action grounding or model entry for {described}"
    _at_call(m, call)
    m.record(TraceEvent("failure", f"perform: {message}", _span(call)))
    m.signal(ConditionObject(cls, {FORMAT_CONTROL: message, FORMAT_ARGUMENTS: NIL}), True)


# -- worst-case injection -----------------------------------------------------------------------

def call_worst_case(worst: WorstCase, symbol: Symbol, m, args, node) -> None:
    argument = args[0] if args else None
    inject(m, worst, argument, node, worst.label if not worst.reasoning
           else symbol.qualified_name().lower())


def inject(m, worst: WorstCase, argument: object, call: Node | None, label: str) -> None:
    """Fork into every outcome the worst case allows."""
    span = _span(call)
    if worst.per_designator and isinstance(argument, Designator):
        known = links(m, argument).data
        if known is not None:
            _return(m, known)
            return
    outcomes = [_success_state(m, worst, argument, value, label, span)
                for value in _success_values(m, worst, argument)]
    for failure in worst.failures:
        condition = _failure_instance(m, failure)
        outcomes.append(m.snapshot(
            node=SignalFailure(condition), mv=None,
            trace=(TraceEvent("inject", f"{label} fails with {display_name(failure)}",
                              span), m.trace)))
    m.fork_outcomes(outcomes)


def _success_values(m, worst: WorstCase, argument: object) -> list[object]:
    result = worst.result
    if result == "nil":
        return [NIL]
    if result in ("designator", "designator-or-nil"):
        designator = _next_designator(m, argument)
        return [designator] if result == "designator" else [designator, NIL]
    return [m.fresh("object" if result == "any" else result,
                    "RESULT" if argument is None else "VALUE")]


def _next_designator(m, argument: object) -> Designator:
    if isinstance(argument, Designator):
        successor = copy_designator(m, argument, NIL)
        equate(m, argument, successor)
        return successor
    return make_designator(m, keyword("OBJECT"), NIL, keyword("A"))


def _success_state(m, worst: WorstCase, argument, value, label: str, span):
    heap, path = m.heap, m.path
    if worst.per_designator and isinstance(argument, Designator):
        heap = heap.set(argument.identity, Links(**{**_links_fields(m, argument),
                                                     "data": value, "effective": True}))
    path = _bounded(path, worst, value)
    text = f"{label} succeeds" if not worst.reasoning or value is NIL else \
        f"{label} returns {_describe(value)}"
    return m.snapshot(node=Const(value), mv=None, heap=heap, path=path,
                      trace=(TraceEvent("inject", text, span), m.trace))


def _links_fields(m, designator: Designator) -> dict:
    current_links = links(m, designator)
    return {name: getattr(current_links, name) for name in Links.__dataclass_fields__}


def _bounded(path, worst: WorstCase, value: object):
    from cram_sfi.machine.symbolic import SYMBOLIC
    from cram_sfi.solver.terms import Sym

    if type(value) is not Sym or value.sort not in ("int", "real"):
        return path
    if worst.minimum is not None:
        path = path.add(SYMBOLIC[">="](value, worst.minimum))
    if worst.maximum is not None:
        path = path.add(SYMBOLIC["<="](value, worst.maximum))
    return path


def _describe(value: object) -> str:
    from cram_sfi.lisp.printer import prin1_to_string

    return prin1_to_string(value, pretty=False)


def _failure_instance(m, failure: Symbol) -> ConditionObject:
    cls = m.image.condition_class(failure)
    slots = {slot.name: m.fresh("object", slot.name.name) for slot in cls.all_slots()}
    return ConditionObject(cls, slots)


def _span(node: Node | None):
    form = getattr(node, "form", None)
    return form.pos if isinstance(form, Cons) else None

