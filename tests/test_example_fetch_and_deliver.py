"""The bundled fetch-and-deliver example: the findings its README predicts, plan by plan.

The expected findings were written down from the README's prose (itself derived from CPL.md)
before the tool was run on the example. A finding is its failure type, the file:line that
signals it (relative to the example's `src/`) and the lines of the handler clauses that took
it and declined, in order.

The example is analysed as it is, with its real retry budgets. The comparison with the
uncached exploration runs on a copy whose retry budgets above 1 are cut to 1 (the lines stay
where they are): without the cache the full budgets take hours.
"""

from __future__ import annotations

import re
import shutil
import tomllib
from pathlib import Path

import pytest

from cram_sfi.explorer.check import CheckOptions, check

EXAMPLE = Path(__file__).parent.parent / "examples" / "fetch_and_deliver"

NAV = "high-level/navigating.lisp"
PERCEIVE = "high-level/perceiving.lisp"
SEARCH = "high-level/searching.lisp"
FETCH = "high-level/fetching.lisp"
DELIVER = "high-level/delivering.lisp"
ENV = "high-level/environment.lisp"
PICK = "low-level/picking-up.lisp"
PLACE = "low-level/placing.lisp"


def finding(failure: str, origin: str, *handlers: str) -> tuple:
    return (failure, origin, handlers)


def cf(name: str) -> str:
    return f"COMMON-FAIL:{name}"


DESIGNATOR_ERROR = "DESIG:DESIGNATOR-ERROR"

NAVIGATING = {
    finding(cf("NAVIGATION-HIGH-LEVEL-FAILURE"), f"{NAV}:9"),
    finding(cf("NAVIGATION-GOAL-IN-COLLISION"), f"{NAV}:13"),
    finding(cf("NAVIGATION-GOAL-NOT-REACHED"), f"{NAV}:22", f"{NAV}:17"),
    finding(cf("NAVIGATION-POSE-UNREACHABLE"), f"{NAV}:22", f"{NAV}:17"),
}

# What every plan that turns inherits from turning: its unhandled designator error and the
# failures of the recovery look inside its ptu handler.
FROM_TURNING = {
    finding(DESIGNATOR_ERROR, f"{NAV}:38"),
    finding(cf("PTU-GOAL-NOT-REACHED"), f"{NAV}:44"),
    finding(cf("PTU-GOAL-UNREACHABLE"), f"{NAV}:44"),
}

TURNING = FROM_TURNING | {finding(cf("NAVIGATION-HIGH-LEVEL-FAILURE"), f"{NAV}:36")}

SEARCHING = FROM_TURNING | {
    finding(cf("OBJECT-NOWHERE-TO-BE-FOUND"), f"{SEARCH}:13"),
    finding(cf("OBJECT-NOWHERE-TO-BE-FOUND"), f"{SEARCH}:28"),
}

FETCHING = FROM_TURNING | {
    finding(cf("LOOKING-HIGH-LEVEL-FAILURE"), f"{PERCEIVE}:15"),
    finding(cf("PERCEPTION-LOW-LEVEL-FAILURE"), f"{PERCEIVE}:31"),
    finding(cf("MANIPULATION-GOAL-NOT-REACHED"), f"{PICK}:10"),
    finding(cf("ACTIONLIB-ACTION-TIMED-OUT"), f"{PICK}:13"),
    finding(cf("ACTIONLIB-ACTION-TIMED-OUT"), f"{FETCH}:47"),
    finding(cf("OBJECT-UNFETCHABLE"), f"{FETCH}:15"),
    finding(cf("OBJECT-UNFETCHABLE"), f"{FETCH}:31"),
}

RELOCATION, PLACING_POSES, PUTTING = f"{DELIVER}:18", f"{DELIVER}:32", f"{PLACE}:8"

