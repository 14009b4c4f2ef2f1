"""A multi-package plan system written the way CRAM writes plans, analysed unmodified.

tests/data/cram_style_system/ holds five ASDF systems and a top system (README.md there
describes them). Every expectation was worked out from the plan text and CPL.md before the
tool was run; the README gives the reasoning per action type. A finding is (failure, origin,
handlers that declined it), positions as "file:line:column" relative to the system, columns
from 0.
"""

from __future__ import annotations

import functools
import json
import tempfile
from pathlib import Path

import pytest

from cram_sfi.cli import main
from cram_sfi.loader import load_paths
from cram_sfi.loader.inventory import inventory_report
from cram_sfi.loader.model import Resolution

SYSTEM = Path(__file__).parent / "data" / "cram_style_system"
TOP = SYSTEM / "tidy-up.asd"
# Every system's .asd, dependencies first, as ASDF would load them for the top system.
SYSTEMS = [SYSTEM / path for path in (
    "tidy_failures/tidy-failures.asd", "tidy_atomic_actions/tidy-atomic-actions.asd",
    "tidy_recovery/tidy-recovery.asd", "tidy_pick_place/tidy-pick-place.asd",
    "tidy_fetch_deliver/tidy-fetch-deliver.asd", "tidy-up.asd")]

MOTIONS = "tidy_atomic_actions/src/motions.lisp"
MACROS = "tidy_recovery/macros.lisp"
PICKING_UP = "tidy_pick_place/src/picking-up.lisp"
PLACING = "tidy_pick_place/src/placing.lisp"
GOING, LOOKING, DETECTING = f"{MOTIONS}:10:2", f"{MOTIONS}:13:2", f"{MOTIONS}:19:2"
MOVING_TCP, OPENING, GRIPPING = f"{MOTIONS}:28:2", f"{MOTIONS}:36:2", f"{MOTIONS}:39:2"
# with-retries-on builds its next-solution call and its failure with backquote: a form a macro
# builds is reported where the macro is used (as SBCL attributes expanded code to the macro
# call), so these two findings are told apart by the plan that uses the macro.
FETCHING_RETRIES = "tidy_fetch_deliver/src/fetching.lisp:8:4"
DELIVERING_RETRIES = "tidy_fetch_deliver/src/delivering.lisp:8:6"
LIFT_HANDLER = f"{PICKING_UP}:21:11"

CF = "COMMON-FAIL:"
DESIGNATOR_ERROR = "DESIG:DESIGNATOR-ERROR"
MOVING_TCP_FAILURES = [(f"{CF}{name}", MOVING_TCP, ()) for name in (
    "MANIPULATION-POSE-UNREACHABLE", "TORSO-GOAL-NOT-REACHED")]

