"""Forms nested 10,000 deep read, expand, compile and run, as in SBCL: no Python recursion
limit in the way."""

from cram_sfi.cli import main

DEPTH = 10_000


def evaluate(capsys, tmp_path, source: str, expression: str) -> tuple[int, str]:
    path = tmp_path / "deep.lisp"
    path.write_text(source)
    code = main(["eval", str(path), "--expr", expression])
    return code, capsys.readouterr().out


def test_data_nested_10000_deep_is_read(capsys, tmp_path):
    code, out = evaluate(capsys, tmp_path,
                         "(defparameter *d* '" + "(" * DEPTH + ")" * DEPTH + ")\n",
                         "(length (princ-to-string *d*))")
    assert code == 0
    assert out.strip() == f"value: {2 * DEPTH + 1}"  # the innermost () prints as NIL


def test_progn_nested_10000_deep_compiles_and_runs(capsys, tmp_path):
    code, out = evaluate(capsys, tmp_path,
                         "(defun deep () " + "(progn " * DEPTH + "42" + ")" * DEPTH + ")\n",
                         "(deep)")
    assert code == 0
    assert out.strip() == "value: 42"


def test_let_nested_10000_deep_expands_and_runs(capsys, tmp_path):
    lets = "".join(f"(let ((x{i} {i})) " for i in range(DEPTH))
    code, out = evaluate(capsys, tmp_path, "(defun deep () " + lets + "x7" + ")" * DEPTH + ")\n",
                         "(deep)")
    assert code == 0
    assert out.strip() == "value: 7"


def test_a_plan_nested_10000_deep_is_analysed(capsys, tmp_path):
    lets = "".join(f"(let ((x{i} {i})) " for i in range(DEPTH))
    path = tmp_path / "deep.lisp"
    path.write_text("(cpl:def-cram-function deep-plan () " + lets
                    + "(exe:perform (desig:a motion (type going)))" + ")" * DEPTH + ")\n")
    code = main(["check", str(path), "--all-plans", "--quiet"])
    assert code == 1
    assert "escapes CL-USER:DEEP-PLAN" in capsys.readouterr().out


def test_nesting_past_what_the_stack_holds_is_an_error_not_a_crash(capsys, tmp_path):
    depth = 400_000
    path = tmp_path / "deeper.lisp"
    path.write_text("(defparameter *d* '" + "(" * depth + ")" * depth + ")\n")
    code = main(["eval", str(path), "--expr", "1"])
    err = capsys.readouterr().err
    assert code == 2
    assert f"{path}:1:" in err and "nested too deeply" in err
