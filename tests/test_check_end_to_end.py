"""`cram-sfi check` end to end on small plan systems (tests/data/check/) with known answers.

Every expectation was worked out from the plan text and CPL.md before the tool was run:
failure types from the motions' failure sets (src/cram_sfi/model/default.toml), origins and
handler locations as (line, column) with columns from 0, path counts by enumerating the
worst-case outcomes. A handler's location is its clause in the failure-handling form.
"""

import json
from pathlib import Path

from cram_sfi.cli import main

DATA = Path(__file__).parent / "data" / "check"


def check(capsys, system: str, *options: str) -> tuple[int, dict]:
    code = main(["check", str(DATA / system), "--format", "json", "--quiet", *options])
    return code, json.loads(capsys.readouterr().out)


def plan_report(capsys, system: str, plan: str, *options: str) -> dict:
    _code, document = check(capsys, system, "--plan", plan, *options)
    [report] = document["plans"]
    return report


def classes(report: dict) -> list[tuple]:
    """Each finding as (failure, origin, handlers, paths), positions as (line, column)."""
    return [(finding["failure"], _position(finding["origin"]),
             [_position(h) for h in finding["handlers"]], finding["paths"])
            for finding in report["findings"]]


def steps(finding: dict) -> list[tuple]:
    return [(step["step"], step["location"]["line"], step["text"])
            for step in finding["witness"]]


def _position(location: dict | None) -> tuple | None:
    return None if location is None else (location["line"], location["column"])


def represented_paths(report: dict) -> int:
    return report["stats"]["paths_represented"]


# -- complete handling --------------------------------------------------------------------------

def test_handling_every_failure_proves_the_plan(capsys):
    report = plan_report(capsys, "complete", "go-safely")
    assert (report["verdict"], report["findings"], report["incomplete_reasons"]) == \
        ("proven", [], [])


def test_proven_plan_covers_success_and_each_handled_failure(capsys):
    report = plan_report(capsys, "complete", "go-safely")
    assert represented_paths(report) == 3


def test_bounded_retries_then_giving_up_is_proven(capsys):
    report = plan_report(capsys, "complete", "look-around")
    assert (report["verdict"], report["findings"]) == ("proven", [])


def test_bounded_retries_cover_every_attempt(capsys):
    report = plan_report(capsys, "complete", "look-around")
    # up to three attempts of looking, each succeeding or failing two ways: 1 + 2 + 4 + 8
    assert represented_paths(report) == 15


def test_all_plans_analyses_every_cram_function_in_definition_order(capsys):
    _code, document = check(capsys, "complete", "--all-plans")
    assert [p["plan"] for p in document["plans"]] == ["COMPLETE-PLANS:GO-SAFELY",
                                                      "COMPLETE-PLANS:LOOK-AROUND"]


# -- a missing handler --------------------------------------------------------------------------

def test_missing_handler_lets_each_unhandled_failure_escape(capsys):
    report = plan_report(capsys, "missing_handler", "find-cup")
    assert report["verdict"] == "escapes"
    assert classes(report) == [
        ("COMMON-FAIL:PERCEPTION-LOW-LEVEL-FAILURE", (9, 4), [], 1),
        ("COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND", (9, 4), [], 1),
    ]


def test_missing_handler_witness_shows_the_outcomes_leading_to_the_escape(capsys):
    report = plan_report(capsys, "missing_handler", "find-cup")
    assert steps(report["findings"][1]) == [
        ("inject", 8, "perform motion going succeeds"),
        ("inject", 9, "perform motion detecting fails with "
                      "COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND"),
        ("signal", 9, "COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND is signalled"),
    ]


def test_missing_handler_plan_has_five_paths(capsys):
    report = plan_report(capsys, "missing_handler", "find-cup")
    # going fails two ways (handled); going succeeds, detecting succeeds or fails two ways
    assert represented_paths(report) == 5


# -- a failure inside a handler -----------------------------------------------------------------

def test_failure_of_a_recovery_inside_the_handler_escapes(capsys):
    report = plan_report(capsys, "failing_handler", "grasp-cup")
    assert classes(report) == [("COMMON-FAIL:GRIPPER-GOAL-NOT-REACHED", (9, 9), [], 1)]


