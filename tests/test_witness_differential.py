"""Differential test of findings and witnesses: cram-sfi against SBCL running every fault schedule.

Generated CRAM-style plans (worst_case_plans.py, with handlers that retry under counters,
return, fail with another failure, signal their own failure again, perform and fail inside a
handler, and overlapping `(or ...)` clauses) are analysed by cram-sfi, with and without the
state cache, and run under SBCL with our CPL shim (tests/cpl_shim: cpl-shim.lisp, and
schedules.lisp for the scripted `exe:perform`) under every fault schedule. For each plan
function:

- the findings (failure, origin, the handlers it passed through) and the number of paths of
  each are exactly the escapes of the schedules, counted; the paths are the schedules;
- each finding's witness, read as a fault schedule (its perform steps), makes SBCL fail with
  that same failure, origin and handler list;
- the witness (every step) is the same with and without the cache.

CRAM_SFI_WITNESS_PLANS sets how many plans (default 50); the slow suite (`pytest -m slow`)
runs 500. Limits are state counts, never times, so every run is deterministic.
"""

from __future__ import annotations

import os
import re
import tempfile
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, assume, given, settings

from cpl_shim.harness import SHIM_DIR, run_sbcl, sbcl_path
from cram_sfi.explorer.check import CheckOptions, check
from test_state_cache import motion_failures
from worst_case_plans import PACKAGE, PARENTS, Plan, plans

PLANS = int(os.environ.get("CRAM_SFI_WITNESS_PLANS", "50"))
SLOW_PLANS = 500
MAX_STATES = 20_000
MAX_SCHEDULES = 1_500  # plans with more fault schedules are left out

needs_sbcl = pytest.mark.skipif(sbcl_path() is None, reason="sbcl is not on PATH")


