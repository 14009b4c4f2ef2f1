"""What the action-grounding rules (R20) say, read from the rules without running them.

A rule `(<- (desig:action-grounding ?d (plan argument...)) goal...)` maps the action type T
when its body requires `(spec:property ?d (:type :T))` (or `desig:desig-prop`): as a goal of
the body, or inside `and`, `once` or an `or` (one type per alternative). Its arguments come
from the designator: a variable that a property goal binds comes from that property; `?d`, or
a designator equated with it by `desig:current-designator` or `equal`, is the designator
itself; a constant stands for itself; anything else is computed by the rule. `check --action`
gives a designator every property a rule for the type reads (outside `not`), and the
inventory lists each mapping.

Symbols are matched by name and package name (CRAM's or the nickname plans write), because
the inventory reads plans without the prelude that defines CRAM's packages.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from cram_sfi.lisp.data import Cons, Span, Symbol, iter_list, list_items

_DESIGNATORS = {"CRAM-DESIGNATORS", "DESIG"}
_SPECIFICATION = {"CRAM-DESIGNATOR-SPECIFICATION", "SPEC"}
_TYPE = "TYPE"


@dataclass(frozen=True)
class Argument:
    """Where one argument of the plan call comes from."""

    source: str                 # "property" | "designator" | "constant" | "computed"
    key: Symbol | None = None   # the property key, for "property"
    term: object = None         # the constant, or the rule's variable for "computed"


@dataclass(frozen=True)
class ActionGrounding:
    action_type: str                    # the type's name, upper case: FETCHING
    function: Symbol                    # the plan the grounding calls
    arguments: tuple[Argument, ...]
    properties: tuple[Symbol, ...]      # keys the rule reads from the designator, not :type
    fact_group: Symbol
    span: Span | None = None


@dataclass
class _Reading:
    """What a scan of a rule's body found."""

    aliases: set[Symbol]                                # variables naming the designator
    types: list[str] = field(default_factory=list)
    reads: list[tuple[Symbol, object]] = field(default_factory=list)  # (key, value term)


def action_groundings(groups: Iterable[tuple[Symbol, Iterable[object], Iterable[Span | None]]]
                      ) -> list[ActionGrounding]:
    """Every action type mapping of the fact groups, given as (name, rule forms, spans), in
    fact-group and rule order."""
    found: list[ActionGrounding] = []
    for name, rules, spans in groups:
        for rule, span in zip(rules, spans, strict=False):
            found.extend(_rule_groundings(name, rule, span))
    return found


def image_groundings(fact_groups: dict) -> list[ActionGrounding]:
    """The mappings of an image's fact groups (`Image.fact_groups`: name -> (predicates,
    rules))."""
    groups = []
    for name, (_predicates, rules) in fact_groups.items():
        forms = [rule for rule in iter_list(rules) if _operator(rule) == "<-"]
        groups.append((name, forms, [getattr(rule, "pos", None) for rule in forms]))
    return action_groundings(groups)


def property_keys(fact_groups: dict, action_type: str) -> list[Symbol]:
    """The properties the grounding rules of `action_type` read, in the order first read."""
    keys: list[Symbol] = []
    for grounding in image_groundings(fact_groups):
        if grounding.action_type == action_type.upper():
            keys += [key for key in grounding.properties if key not in keys]
    return keys


# -- one rule -----------------------------------------------------------------------------------

def _rule_groundings(group: Symbol, rule: object, span: Span | None) -> list[ActionGrounding]:
    parts = list_items(rule) if _operator(rule) == "<-" else []
    if len(parts) < 2 or not _is(_head_symbol(parts[1]), "ACTION-GROUNDING", _DESIGNATORS):
        return []
    head = list_items(parts[1])
    if len(head) != 3 or not _is_variable(head[1]) or not isinstance(head[2], Cons) \
            or not isinstance(head[2].car, Symbol):
        return []
    reading = _Reading({head[1]})
    _scan(parts[2:], reading, required=True)
    arguments = tuple(_argument(term, reading) for term in list_items(head[2].cdr))
    properties = tuple(dict.fromkeys(key for key, _value in reading.reads))
    return [ActionGrounding(action_type, head[2].car, arguments, properties, group, span)
            for action_type in dict.fromkeys(reading.types)]