PICKING_UP_FINDINGS = [
    (DESIGNATOR_ERROR, f"{PICKING_UP}:6:23", ()),
    (f"{CF}GRIPPER-GOAL-NOT-REACHED", OPENING, ()),
    ("TIDY-FAIL:OBJECT-NOT-GRASPABLE", f"{PICKING_UP}:13:11", ()),
    (f"{CF}GRIPPER-CLOSED-COMPLETELY", GRIPPING, ()),
    (f"{CF}MANIPULATION-GOAL-NOT-REACHED", MOVING_TCP, (LIFT_HANDLER,)),
    *MOVING_TCP_FAILURES,
]
PLACING_FINDINGS = [
    (DESIGNATOR_ERROR, f"{PLACING}:8:22", ()),
    ("TIDY-FAIL:PLACEMENT-FAILED", f"{PLACING}:14:16", ()),
    (f"{CF}GRIPPER-GOAL-NOT-REACHED", OPENING, ()),
    (f"{CF}MANIPULATION-GOAL-NOT-REACHED", MOVING_TCP, ()),
    *MOVING_TCP_FAILURES,
]
PARKING_ARMS_FINDINGS = [
    ("CL:TYPE-ERROR", "tidy_pick_place/src/parking.lisp:10:2", ()),
    (f"{CF}MANIPULATION-GOAL-NOT-REACHED", MOVING_TCP, ()),
    *MOVING_TCP_FAILURES,
]
SEARCHING_FINDINGS = [
    (f"{CF}PTU-LOW-LEVEL-FAILURE", LOOKING, ()),
    (f"{CF}PTU-GOAL-NOT-REACHED", LOOKING, ()),
    ("TIDY-FAIL:NOTHING-FOUND", f"{MACROS}:33:14", ()),
]
FETCHING_FINDINGS = [
    (DESIGNATOR_ERROR, "tidy_fetch_deliver/src/fetching.lisp:11:17", ()),
    (DESIGNATOR_ERROR, FETCHING_RETRIES, ()),
    (f"{CF}NAVIGATION-HIGH-LEVEL-FAILURE", FETCHING_RETRIES, ()),
    (f"{CF}PTU-LOW-LEVEL-FAILURE", LOOKING, ()),
    (f"{CF}PTU-GOAL-NOT-REACHED", LOOKING, ()),
    (f"{CF}PERCEPTION-LOW-LEVEL-FAILURE", DETECTING, ()),
    (f"{CF}PERCEPTION-OBJECT-NOT-FOUND", DETECTING, ()),
    *PICKING_UP_FINDINGS,
]
DELIVERING_FINDINGS = [
    (DESIGNATOR_ERROR, "tidy_fetch_deliver/src/delivering.lisp:10:19", ()),
    (DESIGNATOR_ERROR, DELIVERING_RETRIES, ()),
    ("TIDY-FAIL:RETRIES-EXHAUSTED", DELIVERING_RETRIES, ()),
    *[finding for finding in PLACING_FINDINGS if finding[0] != "TIDY-FAIL:PLACEMENT-FAILED"],
]
TRANSPORTING_FINDINGS = [
    ("CL:SIMPLE-ERROR", "tidy_fetch_deliver/src/transporting.lisp:22:2", ()),
    (f"{CF}OBJECT-UNFETCHABLE", "tidy_fetch_deliver/src/transporting.lisp:6:23", ()),
    *[finding for finding in FETCHING_FINDINGS
      if finding[0] != "TIDY-FAIL:OBJECT-NOT-GRASPABLE"],
    *[finding for finding in DELIVERING_FINDINGS if finding not in FETCHING_FINDINGS],
]

ACTION_TYPES = ["picking-up", "placing", "parking-arms", "searching", "fetching",
                "delivering", "transporting"]
EXPECTED = {"picking-up": PICKING_UP_FINDINGS, "placing": PLACING_FINDINGS,
            "parking-arms": PARKING_ARMS_FINDINGS, "searching": SEARCHING_FINDINGS,
            "fetching": FETCHING_FINDINGS, "delivering": DELIVERING_FINDINGS,
            "transporting": TRANSPORTING_FINDINGS}
# Not declared in cram-sfi.toml: a belief-state query, and classes (a model cannot declare them).
PERCEIVED = ["BTR:OBJECT-POSE", "class CRAM-PLAN-OCCASIONS-EVENTS:OBJECT-PERCEIVED-EVENT"]
UNKNOWN = {"fetching": PERCEIVED,
           "transporting": [*PERCEIVED, "class CRAM-PLAN-OCCASIONS-EVENTS:ROBOT-STATE-CHANGED"]}



@functools.cache
def reports(*options: str, top_only: bool = False) -> dict[str, dict]:
    """The report of every action type, from one run of `check` (the sources load once)."""
    paths = [TOP] if top_only else SYSTEMS
    targets = [argument for action in ACTION_TYPES for argument in ("--action", action)]
    with tempfile.TemporaryDirectory() as directory:
        output = Path(directory) / "report.json"
        main(["check", *map(str, paths), *targets, "--format", "json", "--quiet",
              "--output", str(output), *options])
        document = json.loads(output.read_text())
    return {report["plan"]: report for report in document["plans"]}


def check(action: str, *options: str, top_only: bool = False) -> dict:
    return reports(*options, top_only=top_only)[action]


