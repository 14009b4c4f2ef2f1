"""The conformance cases of CPL.md, section 7: one small plan each, under cram-sfi.

Each plan logs events; its value is ``(:value <value> <log>)``, or ``(:failure <class>
<log>)`` when a plan failure escapes it. The expected outcomes follow from CPL.md; when
sbcl is on PATH, the same plans also run under our SBCL shim (tests/cpl_shim), which must
give the same outcomes.
"""

from __future__ import annotations

import pytest

from cpl_shim.harness import explain, run_cram_sfi, run_sbcl, sbcl_path

PRELUDE = """\
(define-condition manipulation-low-level-failure (cpl:simple-plan-failure) ())
(define-condition gripper-low-level-failure (manipulation-low-level-failure) ())
(define-condition high-level-failure (cpl:simple-plan-failure) ())

(defparameter *log* '())

(defun log-event (x)
  (push x *log*)
  nil)

(defun failure-name (c)
  (typecase c
    (gripper-low-level-failure 'gripper-low-level-failure)
    (manipulation-low-level-failure 'manipulation-low-level-failure)
    (high-level-failure 'high-level-failure)
    (t 'other)))
"""


def program(plan: str, definitions: str = "") -> str:
    return f"""{PRELUDE}{definitions}
(defun plan (){plan})

(handler-case (list :value (plan) (reverse *log*))
  (cpl:plan-failure (c) (list :failure (failure-name c) (reverse *log*))))
"""


CHILD_WITH_CLEANUP = """
(cpl:def-cram-function child ()
  (unwind-protect (progn (log-event :child) (cpl:fail 'gripper-low-level-failure))
    (log-event :child-cleanup)))
"""

CHILD_FAILING_IN_CLEANUP = """
(cpl:def-cram-function child ()
  (unwind-protect (progn (log-event :child) (cpl:fail 'gripper-low-level-failure))
    (log-event :cleanup)
    (cpl:fail 'high-level-failure)))
"""

CASES = {
    "declining-inner-clause": (program("""
  (cpl:with-failure-handling ((manipulation-low-level-failure (e)
                                (log-event :outer)
                                (return :outer-handled)))
    (cpl:with-failure-handling ((manipulation-low-level-failure (e) (log-event :inner)))
      (log-event :body)
      (cpl:fail 'gripper-low-level-failure)
      (log-event :not-reached)))"""),
        "value: (:VALUE :OUTER-HANDLED (:BODY :INNER :OUTER))"),
    "declining-clause-then-next-clause": (program("""
  (cpl:with-failure-handling ((gripper-low-level-failure (e) (log-event :gripper-clause))
                              (manipulation-low-level-failure (e)
                                (log-event :manipulation-clause)
                                (return :second)))
    (cpl:fail 'gripper-low-level-failure))"""),
        "value: (:VALUE :SECOND (:GRIPPER-CLAUSE :MANIPULATION-CLAUSE))"),
    "declining-or-clause-runs-twice": (program("""
  (cpl:with-failure-handling ((gripper-low-level-failure (e) (log-event :outer) (return :outer)))
    (cpl:with-failure-handling (((or gripper-low-level-failure manipulation-low-level-failure) (e)
                                  (log-event :or-clause)))
      (cpl:fail 'gripper-low-level-failure)))"""),
        "value: (:VALUE :OUTER (:OR-CLAUSE :OR-CLAUSE :OUTER))"),
    "handler-failure-skips-siblings": (program("""
  (cpl:with-failure-handling ((high-level-failure (e) (log-event :outer-high) (return :outer)))
    (cpl:with-failure-handling ((high-level-failure (e)
                                  (log-event :sibling-before)
                                  (return :before))
                                (gripper-low-level-failure (e)
                                  (log-event :gripper-clause)
                                  (cpl:fail 'high-level-failure))
                                (high-level-failure (e) (log-event :sibling-after) (return :after)))
      (cpl:fail 'gripper-low-level-failure)))"""),
        "value: (:VALUE :OUTER (:GRIPPER-CLAUSE :OUTER-HIGH))"),
    "retry-counter-exhausted": (program("""
  (cpl:with-retry-counters ((n 2))
    (cpl:with-failure-handling ((gripper-low-level-failure (e)
                                  (log-event (list :handler (cpl:get-counter n)))
                                  (cpl:do-retry n (cpl:retry))))
      (log-event :body)
      (cpl:fail 'gripper-low-level-failure)))"""),
        "value: (:FAILURE GRIPPER-LOW-LEVEL-FAILURE"
        " (:BODY (:HANDLER 2) :BODY (:HANDLER 1) :BODY (:HANDLER 0)))"),
    "child-cleanup-before-parent-handler": (program("""
  (cpl:with-failure-handling ((gripper-low-level-failure (e)
                                (log-event :parent-handler)
                                (return :handled)))
    (child))""", CHILD_WITH_CLEANUP),
        "value: (:VALUE :HANDLED (:CHILD :CHILD-CLEANUP :PARENT-HANDLER))"),
    "designator-error-escapes-plan-failure-clause": (program("""
  (cpl:with-failure-handling ((cpl:plan-failure (e) (log-event :caught) (return :caught)))
    (error 'desig:designator-error :format-control "no solution" :format-arguments '()))"""),
        "condition: CRAM-DESIGNATORS:DESIGNATOR-ERROR"),
    "return-in-handler-continues-after-form": (program("""
  (list (cpl:with-failure-handling ((gripper-low-level-failure (e)
                                      (log-event :handler)
                                      (return :x)))
          (cpl:fail 'gripper-low-level-failure)
          (log-event :not-reached))
        (progn (log-event :after) :after))"""),
        "value: (:VALUE (:X :AFTER) (:HANDLER :AFTER))"),
    "fail-with-undeclared-initargs": (program("""
  (cpl:with-failure-handling ((gripper-low-level-failure (e)
                                (log-event (failure-name e))
                                (return :accepted)))
    (cpl:fail 'gripper-low-level-failure :description "no such slot" :object 42))"""),
        "value: (:VALUE :ACCEPTED (GRIPPER-LOW-LEVEL-FAILURE))"),
    "cleanup-failure-replaces-propagating-failure": (program("""
  (cpl:with-failure-handling (((or gripper-low-level-failure high-level-failure) (e)
                                (log-event (failure-name e))
                                (return :handled)))
    (child))""", CHILD_FAILING_IN_CLEANUP),
        "value: (:VALUE :HANDLED (:CHILD :CLEANUP HIGH-LEVEL-FAILURE))"),
}


