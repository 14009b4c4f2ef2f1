"""Findings and witnesses: the handler list of a re-signalled failure, witnesses that do not depend
on the cache, loops that never end, values as Lisp prints them, condition messages, and limits
that bound the reporting too."""

from __future__ import annotations

import re
import tempfile
import time
from pathlib import Path

import pytest

from cram_sfi.explorer import evaluate_source
from cram_sfi.explorer.check import CheckOptions, check

PLANS = """
(defpackage :witnessing (:use :cl))
(in-package :witnessing)
(define-condition f4 (cpl:simple-plan-failure) ())
(cpl:def-cram-function go-there () (exe:perform (desig:a motion (type going))))
(cpl:def-cram-function look-around () (exe:perform (desig:a motion (type looking))))

(cpl:def-cram-function resignal ()
  (cpl:with-failure-handling ((cpl:plan-failure (e) (cpl:fail e)))
    (go-there)))

(cpl:def-cram-function decline ()
  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) nil))
    (go-there)))

(cpl:def-cram-function translate ()
  (cpl:with-failure-handling ((common-fail:navigation-goal-not-reached (e) (declare (ignore e)) nil)
                              (cpl:plan-failure (e) (declare (ignore e)) (cpl:fail 'f4)))
    (go-there)
    (look-around)))

(cpl:def-cram-function wait-for-x ()
  (loop (when (= (sfi:sym-int "x") 1) (return :done))))

(cpl:def-cram-function spin ()
  (loop))

(cpl:def-cram-function count-up ()
  (let ((i 0)) (loop (incf i))))

(cpl:def-cram-function go-until-there ()
  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (cpl:retry)))
    (go-there)))

(cpl:def-cram-function fail-with-a-message ()
  (cpl:fail "action ~a failed" 3))

(cpl:def-cram-function fail-on-the-left (side)
  (when (eq side :left)
    (cpl:fail 'f4)))

(cpl:def-cram-function fail-on-something (thing)
  (when thing
    (cpl:fail 'f4)))

(cpl:def-cram-function retry-until-three ()
  (cpl:with-failure-handling ((f4 (e) (declare (ignore e)) (cpl:retry)))
    (when (= (sfi:sym-int "round") 3)
      (cpl:fail 'f4))))

(cpl:def-cram-function fail-when-late ()
  (when (> (sb-ext:get-time-of-day) 5)
    (cpl:fail 'f4)))

(cpl:def-cram-function fail-on-three ()
  (when (= (sfi:sym-int "tries") 3)
    (cpl:fail 'f4)))
"""


def plan_report(plan: str, **options) -> dict:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plans.lisp"
        path.write_text(PLANS)
        document, _warnings = check(CheckOptions(paths=[str(path)], plans=[plan], **options))
    (report,) = document["plans"]
    return report


def location(place: dict | None) -> tuple | None:
    return (place["line"], place["column"]) if place else None


def witness_texts(finding: dict) -> list[str]:
    return [step["text"] for step in finding["witness"]]


def source_position(text: str) -> tuple[int, int]:
    """(line, column) of the first occurrence of `text` in PLANS, as reports count them."""
    offset = PLANS.index(text)
    line = PLANS.count("\n", 0, offset) + 1
    return line, offset - (PLANS.rfind("\n", 0, offset) + 1)


# -- handlers that re-signal ----------------------------------------------------------------------

def test_a_handler_that_re_signals_its_condition_is_not_among_the_handlers_it_passed():
    report = plan_report("resignal")
    assert report["findings"]
    assert all(finding["handlers"] == [] for finding in report["findings"])


def test_a_handler_that_re_signals_its_condition_is_said_to_re_signal_it():
    finding = plan_report("resignal")["findings"][0]
    texts = witness_texts(finding)
    assert f"the handler re-signals {finding['failure']}" in texts
    assert "the handler returns" not in texts


