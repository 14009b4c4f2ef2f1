"""`cram-sfi check`: load the sources and the model, analyse each target, build the report."""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

from cram_sfi.diagnostics import InputError
from cram_sfi.explorer import Limits, LoadError, Session
from cram_sfi.explorer.plans import Target, action_target, all_plans, analyse, resolve_plan
from cram_sfi.explorer.search import fewer_collections
from cram_sfi.loader.systems import NO_SEARCH, SystemSearch
from cram_sfi.report.canonical import plan_report, report
from cram_sfi.report.findings import classify
from cram_sfi.report.progress import Progress


@dataclass
class CheckOptions:
    paths: list[str]
    features: frozenset[str] | None = None
    systems: SystemSearch = NO_SEARCH  # where systems are, which to load by name
    plans: list[str] = field(default_factory=list)
    actions: list[str] = field(default_factory=list)
    all_plans: bool = False
    model: str | None = None
    first: bool = False
    time_limit: float | None = None
    max_states: int = 1_000_000
    max_steps: int = 50_000_000
    search: str = "dfs"
    assume_unknown: bool = False
    progress: bool = False
    cache: bool = True
    summaries: bool = True


def check(options: CheckOptions) -> tuple[dict, list]:
    """The canonical report of every target, and the loader's warnings."""
    with fewer_collections():
        return _check(options)


def _check(options: CheckOptions) -> tuple[dict, list]:
    session = load_session(options)
    try:
        chosen = targets(session, options)
    except InputError as problem:
        raise _after_warnings(session, problem) from None
    progress = Progress(enabled=options.progress)
    plans = []
    try:
        for number, target in enumerate(chosen, start=1):
            progress.begin_plan(target.label, number, len(chosen))
            limits = _share_of_the_time(session.limits, len(chosen) - number + 1)
            analysis = analyse(session, target, limits, first=options.first,
                               on_progress=progress.on_progress)
            analysis.assume_unknown = options.assume_unknown
            plans.append(plan_report(analysis, classify(analysis, session.solver)))
    finally:
        progress.close()
    return report(plans), session.warnings


def _share_of_the_time(limits: Limits, plans_left: int) -> Limits:
    """The limits of the next of `plans_left` plans: an even share of the run's time left
    (what a plan leaves unused goes to the plans after it)."""
    if limits.deadline is None:
        return limits
    now = time.monotonic()
    return replace(limits, deadline=now + max(0.0, limits.deadline - now) / plans_left)


def load_session(options: CheckOptions) -> Session:
    """The sources and the model loaded; the time limit is the run's, not each plan's: from
    when the sources begin to load (after cram-sfi's prelude) to the last plan's report."""
    from cram_sfi.model import find_model_file

    session = Session()
    deadline = None if options.time_limit is None else time.monotonic() + options.time_limit
    session.set_limits(Limits(max_steps=options.max_steps, max_states=options.max_states,
                              time_limit=options.time_limit, deadline=deadline,
                              search=options.search, cache=options.cache,
                              summaries=options.summaries))
    try:
        session.load_paths(options.paths, options.features, options.systems)
        session.use_model(options.model or find_model_file(options.paths))
    except LoadError as error:
        raise _after_warnings(session, InputError(error.diagnostic())) from None
    except InputError as problem:
        raise _after_warnings(session, problem) from None
    return session


def _after_warnings(session: Session, problem: InputError) -> InputError:
    """The error with the warnings and notes loading gave before it: as a compiler does, every
    one is said, whether or not an error stops the run."""
    return InputError(*session.warnings, *problem.diagnostics)


def targets(session: Session, options: CheckOptions) -> list[Target]:
    chosen = [resolve_plan(session, name) for name in options.plans]
    chosen += [action_target(session, action) for action in options.actions]
    if options.all_plans:
        chosen += all_plans(session, session.cram_functions())
    unique = list(dict.fromkeys(chosen))
    if not unique:
        raise InputError(_no_plans_diagnostic())
    return unique


def _no_plans_diagnostic():
    from cram_sfi.diagnostics import Diagnostic

    return Diagnostic("error", "no-plans", "the sources define no def-cram-function to analyse")
