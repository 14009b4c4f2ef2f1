"""Every .lisp file of the real CRAM tree reads (CRAM_ROOT names it), but for what only a
loader that runs code can read: `#.`, and syntax the files themselves define while loading."""

import os
from pathlib import Path

import pytest

from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.loader import apply_defpackage, apply_in_package
from cram_sfi.reader import EOF, Reader, ReaderError
from cram_sfi.reader.packages import operator_name

CRAM_ROOT = os.environ.get("CRAM_ROOT")

pytestmark = pytest.mark.skipif(
    not CRAM_ROOT, reason="CRAM_ROOT is not set (it names the CRAM source tree to read)")

NEEDS_A_LOADER = "needs a loader that runs code"
# Dispatch syntax a file defines with set-dispatch-macro-character while it is loaded.
DEFINED_WHILE_LOADING = {"#L": "iterate"}


def read_file(path: Path) -> None:
    registry = PackageRegistry()
    reader = Reader(path.read_text(encoding="utf-8", errors="replace"), str(path), registry)
    while (form := reader.read()) is not EOF:
        if operator_name(form) == "IN-PACKAGE":
            reader.package = apply_in_package(form, registry, reader.last_span)
        elif operator_name(form) == "DEFPACKAGE":
            apply_defpackage(form, registry, reader.last_span)


def is_script(path: Path) -> bool:
    """A file starting with #! is a shell script (SBCL's LOAD cannot read it either)."""
    with path.open("rb") as file:
        return file.read(2) == b"#!"


def needs_a_loader(problem: ReaderError) -> bool:
    if NEEDS_A_LOADER in problem.message:
        return True
    return any(f"unknown # syntax {syntax}:" in problem.message
               for syntax in DEFINED_WHILE_LOADING)


def test_every_corpus_file_reads_but_for_what_needs_a_loader():
    files = sorted(path for path in Path(CRAM_ROOT).rglob("*.lisp") if not is_script(path))
    assert files, f"no .lisp files under {CRAM_ROOT}"
    unreadable = []
    for path in files:
        try:
            read_file(path)
        except ReaderError as problem:
            if not needs_a_loader(problem):
                unreadable.append(str(problem))
    assert unreadable == []
