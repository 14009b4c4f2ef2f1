"""exe:perform of an action designator calls the plan its first grounding names (R20); the
model's [plans.TYPE] overrides the rules; `check --action` and `inventory` read the rules.

The plan system in tests/data/grounding/ grounds three action types: navigating -> GO-TO (the
location), looking -> LOOK-AT (the target, else :ahead, and the current designator), fetching
-> FETCH (the object). Expected findings were worked out from the plan text and the default
model's failure sets before running the tool: going fails with navigation-goal-not-reached or
navigation-pose-unreachable (unhandled in GO-TO, plans.lisp 5:2); looking's failures are all
ptu-low-level-failures, which LOOK-AT handles; detecting fails with
perception-low-level-failure or perception-object-not-found (unhandled, plans.lisp 19:2).
"""

from __future__ import annotations

import json
from pathlib import Path

from cram_sfi.cli import main
from cram_sfi.explorer import Session, evaluate_in_session
from cram_sfi.lisp.data import keyword
from cram_sfi.loader import load_paths
from cram_sfi.loader.inventory import inventory_report, render_text

SYSTEM = Path(__file__).parent / "data" / "grounding"

PLANS = """
(defun fetch-with (object arm) (list :fetched object arm))
(defun fetch-any (object) (list :fetched-any object))
(defun inspect (designator) (desig:desig-prop-value designator :type))
(prolog:def-fact-group fetching (desig:action-grounding)
  (prolog:<- (desig:action-grounding ?d (fetch-with ?object ?arm))
    (spec:property ?d (:type :fetching))
    (spec:property ?d (:object ?object))
    (spec:property ?d (:arm ?arm)))
  (prolog:<- (desig:action-grounding ?d (fetch-any ?object))
    (spec:property ?d (:type :fetching))
    (spec:property ?d (:object ?object)))
  (prolog:<- (desig:action-grounding ?d (inspect ?current))
    (spec:property ?d (:type :inspecting))
    (desig:current-designator ?d ?current)))
"""


def session_with(tmp_path, model_text: str | None = None) -> Session:
    session = Session()
    session.load_text(PLANS, "plans.lisp")
    model_path = None
    if model_text is not None:
        model_path = tmp_path / "cram-sfi.toml"
        model_path.write_text(model_text)
    session.use_model(str(model_path) if model_path else None)
    return session


def perform(session: Session, properties: str) -> list[str]:
    result = evaluate_in_session(session, f"(exe:perform (desig:an action {properties}))")
    return [o.printed for o in result.outcomes]


def check_action(capsys, action: str) -> dict:
    main(["check", str(SYSTEM), "--action", action, "--format", "json", "--quiet"])
    [report] = json.loads(capsys.readouterr().out)["plans"]
    return report


def findings(report: dict) -> list[tuple]:
    return [(f["failure"], f["origin"] and (f["origin"]["line"], f["origin"]["column"]))
            for f in report["findings"]]


# -- perform --------------------------------------------------------------------------------------

def test_perform_calls_the_plan_of_the_first_matching_grounding_with_its_arguments(tmp_path):
    assert perform(session_with(tmp_path), "(type fetching) (object cup) (arm left)") == \
        ["(:FETCHED :CUP :LEFT)"]


def test_perform_uses_a_later_grounding_when_an_earlier_one_does_not_match(tmp_path):
    assert perform(session_with(tmp_path), "(type fetching) (object cup)") == \
        ["(:FETCHED-ANY :CUP)"]


def test_a_grounding_can_pass_the_current_designator(tmp_path):
    assert perform(session_with(tmp_path), "(type inspecting)") == [":INSPECTING"]


def test_an_action_no_grounding_matches_is_a_designator_reference_failure(tmp_path):
    assert perform(session_with(tmp_path), "(type dancing)") == \
        ["CRAM-EXECUTIVE:DESIGNATOR-REFERENCE-FAILURE"]


def test_the_models_plan_mapping_overrides_the_grounding_rules(tmp_path):
    session = session_with(tmp_path, '[plans.fetching]\nfunction = "cl-user::fetch-any"\n'
                                     'arguments = ["arm"]\n')
    assert perform(session, "(type fetching) (object cup) (arm left)") == \
        ["(:FETCHED-ANY :LEFT)"]


def test_a_grounding_that_is_not_a_call_is_an_error(tmp_path):
    session = session_with(tmp_path)
    session.load_text("(prolog:def-fact-group odd (desig:action-grounding) "
                      "(prolog:<- (desig:action-grounding ?d 42) "
                      "(spec:property ?d (:type :odd))))", "odd.lisp")
    assert perform(session, "(type odd)") == ["COMMON-LISP:SIMPLE-ERROR"]


# -- check --action --------------------------------------------------------------------------

def test_check_action_performs_the_grounded_plan_and_reports_its_escaping_failures(capsys):
    report = check_action(capsys, "navigating")
    assert (report["verdict"], findings(report)) == ("escapes", [
        ("COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED", (5, 2)),
        ("COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE", (5, 2))])


def test_check_action_proves_a_grounded_plan_that_handles_every_failure(capsys):
    report = check_action(capsys, "looking")
    assert (report["verdict"], report["findings"], report["stats"]["paths_represented"]) == \
        ("proven", [], 3)


