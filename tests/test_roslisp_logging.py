"""roslisp's logging macros (ros-info, ros-warn, ...): checked as FORMAT reads them, not printed."""

from __future__ import annotations

from cram_sfi.explorer import evaluate_source


def only_outcome(source: str):
    [outcome] = evaluate_source(source).outcomes
    return outcome


def test_a_log_message_returns_nil():
    assert only_outcome('(roslisp:ros-warn (fd search) "Failed: ~a" 1)').printed == "NIL"


def test_a_log_message_is_not_written_to_the_program_output():
    outcome = only_outcome('(progn (roslisp:ros-info (fd) "hello ~a" :there) :done)')
    assert outcome.printed == ":DONE"
    assert outcome.result.state.output is None


def test_a_log_message_missing_an_argument_is_an_error_as_format_would_signal():
    outcome = only_outcome('(roslisp:ros-error (fd) "~a and ~a" 1)')
    assert (outcome.kind, outcome.printed) == ("condition", "COMMON-LISP:ERROR")


def test_a_log_message_with_an_unknown_directive_is_an_error():
    outcome = only_outcome('(roslisp:ros-debug (fd) "~q" 1)')
    assert (outcome.kind, outcome.printed) == ("condition", "COMMON-LISP:ERROR")


def test_a_log_message_whose_control_is_not_a_string_is_a_type_error():
    outcome = only_outcome("(roslisp:ros-fatal (fd) 3)")
    assert (outcome.kind, outcome.printed) == ("condition", "COMMON-LISP:TYPE-ERROR")


def test_a_log_message_takes_symbolic_arguments_without_forking():
    outcome = only_outcome('(roslisp:ros-info (fd) "at ~a, ~s" (sfi:sym-value "pose") '
                           '(sfi:sym-int "n"))')
    assert outcome.printed == "NIL"


def test_the_arguments_of_a_log_message_are_evaluated():
    source = """(let ((n 0))
                  (roslisp:ros-info (fd) "~a" (incf n))
                  n)"""
    assert only_outcome(source).printed == "1"
