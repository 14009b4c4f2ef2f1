"""Witness steps show what the worst case returned on the witness path: the value from one
solver model of that path ("returns 7", "returns T", "returns a non-NIL value (RESULT!1)"),
or "any value" where the path does not depend on it, instead of the symbolic value's name."""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import pytest

from cram_sfi.explorer.check import CheckOptions, check

MODEL = """
[functions."tidy:free-slots"]
reasoning = true
result = "int"
min = 0
max = 10

[functions."tidy:blocked-p"]
reasoning = true
result = "bool"

[functions."tidy:find-tray"]
reasoning = true
"""

PLANS = """
(defpackage :tidy (:use :cl) (:export #:free-slots #:blocked-p #:find-tray))
(in-package :tidy)
(defun free-slots () 0)
(defun blocked-p () nil)
(defun find-tray () nil)

(cpl:def-cram-function count-slots ()
  (when (> (free-slots) 6)
    (cpl:fail 'common-fail:object-unfetchable)))

(cpl:def-cram-function check-blocked ()
  (when (blocked-p)
    (cpl:fail 'common-fail:object-unfetchable)))

(cpl:def-cram-function fetch-tray ()
  (unless (find-tray)
    (cpl:fail 'common-fail:object-nowhere-to-be-found)))

(cpl:def-cram-function ignore-tray ()
  (find-tray)
  (cpl:fail 'common-fail:object-unfetchable))

(cpl:def-cram-function use-tray ()
  (when (find-tray)
    (cpl:fail 'common-fail:object-unfetchable)))
"""


def witness_of(plan: str) -> list[str]:
    """The texts of the inject steps of the plan's only finding."""
    with tempfile.TemporaryDirectory() as directory:
        (Path(directory) / "tidy.lisp").write_text(PLANS)
        (Path(directory) / "cram-sfi.toml").write_text(MODEL)
        document, _warnings = check(CheckOptions(paths=[directory], plans=[plan]))
    [report] = document["plans"]
    [finding] = report["findings"]
    return [step["text"] for step in finding["witness"] if step["step"] == "inject"]


@pytest.mark.parametrize("plan, expected", [
    ("count-slots", r"tidy:free-slots returns (7|8|9|10)"),
    ("check-blocked", r"tidy:blocked-p returns T"),
    ("fetch-tray", r"tidy:find-tray returns NIL"),
])
def test_a_returned_value_the_path_depends_on_is_shown_as_on_the_witness_path(plan, expected):
    [step] = witness_of(plan)
    assert re.fullmatch(expected, step), step


def test_a_returned_value_the_path_does_not_depend_on_is_any_value():
    [step] = witness_of("ignore-tray")
    assert step.startswith("tidy:find-tray returns any value (RESULT!")


def test_a_non_nil_opaque_result_is_shown_as_such():
    [step] = witness_of("use-tray")
    assert step.startswith("tidy:find-tray returns a non-NIL value (RESULT!")


def test_no_witness_step_shows_a_symbolic_value_by_its_printed_name():
    texts = [text for plan in ("count-slots", "check-blocked", "fetch-tray", "ignore-tray",
                               "use-tray") for text in witness_of(plan)]
    assert not any("#<SYMBOLIC" in text for text in texts)
