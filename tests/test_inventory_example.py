"""The bundled example plan system reads and inventories end to end."""

from pathlib import Path

import pytest

from cram_sfi.loader import load_paths
from cram_sfi.loader.inventory import inventory_report, render_json

# A small multi-package plan system with known contents (the first bundled example).
EXAMPLE = Path(__file__).parent / "data" / "inventory_plans"


@pytest.fixture(scope="module")
def result():
    return load_paths([str(EXAMPLE / "fetch-and-deliver.asd")])


def names(result, kind):
    return [d.name.name for d in result.definitions if d.kind == kind]


def test_example_loads_without_errors(result):
    assert not result.has_errors


def test_example_files_come_in_asd_order(result):
    assert [Path(source.path).name for source in result.files] == [
        "package.lisp", "failures.lisp", "groundings.lisp", "plans.lisp"]


def test_example_packages_and_nicknames(result):
    assert result.registry.find("FD-FAIL").name == "FETCH-AND-DELIVER-FAILURES"
    assert result.registry.find("FD-PLANS") is result.registry.find("FDP")


def test_example_plans(result):
    assert names(result, "plan") == ["FETCH-OBJECT", "PICK-UP", "DELIVER-OBJECT",
                                     "FETCH-AND-DELIVER"]


def test_example_conditions_and_their_parents(result):
    parents = {d.name.name: [p.qualified_name() for p in d.details["parents"]]
               for d in result.definitions if d.kind == "condition"}
    assert parents["HAND-OVER-FAILED"] == ["FETCH-AND-DELIVER-FAILURES:DELIVERY-FAILED",
                                           "CPL:SIMPLE-PLAN-FAILURE"]


def test_example_conditions_are_the_ones_plans_signal(result):
    [fetch] = [d for d in result.definitions if d.name.name == "FETCH-OBJECT"]
    condition = next(d.name for d in result.definitions if d.kind == "condition")
    assert fetch.details["package"].find_symbol("OBJECT-UNREACHABLE") is condition


def test_example_fact_group_rules(result):
    [group] = [d for d in result.definitions if d.kind == "fact-group"]
    assert len(group.details["rules"]) == 2


def test_example_feature_blocks_are_honoured(result):
    assert "SHOW" not in names(result, "function")
    assert names(result, "other") == []


def test_example_directory_and_asd_give_the_same_inventory(result):
    by_directory = inventory_report(load_paths([str(EXAMPLE)]))
    assert render_json(by_directory) == render_json(inventory_report(result))
