"""The command line with bad arguments, impossible outputs and bugs of its own: clear errors
with exit 2, an internal error exit 4 in one line, never a traceback."""

import time
from pathlib import Path

import pytest

from cram_sfi import cli
from cram_sfi.cli import main

COMPLETE = str(Path(__file__).parent / "data" / "check" / "complete")


def usage_error(capsys, *argv: str) -> str:
    with pytest.raises(SystemExit) as caught:
        main(list(argv))
    assert caught.value.code == 2
    return capsys.readouterr().err


@pytest.mark.parametrize("seconds", ["0", "-5", "nan", "inf", "soon"])
def test_a_time_limit_that_is_not_a_positive_number_is_a_usage_error(capsys, seconds):
    err = usage_error(capsys, "check", COMPLETE, "--all-plans", "--time-limit", seconds)
    assert f"argument --time-limit: expected a positive number of seconds, got {seconds}" in err \
        or "expected a number of seconds" in err
    assert "Traceback" not in err


def test_a_small_time_limit_is_accepted(capsys):
    code = main(["check", COMPLETE, "--all-plans", "--time-limit", "0.01", "--quiet"])
    err = capsys.readouterr().err
    assert code in (0, 2, 3)  # 2: the sources did not load in time (said at the form)
    assert "Traceback" not in err and "internal error" not in err
    if code == 2:
        assert "error: loading stopped: time limit reached (0.01 s) [load-error]" in err


def test_a_source_form_running_at_the_time_limit_stops_loading_with_an_error(capsys,
                                                                              tmp_path):
    path = tmp_path / "plans.lisp"
    path.write_text("(defvar *n* 0)\n(loop (incf *n*))\n")
    started = time.monotonic()
    code = main(["check", str(path), "--all-plans", "--time-limit", "1"])
    elapsed = time.monotonic() - started
    assert code == 2
    assert f"{path}:2:0: error: loading stopped: time limit reached (1 s) [load-error]" \
        in capsys.readouterr().err
    assert elapsed < 1 + 3  # cram-sfi's prelude loads before the clock starts


def test_a_step_limit_that_is_not_a_number_is_a_usage_error(capsys):
    err = usage_error(capsys, "check", COMPLETE, "--all-plans", "--max-steps", "many")
    assert "argument --max-steps: expected a positive whole number, got many" in err


def test_a_tiny_step_limit_never_applies_to_loading(capsys):
    code = main(["check", COMPLETE, "--all-plans", "--max-steps", "5", "--quiet"])
    assert code == 3
    assert "step limit reached" in capsys.readouterr().out


def test_output_to_a_missing_directory_is_refused_before_the_analysis(capsys, monkeypatch,
                                                                       tmp_path):
    def no_analysis(options):
        raise AssertionError("the analysis ran")

    monkeypatch.setattr("cram_sfi.explorer.check.check", no_analysis)
    target = tmp_path / "missing" / "x.sarif"
    code = main(["check", COMPLETE, "--all-plans", "--output", str(target)])
    err = capsys.readouterr().err
    assert code == 2
    assert f"--output {target}: the directory {target.parent} does not exist" in err


def test_output_to_a_directory_is_refused(capsys, tmp_path):
    code = main(["check", COMPLETE, "--all-plans", "--output", str(tmp_path)])
    assert code == 2
    assert "is a directory" in capsys.readouterr().err


def broken_command(options):
    raise KeyError("no such register")


def test_an_internal_error_exits_4_with_one_line(capsys, monkeypatch):
    monkeypatch.setattr(cli, "run_inventory", broken_command)
    code = main(["inventory", COMPLETE])
    err = capsys.readouterr().err
    assert code == 4
    assert err.count("\n") == 1
    assert err.startswith("cram-sfi: internal error (a bug in cram-sfi, not in your input): "
                          "KeyError")
    assert "--debug" in err and "Traceback" not in err


def test_debug_shows_the_traceback_of_an_internal_error(capsys, monkeypatch):
    monkeypatch.setattr(cli, "run_inventory", broken_command)
    code = main(["--debug", "inventory", COMPLETE])
    err = capsys.readouterr().err
    assert code == 4
    assert "Traceback (most recent call last)" in err
    assert "no such register" in err


@pytest.mark.parametrize("command", ["check", "eval"])
def test_the_help_names_every_exit_code_and_no_outcome_that_is_gone(capsys, command):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert all(f"{code}: " in text for code in (0, 2, 3, 4))
    assert "unbounded:" not in text
