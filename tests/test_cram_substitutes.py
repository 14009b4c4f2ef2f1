"""The substitutes of CRAM's core systems (docs/model.md, "Built-in substitutes"): the macros
and functions of cram-prolog, cram-designators, cram-language, cram-process-modules,
cram-projection and roslisp-utilities that loaded CRAM code uses, and the real tree's
cram-location-costmap loading over them."""

from __future__ import annotations

import pytest

from cram_sfi.explorer import Session, evaluate_source
from cram_sfi.loader.systems import system_search
from cram_tree import cram_root


def printed(source: str) -> list[str]:
    return [outcome.printed for outcome in evaluate_source(source).outcomes]


def only(source: str) -> str:
    (single,) = printed(source)
    return single


TWICE = """
(prolog:def-prolog-handler twice (bindings ?x ?y)
  (list (cut:add-bdg ?y (* 2 (cut:var-value ?x bindings)) bindings)))
"""


# -- cram-prolog ----------------------------------------------------------------------------------

def test_a_prolog_handler_answers_a_query_through_the_engine():
    assert only(TWICE + "(prolog:prolog '(and (member ?a (1 2)) (twice ?a ?b)))") == \
        "(((?A . 1) (?B . 2)) ((?A . 2) (?B . 4)))"


def test_a_prolog_handler_gives_one_solution_per_binding_set_it_returns():
    source = """
(prolog:def-prolog-handler small (bindings ?x)
  (mapcar (lambda (n) (cut:add-bdg ?x n bindings)) '(1 2 3)))
(prolog:prolog '(small ?n))"""
    assert only(source) == "(((?N . 1)) ((?N . 2)) ((?N . 3)))"


def test_a_prolog_handler_that_returns_nothing_leaves_the_goal_to_its_rules():
    source = """
(prolog:def-prolog-handler colour (bindings ?x) (declare (ignore bindings ?x)) nil)
(prolog:def-fact-group colours (colour) (prolog:<- (colour red)))
(prolog:prolog '(colour ?c))"""
    assert only(source) == "(((?C . RED)))"


def test_a_prolog_handler_sees_its_arguments_as_written():
    source = """
(prolog:def-prolog-handler shown (bindings ?x) (list (cut:add-bdg '?seen ?x bindings)))
(prolog:prolog '(and (shown ?y) (equal ?seen ?got)))"""
    assert only(source) == "(((?Y . ?GOT) (?SEEN . ?GOT)))"


def test_add_bdg_refuses_a_second_value_for_a_bound_variable():
    assert only("(multiple-value-list (cut:add-bdg '?x 2 '((?x . 1))))") == "(NIL NIL)"


def test_a_rule_outside_a_fact_group_is_an_error():
    assert printed("(prolog:<- (foo))") == ["COMMON-LISP:SIMPLE-ERROR"]


def test_bagof_collects_every_instance_and_fails_without_one():
    assert only("(list (prolog:prolog '(bagof ?x (member ?x (1 2 1)) ?all)) "
                "(prolog:prolog '(bagof ?x (member ?x ()) ?all)))") == "((((?ALL 1 2 1))) NIL)"


def test_setof_collects_each_instance_once():
    # Of equal instances the last stays, as REMOVE-DUPLICATES leaves them in CRAM's setof.
    assert only("(prolog:prolog '(setof ?x (member ?x (1 2 1 3)) ?set))") == "(((?SET 2 1 3)))"


def test_call_proves_the_goal_a_variable_is_bound_to():
    assert only("(prolog:prolog '(and (equal ?goal (member ?y (a))) (call ?goal)))") == \
        "(((?GOAL MEMBER A (A)) (?Y . A)))"


# -- cram-designators -----------------------------------------------------------------------------

def test_location_generators_are_listed_by_priority():
    source = """
(desig:register-location-generator 20 late-generator)
(desig:register-location-generator 10 early-generator "first")
(desig:list-location-generators)"""
    assert only(source) == "(EARLY-GENERATOR LATE-GENERATOR)"


def test_a_validation_function_registered_again_is_listed_once():
    source = """
(desig:register-location-validation-function 5 check)
(desig:register-location-validation-function 1 check)
(desig:list-location-validation-functions)"""
    assert only(source) == "(CHECK)"


def test_with_desig_props_binds_each_property_value():
    assert only("(desig:with-desig-props (at colour) (desig:a location (at 3)) "
                "(list at colour))") == "(3 NIL)"


def test_a_solution_filter_is_among_the_filters_inside_its_body():
    assert only("(desig:with-designator-solution-filter #'evenp "
                "(length desig::*filter-functions*))") == "1"


def test_a_method_on_a_designator_class_applies_to_designators_of_its_kind():
    source = """
(defmethod kind-of ((d desig:location-designator)) :location)
(defmethod kind-of ((d desig:designator)) :other)
(defmethod kind-of (d) :no-designator)
(list (kind-of (desig:a location)) (kind-of (desig:an action)) (kind-of 1))"""
    assert only(source) == "(:LOCATION :OTHER :NO-DESIGNATOR)"


def test_designator_classes_are_types():
    assert only("(list (typep (desig:a location) 'desig:designator) "
                "(typep (desig:a location) 'desig:action-designator) "
                "(class-name (class-of (desig:an object))))") == \
        "(T NIL CRAM-DESIGNATORS:OBJECT-DESIGNATOR)"


