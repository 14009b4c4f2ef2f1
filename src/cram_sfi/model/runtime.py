"""The model at run time: designator functions, exe:perform, and worst-case injection.

Injection forks directly (DESIGN.md decision 4): an atomic action with failures F1..Fn has n+1
successor states, success (with a fresh symbolic result) and one per failure; the choice is
recorded in the trace, not in the solver.
"""

from __future__ import annotations

from functools import partial

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, impl_symbol, iter_list, keyword, lisp_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.machine import Primitive, display_name
from cram_sfi.machine.nodes import Const, Node, UserCall
from cram_sfi.machine.state import TraceEvent
from cram_sfi.machine.values import ConditionObject, NativeFunction
from cram_sfi.model import Model, PlanMapping, WorstCase
from cram_sfi.model import assumed_designators as assumed
from cram_sfi.model.assumed_designators import AssumedDesignator, property_value, visible
from cram_sfi.model.designators import (
    Designator,
    Links,
    copy_designator,
    current,
    equate,
    links,
    make_designator,
    newest_effective,
    set_links,
)
from cram_sfi.model.prolog_terms import TERM_FUNCTIONS
from cram_sfi.solver.terms import Sym

ACTION = keyword("ACTION")
MOTION = keyword("MOTION")
TYPE = keyword("TYPE")
WORLD_PREDICATES = impl_symbol("WORLD-PREDICATES")  # the Prolog engine asks it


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
    for name, (function, low, high) in {**_DESIGNATOR_FUNCTIONS, **TERM_FUNCTIONS}.items():
        package, _, symbol_name = name.rpartition(":")
        symbol = (desig.intern(symbol_name) if package == "DESIG"
                  else image.symbol_for(name))
        image.functions[symbol] = NativeFunction(symbol, Primitive(symbol_name, function,
                                                                   low, high))
    perform_symbol = image.registry.find("CRAM-EXECUTIVE").intern("PERFORM")
    image.functions[perform_symbol] = NativeFunction(perform_symbol,
                                                     Primitive("PERFORM", perform, 1, 1))
    install_designator_classes(image, desig)
    # the Prolog engine's queries and groundings of action designators (45-prolog-engine.lisp)
    # are functions of their inputs: equal ones are replayed, not run again
    image.summarise(image.symbol_for("SFI-IMPL:NTH-ACTION-GROUNDING"))
    image.summarise(image.registry.find("CRAM-PROLOG").intern("PROLOG"))


# CRAM's designator classes, one per kind, all subclasses of DESIGNATOR: methods specialised on
# them apply to the model's designators of that kind, and TYPEP knows them.
_DESIGNATOR_KINDS = ("ACTION", "MOTION", "LOCATION", "OBJECT", "HUMAN")


def install_designator_classes(image, desig) -> None:
    """The classes themselves are defclasses of the prelude (30-designators.lisp)."""
    general = desig.intern("DESIGNATOR")
    by_kind = {keyword(kind): desig.intern(f"{kind}-DESIGNATOR") for kind in _DESIGNATOR_KINDS}

    def class_names(value: object) -> list[Symbol]:
        if not isinstance(value, Designator):
            return []
        specific = by_kind.get(value.kind)
        return [specific, general] if specific else [general]

    image.foreign_class_names = class_names


def install_model(image, model: Model) -> None:
    """Replace the functions the model declares by their worst case (for an action
    designator, reference and next-solution run its grounding rules first, as CRAM's)."""
    image.model = model
    world_predicates = lisp_list(list(model.predicates))
    image.functions[WORLD_PREDICATES] = NativeFunction(WORLD_PREDICATES, Primitive(
        WORLD_PREDICATES.name, lambda m, args, node: _return(m, world_predicates), 0, 0))
    for symbol, worst in model.functions.items():
        call = partial(call_worst_case, worst, symbol)
        by_rules = _RESOLVED_BY_RULES.get(symbol.qualified_name())
        if by_rules is not None:
            call = partial(_action_or_worst_case, by_rules, call)
        image.functions[symbol] = NativeFunction(symbol, Primitive(symbol.name, call, 0, None))


