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


def test_iterate_reads_with_its_own_sharp_l_when_loaded_form_by_form():
    """iterate.lisp defines #L with set-dispatch-macro-character at compile time and uses it
    further down: read and evaluate form by form, every #L reads (whatever loading does)."""
    from cram_sfi.explorer import Session, TopLevelForms
    from cram_sfi.machine.machine import Machine
    from cram_sfi.machine.reading import configure_reader, state_hooks

    session = Session()
    source = Path(CRAM_ROOT) / "cram_3rdparty" / "iterate" / "src"
    text = (source / "package.lisp").read_text() + (source / "iterate.lisp").read_text()
    reader = Reader(text, "iterate.lisp", session.registry,
                    hooks=state_hooks(session.image, session.solver, session))
    sharp_l_uses = 0
    while True:
        configure_reader(reader, Machine(session.image, session.solver, session.state))
        start = reader.position
        form = reader.read()
        if form is EOF:
            break
        sharp_l_uses += text.count("#L(", start, reader.position)
        if operator_name(form) == "IN-PACKAGE":
            reader.package = apply_in_package(form, session.registry, reader.last_span)
        elif operator_name(form) == "DEFPACKAGE":
            apply_defpackage(form, session.registry, reader.last_span)
        results = session.run(TopLevelForms(((form, reader.package),))).results
        if len(results) == 1 and results[0].kind == "value":
            session.state = results[0].state.with_changes(
                node=None, kont=session.state.kont, env=(), mv=None, site=None, trace=None)
    assert sharp_l_uses > 10