def test_a_class_defined_over_the_designator_class_is_a_standard_class_with_its_slots():
    source = """
(defclass my-designator (desig:designator) ())
(defmethod kind-of ((d desig:designator)) :designator)
(let ((instance (make-instance 'my-designator :description '((:type :test)))))
  (list (kind-of instance) (typep instance 'desig:designator)
        (slot-value instance 'desig::description) (slot-value instance 'desig::data)))"""
    assert only(source) == "(:DESIGNATOR T ((:TYPE :TEST)) NIL)"


# -- cram-language --------------------------------------------------------------------------------

def test_a_package_that_uses_cpl_alone_has_all_of_common_lisp():
    assert only("(defpackage :uses-cpl (:use :cpl)) "
                "(list (eq (find-symbol \"DEFUN\" :uses-cpl) 'defun) "
                "(eq (find-symbol \"NIL\" :uses-cpl) nil) "
                "(eq (find-symbol \"SLEEP\" :uses-cpl) 'cpl:sleep))") == "(T T T)"


def test_try_each_in_order_returns_the_first_element_whose_body_succeeds():
    assert only("(cpl:try-each-in-order (x '(1 2 3)) (if (< x 2) (cpl:fail \"no\") (* 10 x)))") \
        == "20"


def test_try_each_in_order_fails_with_every_failure_when_all_fail():
    source = """
(handler-case (cpl:try-each-in-order (x '(1 2)) (cpl:fail "no ~a" x))
  (cpl:composite-failure (failure) (length (cpl:composite-failures failure))))"""
    assert only(source) == "2"


def test_par_loop_runs_its_body_for_every_element():
    assert only("(let ((seen '())) (cpl:par-loop (x '(1 2 3)) (push x seen)) seen)") == "(3 2 1)"


def test_a_task_variable_is_a_special_variable_with_its_global_value():
    assert only("(cpl:define-task-variable *tv* 4 \"doc\") (let ((*tv* 5)) (symbol-value '*tv*))") \
        == "5"


def test_a_cpl_parameter_is_read_and_set_as_a_variable():
    assert only("(cpl:def-cpl-parameter *level* 1) (setf *level* 2) *level*") == "2"


def test_a_fluent_network_computes_from_the_values_of_its_fluents():
    assert only("(let ((f (cpl:make-fluent :value 2))) (cpl:value (cpl:fl-funcall #'+ f 1)))") \
        == "3"


def test_a_wait_with_a_timeout_may_end_either_way():
    assert printed("(cpl:wait-for (cpl:make-fluent) :timeout 1)") == ["T", "NIL"]


def test_whenever_runs_its_body_until_it_returns():
    assert only("(let ((n 0)) (cpl:whenever ((cpl:make-fluent)) (when (= (incf n) 3) "
                "(return n))))") == "3"


# -- cram-process-modules, cram-projection, roslisp-utilities ---------------------------------

def test_a_process_module_is_registered_under_its_name():
    assert only("(cpm:def-process-module my-pm (d) (print d)) (cpm:get-process-module-names)") \
        == "(MY-PM)"


def test_a_motion_executed_on_a_process_module_is_the_models_atomic_action():
    outcomes = printed("(cpm:with-process-modules-running (my-pm) "
                       "(cpm:pm-execute 'my-pm (desig:a motion (type going))) :done)")
    assert outcomes == [":DONE", "CRAM-COMMON-FAILURES:NAVIGATION-GOAL-NOT-REACHED",
                        "CRAM-COMMON-FAILURES:NAVIGATION-POSE-UNREACHABLE"]


def test_a_projection_environment_runs_its_body_with_its_name_bound():
    assert only("(proj:define-projection-environment sim) "
                "(proj:with-projection-environment sim proj:*projection-environment*)") == "SIM"


def test_a_ros_init_function_is_registered_and_not_called():
    source = """
(defvar *started* nil)
(defun start () (setf *started* t))
(roslisp-utilities:register-ros-init-function start)
(list *started* (roslisp-utilities:ros-init-functions))"""
    assert only(source) == "(NIL (START))"


def test_a_message_keeps_the_fields_it_was_made_with():
    assert only('(roslisp:with-fields ((px (x position)) y) (roslisp:make-message '
                '"geometry_msgs/Pose" (x position) 1 y 2) (list px y))') == "(1 2)"


def test_a_field_nobody_set_is_any_value():
    assert only("(roslisp:with-fields (data) (sfi:sym-value) (sfi:symbolic-p data))") == "T"


# -- the real tree --------------------------------------------------------------------------------

LOCATION_COSTMAP = "cram_common/cram_location_costmap/cram-location-costmap.asd"


def test_cram_location_costmap_loads_with_its_prolog_handlers():
    root = cram_root()
    session = Session()
    if session.registry.find("SB-THREAD") is None:
        pytest.skip("the prelude has no SB-THREAD package yet (SBCL's substitute): "
                    "cram-utilities, which cram-location-costmap needs, uses it")
    loaded = session.load([str(root / LOCATION_COSTMAP)],
                          systems=system_search([str(root)], []))
    assert [d.message for d in loaded.diagnostics if d.severity == "error"] == []
    assert only_in(session, "(length (sfi-impl::prolog-handlers))") != "0"


def only_in(session: Session, expression: str) -> str:
    from cram_sfi.explorer import evaluate_in_session

    (single,) = evaluate_in_session(session, expression).outcomes
    return single.printed