def test_check_action_follows_actions_the_grounded_plan_performs(capsys):
    assert findings(check_action(capsys, "fetching")) == [
        ("COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED", (5, 2)),
        ("COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE", (5, 2)),
        ("COMMON-FAIL:PERCEPTION-LOW-LEVEL-FAILURE", (19, 2)),
        ("COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND", (19, 2))]


def test_check_action_of_a_type_no_rule_grounds_is_an_error_naming_the_known_types(capsys):
    # Analysing it would analyse nothing but the reference failure (performing such an
    # action signals it: the eval tests above).
    code = main(["check", str(SYSTEM), "--action", "dancing", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2
    assert "no action-grounding rule or model plan performs actions of type dancing" in err
    assert "[unknown-action]" in err


NESTED_RULES = """
(defpackage :opening-plans (:use :cl :cram-prolog))
(in-package :opening-plans)
(def-fact-group opening-actions (desig:action-grounding)
  (<- (desig:action-grounding ?action (open-it ?handle))
    (spec:property ?action (:type :opening))
    (spec:property ?action (:location ?location))
    (desig:desig-prop ?location (:in ?handle))))
(cpl:def-cram-function open-it (?handle)
  (exe:perform (desig:an action (type pulling) (handle ?handle))))
"""


def test_check_action_leaves_out_inputs_no_grounding_rule_accepts(capsys, tmp_path):
    # A location without :in is no opening action: no finding at the analysed perform. The
    # plan's own perform of an action nothing grounds is a finding at its position.
    (tmp_path / "plans.lisp").write_text(NESTED_RULES)
    main(["check", str(tmp_path / "plans.lisp"), "--action", "opening", "--format", "json",
          "--quiet"])
    [report] = json.loads(capsys.readouterr().out)["plans"]
    assert findings(report) == [("EXE:DESIGNATOR-REFERENCE-FAILURE", (10, 2))]


def test_check_action_that_no_input_grounds_is_incomplete_not_proven(capsys, tmp_path):
    # The rule asks for a property the analysed designator never has (the rules read
    # :location, the cond never holds): every input is left out, and that proves nothing.
    (tmp_path / "plans.lisp").write_text(NESTED_RULES.replace(
        "(desig:desig-prop ?location (:in ?handle))", "(equal ?location :never) (fail)"))
    main(["check", str(tmp_path / "plans.lisp"), "--action", "opening", "--format", "json",
          "--quiet"])
    [report] = json.loads(capsys.readouterr().out)["plans"]
    assert report["verdict"] == "incomplete"
    assert report["incomplete_reasons"] == [
        "no opening action designator is accepted by the grounding rules (every input was "
        "left out): nothing was analysed"]


def test_check_action_gives_the_designator_the_properties_the_rules_read():
    session = Session()
    session.load_paths([str(SYSTEM)])
    assert session.image.action_property_keys("looking") == [keyword("TARGET")]


# -- inventory ----------------------------------------------------------------------------------

def inventory():
    return inventory_report(load_paths([str(SYSTEM)]))


def test_inventory_lists_each_action_type_with_its_plan_and_arguments():
    assert [(entry["type"], entry["plan"], entry["arguments"])
            for entry in inventory()["action_types"]] == [
        ("navigating", "GROUNDING-PLANS:GO-TO", [{"from": "property", "property": ":LOCATION"}]),
        ("looking", "GROUNDING-PLANS:LOOK-AT", [{"from": "property", "property": ":TARGET"},
                                                {"from": "designator"}]),
        ("fetching", "GROUNDING-PLANS:FETCH", [{"from": "property", "property": ":OBJECT"}])]


def test_inventory_action_types_say_where_the_rule_is():
    entry = inventory()["action_types"][1]
    assert (Path(entry["file"]).name, entry["line"], entry["fact_group"]) == \
        ("groundings.lisp", 9, "GROUNDING-PLANS:GROUNDING-PLANS-ACTIONS")


def test_inventory_text_lists_the_action_types():
    text = render_text(inventory())
    assert "  looking    -> GROUNDING-PLANS:LOOK-AT (:target, the designator)  " in text


def test_check_reports_the_predicates_it_assumed_and_is_incomplete_for_them(tmp_path, capsys):
    import json

    from cram_sfi.cli import main

    plans = tmp_path / "plans.lisp"
    plans.write_text("""
(defpackage :assumed-plans (:use :common-lisp :cram-prolog))
(in-package :assumed-plans)
(defun go-there (where) (exe:perform (desig:a motion (type going) (pose where))))
(def-fact-group assumed-groundings (desig:action-grounding)
  (<- (desig:action-grounding ?d (go-there ?where))
    (spec:property ?d (:type :going-somewhere))
    (reachable-place ?where)))
""")
    main(["check", str(plans), "--action", "going-somewhere", "--format", "json", "--quiet"])
    (plan,) = json.loads(capsys.readouterr().out)["plans"]
    assert plan["assumed_predicates"] == ["ASSUMED-PLANS:REACHABLE-PLACE"]
    assert any("REACHABLE-PLACE" in reason for reason in plan["incomplete_reasons"])
