"""The Common Lisp conformance suite's plumbing: cases, the SBCL driver, recorded outcomes.

An outcome is a line of text: ``value: <prin1 of the primary value>`` or
``condition: PACKAGE:NAME``, with standard condition classes normalised by
``normalise_condition`` (see README.md).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
CASES_DIR = HERE / "cases"
DRIVER = HERE / "sbcl_driver.lisp"
EXPECTED = HERE / "expected.tsv"

HEADER = ";;; case:"
NAME = re.compile(r"[a-z0-9][a-z0-9-]*")


@dataclass(frozen=True)
class Case:
    file: str  # file name inside cases/, e.g. "closures.lisp"
    name: str
    source: str  # the header line and the case's forms


def load_cases(cases_dir: Path = CASES_DIR) -> list[Case]:
    """Every case of every cases/*.lisp file, in file order; names must be unique."""
    cases: list[Case] = []
    for path in sorted(cases_dir.glob("*.lisp")):
        chunks = re.split(r"^(?=;;; case:)", path.read_text(encoding="utf-8"), flags=re.M)
        for chunk in chunks:
            if chunk.startswith(HEADER):
                name = chunk.splitlines()[0].removeprefix(HEADER).strip()
                cases.append(Case(path.name, name, chunk))
    seen: set[str] = set()
    for case in cases:
        if not NAME.fullmatch(case.name):
            raise ValueError(f"{case.file}: bad case name {case.name!r} (use a-z, 0-9 and -)")
        if case.name in seen:
            raise ValueError(f"{case.file}: duplicate case name {case.name!r}")
        seen.add(case.name)
    return cases


# Standard condition types, most specific first: a condition is reported as the first it is of.
CONDITION_ORDER = (
    "DIVISION-BY-ZERO FLOATING-POINT-OVERFLOW ARITHMETIC-ERROR UNBOUND-VARIABLE"
    " UNDEFINED-FUNCTION UNBOUND-SLOT CELL-ERROR TYPE-ERROR CONTROL-ERROR PROGRAM-ERROR"
    " PACKAGE-ERROR SIMPLE-ERROR ERROR SIMPLE-WARNING WARNING SIMPLE-CONDITION CONDITION"
).split()

# Direct supertypes of the standard condition types (CLHS figure 9-1).
CONDITION_SUPERS = {
    "CONDITION": (),
    "WARNING": ("CONDITION",),
    "STYLE-WARNING": ("WARNING",),
    "SIMPLE-CONDITION": ("CONDITION",),
    "SIMPLE-WARNING": ("SIMPLE-CONDITION", "WARNING"),
    "SERIOUS-CONDITION": ("CONDITION",),
    "STORAGE-CONDITION": ("SERIOUS-CONDITION",),
    "ERROR": ("SERIOUS-CONDITION",),
    "SIMPLE-ERROR": ("SIMPLE-CONDITION", "ERROR"),
    "ARITHMETIC-ERROR": ("ERROR",),
    "DIVISION-BY-ZERO": ("ARITHMETIC-ERROR",),
    "FLOATING-POINT-OVERFLOW": ("ARITHMETIC-ERROR",),
    "FLOATING-POINT-UNDERFLOW": ("ARITHMETIC-ERROR",),
    "FLOATING-POINT-INEXACT": ("ARITHMETIC-ERROR",),
    "FLOATING-POINT-INVALID-OPERATION": ("ARITHMETIC-ERROR",),
    "CELL-ERROR": ("ERROR",),
    "UNBOUND-VARIABLE": ("CELL-ERROR",),
    "UNDEFINED-FUNCTION": ("CELL-ERROR",),
    "UNBOUND-SLOT": ("CELL-ERROR",),
    "TYPE-ERROR": ("ERROR",),
    "SIMPLE-TYPE-ERROR": ("SIMPLE-CONDITION", "TYPE-ERROR"),
    "CONTROL-ERROR": ("ERROR",),
    "PROGRAM-ERROR": ("ERROR",),
    "PACKAGE-ERROR": ("ERROR",),
    "FILE-ERROR": ("ERROR",),
    "PRINT-NOT-READABLE": ("ERROR",),
    "PARSE-ERROR": ("ERROR",),
    "STREAM-ERROR": ("ERROR",),
    "END-OF-FILE": ("STREAM-ERROR",),
    "READER-ERROR": ("PARSE-ERROR", "STREAM-ERROR"),
}

PACKAGE_NICKNAMES = {"CL": "COMMON-LISP", "CL-USER": "COMMON-LISP-USER"}


def _supertypes(name: str) -> set[str]:
    found = {name}
    for parent in CONDITION_SUPERS.get(name, ()):
        found |= _supertypes(parent)
    return found


def normalise_condition(printed: str) -> str:
    """``PACKAGE:NAME`` of a condition class, a standard class replaced as in CONDITION_ORDER."""
    package, _, name = printed.partition(":")
    package = PACKAGE_NICKNAMES.get(package, package)
    name = name.lstrip(":")
    if package == "COMMON-LISP" and name in CONDITION_SUPERS:
        supertypes = _supertypes(name)
        name = next(n for n in CONDITION_ORDER if n in supertypes)
    return f"{package}:{name}"


def outcome_line(kind: str, printed: str) -> str:
    """An outcome as the driver writes it (before escaping)."""
    if kind == "condition":
        return f"condition: {normalise_condition(printed)}"
    return f"{kind}: {printed}"


_ESCAPES = {"\\": "\\", "t": "\t", "n": "\n"}


def parse_outcomes(text: str) -> dict[str, str]:
    """The outcomes of the driver's output or of expected.tsv, by case name.

    Lines starting with ``#`` are comments.  Outcomes are unescaped and condition names
    normalised, so that they compare equal to ``outcome_line`` of the machine's outcome.
    """
    outcomes: dict[str, str] = {}
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        name, _, outcome = line.partition("\t")
        outcome = re.sub(r"\\(.)", lambda m: _ESCAPES[m.group(1)], outcome)
        kind, _, printed = outcome.partition(": ")
        outcomes[name] = outcome_line(kind, printed)
    return outcomes


def sbcl_path() -> str | None:
    return shutil.which("sbcl")


def sbcl_version(sbcl: str) -> str:
    return subprocess.run([sbcl, "--version"], capture_output=True, text=True).stdout.strip()


def run_driver(sbcl: str) -> str:
    """The driver's output (one ``name<TAB>outcome`` line per case) for every case."""
    proc = subprocess.run(
        [sbcl, "--script", str(DRIVER), str(CASES_DIR)],
        capture_output=True,
        text=True,
        encoding="utf-8",
        timeout=600,
    )
    if proc.returncode != 0:
        raise RuntimeError(f"{DRIVER.name} failed ({proc.returncode}):\n{proc.stderr}")
    return proc.stdout
