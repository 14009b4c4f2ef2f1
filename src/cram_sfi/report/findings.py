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
NON_TERMINATION = "non-termination"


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
    kind: str                           # escaped-failure | unbounded-retry | non-termination
    failure: str | None                 # PACKAGE:NAME (None for a loop that never ends)
    origin: Location | None
    handlers: tuple[Location, ...]
    paths: int = 0
    witness: list[TraceEvent] = field(default_factory=list)
    arguments: dict[str, str] = field(default_factory=dict)
    repeats_from: int | None = None     # a cycle's: the first witness step that repeats

    def key(self) -> tuple:
        return (self.kind, self.failure, self.origin, self.handlers)

    def sort_key(self) -> tuple:
        origin = self.origin or Location("", 0, 0)
        return (origin.file, origin.line, origin.column, self.failure or "", self.kind,
                tuple((h.file, h.line, h.column) for h in self.handlers))


@dataclass
class Verdict:
    verdict: str                        # escapes | non-terminating | proven | incomplete
    findings: list[Finding]
    incomplete_reasons: list[str]


def classify(analysis, solver) -> Verdict:
    """The findings and the verdict of one plan's exploration."""
    exploration = analysis.exploration
    findings: dict[tuple, Finding] = {}
    produced_by: dict[tuple, list[int]] = {}  # finding -> the results that are it
    multiplicities = exploration.multiplicities or [1] * len(exploration.results)
    for index, (result, paths) in enumerate(zip(exploration.results, multiplicities,
                                                strict=True)):
        if result.kind == "escaped":
            finding = _finding_for(result.condition, result.state.histories)
        elif result.kind == "cycle":
            finding = _cycle_finding(result.state, result.value)
        else:
            continue
        known = findings.setdefault(finding.key(), finding)
        known.paths += max(paths, 1)
        produced_by.setdefault(finding.key(), []).append(index)
    ordered = sorted(findings.values(), key=Finding.sort_key)
    unfinished = _build_witnesses(ordered, produced_by, exploration, analysis, solver)
    reasons = list(dict.fromkeys(exploration.incomplete_reasons))
    if unfinished:
        reasons.append(f"reporting stopped at the time limit: {unfinished} of "
                       f"{len(ordered)} witnesses not built")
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
    return Verdict(_verdict(ordered, reasons), ordered, reasons)


def _verdict(findings: list[Finding], reasons: list[str]) -> str:
    """escapes: a failure can leave the plan; non-terminating: none can, but the plan can
    run forever (a loop, or a failure retried without end)."""
    if any(finding.kind == ESCAPED_FAILURE for finding in findings):
        return "escapes"
    if findings:
        return "non-terminating"
    return "incomplete" if reasons else "proven"


def _build_witnesses(findings: list[Finding], produced_by: dict[tuple, list[int]],
                     exploration, analysis, solver) -> int:
    """Give each finding its witness (witnesses.py: the shortest path, the same with and
    without the cache) with concrete values from one solver model of that path; how many
    could not be built before the exploration's deadline."""
    import time

    deadline = exploration.deadline
    unfinished = 0
    for finding in findings:
        result = None
        if deadline is None or time.monotonic() < deadline:
            result = _shortest(exploration, produced_by[finding.key()], deadline)
        if result is None:
            unfinished += 1
            continue
        state = result.state
        finding.witness = linked_items(state.trace)
        if result.kind == "cycle":
            finding.repeats_from = max(0, len(finding.witness) - result.value)
        model = solver.z3_model(state.path)
        assigned = {decl.name(): model[decl] for decl in model.decls()} if model is not None \
            else {}
        finding.arguments = _argument_values(assigned, model, state, analysis.arguments)
        finding.witness = [_with_values(event, model, assigned, state.heap)
                           for event in finding.witness]
        if finding.repeats_from is not None:
            finding.witness, finding.repeats_from = _one_round(finding.witness,
                                                               finding.repeats_from)
    return unfinished


def _one_round(witness: list[TraceEvent], repeats_from: int) -> tuple[list[TraceEvent], int]:
    """A cycle's witness with its repeating part cut to one round, and the steps before it
    that only begin a round left out: the search notices a repetition after several rounds
    (it looks states up every few forks), the reader needs one. The same endless run."""
    def same(a: TraceEvent, b: TraceEvent) -> bool:
        return (a.kind, a.text, a.span) == (b.kind, b.text, b.span)

    prefix, cycle = witness[:repeats_from], witness[repeats_from:]
    period = next((p for p in range(1, len(cycle)) if len(cycle) % p == 0
                   and all(same(cycle[i], cycle[i + p]) for i in range(len(cycle) - p))),
                  len(cycle))
    cycle = cycle[:period]
    while prefix and cycle and same(prefix[-1], cycle[-1]):
        cycle = [prefix.pop(), *cycle[:-1]]
    return prefix + cycle, len(prefix)


