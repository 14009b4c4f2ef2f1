"""Action designators as CRAM's cram_designators has them (action-designator.lisp): REFERENCE
runs the desig:action-grounding rules and gives the first solution's grounding, which the
designator keeps (and is effective from then on); NEXT-SOLUTION gives a new designator,
equated with it, that stands for the next grounding, or NIL; no grounding is a
DESIGNATOR-ERROR. PERFORM performs the grounding the designator stands for. The NIL-safe
functions and predicates (current-desig, desig:current-designator) give NIL for NIL."""

from __future__ import annotations

from cram_sfi.explorer import evaluate_source

RULES = """
(defpackage :my-plans (:use :cl :cram-prolog))
(in-package :my-plans)
(defun pick (object arm) (list :picked object arm))
(def-fact-group my-actions (desig:action-grounding)
  (<- (desig:action-grounding ?d (pick ?o ?arm))
    (spec:property ?d (:type :picking-up))
    (spec:property ?d (:object ?o))
    (member ?arm (:left :right))))
"""

CUP = "(desig:an action (type picking-up) (object cup))"


def outcomes(expression: str) -> list[str]:
    return [o.printed for o in evaluate_source(f"{RULES}\n{expression}").outcomes]


def test_reference_gives_the_first_grounding_of_the_rules():
    assert outcomes(f"(desig:reference {CUP})") == ["(MY-PLANS::PICK :CUP :LEFT)"]


def test_the_grounding_can_be_destructured_as_plans_do():
    # cram_pr2_projection_reasoning's check-collisions.lisp destructures the referenced
    # pick-up action into its arguments.
    assert outcomes(f"(destructuring-bind (plan object arm) (desig:reference {CUP}) "
                    "(list arm object plan))") == ["(:LEFT :CUP MY-PLANS::PICK)"]


def test_reference_keeps_the_grounding_it_found():
    assert outcomes(f"(let ((d {CUP})) (eq (desig:reference d) (desig:reference d)))") == ["T"]


def test_a_referenced_action_designator_is_effective():
    assert outcomes(f"(let ((d {CUP})) (desig:reference d) "
                    "(eq (desig:newest-effective-designator d) d))") == ["T"]


def test_an_action_designator_no_rule_grounds_is_a_designator_error():
    assert outcomes("(desig:reference (desig:an action (type flying)))") == \
        ["CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_next_solution_stands_for_the_next_grounding():
    assert outcomes(f"(desig:reference (desig:next-solution {CUP}))") == \
        ["(MY-PLANS::PICK :CUP :RIGHT)"]


def test_next_solution_is_equated_with_the_designator():
    assert outcomes(f"(let* ((d {CUP}) (next (desig:next-solution d))) "
                    "(list (eq (desig:current-desig d) next) (desig:properties next)))") == \
        ["(T ((:TYPE :PICKING-UP) (:OBJECT :CUP)))"]


def test_next_solution_after_the_last_grounding_is_nil():
    assert outcomes(f"(desig:next-solution (desig:next-solution {CUP}))") == ["NIL"]


def test_next_solution_of_an_action_designator_no_rule_grounds_is_a_designator_error():
    assert outcomes("(desig:next-solution (desig:an action (type flying)))") == \
        ["CRAM-DESIGNATORS:DESIGNATOR-ERROR"]


def test_perform_performs_the_grounding_the_designator_stands_for():
    assert outcomes(f"(exe:perform (desig:next-solution {CUP}))") == ["(:PICKED :CUP :RIGHT)"]


def test_perform_makes_the_designator_effective():
    assert outcomes(f"(let ((d {CUP})) (exe:perform d) (desig:effective d))") == ["T"]


def test_current_desig_of_nil_is_nil():
    assert outcomes("(desig:current-desig nil)") == ["NIL"]


def test_the_current_designator_predicate_of_nil_is_nil():
    # fetch-and-deliver-designators.lisp grounds transporting with (desig:current-designator
    # ?some-location-designator ?location-designator), the location being NIL when the plan
    # gets no robot-location.
    assert outcomes("(prolog:prolog '(desig:current-designator nil ?current))") == \
        ["(((MY-PLANS::?CURRENT)))"]


def test_a_grounding_rule_can_take_a_nil_location_through_current_designator():
    rules = """
(def-fact-group transport (desig:action-grounding)
  (<- (desig:action-grounding ?d (list ?location))
    (spec:property ?d (:type :transporting))
    (once (or (spec:property ?d (:location ?some-location)) (equal ?some-location nil)))
    (desig:current-designator ?some-location ?location)))
"""
    assert outcomes(f"{rules} (exe:perform (desig:an action (type transporting)))") == \
        ["(NIL)"]


# -- the designator predicates of cram_designators' facts.lisp -----------------------------------

def test_the_newest_effective_designator_predicate_of_nil_is_nil():
    assert outcomes("(prolog:prolog '(desig:newest-effective-designator nil ?e))") == \
        ["(((MY-PLANS::?E)))"]


def test_the_newest_effective_designator_predicate_gives_the_referenced_one():
    assert outcomes(f"(let ((d {CUP})) (desig:reference d) (eq d (cut:var-value '?e (first "
                    "(prolog:prolog `(desig:newest-effective-designator ,d ?e))))))") == ["T"]


def test_loc_desig_holds_for_a_location_designator_only():
    assert outcomes("(list (prolog:prolog `(desig:loc-desig? ,(desig:a location (pose 1)))) "
                    f"(prolog:prolog `(desig:loc-desig? ,{CUP})))") == ["((NIL) NIL)"]


def test_action_desig_holds_for_an_action_designator():
    assert outcomes(f"(prolog:prolog `(desig:action-desig? ,{CUP}))") == ["(NIL)"]


def test_designator_with_one_argument_tells_designators_from_other_values():
    assert outcomes(f"(list (prolog:prolog `(desig:designator ,{CUP})) "
                    "(prolog:prolog '(desig:designator 1)))") == ["((NIL) NIL)"]


def test_an_unknown_value_may_be_a_location_designator_or_not():
    assert outcomes("(let ((x (sfi:sym-value))) (prolog:prolog `(desig:loc-desig? ,x)))") == \
        ["NIL", "(NIL)"]


def test_desig_equal_holds_within_one_chain():
    assert outcomes(f"(let* ((d {CUP}) (next (desig:next-solution d)) (other {CUP})) "
                    "(list (prolog:prolog `(desig:desig-equal ,d ,next)) "
                    "(prolog:prolog `(desig:desig-equal ,d ,other))))") == ["((NIL) NIL)"]
