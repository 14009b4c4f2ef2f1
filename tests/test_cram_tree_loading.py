"""The real CRAM tree reads and loads unmodified (skipped when CRAM_ROOT, the root of a CRAM
checkout, is not set)."""

from __future__ import annotations

import pytest

from cram_sfi.cli import main
from cram_sfi.explorer import Session
from cram_sfi.loader.systems import system_search
from cram_tree import cram_root

FETCH_DELIVER = "cram_pr2/cram_pr2_fetch_deliver_plans/cram-pr2-fetch-deliver-plans.asd"

# The pure Common Lisp libraries of cram_3rdparty that CRAM's systems depend on, by system.
LIBRARIES = ["alexandria", "split-sequence", "cl-utilities", "metabang-bind", "iterate",
             "lisp-unit", "yason", "fiveam", "float-features", "named-readtables",
             "alexandria-tests", "trivial-features-tests", "metabang-bind-test",
             "cl-ppcre"]  # it compiles regexes while loading, changing lists in place

# CRAM's own systems that once stopped on a general gap, each loaded alone from the tree.
CRAM_SYSTEMS = ["cram-designators-test", "cram-process-modules-test", "cram-commander",
                "cram-cloud-logger", "cram-language-designator-support", "cram-language-tests",
                "cram-prolog-tests", "cram-beginner-tutorial"]


def load_errors(paths: list[str], names: list[str] = ()) -> list[str]:
    loaded = Session().load(paths, systems=system_search([str(cram_root())], list(names)))
    return [str(d) for d in loaded.diagnostics if d.severity == "error"]


def test_every_cram_file_outside_the_libraries_reads(capsys):
    root = cram_root()
    files = sorted(str(path) for path in root.rglob("*.lisp")
                   if "cram_3rdparty" not in path.relative_to(root).parts)
    assert len(files) == 514
    assert main(["inventory", *files]) == 0, capsys.readouterr().err


@pytest.mark.parametrize("library", LIBRARIES)
def test_a_library_system_loads_from_its_source(library):
    assert load_errors([], [library]) == []


@pytest.mark.parametrize("system", CRAM_SYSTEMS)
def test_a_cram_system_loads_from_its_source(system):
    assert load_errors([], [system]) == []


def test_the_fetch_and_deliver_plans_load_with_everything_they_depend_on():
    assert load_errors([str(cram_root() / FETCH_DELIVER)]) == []
