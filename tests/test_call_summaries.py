"""Summaries of calls (explorer/summaries.py): a call of a summarised function whose inputs
equal an earlier call's that ran closed is replayed; replaying changes how much is run, never
what comes out. Calls that fork, signal or change what existed before them are always run."""

from __future__ import annotations

from dataclasses import replace

import pytest

from cram_sfi.explorer import DEFAULT_LIMITS, Session, evaluate_in_session
from cram_sfi.lisp.data import cl_symbol

DEFINITIONS = """
(defvar *calls* 0)
(defun costly (x) (let ((n 0)) (dotimes (i 200) (incf n)) (list :made x n (list x))))
(defun forking (x) (if (sfi:sym-bool) (list :yes x) (list :no x)))
(defun counting (x) (incf *calls*) (list x *calls*))
(defun signalling (x) (signal 'simple-condition) (list x))
(defun in-a-cell (x) (let ((cell x)) (lambda () (incf cell))))
(defun in-a-table (x) (let ((table (make-hash-table))) (setf (gethash :key table) x) table))
"""


def session_with(summaries: bool) -> Session:
    session = Session(replace(DEFAULT_LIMITS, summaries=summaries))
    session.load_text(DEFINITIONS, "<definitions>")
    for name in ("COSTLY", "FORKING", "COUNTING", "SIGNALLING", "IN-A-CELL", "IN-A-TABLE"):
        session.image.summarise(session.registry.cl_user.intern(name))
    return session


def outcomes(expression: str, summaries: bool = True) -> tuple[list[str], object]:
    result = evaluate_in_session(session_with(summaries), expression)
    assert result.complete, result.incomplete_reasons
    return sorted(outcome.printed for outcome in result.outcomes), result.exploration


@pytest.mark.parametrize("expression", [
    "(list (costly 1) (costly 1))",
    "(let ((a (list 1 2))) (let ((r (costly a))) (list (eq (second r) a) (eq (fourth r) a))))",
    "(list (costly 1) (costly 2) (costly 1))",
    "(list (forking 1) (forking 1))",
    "(list (counting 1) (counting 1))",
    "(handler-bind ((simple-condition (lambda (c) (incf *calls*)))) "
    "(list (signalling 1) (signalling 1) *calls*))",
    "(list (funcall (in-a-cell 1)) (funcall (in-a-cell 1)))",
    "(let ((f (in-a-table 1)) (g (in-a-table 1))) (setf (gethash :key f) 2) "
    "(list (gethash :key f) (gethash :key g)))",
    "(let ((x (sfi:sym-int \"x\"))) (list (costly x) (costly x)))",
])
def test_replaying_changes_no_outcome(expression):
    assert outcomes(expression, summaries=True)[0] == outcomes(expression, summaries=False)[0]


def test_an_equal_closed_call_is_replayed():
    found, exploration = outcomes("(list (costly 1) (costly 1) (costly 2))")
    assert found == ["((:MADE 1 200 (1)) (:MADE 1 200 (1)) (:MADE 2 200 (2)))"]
    assert exploration.summaries_replayed == 1
    _, unsummarised = outcomes("(list (costly 1) (costly 1) (costly 2))", summaries=False)
    assert exploration.steps < unsummarised.steps


def test_a_replayed_value_holds_the_arguments_themselves():
    found, exploration = outcomes(
        "(let* ((a (list 1)) (b (list 1)) (r (costly a)) (s (costly b))) "
        "(list (eq (second r) a) (eq (second s) b) (eq (second s) a)))")
    assert exploration.summaries_replayed == 1
    assert found == ["(T T NIL)"]


@pytest.mark.parametrize("call", ["(forking 1)", "(counting 1)", "(signalling 1)"])
def test_calls_that_fork_signal_or_change_state_are_run(call):
    _, exploration = outcomes(f"(list {call} {call})")
    assert exploration.summaries_replayed == 0


def test_a_cell_made_by_the_call_is_made_again():
    found, exploration = outcomes(
        "(let ((f (in-a-table 1)) (g (in-a-table 1))) "
        "(setf (gethash :key f) 2) (list (eq f g) (gethash :key f) (gethash :key g)))")
    assert exploration.summaries_replayed == 1
    assert found == ["(NIL 2 1)"]


def test_a_closure_over_the_calls_own_block_is_not_replayed():
    # its RETURN-FROM names a frame of that call
    _, exploration = outcomes("(list (funcall (in-a-cell 1)) (funcall (in-a-cell 1)))")
    assert exploration.summaries_replayed == 0


def test_the_default_model_summarises_the_groundings():
    session = Session()
    grounder = session.image.functions[session.image.symbol_for(
        "SFI-IMPL:NTH-ACTION-GROUNDING")]
    assert grounder.info.summarised
    assert not session.image.functions[cl_symbol("MAPCAR")].info.summarised
