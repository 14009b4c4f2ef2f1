"""The canonical JSON report: schema "cram-sfi/1", its fields, and byte-for-byte determinism."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

from cram_sfi.cli import main

ROOT = Path(__file__).parent.parent
DATA = Path(__file__).parent / "data" / "check"
DOCS = ROOT / "docs" / "report.md"

PLAN_FIELDS = {"plan", "kind", "verdict", "incomplete_reasons", "findings",
               "unknown_functions", "assumed_globals", "assumed_predicates",
               "assumed_designators", "stats"}
FINDING_FIELDS = {"kind", "failure", "origin", "handlers", "paths", "arguments", "witness",
                  "repeats_from"}
STATS_FIELDS = {"paths", "states", "cache_hits", "paths_represented", "solver_calls",
                "z3_calls", "steps", "seconds"}


def report_of(capsys, *argv: str) -> dict:
    main(["check", *argv, "--format", "json", "--quiet"])
    return json.loads(capsys.readouterr().out)


def escaping_report(capsys) -> dict:
    return report_of(capsys, str(DATA / "through_handlers"), "--all-plans")


def cli_output(seed: str) -> str:
    """The JSON report of a fresh process with its own string hashing."""
    environment = {**os.environ, "PYTHONHASHSEED": seed}
    completed = subprocess.run(
        [sys.executable, "-m", "cram_sfi", "check", str(DATA / "falling_through"),
         str(DATA / "through_handlers"), "--all-plans", "--format", "json", "--quiet"],
        capture_output=True, text=True, env=environment, cwd=ROOT, check=False)
    return completed.stdout


def without_seconds(text: str) -> str:
    return re.sub(r'"seconds": [0-9.e+-]+', '"seconds": 0', text)


def test_report_names_its_schema(capsys):
    assert escaping_report(capsys)["schema"] == "cram-sfi/1"


def test_report_names_the_tool(capsys):
    assert set(escaping_report(capsys)["tool"]) == {"name", "version"}


def test_plan_has_the_documented_fields(capsys):
    plans = escaping_report(capsys)["plans"]
    assert [set(plan) for plan in plans] == [PLAN_FIELDS] * len(plans)


def test_finding_has_the_documented_fields(capsys):
    findings = [f for plan in escaping_report(capsys)["plans"] for f in plan["findings"]]
    assert findings and all(set(finding) == FINDING_FIELDS for finding in findings)


def test_stats_have_the_documented_fields(capsys):
    assert set(escaping_report(capsys)["plans"][0]["stats"]) == STATS_FIELDS


def test_origin_is_file_line_column(capsys):
    finding = escaping_report(capsys)["plans"][0]["findings"][0]
    assert finding["origin"] == {"file": str(DATA / "through_handlers" / "plans.lisp"),
                                 "line": 12, "column": 4}


def test_witness_step_has_step_text_and_location(capsys):
    step = escaping_report(capsys)["plans"][0]["findings"][0]["witness"][0]
    assert set(step) == {"step", "text", "location"}


def test_failure_is_package_colon_name(capsys):
    finding = escaping_report(capsys)["plans"][0]["findings"][0]
    assert finding["failure"] == "COMMON-FAIL:MANIPULATION-GOAL-NOT-REACHED"


def test_report_is_identical_across_processes_except_seconds():
    first, second = cli_output("1"), cli_output("2")
    assert first and without_seconds(first) == without_seconds(second)


def test_report_is_identical_across_runs_in_one_process(capsys):
    argv = [str(DATA / "falling_through"), "--all-plans"]
    first = report_of(capsys, *argv)
    second = report_of(capsys, *argv)
    for document in (first, second):
        for plan in document["plans"]:
            plan["stats"]["seconds"] = 0
    assert first == second


def test_report_keys_are_sorted():
    text = cli_output("0")
    assert text == json.dumps(json.loads(text), indent=2, sort_keys=True) + "\n"


def test_docs_describe_every_field():
    documented = set(re.findall(r"`([a-z0-9_]+)`", DOCS.read_text()))
    fields = PLAN_FIELDS | FINDING_FIELDS | STATS_FIELDS | {"schema", "tool", "plans",
                                                           "step", "text", "location"}
    assert fields - documented == set()
