"""Symbolic values in the machine: forks exactly where both branches are feasible."""

from __future__ import annotations

import z3

from cram_sfi.explorer import Limits, evaluate_source


def outcomes(source: str, **options) -> list[str]:
    return [o.printed for o in evaluate_source(source, **options).outcomes]


def model_of(result, name_prefix: str) -> int:
    """The value a solver model gives the first variable named `name_prefix!N` on a path."""
    solver = z3.Solver()
    solver.add(*result.state.path.terms())
    assert solver.check() == z3.sat
    model = solver.model()
    for declaration in model.decls():
        if declaration.name().startswith(name_prefix + "!"):
            return model[declaration].as_long()
    raise AssertionError(f"no variable {name_prefix} in the model")


def test_a_branch_on_a_fresh_integer_forks_into_both_sides():
    assert outcomes("(if (= (sfi:sym-int) 1) :one :other)") == [":ONE", ":OTHER"]


def test_a_branch_on_concrete_values_does_not_fork():
    assert outcomes("(if (= 1 1) :one :other)") == [":ONE"]


def test_an_infeasible_inner_branch_is_pruned():
    source = """(let ((x (sfi:sym-int "x")))
                  (if (= x 1) (if (= x 2) :impossible :one) :other))"""
    assert outcomes(source) == [":ONE", ":OTHER"]


def test_interval_constraints_prune_contradicting_comparisons():
    source = """(let ((x (sfi:sym-int "x")))
                  (if (> x 5) (if (< x 3) :impossible :big) :small))"""
    assert outcomes(source) == [":BIG", ":SMALL"]


def test_a_branch_that_the_path_already_decides_does_not_fork():
    source = """(let ((x (sfi:sym-int "x")))
                  (if (= x 4) (if (> x 3) :yes :no) :other))"""
    assert outcomes(source) == [":YES", ":OTHER"]


def test_the_path_condition_of_each_outcome_has_a_model_that_reproduces_it():
    source = """(let ((x (sfi:sym-int "x")))
                  (if (= (+ x 1) 3) :two :not-two))"""
    result = evaluate_source(source)
    by_value = {o.printed: o.result for o in result.outcomes}
    assert model_of(by_value[":TWO"], "x") == 2
    assert model_of(by_value[":NOT-TWO"], "x") != 2


def test_a_symbolic_boolean_forks():
    assert outcomes("(if (sfi:sym-bool) 1 2)") == ["1", "2"]


def test_an_opaque_symbolic_value_can_be_nil_or_not():
    assert outcomes("(if (sfi:sym-value) :true :false)") == [":TRUE", ":FALSE"]


def test_not_of_a_symbolic_boolean_reverses_the_branches():
    source = "(let ((b (sfi:sym-bool))) (if (not b) (if b :impossible :false) :true))"
    assert outcomes(source) == [":FALSE", ":TRUE"]


def test_a_number_is_never_nil_so_a_symbolic_integer_as_test_does_not_fork():
    assert outcomes("(if (sfi:sym-int) :true :false)") == [":TRUE"]


