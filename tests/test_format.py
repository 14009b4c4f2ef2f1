"""FORMAT against SBCL 2.2.9: recorded cases, a re-check of the records, properties.

Every case in tests/data/printer/format_cases.json holds a control string, the Lisp source of
the argument list and what SBCL's `(apply #'format nil control args)` returns (null when it
signals an error). Re-record after editing with `python tests/test_format.py --record`.
"""

from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cram_sfi.lisp.data import NIL, Char, SingleFloat, T, cl_symbol, keyword, lisp_list, list_items
from cram_sfi.machine.builtins.format import format_to_string, lisp_format, rational_to_single
from cram_sfi.machine.builtins.registry import BUILTINS, LispError
from test_printer import (
    BATCH_HEALTH_CHECKS,
    DATA,
    REGISTRY,
    float_bits,
    float_from_bits,
    load_cases,
    needs_sbcl,
    read_lisp,
    record,
    run_sbcl,
    sbcl_string,
)

FORMAT_CASES = DATA / "format_cases.json"


def sbcl_format_outputs(cases: list[dict]) -> list[dict]:
    """What SBCL's FORMAT NIL returns for each case: {"output": text or None}."""
    forms = [f"""(handler-case
  (emit (apply #'format nil {sbcl_string(case["control"])}
               (read-from-string {sbcl_string(case["args"])})))
  (error () (emit-error)))""" for case in cases]
    return [{"output": output} for output in run_sbcl("\n".join(forms))]


CASES = load_cases(FORMAT_CASES)


def _case_id(case: dict) -> str:
    return (case["control"] + " " + case["args"])[:60]


def _formatted(case: dict) -> str | None:
    args = list_items(read_lisp(case["args"], REGISTRY))
    try:
        return format_to_string(case["control"], args, REGISTRY.cl_user)
    except LispError:
        return None


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_format_matches_sbcl(case):
    assert _formatted(case) == case["output"]


@needs_sbcl
def test_recorded_format_cases_are_still_what_sbcl_returns():
    assert sbcl_format_outputs(CASES) == [{"output": case["output"]} for case in CASES]


# --- behaviour that needs no SBCL ------------------------------------------------------------


def test_errors_in_the_control_string_are_errors_quoting_it():
    # SBCL signals a FORMAT-ERROR: an ERROR that is not a SIMPLE-ERROR
    with pytest.raises(LispError) as caught:
        format_to_string("~q", [])
    assert caught.value.condition_type == "ERROR"
    assert caught.value.message == (
        "error in FORMAT: Unknown format directive (character: LATIN_CAPITAL_LETTER_Q)\n"
        "  ~q\n   ^")


def test_missing_argument_is_an_error():
    with pytest.raises(LispError) as caught:
        format_to_string("~a ~a", [1])
    assert caught.value.condition_type == "ERROR"
    assert "No more arguments" in caught.value.message


def test_fresh_line_depends_on_the_start_column():
    assert format_to_string("~&x", []) == "x"
    assert format_to_string("~&x", [], column=3) == "\nx"


def test_tabulation_counts_from_the_start_column():
    assert format_to_string("~10ty", [], column=4) == "      y"


def test_pretty_printed_arguments_break_relative_to_the_column():
    items = lisp_list(range(30))
    assert format_to_string("~a", [items]).count("\n") == 1
    assert format_to_string("~a", [items], column=50).count("\n") == 2


def test_v_parameter_takes_a_character_argument():
    assert format_to_string("~5,,,va|", [Char(ord("*")), 1]) == "1****|"


def test_rationals_become_the_nearest_single_float():
    assert rational_to_single(Fraction(1, 3)) == SingleFloat(1 / 3)
    assert rational_to_single(2**24 + 1) == SingleFloat(2**24)  # ties to even
    assert rational_to_single(Fraction(1, 2**149)) == SingleFloat(2.0**-149)


class RecordingContext:
    """The part of the machine FORMAT and the printing builtins use."""

    def __init__(self) -> None:
        self.output: list[str] = []

    def write_output(self, text: str) -> None:
        self.output.append(text)

    def current_package(self):
        return REGISTRY.cl_user

    def heap_get(self, location: int) -> object:
        raise AssertionError("nothing printed here lives in the heap")


def test_format_builtin_is_registered_with_a_context():
    assert BUILTINS["FORMAT"].context and BUILTINS["FORMAT"].function is lisp_format


