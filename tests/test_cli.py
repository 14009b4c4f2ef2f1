"""The cram-sfi command line: exit codes, messages on stderr, never a traceback."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cram_sfi import __version__
from cram_sfi.cli import main

EXAMPLE = str(Path(__file__).parent / "data" / "inventory_plans")


def run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_version(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["--version"])
    assert caught.value.code == 0
    assert capsys.readouterr().out.strip() == f"cram-sfi {__version__}"


def test_unknown_option_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["inventory", "--no-such-option", EXAMPLE])
    assert caught.value.code == 2
    assert "unrecognized arguments: --no-such-option" in capsys.readouterr().err


def test_missing_command_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        main([])
    assert caught.value.code == 2


def test_inventory_of_the_example_succeeds(capsys):
    code, out, _err = run(capsys, "inventory", EXAMPLE)
    assert code == 0
    assert "FETCH-AND-DELIVER-PLANS:FETCH-OBJECT" in out


def test_inventory_of_the_bundled_example_creates_no_package(capsys):
    # Every package the example names is defined by it or by a substitute of a system it
    # depends on (cram-tf's too): nothing is created on first use.
    bundled = str(Path(__file__).parent.parent / "examples" / "fetch_and_deliver")
    code, _out, err = run(capsys, "inventory", bundled)
    assert code == 0
    assert "created it" not in err and "[unknown-package]" not in err


def test_inventory_json(capsys):
    code, out, _err = run(capsys, "inventory", "--format", "json", EXAMPLE)
    assert code == 0
    assert json.loads(out)["summary"]["definitions"]["plan"] == 4


def test_warnings_go_to_stderr_and_do_not_fail(capsys, tmp_path):
    (tmp_path / "plans.lisp").write_text("(defun locate () (btr:object-pose :cup))\n")
    code, _out, err = run(capsys, "inventory", str(tmp_path / "plans.lisp"))
    assert code == 0
    assert "warning: package BTR is not defined" in err


def test_bad_file_gives_file_line_col_error_and_exit_2(capsys, tmp_path):
    (tmp_path / "bad.lisp").write_text("(defun f ()\n  (oops")
    code, _out, err = run(capsys, "inventory", str(tmp_path / "bad.lisp"))
    assert code == 2
    assert err.startswith(f"{tmp_path / 'bad.lisp'}:2:2: error: end of file inside a list")


def test_every_bad_file_is_reported_and_the_rest_still_listed(capsys, tmp_path):
    (tmp_path / "a.lisp").write_text('"unterminated')
    (tmp_path / "b.lisp").write_text("(defun good ())")
    (tmp_path / "c.lisp").write_text("pkg:::x")
    code, out, err = run(capsys, "inventory", str(tmp_path))
    assert code == 2
    assert "GOOD" in out
    assert [line.split(":")[0] for line in err.splitlines()] == [
        str(tmp_path / "a.lisp"), str(tmp_path / "c.lisp")]


def test_missing_path_gives_an_error_and_exit_2(capsys, tmp_path):
    code, _out, err = run(capsys, "inventory", str(tmp_path / "none"), EXAMPLE)
    assert code == 2
    assert err.startswith(f"{tmp_path / 'none'}: error: no such file or directory")


def test_broken_asd_gives_an_error_and_exit_2(capsys, tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :components ((:file "gone")))')
    code, _out, err = run(capsys, "inventory", str(tmp_path / "s.asd"))
    assert code == 2
    assert f"{tmp_path / 's.asd'}:1:28: error: the component file" in err


def test_feature_option_replaces_the_default_features(capsys, tmp_path):
    (tmp_path / "f.lisp").write_text("#+pr2 (defun on-pr2 ()) #+sbcl (defun on-sbcl ())")
    _code, out, _err = run(capsys, "inventory", "--feature", "pr2", "--feature", ":ros",
                           str(tmp_path))
    assert "ON-PR2" in out and "ON-SBCL" not in out


@pytest.mark.parametrize("text", ["#.(run)", "#z", "1/0", ".", "(a . b c)", "#| open"])
def test_bad_input_never_gives_a_traceback(tmp_path, text):
    (tmp_path / "x.lisp").write_text(text)
    completed = subprocess.run([sys.executable, "-m", "cram_sfi", "inventory",
                                str(tmp_path / "x.lisp")], capture_output=True, text=True)
    assert completed.returncode == 2
    assert "Traceback" not in completed.stderr
    assert f"{tmp_path / 'x.lisp'}:1:" in completed.stderr


def test_console_script_is_installed():
    script = Path(sys.executable).parent / "cram-sfi"
    completed = subprocess.run([str(script), "--version"], capture_output=True, text=True)
    assert completed.stdout.strip() == f"cram-sfi {__version__}"


def test_unreadable_file_gives_an_error_and_exit_2(capsys, tmp_path):
    (tmp_path / "latin1.lisp").write_bytes("(defun caf\xe9 ())".encode("latin-1"))
    code, _out, err = run(capsys, "inventory", str(tmp_path / "latin1.lisp"))
    assert code == 2
    assert err.startswith(f"{tmp_path / 'latin1.lisp'}:1:10: error: not UTF-8 text")
