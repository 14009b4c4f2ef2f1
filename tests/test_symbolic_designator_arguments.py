"""An opaque symbolic value that the plan uses as a designator is a designator (an assumption,
reported in `assumed_designators`): the plan's arguments, properties of such designators, and
what reasoning subroutines return (src/cram_sfi/model/assumed_designators.py, docs/model.md).

Plans in, findings out: each plan's expectations follow from CPL.md R18-R21 and the default
model (desig:reference and desig:next-solution may signal desig:designator-error).
"""

from __future__ import annotations

import json

from cram_sfi.cli import main
from cram_sfi.explorer import evaluate_source

HEADER = "(defpackage :p (:use :cl)) (in-package :p)\n"

PICK = """
(cpl:def-cram-function pick (?object)
  (let ((?type (desig:desig-prop-value ?object :type)))
    (exe:perform (desig:a motion (type going) (target (desig:reference ?object))))
    ?type))
"""


def report(tmp_path, capsys, plans: str, plan: str, *options: str) -> dict:
    source = tmp_path / "plans.lisp"
    source.write_text(HEADER + plans)
    main(["check", str(source), "--plan", f"p::{plan}", "--format", "json", "--quiet",
          *options])
    [plan_report] = json.loads(capsys.readouterr().out)["plans"]
    return plan_report


def failures(plan_report: dict) -> list[tuple[str, int]]:
    return [(f["failure"], f["origin"]["line"]) for f in plan_report["findings"]]


def outcomes(source: str) -> list[str]:
    return [o.printed for o in evaluate_source(source).outcomes]


# -- no false finding -----------------------------------------------------------------------------

def test_reading_a_property_of_an_argument_is_no_type_error(tmp_path, capsys):
    plan = report(tmp_path, capsys, PICK, "pick")
    assert failures(plan) == [("COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED", 5),
                              ("COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE", 5)]


def test_a_property_of_a_number_is_still_a_type_error(tmp_path, capsys):
    plan = report(tmp_path, capsys, "(cpl:def-cram-function misuse ()\n"
                  "  (desig:desig-prop-value 42 :type))", "misuse")
    assert failures(plan) == [("CL:TYPE-ERROR", 3)]


def test_an_argument_the_plan_knows_is_nil_is_no_designator(tmp_path, capsys):
    plan = report(tmp_path, capsys, "(cpl:def-cram-function misuse (?object)\n"
                  "  (unless ?object (desig:desig-prop-value ?object :type)))", "misuse")
    assert failures(plan) == [("CL:TYPE-ERROR", 3)]


# -- the same designator every time ---------------------------------------------------------------

def test_a_property_reads_the_same_value_every_time():
    assert outcomes("(let ((d (sfi:sym-value))) (eq (desig:desig-prop-value d :type) "
                    "(desig:desig-prop-value d :type)))") == ["T"]


def test_a_property_of_an_argument_is_named_after_the_argument_and_the_key():
    assert outcomes("(let ((d (sfi:sym-value \"?OBJECT\"))) (desig:desig-prop-value d "
                    ":location))") == ["#<SYMBOLIC ?OBJECT.LOCATION!2>"]


def test_reference_of_an_argument_is_memoised(tmp_path, capsys):
    plan = report(tmp_path, capsys, """
(cpl:def-cram-function memo (?location)
  (let ((first (desig:reference ?location)) (second (desig:reference ?location)))
    (unless (eq first second) (cpl:fail "resolved twice"))))""", "memo")
    assert failures(plan) == [("DESIG:DESIGNATOR-ERROR", 4)]  # the first reference only


