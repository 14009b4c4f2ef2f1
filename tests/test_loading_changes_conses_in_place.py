"""While the sources load (one concrete path per top-level form), conses are changed in place
as in SBCL: RPLACA, RPLACD, SETF of the list places and their SETF functions, and NCONC, seen
through every alias. A form left out (it forked) has its changes undone. Analysing, conses stay
immutable (docs/semantics.md, "Deliberate differences")."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from cram_sfi.explorer import Session, evaluate_in_session

# Each change is made through one alias and read through another.
THROUGH_ALIASES = """\
(defparameter *list* (list 1 2 3 4 5 6))
(defparameter *alias* *list*)
(let ((tail (cdr *alias*)))
  (setf (car tail) :b)
  (rplaca (cddr tail) :d)
  (setf (nth 4 *alias*) :e)
  (funcall #'(setf cadr) :c tail))
(defparameter *plist* (list :a 1 :b 2))
(let ((same *plist*)) (setf (getf same :b) 20))
(defparameter *spliced* (list 1 2))
(let ((same *spliced*)) (nconc same (list 3) nil (list 4)))
(defparameter *cut* (list 1 2 3))
(let ((same *cut*)) (rplacd (cdr same) nil) (setf (cdr (last *cut*)) (list :end)))
(defparameter *seen* (list *list* *plist* *spliced* *cut*))
"""
SEEN = "((1 :B :C :D :E 6) (:A 1 :B 20) (1 2 3 4) (1 2 :END))"


def loaded(tmp_path, source: str) -> tuple[Session, list]:
    path = tmp_path / "changes.lisp"
    path.write_text(source)
    session = Session()
    result = session.load([str(path)])
    return session, [d for d in result.diagnostics if d.severity != "info"]


def printed(session: Session, expression: str) -> list[str]:
    result = evaluate_in_session(session, expression, assume_unknown=True)
    return [outcome.printed for outcome in result.outcomes]


def test_a_list_changed_in_place_while_loading_is_changed_for_every_alias(tmp_path):
    session, diagnostics = loaded(tmp_path, THROUGH_ALIASES)
    assert diagnostics == []
    assert printed(session, "*seen*") == [SEEN]


@pytest.mark.skipif(shutil.which("sbcl") is None, reason="sbcl is not installed")
def test_loading_changes_lists_as_sbcl_does(tmp_path):
    path = tmp_path / "changes.lisp"
    path.write_text(THROUGH_ALIASES + "(prin1 *seen*)\n")
    sbcl = subprocess.run(["sbcl", "--script", str(path)], capture_output=True, text=True,
                          timeout=120)
    assert sbcl.stdout == SEEN


def test_the_changes_of_a_form_left_out_are_undone(tmp_path):
    session, diagnostics = loaded(tmp_path, """\
(defparameter *list* (list 1 2))
(when (car (unknown-objects)) (setf (car (cdr *list*)) :changed))
""")
    assert [d.code for d in diagnostics] == ["unknown-load-outcome"]
    assert printed(session, "*list*") == ["(1 2)"]


def test_a_form_that_changed_a_list_after_it_forked_is_left_out(tmp_path):
    # one path ends (the other is infeasible), but a change may have been made on either
    session, diagnostics = loaded(tmp_path, """\
(defparameter *list* (list 1 2))
(if (car (unknown-objects)) (progn (rplaca *list* :one) (sfi:assume nil)) (rplaca *list* :two))
""")
    assert [d.code for d in diagnostics] == ["unknown-load-outcome"]
    assert printed(session, "*list*") == ["(1 2)"]


def test_when_analysing_conses_are_immutable(tmp_path):
    session, _ = loaded(tmp_path, "(defun change (x) (rplaca x 0) x)\n")
    assert printed(session, "(handler-case (change (list 1)) (error () :immutable))") \
        == [":IMMUTABLE"]
    assert printed(session, "(let* ((x (list 1 2)) (y x)) (setf (car x) 0) (list x y))") \
        == ["((0 2) (1 2))"]