# -- action designators: their grounding rules (R20) ----------------------------------------------
# CRAM's action designator resolves to the solutions of (desig:action-grounding designator
# ?grounding) (cram_designators' action-designator.lisp): reference gives the first, and
# keeps it; next-solution gives a new designator, equated with it, that stands for the next.

def _action_or_worst_case(by_rules, worst_case, m, args, node) -> None:
    if len(args) >= 1 and type(args[0]) is Designator and args[0].kind is ACTION:
        by_rules(m, args[0], node)
        return
    worst_case(m, args, node)


def resolve_action(m, designator: Designator, then) -> None:
    """Continue with `then(m, grounding)`: the grounding `designator` stands for (the one
    already found, or the first solution of its rules), or NIL when it has none."""
    data = links(m, designator).data
    if data is not None:
        then(m, data)
        return
    _nth_grounding(m, designator, 0, partial(_resolved, designator, then))


def _nth_grounding(m, designator: Designator, number: int, then) -> None:
    grounder = m.image.functions[m.image.symbol_for("SFI-IMPL:NTH-ACTION-GROUNDING")]
    m.call_function(grounder, (visible(designator), number), then)


def _resolved(designator: Designator, then, m, grounding: object) -> None:
    if grounding is not NIL:
        set_links(m, designator, data=grounding)
    then(m, grounding)


def _reference_action(m, designator: Designator, node) -> None:
    """(desig:reference action-designator): its grounding, and it is effective from now on;
    none: DESIGNATOR-ERROR."""
    resolve_action(m, designator, partial(_referenced, designator, _return))


def _referenced(designator: Designator, then, m, grounding: object) -> None:
    if grounding is NIL:
        _designator_error(m, designator)
        return
    set_links(m, designator, effective=True)
    then(m, grounding)


def _next_action_solution(m, designator: Designator, node) -> None:
    """(desig:next-solution action-designator): a new designator with its description,
    equated with it, standing for its next grounding; NIL when there is none. It references
    the designator first (CRAM's does)."""
    resolve_action(m, designator,
                   partial(_referenced, designator, partial(_next_grounding, designator)))


def _next_grounding(designator: Designator, m, grounding: object) -> None:
    number = links(m, designator).solution + 1
    _nth_grounding(m, designator, number, partial(_next_designator_for, designator, number))


def _next_designator_for(designator: Designator, number: int, m, grounding: object) -> None:
    if grounding is NIL:
        _return(m, NIL)
        return
    successor = make_designator(m, ACTION, designator.properties, designator.quantifier)
    equate(m, designator, successor)
    set_links(m, successor, data=grounding, solution=number)
    _return(m, successor)


def _designator_error(m, designator: Designator) -> None:
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.machine.conditions import FORMAT_ARGUMENTS, FORMAT_CONTROL

    cls = m.image.condition_class(m.image.registry.find("CRAM-DESIGNATORS")
                                  .intern("DESIGNATOR-ERROR"))
    message = f"Cannot resolve action designator {prin1_to_string(designator, pretty=False)}."
    m.signal(ConditionObject(cls, {FORMAT_CONTROL: message, FORMAT_ARGUMENTS: NIL}), True)


_RESOLVED_BY_RULES = {
    "CRAM-DESIGNATORS:REFERENCE": _reference_action,
    "CRAM-DESIGNATORS:NEXT-SOLUTION": _next_action_solution,
}


# -- designator functions -----------------------------------------------------------------------

def _return(m, value: object) -> None:
    m.value = value
    m.mv = None


def _make(m, args, node) -> None:
    kind, properties = args[0], args[1]
    quantifier = args[2] if len(args) > 2 else keyword("A")
    _return(m, make_designator(m, kind, properties, quantifier))


def designator_argument(m, value: object, function: str) -> Designator:
    """The designator `value` is (an opaque value is assumed to be one, see
    assumed_designators.py), or a TYPE-ERROR."""
    designator = assumed.designator_of(m, value)
    if designator is None:
        raise LispError("TYPE-ERROR", f"{function}: not a designator", DATUM=value)
    return designator