def position(location: dict | None) -> str | None:
    if location is None:
        return None
    file = Path(location["file"]).resolve().relative_to(SYSTEM.resolve()).as_posix()
    return f"{file}:{location['line']}:{location['column']}"


def findings(report: dict) -> list[tuple]:
    return sorted(((finding["failure"], position(finding["origin"]),
                    tuple(position(handler) for handler in finding["handlers"]))
                   for finding in report["findings"]), key=repr)


def expected(action: str) -> list[tuple]:
    return sorted(EXPECTED[action], key=repr)


# -- inventory ----------------------------------------------------------------------------------

def inventory(paths: list[Path]) -> dict:
    return inventory_report(load_paths([str(path) for path in paths]))


def definitions(report: dict) -> dict[str, list[str]]:
    found: dict[str, list[str]] = {}
    for file in report["files"]:
        for entry in file["definitions"]:
            found.setdefault(entry["kind"], []).append(entry["name"])
    return found


AA, PP, FD = "TIDY-ATOMIC-ACTIONS:", "TIDY-PICK-PLACE:", "TIDY-FETCH-DELIVER:"
INVENTORY = {
    "package": ["TIDY-FAILURES", "TIDY-ATOMIC-ACTIONS", "TIDY-RECOVERY", "TIDY-PICK-PLACE",
                "TIDY-FETCH-DELIVER", "TIDY-UP-DEMO"],
    "plan": [*(AA + name for name in ("GO-TO", "LOOK-AT", "DETECT", "MOVE-TCP",
                                      "OPEN-GRIPPER", "GRIP")),
             f"{PP}PICK-UP", f"{PP}PLACE", f"{FD}SEARCH-FOR", f"{FD}FETCH", f"{FD}TRANSPORT",
             "TIDY-UP-DEMO:TIDY-UP"],
    "macro": ["TIDY-RECOVERY:WITH-RETRIES-ON", "TIDY-RECOVERY:WITH-PERCEPTION-RETRIES"],
    "condition": [f"TIDY-FAILURES:{name}" for name in (
        "TIDY-FAILURE", "OBJECT-NOT-GRASPABLE", "PLACEMENT-FAILED", "NOTHING-FOUND",
        "RETRIES-EXHAUSTED")],
    "class": [f"{PP}GRASP-PARAMETERS", f"{PP}SIDE-GRASP-PARAMETERS",
              f"{FD}TRANSPORT-PARAMETERS"],
    "generic": [f"{PP}APPROACH-POSE", f"{FD}ARMS-TO-TRY"],
    "fact-group": [f"{PP}TIDY-PICK-PLACE-ACTIONS", f"{FD}TIDY-ROBOT-ARMS",
                   f"{FD}TIDY-FETCH-DELIVER-ACTIONS"],
}
ACTION_TYPE_PLANS = [("picking-up", f"{PP}PICK-UP"), ("placing", f"{PP}PLACE"),
                     ("parking-arms", f"{PP}PARK-ARMS"), ("searching", f"{FD}SEARCH-FOR"),
                     ("fetching", f"{FD}FETCH"), ("delivering", f"{FD}DELIVER"),
                     ("transporting", f"{FD}TRANSPORT")]


def test_inventory_lists_every_package_plan_macro_condition_class_and_fact_group():
    found = definitions(inventory(SYSTEMS))
    assert {kind: found.get(kind, []) for kind in INVENTORY} == INVENTORY


def test_inventory_honours_feature_expressions():
    found = definitions(inventory(SYSTEMS))
    assert (found["variable"].count(f"{AA}*GRIPPER-EFFORT*"), f"{AA}MOVE-TORSO" in found["plan"],
            f"{FD}TIDY-MOCK-FETCHING" in found["fact-group"]) == (1, False, False)


def test_inventory_maps_every_action_type_to_its_plan_with_its_arguments():
    entries = inventory(SYSTEMS)["action_types"]
    assert [(entry["type"], entry["plan"]) for entry in entries] == ACTION_TYPE_PLANS
    assert [entry["properties"] for entry in entries] == [
        [":OBJECT", ":ARM", ":GRASP"], [":OBJECT", ":TARGET", ":ARM"], [":ARM"],
        [":OBJECT", ":LOCATION"], [":OBJECT", ":LOCATION", ":ARM"],
        [":OBJECT", ":TARGET", ":ARM"], [":OBJECT", ":LOCATION", ":TARGET"]]


