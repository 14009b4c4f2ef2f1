"""Running CPL programs under SBCL (with the shim) and under cram-sfi, and comparing them.

An outcome is one line of text, the same on both sides: ``value: <prin1 of the value>``
or ``condition: PACKAGE:NAME``. cram-sfi must reach exactly one outcome, completely.
Its printer may break long lists over lines, so runs of whitespace count as one space
(the programs print no strings).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path

SHIM_DIR = Path(__file__).resolve().parent
DRIVER = SHIM_DIR / "driver.lisp"
HEADER = ";;; program:"


def sbcl_path() -> str | None:
    return shutil.which("sbcl")


def run_sbcl(programs: dict[str, str], compile: bool = False) -> dict[str, str]:
    """SBCL's outcome of every program, by name, from one run of the driver."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "programs.lisp"
        path.write_text("".join(f"{HEADER} {name}\n{text}\n" for name, text in programs.items()),
                        encoding="utf-8")
        args = [sbcl_path() or "sbcl", "--script", str(DRIVER), str(path)]
        proc = subprocess.run(args + ["compile"] * compile, capture_output=True, text=True,
                              encoding="utf-8", timeout=1800)
    if proc.returncode != 0:
        raise RuntimeError(f"{DRIVER.name} failed ({proc.returncode}):\n{proc.stderr}")
    outcomes = {}
    for line in proc.stdout.splitlines():
        name, _, outcome = line.partition("\t")
        outcomes[name] = re.sub(r"\\(.)", lambda m: {"t": "\t", "n": "\n"}.get(m[1], m[1]),
                                outcome)
    return outcomes


def run_cram_sfi(source: str, filename: str) -> str:
    """cram-sfi's outcome of `source`; anything but one complete outcome is described."""
    from cram_sfi.explorer import evaluate_source

    result = evaluate_source(source, filename=filename)
    outcomes = [f"{o.kind}: {' '.join(o.printed.split())}" for o in result.outcomes]
    if len(outcomes) == 1 and result.complete:
        return outcomes[0]
    reasons = "; ".join(result.incomplete_reasons) or "complete"
    return f"{len(outcomes)} outcomes ({reasons}): " + " | ".join(outcomes)


# -- explaining a disagreement


def read_printed(text: str):
    """A printed value as nested lists of atom strings (enough for the programs' values)."""
    tokens = re.findall(r'"(?:[^"\\]|\\.)*"|[()]|[^\s()"]+', text)
    stack: list[list] = [[]]
    for token in tokens:
        if token == "(":
            stack.append([])
        elif token == ")" and len(stack) > 1:
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(token)
    return stack[0][0] if len(stack) == 1 and len(stack[0]) == 1 else text


def _log(outcome: str) -> list | None:
    value = read_printed(outcome.removeprefix("value: "))
    if outcome.startswith("value: ") and isinstance(value, list) and len(value) == 3 \
            and isinstance(value[2], list):
        return value[2]
    return None


def _atom(item) -> str:
    return item if isinstance(item, str) else "(" + " ".join(map(_atom, item)) + ")"


def explain(program: str, expected: str, actual: str,
            labels: tuple[str, str] = ("SBCL", "cram-sfi")) -> str:
    """The program, both outcomes, and (for two logs) the logs side by side."""
    left_label, right_label = labels
    width = max(map(len, labels)) + 2
    lines = ["--- program ---", program.rstrip(), "--- outcomes ---",
             f"{left_label + ':':<{width}}{expected}", f"{right_label + ':':<{width}}{actual}"]
    ours, theirs = _log(expected), _log(actual)
    if ours is not None and theirs is not None:
        lines += ["--- logs, side by side ---", f"{'#':>4}  {left_label:<24}{right_label}"]
        for i in range(max(len(ours), len(theirs))):
            left = _atom(ours[i]) if i < len(ours) else ""
            right = _atom(theirs[i]) if i < len(theirs) else ""
            mark = "" if left == right else "   <-- differs"
            lines.append(f"{i:>4}  {left:<24}{right}{mark}")
    return "\n".join(lines)
