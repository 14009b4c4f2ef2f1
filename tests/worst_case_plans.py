"""Random CRAM-style plans for the worst-case analysis: the state-cache tests and benchmarks.

A plan is one to three `cpl:def-cram-function`s without parameters built from motion performs
(`going`, `looking`, `detecting`, `gripping`, `moving-tcp`, ...), nested
`cpl:with-failure-handling` forms with 1-4 clauses (some `(or ...)` clauses, over the failure
types the body can raise, their parents such as `common-fail:low-level-failure` or
`cpl:plan-failure`, and a few others), `cpl:with-retry-counters` with budgets 0-3 and handlers
that retry under `(cpl:do-retry name (cpl:retry))`, `(return ...)`, signal a high-level failure,
signal the failure they took again (`(cpl:fail e)`, only with `resignal=True`) or fall through
(decline), recovery performs inside handlers, `unwind-protect` forms whose
cleanups perform, high-level `cpl:fail`s, and calls from a function to the ones defined after
it (so no recursion). Every `cpl:retry` is guarded by `do-retry`, so every plan ends under
every fault schedule. The first function, `plan-0`, is the root.

Sizes are bounded (at most `max_performs` performs written in the source, two retry counters,
two calls) so that an exploration without the state cache finishes quickly.

`plans()` is the hypothesis strategy; `generate(seed)` gives the same plan for the same seed
(for benchmarks). Both draw through one grammar: a `Chooser` is either hypothesis's `draw` or
a seeded `random.Random`. Every form of a body is written on its own line, so that
`render(plan, checkpoints=True)` can append `(sfi:checkpoint)` after body statements without
moving any other form: findings (which name source positions) stay comparable.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TypeVar

from hypothesis import strategies as st

PACKAGE = "generated-plan"
ROOT = "plan-0"
MAX_DEPTH = 3            # nested handlers / unwind-protects inside one function body
MAX_COUNTERS = 2
MAX_CALLS = 2

# The plan vocabulary: motion types and what their process modules signal (CPL.md section 6).
MOTION_FAILURES = {
    "going": ("navigation-goal-not-reached", "navigation-pose-unreachable"),
    "looking": ("ptu-low-level-failure", "ptu-goal-not-reached"),
    "detecting": ("perception-low-level-failure", "perception-object-not-found"),
    "gripping": ("gripper-closed-completely",),
    "moving-torso": ("torso-goal-not-reached",),
    "opening-gripper": ("gripper-goal-not-reached",),
    "moving-tcp": ("manipulation-goal-not-reached", "manipulation-pose-unreachable",
                   "torso-goal-not-reached"),
}
MOTIONS = tuple(MOTION_FAILURES)

HIGH_LEVEL_FAILURES = ("object-unfetchable", "object-undeliverable",
                       "object-nowhere-to-be-found", "navigation-goal-in-collision")

# Each failure type's parent, up to cpl:plan-failure (CPL.md section 6), by common-fail name.
PARENTS = {
    "navigation-goal-not-reached": "navigation-low-level-failure",
    "navigation-pose-unreachable": "navigation-low-level-failure",
    "navigation-low-level-failure": "low-level-failure",
    "ptu-goal-not-reached": "ptu-low-level-failure",
    "ptu-low-level-failure": "low-level-failure",
    "perception-object-not-found": "perception-low-level-failure",
    "perception-low-level-failure": "low-level-failure",
    "gripper-closed-completely": "gripper-low-level-failure",
    "gripper-goal-not-reached": "gripper-low-level-failure",
    "gripper-low-level-failure": "manipulation-low-level-failure",
    "torso-goal-not-reached": "torso-low-level-failure",
    "torso-low-level-failure": "manipulation-low-level-failure",
    "manipulation-goal-not-reached": "manipulation-low-level-failure",
    "manipulation-pose-unreachable": "manipulation-low-level-failure",
    "manipulation-low-level-failure": "low-level-failure",
    "low-level-failure": "plan-failure",
    "navigation-goal-in-collision": "navigation-high-level-failure",
    "navigation-high-level-failure": "high-level-failure",
    "object-unfetchable": "high-level-failure",
    "object-undeliverable": "high-level-failure",
    "object-nowhere-to-be-found": "high-level-failure",
    "high-level-failure": "plan-failure",
}
CLAUSE_TYPES = tuple(sorted({*PARENTS, *PARENTS.values()}))


def qualified(failure: str) -> str:
    """The type as plans write it: cpl:plan-failure, common-fail:<name> for the others."""
    return "cpl:plan-failure" if failure == "plan-failure" else f"common-fail:{failure}"


def ancestors(failure: str) -> list[str]:
    """The failure type and its parents, innermost first."""
    chain = [failure]
    while chain[-1] in PARENTS:
        chain.append(PARENTS[chain[-1]])
    return chain


# -- the plan tree --------------------------------------------------------------------------------

@dataclass(frozen=True)
class Perform:
    motion: str


@dataclass(frozen=True)
class CallPlan:
    name: str


@dataclass(frozen=True)
class Fail:
    failure: str


@dataclass(frozen=True)
class Log:
    text: str


@dataclass(frozen=True)
class Counter:
    name: str
    budget: int


@dataclass(frozen=True)
class Ending:
    """How a handler clause ends: return | return-value | fail | decline | retry. A `retry`
    runs `(cpl:do-retry counter (cpl:retry))`, then, when the counter is exhausted, `then`."""

    kind: str
    failure: str | None = None
    counter: str | None = None
    then: Ending | None = None


@dataclass(frozen=True)
class Clause:
    types: tuple[str, ...]
    recovery: tuple[object, ...]
    ending: Ending


@dataclass(frozen=True)
class Handled:
    """`(cpl:with-failure-handling clauses body...)`, inside `with-retry-counters` if counted."""

    counter: Counter | None
    clauses: tuple[Clause, ...]
    body: tuple[object, ...]


@dataclass(frozen=True)
class Protected:
    body: tuple[object, ...]
    cleanup: tuple[object, ...]


@dataclass(frozen=True)
class Function:
    name: str
    body: tuple[object, ...]


@dataclass(frozen=True)
class Plan:
    functions: tuple[Function, ...]

    @property
    def root(self) -> str:
        """The root plan as `check` names it."""
        return f"{PACKAGE}::{self.functions[0].name}"

    def source(self, checkpoints: bool = False) -> str:
        return render(self, checkpoints)


# -- choosing -------------------------------------------------------------------------------------

T = TypeVar("T")


class Chooser:
    """Where the grammar's choices come from. The first option of `choice` and the low end of
    `integer` are the simplest, which is where hypothesis shrinks to."""

    def integer(self, low: int, high: int) -> int:
        raise NotImplementedError

    def choice(self, options: Sequence[T]) -> T:
        return options[self.integer(0, len(options) - 1)]

    def chance(self, percent: int) -> bool:
        return self.integer(0, 99) >= 100 - percent


class RandomChooser(Chooser):
    def __init__(self, seed: int):
        self.random = random.Random(seed)

    def integer(self, low: int, high: int) -> int:
        return self.random.randint(low, high)


class DrawChooser(Chooser):
    def __init__(self, draw):
        self.draw = draw

    def integer(self, low: int, high: int) -> int:
        return self.draw(st.integers(low, high))


@dataclass
class Budget:
    performs: int
    max_retries: int
    counters: int = MAX_COUNTERS
    calls: int = MAX_CALLS
    next_counter: int = 0
    resignal: bool = False  # handlers may end by signalling their condition again


@dataclass
class Context:
    """What a form being generated may refer to."""

    chooser: Chooser
    budget: Budget
    callees: dict[str, frozenset[str]]          # callable plan -> failures that can leave it
    counters: tuple[Counter, ...] = ()
    raised: set[str] = field(default_factory=set)

    def with_counter(self, counter: Counter | None) -> Context:
        if counter is None:
            return self
        return Context(self.chooser, self.budget, self.callees, (*self.counters, counter),
                       self.raised)


# -- the grammar ----------------------------------------------------------------------------------

def generate_plan(chooser: Chooser, max_performs: int = 6, max_retries: int = 3,
                  resignal: bool = False) -> Plan:
    budget = Budget(performs=max_performs, max_retries=max_retries, resignal=resignal)
    count = chooser.integer(1, 3)
    callees: dict[str, frozenset[str]] = {}
    functions = []
    for index in reversed(range(count)):
        name = f"plan-{index}"
        context = Context(chooser, budget, dict(callees))
        body = statements(context, 0)
        functions.append(Function(name, body))
        callees[name] = frozenset(context.raised)
    return Plan(tuple(reversed(functions)))


def statements(context: Context, depth: int) -> tuple[object, ...]:
    """One to three forms. A `cpl:fail` ends the list (nothing after it could run), and once
    the performs are used up one last form at most follows."""
    forms = [statement(context, depth)]
    for _ in range(context.chooser.integer(0, 2)):
        if context.budget.performs <= 0 or isinstance(forms[-1], Fail):
            break
        forms.append(statement(context, depth))
    return tuple(forms)


def statement(context: Context, depth: int) -> object:
    if context.budget.performs <= 0:
        return fail(context) if context.chooser.chance(30) else Log("step")
    kinds = ["perform", "perform", "perform"]
    if depth < MAX_DEPTH:
        kinds += ["handled", "handled", "handled", "protected"]
    if context.callees and context.budget.calls > 0:
        kinds += ["call", "call"]
    kind = context.chooser.choice(kinds)
    if kind == "handled":
        return handled(context, depth + 1)
    if kind == "protected":
        return protected(context, depth + 1)
    if kind == "call":
        return call(context)
    if context.chooser.chance(10):
        return fail(context)
    return perform(context)


def perform(context: Context) -> object:
    if context.budget.performs <= 0:
        return Log("step")
    context.budget.performs -= 1
    motion = context.chooser.choice(MOTIONS)
    context.raised.update(MOTION_FAILURES[motion])
    return Perform(motion)


def fail(context: Context) -> Fail:
    failure = context.chooser.choice(HIGH_LEVEL_FAILURES)
    context.raised.add(failure)
    return Fail(failure)


def call(context: Context) -> CallPlan:
    context.budget.calls -= 1
    name = context.chooser.choice(sorted(context.callees))
    context.raised.update(context.callees[name])
    return CallPlan(name)


def handled(context: Context, depth: int) -> Handled:
    counter = new_counter(context)
    inner = context.with_counter(counter)
    body_context = Context(inner.chooser, inner.budget, inner.callees, inner.counters)
    body = statements(body_context, depth)
    context.raised.update(body_context.raised)
    clauses = tuple(clause(inner, sorted(body_context.raised))
                    for _ in range(context.chooser.integer(1, 4)))
    context.raised.update(inner.raised)
    return Handled(counter, clauses, body)


def new_counter(context: Context) -> Counter | None:
    budget = context.budget
    if budget.counters <= 0 or not context.chooser.chance(60):
        return None
    budget.counters -= 1
    budget.next_counter += 1
    return Counter(f"retries-{budget.next_counter}",
                   context.chooser.integer(0, budget.max_retries))


def protected(context: Context, depth: int) -> Protected:
    body = statements(context, depth)
    cleanup = (perform(context),) if context.budget.performs and context.chooser.chance(70) \
        else (Log("cleanup"),)
    return Protected(body, cleanup)


def clause(context: Context, raised: list[str]) -> Clause:
    chooser = context.chooser
    types = tuple(dict.fromkeys(clause_type(chooser, raised)
                                for _ in range(chooser.integer(1, 3))))
    recovery = (perform(context),) if context.budget.performs and chooser.chance(25) else ()
    return Clause(types, recovery, ending(context))


def clause_type(chooser: Chooser, raised: list[str]) -> str:
    """Mostly a type the body can raise, or one of its parents; sometimes any type."""
    if raised and chooser.chance(80):
        chain = ancestors(chooser.choice(raised))
        return chain[min(chooser.integer(0, 2), len(chain) - 1)]
    return chooser.choice(CLAUSE_TYPES)


def ending(context: Context) -> Ending:
    chooser = context.chooser
    kinds = ["decline", "return", "return-value", "fail"]
    if context.counters:
        kinds += ["retry", "retry", "retry"]
    if context.budget.resignal:
        kinds += ["resignal"]
    kind = chooser.choice(kinds)
    if kind == "fail":
        failure = chooser.choice(HIGH_LEVEL_FAILURES)
        context.raised.add(failure)
        return Ending("fail", failure=failure)
    if kind != "retry":
        return Ending(kind)
    counter = chooser.choice(context.counters).name
    then = chooser.choice(["decline", "fail", "return"]
                          + ["resignal"] * context.budget.resignal)
    if then == "fail":
        failure = chooser.choice(HIGH_LEVEL_FAILURES)
        context.raised.add(failure)
        return Ending("retry", counter=counter, then=Ending("fail", failure=failure))
    return Ending("retry", counter=counter, then=Ending(then))


@st.composite
def plans(draw, max_performs: int = 6, max_retries: int = 3, resignal: bool = False) -> Plan:
    """Hypothesis strategy: random plans of the shape described in the module docstring."""
    return generate_plan(DrawChooser(draw), max_performs, max_retries, resignal)


def generate(seed: int, max_performs: int = 6, max_retries: int = 3,
             resignal: bool = False) -> Plan:
    """The same plan for the same seed."""
    return generate_plan(RandomChooser(seed), max_performs, max_retries, resignal)


# -- rendering ------------------------------------------------------------------------------------

def render(plan: Plan, checkpoints: bool = False) -> str:
    parts = [f"(defpackage :{PACKAGE} (:use :cl))", f"(in-package :{PACKAGE})", ""]
    for function in plan.functions:
        parts += [f"(cpl:def-cram-function {function.name} ()",
                  *closed(indent(2, body_lines(function.body, checkpoints))), ""]
    return "\n".join(parts)


def indent(width: int, lines: list[str]) -> list[str]:
    return [" " * width + line for line in lines]


def closed(lines: list[str], count: int = 1) -> list[str]:
    return [*lines[:-1], lines[-1] + ")" * count]


def body_lines(forms: Sequence[object], checkpoints: bool) -> list[str]:
    lines: list[str] = []
    for form in forms:
        form_lines = form_text(form, checkpoints)
        if checkpoints and len(form_lines) == 1:
            form_lines = [form_lines[0] + " (sfi:checkpoint)"]
        lines += form_lines
    return lines


def form_text(form: object, checkpoints: bool) -> list[str]:
    if isinstance(form, Perform):
        return [f"(exe:perform (desig:a motion (type {form.motion})))"]
    if isinstance(form, CallPlan):
        return [f"({form.name})"]
    if isinstance(form, Fail):
        return [f"(cpl:fail '{qualified(form.failure)})"]
    if isinstance(form, Log):
        return [f'(roslisp:ros-info ({PACKAGE}) "{form.text}")']
    if isinstance(form, Handled):
        return handled_text(form, checkpoints)
    if isinstance(form, Protected):
        return protected_text(form, checkpoints)
    raise TypeError(f"not a plan form: {form!r}")


def handled_text(form: Handled, checkpoints: bool) -> list[str]:
    clause_lines: list[str] = []
    for index, each in enumerate(form.clauses):
        lines = clause_text(each)
        prefix = "    ((" if index == 0 else "     ("
        clause_lines += [prefix + lines[0], *indent(6, lines[1:])]
    lines = ["(cpl:with-failure-handling", *closed(clause_lines),
             *closed(indent(2, body_lines(form.body, checkpoints)))]
    if form.counter is None:
        return lines
    header = f"(cpl:with-retry-counters (({form.counter.name} {form.counter.budget}))"
    return [header, *closed(indent(2, lines))]


def clause_text(each: Clause) -> list[str]:
    names = [qualified(t) for t in each.types]
    spec = names[0] if len(names) == 1 else f"(or {' '.join(names)})"
    body = ["(declare (ignorable e))"]
    body += [line for form in each.recovery for line in form_text(form, False)]
    body += ending_text(each.ending)
    return [f"{spec} (e)", *closed(body)]


def ending_text(end: Ending) -> list[str]:
    if end.kind == "return":
        return ["(return)"]
    if end.kind == "return-value":
        return ["(return :recovered)"]
    if end.kind == "fail":
        return [f"(cpl:fail '{qualified(end.failure)})"]
    if end.kind == "resignal":
        return ["(cpl:fail e)"]
    if end.kind == "decline":
        return [f'(roslisp:ros-warn ({PACKAGE}) "declining ~a" e)']
    return [f"(cpl:do-retry {end.counter} (cpl:retry))", *ending_text(end.then)]


def protected_text(form: Protected, checkpoints: bool) -> list[str]:
    return ["(unwind-protect", "     (progn",
            *closed(indent(7, body_lines(form.body, checkpoints))),
            *closed(indent(2, body_lines(form.cleanup, checkpoints)))]
