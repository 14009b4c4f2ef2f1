"""The rules of CPL.md sections 2 and 3 (R1-R17), one or more tests each.

Each program returns (or signals) what the rule says; `*log*` records the order of events.
"""

from __future__ import annotations

import pytest

from cram_sfi.explorer import evaluate_source

PRELUDE = """
(defvar *log* nil)
(defun note (x) (push x *log*) x)
(defun events () (reverse *log*))
(define-condition low-failure (cpl:simple-plan-failure) ())
(define-condition gripper-failure (low-failure) ())
(define-condition nav-failure (low-failure) ((location :initarg :location :reader where)))
(define-condition high-failure (cpl:simple-plan-failure) ())
"""


def outcomes(program: str) -> list[str]:
    result = evaluate_source(PRELUDE + program)
    assert result.complete, result.incomplete_reasons
    return [o.printed if o.kind == "value" else f"condition {o.printed}" for o in result.outcomes]


def value(program: str) -> str:
    (single,) = outcomes(program)
    return single


# -- R1: the class precedence list -----------------------------------------------------------

def test_r1_typep_follows_multiple_inheritance():
    assert value("""(define-condition both (gripper-failure nav-failure) ())
                    (let ((c (make-condition 'both)))
                      (list (typep c 'gripper-failure) (typep c 'nav-failure)
                            (typep c 'cpl:plan-failure) (typep c 'error)))""") == "(T T T NIL)"


def test_r1_standard_classes_are_related_as_in_common_lisp():
    assert value("""(list (subtypep 'simple-error 'error) (subtypep 'type-error 'error)
                          (subtypep 'error 'serious-condition)
                          (subtypep 'warning 'error))""") == "(T T T NIL)"


# -- R2: signal and error ----------------------------------------------------------------------

def test_r2_signal_with_no_handler_returns_nil():
    assert value("(signal 'low-failure)") == "NIL"


def test_r2_error_with_no_handler_escapes():
    assert value("(error 'low-failure)") == "condition COMMON-LISP-USER:LOW-FAILURE"


def test_r2_handlers_are_searched_innermost_first():
    assert value("""(handler-bind ((low-failure (lambda (c) (note :outer))))
                      (handler-bind ((low-failure (lambda (c) (note :inner))))
                        (signal 'low-failure)))
                    (events)""") == "(:INNER :OUTER)"


# -- R3: declining -------------------------------------------------------------------------

def test_r3_a_handler_that_returns_declines_to_the_later_bindings_of_its_cluster():
    assert value("""(handler-bind ((low-failure (lambda (c) (note :first)))
                                   (gripper-failure (lambda (c) (note :second))))
                      (signal 'gripper-failure))
                    (events)""") == "(:FIRST :SECOND)"


def test_r3_handlers_run_before_anything_unwinds():
    assert value("""(block done
                      (handler-bind ((low-failure (lambda (c) (note :handler)
                                                    (return-from done (events)))))
                        (unwind-protect (error 'low-failure) (note :cleanup))))""") \
        == "(:HANDLER)"


# -- R4: a running handler's own cluster is disabled -------------------------------------------

def test_r4_a_condition_signalled_in_a_handler_is_seen_only_by_outer_clusters():
    assert value("""(handler-bind ((high-failure (lambda (c) (note :outer-high))))
                      (handler-bind ((low-failure (lambda (c) (note :low) (signal 'high-failure)))
                                     (high-failure (lambda (c) (note :sibling-high))))
                        (signal 'low-failure)))
                    (events)""") == "(:LOW :OUTER-HIGH)"


# -- R5: handler-case and ignore-errors ----------------------------------------------------------

def test_r5_handler_case_unwinds_first_then_runs_the_first_matching_clause():
    assert value("""(list (handler-case (unwind-protect (error 'gripper-failure)
                                          (note :cleanup))
                            (gripper-failure () (note :gripper) :gripper)
                            (low-failure () :low))
                          (events))""") == "(:GRIPPER (:CLEANUP :GRIPPER))"


def test_r5_ignore_errors_returns_nil_and_the_condition():
    assert value("""(multiple-value-bind (v c) (ignore-errors (error "x"))
                      (list v (typep c 'simple-error)))""") == "(NIL T)"


def test_r5_ignore_errors_does_not_catch_plan_failures():
    assert value("(ignore-errors (cpl:fail 'low-failure))") \
        == "condition COMMON-LISP-USER:LOW-FAILURE"


# -- R6: cleanups on non-local exits ------------------------------------------------------------

def test_r6_non_local_exits_run_cleanups_innermost_first():
    assert value("""(block b (unwind-protect
                                 (unwind-protect (return-from b (events)) (note :inner))
                               (note :outer)))
                    (events)""") == "(:INNER :OUTER)"