def test_failure_inside_a_handler_witness_shows_the_handler_raising_it(capsys):
    report = plan_report(capsys, "failing_handler", "grasp-cup")
    assert steps(report["findings"][0]) == [
        ("inject", 11, "perform motion gripping fails with "
                       "COMMON-FAIL:GRIPPER-CLOSED-COMPLETELY"),
        ("signal", 11, "COMMON-FAIL:GRIPPER-CLOSED-COMPLETELY is signalled"),
        ("handler", 7, "a handler for COMMON-FAIL:GRIPPER-LOW-LEVEL-FAILURE takes "
                       "COMMON-FAIL:GRIPPER-CLOSED-COMPLETELY"),
        ("inject", 9, "perform motion opening fails with COMMON-FAIL:GRIPPER-GOAL-NOT-REACHED"),
        ("signal", 9, "COMMON-FAIL:GRIPPER-GOAL-NOT-REACHED is signalled"),
        ("handler-exit", 7, "the handler raises COMMON-FAIL:GRIPPER-GOAL-NOT-REACHED"),
    ]


def test_failure_inside_a_handler_plan_has_three_paths(capsys):
    report = plan_report(capsys, "failing_handler", "grasp-cup")
    # gripping succeeds; or it fails and opening succeeds or fails
    assert represented_paths(report) == 3


def test_failure_signalled_by_a_handler_is_not_seen_by_its_sibling_clause(capsys):
    report = plan_report(capsys, "failing_handler", "search-cup")
    assert classes(report) == [
        ("COMMON-FAIL:OBJECT-NOWHERE-TO-BE-FOUND", (19, 9), [], 1),
        ("COMMON-FAIL:PERCEPTION-LOW-LEVEL-FAILURE", (22, 4), [], 1),
    ]


def test_failure_signalled_by_a_handler_witness_names_the_failure_it_replaced(capsys):
    report = plan_report(capsys, "failing_handler", "search-cup")
    assert steps(report["findings"][0]) == [
        ("inject", 22, "perform motion detecting fails with "
                       "COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND"),
        ("signal", 22, "COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND is signalled"),
        ("handler", 18, "a handler for COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND takes "
                        "COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND"),
        ("signal", 19, "COMMON-FAIL:OBJECT-NOWHERE-TO-BE-FOUND is signalled"),
        ("handler-exit", 18, "the handler raises COMMON-FAIL:OBJECT-NOWHERE-TO-BE-FOUND"),
    ]


# -- a failure passing through several handlers -------------------------------------------------

def test_failure_passing_through_several_handlers_lists_them_in_order(capsys):
    report = plan_report(capsys, "through_handlers", "serve-cup")
    assert classes(report) == [
        ("COMMON-FAIL:MANIPULATION-GOAL-NOT-REACHED", (12, 4), [(9, 7), (20, 9), (16, 7)], 1),
    ]


def test_failure_passing_through_several_handlers_witness_shows_each_decline(capsys):
    report = plan_report(capsys, "through_handlers", "serve-cup")
    failure = "COMMON-FAIL:MANIPULATION-GOAL-NOT-REACHED"
    assert steps(report["findings"][0]) == [
        ("inject", 12, f"perform motion moving-arm-joints fails with {failure}"),
        ("signal", 12, f"{failure} is signalled"),
        ("handler", 9, f"a handler for COMMON-FAIL:MANIPULATION-LOW-LEVEL-FAILURE takes "
                        f"{failure}"),
        ("handler-exit", 9, "the handler declines"),
        ("handler", 20, f"a handler for {failure} takes {failure}"),
        ("handler-exit", 20, "the handler declines"),
        ("handler", 16, f"a handler for COMMON-FAIL:LOW-LEVEL-FAILURE takes {failure}"),
        ("handler-exit", 16, "the handler declines"),
    ]


def test_called_plan_alone_passes_the_failure_through_its_own_handler(capsys):
    report = plan_report(capsys, "through_handlers", "place-cup")
    assert classes(report) == [
        ("COMMON-FAIL:MANIPULATION-GOAL-NOT-REACHED", (12, 4), [(9, 7)], 1),
    ]


