"""The Prolog engine of the grounding rules (R20): unification, backtracking order, once, ->,
not, member, lisp-fun/lisp-pred, the designator predicates, renaming apart, and the worst case
for predicates no rule defines. Queries run on the machine with `prolog:prolog`, which returns
the list of all solutions, each an alist of the query's bound variables."""

from __future__ import annotations

from cram_sfi.explorer import evaluate_source


def outcomes(source: str) -> list[str]:
    return [o.printed for o in evaluate_source(source).outcomes]


def solutions(query: str, definitions: str = "") -> str:
    """The printed solutions of QUERY, after DEFINITIONS (fact groups, functions)."""
    (single,) = outcomes(f"{definitions}\n(prolog:prolog '{query})")
    return single


FAMILY = """
(prolog:def-fact-group family (parent ancestor)
  (prolog:<- (parent ann bob))
  (prolog:<- (parent bob cid))
  (prolog:<- (parent cid dan))
  (prolog:<- (ancestor ?x ?y) (parent ?x ?y))
  (prolog:<- (ancestor ?x ?z) (parent ?x ?y) (ancestor ?y ?z)))
"""


# -- unification --------------------------------------------------------------------------------

def test_a_variable_unifies_with_an_atom():
    assert solutions("(equal ?x 1)") == "(((?X . 1)))"


def test_a_symbolic_atom_unifies_with_a_constant_where_the_path_says_they_are_equal():
    assert sorted(outcomes("(let ((x (sfi:sym-value))) "
                           "(length (prolog:prolog `(equal (a ,x) (a :cup)))))")) == ["0", "1"]


def test_a_symbolic_atom_deep_in_a_term_is_compared_after_the_rest_unified():
    assert sorted(outcomes("(let ((x (sfi:sym-value))) "
                           "(prolog:prolog `(equal (?y (b ,x)) (1 (b :cup)))))")) \
        == ["(((?Y . 1)))", "NIL"]


def test_a_rule_renamed_apart_keeps_the_callers_variables_apart():
    assert solutions("(and (same ?x 1) (same ?y 2))",
                     "(prolog:def-fact-group same (same) (prolog:<- (same ?x ?x)))") \
        == "(((?X . 1) (?Y . 2)))"


def test_a_rule_beginning_with_an_or_of_types_is_guarded_by_each():
    assert outcomes("(cram-prolog::type-guard '(desig:action-grounding ?d (go)) "
                    "'(or (spec:property ?d (:type :reaching)) "
                    "(spec:property ?d (:type :retracting))))") == ["(:REACHING :RETRACTING)"]
    assert outcomes("(cram-prolog::type-guard '(desig:action-grounding ?d (go)) "
                    "'(or (spec:property ?d (:type :reaching)) (equal ?d 1)))") == ["NIL"]


def test_a_grounding_rule_of_other_types_gives_no_grounding_and_one_of_them_does():
    rules = """(prolog:def-fact-group moving (desig:action-grounding)
                 (prolog:<- (desig:action-grounding ?d (move ?how))
                   (or (spec:property ?d (:type :reaching)) (spec:property ?d (:type :lifting)))
                   (spec:property ?d (:type ?how))))"""
    assert outcomes(f"{rules} (desig:reference (desig:an action (type lifting)))") \
        == ["(MOVE :LIFTING)"]
    assert outcomes(f"{rules} (handler-case (desig:reference (desig:an action (type going))) "
                    "(desig:designator-error () :none))") == [":NONE"]


def test_nested_lists_unify_element_by_element():
    assert solutions("(equal (a (?x (c ?y))) (a (b (c d))))") == "(((?X . B) (?Y . D)))"


def test_a_repeated_variable_takes_one_value():
    assert solutions("(equal (?x ?x) (1 1))") == "(((?X . 1)))"


def test_a_repeated_variable_cannot_take_two_values():
    assert solutions("(equal (?x ?x) (1 2))") == "NIL"


def test_variables_bound_to_each_other_share_the_value():
    assert solutions("(and (equal ?x ?y) (equal ?y 3))") == "(((?X . 3) (?Y . 3)))"


