"""The worst-case environment: designators (R18, R19), perform (R15, R20, R21), the model."""

from __future__ import annotations

import pytest

from cram_sfi.diagnostics import InputError
from cram_sfi.explorer import Session, evaluate_in_session, evaluate_source


def outcomes(source: str) -> list[str]:
    return [o.printed for o in evaluate_source(source).outcomes]


def value(source: str) -> str:
    (single,) = outcomes(source)
    return single


def session_with(definitions: str, model_text: str | None, tmp_path) -> Session:
    session = Session()
    session.load_text(definitions, "plans.lisp")
    model_path = None
    if model_text is not None:
        model_path = tmp_path / "cram-sfi.toml"
        model_path.write_text(model_text)
    session.use_model(str(model_path) if model_path else None)
    return session


def outcomes_in(session: Session, expression: str) -> list[str]:
    return [o.printed for o in evaluate_in_session(session, expression).outcomes]


# -- R18: construction ---------------------------------------------------------------------------

def test_r18_each_key_value_pair_becomes_a_keyword_property():
    assert value("(desig:properties (desig:an action (type searching) (object cup)))") \
        == "((:TYPE :SEARCHING) (:OBJECT :CUP))"


def test_r18_question_mark_variables_are_evaluated():
    assert value("(let ((?obj 42)) (desig:desig-prop-value (desig:an action (object ?obj)) "
                 ":object))") == "42"


def test_r18_special_variables_are_evaluated():
    assert value("(defvar *arm* :left) "
                 "(desig:desig-prop-value (desig:an action (arm *arm*)) :arm)") == ":LEFT"


def test_r18_numbers_and_strings_stand_for_themselves():
    assert value('(desig:properties (desig:a location (distance 0.5) (name "shelf")))') \
        == '((:DISTANCE 0.5) (:NAME "shelf"))'


def test_r18_nested_designators_are_evaluated():
    assert value("(desig:desig-prop-value (desig:desig-prop-value "
                 "(desig:an action (location (desig:a location (pose 1)))) :location) :pose)") \
        == "1"


def test_r18_other_nested_lists_become_nested_property_lists():
    assert value("(desig:properties (desig:a location (on ((type table) (side left)))))") \
        == "((:ON ((:TYPE :TABLE) (:SIDE :LEFT))))"


def test_r18_desig_when_skips_the_property_when_the_test_is_nil():
    assert value("(let ((?arm nil) (?obj :cup)) (desig:properties "
                 "(desig:an action (type picking-up) (desig:when ?arm (arm ?arm)) "
                 "(desig:when ?obj (object ?obj)))))") \
        == "((:TYPE :PICKING-UP) (:OBJECT :CUP))"


def test_r18_a_property_whose_value_is_nil_stays_and_reads_as_nil():
    assert value("(let ((?arm nil)) (let ((d (desig:an action (arm ?arm)))) "
                 "(list (desig:properties d) (desig:desig-prop-value d :arm))))") \
        == "(((:ARM NIL)) NIL)"


def test_r18_all_makes_a_designator_too():
    assert value("(desig:designator-p (desig:all object (type cup)))") == "T"


# -- R19: designator functions ---------------------------------------------------------------

def test_r19_desig_prop_value_of_a_missing_key_is_nil():
    assert value("(desig:desig-prop-value (desig:a location (pose 1)) :side)") == "NIL"


def test_r19_copy_designator_overrides_properties():
    assert value("(desig:properties (desig:copy-designator (desig:a location (pose 1) (side left))"
                 " :new-description '((:side :right))))") == "((:SIDE :RIGHT) (:POSE 1))"


def test_r19_equate_makes_the_child_the_current_designator():
    assert value("(let ((a (desig:a location (pose 1))) (b (desig:a location (pose 2)))) "
                 "(desig:equate a b) (eq (desig:current-desig a) b))") == "T"


def test_r19_current_desig_of_nil_is_nil():
    assert value("(desig:current-desig nil)") == "NIL"