# -- a falling-through clause -------------------------------------------------------------------

def test_clause_falling_through_after_its_retry_lets_the_failure_escape(capsys):
    report = plan_report(capsys, "falling_through", "go-to-table")
    assert classes(report) == [
        ("COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED", (12, 6), [(8, 9)], 1),
        ("COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE", (12, 6), [], 2),
    ]


def test_falling_through_witness_shows_the_retry_then_the_decline(capsys):
    report = plan_report(capsys, "falling_through", "go-to-table")
    failure = "COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED"
    attempt = [("inject", 12, f"perform motion going fails with {failure}"),
               ("signal", 12, f"{failure} is signalled"),
               ("handler", 8, f"a handler for {failure} takes {failure}")]
    assert steps(report["findings"][0]) == [
        *attempt, ("handler-exit", 8, "the handler retries"),
        *attempt, ("handler-exit", 8, "the handler declines"),
    ]


def test_unhandled_failure_witness_is_the_shortest_of_its_paths(capsys):
    report = plan_report(capsys, "falling_through", "go-to-table")
    failure = "COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE"
    assert steps(report["findings"][1]) == [
        ("inject", 12, f"perform motion going fails with {failure}"),
        ("signal", 12, f"{failure} is signalled"),
    ]


def test_falling_through_plan_has_five_paths(capsys):
    report = plan_report(capsys, "falling_through", "go-to-table")
    # first attempt: success, pose-unreachable, or goal-not-reached and a second attempt
    # with the same three outcomes
    assert represented_paths(report) == 5


def test_clause_whose_body_is_only_nil_counts_as_a_handler_passed(capsys):
    report = plan_report(capsys, "falling_through", "shrug")
    assert [len(handlers) for _failure, _origin, handlers, _paths in classes(report)] == [1, 1]


# -- limits and unknowns ------------------------------------------------------------------------

def test_state_limit_gives_incomplete_with_the_reason(capsys):
    report = plan_report(capsys, "complete", "look-around", "--max-states", "1")
    assert report["verdict"] == "incomplete"
    assert report["incomplete_reasons"] == ["state limit reached (1 states)"]


def test_step_limit_gives_incomplete_with_the_reason(capsys):
    report = plan_report(capsys, "complete", "look-around", "--max-steps", "10")
    assert report["verdict"] == "incomplete"
    assert report["incomplete_reasons"] == ["step limit reached (10 steps)"]


def test_unknown_function_gives_incomplete_with_the_reason(capsys):
    report = plan_report(capsys, "unknown_function", "go-planned")
    assert report["verdict"] == "incomplete"
    assert report["incomplete_reasons"] == [
        "unknown functions assumed to return any value: UNKNOWN-FUNCTION-PLANS:PLAN-ROUTE"]


def test_unknown_function_is_listed_with_its_calls(capsys):
    report = plan_report(capsys, "unknown_function", "go-planned")
    assert report["unknown_functions"] == [
        {"name": "UNKNOWN-FUNCTION-PLANS:PLAN-ROUTE", "calls": 1}]


def test_assuming_unknown_functions_proves_the_plan(capsys):
    report = plan_report(capsys, "unknown_function", "go-planned", "--assume-unknown")
    assert (report["verdict"], report["incomplete_reasons"]) == ("proven", [])


# -- --first ------------------------------------------------------------------------------------

def test_first_stops_after_one_finding(capsys):
    report = plan_report(capsys, "missing_handler", "find-cup", "--first")
    assert len(report["findings"]) == 1
    assert classes(report)[0] in [
        ("COMMON-FAIL:PERCEPTION-LOW-LEVEL-FAILURE", (9, 4), [], 1),
        ("COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND", (9, 4), [], 1),
    ]


def test_first_says_the_search_was_cut_short(capsys):
    report = plan_report(capsys, "missing_handler", "find-cup", "--first")
    assert report["verdict"] == "escapes"
    assert report["incomplete_reasons"] == ["stopped at the first finding (--first)"]
