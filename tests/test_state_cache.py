"""State caching (DESIGN.md decisions 6 and 7): the cache changes how much is explored, never
what is found.

- Every example and test plan, and generated plans (worst_case_plans.py), give the same
  findings (kind, failure, origin, handlers, and the number of paths of each) with the cache on
  and off, wherever the run without the cache finishes, and the cached `paths_represented` is
  the number of paths the uncached run takes.
- Generated plans give the failures that brute force gives: every fault schedule (one outcome
  per perform, chosen in advance) run concretely, with `exe:perform` replaced by a scripted one.
  That enumeration is independent of the explorer's graph, of injection and of the counting.
- An unbounded `(cpl:retry)` is a cycle, reported as `unbounded-retry`; the search ends.
- `sfi:checkpoint` changes no finding; the Fig. 5 shape (BENCHMARK.md) gives cache hits.

Generated plans: CRAM_SFI_CACHE_EXAMPLES sets how many (default 150, as CI runs them; the
issue's 500 are run locally with CRAM_SFI_CACHE_EXAMPLES=500). Limits are state counts, never
times, so every run is deterministic.
"""

from __future__ import annotations

import importlib.resources
import os
import tempfile
import tomllib
from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, event, given, settings

from cram_sfi.explorer import Limits, Session, evaluate_in_session
from cram_sfi.explorer.check import CheckOptions, check, load_session
from cram_sfi.machine.machine import display_name
from worst_case_plans import PACKAGE, Plan, plans

EXAMPLES = int(os.environ.get("CRAM_SFI_CACHE_EXAMPLES", "150"))
UNCACHED_STATES = 5_000       # beyond this the uncached run has not finished: no comparison
CACHED_STATES = 100_000
BRUTE_FORCE_PATHS = 1_500     # plans with more fault schedules are not enumerated

REPOSITORY = Path(__file__).resolve().parent.parent
PLAN_DIRECTORIES = sorted(
    path for parent in (REPOSITORY / "examples", REPOSITORY / "tests" / "data" / "check")
    if parent.is_dir() for path in parent.iterdir() if path.is_dir()
    and any(path.rglob("*.lisp")))