def _prop_value(m, args, node) -> None:
    designator = designator_argument(m, args[0], "DESIG-PROP-VALUE")
    _return(m, property_value(m, designator, args[1]))


def _properties(m, args, node) -> None:
    _return(m, assumed.properties(m, designator_argument(m, args[0], "PROPERTIES")))


def _copy(m, args, node) -> None:
    designator = designator_argument(m, args[0], "COPY-DESIGNATOR")
    options = dict(zip(args[1::2], args[2::2], strict=False))
    description = options.get(keyword("NEW-DESCRIPTION"), NIL)
    if type(designator) is AssumedDesignator:
        _return(m, assumed.copy(m, designator, description))
        return
    _return(m, copy_designator(m, designator, description))


def _equate(m, args, node) -> None:
    parent = designator_argument(m, args[0], "EQUATE")
    child = designator_argument(m, args[1], "EQUATE")
    equate(m, parent, child)
    _return(m, args[1])


def _current(m, args, node) -> None:
    assumed.nil_or_designator(m, args[0], lambda designator: visible(current(m, designator)))


def _first(m, args, node) -> None:
    designator = designator_argument(m, args[0], "FIRST-DESIG")
    m.image.chain_history_observed = True
    while links(m, designator).predecessor is not None:
        designator = links(m, designator).predecessor
    _return(m, visible(designator))


def _newest_effective(m, args, node) -> None:
    m.image.chain_history_observed = True

    def newest(designator: Designator) -> object:
        found = newest_effective(m, designator)
        return visible(found) if isinstance(found, Designator) else found

    assumed.nil_or_designator(m, args[0], newest)


def _is_designator(m, args, node) -> None:
    assumed.designator_p(m, args[0])


def _effective(m, args, node) -> None:
    designator = designator_argument(m, args[0], "EFFECTIVE")
    _return(m, T if links(m, designator).effective else NIL)


def _desig_equal(m, args, node) -> None:
    first, second = (designator_argument(m, a, "DESIG-EQUAL") for a in args)
    same_chain = current(m, first) is current(m, second)
    _return(m, T if same_chain else NIL)


def _assumed_designator_p(m, args, node) -> None:
    """For the Prolog engine: is the value a designator nothing is known of (an opaque value
    is assumed to be one here: the engine asks before it reads it as a designator)?"""
    designator = assumed.designator_of(m, args[0]) if assumed.is_opaque(args[0]) else args[0]
    _return(m, T if type(designator) is AssumedDesignator else NIL)


def _assumed_property(m, args, node) -> None:
    """For the Prolog engine: the entries (key value) an assumed designator may have."""
    designator = designator_argument(m, args[0], "SPEC:PROPERTY")
    assumed.property_entries(m, designator, args[1])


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
    "SFI-IMPL:%ASSUMED-DESIGNATOR-P": (_assumed_designator_p, 1, 1),
    "SFI-IMPL:%ASSUMED-PROPERTY": (_assumed_property, 2, 2),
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
    if assumed.is_opaque(designator):
        designator = assumed.designator_of(m, designator) or designator
    if not isinstance(designator, Designator):
        raise LispError("TYPE-ERROR", "EXE:PERFORM: not a designator", DATUM=designator)
    if type(designator) is AssumedDesignator:
        _perform_assumed(m, designator, call)
        return
    _perform_as(m, designator, designator.kind, designator.type_name(), call)


def _perform_as(m, designator: Designator, kind: Symbol, type_name: str | None,
                call: Node | None) -> None:
    """Perform a designator of this kind and type (None: a type no model entry names)."""
    model: Model = m.image.model
    worst = model.atomic_designator(kind.name, type_name)
    if worst is not None:
        inject(m, worst, designator, call, f"perform {kind.name.lower()} {_lower(type_name)}",
               performed=True)
        return
    if kind is ACTION and type_name in model.plans:
        _call_plan(m, model.plans[type_name], designator, call)
        return
    if kind is not ACTION:
        _reference_failure(m, designator, call)
        return
    if type(designator) is Designator:  # CRAM's perform references it
        resolve_action(m, designator, partial(_perform_referenced, designator, call))
        return
    _nth_grounding(m, designator, 0, partial(_perform_grounding, designator, call))


