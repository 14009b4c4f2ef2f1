"""The command line's system options: --systems DIR, --system NAME, CL_SOURCE_REGISTRY."""

from __future__ import annotations

import json
from pathlib import Path

from cram_sfi.cli import main

GRAPH = Path(__file__).parent / "data" / "asdf_systems" / "graph"


def inventory(capsys, *argv) -> tuple[int, dict, str]:
    code = main(["inventory", "--format", "json", *argv])
    captured = capsys.readouterr()
    return code, json.loads(captured.out) if captured.out else {}, captured.err


def system_names(report: dict) -> list[str]:
    return [system["name"] for system in report["systems"]]


def test_a_system_is_loaded_by_name_from_a_systems_directory(capsys, monkeypatch):
    monkeypatch.delenv("CL_SOURCE_REGISTRY", raising=False)
    code, report, _err = inventory(capsys, "--systems", str(GRAPH), "--system", "lib")
    assert code == 0 and system_names(report) == ["util", "lib"]


def test_the_source_registry_variable_says_where_systems_are(capsys, monkeypatch):
    monkeypatch.setenv("CL_SOURCE_REGISTRY", f"{GRAPH}//:")
    code, report, _err = inventory(capsys, "--system", "util")
    assert code == 0 and report["systems"] == [
        {"name": "util", "resolution": "source", "asd": str(GRAPH / "util" / "util.asd"),
         "needed_by": []}]


def test_the_text_inventory_lists_the_systems_in_load_order(capsys, monkeypatch):
    monkeypatch.delenv("CL_SOURCE_REGISTRY", raising=False)
    main(["inventory", "--systems", str(GRAPH), "--system", "lib", "--system", "gone"])
    text = capsys.readouterr().out
    assert "systems in load order (2 source, 0 substitute, 1 missing):\n" \
           "  util  source      " in text
    assert "  gone  missing     needed by --system" in text


def test_without_paths_or_systems_the_input_is_bad(capsys):
    assert main(["inventory"]) == 2
    assert "give the plans to read: PATH... or --system NAME" in capsys.readouterr().err


def test_a_bad_source_registry_variable_is_bad_input(capsys, monkeypatch):
    monkeypatch.setenv("CL_SOURCE_REGISTRY", "(:source-registry (:include \"x\"))")
    assert main(["inventory", "--system", "util"]) == 2
    assert "CL_SOURCE_REGISTRY: unsupported directive" in capsys.readouterr().err


def test_eval_loads_a_system_by_name_first(capsys, monkeypatch):
    monkeypatch.delenv("CL_SOURCE_REGISTRY", raising=False)
    code = main(["eval", "--systems", str(GRAPH), "--system", "lib", "--expr", "(util-loaded)"])
    assert code == 0 and capsys.readouterr().out.strip() == "value: T"


def test_check_analyses_a_plan_of_a_system_named_on_the_command_line(capsys, tmp_path,
                                                                     monkeypatch):
    monkeypatch.delenv("CL_SOURCE_REGISTRY", raising=False)
    (tmp_path / "plans").mkdir()
    (tmp_path / "plans" / "plans.asd").write_text(
        '(defsystem "plans" :depends-on ("cram-language") :components ((:file "plans")))')
    (tmp_path / "plans" / "plans.lisp").write_text("(cpl:def-cram-function idle () 1)")
    code = main(["check", "--systems", str(tmp_path), "--system", "plans", "--plan", "idle",
                 "--quiet"])
    assert code == 0 and "proven" in capsys.readouterr().out
