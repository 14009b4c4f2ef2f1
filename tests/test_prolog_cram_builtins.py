"""CRAM's Prolog predicates (cram_prolog's handlers and the fact groups of its
prolog-facts.lisp), each query against what CRAM's real engine answers in SBCL.

The queries are tests/data/prolog/queries.txt, over the rules of definitions.lisp;
expected.jsonl holds the real engine's answers, recorded with
`sbcl --script tests/data/prolog/record.lisp $CRAM_ROOT > tests/data/prolog/expected.jsonl`.
`test_the_recorded_answers_are_the_real_engines` re-records them when SBCL and CRAM_ROOT are
at hand. Each solution's bindings are sorted by variable name on both sides (CRAM's engine
lists them in another order; plans read them by name)."""

from __future__ import annotations

import json
import shutil
import subprocess
from functools import cache
from pathlib import Path

import pytest

from cram_sfi.explorer import Session, evaluate_in_session
from cram_tree import cram_root

DATA = Path(__file__).parent / "data" / "prolog"
RECORDED = [json.loads(line) for line in (DATA / "expected.jsonl").read_text().splitlines()]

PRINTED_SOLUTIONS = """
(defun prolog-cases::printed-solutions (text)
  (let* ((*package* (find-package :prolog-cases))
         (query (read-from-string text))
         (*print-pretty* nil))
    (prin1-to-string
     (mapcar (lambda (solution)
               (sort (copy-list solution) #'string<
                     :key (lambda (binding) (symbol-name (car binding)))))
             (prolog:prolog query)))))
"""


@cache
def session() -> Session:
    loaded = Session()
    loaded.load_paths([str(DATA / "definitions.lisp")])
    result = evaluate_in_session(loaded, PRINTED_SOLUTIONS)
    assert result.complete, result.reasons
    loaded.state = result.exploration.results[0].state.with_changes(node=None)
    return loaded


def cram_sfi_solutions(query: str) -> list[str]:
    text = json.dumps(query)
    result = evaluate_in_session(session(), f"(prolog-cases::printed-solutions {text})")
    return [outcome.printed for outcome in result.outcomes]


@pytest.mark.parametrize("case", RECORDED, ids=[case["query"] for case in RECORDED])
def test_a_query_has_the_solutions_cram_prolog_gives(case):
    assert cram_sfi_solutions(case["query"]) == [json.dumps(case["solutions"])]


@pytest.mark.skipif(shutil.which("sbcl") is None, reason="sbcl is not installed")
def test_the_recorded_answers_are_the_real_engines():
    root = cram_root()
    completed = subprocess.run(["sbcl", "--script", str(DATA / "record.lisp"), str(root)],
                               capture_output=True, text=True, check=True, timeout=300)
    assert [json.loads(line) for line in completed.stdout.splitlines()] == RECORDED
