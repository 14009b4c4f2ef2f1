"""Every external symbol of COMMON-LISP is defined as SBCL defines it.

tests/data/cl_symbol_kinds.txt was recorded from SBCL 2.2.9 by tests/data/cl_symbol_kinds.lisp
(`sbcl --script tests/data/cl_symbol_kinds.lisp > tests/data/cl_symbol_kinds.txt`): one line per
symbol, its name and what it is there (function, macro, special-operator, setf-function,
variable, constant, class, type, declaration, lambda-list-keyword, optimize-quality). Each test
asks the machine, in Lisp, the question SBCL answered, for every symbol of one kind, and lists
those it gets wrong.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from cram_sfi.explorer import evaluate_source

DATA = Path(__file__).parent / "data"
KINDS_FILE = DATA / "cl_symbol_kinds.txt"


def recorded_kinds() -> dict[str, set[str]]:
    kinds = {}
    for line in KINDS_FILE.read_text().splitlines():
        name, *what = line.split()
        kinds[name] = set(what)
    return kinds


KINDS = recorded_kinds()

# The Lisp question for each kind, about the symbol {s}.
QUESTIONS = {
    "function": "(and (fboundp '{s}) (not (macro-function '{s})) (not (special-operator-p '{s})))",
    "macro": "(and (macro-function '{s}) (not (special-operator-p '{s})))",
    "special-operator": "(special-operator-p '{s})",
    "setf-function": "(fboundp '(setf {s}))",
    "constant": "(and (boundp '{s}) (constantp '{s}))",
    "variable": "(and (boundp '{s}) (not (constantp '{s})))",
    "class": "(find-class '{s} nil)",
    "type": "(null (nth-value 1 (ignore-errors (typep 1 '{s}))))",
    "lambda-list-keyword": "(member '{s} lambda-list-keywords)",
    "declaration": "(compile nil '(lambda (x) (declare ({s})) x))",
    "optimize-quality": "(compile nil '(lambda (x) (declare (optimize ({s} 1))) x))",
}


def symbols_of_kind(kind: str) -> list[str]:
    return sorted(name for name, kinds in KINDS.items() if kind in kinds)


def _lisp_name(name: str) -> str:
    return "cl:|" + name.replace("\\", "\\\\").replace("|", "\\|") + "|"


def wrong_answers(kind: str) -> list[str]:
    """The symbols of `kind` for which the machine's answer is NIL (or an error)."""
    names = symbols_of_kind(kind)
    question = QUESTIONS[kind]
    checks = " ".join(f'(if (ignore-errors {question.format(s=_lisp_name(name))}) nil "{name}")'
                      for name in names)
    result = evaluate_source(f"(remove nil (list {checks}))")
    wrong: set[str] = set()
    for outcome in result.outcomes:  # a question that depends on an unknown value forks
        assert outcome.kind == "value", f"{kind}: {outcome.kind}: {outcome.printed[:200]}"
        if outcome.printed != "NIL":
            wrong.update(outcome.printed.strip("()").replace('"', "").split())
    return sorted(wrong)


def test_recorded_kinds_cover_all_external_symbols():
    assert len(KINDS) == 978


@pytest.mark.parametrize("kind", sorted(QUESTIONS))
def test_every_symbol_of_a_kind_is_defined_as_in_sbcl(kind):
    assert wrong_answers(kind) == []


@pytest.mark.skipif(shutil.which("sbcl") is None,
                    reason="sbcl is not installed: the recorded kinds cannot be re-checked")
def test_recorded_kinds_are_sbcls():
    printed = subprocess.run(["sbcl", "--script", str(DATA / "cl_symbol_kinds.lisp")],
                             capture_output=True, text=True, check=True).stdout
    assert printed == KINDS_FILE.read_text()


if __name__ == "__main__":
    # python tests/test_cl_symbols.py: what is still missing, by kind
    for each_kind in sorted(QUESTIONS):
        missing = wrong_answers(each_kind)
        print(f"{each_kind} ({len(missing)} of {len(symbols_of_kind(each_kind))} missing):",
              " ".join(missing))