def _perform_referenced(designator: Designator, call: Node | None, m, grounding: object) -> None:
    if grounding is not NIL:
        set_links(m, designator, effective=True)
    _perform_grounding(designator, call, m, grounding)


class PerformAs(Node):
    """Performs a designator as the kind and type a choice gave it."""

    __slots__ = ("designator", "kind", "type_name", "call")

    def __init__(self, designator: Designator, kind: Symbol, type_name: str | None,
                 call: Node | None):
        self.designator, self.kind, self.type_name, self.call = \
            designator, kind, type_name, call
        self.form = None

    def eval(self, m) -> None:
        _perform_as(m, self.designator, self.kind, self.type_name, self.call)


def _perform_assumed(m, designator: AssumedDesignator, call: Node | None) -> None:
    """Perform a designator nothing is known of. CRAM's perform is a generic function on the
    designator's class: an action designator is referenced and its grounding called (R20), a
    motion designator runs a process module (R21), anything else is no applicable method.
    The worst case: it is any action or motion the model knows (each type a choice, recorded
    in the path condition on its :type property), or an action of another type, whose
    grounding the rules decide (none: designator-reference-failure), or a motion of another
    type (designator-reference-failure). Once chosen, the kind is kept: performing the same
    designator (or a copy) again makes the same choice."""
    model: Model = m.image.model
    chosen = assumed.kind(m, designator)
    type_value = property_value(m, designator, TYPE)
    options: list[tuple[Symbol, str]] = []
    if chosen in (None, MOTION):
        options += [(MOTION, name) for name in model.motions]
    if chosen in (None, ACTION):
        options += [(ACTION, name) for name in model.actions]
        options += [(ACTION, name) for name in model.plans if name not in model.actions]
    possible = []
    for kind, name in options:
        condition = _type_is(type_value, name)
        if condition is True or (condition is not False and m.solver.feasible(m.path,
                                                                                condition)):
            possible.append((kind, name, m.path if condition is True
                             else m.path.add(condition)))
    other_kind = ACTION if chosen in (None, ACTION) else MOTION
    others = [name for kind, name in options if kind is other_kind]
    path = _type_is_none_of(m, type_value, others)
    if path is not None:
        possible.append((other_kind, None, path))
    if not possible:
        m.stop_infeasible()
    if len(possible) == 1 and chosen is not None:  # decided before: no new choice
        kind, name, m.path = possible[0]
        _perform_as(m, designator, kind, name, call)
        return
    m.fork_outcomes([_performed_as(m, designator, kind, name, call, path)
                     for kind, name, path in possible])


def _type_is(type_value: object, name: str):
    """'The designator's :type is :NAME': True, False, or a condition (a boolean Sym)."""
    if assumed.is_opaque(type_value):
        from cram_sfi.machine.symbolic import object_equals

        return object_equals(type_value, keyword(name))
    return isinstance(type_value, Symbol) and type_value.name == name


def _type_is_none_of(m, type_value: object, names: list[str]):
    """The path with :type none of `names`, or None when that cannot be."""
    path = m.path
    for name in names:
        condition = _type_is(type_value, name)
        if condition is True:
            return None
        if condition is not False:
            from cram_sfi.machine.symbolic import negate

            negation = negate(condition)
            if not m.solver.feasible(path, negation):
                return None
            path = path.add(negation)
    return path


def _performed_as(m, designator: AssumedDesignator, kind: Symbol, type_name: str | None,
                  call: Node | None, path):
    article = "an" if kind is ACTION else "a"
    what = f"of type {type_name.lower()}" if type_name else "of a type no model entry names"
    text = f"{_describe(designator)} is performed as {article} {kind.name.lower()} {what}"
    return m.snapshot(node=PerformAs(designator, kind, type_name, call), mv=None,
                      heap=assumed.with_kind(m.heap, designator, kind), path=path,
                      trace=(TraceEvent("assume", text, _span(call)), m.trace))


