"""`cram-sfi check` on the command line: exit codes, targets, options, the text report."""

import json
from pathlib import Path

import pytest

from cram_sfi.cli import main

DATA = Path(__file__).parent / "data" / "check"
COMPLETE = str(DATA / "complete")
MISSING_HANDLER = str(DATA / "missing_handler")
UNKNOWN_FUNCTION = str(DATA / "unknown_function")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["check", *argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


# -- exit codes ---------------------------------------------------------------------------------

def test_all_plans_proven_exits_0(capsys):
    code, _out, _err = run(capsys, COMPLETE, "--all-plans")
    assert code == 0


def test_an_escaping_failure_exits_1(capsys):
    code, _out, _err = run(capsys, MISSING_HANDLER, "--all-plans")
    assert code == 1


def test_an_escape_in_one_plan_outweighs_an_incomplete_other(capsys):
    code, _out, _err = run(capsys, MISSING_HANDLER, UNKNOWN_FUNCTION, "--all-plans")
    assert code == 1


def test_state_limit_exits_3(capsys):
    code, _out, _err = run(capsys, COMPLETE, "--plan", "look-around", "--max-states", "1")
    assert code == 3


def test_unknown_function_without_assume_unknown_exits_3(capsys):
    code, _out, _err = run(capsys, UNKNOWN_FUNCTION, "--all-plans")
    assert code == 3


def test_unknown_function_with_assume_unknown_exits_0(capsys):
    code, _out, _err = run(capsys, UNKNOWN_FUNCTION, "--all-plans", "--assume-unknown")
    assert code == 0


def test_no_target_is_a_usage_error_exit_2(capsys):
    code, _out, err = run(capsys, COMPLETE)
    assert code == 2
    assert "say what to analyse" in err


def test_unknown_plan_exits_2_naming_it(capsys):
    code, _out, err = run(capsys, COMPLETE, "--plan", "no-such-plan")
    assert code == 2
    assert "no plan or function named no-such-plan" in err


def test_missing_path_exits_2(capsys, tmp_path):
    code, _out, _err = run(capsys, str(tmp_path / "none"), "--all-plans")
    assert code == 2


def test_unreadable_plan_file_exits_2_with_its_position(capsys, tmp_path):
    (tmp_path / "plans.lisp").write_text("(cpl:def-cram-function broken ()\n  (oops")
    code, _out, err = run(capsys, str(tmp_path), "--all-plans")
    assert code == 2
    assert err.startswith(f"{tmp_path / 'plans.lisp'}:2:2: error:")


def test_bad_model_file_exits_2_with_its_line(capsys, tmp_path):
    model = tmp_path / "model.toml"
    model.write_text('[motions.going]\nfailures = ["common-fail:no-such-failure"]\n')
    code, _out, err = run(capsys, COMPLETE, "--all-plans", "--model", str(model))
    assert code == 2
    assert f"{model}:2: error: unknown failure type" in err


def test_unknown_option_is_a_usage_error_exit_2(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["check", COMPLETE, "--all-plans", "--no-such-option"])
    assert caught.value.code == 2


def test_bad_format_is_a_usage_error_exit_2(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["check", COMPLETE, "--all-plans", "--format", "xml"])
    assert caught.value.code == 2


# -- targets and options ------------------------------------------------------------------------

def test_plan_named_with_its_package(capsys):
    code, out, _err = run(capsys, COMPLETE, "--plan", "complete-plans::go-safely",
                          "--format", "json")
    assert code == 0
    assert [p["plan"] for p in json.loads(out)["plans"]] == ["COMPLETE-PLANS:GO-SAFELY"]


def test_a_plan_named_twice_is_analysed_once(capsys):
    _code, out, _err = run(capsys, COMPLETE, "--plan", "go-safely", "--all-plans",
                           "--format", "json")
    assert [p["plan"] for p in json.loads(out)["plans"]] == ["COMPLETE-PLANS:GO-SAFELY",
                                                             "COMPLETE-PLANS:LOOK-AROUND"]


def test_output_writes_the_report_to_the_file_and_nothing_to_stdout(capsys, tmp_path):
    target = tmp_path / "report.json"
    code, out, _err = run(capsys, MISSING_HANDLER, "--all-plans", "--format", "json",
                          "--output", str(target))
    assert (code, out) == (1, "")
    assert json.loads(target.read_text())["schema"] == "cram-sfi/1"


def test_quiet_run_writes_nothing_to_stderr(capsys):
    _code, _out, err = run(capsys, COMPLETE, "--all-plans", "--quiet")
    assert err == ""


# -- the text report ----------------------------------------------------------------------------

def test_text_finding_is_a_gnu_style_error_line(capsys):
    _code, out, _err = run(capsys, MISSING_HANDLER, "--all-plans")
    plans = DATA / "missing_handler" / "plans.lisp"
    assert f"{plans}:9:4: error: COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND escapes " \
           f"MISSING-HANDLER-PLANS:FIND-CUP [escaped-failure]" in out.splitlines()


def test_text_witness_follows_its_finding_indented(capsys):
    _code, out, _err = run(capsys, MISSING_HANDLER, "--all-plans")
    lines = out.splitlines()
    plans = DATA / "missing_handler" / "plans.lisp"
    start = lines.index(f"{plans}:9:4: error: COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND escapes "
                        f"MISSING-HANDLER-PLANS:FIND-CUP [escaped-failure]")
    assert lines[start + 1:start + 5] == [
        "  witness (shortest of 1 path):",
        f"    {plans}:8:4: perform motion going succeeds",
        f"    {plans}:9:4: perform motion detecting fails with "
        f"COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND",
        f"    {plans}:9:4: COMMON-FAIL:PERCEPTION-OBJECT-NOT-FOUND is signalled",
    ]


def test_text_lists_the_handlers_a_failure_passed(capsys):
    _code, out, _err = run(capsys, str(DATA / "through_handlers"), "--plan", "serve-cup")
    plans = DATA / "through_handlers" / "plans.lisp"
    assert f"  passed through the handlers at {plans}:9:7, {plans}:20:9, {plans}:16:7" \
        in out.splitlines()


def test_text_summary_has_a_row_per_plan_with_its_verdict(capsys):
    _code, out, _err = run(capsys, COMPLETE, "--all-plans")
    rows = [line.split() for line in out.splitlines() if "COMPLETE-PLANS:" in line]
    assert [(row[0], row[2]) for row in rows] == [("COMPLETE-PLANS:GO-SAFELY", "proven"),
                                                  ("COMPLETE-PLANS:LOOK-AROUND", "proven")]


def test_text_notes_each_incomplete_reason(capsys):
    _code, out, _err = run(capsys, COMPLETE, "--plan", "look-around", "--max-states", "1")
    assert "note: COMPLETE-PLANS:LOOK-AROUND: incomplete: state limit reached (1 states)" \
        in out.splitlines()


def test_text_to_a_pipe_has_no_colour(capsys):
    _code, out, _err = run(capsys, MISSING_HANDLER, "--all-plans")
    assert "\x1b[" not in out
