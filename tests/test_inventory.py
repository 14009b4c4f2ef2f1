"""The inventory report and its text and JSON views."""

import json

import pytest

from cram_sfi.loader import load_paths
from cram_sfi.loader.inventory import inventory_report, render_json, render_text

PLANS = """(defpackage :plans (:nicknames :p) (:use :cl))
(in-package :plans)
(define-condition lost (cpl:plan-failure) ())
(cpl:def-cram-function fetch (?object &key (retries 3)) ?object)
(cpl:def-top-level-cram-function demo () (fetch nil))
(defun helper (x) x)
(defmacro with-x (() &body body) `(progn ,@body))
(def-fact-group groundings (desig:action-grounding)
  (<- (desig:action-grounding ?d (fetch ?object))
    (spec:property ?d (:object ?object))))
(declaim (optimize (speed 1)))
"""


@pytest.fixture
def report(tmp_path):
    (tmp_path / "plans.lisp").write_text(PLANS)
    return inventory_report(load_paths([str(tmp_path / "plans.lisp")]))


def entries(report):
    return {entry["kind"] + " " + entry["name"]: entry
            for file in report["files"] for entry in file["definitions"]}


def test_report_lists_definitions_per_file(report):
    [file] = report["files"]
    assert file["path"].endswith("plans.lisp")
    assert [entry["kind"] for entry in file["definitions"]] == [
        "package", "condition", "plan", "plan", "function", "macro", "fact-group", "other"]


def test_plan_entry_has_its_lambda_list_and_position(report):
    entry = entries(report)["plan PLANS:FETCH"]
    assert entry["lambda_list"] == "(?OBJECT &KEY (RETRIES 3))"
    assert (entry["line"], entry["column"], entry["top_level"]) == (4, 0, False)


def test_top_level_plan_is_marked(report):
    assert entries(report)["plan PLANS:DEMO"]["top_level"] is True


def test_condition_entry_has_its_parents(report):
    assert entries(report)["condition PLANS:LOST"]["parents"] == ["CPL:PLAN-FAILURE"]


def test_fact_group_entry_has_its_rule_heads(report):
    entry = entries(report)["fact-group PLANS:GROUNDINGS"]
    assert entry["predicates"] == ["DESIG:ACTION-GROUNDING"]
    assert entry["rules"] == [{"head": "(DESIG:ACTION-GROUNDING ?D (FETCH ?OBJECT))",
                               "line": 9}]


def test_package_entry_has_nicknames_and_used_packages(report):
    entry = entries(report)["package PLANS"]
    assert (entry["nicknames"], entry["use"]) == (["P"], ["COMMON-LISP"])


def test_other_form_is_listed_with_its_text(report):
    assert entries(report)["other COMMON-LISP:DECLAIM"]["form"] == "(DECLAIM (OPTIMIZE (SPEED 1)))"


def test_packages_used_but_not_defined_are_listed(report):
    assert report["undefined_packages"] == ["CPL", "DESIG", "SPEC"]


def test_summary_counts(report):
    summary = report["summary"]
    assert summary["definitions"]["plan"] == 2
    assert (summary["top_level_plans"], summary["rules"], summary["errors"]) == (1, 1, 0)


def test_diagnostics_are_in_the_report(report):
    codes = {diagnostic["code"] for diagnostic in report["diagnostics"]}
    assert codes == {"unknown-package"}


def test_text_view_has_a_header_per_file_and_a_line_per_definition(report):
    text = render_text(report)
    assert "     4  plan           PLANS:FETCH (?OBJECT &KEY (RETRIES 3))" in text
    assert "     5  top-level plan PLANS:DEMO NIL" in text
    assert "     9    rule         (DESIG:ACTION-GROUNDING ?D (FETCH ?OBJECT))" in text


def test_text_view_ends_with_a_summary(report):
    assert render_text(report).splitlines()[-1] == (
        "1 file: 1 package, 2 plans (1 top-level), 1 function, 1 macro, 1 condition, "
        "1 fact group (1 rule), 1 other form; 0 errors, 3 warnings")


def test_json_view_is_the_same_report(report):
    assert json.loads(render_json(report)) == report


def test_json_view_is_deterministic(report):
    assert render_json(report) == render_json(json.loads(render_json(report)))


def test_file_without_definitions_is_listed(tmp_path):
    (tmp_path / "empty.lisp").write_text(";; nothing yet\n")
    text = render_text(inventory_report(load_paths([str(tmp_path)])))
    assert "(no top-level forms)" in text