def generated(count: int):
    # no shrinking: an analysis and an SBCL run per example make it take many minutes (the
    # failing plan is printed, and derandomized runs find it again)
    return settings(max_examples=count, derandomize=True, database=None, deadline=None,
                    phases=[Phase.explicit, Phase.generate],
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# -- cram-sfi's side ------------------------------------------------------------------------------

def reports(path: Path, cache: bool) -> dict[str, dict]:
    options = CheckOptions(paths=[str(path)], all_plans=True, cache=cache,
                           max_states=MAX_STATES)
    document, _warnings = check(options)
    return {plan["plan"].rpartition(":")[2]: plan for plan in document["plans"]}


def site(location: dict | None) -> str:
    return f"{location['line']}:{location['column']}" if location else "-"


def finding_class(finding: dict) -> str:
    """A finding as the SBCL side describes an ending: FAILURE ORIGIN HANDLER..."""
    return " ".join([finding["failure"], site(finding["origin"]),
                     *(site(handler) for handler in finding["handlers"])])


def schedule_of(witness: list[dict], failures: dict[str, list[str]]) -> tuple[int, ...]:
    """The fault schedule a witness describes: each perform's outcome, in order."""
    outcomes = []
    for step in witness:
        found = re.fullmatch(r"perform motion (\S+) (?:succeeds|fails with (\S+))", step["text"])
        if step["step"] == "inject" and found:
            motion, failure = found.groups()
            names = [name.upper() for name in failures[motion]]
            outcomes.append(names.index(failure) + 1 if failure else 0)
    return normalised(outcomes)


def normalised(outcomes) -> tuple[int, ...]:
    """Without the trailing successes (missing outcomes succeed)."""
    outcomes = list(outcomes)
    while outcomes and outcomes[-1] == 0:
        outcomes.pop()
    return tuple(outcomes)


# -- SBCL's side ----------------------------------------------------------------------------------

def failure_definitions() -> str:
    """COMMON-FAIL's failure types as the plans know them (worst_case_plans.PARENTS)."""
    names = sorted({*PARENTS, *PARENTS.values()} - {"plan-failure"})
    defined: list[str] = []

    def define(name: str) -> None:
        if name == "plan-failure" or name in defined:
            return
        define(PARENTS[name])
        defined.append(name)

    for name in names:
        define(name)
    parent = {name: "cpl:plan-failure" if PARENTS[name] == "plan-failure"
              else f"common-fail::{PARENTS[name]}" for name in defined}
    exports = " ".join(f"#:{name}" for name in defined)
    return "\n".join([f"(defpackage :common-fail (:use :cl) (:export {exports}))",
                      *(f"(define-condition common-fail::{name} ({parent[name]}) ())"
                        for name in defined)])


def failure_table(failures: dict[str, list[str]]) -> str:
    entries = " ".join(f'("{motion.upper()}" {" ".join(names)})'
                       for motion, names in failures.items())
    return f"(setf schedule-driver:*failures* '({entries}))"


_CLAUSE = re.compile(r"\((\(or [^()]*\)|[a-z-]+:[a-z-]+) \(e\)\s*$")


def instrumented(source: str) -> str:
    """The plan with each perform, fail and declining handler naming its LINE:COLUMN."""
    lines = []
    clause = None
    for number, line in enumerate(source.splitlines(), start=1):
        found = _CLAUSE.search(line)
        if found:
            clause = f"{number}:{found.start()}"
        for form, replacement in (("(exe:perform ", "(schedule-driver:perform-at"),
                                  ("(cpl:fail ", "(schedule-driver:fail-at")):
            column = line.find(form)
            if column >= 0:
                line = line.replace(form, f'{replacement} "{number}:{column}" ', 1)
        decline = f'(roslisp:ros-warn ({PACKAGE}) "declining ~a" e)'
        if decline in line:
            line = line.replace(decline, f'(schedule-driver:note-decline e "{clause}")')
        lines.append(line)
    return "\n".join(lines)


def sbcl_endings(plan: Plan, failures: dict[str, list[str]]) -> dict[str, dict]:
    """For each plan function: schedule -> ending, from one SBCL run."""
    names = " ".join(f"{PACKAGE}::{function.name}" for function in plan.functions)
    program = "\n".join([f'(load "{SHIM_DIR / "schedules.lisp"}")', failure_definitions(),
                         failure_table(failures), instrumented(plan.source()),
                         f"(schedule-driver:every-schedule-report '({names}))"])
    (outcome,) = run_sbcl({"plan": program}).values()
    assert outcome.startswith('value: "'), outcome
    endings: dict[str, dict] = {}
    for line in outcome.removeprefix('value: "').removesuffix('"').splitlines():
        function, schedule, ending = line.split("\t")
        outcomes = tuple(int(choice) for choice in schedule.split(",") if choice)
        endings.setdefault(function, {})[normalised(outcomes)] = ending
    return endings


# -- the comparison -------------------------------------------------------------------------------

def compare(plan: Plan) -> None:
    failures = motion_failures()
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plan.lisp"
        path.write_text(plan.source())
        cached = reports(path, cache=True)
        uncached = reports(path, cache=False)
    for report in (*cached.values(), *uncached.values()):
        assume(not report["incomplete_reasons"])
        assume(report["stats"]["paths_represented"] <= MAX_SCHEDULES)
    endings = sbcl_endings(plan, failures)
    for function in plan.functions:
        name = function.name.upper()
        schedules = endings[name]
        report, plain = cached[name], uncached[name]
        escapes = Counter(ending for ending in schedules.values() if ending != "RETURNED")
        assert Counter({finding_class(f): f["paths"] for f in report["findings"]}) == escapes
        assert report["stats"]["paths_represented"] == len(schedules)
        assert plain["stats"]["paths"] == len(schedules)
        for finding, without_cache in zip(report["findings"], plain["findings"], strict=True):
            assert finding["witness"] == without_cache["witness"], finding_class(finding)
            replayed = schedules.get(schedule_of(finding["witness"], failures))
            assert replayed == finding_class(finding), finding["witness"]


@needs_sbcl
@generated(PLANS)
@given(plans(max_performs=5, resignal=True))
def test_witnesses_replay_under_sbcl_and_do_not_depend_on_the_cache(plan: Plan):
    compare(plan)


@pytest.mark.slow
@needs_sbcl
@generated(SLOW_PLANS)
@given(plans(max_performs=5, resignal=True))
def test_witnesses_of_many_plans_replay_under_sbcl_and_do_not_depend_on_the_cache(plan: Plan):
    compare(plan)