def check(name: str) -> None:
    source, expected = CASES[name]
    outcome = run_cram_sfi(source, f"<cpl-conformance:{name}>")
    if outcome != expected:
        pytest.fail(f"{name}: cram-sfi disagrees with CPL.md\n"
                    + explain(source, expected, outcome, ("CPL.md", "cram-sfi")), pytrace=False)


# Case 1
def test_inner_clause_that_only_logs_lets_the_outer_form_handle_the_failure():
    check("declining-inner-clause")


# Case 2
def test_declining_clause_passes_the_failure_to_the_next_matching_clause():
    check("declining-clause-then-next-clause")


# Case 3
def test_declining_or_clause_runs_once_per_matching_type_then_outer_handler():
    check("declining-or-clause-runs-twice")


# Case 4
def test_failure_signalled_by_a_handler_skips_sibling_clauses():
    check("handler-failure-skips-siblings")


# Case 5
def test_retry_counter_of_two_runs_the_body_three_times_then_the_failure_escapes():
    check("retry-counter-exhausted")


# Case 6
def test_child_task_cleanup_runs_before_the_parent_handler():
    check("child-cleanup-before-parent-handler")


# Case 7
def test_designator_error_is_not_caught_by_a_plan_failure_clause():
    check("designator-error-escapes-plan-failure-clause")


# Case 8
def test_return_in_a_handler_exits_the_form_and_code_after_it_runs():
    check("return-in-handler-continues-after-form")


# Case 9
def test_fail_accepts_initargs_the_class_does_not_declare():
    check("fail-with-undeclared-initargs")


# Case 10
def test_failure_raised_in_a_cleanup_replaces_the_propagating_failure():
    check("cleanup-failure-replaces-propagating-failure")


@pytest.fixture(scope="module")
def sbcl_outcomes() -> dict[str, str]:
    if not sbcl_path():
        pytest.skip("sbcl is not on PATH: the shim cannot be checked against CPL.md")
    return run_sbcl({name: source for name, (source, _) in CASES.items()})


@pytest.mark.parametrize("name", CASES)
def test_sbcl_shim_gives_the_expected_outcome(name, sbcl_outcomes):
    source, expected = CASES[name]
    if sbcl_outcomes[name] != expected:
        pytest.fail(f"{name}: the SBCL shim disagrees with CPL.md\n"
                    + explain(source, expected, sbcl_outcomes[name], ("CPL.md", "SBCL shim")),
                    pytrace=False)