def _shortest(exploration, results: list[int], deadline: float | None):
    witnesses = exploration.witnesses
    if witnesses is None:  # an exploration made by hand: the first result that is it
        return exploration.results[results[0]]
    return witnesses.shortest(results, deadline)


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


def _cycle_finding(state, repeated: int) -> Finding:
    """A state that repeats one on its own path (`repeated`: how many of the last witness
    steps repeat). A handler that retries in the repeating steps makes it an unbounded retry
    of the failure that handler took, at the `cpl:retry` (the last such retry); else it is a
    loop that never ends, at the innermost loop running there."""
    chain = state.trace
    for _ in range(repeated):
        event, chain = chain
        if event.kind == "handler-exit" and event.place is not None:
            name = display_name(event.subject.cls.name) \
                if isinstance(event.subject, ConditionObject) else "UNKNOWN"
            return Finding(UNBOUNDED_RETRY, name, Location.of(event.place), ())
    return Finding(NON_TERMINATION, None, Location.of(_running_loop(state)), ())


def _running_loop(state):
    """Where the innermost `tagbody` running in the state (a loop expands into one) is."""
    from cram_sfi.machine.nodes import HALT, TagbodyFrame

    frame = state.kont
    while frame is not None and frame is not HALT:
        if type(frame) is TagbodyFrame:
            span = getattr(frame.node.form, "pos", None)
            if span is not None:
                return span
        frame = frame.next
    return getattr(getattr(state.site, "form", None), "pos", None)


def _argument_values(assigned: dict[str, object], model, state, names: dict[str, str]
                     ) -> dict[str, str]:
    """Concrete values for the plan's symbolic arguments on the witness path (`assigned`: the
    variables its model gives a value), as a Lisp user reads them ("3", "NIL", ":LEFT", "a
    non-NIL value"); "a designator" for one the path assumed to be a designator, "any value"
    for one the path does not constrain."""
    from cram_sfi.model.assumed_designators import designator_of_variable

    constants = {decl.name(): decl() for decl in model.decls() if decl.arity() == 0} \
        if model is not None else {}
    values = {}
    for variable, parameter in names.items():
        if designator_of_variable(state.heap, variable) not in (None, NIL):
            values[parameter] = "a designator"
        elif variable in assigned and variable in constants:
            values[parameter] = _lisp_text(constants[variable], model)
        else:
            values[parameter] = "any value"
    return values


def _lisp_text(term: z3.ExprRef, model: z3.ModelRef) -> str:
    """A term's value in the model as Lisp prints it: a number, T or NIL, the literal an
    opaque object equals, else "a non-NIL value" (never the solver's name of a value)."""
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.solver.terms import LITERALS, OBJECT_SORT, TRUTHY

    if term.sort() == OBJECT_SORT:
        for constant, value in LITERALS.values():
            if z3.is_true(model.eval(term == constant, model_completion=True)):
                return prin1_to_string(value, pretty=False)
        truthy = z3.is_true(model.eval(TRUTHY(term), model_completion=True))
        return "a non-NIL value" if truthy else "NIL"
    value = model.eval(term, model_completion=True)
    if z3.is_bool(value):
        return "T" if z3.is_true(value) else "NIL"
    if z3.is_int_value(value):
        return str(value.as_long())
    if z3.is_rational_value(value):
        fraction = value.as_fraction()
        return str(fraction.numerator) if fraction.denominator == 1 else \
            f"{fraction.numerator}/{fraction.denominator}"
    if z3.is_algebraic_value(value):
        return value.approx(12).as_decimal(12).rstrip("?")
    return "any value"


def _with_values(event: TraceEvent, model: z3.ModelRef | None, assigned: dict[str, object],
                 heap) -> TraceEvent:
    """An inject step that returned a symbolic value, with that value on the witness path
    ("returns 3", "returns NIL", "returns :LEFT", "returns a non-NIL value (VALUE!2)",
    "returns any value (VALUE!4)" where the path does not care) in place of the value's
    name; other steps as they are."""
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.model.assumed_designators import designator_of_variable
    from cram_sfi.solver.terms import Sym

    value = event.subject
    if event.kind != "inject" or type(value) is not Sym or model is None:
        return event
    if designator_of_variable(heap, value.name) not in (None, NIL):
        shown = f"a designator ({value.name})"
    elif value.fresh and value.name not in assigned:
        shown = f"any value ({value.name})"
    else:
        shown = _lisp_text(value.term, model)
        if shown == "a non-NIL value":
            shown = f"a non-NIL value ({value.name})"
    return replace(event,
                   message=event.text.replace(prin1_to_string(value, pretty=False), shown))