def _scan(goals: list[object], reading: _Reading, required: bool) -> None:
    """Follow the goals in order; `required`: every solution of the body passes them."""
    for goal in goals:
        name, arguments = _operator(goal), list_items(goal.cdr) if isinstance(goal, Cons) else []
        if name in ("AND", "ONCE"):
            _scan(arguments, reading, required)
        elif name == "OR":
            _scan(arguments, reading, required)
        elif name == "->":
            _scan(arguments, reading, False)
        elif name in ("NOT", "FORALL"):
            continue
        else:
            _read_goal(goal, arguments, reading, required)


def _read_goal(goal: object, arguments: list[object], reading: _Reading,
               required: bool) -> None:
    symbol = _head_symbol(goal)
    if _is_property_predicate(symbol) and len(arguments) == 2:
        _read_property(arguments, reading, required)
    elif _is(symbol, "CURRENT-DESIGNATOR", _DESIGNATORS) or _operator(goal) == "EQUAL":
        if len(arguments) == 2:
            _alias(arguments, reading)


def _read_property(arguments: list[object], reading: _Reading, required: bool) -> None:
    designator, pattern = arguments
    pair = list_items(pattern) if isinstance(pattern, Cons) else []
    if designator not in reading.aliases or len(pair) != 2:
        return
    key, value = pair
    if not (isinstance(key, Symbol) and key.is_keyword):
        return
    if key.name == _TYPE:
        if required and isinstance(value, Symbol) and value.is_keyword:
            reading.types.append(value.name)
        return
    reading.reads.append((key, value))


def _alias(arguments: list[object], reading: _Reading) -> None:
    first, second = arguments
    if first in reading.aliases and _is_variable(second):
        reading.aliases.add(second)
    elif second in reading.aliases and _is_variable(first):
        reading.aliases.add(first)


def _argument(term: object, reading: _Reading) -> Argument:
    if not _is_variable(term):
        return Argument("constant", term=term)
    if term in reading.aliases:
        return Argument("designator")
    for key, value in reading.reads:
        if value is term:
            return Argument("property", key=key)
    return Argument("computed", term=term)


# -- symbols ------------------------------------------------------------------------------------

def _operator(form: object) -> str | None:
    symbol = _head_symbol(form)
    return symbol.name if symbol is not None else None


def _head_symbol(form: object) -> Symbol | None:
    if isinstance(form, Cons) and isinstance(form.car, Symbol):
        return form.car
    return None


def _is(symbol: Symbol | None, name: str, packages: set[str]) -> bool:
    if symbol is None or symbol.name != name or symbol.package is None:
        return False
    return bool({symbol.package.name, *symbol.package.nicknames} & packages)


def _is_property_predicate(symbol: Symbol | None) -> bool:
    return _is(symbol, "PROPERTY", _SPECIFICATION) or _is(symbol, "DESIG-PROP", _DESIGNATORS)


def _is_variable(term: object) -> bool:
    return isinstance(term, Symbol) and term.name.startswith("?") and not term.is_keyword \
        and term.name not in ("?", "?_")


# -- the worst case for predicates nobody defines (for reports) ----------------------------------

def assumed_predicates(state) -> list[Symbol]:
    """The predicates a path assumed under the worst case (no rule and no builtin defines
    them: each may fail or succeed with fresh values), oldest first. The engine keeps them per
    path in `sfi-impl::*assumed-predicates*` (45-prolog-engine.lisp)."""
    from cram_sfi.lisp.data import NIL, impl_symbol

    recorded = state.globals.get(impl_symbol("*ASSUMED-PREDICATES*"), NIL)
    return list(reversed(list_items(recorded)))