def test_format_nil_returns_the_string():
    assert lisp_format(RecordingContext(), NIL, "~a+~a", 1, 2) == "1+2"


def test_format_t_writes_to_the_output_and_returns_nil():
    ctx = RecordingContext()
    assert lisp_format(ctx, T, "~a~%", keyword("DONE")) is NIL
    assert ctx.output == ["DONE\n"]


def test_format_with_a_non_string_control_is_a_type_error():
    with pytest.raises(LispError) as caught:
        lisp_format(RecordingContext(), NIL, 42)
    assert caught.value.condition_type == "TYPE-ERROR"


def test_format_to_another_destination_is_a_type_error():
    with pytest.raises(LispError) as caught:
        lisp_format(RecordingContext(), cl_symbol("CAR"), "x")
    assert caught.value.condition_type == "TYPE-ERROR"


# --- properties, against SBCL in one batch per example ---------------------------------------

_FLOAT_DIRECTIVES = st.sampled_from(["~F", "~E", "~G", "~$"])
_param = st.one_of(st.none(), st.integers(0, 12))


@st.composite
def _float_controls(draw) -> str:
    directive = draw(_FLOAT_DIRECTIVES)
    count = {"~F": 3, "~E": 4, "~G": 4, "~$": 3}[directive]
    params = [draw(_param) for _ in range(count)]
    if directive != "~$" and draw(st.booleans()):
        params.append("'*")  # an overflow character
    while params and params[-1] is None:
        params.pop()
    text = ",".join("" if p is None else str(p) for p in params)
    modifier = "@" if draw(st.booleans()) else ""
    return "~" + text + modifier + directive[1] + "|"


def _sbcl_float_formats(cases: list[tuple[str, tuple[bool, int]]]) -> list[str | None]:
    forms = []
    for control, (single, bits) in cases:
        if single:
            maker = f"(sb-kernel:make-single-float {bits})"
        else:
            maker = f"(sb-kernel:make-double-float {bits >> 32} {bits & 0xFFFFFFFF})"
        forms.append(f"""(handler-case (emit (format nil {sbcl_string(control)} {maker}))
  (error () (emit-error)))""")
    return run_sbcl("\n".join(forms))


def _python_format(control: str, value: float) -> str | None:
    try:
        return format_to_string(control, [value])
    except LispError:
        return None


@needs_sbcl
@settings(max_examples=4, deadline=None, suppress_health_check=BATCH_HEALTH_CHECKS)
@given(st.lists(st.tuples(_float_controls(), st.one_of(float_bits(True), float_bits(False))),
                min_size=250, max_size=250))
def test_float_directives_on_random_floats_match_sbcl(cases):
    expected = _sbcl_float_formats(cases)
    assert [_python_format(control, float_from_bits(*bits))
            for control, bits in cases] == expected


@st.composite
def _integer_controls(draw) -> str:
    directive = draw(st.sampled_from("DBOXR"))
    params = [draw(st.one_of(st.none(), st.integers(0, 20))),
              draw(st.one_of(st.none(), st.sampled_from(["'0", "'*", "' "]))),
              draw(st.one_of(st.none(), st.sampled_from(["',", "'.", "'_"]))),
              draw(st.one_of(st.none(), st.integers(1, 5)))]
    if directive == "R":
        params.insert(0, draw(st.one_of(st.none(), st.integers(2, 36))))
    while params and params[-1] is None:
        params.pop()
    modifiers = draw(st.sampled_from(["", ":", "@", ":@"]))
    return "~" + ",".join("" if p is None else str(p) for p in params) + modifiers + directive


@needs_sbcl
@settings(max_examples=4, deadline=None, suppress_health_check=BATCH_HEALTH_CHECKS)
@given(st.lists(st.tuples(_integer_controls(), st.integers(-10**25, 10**25)),
                min_size=250, max_size=250))
def test_integer_directives_on_random_integers_match_sbcl(cases):
    forms = [f"""(handler-case (emit (format nil {sbcl_string(control)} {number}))
  (error () (emit-error)))""" for control, number in cases]
    expected = run_sbcl("\n".join(forms))
    actual = []
    for control, number in cases:
        try:
            actual.append(format_to_string(control, [number]))
        except LispError:
            actual.append(None)
    assert actual == expected


if __name__ == "__main__" and sys.argv[1:] == ["--record"]:
    record(FORMAT_CASES, sbcl_format_outputs)
    print(f"recorded {len(load_cases(Path(FORMAT_CASES)))} cases")
