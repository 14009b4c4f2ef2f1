"""Strings and characters: recorded SBCL cases."""

import pytest

from test_builtins_support import check_case, python_outcome, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("strings"), ids=lambda case: case.form)
def test_string_builtin_agrees_with_sbcl(case):
    check_case(case)


def test_titlecase_digraph_keeps_its_case():
    # Documented deviation: SBCL maps U+01C5 to U+01C4 / U+01C6.
    assert python_outcome("(char-upcase (code-char 453))") == ["values", [["character", 453]]]
