"""`cram-sfi eval`: every outcome of a form, one per line, or JSON."""

from __future__ import annotations

import json

import pytest

from cram_sfi.cli import main


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_eval_prints_a_value_as_sbcl_prints_it(capsys):
    code, out, _ = run(capsys, "eval", "--expr", '(list 1 2/3 "a" :k nil t)')
    assert code == 0
    assert out == 'value: (1 2/3 "a" :K NIL T)\n'


def test_eval_prints_each_distinct_outcome_once(capsys):
    _, out, _ = run(capsys, "eval", "--expr",
                    "(if (sfi:sym-bool) (cpl:fail) (if (sfi:sym-bool) 3 3))")
    assert out.splitlines() == ["condition: CPL:SIMPLE-PLAN-FAILURE", "value: 3"]


def test_eval_json_lists_outcomes_and_completeness(capsys):
    _, out, _ = run(capsys, "eval", "--format", "json", "--expr", "(car 1)")
    document = json.loads(out)
    assert document["outcomes"] == [{"kind": "condition", "printed": "CL:TYPE-ERROR"}]
    assert document["complete"] is True


def test_eval_loads_the_given_files_first(capsys, tmp_path):
    source = tmp_path / "plans.lisp"
    source.write_text("(defun double (x) (* 2 x))\n")
    _, out, _ = run(capsys, "eval", str(source), "--expr", "(double 21)")
    assert out == "value: 42\n"


def test_eval_says_when_unknown_functions_made_the_result_incomplete(capsys):
    _, out, _ = run(capsys, "eval", "--expr", "(robot-ready-p)")
    assert out.splitlines()[-1] == ("note: incomplete: unknown functions assumed to return any "
                                    "value: CL-USER:ROBOT-READY-P")


def test_eval_with_assume_unknown_is_complete(capsys):
    _, out, _ = run(capsys, "eval", "--format", "json", "--assume-unknown", "--expr",
                    "(robot-ready-p)")
    assert json.loads(out)["complete"] is True


def test_eval_of_unreadable_text_is_an_input_error(capsys):
    code, out, err = run(capsys, "eval", "--expr", "(list 1")
    assert code == 2 and out == ""
    assert err.startswith("<expr>:1:0: error: ")


def test_eval_of_a_file_that_fails_while_loading_is_an_input_error(capsys, tmp_path):
    source = tmp_path / "broken.lisp"
    source.write_text("(defvar *x* (car 1))\n")
    code, _, err = run(capsys, "eval", str(source), "--expr", "*x*")
    assert code == 2
    assert err.startswith(f"{source}:1:0: error: loading signalled COMMON-LISP:TYPE-ERROR")


def test_eval_breadth_first_gives_the_same_outcomes(capsys):
    form = "(list (if (sfi:sym-bool) 1 2) (if (sfi:sym-bool) 3 4))"
    _, depth_first, _ = run(capsys, "eval", "--expr", form)
    _, breadth_first, _ = run(capsys, "eval", "--search", "bfs", "--expr", form)
    assert sorted(depth_first.splitlines()) == sorted(breadth_first.splitlines())


def test_eval_names_a_condition_as_check_does(capsys):
    _, out, _ = run(capsys, "eval", "--expr", "(exe:perform (desig:a motion (type going)))")
    assert "condition: COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHED" in out.splitlines()


def test_eval_of_an_unbounded_retry_says_it_can_repeat_forever(capsys, tmp_path):
    source = tmp_path / "plans.lisp"
    source.write_text("(cpl:def-cram-function again ()\n"
                      "  (cpl:with-failure-handling ((cpl:plan-failure (e) (declare (ignore e))"
                      " (cpl:retry)))\n"
                      "    (exe:perform (desig:a motion (type going)))))\n")
    code, out, _ = run(capsys, "eval", str(source), "--format", "json", "--expr", "(again)")
    report = json.loads(out)
    forever = "can run forever: it comes back to a state it was in (a retry without a bound, " \
              "or a loop that never ends)"
    assert {"kind": "incomplete", "printed": forever} in report["outcomes"]
    assert report["complete"] is False and report["incomplete_reasons"] == [forever]
    assert code == 3


def test_eval_uses_the_model_file_beside_the_sources(capsys, tmp_path):
    source = tmp_path / "plans.lisp"
    source.write_text("(defun ready () (robot-ready-p))\n")
    (tmp_path / "cram-sfi.toml").write_text(
        '[functions."cl-user::robot-ready-p"]\nreasoning = true\nresult = "int"\n')
    code, out, _ = run(capsys, "eval", str(source), "--expr", "(integerp (ready))")
    assert (code, out) == (0, "value: T\n")


def test_eval_takes_a_model_file_given_with_model(capsys, tmp_path):
    model = tmp_path / "elsewhere.toml"
    model.write_text('[functions."cl-user::robot-ready-p"]\nreasoning = true\nresult = "int"\n')
    code, out, _ = run(capsys, "eval", "--model", str(model), "--expr",
                       "(integerp (robot-ready-p))")
    assert (code, out) == (0, "value: T\n")


def test_eval_that_is_incomplete_exits_3(capsys):
    code, _, _ = run(capsys, "eval", "--expr", "(robot-ready-p)")
    assert code == 3


def test_eval_takes_the_limits_check_takes(capsys):
    code, out, _ = run(capsys, "eval", "--time-limit", "60", "--max-states", "1000",
                       "--no-cache", "--expr", "(+ 1 2)")
    assert (code, out) == (0, "value: 3\n")


def test_eval_refuses_a_time_limit_check_refuses(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["eval", "--time-limit", "0", "--expr", "1"])
    assert caught.value.code == 2
    assert "expected a positive number of seconds" in capsys.readouterr().err