def test_r6_a_failure_raised_in_a_cleanup_replaces_the_one_propagating():
    assert value("""(handler-case (unwind-protect (cpl:fail 'gripper-failure)
                                    (cpl:fail 'nav-failure))
                      (low-failure (c) (type-of c)))""") == "NAV-FAILURE"


# -- R7, R8: failures and fail ----------------------------------------------------------------

def test_r7_plan_failure_is_a_serious_condition_and_not_an_error():
    assert value("""(list (subtypep 'cpl:plan-failure 'serious-condition)
                          (subtypep 'cpl:plan-failure 'error)
                          (subtypep 'cpl:simple-plan-failure 'simple-condition)
                          (subtypep 'cpl:composite-failure 'cpl:plan-failure))""") \
        == "(T NIL T T)"


def test_r8_fail_without_arguments_signals_a_simple_plan_failure():
    assert value("(cpl:fail)") == "condition CRAM-LANGUAGE:SIMPLE-PLAN-FAILURE"


def test_r8_fail_with_a_format_string_keeps_the_message():
    assert value("""(handler-case (cpl:fail "no ~a here" "cup")
                      (cpl:simple-plan-failure (c) (princ-to-string c)))""") == '"no cup here"'


def test_r8_fail_with_a_type_and_initargs_makes_that_condition():
    assert value("""(handler-case (cpl:fail 'nav-failure :location :kitchen)
                      (nav-failure (c) (where c)))""") == ":KITCHEN"


def test_r8_fail_accepts_initargs_the_class_does_not_declare():
    assert value("(cpl:fail 'gripper-failure :description \"slipped\")") \
        == "condition COMMON-LISP-USER:GRIPPER-FAILURE"


def test_r8_fail_with_a_condition_object_signals_that_object():
    assert value("""(let ((failure (make-condition 'high-failure)))
                      (handler-case (cpl:fail failure) (high-failure (c) (eq c failure))))""") \
        == "T"


def test_r8_fail_with_something_that_is_no_condition_is_an_error():
    assert value("(cpl:fail 42)") == "condition COMMON-LISP:SIMPLE-ERROR"


# -- R9-R11: with-failure-handling ------------------------------------------------------------

def test_r9_the_body_value_is_returned_through_the_block():
    assert value("(cpl:with-failure-handling ((low-failure (e) (return :handled))) :body)") \
        == ":BODY"


def test_r9_a_return_in_the_body_exits_the_form():
    assert value("""(list (cpl:with-failure-handling () (return :early) :late) :after)""") \
        == "(:EARLY :AFTER)"


def test_r10_an_or_clause_runs_its_body_once_per_matching_type():
    assert value("""(cpl:with-failure-handling ((cpl:plan-failure (e) (return (events))))
                      (cpl:with-failure-handling (((or gripper-failure low-failure) (e)
                                                   (note :clause)))
                        (cpl:fail 'gripper-failure)))""") == "(:CLAUSE :CLAUSE)"


def test_r11_retry_runs_the_body_again_keeping_outer_variables():
    assert value("""(let ((attempts 0))
                      (cpl:with-failure-handling ((low-failure (e)
                                                    (when (< attempts 3) (cpl:retry))))
                        (incf attempts)
                        (if (< attempts 3) (cpl:fail 'low-failure) attempts)))""") == "3"


def test_r11_retry_binds_the_body_variables_afresh():
    assert value("""(let ((tries 0))
                      (cpl:with-failure-handling ((low-failure (e) (cpl:retry)))
                        (let ((fresh (list :new)))
                          (incf tries)
                          (when (= tries 1) (setf fresh (list :changed)) (cpl:fail 'low-failure))
                          fresh)))""") == "(:NEW)"


def test_r11_retry_runs_the_cleanups_between_handler_and_body():
    assert value("""(let ((tries 0))
                      (cpl:with-failure-handling ((low-failure (e) (cpl:retry)))
                        (unwind-protect
                             (when (= (incf tries) 1) (cpl:fail 'low-failure))
                          (note :cleanup)))
                      (events))""") == "(:CLEANUP :CLEANUP)"


def test_r11_a_return_in_a_handler_continues_after_the_form():
    assert value("""(list (cpl:with-failure-handling ((low-failure (e) (return :x)))
                            (cpl:fail 'low-failure))
                          :next)""") == "(:X :NEXT)"


def test_r11_a_failure_signalled_in_a_handler_skips_its_siblings():
    assert value("""(cpl:with-failure-handling ((high-failure (e) (return :outer)))
                      (cpl:with-failure-handling ((low-failure (e) (cpl:fail 'high-failure))
                                                  (high-failure (e) (return :sibling)))
                        (cpl:fail 'low-failure)))""") == ":OUTER"


