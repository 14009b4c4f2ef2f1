"""SBCL's own packages where only the worst case can answer (threads, timing, the host) and
where the machine refuses (foreign memory); what SBCL can run is in
tests/conformance/cases/sbcl_packages.lisp. And the real tree's alexandria, which names
SB-INT:SIMPLE-READER-ERROR, loads."""

from __future__ import annotations

from cram_sfi.explorer import Session, evaluate_source
from cram_sfi.loader.substitutes import ALWAYS, substitution_of
from cram_sfi.loader.systems import system_search
from cram_tree import cram_root


def outcomes(source: str) -> list[tuple[str, str]]:
    return [(o.kind, o.printed) for o in evaluate_source(source).outcomes]


def test_with_timeout_returns_the_body_or_signals_timeout():
    assert outcomes("(sb-ext:with-timeout 1 :done)") == [
        ("value", ":DONE"), ("condition", "SB-EXT:TIMEOUT")]


def test_a_timeout_can_be_continued_into_the_body():
    source = """(handler-bind ((sb-ext:timeout #'continue))
                  (sb-ext:with-timeout 1 :done))"""
    assert outcomes(source) == [("value", ":DONE")]


def test_condition_wait_with_a_timeout_may_time_out():
    source = """(let ((m (sb-thread:make-mutex)))
                  (sb-thread:with-mutex (m)
                    (sb-thread:condition-wait (sb-thread:make-waitqueue) m :timeout 1)))"""
    assert outcomes(source) == [("value", "T"), ("value", "NIL")]


def test_condition_wait_without_a_timeout_wakes_at_once():
    source = """(let ((m (sb-thread:make-mutex)))
                  (sb-thread:with-mutex (m)
                    (sb-thread:condition-wait (sb-thread:make-waitqueue) m)))"""
    assert outcomes(source) == [("value", "T")]


def test_a_wait_inside_a_deadline_may_signal_deadline_timeout():
    source = """(let ((m (sb-thread:make-mutex)))
                  (sb-sys:with-deadline (:seconds 2)
                    (sb-thread:with-mutex (m)
                      (sb-thread:condition-wait (sb-thread:make-waitqueue) m))))"""
    assert outcomes(source) == [("value", "T"), ("condition", "SB-SYS:DEADLINE-TIMEOUT")]


def test_a_passed_deadline_can_be_deferred():
    source = """(handler-bind ((sb-sys:deadline-timeout
                                 (lambda (c) (sb-sys:defer-deadline 1 c))))
                  (sb-sys:with-deadline (:seconds 2)
                    (sb-concurrency:receive-message (sb-concurrency:make-mailbox)
                                                    :timeout 1)))"""
    assert outcomes(source) == [("value", "NIL")]


def test_a_thread_runs_its_function_when_it_is_made():
    source = """(let ((x 0))
                  (sb-thread:make-thread (lambda () (setq x 1)))
                  x)"""
    assert outcomes(source) == [("value", "1")]


def test_a_made_thread_is_finished():
    source = """(let ((thread (sb-thread:make-thread (lambda () 1))))
                  (list (sb-thread:thread-alive-p thread)
                        (length (sb-thread:list-all-threads))))"""
    assert outcomes(source) == [("value", "(NIL 1)")]


def test_an_error_in_a_thread_escapes_past_its_makers_handlers():
    source = """(handler-case (sb-thread:make-thread (lambda () (error "boom")))
                  (error () :caught))"""
    assert outcomes(source) == [("condition", "COMMON-LISP:SIMPLE-ERROR")]


def test_a_thread_waiting_for_its_makers_mutex_is_incomplete():
    source = """(let ((m (sb-thread:make-mutex)))
                  (sb-thread:with-mutex (m)
                    (sb-thread:make-thread (lambda () (sb-thread:with-mutex (m) 1)))))"""
    result = evaluate_source(source)
    assert not result.complete
    assert "GRAB-MUTEX waits for a mutex another thread holds" in result.incomplete_reasons[0]


def test_receiving_from_an_empty_mailbox_without_a_timeout_is_incomplete():
    result = evaluate_source("(sb-concurrency:receive-message (sb-concurrency:make-mailbox))")
    assert not result.complete
    assert "waits for a message no thread can send" in result.incomplete_reasons[0]


def test_a_scheduled_timer_runs_its_function():
    source = """(let ((x 0))
                  (sb-ext:schedule-timer (sb-ext:make-timer (lambda () (incf x))) 10)
                  x)"""
    assert outcomes(source) == [("value", "1")]


def test_get_time_of_day_is_any_time_of_day():
    source = """(multiple-value-bind (seconds microseconds) (sb-ext:get-time-of-day)
                  (list (if (<= 0 seconds) t nil) (if (<= 0 microseconds 999999) t nil)
                        (if (> seconds 1000) :late :early)))"""
    assert outcomes(source) == [("value", "(T T :LATE)"), ("value", "(T T :EARLY)")]


def test_dynamic_usage_is_any_non_negative_number_of_bytes():
    source = "(if (zerop (sb-kernel:dynamic-usage)) :none :some)"
    assert sorted(outcomes(source)) == [("value", ":NONE"), ("value", ":SOME")]


def test_foreign_memory_is_an_unsupported_construct_at_its_call():
    result = evaluate_source("(list 1\n (sb-sys:sap-ref-8 (sb-alien:alien-sap 0) 0))",
                             filename="sap.lisp")
    assert not result.complete
    assert result.incomplete_reasons[0].startswith(
        "unsupported construct SB-ALIEN:ALIEN-SAP at sap.lisp:2:")


def test_with_alien_is_an_unsupported_construct():
    result = evaluate_source("(sb-alien:with-alien ((p (array (sb-alien:unsigned 8) 2))) p)",
                             filename="alien.lisp")
    assert result.incomplete_reasons[0].startswith(
        "unsupported construct SB-ALIEN:WITH-ALIEN at alien.lisp:1:0")


def test_sbcl_contrib_modules_are_substituted():
    for module in ("sb-concurrency", "sb-queue", "sb-introspect", "sb-rotate-byte",
                   "sb-posix", "sb-cltl2"):
        assert substitution_of(module) is ALWAYS, module


def test_alexandria_of_the_real_tree_loads():
    root = cram_root()
    loaded = Session().load([], systems=system_search([str(root)], ["alexandria"]))
    errors = [d.message for d in loaded.diagnostics if d.severity == "error"]
    assert errors == []