def test_next_solution_of_an_argument_is_its_successor():
    assert outcomes("(let* ((d (sfi:sym-value)) (next (desig:next-solution d))) "
                    "(and next (list (eq (desig:current-desig d) next) "
                    "(eq (desig:first-desig next) d))))") == \
        ["(T T)", "NIL", "CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_the_chain_of_an_argument_gives_back_the_argument_itself():
    assert outcomes("(let ((d (sfi:sym-value))) (desig:reference d) "
                    "(list (eq (desig:current-desig d) d) "
                    "(eq (desig:newest-effective-designator d) d)))") == \
        ["(T T)", "CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_a_copy_of_an_argument_keeps_its_properties_but_the_new_ones():
    assert outcomes("(let* ((d (sfi:sym-value)) (copy (desig:copy-designator d "
                    ":new-description '((:pose :here))))) "
                    "(list (desig:desig-prop-value copy :pose) "
                    "(eq (desig:desig-prop-value copy :type) (desig:desig-prop-value d :type))))"
                    ) == ["(:HERE T)"]


# -- designator-p and type tests ------------------------------------------------------------------

def test_designator_p_of_a_value_used_as_a_designator_is_true():
    assert outcomes("(let ((d (sfi:sym-value))) (desig:desig-prop-value d :type) "
                    "(desig:designator-p d))") == ["T"]


def test_designator_p_before_any_use_may_answer_either():
    assert outcomes("(desig:designator-p (sfi:sym-value))") == ["T", "NIL"]


def test_a_value_designator_p_rejected_is_a_type_error_as_a_designator(tmp_path, capsys):
    plan = report(tmp_path, capsys, "(cpl:def-cram-function misuse (?object)\n"
                  "  (unless (desig:designator-p ?object)\n"
                  "    (desig:desig-prop-value ?object :type)))", "misuse")
    assert failures(plan) == [("CL:TYPE-ERROR", 4)]


def test_a_type_test_after_a_designator_use_is_decided():
    assert outcomes("(let ((d (sfi:sym-value))) (desig:desig-prop-value d :type) "
                    "(list (consp d) (symbolp d) (null d) (atom d) (eq d :cup)))") == \
        ["(NIL NIL NIL T NIL)"]


def test_a_value_a_type_test_made_a_cons_is_no_designator():
    assert outcomes("(let ((d (sfi:sym-value))) (if (consp d) "
                    "(ignore-errors (desig:desig-prop-value d :type)) :not-a-cons))") == \
        ["NIL", ":NOT-A-CONS"]


# -- performing one -------------------------------------------------------------------------------

PERFORM_TWICE = """
(cpl:def-cram-function twice (?action)
  (exe:perform ?action)
  (exe:perform ?action))
"""


def test_performing_an_argument_may_be_any_motion_the_model_knows(tmp_path, capsys):
    plan = report(tmp_path, capsys, PERFORM_TWICE, "twice")
    found = {failure for failure, _line in failures(plan)}
    assert {"COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED", "COMMON-FAIL:PTU-GOAL-NOT-REACHED",
            "COMMON-FAIL:GRIPPER-CLOSED-COMPLETELY"} <= found


def test_performing_an_argument_may_find_no_grounding(tmp_path, capsys):
    plan = report(tmp_path, capsys, PERFORM_TWICE, "twice")
    assert ("EXE:DESIGNATOR-REFERENCE-FAILURE", 4) in failures(plan)


def test_performing_an_argument_again_makes_the_same_choice(tmp_path, capsys):
    plan = report(tmp_path, capsys, PERFORM_TWICE, "twice")
    second = [f for f in plan["findings"] if f["origin"]["line"] == 5]
    choices = [[s["text"] for s in f["witness"] if "is performed as" in s["text"]]
               for f in second]
    assert second and all(len(texts) == 1 for texts in choices)


GROUNDED = """
(defun fetch (?object) (desig:desig-prop-value ?object :color))

(prolog:def-fact-group fetching (desig:action-grounding)
  (prolog:<- (desig:action-grounding ?action (fetch ?object))
    (spec:property ?action (:type :fetching))
    (spec:property ?action (:object ?object))
    (spec:property ?object (:type :cup))))

(cpl:def-cram-function fetch-it (?object)
  (exe:perform (desig:an action (type fetching) (object ?object))))
"""


def test_a_grounding_rule_reads_a_property_of_an_argument_it_contains(tmp_path, capsys):
    plan = report(tmp_path, capsys, GROUNDED, "fetch-it")
    # the object's :type is :cup (fetch is called) or not (no grounding)
    assert failures(plan) == [("EXE:DESIGNATOR-REFERENCE-FAILURE", 12)]
    assert [a["name"] for a in plan["assumed_designators"]] == ["?OBJECT"]


# -- the report -----------------------------------------------------------------------------------

def test_the_report_lists_the_arguments_assumed_to_be_designators(tmp_path, capsys):
    plan = report(tmp_path, capsys, PICK, "pick")
    assert plan["assumed_designators"] == [
        {"name": "?OBJECT", "argument": True,
         "location": {"file": str(tmp_path / "plans.lisp"), "line": 4, "column": 15}}]


def test_a_property_used_as_a_designator_is_reported_by_designator_and_key(tmp_path, capsys):
    plan = report(tmp_path, capsys, """
(cpl:def-cram-function go-to (?object)
  (desig:reference (desig:desig-prop-value ?object :location)))""", "go-to")
    assert [(a["name"], a["argument"]) for a in plan["assumed_designators"]] == \
        [("?OBJECT", True), ("?OBJECT.LOCATION", False)]


def test_a_witness_shows_an_assumed_argument_as_a_designator(tmp_path, capsys):
    plan = report(tmp_path, capsys, PICK, "pick")
    assert {f["arguments"]["?OBJECT"] for f in plan["findings"]} == {"a designator"}


def test_the_text_report_notes_the_assumption(tmp_path, capsys):
    source = tmp_path / "plans.lisp"
    source.write_text(HEADER + PICK)
    main(["check", str(source), "--plan", "p::pick", "--quiet"])
    assert (f"note: P:PICK: argument ?OBJECT was assumed to be a designator (first used as one "
            f"at {source}:4:15)") in capsys.readouterr().out


# -- the state cache ------------------------------------------------------------------------------

REJOIN = """
(cpl:def-cram-function rejoin (?location)
  (desig:reference ?location)
  (dotimes (i 3)
    (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (return)))
      (exe:perform (desig:a motion (type going) (target ?location))))))
"""


def test_the_cache_merges_states_with_an_assumed_designator(tmp_path, capsys):
    cached = report(tmp_path, capsys, REJOIN, "rejoin")
    uncached = report(tmp_path, capsys, REJOIN, "rejoin", "--no-cache")
    assert cached["stats"]["cache_hits"] > 0
    assert (failures(cached), cached["stats"]["paths_represented"]) == \
        (failures(uncached), uncached["stats"]["paths"])


DIVERGE = """
(cpl:def-cram-function diverge (?x)
  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (return)))
    (exe:perform (desig:a motion (type going)))
    (desig:desig-prop-value ?x :type))
  (sfi:checkpoint)
  (unless (desig:designator-p ?x) (cpl:fail "not a designator")))
"""


def test_the_cache_tells_an_assumed_designator_from_a_value_not_yet_used_as_one(tmp_path,
                                                                                 capsys):
    cached = report(tmp_path, capsys, DIVERGE, "diverge")
    uncached = report(tmp_path, capsys, DIVERGE, "diverge", "--no-cache")
    assert failures(cached) == failures(uncached) == [("CPL:SIMPLE-PLAN-FAILURE", 8)]


FOREVER = """
(cpl:def-cram-function forever ()
  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (cpl:retry)))
    (let ((seen (cram-tf:robot-current-pose)))
      (desig:desig-prop-value seen :frame)
      (exe:perform (desig:a motion (type going))))))
"""


def test_a_retry_that_uses_a_new_value_as_a_designator_each_time_is_unbounded(tmp_path,
                                                                               capsys):
    plan = report(tmp_path, capsys, FOREVER, "forever", "--max-states", "3000")
    assert {f["kind"] for f in plan["findings"]} == {"unbounded-retry"}