def test_lists_of_different_lengths_do_not_unify():
    assert solutions("(equal (1 2) (1 2 3))") == "NIL"


def test_strings_unify_when_equal():
    assert solutions('(equal "cup" "cup")') == "(NIL)"


def test_anonymous_variables_are_distinct_and_never_bound():
    assert solutions("(equal (?_ ?_ ?) (1 2 3))") == "(NIL)"


def test_the_variables_of_a_term_are_its_named_ones_in_order_of_first_occurrence():
    assert outcomes("(cram-prolog::term-variables '(p ?x (?y . ?x) ?_ ? :?k \"?s\" ?z) '(?a ?y))") \
        == ["(?A ?Y ?X ?Z)"]
    assert outcomes("(let ((found '(?a))) (eq found (cram-prolog::term-variables '(p ?a) "
                    "found)))") == ["T"]
    # a symbolic value is an atom of a term, never looked into
    assert outcomes("(cram-prolog::term-variables (list '?x (sfi:sym-value) '?y))") \
        == ["(?X ?Y)"]


def test_a_variable_unifies_with_a_structure_containing_variables():
    assert solutions("(and (equal ?x (f ?y)) (equal ?y 2))") == "(((?X F 2) (?Y . 2)))"


# -- backtracking order -----------------------------------------------------------------------

def test_facts_give_solutions_in_rule_order():
    assert solutions("(parent ?p ?c)", FAMILY) == \
        "(((?P . ANN) (?C . BOB)) ((?P . BOB) (?C . CID)) ((?P . CID) (?C . DAN)))"


def test_a_conjunction_backtracks_into_its_earlier_goals_depth_first():
    assert solutions("(and (member ?a (1 2)) (member ?b (x y)))") == \
        "(((?A . 1) (?B . X)) ((?A . 1) (?B . Y)) ((?A . 2) (?B . X)) ((?A . 2) (?B . Y)))"


def test_or_gives_the_solutions_of_each_alternative_in_turn():
    assert solutions("(or (member ?x (1 2)) (equal ?x 3) (member ?x (4)))") == \
        "(((?X . 1)) ((?X . 2)) ((?X . 3)) ((?X . 4)))"


def test_a_later_goal_filters_the_solutions_of_an_earlier_one():
    assert solutions("(and (member ?x (1 2 3)) (equal ?x 2))") == "(((?X . 2)))"


def test_recursive_rules_find_solutions_depth_first():
    assert solutions("(ancestor ann ?who)", FAMILY) == \
        "(((?WHO . BOB)) ((?WHO . CID)) ((?WHO . DAN)))"


# -- renaming apart ---------------------------------------------------------------------------

def test_rule_variables_are_renamed_apart_from_the_query():
    rules = "(prolog:def-fact-group g (pair) (prolog:<- (pair ?x ?y) (equal ?x 1) (equal ?y 2)))"
    assert solutions("(pair ?y ?x)", rules) == "(((?Y . 1) (?X . 2)))"


def test_each_use_of_a_rule_has_its_own_variables():
    rules = "(prolog:def-fact-group g (small) (prolog:<- (small ?n) (member ?n (1 2))))"
    assert solutions("(and (small ?a) (small ?b))", rules) == \
        "(((?A . 1) (?B . 1)) ((?A . 1) (?B . 2)) ((?A . 2) (?B . 1)) ((?A . 2) (?B . 2)))"


# -- once, ->, not --------------------------------------------------------------------------------

def test_once_keeps_only_the_first_solution():
    assert solutions("(once (member ?x (1 2 3)))") == "(((?X . 1)))"


def test_once_is_not_retried_when_a_later_goal_fails():
    assert solutions("(and (once (member ?x (1 2))) (equal ?x 2))") == "NIL"


def test_if_then_else_commits_to_the_first_solution_of_its_condition():
    assert solutions("(-> (member ?x (1 2)) (equal ?y ?x) (equal ?y :none))") == \
        "(((?X . 1) (?Y . 1)))"


def test_if_then_else_runs_the_else_branch_when_the_condition_fails():
    assert solutions("(-> (member ?x ()) (equal ?y 1) (equal ?y :none))") == \
        "(((?Y . :NONE)))"


