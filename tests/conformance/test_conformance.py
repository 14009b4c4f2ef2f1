"""Conformance of the machine with SBCL on small concrete Common Lisp programs.

Each case in cases/*.lisp is run by ``cram_sfi.explorer.evaluate_source`` and must give
SBCL's outcome: live from SBCL when ``sbcl`` is on PATH, else the one in expected.tsv.
"""

from __future__ import annotations

import pytest
from cl_conformance import (
    EXPECTED,
    load_cases,
    outcome_line,
    parse_outcomes,
    run_driver,
    sbcl_path,
)

CASES = load_cases()


@pytest.fixture(scope="session")
def recorded() -> dict[str, str]:
    return parse_outcomes(EXPECTED.read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def live() -> dict[str, str] | None:
    """SBCL's outcomes, from one run of the driver over all cases; None without SBCL."""
    sbcl = sbcl_path()
    return parse_outcomes(run_driver(sbcl)) if sbcl else None


@pytest.fixture(scope="session")
def expected(live, recorded) -> dict[str, str]:
    return live if live is not None else recorded


@pytest.fixture(scope="session")
def evaluate_source():
    try:
        from cram_sfi.explorer import evaluate_source
    except ImportError as err:
        pytest.fail(
            f"ImportError: cram_sfi.explorer.evaluate_source is missing ({err})", pytrace=False
        )
    return evaluate_source


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_case(case, expected, evaluate_source):
    if case.name not in expected:
        pytest.fail(f"{case.name} is not in {EXPECTED.name}: run record.py", pytrace=False)
    result = evaluate_source(case.source, filename=f"{case.file}:{case.name}")
    outcomes = [outcome_line(o.kind, o.printed) for o in result.outcomes]
    assert result.complete, f"incomplete exploration, outcomes so far: {outcomes}"
    assert outcomes == [expected[case.name]], case.source


def test_recording_covers_every_case(recorded):
    assert sorted(recorded) == sorted(c.name for c in CASES), "run record.py"


def test_recording_matches_sbcl(live, recorded):
    if live is None:
        pytest.skip("sbcl is not on PATH")
    assert recorded == live, "expected.tsv is stale: run record.py"
