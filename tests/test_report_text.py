"""The text view of the canonical report."""

from cram_sfi.report.text import render_text


def a_document(**finding_changes) -> dict:
    origin = {"file": "plans.lisp", "line": 3, "column": 2}
    finding = {"kind": "escaped-failure", "failure": "COMMON-FAIL:X", "paths": 2,
               "origin": origin, "handlers": [], "arguments": {},
               "witness": [{"step": "signal", "text": "COMMON-FAIL:X is signalled",
                            "location": origin}], **finding_changes}
    plan = {"plan": "P:PLAN", "kind": "plan", "verdict": "escapes", "incomplete_reasons": [],
            "findings": [finding], "unknown_functions": [{"name": "P:HELPER", "calls": 1}],
            "stats": {"paths": 2, "states": 5, "seconds": 0.25}}
    return {"schema": "cram-sfi/1", "tool": {"name": "cram-sfi", "version": "0"},
            "plans": [plan]}


def test_escape_headline_names_failure_plan_and_kind():
    assert render_text(a_document()).splitlines()[0] == \
        "plans.lisp:3:2: error: COMMON-FAIL:X escapes P:PLAN [escaped-failure]"


def test_unbounded_retry_headline_says_it_can_repeat_forever():
    text = render_text(a_document(kind="unbounded-retry"))
    assert text.splitlines()[0] == \
        "plans.lisp:3:2: error: COMMON-FAIL:X can be retried forever in P:PLAN [unbounded-retry]"


def test_unknown_origin_is_marked():
    assert render_text(a_document(origin=None)).startswith("<unknown>: error:")


def test_arguments_are_listed_with_their_values():
    text = render_text(a_document(arguments={"?OBJECT": "any value", "RETRIES": "0"}))
    assert "  arguments: ?OBJECT = any value, RETRIES = 0" in text.splitlines()


def test_summary_shows_the_time_in_seconds():
    assert "0.25 s" in render_text(a_document())


def test_unknown_function_note_counts_its_calls():
    assert "note: P:PLAN: unknown function P:HELPER (1 call) was assumed to return any value" \
        in render_text(a_document()).splitlines()


def test_colour_only_when_asked():
    assert "\x1b[" not in render_text(a_document())
    assert "\x1b[" in render_text(a_document(), colour=True)


def a_plan_with(**assumptions) -> dict:
    document = a_document()
    document["plans"][0].update(assumptions)
    return document


def test_assumed_predicates_are_listed_as_in_json():
    text = render_text(a_plan_with(assumed_predicates=["P:REACHABLE"]))
    assert "note: P:PLAN: Prolog predicate P:REACHABLE, which no fact group or builtin " \
           "defines, was assumed to fail or succeed with any values" in text.splitlines()


def test_assumed_globals_are_listed_as_in_json():
    text = render_text(a_plan_with(assumed_globals=["P:*WORLD*"]))
    assert "note: P:PLAN: unknown global variable P:*WORLD* was assumed to have any value" \
        in text.splitlines()


def test_assumed_designators_are_listed_as_in_json():
    text = render_text(a_plan_with(assumed_designators=[
        {"name": "?OBJECT", "argument": True,
         "location": {"file": "plans.lisp", "line": 4, "column": 6}}]))
    assert "note: P:PLAN: argument ?OBJECT was assumed to be a designator (first used as one " \
           "at plans.lisp:4:6)" in text.splitlines()


def test_non_termination_headline_says_the_plan_can_run_forever():
    text = render_text(a_document(kind="non-termination", failure=None, repeats_from=0))
    assert text.splitlines()[0] == "plans.lisp:3:2: error: P:PLAN can run forever: this loop " \
        "comes back to a state it was in [non-termination]"


def test_the_repeating_part_of_a_cycles_witness_is_marked():
    lines = render_text(a_document(kind="unbounded-retry", repeats_from=0)).splitlines()
    assert lines[lines.index("    then, over and over:") + 1] == \
        "    plans.lisp:3:2: COMMON-FAIL:X is signalled"