def test_if_then_without_else_fails_when_the_condition_fails():
    assert solutions("(-> (fail) (true))") == "NIL"


def test_if_then_gives_every_solution_of_its_then_branch():
    assert solutions("(-> (true) (member ?x (1 2)))") == "(((?X . 1)) ((?X . 2)))"


def test_not_succeeds_when_its_goal_has_no_solution():
    assert solutions("(not (equal 1 2))") == "(NIL)"


def test_not_fails_when_its_goal_has_a_solution():
    assert solutions("(not (member ?x (1)))") == "NIL"


def test_not_binds_nothing():
    assert solutions("(and (not (not (equal ?x 2))) (equal ?x 3))") == "(((?X . 3)))"


# -- member, findall, bound ---------------------------------------------------------------------

def test_member_unifies_a_pattern_with_each_element():
    assert solutions("(member (:arm ?a) ((:type :t) (:arm :left) (:arm :right)))") == \
        "(((?A . :LEFT)) ((?A . :RIGHT)))"


def test_findall_collects_every_solution():
    assert solutions("(findall ?c (parent ?p ?c) ?children)", FAMILY) == \
        "(((?CHILDREN BOB CID DAN)))"


def test_bound_tells_a_bound_variable_from_an_unbound_one():
    assert solutions("(and (equal ?x 1) (bound ?x) (not (bound ?y)))") == "(((?X . 1)))"


# -- lisp-fun and lisp-pred ---------------------------------------------------------------------

def test_lisp_fun_calls_a_user_function_on_the_instantiated_arguments():
    assert solutions("(and (equal ?x 2) (lisp-fun add ?x 3 ?y))",
                     "(defun add (a b) (+ a b))") == "(((?X . 2) (?Y . 5)))"


def test_lisp_fun_fails_when_its_value_does_not_unify_with_the_result():
    assert solutions("(lisp-fun add 1 2 4)", "(defun add (a b) (+ a b))") == "NIL"


def test_lisp_pred_succeeds_when_the_function_returns_true():
    assert solutions("(and (member ?x (5 50 500)) (lisp-pred big-p ?x))",
                  "(defun big-p (x) (> x 10))") == "(((?X . 50)) ((?X . 500)))"


def test_a_failure_signalled_in_lisp_fun_escapes_the_query():
    assert outcomes("(defun broken () (cpl:fail 'common-fail:object-unreachable))"
                    "(prolog:prolog '(lisp-fun broken ?x))") == \
        ["CRAM-COMMON-FAILURES:OBJECT-UNREACHABLE"]


def test_lisp_fun_on_a_forking_function_gives_one_query_result_per_branch():
    assert outcomes("(defun maybe () (if (sfi:sym-bool) :yes :no))"
                    "(prolog:prolog '(lisp-fun maybe ?x))") == \
        ["(((?X . :YES)))", "(((?X . :NO)))"]


# -- designator predicates ----------------------------------------------------------------------

def test_spec_property_gives_each_property_of_a_designator_in_order():
    (result,) = outcomes("(let ((d (desig:an action (type fetching) (object cup)))) "
                         "(prolog:prolog `(spec:property ,d (?key ?value))))")
    assert result == "(((?KEY . :TYPE) (?VALUE . :FETCHING)) ((?KEY . :OBJECT) (?VALUE . :CUP)))"


def test_desig_prop_reads_a_property_by_its_key():
    (result,) = outcomes("(let ((d (desig:an action (type fetching) (object cup)))) "
                         "(prolog:prolog `(desig:desig-prop ,d (:object ?o))))")
    assert result == "(((?O . :CUP)))"


def test_spec_property_of_something_that_is_not_a_designator_fails():
    assert solutions("(spec:property 42 (?k ?v))") == "NIL"


def test_a_property_of_a_symbolic_value_may_be_missing_or_any_value():
    # The value read as a designator is assumed to be one: its :type is the value
    # desig-prop-value reads too, named after the designator and the key.
    assert outcomes("(let ((x (sfi:sym-value))) (prolog:prolog `(spec:property ,x (:type ?t))))") \
        == ["NIL", "(((?T . #<SYMBOLIC VALUE.TYPE!2>)))"]


