"""From explored paths to findings and verdicts (DESIGN.md decisions 8 and 9).

A finding is a class of top-level failures: (failure type, where it was signalled, the handlers
it passed through). Its witness is the shortest path found that produces it: the chronological
trace of that path, with concrete values from one solver model of it for the symbolic
arguments and for what the worst case returned.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import z3

from cram_sfi.lisp.data import NIL, Span, Symbol
from cram_sfi.machine.machine import display_name
from cram_sfi.machine.state import TraceEvent, linked_items
from cram_sfi.machine.values import ConditionObject

ESCAPED_FAILURE = "escaped-failure"
UNBOUNDED_RETRY = "unbounded-retry"


@dataclass(frozen=True)
class Location:
    file: str
    line: int
    column: int

    @classmethod
    def of(cls, span: Span | None) -> Location | None:
        return cls(span.file, span.line, span.column) if span is not None else None

    def as_json(self) -> dict:
        return {"file": self.file, "line": self.line, "column": self.column}

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass
class Finding:
    kind: str                           # escaped-failure | unbounded-retry
    failure: str                        # PACKAGE:NAME
    origin: Location | None
    handlers: tuple[Location, ...]
    paths: int = 0
    witness: list[TraceEvent] = field(default_factory=list)
    arguments: dict[str, str] = field(default_factory=dict)

    def key(self) -> tuple:
        return (self.kind, self.failure, self.origin, self.handlers)

    def sort_key(self) -> tuple:
        origin = self.origin or Location("", 0, 0)
        return (origin.file, origin.line, origin.column, self.failure, self.kind,
                tuple((h.file, h.line, h.column) for h in self.handlers))


@dataclass
class Verdict:
    verdict: str                        # escapes | proven | incomplete
    findings: list[Finding]
    incomplete_reasons: list[str]


def classify(analysis, solver) -> Verdict:
    """The findings and the verdict of one plan's exploration."""
    exploration = analysis.exploration
    findings: dict[tuple, Finding] = {}
    witness_states: dict[tuple, object] = {}  # the path of each finding's shortest witness
    multiplicities = exploration.multiplicities or [1] * len(exploration.results)
    for result, paths in zip(exploration.results, multiplicities, strict=True):
        if result.kind == "escaped":
            finding = _finding_for(result.condition, result.state.histories)
        elif result.kind == "cycle":
            finding = _cycle_finding(result.state)
        else:
            continue
        events = linked_items(result.state.trace)
        known = findings.get(finding.key())
        if known is None or len(events) < len(known.witness):
            finding.paths = known.paths if known else 0
            finding.witness = events
            findings[finding.key()] = known = finding
            witness_states[finding.key()] = result.state
        known.paths += max(paths, 1)
    for key, state in witness_states.items():  # one model per finding, not per witness tried
        model = solver.z3_model(state.path)
        assigned = {decl.name(): model[decl] for decl in model.decls()} if model is not None \
            else {}
        findings[key].arguments = _argument_values(assigned, state, analysis.arguments)
        findings[key].witness = [_with_values(event, model, assigned, state.heap)
                                 for event in findings[key].witness]
    reasons = list(dict.fromkeys(exploration.incomplete_reasons))
    if analysis.unknown_calls and not getattr(analysis, "assume_unknown", False):
        reasons.append("unknown functions assumed to return any value: "
                       + ", ".join(analysis.unknown_calls))
    if analysis.assumed_globals and not getattr(analysis, "assume_unknown", False):
        reasons.append("unknown global variables assumed to have any value: "
                       + ", ".join(analysis.assumed_globals))
    predicates = assumed_predicates(exploration)
    if predicates and not getattr(analysis, "assume_unknown", False):
        reasons.append("unknown Prolog predicates assumed to fail or succeed with any "
                       "values: " + ", ".join(predicates))
    if analysis.stopped_at_first:
        reasons.append("stopped at the first finding (--first)")
    ordered = sorted(findings.values(), key=Finding.sort_key)
    verdict = "escapes" if ordered else ("incomplete" if reasons else "proven")
    return Verdict(verdict, ordered, reasons)


