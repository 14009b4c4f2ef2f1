"""Differential test of CPL failure handling: cram-sfi against SBCL running our CPL shim.

Programs from ``cpl_generator.generate(seed)`` for seeds 0 .. N-1 (N from the environment
variable CRAM_SFI_DIFFERENTIAL_CASES, default 300) run under SBCL (tests/cpl_shim, all in
one process) and under cram-sfi; the outcome, which holds the plan's value or escaping
failure class and the event log in order, must be the same text on both sides. Without
sbcl, the first 300 seeds are compared with the outcomes recorded from SBCL in
tests/data/cpl_differential/expected.jsonl; re-record with

    python tests/test_cpl_differential.py --record
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path

import pytest

from cpl_generator import generate
from cpl_shim.harness import explain, run_cram_sfi, run_sbcl, sbcl_path

CASES = int(os.environ.get("CRAM_SFI_DIFFERENTIAL_CASES", "300"))
RECORDED_CASES = 300
EXPECTED = Path(__file__).resolve().parent / "data" / "cpl_differential" / "expected.jsonl"
NO_SBCL = "sbcl is not on PATH: the SBCL half of the differential test cannot run"


def digest(program: str) -> str:
    return hashlib.sha256(program.encode()).hexdigest()


@pytest.fixture(scope="module")
def live() -> dict[int, str] | None:
    """SBCL's outcome of every generated program, by seed; None without SBCL."""
    if not sbcl_path():
        return None
    outcomes = run_sbcl({str(seed): generate(seed) for seed in range(CASES)})
    return {int(name): outcome for name, outcome in outcomes.items()}


@pytest.fixture(scope="module")
def recorded() -> dict[int, dict]:
    lines = EXPECTED.read_text(encoding="utf-8").splitlines()
    return {entry["seed"]: entry for entry in map(json.loads, lines)}


def test_generator_is_deterministic_and_matches_the_recording(recorded):
    assert generate(7) == generate(7)
    assert len({generate(seed) for seed in range(20)}) == 20
    stale = [seed for seed, entry in recorded.items() if digest(generate(seed)) != entry["sha256"]]
    assert not stale, f"the generator changed for seeds {stale[:10]}...: re-record {EXPECTED.name}"


def test_every_retry_is_guarded_by_a_retry_counter():
    for seed in range(CASES):
        program = generate(seed)
        assert program.count("(cpl:retry)") == program.count("(cpl:do-retry "), program


def test_sbcl_runs_every_program(live):
    if live is None:
        pytest.skip(NO_SBCL)
    assert sorted(live) == list(range(CASES))
    kinds = {seed: outcome.split()[:2] for seed, outcome in live.items()}
    strange = {seed: live[seed] for seed, kind in kinds.items()
               if kind not in (["value:", "(:VALUE"], ["value:", "(:FAILURE"],
                               ["condition:", "COMMON-LISP-USER:GLITCH"])}
    assert not strange, f"programs that did not run as generated: {strange}"
    values = sum(kind == ["value:", "(:VALUE"] for kind in kinds.values())
    assert CASES < 50 or 0.2 < values / CASES < 0.8, "the schedules fail too often or too rarely"


def test_sbcl_interpreted_and_compiled_agree(live):
    if live is None:
        pytest.skip(NO_SBCL)
    seeds = range(min(CASES, 40))
    compiled = run_sbcl({str(seed): generate(seed) for seed in seeds}, compile=True)
    assert {int(name): outcome for name, outcome in compiled.items()} == \
        {seed: live[seed] for seed in seeds}


def test_recording_matches_sbcl(live, recorded):
    if live is None:
        pytest.skip(NO_SBCL)
    stale = [seed for seed in range(min(CASES, RECORDED_CASES))
             if recorded[seed]["outcome"] != live[seed]]
    assert not stale, f"SBCL's outcomes differ from {EXPECTED.name} for seeds {stale[:10]}"


@pytest.mark.parametrize("seed", range(CASES))
def test_cram_sfi_agrees_with_sbcl(seed, live, recorded):
    if live is not None:
        expected = live[seed]
    elif seed in recorded:
        expected = recorded[seed]["outcome"]
    else:
        pytest.skip(f"{NO_SBCL}, and only seeds below {RECORDED_CASES} are recorded")
    program = generate(seed)
    outcome = run_cram_sfi(program, f"<gen-{seed}>")
    if outcome != expected:
        pytest.fail(f"seed {seed}: cram-sfi disagrees with SBCL\n"
                    + explain(program, expected, outcome), pytrace=False)


def record() -> None:
    """Write SBCL's outcomes of the first RECORDED_CASES programs to EXPECTED."""
    programs = {seed: generate(seed) for seed in range(RECORDED_CASES)}
    outcomes = run_sbcl({str(seed): text for seed, text in programs.items()})
    EXPECTED.parent.mkdir(parents=True, exist_ok=True)
    with EXPECTED.open("w", encoding="utf-8") as out:
        for seed, text in programs.items():
            entry = {"seed": seed, "sha256": digest(text), "outcome": outcomes[str(seed)]}
            out.write(json.dumps(entry) + "\n")


if __name__ == "__main__":
    if sys.argv[1:] != ["--record"]:
        sys.exit(f"usage: python {sys.argv[0]} --record")
    record()