DELIVERING = FROM_TURNING | {
    finding(cf("NAVIGATION-GOAL-NOT-REACHED"), f"{NAV}:22", f"{NAV}:17"),
    finding(cf("NAVIGATION-POSE-UNREACHABLE"), f"{NAV}:22", f"{NAV}:17"),
    finding(cf("NAVIGATION-HIGH-LEVEL-FAILURE"), f"{NAV}:9", RELOCATION),
    finding(cf("NAVIGATION-GOAL-IN-COLLISION"), f"{NAV}:13", RELOCATION),
    finding(cf("NAVIGATION-HIGH-LEVEL-FAILURE"), f"{NAV}:36", RELOCATION),
    finding(cf("OBJECT-UNDELIVERABLE"), f"{DELIVER}:14"),
    finding(cf("MANIPULATION-GOAL-IN-COLLISION"), f"{DELIVER}:44", PLACING_POSES),
    finding(cf("MANIPULATION-GOAL-NOT-REACHED"), f"{PLACE}:14", PUTTING, PLACING_POSES,
            RELOCATION),
    finding(cf("MANIPULATION-GOAL-NOT-REACHED"), f"{PLACE}:15", PUTTING, PLACING_POSES,
            RELOCATION),
    finding(cf("MANIPULATION-POSE-UNREACHABLE"), f"{PLACE}:14", PLACING_POSES, RELOCATION),
    finding(cf("MANIPULATION-POSE-UNREACHABLE"), f"{PLACE}:15", PLACING_POSES, RELOCATION),
    finding(cf("MANIPULATION-GOAL-NOT-REACHED"), f"{PLACE}:23", PLACING_POSES, RELOCATION),
}

CONTAINERS = {
    finding(cf("ENVIRONMENT-UNREACHABLE"), f"{ENV}:14"),
    finding(cf("ENVIRONMENT-UNREACHABLE"), f"{ENV}:27"),
    finding(cf("ENVIRONMENT-MANIPULATION-IMPOSSIBLE"), f"{ENV}:36"),
    finding(cf("MANIPULATION-GOAL-NOT-REACHED"), f"{ENV}:45"),
    finding(cf("ACTIONLIB-ACTION-TIMED-OUT"), f"{ENV}:45"),
}

TRANSPORTING = CONTAINERS | SEARCHING | FETCHING | DELIVERING

EXPECTED = {
    "FDP:NAVIGATE": NAVIGATING,
    "FDP:TURN-TOWARDS": TURNING,
    "FDP:SEARCH-FOR-OBJECT": SEARCHING,
    "FDP:FETCH": FETCHING,
    "FDP:DELIVER": DELIVERING,
    "accessing": CONTAINERS,
    "sealing": CONTAINERS,
    "FDP:TRANSPORT": TRANSPORTING,
}
PLANS = ["navigate", "turn-towards", "search-for-object", "fetch", "deliver", "transport"]
ACTIONS = ["accessing", "sealing"]


# -- running the analysis -------------------------------------------------------------------

def one_retry_copy(destination: Path) -> Path:
    """The example with every retry budget above 1 cut to 1 (lines unchanged)."""
    shutil.copytree(EXAMPLE, destination)
    for path in destination.rglob("*.lisp"):
        text = re.sub(r"\(([\w-]+-retries) (\d+)\)",
                      lambda m: f"({m.group(1)} {min(int(m.group(2)), 1)})", path.read_text())
        text = re.sub(r"(\(defparameter \*[\w-]+-retries\*) (\d+)",
                      lambda m: f"{m.group(1)} {min(int(m.group(2)), 1)}", text)
        path.write_text(text)
    return destination


def analyse(example: Path, plans=(), actions=(), cache=True) -> dict:
    options = CheckOptions(paths=[str(example)], plans=list(plans), actions=list(actions),
                           cache=cache)
    document, _warnings = check(options)
    return {plan["plan"]: plan for plan in document["plans"]}


def findings_of(report: dict, example: Path) -> set[tuple]:
    source = example / "src"

    def where(location: dict) -> str:
        return f"{Path(location['file']).relative_to(source)}:{location['line']}"

    return {(f["failure"], where(f["origin"]), tuple(where(h) for h in f["handlers"]))
            for f in report["findings"]}