def test_r19_reference_returns_any_value_or_signals_designator_error():
    assert outcomes("(desig:reference (desig:a location (pose 1)))") == [
        "#<SYMBOLIC VALUE!1>", "CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_r19_a_designator_resolves_to_the_same_value_each_time():
    assert outcomes("(let ((d (desig:a location (pose 1)))) "
                    "(eq (desig:reference d) (desig:reference d)))") == [
        "T", "CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_r19_designator_error_is_not_a_plan_failure():
    assert value("(handler-case (cpl:with-failure-handling "
                 "                ((cpl:plan-failure (e) (return :caught)))"
                 "  (error 'desig:designator-error))"
                 " (desig:designator-error () :escaped-the-plan-failure-clause))") \
        == ":ESCAPED-THE-PLAN-FAILURE-CLAUSE"


def test_r19_next_solution_gives_a_new_designator_or_nil():
    assert outcomes("(let ((d (desig:a location (pose 1)))) "
                    "(let ((next (desig:next-solution d))) "
                    "(if next (eq (desig:current-desig d) next) :no-more)))") == [
        "T", ":NO-MORE", "CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_r19_a_next_solution_that_finds_none_leaves_the_chain_as_it_was():
    assert outcomes("(let ((d (desig:a location (pose 1)))) "
                    "(ignore-errors (desig:next-solution d)) "
                    "(eq (desig:current-desig d) d))") == ["NIL", "T"]  # found one / none


def test_r19_equating_designators_of_one_chain_is_an_error():
    assert outcomes("(let* ((a (desig:a location (pose 1))) (b (desig:a location (pose 2)))) "
                    "(desig:equate a b) "
                    "(handler-case (desig:equate b a) (simple-error () :refused)))") \
        == [":REFUSED"]


def test_r19_newest_effective_designator_is_the_newest_referenced_one():
    assert outcomes("(let* ((d (desig:a location (pose 1)))) "
                    "(desig:reference d) "
                    "(let ((next (desig:next-solution d))) "
                    "(and next (eq (desig:newest-effective-designator next) d))))")[0] == "T"


# -- R15, R20, R21: perform --------------------------------------------------------------------

def test_r21_a_motion_perform_succeeds_or_fails_with_its_process_modules_failures():
    assert outcomes("(exe:perform (desig:a motion (type going)))") == [
        "#<SYMBOLIC VALUE!1>", "CRAM-COMMON-FAILURES:NAVIGATION-GOAL-NOT-REACHED",
        "CRAM-COMMON-FAILURES:NAVIGATION-POSE-UNREACHABLE"]


def test_r20_an_action_nobody_grounds_is_a_designator_reference_failure():
    assert value("(exe:perform (desig:an action (type dancing)))") \
        == "CRAM-EXECUTIVE:DESIGNATOR-REFERENCE-FAILURE"


def test_r20_designator_reference_failure_is_a_plan_failure_and_a_designator_error():
    assert value("(list (subtypep 'exe::designator-reference-failure 'cpl:plan-failure) "
                 "(subtypep 'exe::designator-reference-failure 'desig:designator-error))") \
        == "(T T)"


def test_r15_perform_runs_as_a_child_task():
    assert value("""(define-condition news (condition) ())
                    (defvar *seen* nil)
                    (handler-bind ((news (lambda (c) (setq *seen* t))))
                      (cpl:with-failure-handling ((cpl:plan-failure (e) (return *seen*)))
                        (exe:perform (desig:an action (type dancing)))))""") == "NIL"


def test_an_action_type_mapped_to_a_plan_calls_it_with_its_properties(tmp_path):
    session = session_with("(defun fetch (object &key arm) (list :fetched object arm))",
                           '[plans.fetching]\nfunction = "cl-user::fetch"\n'
                           'arguments = ["object"]\nkeywords = { arm = "arm" }\n', tmp_path)
    assert outcomes_in(session, "(exe:perform (desig:an action (type fetching) (object cup) "
                                "(arm left)))") == ["(:FETCHED :CUP :LEFT)"]


def test_an_action_type_declared_atomic_is_injected(tmp_path):
    session = session_with("", '[actions.grasping]\nfailures = '
                               '["common-fail:gripper-goal-not-reached"]\n', tmp_path)
    assert outcomes_in(session, "(exe:perform (desig:an action (type grasping)))") == [
        "#<SYMBOLIC VALUE!1>", "CRAM-COMMON-FAILURES:GRIPPER-GOAL-NOT-REACHED"]


def test_a_function_declared_in_the_model_is_replaced_by_its_worst_case(tmp_path):
    session = session_with("(defun check-collision (pose) (declare (ignore pose)) nil)",
                           '[functions."cl-user::check-collision"]\nreasoning = true\n'
                           'result = "bool"\n', tmp_path)
    assert outcomes_in(session, "(if (check-collision 1) :collides :free)") == [
        ":COLLIDES", ":FREE"]


def test_numeric_results_stay_within_the_declared_bounds(tmp_path):
    session = session_with("", '[functions."cl-user::battery"]\nresult = "int"\n'
                               'min = 0\nmax = 100\n', tmp_path)
    assert outcomes_in(session, "(let ((b (battery))) (if (or (< b 0) (> b 100)) :impossible "
                                "(if (< b 20) :low :fine)))") == [":LOW", ":FINE"]


# -- the paper's examples, in our own words ------------------------------------------------------

GRASP_IN_LISP = """
(defun grasp ()
  (let ((c (sfi:sym-int "c")))
    (if (= c 1) (cpl:fail 'common-fail:gripper-goal-not-reached)
        (if (= c 2) (cpl:fail 'common-fail:gripper-closed-completely) nil))))
"""

GRASP_IN_TOML = """
[functions."cl-user::grasp"]
result = "nil"
failures = ["common-fail:gripper-goal-not-reached", "common-fail:gripper-closed-completely"]
"""


def test_figure_4_the_worst_case_grasp_has_three_outcomes():
    assert outcomes(GRASP_IN_LISP + "(grasp)") == [
        "CRAM-COMMON-FAILURES:GRIPPER-GOAL-NOT-REACHED",
        "CRAM-COMMON-FAILURES:GRIPPER-CLOSED-COMPLETELY", "NIL"]


@pytest.mark.parametrize("plan", [
    "(grasp)",
    "(cpl:with-failure-handling ((common-fail:gripper-goal-not-reached (e) (return :recovered)))"
    " (grasp) :grasped)",
    "(cpl:with-failure-handling ((common-fail:gripper-low-level-failure (e) (declare (ignore e))))"
    " (grasp) :grasped)",
])
def test_a_model_in_toml_and_the_same_model_in_lisp_give_the_same_outcomes(plan, tmp_path):
    in_lisp = set(outcomes(GRASP_IN_LISP + plan))
    session = session_with("", GRASP_IN_TOML, tmp_path)
    assert set(outcomes_in(session, plan)) == in_lisp


def test_figure_5_a_handler_that_logs_and_returns_joins_the_success_path():
    source = GRASP_IN_LISP + """
      (defvar *after* 0)
      (cpl:with-failure-handling ((common-fail:gripper-goal-not-reached (e)
                                    (roslisp:ros-warn (grasp) "grasp failed: ~a" e)
                                    (return)))
        (grasp))
      (incf *after*)
      :after-the-form"""
    assert sorted(outcomes(source)) == [":AFTER-THE-FORM",
                                        "CRAM-COMMON-FAILURES:GRIPPER-CLOSED-COMPLETELY"]


def test_figure_5_without_return_the_logging_clause_declines_and_the_failure_propagates():
    source = GRASP_IN_LISP + """
      (cpl:with-failure-handling ((common-fail:gripper-goal-not-reached (e)
                                    (roslisp:ros-warn (grasp) "grasp failed: ~a" e)))
        (grasp))
      :after-the-form"""
    assert sorted(outcomes(source)) == [":AFTER-THE-FORM",
                                        "CRAM-COMMON-FAILURES:GRIPPER-CLOSED-COMPLETELY",
                                        "CRAM-COMMON-FAILURES:GRIPPER-GOAL-NOT-REACHED"]


# -- model file errors ----------------------------------------------------------------------------

def model_errors(model_text: str, tmp_path) -> list[str]:
    with pytest.raises(InputError) as raised:
        session_with("", model_text, tmp_path)
    return [str(d) for d in raised.value.diagnostics]


def test_an_unknown_failure_type_is_an_error_with_the_closest_names(tmp_path):
    (error,) = model_errors('[motions.going]\n'
                            'failures = ["common-fail:navigation-goal-not-reachd"]\n', tmp_path)
    assert error.startswith(f"{tmp_path / 'cram-sfi.toml'}:2: error: unknown failure type")
    assert "cram-common-failures:navigation-goal-not-reached" in error


def test_an_unknown_key_is_an_error_naming_the_expected_keys(tmp_path):
    (error,) = model_errors('[motions.going]\nfailure = []\n', tmp_path)
    assert ":2: error: unknown key 'failure' in [motions.going]; expected one of failures" in error


def test_an_unknown_section_is_an_error(tmp_path):
    (error,) = model_errors('[motion.going]\nfailures = []\n', tmp_path)
    assert ":1: error: unknown section [motion]" in error


def test_a_value_of_the_wrong_type_is_an_error(tmp_path):
    (error,) = model_errors('[functions."cl-user::f"]\nresult = "string"\n', tmp_path)
    assert ":2: error: 'result' must be one of" in error


def test_failures_must_be_a_list_of_strings(tmp_path):
    (error,) = model_errors('[motions.going]\nfailures = "common-fail:low-level-failure"\n',
                            tmp_path)
    assert ":2: error: 'failures' must be a list of strings" in error


def test_a_plan_mapping_needs_a_function(tmp_path):
    (error,) = model_errors('[plans.fetching]\narguments = ["object"]\n', tmp_path)
    assert ":1: error: 'function'" in error


def test_invalid_toml_is_an_error_with_its_line(tmp_path):
    (error,) = model_errors('[motions.going\n', tmp_path)
    assert ":1: error: invalid TOML" in error


def test_a_function_of_a_package_nobody_defines_is_an_error_in_the_users_model(tmp_path):
    (error,) = model_errors('[functions."no-such-plans::go"]\n', tmp_path)
    assert ":1: error: 'no-such-plans::go': no package NO-SUCH-PLANS is defined by the " \
           "loaded sources" in error


def test_the_default_models_entries_for_systems_not_loaded_are_left_out(tmp_path):
    session = session_with("", None, tmp_path)
    names = {symbol.qualified_name() for symbol in session.image.model.functions}
    assert "CRAM-DESIGNATORS:REFERENCE" in names
    assert not any(name.startswith("CRAM-PR2-PROJECTION:") for name in names)


def test_the_default_model_makes_the_projections_drive_an_atomic_action(tmp_path):
    session = session_with("(defpackage :cram-pr2-projection (:nicknames :pr2-proj) (:use :cl))"
                           "(defun pr2-proj::drive (target) (error \"the Bullet world\"))",
                           None, tmp_path)
    assert sorted(outcomes_in(session, "(pr2-proj::drive :pose)")) == [
        "CRAM-COMMON-FAILURES:NAVIGATION-POSE-UNREACHABLE", "NIL"]


WORLD_FACTS = """\
(defpackage :world-facts (:use :cl :cram-prolog))
(in-package :world-facts)
(def-fact-group holding (in-hand)
  (<- (in-hand ?object) (fail)))
(defun holding () (prolog:prolog '(in-hand ?object)))
"""


def test_a_predicate_the_world_answers_has_no_solution_or_one_of_unknown_values(tmp_path):
    session = session_with(WORLD_FACTS, '[predicates."world-facts::in-hand"]\n', tmp_path)
    (one, none) = sorted(outcomes_in(session, "(world-facts::holding)"))
    assert none == "NIL"
    assert one.startswith("(((WORLD-FACTS::?OBJECT . #<SYMBOLIC OBJECT")


def test_without_a_model_entry_a_predicate_is_answered_by_its_rules(tmp_path):
    session = session_with(WORLD_FACTS, None, tmp_path)
    assert outcomes_in(session, "(world-facts::holding)") == ["NIL"]


def test_the_default_model_makes_cram_occasions_facts_of_the_world(tmp_path):
    session = session_with("(defpackage :cram-plan-occasions-events (:nicknames :cpoe) "
                           "(:use :cl) (:export #:object-in-hand))", None, tmp_path)
    assert len(outcomes_in(session, "(prolog:prolog '(cpoe:object-in-hand ?o))")) == 2


def test_a_motion_declared_to_return_a_designator_returns_one_nothing_is_known_of(tmp_path):
    session = session_with("", '[motions.seeing]\nresult = "designator"\n', tmp_path)
    assert outcomes_in(session, "(let ((seen (exe:perform (desig:a motion (type seeing))))) "
                                "(list (listp seen) (desig:designator-p seen)))") == ["(NIL T)"]