def test_a_handler_that_declines_is_among_the_handlers_it_passed():
    for finding in plan_report("decline")["findings"]:
        assert [location(h) for h in finding["handlers"]] == \
            [source_position("(cpl:plan-failure (e) (declare (ignore e)) nil)")]


# -- witnesses that do not depend on the cache ----------------------------------------------------

def steps(finding: dict) -> list[tuple]:
    """A witness without the file names (each report is of a file of its own)."""
    return [(step["step"], step["text"], location(step["location"]))
            for step in finding["witness"]]


def test_the_witness_is_the_same_with_and_without_the_cache():
    cached, uncached = plan_report("translate"), plan_report("translate", cache=False)
    assert [steps(f) for f in cached["findings"]] == [steps(f) for f in uncached["findings"]]
    assert [f["paths"] for f in cached["findings"]] == [f["paths"] for f in uncached["findings"]]


def test_the_witness_is_the_path_with_fewest_steps():
    (finding,) = plan_report("translate")["findings"]
    # the first perform failing with a failure the first clause does not take: 5 steps; the
    # first succeeding and the second failing takes one more
    assert witness_texts(finding)[0].startswith("perform motion going fails with")
    assert len(finding["witness"]) == 5


def test_of_the_shortest_witnesses_the_first_in_outcome_order_is_chosen():
    (finding,) = plan_report("translate", search="bfs")["findings"]
    # going's failures in the model's order: goal-not-reached is taken by the first clause
    # (declined, then the second translates it: longer), pose-unreachable is the first of the
    # shortest
    assert witness_texts(finding)[0] == \
        "perform motion going fails with COMMON-FAIL:NAVIGATION-POSE-UNREACHABLE"


# -- loops ----------------------------------------------------------------------------------------

def test_a_plain_loop_that_can_run_forever_is_a_non_termination_at_the_loop():
    report = plan_report("wait-for-x")
    (finding,) = report["findings"]
    assert finding["kind"] == "non-termination"
    assert finding["failure"] is None
    assert location(finding["origin"]) == source_position('(loop (when (= (sfi:sym-int "x")')
    assert report["verdict"] == "non-terminating"


def test_a_cycles_witness_is_one_round_with_the_values_the_worst_case_chose():
    (finding,) = plan_report("wait-for-x")["findings"]
    (step,) = witness_texts(finding)
    assert re.fullmatch(r'sfi:sym-int "x" returns -?\d+', step) and not step.endswith(" 1")
    assert finding["repeats_from"] == 0


def test_an_unbounded_retrys_witness_is_one_round():
    retry = next(f for f in plan_report("go-until-there")["findings"]
                 if f["kind"] == "unbounded-retry")
    assert retry["repeats_from"] == 0
    assert witness_texts(retry)[-1] == "the handler retries"
    assert witness_texts(retry).count("the handler retries") == 1


def test_a_loop_without_forks_that_comes_back_to_its_state_is_a_non_termination():
    (finding,) = plan_report("spin")["findings"]
    assert finding["kind"] == "non-termination"
    assert location(finding["origin"]) == source_position("(loop))")


def test_an_unbounded_retry_names_the_failure_and_the_retry_form():
    findings = plan_report("go-until-there")["findings"]
    retries = [f for f in findings if f["kind"] == "unbounded-retry"]
    assert retries
    assert {location(f["origin"]) for f in retries} == {source_position("(cpl:retry)")}
    assert all(f["failure"].startswith("COMMON-FAIL:NAVIGATION-") for f in retries)
    assert all(f["repeats_from"] is not None for f in retries)


def test_a_plan_that_only_retries_forever_is_non_terminating_not_escaping():
    report = plan_report("retry-until-three")
    assert [f["kind"] for f in report["findings"]] == ["unbounded-retry"]
    assert report["verdict"] == "non-terminating"


def test_an_unbounded_retry_in_eval_makes_the_evaluation_incomplete_with_its_reason():
    result = evaluate_source("""
        (cpl:def-cram-function again ()
          (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e)) (cpl:retry)))
            (cpl:fail "again")))
        (again)""")
    assert not result.complete
    assert [o.kind for o in result.outcomes] == ["incomplete"]
    assert result.outcomes[0].printed and result.outcomes[0].printed in result.incomplete_reasons