@pytest.fixture(scope="module")
def small_example(tmp_path_factory) -> Path:
    return one_retry_copy(tmp_path_factory.mktemp("example") / "fetch_and_deliver")


@pytest.fixture(scope="module")
def reports() -> dict:
    return analyse(EXAMPLE, PLANS, ACTIONS)


# -- the findings ---------------------------------------------------------------------------

@pytest.mark.parametrize("label", list(EXPECTED))
def test_each_plan_has_the_findings_its_readme_predicts(reports, label):
    assert findings_of(reports[label], EXAMPLE) == EXPECTED[label]


@pytest.mark.parametrize("label", list(EXPECTED))
def test_each_analysis_is_complete(reports, label):
    assert reports[label]["verdict"] == "escapes"
    assert reports[label]["incomplete_reasons"] == []
    assert reports[label]["unknown_functions"] == []


@pytest.mark.parametrize(("plans", "actions"), [(["navigate"], []), (["turn-towards"], []),
                                                ([], ["accessing"]), ([], ["sealing"])])
def test_cache_on_and_off_give_the_same_findings(small_example, plans, actions):
    cached = analyse(small_example, plans, actions)
    uncached = analyse(small_example, plans, actions, cache=False)
    for label, report in uncached.items():
        assert findings_of(report, small_example) == findings_of(cached[label], small_example)
        assert report["stats"]["paths"] == cached[label]["stats"]["paths_represented"]


def test_transporting_has_every_finding_of_the_plans_it_performs(reports):
    parts = ["FDP:SEARCH-FOR-OBJECT", "FDP:FETCH", "FDP:DELIVER", "accessing", "sealing"]
    union = set().union(*(findings_of(reports[label], EXAMPLE) for label in parts))
    assert findings_of(reports["FDP:TRANSPORT"], EXAMPLE) == union


# -- the shape of the plan system (BENCHMARK.md) --------------------------------------------

@pytest.fixture(scope="module")
def model() -> dict:
    return tomllib.loads((EXAMPLE / "cram-sfi.toml").read_text())


def test_seventeen_atomic_actions_with_one_to_three_failures(model):
    atomic = {**model["motions"], **model["actions"]}
    assert len(atomic) == 17
    assert all(1 <= len(entry["failures"]) <= 3 for entry in atomic.values())


def test_thirteen_distinct_failure_types(model):
    atomic = {**model["motions"], **model["actions"]}
    assert len({f for entry in atomic.values() for f in entry["failures"]}) == 13


def test_seven_reasoning_subroutines():
    from cram_sfi.explorer import Session

    session = Session()
    session.load_paths([str(EXAMPLE / "fetch-and-deliver.asd")])
    session.use_model(str(EXAMPLE / "cram-sfi.toml"))
    reasoning = {symbol.qualified_name() for symbol, entry in session.image.model.functions.items()
                 if entry.reasoning}
    assert reasoning == {"CRAM-DESIGNATORS:REFERENCE", "CRAM-DESIGNATORS:NEXT-SOLUTION",
                         "CRAM-TF:ROBOT-CURRENT-POSE",
                         *(f"FETCH-AND-DELIVER-REASONING:CHECK-{kind}-COLLISIONS"
                           for kind in ("NAVIGATING", "PICKING-UP", "PLACING", "ENVIRONMENT"))}


def test_eight_high_level_and_four_low_level_action_types(model):
    plans = model["plans"]
    low = {name for name, entry in plans.items() if entry["function"].startswith("fd-low-level")}
    assert low == {"picking-up", "placing", "opening", "closing"}
    assert set(plans) - low == {"navigating", "turning-towards", "searching", "fetching",
                                "delivering", "accessing", "sealing", "transporting"}


def test_high_level_plans_take_one_to_six_arguments(model):
    counts = {name: len(entry.get("arguments", [])) + len(entry.get("keywords", {}))
              for name, entry in model["plans"].items()
              if entry["function"].startswith("fd-plans")}
    assert min(counts.values()) == 1
    assert max(counts.values()) == 6