def test_r11_a_handler_that_falls_off_its_end_declines():
    assert value("""(cpl:with-failure-handling ((low-failure (e) (return (events))))
                      (cpl:with-failure-handling ((low-failure (e) (note :ignoring)))
                        (cpl:fail 'low-failure)))""") == "(:IGNORING)"


def test_r11_a_declined_failure_with_no_outer_handler_escapes():
    assert value("""(cpl:with-failure-handling ((low-failure (e) (note :only-logged)))
                      (cpl:fail 'gripper-failure))""") \
        == "condition COMMON-LISP-USER:GRIPPER-FAILURE"


def test_r11_retry_outside_a_handler_is_an_error():
    assert value("(cpl:retry)") == "condition COMMON-LISP:SIMPLE-ERROR"


# -- R12: retry counters -----------------------------------------------------------------------

def test_r12_do_retry_retries_while_the_counter_lasts_then_the_failure_escapes():
    program = """(let ((runs 0))
                   (handler-case
                       (cpl:with-retry-counters ((n 2))
                         (cpl:with-failure-handling ((low-failure (e) (cpl:do-retry n (cpl:retry))))
                           (incf runs)
                           (cpl:fail 'low-failure)))
                     (low-failure () runs)))"""
    assert value(program) == "3"


def test_r12_an_exhausted_do_retry_returns_nil_and_execution_continues():
    assert value("""(cpl:with-retry-counters ((n 0))
                      (list (cpl:do-retry n :retried) :continued))""") \
        == "(NIL :CONTINUED)"


def test_r12_get_counter_and_reset_counter():
    assert value("""(cpl:with-retry-counters ((n 2))
                      (cpl:do-retry n) (cpl:do-retry n)
                      (list (cpl:get-counter n)
                            (progn (cpl:reset-counter n) (cpl:get-counter n))))""") \
        == "(0 2)"


def test_r12_initial_values_can_be_expressions():
    assert value("""(let ((retries 3))
                      (cpl:with-retry-counters ((r retries)) (cpl:get-counter r)))""") \
        == "3"


def test_r12_a_counter_inside_an_outer_retried_body_is_reinitialised():
    program = """(handler-case
                     (let ((outer 0))
                       (cpl:with-failure-handling ((high-failure (e)
                                                     (when (< outer 2) (cpl:retry))))
                         (incf outer)
                         (cpl:with-retry-counters ((n 1))
                           (cpl:with-failure-handling ((low-failure (e)
                                                         (cpl:do-retry n (note :inner-retry)
                                                           (cpl:retry))
                                                         (cpl:fail 'high-failure)))
                             (cpl:fail 'low-failure)))))
                   (high-failure () (events)))"""
    assert value(program) == "(:INNER-RETRY :INNER-RETRY)"


def test_r12_a_counter_named_by_a_gensym_works_in_macros():
    assert value("""(defmacro counted (&body body)
                      (let ((counter (gensym)))
                        `(cpl:with-retry-counters ((,counter 2))
                           (cpl:do-retry ,counter)
                           (list (cpl:get-counter ,counter) ,@body))))
                    (counted :done)""") == "(1 :DONE)"


def test_r12_do_retry_of_an_unknown_counter_is_an_error_naming_it():
    result = evaluate_source("(cpl:do-retry no-such-counter (cpl:retry))")
    (outcome,) = result.outcomes
    assert outcome.printed == "COMMON-LISP:PROGRAM-ERROR"


# -- R13-R15: tasks ----------------------------------------------------------------------------

def test_r13_a_cram_function_takes_lambda_list_docstring_and_declarations():
    assert value("""(cpl:def-cram-function go-to (place &optional (speed 1) &key (mode :fast))
                      "Drive there." (declare (ignorable mode))
                      (list place speed mode))
                    (go-to :table 2 :mode :slow)""") == "(:TABLE 2 :SLOW)"


def test_r14_a_child_task_does_not_see_its_callers_handlers():
    assert value("""(define-condition news (condition) ())
                    (cpl:def-cram-function child () (signal 'news) :child-done)
                    (handler-bind ((news (lambda (c) (note :caller-saw-it))))
                      (list (child) (events)))""") == "(:CHILD-DONE NIL)"


def test_r14_a_failure_leaving_a_child_unwinds_it_before_the_caller_handles_it():
    assert value("""(cpl:def-cram-function child ()
                      (unwind-protect (cpl:fail 'low-failure) (note :child-cleanup)))
                    (cpl:with-failure-handling ((low-failure (e) (note :caller-handler)
                                                  (return (events))))
                      (child))""") == "(:CHILD-CLEANUP :CALLER-HANDLER)"