# -- limits ---------------------------------------------------------------------------------------

def test_a_long_path_that_never_forks_stops_at_the_time_limit():
    report = plan_report("count-up", cache=False, time_limit=0.5)
    assert report["verdict"] == "incomplete"
    assert report["incomplete_reasons"] == ["time limit reached (0.5 s)"]


def test_the_time_limit_bounds_the_whole_run_of_several_plans():
    # Three plans that each run until the clock stops them: the limit is the run's, shared
    # among them (each plan taking the whole limit ran three times as long).
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plans.lisp"
        path.write_text(PLANS.replace("(cpl:def-cram-function count-up ()", """
            (cpl:def-cram-function count-down () (let ((i 0)) (loop (decf i))))
            (cpl:def-cram-function count-by-two () (let ((i 0)) (loop (incf i 2))))
            (cpl:def-cram-function count-up ()"""))
        started = time.monotonic()
        document, _warnings = check(CheckOptions(
            paths=[str(path)], plans=["count-up", "count-down", "count-by-two"], cache=False,
            time_limit=3))
        elapsed = time.monotonic() - started
    assert [plan["incomplete_reasons"] for plan in document["plans"]] == \
        [["time limit reached (3 s)"]] * 3
    assert elapsed < 3 + 3  # cram-sfi's prelude loads before the clock starts


def test_witnesses_not_built_by_the_time_limit_are_counted_in_the_reasons(monkeypatch):
    from cram_sfi.explorer import search

    def already_late(self, initial, stop_at_first, started):
        exploration = original(self, initial, stop_at_first, started)
        exploration.deadline = time.monotonic() - 1
        return exploration

    original = search.Explorer._explore
    monkeypatch.setattr(search.Explorer, "_explore", already_late)
    report = plan_report("decline", time_limit=60)
    assert report["findings"] and all(f["witness"] == [] for f in report["findings"])
    assert f"reporting stopped at the time limit: {len(report['findings'])} of " \
           f"{len(report['findings'])} witnesses not built" in report["incomplete_reasons"]


# -- values and messages --------------------------------------------------------------------------

def test_an_argument_compared_with_a_keyword_is_shown_as_that_keyword():
    (finding,) = plan_report("fail-on-the-left")["findings"]
    assert finding["arguments"] == {"SIDE": ":LEFT"}


def test_an_opaque_argument_is_shown_as_a_lisp_user_reads_it():
    (finding,) = plan_report("fail-on-something")["findings"]
    assert finding["arguments"] == {"THING": "a non-NIL value"}


@pytest.mark.parametrize("plan", ["fail-on-the-left", "fail-on-something", "translate"])
def test_no_report_shows_the_solvers_names_of_values(plan):
    report = plan_report(plan)
    texts = [str(f["arguments"]) for f in report["findings"]]
    texts += [text for f in report["findings"] for text in witness_texts(f)]
    assert not any("!val!" in text or "LispObject" in text for text in texts)


def test_a_value_the_plan_asks_the_worst_case_for_is_a_witness_step_with_its_value():
    (finding,) = plan_report("fail-on-three")["findings"]
    assert witness_texts(finding)[0] == 'sfi:sym-int "tries" returns 3'
    assert location(finding["witness"][0]["location"]) == source_position('(sfi:sym-int "tries")')


def test_values_cram_sfis_own_code_asks_for_are_no_witness_steps():
    (finding,) = plan_report("fail-when-late")["findings"]
    assert witness_texts(finding) == ["WITNESSING:F4 is signalled"]


def test_the_witness_shows_a_conditions_message():
    (finding,) = plan_report("fail-with-a-message")["findings"]
    assert 'CPL:SIMPLE-PLAN-FAILURE is signalled ("action 3 failed")' in witness_texts(finding)