def _finding_for(condition: object, histories) -> Finding:
    origin, handlers = histories.get(condition, (None, ()))
    name = display_name(condition.cls.name) if isinstance(condition, ConditionObject) \
        else "UNKNOWN"
    return Finding(ESCAPED_FAILURE, name, Location.of(origin),
                   tuple(Location.of(span) for span in handlers))


def assumed_predicates(exploration) -> list[str]:
    """The Prolog predicates nobody defines that some explored path assumed, by name."""
    from cram_sfi.model.groundings import assumed_predicates as on_path

    names = {display_name(predicate) for result in exploration.results
             if result.state is not None for predicate in on_path(result.state)
             if isinstance(predicate, Symbol)}
    return sorted(names)


def assumed_designators(exploration, arguments: dict[str, str]) -> list[dict]:
    """The opaque values some explored path assumed to be designators (because the plan
    used them as designators), by name (a plan argument's parameter name, `?OBJECT`; a
    property of such a designator, `?OBJECT.LOCATION`; ...), each with where it was first
    used as one (the earliest such place over all paths), sorted by name."""
    from cram_sfi.model.assumed_designators import assumed_labels

    first: dict[str, Location | None] = {}
    for result in exploration.results:
        if result.state is None:
            continue
        for label, span in assumed_labels(result.state):
            location = Location.of(span)
            if label not in first or _earlier(location, first[label]):
                first[label] = location
    parameters = set(arguments.values())
    return [{"name": label, "argument": label in parameters,
             "location": location.as_json() if location is not None else None}
            for label, location in sorted(first.items())]


def _earlier(location: Location | None, than: Location | None) -> bool:
    if location is None:
        return False
    return than is None or (location.file, location.line, location.column) < \
        (than.file, than.line, than.column)


def _cycle_finding(state) -> Finding:
    """A state that repeats one on its own path: the last handler exit closed the loop."""
    chain = state.trace
    while chain is not None:
        event, chain = chain
        if event.kind == "handler-exit":
            name = display_name(event.subject.cls.name) \
                if isinstance(event.subject, ConditionObject) else "UNKNOWN"
            return Finding(UNBOUNDED_RETRY, name, Location.of(event.span), ())
    return Finding(UNBOUNDED_RETRY, "UNKNOWN", None, ())


def _argument_values(assigned: dict[str, object], state, names: dict[str, str]
                     ) -> dict[str, str]:
    """Concrete values for the plan's symbolic arguments on the witness path (`assigned`: the
    variables its model gives a value; "a designator" for one the path assumed to be a
    designator)."""
    from cram_sfi.model.assumed_designators import designator_of_variable

    values = {}
    for variable, parameter in names.items():
        value = assigned.get(variable)
        if designator_of_variable(state.heap, variable) not in (None, NIL):
            values[parameter] = "a designator"
        else:
            values[parameter] = str(value) if value is not None else "any value"
    return values


def _with_values(event: TraceEvent, model: z3.ModelRef | None, assigned: dict[str, object],
                 heap) -> TraceEvent:
    """An inject step that returned a symbolic value, with that value on the witness path
    ("returns 3", "returns NIL", "returns a non-NIL value (VALUE!2)", "returns any value
    (VALUE!4)" where the path does not care) in place of the value's name; other steps as
    they are."""
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.model.assumed_designators import designator_of_variable
    from cram_sfi.solver.terms import TRUTHY, Sym

    value = event.subject
    if event.kind != "inject" or type(value) is not Sym or model is None:
        return event
    if designator_of_variable(heap, value.name) not in (None, NIL):
        shown = f"a designator ({value.name})"
    elif value.fresh and value.name not in assigned:
        shown = f"any value ({value.name})"
    elif value.sort in ("int", "real"):
        shown = str(model.eval(value.term, model_completion=True))
    elif value.sort == "bool":
        shown = "T" if z3.is_true(model.eval(value.term, model_completion=True)) else "NIL"
    elif z3.is_true(model.eval(TRUTHY(value.term), model_completion=True)):
        shown = f"a non-NIL value ({value.name})"
    else:
        shown = "NIL"
    return replace(event,
                   message=event.text.replace(prin1_to_string(value, pretty=False), shown))
