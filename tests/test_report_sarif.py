"""The SARIF 2.1.0 view: valid against the OASIS schema, within GitHub's limits, stable."""

import copy
import json
from pathlib import Path

import jsonschema
import pytest

from cram_sfi.cli import main
from cram_sfi.report.sarif import FINGERPRINT_KEY, MAX_FLOW_STEPS, render_sarif, sarif_log

DATA = Path(__file__).parent / "data"
CHECK = DATA / "check"
SCHEMA = json.loads((DATA / "sarif" / "sarif-schema-2.1.0.json").read_text())
VALIDATOR = jsonschema.Draft4Validator(SCHEMA, format_checker=jsonschema.FormatChecker())


def canonical(capsys, system: str, *options: str) -> dict:
    main(["check", str(CHECK / system), "--format", "json", "--quiet", *options])
    return json.loads(capsys.readouterr().out)


@pytest.fixture
def in_data(monkeypatch):
    monkeypatch.chdir(CHECK)


def results_of(log: dict) -> list[dict]:
    return log["runs"][0]["results"]


def a_finding(**changes) -> dict:
    finding = {"kind": "escaped-failure", "failure": "COMMON-FAIL:X", "paths": 1,
               "origin": {"file": "plans.lisp", "line": 3, "column": 2}, "handlers": [],
               "arguments": {}, "witness": []}
    return {**finding, **changes}


def document_with(*findings: dict) -> dict:
    plan = {"plan": "P:PLAN", "kind": "plan", "verdict": "escapes", "incomplete_reasons": [],
            "findings": list(findings), "unknown_functions": [], "stats": {}}
    return {"schema": "cram-sfi/1", "tool": {"name": "cram-sfi", "version": "0"},
            "plans": [plan]}


def test_schema_file_is_the_sarif_2_1_0_schema():
    jsonschema.Draft4Validator.check_schema(SCHEMA)
    assert SCHEMA["title"] == "Static Analysis Results Format (SARIF) Version 2.1.0 JSON Schema"


@pytest.mark.parametrize("system", ["complete", "missing_handler", "failing_handler",
                                    "through_handlers", "falling_through", "unknown_function"])
def test_log_is_valid_sarif(capsys, system):
    log = json.loads(render_sarif(canonical(capsys, system, "--all-plans")))
    assert list(VALIDATOR.iter_errors(log)) == []


def test_cli_writes_valid_sarif(capsys):
    main(["check", str(CHECK / "falling_through"), "--all-plans", "--format", "sarif",
          "--quiet"])
    assert list(VALIDATOR.iter_errors(json.loads(capsys.readouterr().out))) == []


def test_one_rule_per_failure_type(capsys):
    log = sarif_log(canonical(capsys, "failing_handler", "--all-plans"))
    assert [rule["id"] for rule in log["runs"][0]["tool"]["driver"]["rules"]] == [
        "COMMON-FAIL:GRIPPER-GOAL-NOT-REACHED", "COMMON-FAIL:OBJECT-NOWHERE-TO-BE-FOUND",
        "COMMON-FAIL:PERCEPTION-LOW-LEVEL-FAILURE"]


def test_one_result_per_finding(capsys):
    document = canonical(capsys, "falling_through", "--all-plans")
    findings = [f["failure"] for plan in document["plans"] for f in plan["findings"]]
    assert [r["ruleId"] for r in results_of(sarif_log(document))] == findings


def test_rule_index_points_at_the_rule(capsys):
    log = sarif_log(canonical(capsys, "failing_handler", "--all-plans"))
    rules = log["runs"][0]["tool"]["driver"]["rules"]
    assert all(rules[r["ruleIndex"]]["id"] == r["ruleId"] for r in results_of(log))


def test_result_is_an_error_naming_failure_and_plan(capsys):
    [result] = results_of(sarif_log(canonical(capsys, "through_handlers", "--plan",
                                              "serve-cup")))
    assert (result["level"], result["message"]["text"]) == (
        "error", "COMMON-FAIL:MANIPULATION-GOAL-NOT-REACHED escapes "
                 "THROUGH-HANDLERS-PLANS:SERVE-CUP, through 3 handlers (1 path).")


def test_location_is_the_origin_with_columns_from_1(capsys, in_data):
    [result] = results_of(sarif_log(canonical(capsys, "through_handlers", "--plan",
                                              "serve-cup")))
    assert result["locations"][0]["physicalLocation"] == {
        "artifactLocation": {"uri": "through_handlers/plans.lisp"},
        "region": {"startLine": 12, "startColumn": 5}}