def _perform_grounding(designator: Designator, call: Node | None, m, grounding: object) -> None:
    """R20: call the first grounding (function argument...) of the action designator."""
    if grounding is NIL:
        if getattr(call, "analysed_input", False):
            m.stop_infeasible()  # an input outside the analysed action type's domain
        _reference_failure(m, designator, call)
        return
    if not (isinstance(grounding, Cons) and isinstance(grounding.car, Symbol)):
        raise LispError("SIMPLE-ERROR", "EXE:PERFORM: an action grounding must be a list "
                        "(function argument...)", DATUM=grounding)
    what = _lower(designator.type_name()) if type(designator) is not AssumedDesignator \
        else _describe(designator)
    m.record(TraceEvent("plan", f"perform action {what} -> "
                                f"{grounding.car.qualified_name()}", _span(call)))
    m.call_global(grounding.car, tuple(iter_list(grounding.cdr)), call)


def _lower(name: str | None) -> str:
    return name.lower() if name else "(no type)"


def _call_plan(m, mapping: PlanMapping, designator: Designator, call) -> None:
    arguments = [property_value(m, designator, key) for key in mapping.arguments]
    for argument, key in mapping.keywords:
        arguments += [argument, property_value(m, designator, key)]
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
    if assumed.is_opaque(argument) and (worst.per_designator or worst.result in
                                        ("designator", "designator-or-nil")):
        argument = assumed.designator_of(m, argument) or argument  # it is used as one
    inject(m, worst, argument, node, worst.label if not worst.reasoning
           else symbol.qualified_name().lower())


def inject(m, worst: WorstCase, argument: object, call: Node | None, label: str,
           performed: bool = False) -> None:
    """Fork into every outcome the worst case allows (`performed`: `argument` is the
    designator performed, whose result is no successor of it)."""
    span = _span(call)
    if worst.per_designator and isinstance(argument, Designator):
        known = links(m, argument).data
        if known is not None:
            _return(m, known)
            return
    before = m.heap
    values = _success_values(m, worst, argument, performed)
    with_successor = m.heap  # a new designator exists only where it is the result
    outcomes = []
    for value in values:
        m.heap = before if value is NIL or type(value) is Sym and worst.result == "any" \
            else with_successor
        outcomes.append(_success_state(m, worst, argument, value, label, span))
    m.heap = before
    for failure in worst.failures:
        condition = _failure_instance(m, failure)
        outcomes.append(m.snapshot(
            node=SignalFailure(condition), mv=None,
            trace=(TraceEvent("inject", (_fails_text, label, failure), span), m.trace)))
    m.fork_outcomes(outcomes)


def _success_values(m, worst: WorstCase, argument: object, performed: bool) -> list[object]:
    result = worst.result
    if result == "nil":
        return [NIL]
    if result in ("designator", "designator-or-nil") and performed:
        designator = assumed.unknown_designator(m, "RESULT")
        return [designator] if result == "designator" else [designator, NIL]
    if result in ("designator", "designator-or-nil"):
        designator = _next_designator(m, argument)
        return [designator] if result == "designator" else [designator, NIL]
    return [m.fresh("object" if result == "any" else result,
                    "RESULT" if argument is None else "VALUE")]


def _next_designator(m, argument: object) -> Designator:
    if type(argument) is AssumedDesignator:
        successor = assumed.copy(m, argument, NIL)
        equate(m, argument, successor)
        return successor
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
        (_returns_text, label, value)
    subject = value if type(value) is Sym else None  # the report shows its witness value
    return m.snapshot(node=Const(value), mv=None, heap=heap, path=path,
                      trace=(TraceEvent("inject", text, span, subject), m.trace))


def _fails_text(label: str, failure: Symbol) -> str:
    return f"{label} fails with {display_name(failure)}"


def _returns_text(label: str, value: object) -> str:
    return f"{label} returns {_describe(value)}"


def _links_fields(m, designator: Designator) -> dict:
    current_links = links(m, designator)
    return {name: getattr(current_links, name) for name in Links.__dataclass_fields__}


def _bounded(path, worst: WorstCase, value: object):
    from cram_sfi.machine.symbolic import SYMBOLIC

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