def test_a_property_of_a_symbolic_value_is_the_one_desig_prop_value_reads():
    assert outcomes("(let* ((x (sfi:sym-value)) "
                    "(found (first (prolog:prolog `(spec:property ,x (:type ?t)))))) "
                    "(if found (eq (cut:var-value '?t found) (desig:desig-prop-value x :type)) "
                    ":absent))") == [":ABSENT", "T"]


def test_current_designator_follows_the_chain_to_the_newest_designator():
    (result,) = outcomes("(let ((old (desig:a location (pose 1))) (new (desig:a location "
                         "(pose 2)))) (desig:equate old new) (eq (cut:var-value '?c (first "
                         "(prolog:prolog `(desig:current-designator ,old ?c)))) new))")
    assert result == "T"


def test_designator_makes_a_designator_from_its_properties():
    (result,) = outcomes("(desig:properties (cut:var-value '?d (first (prolog:prolog "
                         "'(and (equal ?o :cup) (desig:designator :action ((:type :picking-up) "
                         "(:object ?o)) ?d))))))")
    assert result == "((:TYPE :PICKING-UP) (:OBJECT :CUP))"


# -- predicates nobody defines --------------------------------------------------------------------

def test_an_unknown_predicate_may_fail_or_succeed_with_fresh_values():
    assert outcomes("(prolog:prolog '(weather ?w))") == ["NIL", "(((?W . #<SYMBOLIC W!1>)))"]


def test_an_unknown_predicate_is_recorded_as_assumed():
    assert outcomes("(prolog:prolog '(weather ?w)) sfi-impl::*assumed-predicates*") == \
        ["(WEATHER)"]


def test_a_declared_predicate_without_rules_just_fails():
    assert outcomes("(prolog:def-fact-group quiet (silent)) (prolog:prolog '(silent ?x))") \
        == ["NIL"]


def test_a_redefined_fact_group_replaces_its_rules():
    assert solutions("(colour ?c)", "(prolog:def-fact-group g (colour) (prolog:<- (colour red)))"
                     "(prolog:def-fact-group g (colour) (prolog:<- (colour blue)))") == \
        "(((?C . BLUE)))"


def test_fact_groups_extending_a_predicate_give_its_rules_in_definition_order():
    assert solutions("(holds ?x)", "(prolog:def-fact-group a (holds) (prolog:<- (holds 1)))"
                     "(prolog:def-fact-group b (holds) (prolog:<- (holds 2)))"
                     "(prolog:def-fact-group c (holds) (prolog:<- (holds 3)))") == \
        "(((?X . 1)) ((?X . 2)) ((?X . 3)))"


def test_a_redefined_fact_group_keeps_its_place_among_the_others():
    assert solutions("(holds ?x)", "(prolog:def-fact-group a (holds) (prolog:<- (holds 1)))"
                     "(prolog:def-fact-group b (holds) (prolog:<- (holds 2)))"
                     "(prolog:def-fact-group a (holds) (prolog:<- (holds 0)))") == \
        "(((?X . 0)) ((?X . 2)))"


# -- the query interface ------------------------------------------------------------------------

def test_initial_bindings_are_used_and_reported():
    (result,) = outcomes("(prolog:prolog '(equal ?x ?y) '((?y . 3)))")
    assert result == "(((?X . 3) (?Y . 3)))"


def test_var_value_gives_the_value_or_the_unbound_variable():
    (result,) = outcomes("(let ((b '((?x . 1)))) (list (cut:var-value '?x b) "
                         "(cut:var-value '?y b)))")
    assert result == "(1 ?Y)"


def test_lazy_list_functions_work_on_the_solutions():
    (result,) = outcomes("(let ((s (prolog:prolog '(member ?x (1 2))))) "
                         "(list (cut:var-value '?x (cut:lazy-car s)) "
                         "(length (cut:force-ll (cut:lazy-cdr s)))))")
    assert result == "(1 1)"