def test_inventory_has_no_errors_and_no_unknown_top_level_forms():
    report = inventory(SYSTEMS)
    assert (report["summary"]["errors"], definitions(report).get("other", [])) == (0, [])
    assert {d["code"] for d in report["diagnostics"]} == {"unknown-package", "missing-system"}


def test_only_the_cram_systems_outside_the_example_and_the_prelude_are_missing():
    missing = [system.name for system in load_paths([str(TOP)]).systems
               if system.resolution is Resolution.MISSING]
    assert missing == ["cram-occasions-events", "cram-plan-occasions-events"]


def test_inventory_of_the_top_asd_loads_the_systems_it_depends_on():
    assert definitions(inventory([TOP]))["package"] == INVENTORY["package"]


# -- check --action -----------------------------------------------------------------------------

@pytest.mark.parametrize("action", ACTION_TYPES)
def test_check_action_finds_the_failures_worked_out_from_the_plans(action):
    assert findings(check(action, "--assume-unknown")) == expected(action)


@pytest.mark.parametrize("action", ACTION_TYPES)
def test_check_action_is_complete_with_unknown_functions_assumed(action):
    report = check(action, "--assume-unknown")
    assert (report["verdict"], report["incomplete_reasons"]) == ("escapes", [])


@pytest.mark.parametrize("action", ACTION_TYPES)
def test_only_undeclared_unknowns_make_the_analysis_incomplete(action):
    report = check(action)
    unknown = UNKNOWN.get(action, [])
    assert [entry["name"] for entry in report["unknown_functions"]] == unknown
    assert report["incomplete_reasons"] == (
        [f"unknown functions assumed to return any value: {', '.join(unknown)}"]
        if unknown else [])


@pytest.mark.parametrize("action", ACTION_TYPES)
def test_unknown_functions_do_not_change_the_findings(action):
    assert findings(check(action)) == findings(check(action, "--assume-unknown"))


# What the machine reports when it meets a construct it cannot run: a compile-time error, an
# unsupported use (an incomplete path), or an undefined operator.
CONSTRUCT_ERRORS = {"CL:PROGRAM-ERROR", "CL:UNDEFINED-FUNCTION", "CL:UNBOUND-VARIABLE"}


@pytest.mark.parametrize("action", ACTION_TYPES)
def test_no_finding_or_reason_comes_from_an_unsupported_construct(action):
    report = check(action)
    unknown = f"unknown functions assumed to return any value: {', '.join(UNKNOWN.get(action, []))}"
    steps = [step["text"] for finding in report["findings"] for step in finding["witness"]]
    assert ([reason for reason in report["incomplete_reasons"] if reason != unknown],
            [finding["failure"] for finding in report["findings"]
             if finding["failure"] in CONSTRUCT_ERRORS],
            [text for text in steps if "unsupported" in text.lower()]) == ([], [], [])


def test_picking_up_covers_every_path_of_the_worst_case():
    # reference fails; opening fails; 3 + 3 reaching failures; gripping fails; lifting:
    # succeeds, 2 other failures, or goal-not-reached and a second attempt with 4 outcomes
    assert check("picking-up", "--assume-unknown")["stats"]["paths_represented"] == 16


def test_placing_cleanup_failures_replace_the_failure_in_flight():
    # the reference fails, or 5 outcomes of the body times 4 of the cleanup
    report = check("placing", "--assume-unknown")
    paths = {finding["failure"]: finding["paths"] for finding in report["findings"]}
    assert (report["stats"]["paths_represented"], paths[f"{CF}MANIPULATION-POSE-UNREACHABLE"],
            paths["TIDY-FAIL:PLACEMENT-FAILED"]) == (21, 5, 2)


def test_check_on_the_top_asd_alone_analyses_the_whole_system():
    assert findings(check("delivering", "--assume-unknown", top_only=True)) == \
        expected("delivering")
