"""Re-run SBCL on every recorded case: the recorded expectations are still SBCL's answers."""

import pytest

from test_builtins_support import AREAS, SBCL, case_lines, needs_sbcl, recorded_cases, sbcl_outcomes


@pytest.mark.skipif(SBCL is None, reason=needs_sbcl)
@pytest.mark.parametrize("area", AREAS)
def test_recorded_expectations_match_sbcl(area):
    recorded = recorded_cases(area)
    assert [case.form for case in recorded] == case_lines(area), \
        f"tests/data/builtins/{area}.json is stale: re-record it"
    for case, outcome in zip(recorded, sbcl_outcomes(case_lines(area)), strict=True):
        assert outcome == case.expected, case.form
