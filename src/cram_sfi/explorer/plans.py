"""Analysing plans: a plan (or an action type) is called with fully symbolic arguments and
every execution under the worst case is explored."""

from __future__ import annotations

import difflib
import time
from dataclasses import dataclass, field

from cram_sfi.diagnostics import Diagnostic, InputError
from cram_sfi.lisp.data import Symbol, keyword, lisp_list
from cram_sfi.machine.machine import display_name
from cram_sfi.machine.nodes import Node
from cram_sfi.machine.values import Closure

_SORTS = {"INTEGER": "int", "FIXNUM": "int", "BIT": "int", "REAL": "real", "FLOAT": "real",
          "NUMBER": "real", "SINGLE-FLOAT": "real", "DOUBLE-FLOAT": "real",
          "RATIONAL": "real", "BOOLEAN": "bool"}


@dataclass(frozen=True)
class Target:
    """What is analysed: a plan function, or the performing of an action type."""

    kind: str                    # "plan" | "action"
    label: str                   # as reports name it: FD-PLANS:FETCH, or the action type
    function: Symbol | None = None
    action_type: str | None = None


@dataclass
class PlanAnalysis:
    target: Target
    exploration: object          # explorer.Exploration
    arguments: dict[str, str]    # symbolic variable name -> parameter name
    seconds: float
    unknown_calls: dict[str, int] = field(default_factory=dict)
    assumed_globals: list[str] = field(default_factory=list)
    stopped_at_first: bool = False


# -- choosing targets ---------------------------------------------------------------------------

def resolve_plan(session, name: str) -> Target:
    """`pkg::name`, `pkg:name` or a bare name that only one package defines."""
    candidates = _named_functions(session, name)
    if len(candidates) == 1:
        return Target("plan", display_name(candidates[0]), function=candidates[0])
    if not candidates:
        loaded = [display_name(symbol) for symbol in _user_functions(session)]
        raise InputError(Diagnostic("error", "unknown-plan",
                                    f"no plan or function named {name} was loaded"
                                    f"{_suggestions(name, loaded)}"))
    names = ", ".join(sorted(display_name(c) for c in candidates))
    raise InputError(Diagnostic("error", "ambiguous-plan",
                                f"{name} names several functions ({names}); qualify it "
                                f"with its package"))


def _named_functions(session, name: str) -> list[Symbol]:
    upper = name.upper()
    package_name, _, symbol_name = upper.rpartition(":")
    package_name = package_name.rstrip(":")
    functions = _user_functions(session)
    if package_name:
        package = session.registry.find(package_name)
        return [f for f in functions if f.name == symbol_name and f.package is package]
    return [f for f in functions if f.name == upper]


def _user_functions(session) -> list[Symbol]:
    return [key for key, value in session.image.functions.items()
            if isinstance(key, Symbol) and isinstance(value, Closure) and value.info.user]


def _suggestions(name: str, known: list[str]) -> str:
    """`; did you mean A or B?` among the `known` names (compared by their symbol name too)."""
    by_name: dict[str, list[str]] = {}
    for full in known:
        by_name.setdefault(full.upper(), []).append(full)
        by_name.setdefault(full.upper().rpartition(":")[2], []).append(full)
    close = difflib.get_close_matches(name.upper(), sorted(by_name), n=3, cutoff=0.7)
    found = list(dict.fromkeys(full for key in close for full in by_name[key]))[:3]
    return f"; did you mean {' or '.join(found)}?" if found else ""


def action_types(session) -> list[str]:
    """The action types something performs: the action-grounding rules of the loaded fact
    groups and the model's plans, upper case."""
    from cram_sfi.model.groundings import image_groundings

    grounded = [grounding.action_type for grounding in image_groundings(session.image.fact_groups)]
    modelled = list(session.image.model.plans) if session.image.model else []
    return sorted(set(grounded) | set(modelled))


def all_plans(session, plan_symbols: list[Symbol]) -> list[Target]:
    return [Target("plan", display_name(symbol), function=symbol) for symbol in plan_symbols]


def action_target(session, action_type: str) -> Target:
    """Performing an action designator of `action_type`; an error when nothing grounds it."""
    known = action_types(session)
    if action_type.upper() not in known:
        listed = ", ".join(kind.lower() for kind in known) or "none"
        raise InputError(Diagnostic(
            "error", "unknown-action",
            f"no action-grounding rule or model plan performs actions of type {action_type} "
            f"(types known: {listed}){_suggestions(action_type, [k.lower() for k in known])}"))
    return Target("action", action_type.lower(), action_type=action_type.upper())