def test_assume_keeps_only_the_executions_where_it_holds():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (> x 10))
                  (if (< x 5) :impossible :big))"""
    assert outcomes(source) == [":BIG"]


def test_the_worst_case_grasp_of_the_papers_figure_4_has_three_outcomes():
    source = """
      (define-condition gripper-goal-not-reached (error) ())
      (define-condition gripper-closed-completely (error) ())
      (defun grasp ()
        (let ((c (sfi:sym-int "c")))
          (if (= c 1) (error 'gripper-goal-not-reached)
              (if (= c 2) (error 'gripper-closed-completely) :grasped))))
      (grasp)"""
    assert outcomes(source) == ["COMMON-LISP-USER:GRIPPER-GOAL-NOT-REACHED",
                                "COMMON-LISP-USER:GRIPPER-CLOSED-COMPLETELY", ":GRASPED"]


def test_chains_of_equalities_on_one_variable_need_no_z3_call():
    source = """(let ((c (sfi:sym-int "c")))
                  (if (= c 1) 1 (if (= c 2) 2 (if (= c 3) 3 4))))"""
    result = evaluate_source(source)
    assert [o.printed for o in result.outcomes] == ["1", "2", "3", "4"]
    assert result.exploration.solver_z3_calls == 0


def test_symbolic_arithmetic_is_decided_by_z3():
    source = """(let ((x (sfi:sym-int "x")) (y (sfi:sym-int "y")))
                  (if (> (+ x y) 10) (if (and (< x 3) (< y 3)) :impossible :sum) :small))"""
    assert outcomes(source) == [":SUM", ":SMALL"]


def test_a_call_of_an_unknown_function_gives_any_value_and_is_listed():
    result = evaluate_source("(if (robot-is-happy) :happy :sad)")
    assert [o.printed for o in result.outcomes] == [":HAPPY", ":SAD"]
    assert result.unknown_functions == ["CL-USER:ROBOT-IS-HAPPY"]
    assert not result.complete


def test_assume_unknown_accepts_unknown_functions_as_complete():
    result = evaluate_source("(robot-is-happy)", assume_unknown=True)
    assert result.complete


def test_a_symbolic_value_reaching_a_concrete_only_builtin_makes_the_path_incomplete():
    result = evaluate_source('(string-upcase (sfi:sym-value "s"))')
    assert [o.kind for o in result.outcomes] == ["incomplete"]
    assert "STRING-UPCASE" in result.incomplete_reasons[0]


def test_the_step_limit_makes_an_endless_loop_incomplete():
    # (a loop that comes back to the same state, like (loop), is found to run forever)
    result = evaluate_source("(let ((i 0)) (loop (incf i)))", limits=Limits(max_steps=10_000))
    assert not result.complete
    assert "step limit" in result.incomplete_reasons[0]


def test_breadth_first_search_finds_the_same_outcomes():
    source = "(list (if (sfi:sym-bool) 1 2) (if (sfi:sym-bool) 3 4))"
    depth_first = set(outcomes(source))
    breadth_first = set(outcomes(source, limits=Limits(search="bfs")))
    assert depth_first == breadth_first == {"(1 3)", "(1 4)", "(2 3)", "(2 4)"}


def test_an_opaque_value_compared_with_a_constant_forks_into_equal_and_not_equal():
    source = """(let ((arm (sfi:sym-value "arm")))
                  (ecase arm (:left 1) (:right 2)))"""
    assert outcomes(source) == ["1", "2", "COMMON-LISP:TYPE-ERROR"]


def test_an_opaque_value_equal_to_one_constant_is_no_other_constant():
    source = """(let ((arm (sfi:sym-value "arm")))
                  (if (eq arm :left) (if (eq arm :right) :impossible :left) :not-left))"""
    assert outcomes(source) == [":LEFT", ":NOT-LEFT"]


def test_an_opaque_value_equal_to_a_constant_has_that_constants_type_and_truth():
    source = """(let ((x (sfi:sym-value "x")))
                  (if (eql x 3)
                      (if (and x (numberp 3) (not (symbolp x)) (typep x 'integer)) :three
                          :impossible)
                      :other))"""
    assert outcomes(source) == [":THREE", ":OTHER"]


def test_a_type_test_on_an_opaque_value_is_a_choice_kept_along_the_path():
    source = """(let ((x (sfi:sym-value "x")))
                  (if (stringp x) (if (stringp x) :string :impossible) :not-a-string))"""
    assert outcomes(source) == [":STRING", ":NOT-A-STRING"]


def test_ash_of_a_symbolic_integer_shifts_it_left_or_right():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x -5))
                  (list (if (= (ash x 2) -20) :left :wrong)
                        (if (= (ash x -1) -3) :right :wrong)))"""
    assert outcomes(source) == ["(:LEFT :RIGHT)"]


def test_ldb_of_a_symbolic_integer_takes_its_bits():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x -5))
                  (if (= (ldb (byte 3 1) x) 5) :five :wrong))"""
    assert outcomes(source) == [":FIVE"]


def test_logbitp_and_logand_with_a_mask_of_a_symbolic_integer():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x 13))
                  (list (if (logbitp 2 x) :set :clear) (if (= (logand x 7) 5) :masked :wrong)
                        (if (oddp x) :odd :even) (if (= (mod x 4) 1) :mod :wrong)))"""
    assert outcomes(source) == ["(:SET :MASKED :ODD :MOD)"]


def test_logior_of_a_symbolic_integer_ends_the_path_naming_it():
    result = evaluate_source("(logior (sfi:sym-int) 1)")
    assert not result.complete and any("LOGIOR" in reason for reason in result.incomplete_reasons)


def test_logand_with_a_mask_that_is_not_low_bits_ends_the_path_naming_it():
    result = evaluate_source("(logand (sfi:sym-int) 6)")
    assert not result.complete and any("LOGAND" in reason for reason in result.incomplete_reasons)


def test_typep_of_a_symbolic_integer_and_a_range_is_a_condition_on_it():
    source = """(let ((r (random 10)))
                  (list (if (typep r '(integer 0 9)) :in :out) (if (typep r '(mod 10)) :in :out)
                        (if (typep r 'unsigned-byte) :in :out) (typep r 'float)))"""
    assert outcomes(source) == ["(:IN :IN :IN NIL)"]


def test_typep_of_a_symbolic_integer_and_a_narrower_range_forks():
    assert outcomes("(if (typep (random 10) '(integer 0 4)) :low :high)") == [":LOW", ":HIGH"]


def test_typep_of_a_symbolic_real_and_a_float_type_ends_the_path_as_incomplete():
    result = evaluate_source("(typep (sfi:sym-real) 'single-float)")
    assert not result.complete


def test_floor_ceiling_truncate_and_rem_of_a_symbolic_integer_by_a_positive_one():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x -7))
                  (list (multiple-value-bind (q r) (floor x 2)
                          (if (and (= q -4) (= r 1)) :floor :wrong))
                        (multiple-value-bind (q r) (ceiling x 2)
                          (if (and (= q -3) (= r -1)) :ceiling :wrong))
                        (multiple-value-bind (q r) (truncate x 2)
                          (if (and (= q -3) (= r -1)) :truncate :wrong))
                        (if (= (rem x 4) -3) :rem :wrong)))"""
    assert outcomes(source) == ["(:FLOOR :CEILING :TRUNCATE :REM)"]


def test_floor_of_a_symbolic_integer_by_a_negative_one_ends_the_path_naming_it():
    result = evaluate_source("(floor (sfi:sym-int) -2)")
    assert not result.complete and any("FLOOR" in reason for reason in result.incomplete_reasons)


def test_dpb_mask_field_ldb_test_and_lognot_of_a_symbolic_integer():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x -5))
                  (list (if (= (dpb 5 (byte 4 4) x) -165) :dpb :wrong)
                        (if (= (mask-field (byte 3 2) x) 24) :mask-field :wrong)
                        (if (ldb-test (byte 2 0) x) :set :clear)
                        (if (= (lognot x) 4) :lognot :wrong)))"""
    assert outcomes(source) == ["(:DPB :MASK-FIELD :SET :LOGNOT)"]


def test_typep_of_a_symbolic_integer_and_combined_number_types():
    source = """(let ((r (random 10)))
                  (list (if (typep r '(or (integer 0 4) (integer 5 9))) :in :out)
                        (if (typep r '(or (integer 0 9) null)) :in :out)
                        (typep r '(not float)) (typep r 'list)))"""
    assert outcomes(source) == ["(:IN :IN T NIL)"]


def test_typep_of_a_symbolic_integer_and_an_undecidable_compound_type_is_incomplete():
    result = evaluate_source("(typep (random 10) '(or (integer 0 4) (satisfies evenp)))")
    assert not result.complete


def test_a_symbolic_integer_divided_by_a_constant_is_a_symbolic_real():
    source = """(let ((x (sfi:sym-int "x")))
                  (sfi:assume (= x 3))
                  (list (if (= (/ x 2) 3/2) :ratio :wrong) (if (< (/ x 2.0 3) 1) :below :above)
                        (if (= (float x 1d0) 3) :float :wrong)))"""
    assert outcomes(source) == ["(:RATIO :BELOW :FLOAT)"]


def test_a_symbolic_divisor_ends_the_path_as_incomplete():
    result = evaluate_source("(/ 1 (sfi:sym-int))")
    assert not result.complete and any("/" in reason for reason in result.incomplete_reasons)