def test_uri_outside_the_current_directory_is_a_file_uri(capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    [result] = results_of(sarif_log(canonical(capsys, "through_handlers", "--plan",
                                              "serve-cup")))
    uri = result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
    assert uri == (CHECK / "through_handlers" / "plans.lisp").resolve().as_uri()


def test_handlers_are_related_locations_in_order(capsys, in_data):
    [result] = results_of(sarif_log(canonical(capsys, "through_handlers", "--plan",
                                              "serve-cup")))
    assert [(r["id"], r["physicalLocation"]["region"]["startLine"])
            for r in result["relatedLocations"]] == [(0, 9), (1, 20), (2, 16)]


def test_witness_is_one_code_flow_in_order(capsys, in_data):
    document = canonical(capsys, "falling_through", "--plan", "go-to-table")
    [result, _other] = results_of(sarif_log(document))
    [flow] = result["codeFlows"]
    [thread] = flow["threadFlows"]
    witness = document["plans"][0]["findings"][0]["witness"]
    assert [(step["location"]["message"]["text"],
             step["location"]["physicalLocation"]["region"]["startLine"])
            for step in thread["locations"]] == [(w["text"], w["location"]["line"])
                                                 for w in witness]


def test_witness_steps_without_location_are_left_out_of_the_code_flow():
    steps = [{"step": "inject", "text": "somewhere", "location": None},
             {"step": "signal", "text": "here", "location": a_finding()["origin"]}]
    [result] = results_of(sarif_log(document_with(a_finding(witness=steps))))
    assert [s["location"]["message"]["text"]
            for s in result["codeFlows"][0]["threadFlows"][0]["locations"]] == ["here"]


def test_long_witness_keeps_the_steps_nearest_the_escape():
    origin = a_finding()["origin"]
    steps = [{"step": "inject", "text": f"step {n}", "location": origin}
             for n in range(MAX_FLOW_STEPS + 5)]
    [result] = results_of(sarif_log(document_with(a_finding(witness=steps))))
    kept = result["codeFlows"][0]["threadFlows"][0]["locations"]
    assert (len(kept), kept[0]["location"]["message"]["text"], kept[0]["executionOrder"]) == \
        (MAX_FLOW_STEPS, "step 5", 5)


def test_finding_without_origin_is_placed_at_its_first_handler():
    handler = {"file": "plans.lisp", "line": 7, "column": 0}
    [result] = results_of(sarif_log(document_with(a_finding(origin=None,
                                                            handlers=[handler]))))
    assert result["locations"][0]["physicalLocation"]["region"] == {"startLine": 7,
                                                                     "startColumn": 1}


def test_finding_without_any_location_is_still_valid_sarif():
    log = sarif_log(document_with(a_finding(origin=None)))
    assert list(VALIDATOR.iter_errors(log)) == []


def test_fingerprints_are_stable_across_runs(capsys):
    first = sarif_log(canonical(capsys, "falling_through", "--all-plans"))
    second = sarif_log(canonical(capsys, "falling_through", "--all-plans"))
    assert [r["partialFingerprints"] for r in results_of(first)] == \
        [r["partialFingerprints"] for r in results_of(second)]


def test_fingerprints_ignore_the_witness():
    finding = a_finding(witness=[{"step": "signal", "text": "X is signalled",
                                  "location": a_finding()["origin"]}])
    changed = copy.deepcopy(finding)
    changed["witness"][0]["text"] = "X is signalled again"
    changed["paths"] = 2
    [before] = results_of(sarif_log(document_with(finding)))
    [after] = results_of(sarif_log(document_with(changed)))
    assert before["partialFingerprints"] == after["partialFingerprints"]


def test_findings_differing_only_in_handlers_have_different_fingerprints():
    handler = {"file": "plans.lisp", "line": 7, "column": 0}
    log = sarif_log(document_with(a_finding(), a_finding(handlers=[handler])))
    prints = [r["partialFingerprints"][FINGERPRINT_KEY] for r in results_of(log)]
    assert len(set(prints)) == 2


def test_result_properties_name_the_plan_and_paths(capsys):
    [_gnr, pose] = results_of(sarif_log(canonical(capsys, "falling_through", "--plan",
                                                  "go-to-table")))
    assert pose["properties"] == {"plan": "FALLING-THROUGH-PLANS:GO-TO-TABLE", "paths": 2}


def test_run_properties_give_each_plans_verdict(capsys):
    log = sarif_log(canonical(capsys, "complete", "--plan", "look-around",
                              "--max-states", "1"))
    assert log["runs"][0]["properties"]["plans"] == [
        {"plan": "COMPLETE-PLANS:LOOK-AROUND", "verdict": "incomplete", "findings": 0,
         "incomplete_reasons": ["state limit reached (1 states)"]}]


def test_incomplete_reasons_are_tool_notifications(capsys):
    log = sarif_log(canonical(capsys, "complete", "--plan", "look-around",
                              "--max-states", "1"))
    [invocation] = log["runs"][0]["invocations"]
    assert [n["message"]["text"] for n in invocation["toolExecutionNotifications"]] == [
        "COMPLETE-PLANS:LOOK-AROUND: incomplete: state limit reached (1 states)"]


def test_invocation_carries_the_exit_code(capsys):
    log = sarif_log(canonical(capsys, "missing_handler", "--all-plans"))
    assert log["runs"][0]["invocations"][0]["exitCode"] == 1