# -- the initial call -------------------------------------------------------------------------

class CallWithSymbolicArguments(Node):
    """Calls the plan with a fresh symbolic value for every parameter."""

    __slots__ = ("function", "names")

    def __init__(self, function: Symbol, names: dict[str, str]):
        self.function = function
        self.names = names      # filled with symbolic variable -> parameter name
        self.form = None

    def eval(self, m) -> None:
        closure = m.image.functions[self.function]
        arguments: list[object] = []
        for step in closure.info.steps:
            if step.kind in ("rest", "aux"):
                continue
            sort = _sort_of(closure.info.declared_types.get(step.binding.symbol))
            value = m.fresh(sort, step.binding.symbol.name)
            self.names[value.name] = step.binding.symbol.name
            if step.kind == "key":
                arguments.append(step.keyword)
            arguments.append(value)
        m.call_global(self.function, tuple(arguments), None)


def _sort_of(declared: object) -> str:
    if isinstance(declared, Symbol):
        return _SORTS.get(declared.name, "object")
    return "object"


class PerformSymbolicAction(Node):
    """Performs an action designator of one type whose other properties are symbolic. The
    analysed input is a designator the type's grounding rules accept: a path on which none
    accepts it is no run of the action's plan (CRAM's perform would signal
    DESIGNATOR-REFERENCE-FAILURE before any plan runs), so it is left out."""

    __slots__ = ("action_type", "names")
    analysed_input = True   # read by perform (the model's runtime) when nothing grounds it

    def __init__(self, action_type: str, names: dict[str, str]):
        self.action_type = action_type
        self.names = names
        self.form = None

    def eval(self, m) -> None:
        from cram_sfi.model.designators import make_designator

        properties = [lisp_list([keyword("TYPE"), keyword(self.action_type)])]
        for key in _action_property_keys(m.image, self.action_type):
            value = m.fresh("object", key.name)
            self.names[value.name] = key.name
            properties.append(lisp_list([key, value]))
        designator = make_designator(m, keyword("ACTION"), lisp_list(properties), keyword("A"))
        perform = m.image.registry.find("CRAM-EXECUTIVE").intern("PERFORM")
        m.call_global(perform, (designator,), self)


def _action_property_keys(image, action_type: str) -> list[Symbol]:
    mapping = image.model.plans.get(action_type) if image.model else None
    keys = list(mapping.arguments) + [key for _, key in mapping.keywords] if mapping else []
    keys += [k for k in image.action_property_keys(action_type) if k not in keys]
    return keys


# -- running ------------------------------------------------------------------------------------

def analyse(session, target: Target, limits=None, first: bool = False,
            on_progress=None) -> PlanAnalysis:
    """Explore the target under `limits` (the session's by default)."""
    from cram_sfi.explorer import Explorer

    names: dict[str, str] = {}
    if target.kind == "plan":
        node: Node = CallWithSymbolicArguments(target.function, names)
    else:
        node = PerformSymbolicAction(target.action_type, names)
    unknown_before = dict(session.image.unknown_calls)
    globals_before = dict(session.image.assumed_globals)
    started = time.monotonic()
    explorer = Explorer(session.image, session.solver, limits or session.limits, on_progress)
    exploration = explorer.explore(session.state.with_changes(node=node, env=()),
                                   stop_at_first_escape=first)
    seconds = time.monotonic() - started
    if not exploration.results and exploration.complete:
        exploration.incomplete_reasons.append(_nothing_analysed(target))
    unknown = {display_name_of(name): count - unknown_before.get(name, 0)
               for name, count in session.image.unknown_calls.items()
               if count > unknown_before.get(name, 0)}
    assumed = sorted(display_name(symbol) for symbol, count in
                     session.image.assumed_globals.items()
                     if count > globals_before.get(symbol, 0))
    return PlanAnalysis(target, exploration, names, seconds, dict(sorted(unknown.items())),
                        assumed, first and any(r.kind == "escaped" for r in exploration.results))


def _nothing_analysed(target: Target) -> str:
    """Why an exploration in which no path ended is no proof."""
    if target.kind == "action":
        return (f"no {target.label} action designator is accepted by the grounding rules (every "
                f"input was left out): nothing was analysed")
    return "no path of the plan can run (each contradicts an assumption): nothing was analysed"


def display_name_of(name: object) -> str:
    if isinstance(name, Symbol):
        return display_name(name)
    if isinstance(name, tuple):
        kind, symbol = name
        if kind == "CLASS":
            return f"class {display_name(symbol)}"
        return f"({kind} {display_name(symbol)})"
    return str(name)