GENERATED = settings(max_examples=EXAMPLES, derandomize=True, database=None, deadline=None,
                     suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


# -- running the check ----------------------------------------------------------------------------

def analyse(path: str, cache: bool, max_states: int, plans: list[str] | None = None,
            model: str | None = None) -> dict[str, dict]:
    """Each analysed plan's report, by plan name."""
    options = CheckOptions(paths=[path], plans=plans or [], all_plans=plans is None,
                           cache=cache, max_states=max_states, model=model)
    document, _warnings = check(options)
    return {plan["plan"]: plan for plan in document["plans"]}


def finished(plan_report: dict) -> bool:
    """The exploration was not cut short by a limit (other reasons may make it incomplete,
    such as an unknown function assumed to return anything)."""
    return not any("limit reached" in reason for reason in plan_report["incomplete_reasons"])


def findings(plan_report: dict) -> list[tuple]:
    """What must not depend on the cache: everything of a finding but its witness."""
    return [(f["kind"], f["failure"], location(f["origin"]),
             tuple(location(h) for h in f["handlers"]), f["paths"])
            for f in plan_report["findings"]]


def location(place: dict | None) -> tuple | None:
    return (place["line"], place["column"]) if place else None


def kinds(plan_report: dict) -> set[str]:
    return {f["kind"] for f in plan_report["findings"]}


@contextmanager
def written(source: str, model: str | None = None) -> Iterator[str]:
    """The path of a plan file holding `source` (and, beside it, a model file)."""
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plan.lisp"
        path.write_text(source)
        if model is not None:
            (Path(directory) / "cram-sfi.toml").write_text(model)
        yield str(path)


def assert_same_findings(cached: dict, uncached: dict) -> None:
    assert finished(cached), cached["incomplete_reasons"]
    assert findings(cached) == findings(uncached)
    assert cached["verdict"] == uncached["verdict"]
    assert cached["incomplete_reasons"] == uncached["incomplete_reasons"]
    assert cached["stats"]["paths_represented"] == uncached["stats"]["paths"]


def note_sizes(reports: dict[str, dict]) -> None:
    """Hypothesis statistics: how big the plans were and how much the cache saved."""
    paths = sum(report["stats"]["paths_represented"] for report in reports.values())
    hits = sum(report["stats"]["cache_hits"] for report in reports.values())
    event(f"paths without the cache: {'<10' if paths < 10 else '<100' if paths < 100 else '>=100'}")
    event(f"cache hits: {'0' if hits == 0 else '1-9' if hits < 10 else '>=10'}")


# -- (a) cache on and off -------------------------------------------------------------------------

def plan_names(directory: Path) -> list[str]:
    session = load_session(CheckOptions(paths=[str(directory)]))
    return [display_name(name) for name in session.cram_functions()]


@pytest.mark.parametrize("directory", PLAN_DIRECTORIES, ids=lambda path: path.name)
def test_example_and_test_plans_give_the_same_findings_with_and_without_the_cache(directory):
    compared = 0
    for name in plan_names(directory):
        (uncached,) = analyse(str(directory), False, UNCACHED_STATES, [name]).values()
        if not finished(uncached):
            continue
        (cached,) = analyse(str(directory), True, CACHED_STATES, [name]).values()
        assert_same_findings(cached, uncached)
        compared += 1
    assert compared > 0, "no plan of this directory finishes without the cache"


@GENERATED
@given(plans())
def test_generated_plans_give_the_same_findings_with_and_without_the_cache(plan: Plan):
    with written(plan.source()) as path:
        uncached = analyse(path, False, UNCACHED_STATES)
        assume(all(finished(report) for report in uncached.values()))
        cached = analyse(path, True, CACHED_STATES)
    note_sizes(cached)
    assert cached.keys() == uncached.keys()
    for name, report in uncached.items():
        assert_same_findings(cached[name], report)


# -- (b) brute force: every fault schedule, run concretely ----------------------------------------

def motion_failures() -> dict[str, list[str]]:
    """Motion type -> its failures, read from the default model file itself."""
    text = (importlib.resources.files("cram_sfi.model") / "default.toml").read_text()
    return {motion: entry["failures"] for motion, entry in tomllib.loads(text)["motions"].items()}


def schedule_driver() -> str:
    """`exe:perform` replaced by a scripted one: each perform takes the next outcome of the
    schedule (0 succeeds, i > 0 fails with the motion's i-th failure, in a child task, as a
    perform does), missing outcomes succeed, and the number of failures it could have chosen
    from is logged. `run` returns the escaping failure type (or RETURNED) and that log."""
    table = " ".join(f"(:{motion} {' '.join(failures)})"
                     for motion, failures in motion_failures().items())
    return f"""
(defpackage :schedule-driver (:use :cl))
(in-package :schedule-driver)
(defvar *schedule* '())
(defvar *alternatives* '())
(defparameter *failures* '({table}))
(cpl:def-cram-function fail-as-task (failure) (cpl:fail failure))
(defun exe:perform (designator)
  (let ((failures (cdr (assoc (desig:desig-prop-value designator :type) *failures*)))
        (choice (if *schedule* (pop *schedule*) 0)))
    (push (length failures) *alternatives*)
    (if (zerop choice) :done (fail-as-task (nth (1- choice) failures)))))
(defun run (plan schedule)
  (setf *schedule* schedule *alternatives* '())
  (let ((ending (handler-case (progn (funcall plan) "RETURNED")
                  (serious-condition (condition) (symbol-name (type-of condition))))))
    (format nil "~a~{{ ~a~}}" ending (reverse *alternatives*))))
"""


def run_schedule(session: Session, function: str, schedule: tuple[int, ...]) -> tuple[str, list]:
    """The ending of one concrete run, and how many failures each perform could choose from."""
    expression = f"(schedule-driver::run '{PACKAGE}::{function} '({' '.join(map(str, schedule))}))"
    (outcome,) = evaluate_in_session(session, expression).outcomes
    assert outcome.kind == "value", outcome.printed
    ending, *alternatives = outcome.printed.strip('"').split()
    return ending, [int(count) for count in alternatives]


def every_schedule(session: Session, function: str) -> Counter[str]:
    """Run every fault schedule of `function` once: how many end in each way. A run with the
    schedule `prefix` lets every later perform succeed; each of those performs is then the
    place where the schedules extending `prefix` by one failure branch off."""
    endings: Counter[str] = Counter()
    pending: list[tuple[int, ...]] = [()]
    while pending:
        prefix = pending.pop()
        ending, alternatives = run_schedule(session, function, prefix)
        endings[ending] += 1
        for position in range(len(prefix), len(alternatives)):
            successes = (0,) * (position - len(prefix))
            pending += [prefix + successes + (choice,)
                        for choice in range(1, alternatives[position] + 1)]
    return endings


def brute_force(plan: Plan) -> dict[str, Counter[str]]:
    session = Session(Limits(cache=False))
    session.load_text(plan.source() + schedule_driver(), "plan.lisp")
    return {function.name: every_schedule(session, function.name)
            for function in plan.functions}


def escapes_by_failure(plan_report: dict) -> Counter[str]:
    """Paths per escaping failure type, as the findings count them, by symbol name."""
    counts: Counter[str] = Counter()
    for finding in plan_report["findings"]:
        counts[finding["failure"].rpartition(":")[2]] += finding["paths"]
    return counts


@settings(GENERATED, max_examples=max(EXAMPLES // 3, 10))
@given(plans(max_performs=5))
def test_generated_plans_give_the_failures_of_every_fault_schedule_run_concretely(plan: Plan):
    with written(plan.source()) as path:
        cached = analyse(path, True, CACHED_STATES)
    assume(all(report["stats"]["paths_represented"] <= BRUTE_FORCE_PATHS
               for report in cached.values()))
    enumerated = brute_force(plan)
    for function, endings in enumerated.items():
        report = cached[f"{PACKAGE.upper()}:{function.upper()}"]
        assert finished(report), report["incomplete_reasons"]
        assert kinds(report) <= {"escaped-failure"}
        escaped = Counter({name: count for name, count in endings.items() if name != "RETURNED"})
        assert escapes_by_failure(report) == escaped
        assert report["stats"]["paths_represented"] == endings.total()


# -- (c) unbounded retries ------------------------------------------------------------------------

RETRY_FOREVER = """
(defpackage :retrying (:use :cl))
(in-package :retrying)
(cpl:def-cram-function go-until-there ()
  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (cpl:retry)))
    (exe:perform (desig:a motion (type going)))))
"""

RETRY_COUNTED = """
(defpackage :retrying (:use :cl))
(in-package :retrying)
(cpl:def-cram-function go-until-there ()
  (cpl:with-retry-counters ((tries 3))
    (cpl:with-failure-handling
        ((cpl:plan-failure (e) (declare (ignore e)) (cpl:do-retry tries (cpl:retry))))
      (exe:perform (desig:a motion (type going))))))
"""


def test_an_unbounded_retry_is_reported_as_a_cycle_and_the_search_ends():
    with written(RETRY_FOREVER) as path:
        (report,) = analyse(path, True, 10_000).values()
    assert finished(report), report["incomplete_reasons"]
    assert "unbounded-retry" in kinds(report)


def test_a_retry_under_a_retry_counter_is_no_cycle():
    with written(RETRY_COUNTED) as path:
        (report,) = analyse(path, True, 10_000).values()
    assert finished(report)
    assert kinds(report) == {"escaped-failure"}


# -- (c') designator chains ------------------------------------------------------------------------

# Each retry moves on to the next solution; whether the first location was ever resolved is
# only visible through first-desig, which the plan asks only when it has run out of retries
# (so that, breadth first, states of later retries are merged before any path asks).
OLDER_CHAIN_MEMBER_ASKED = """
(defpackage :relocating (:use :cl))
(in-package :relocating)
(cpl:def-cram-function go-somewhere ()
  (let ((?location (desig:a location (reachable-for robot))))
    (cpl:with-retry-counters ((relocations 2))
      (cpl:with-failure-handling
          ((cpl:plan-failure (e)
             (declare (ignore e))
             (cpl:do-retry relocations
               (let ((next (desig:next-solution ?location)))
                 (if next
                     (progn (setf ?location next) (cpl:retry))
                     (return-from go-somewhere nil))))
             (when (desig:effective (desig:first-desig ?location))
               (cpl:fail 'common-fail:object-unfetchable))))
        (ignore-errors (desig:reference ?location))
        (exe:perform (desig:a motion (type going) (target ?location)))))))
"""


def test_a_plan_asking_for_older_chain_members_gets_the_same_findings_as_without_the_cache():
    with written(OLDER_CHAIN_MEMBER_ASKED) as path:
        (uncached,) = analyse(path, False, UNCACHED_STATES).values()
        options = CheckOptions(paths=[path], all_plans=True, search="bfs")
        (cached,) = check(options)[0]["plans"]
    assert finished(uncached)
    assert "COMMON-FAIL:OBJECT-UNFETCHABLE" in {f["failure"] for f in cached["findings"]}
    assert_same_findings(cached, uncached)


# -- (c'') global state ---------------------------------------------------------------------------

# A handled failure leaves a mark in global state that decides, after a checkpoint where the
# success path meets it, whether the plan fails: the two states must not be merged.
REMEMBERED_FAILURE = """
(defpackage :remembering (:use :cl))
(in-package :remembering)
(defvar *slipped* nil)
(defvar *slipped-unbound*)
(cpl:def-cram-function grasp-and-check ()
  ({around}
    (handler-case (exe:perform (desig:a motion (type going)))
      (cpl:plan-failure () {remember}))
    (sfi:checkpoint)
    (when {recalled} (cpl:fail 'common-fail:object-unfetchable))))
"""

GLOBAL_MARKS = {
    "a global variable": ("progn", "(setf *slipped* t)", "*slipped*"),
    "a symbol's plist": ("progn", "(setf (get 'robot :slipped) t)", "(get 'robot :slipped)"),
    "a special bound by progv without a value": (
        "progv '(*slipped-unbound*) '()", "(setf *slipped-unbound* t)",
        "(boundp '*slipped-unbound*)"),
}


@pytest.mark.parametrize("mark", list(GLOBAL_MARKS))
def test_states_that_differ_in_global_state_are_not_merged(mark):
    around, remember, recalled = GLOBAL_MARKS[mark]
    source = REMEMBERED_FAILURE.format(around=around, remember=remember, recalled=recalled)
    with written(source) as path:
        (uncached,) = analyse(path, False, UNCACHED_STATES).values()
        (cached,) = analyse(path, True, UNCACHED_STATES).values()
    assert finished(uncached)
    assert "COMMON-FAIL:OBJECT-UNFETCHABLE" in {f["failure"] for f in cached["findings"]}
    assert_same_findings(cached, uncached)


# -- (d) user checkpoints -------------------------------------------------------------------------

@settings(GENERATED, max_examples=max(EXAMPLES // 5, 10))
@given(plans())
def test_sfi_checkpoints_after_body_forms_change_no_finding(plan: Plan):
    with written(plan.source()) as path:
        plain = analyse(path, True, CACHED_STATES)
    with written(plan.source(checkpoints=True)) as path:
        checkpointed = analyse(path, True, CACHED_STATES)
    assert "(sfi:checkpoint)" in plan.source(checkpoints=True)
    for name, report in plain.items():
        assert finished(checkpointed[name]), checkpointed[name]["incomplete_reasons"]
        assert findings(checkpointed[name]) == findings(report)


# -- (e) the paper's Fig. 5: a handler without side effects ---------------------------------------

# Fig. 4's grasping action: three outcomes.
GRASPING_MODEL = """
[motions.grasping]
failures = ["common-fail:gripper-goal-not-reached", "common-fail:gripper-closed-completely"]
"""

FIG5_GRASP = """
(defpackage :fig5 (:use :cl))
(in-package :fig5)
(cpl:def-cram-function grasp ()
  (cpl:with-failure-handling
      ((common-fail:gripper-goal-not-reached (e)
         {handler}
         (return)))
    (exe:perform (desig:a motion (type grasping))))
  nil)
(cpl:def-cram-function grasp-and-go ()
  (grasp)
  (exe:perform (desig:a motion (type going))))
"""

FIG5_INLINE = """
(defpackage :fig5 (:use :cl))
(in-package :fig5)
(cpl:def-cram-function grasp-and-go ()
  (cpl:with-failure-handling
      ((common-fail:gripper-goal-not-reached (e)
         (declare (ignore e))
         (return)))
    (exe:perform (desig:a motion (type grasping))))
  (exe:perform (desig:a motion (type going))))
"""

LOGGING = '(roslisp:ros-warn (fig5) "grasping failed: ~a" e)'


def fig5_report(source: str) -> dict:
    with written(source, GRASPING_MODEL) as path:
        reports = analyse(path, True, 10_000, ["fig5::grasp-and-go"],
                          model=str(Path(path).parent / "cram-sfi.toml"))
    (report,) = reports.values()
    assert finished(report)
    return report


# GRASP has three outcomes: success, a gripper-goal-not-reached its handler swallows, and a
# gripper-closed-completely that escapes. When the first two meet at GRASP's return, GOING's
# three outcomes are explored once: 1 + 3 paths, standing for the 1 + 2 * 3 without the cache.
MET_AT_THE_PLAN_RETURN = {"paths": 4, "paths_represented": 7}


def test_fig5_the_returning_handler_meets_the_success_path_at_the_plan_return():
    stats = fig5_report(FIG5_GRASP.format(handler="(declare (ignore e))"))["stats"]
    assert stats["cache_hits"] >= 1
    assert {key: stats[key] for key in MET_AT_THE_PLAN_RETURN} == MET_AT_THE_PLAN_RETURN


def test_fig5_the_logging_and_returning_handler_meets_the_success_path_at_the_plan_return():
    stats = fig5_report(FIG5_GRASP.format(handler=LOGGING))["stats"]
    assert {key: stats[key] for key in MET_AT_THE_PLAN_RETURN} == MET_AT_THE_PLAN_RETURN


def test_fig5_the_returning_handler_meets_the_success_path_at_the_next_perform():
    report = fig5_report(FIG5_INLINE)
    assert report["stats"]["cache_hits"] >= 1