def test_r14_the_same_condition_object_reaches_the_caller():
    assert value("""(defvar *sent* nil)
                    (cpl:def-cram-function child ()
                      (setq *sent* (make-condition 'low-failure)) (cpl:fail *sent*))
                    (handler-case (child) (low-failure (c) (eq c *sent*)))""") == "T"


def test_r14_a_plan_failure_signalled_in_a_task_leaves_it_even_with_signal():
    assert value("""(cpl:def-cram-function child () (signal 'low-failure) :not-reached)
                    (handler-case (child) (low-failure () :left-the-task))""") \
        == ":LEFT-THE-TASK"


def test_r14_a_lisp_error_leaving_a_task_escapes_at_once():
    assert value("""(cpl:def-cram-function child () (car 1))
                    (handler-case (child) (error () :caught-by-caller))""") \
        == "condition COMMON-LISP:TYPE-ERROR"


def test_r14_without_debug_on_lisp_errors_the_caller_sees_the_error():
    assert value("""(setq cpl:*debug-on-lisp-errors* nil)
                    (cpl:def-cram-function child () (car 1))
                    (handler-case (child) (type-error () :caught-by-caller))""") \
        == ":CAUGHT-BY-CALLER"


def test_r14_plain_defuns_are_not_tasks():
    assert value("""(defun helper () (signal 'low-failure) :done)
                    (handler-bind ((low-failure (lambda (c) (note :caller-saw-it))))
                      (list (helper) (events)))""") == "(:DONE (:CALLER-SAW-IT))"


# -- R16: top level ----------------------------------------------------------------------------

def test_r16_a_plan_failure_leaving_top_level_is_a_top_level_failure():
    assert value("(cpl:top-level (cpl:fail 'high-failure))") \
        == "condition COMMON-LISP-USER:HIGH-FAILURE"


def test_r16_a_top_level_cram_function_returns_its_value():
    assert value("""(cpl:def-top-level-cram-function main () :ok) (main)""") == ":OK"


# -- R17: composition --------------------------------------------------------------------------

def test_r17_seq_is_progn():
    assert value("(cpl:seq (note 1) (note 2) (events))") == "(1 2)"


def test_r17_par_fails_with_any_one_of_its_childrens_failures():
    assert outcomes("(cpl:par (cpl:fail 'gripper-failure) (cpl:fail 'nav-failure) :ok)") == [
        "condition COMMON-LISP-USER:GRIPPER-FAILURE", "condition COMMON-LISP-USER:NAV-FAILURE"]


def test_r17_par_succeeds_with_the_first_forms_value():
    assert value("(cpl:par :first :second)") == ":FIRST"


def test_r17_pursue_ends_with_whichever_child_ends_first():
    assert outcomes("(cpl:pursue :a (cpl:fail 'low-failure))") == [
        ":A", "condition COMMON-LISP-USER:LOW-FAILURE"]


def test_r17_try_in_order_returns_the_first_success():
    assert value("(cpl:try-in-order (cpl:fail 'low-failure) (note :second) (note :third))") \
        == ":SECOND"


def test_r17_try_in_order_signals_a_composite_failure_when_all_fail():
    assert value("""(handler-case (cpl:try-in-order (cpl:fail 'low-failure)
                                                  (cpl:fail 'high-failure))
                      (cpl:composite-failure (c)
                        (mapcar #'type-of (cpl:composite-failures c))))""") \
        == "(LOW-FAILURE HIGH-FAILURE)"


def test_r17_try_all_succeeds_if_one_child_does():
    assert value("(cpl:try-all (cpl:fail 'low-failure) :fine)") == ":FINE"


def test_r17_with_tags_runs_tagged_bodies_as_is():
    assert value("(cpl:with-tags (:tag grasp (note :grasping)) (events))") == "(:GRASPING)"


def test_r17_sleep_returns_nil():
    assert value("(cpl:sleep 5)") == "NIL"


@pytest.mark.parametrize("form", ["(cpl:with-failure-handling (foo) 1)",
                                  "(cpl:with-failure-handling ((low-failure)) 1)"])
def test_a_malformed_failure_handling_clause_is_an_error_naming_the_form(form):
    result = evaluate_source(form, filename="plan.lisp")
    (outcome,) = result.outcomes
    assert outcome.printed == "COMMON-LISP:PROGRAM-ERROR"
    report = outcome.result.condition.slots
    assert any("WITH-FAILURE-HANDLING" in str(v) and "plan.lisp:1:0" in str(v)
               for v in report.values())
