"""ASDF systems resolved by name, as ASDF resolves them: the registry (--systems,
CL_SOURCE_REGISTRY), dependency order, dependency forms, substitutes, missing systems,
duplicates and cycles. Fixtures: tests/data/asdf_systems/."""

from __future__ import annotations

from pathlib import Path

import pytest

from cram_sfi.diagnostics import InputError
from cram_sfi.loader import load_paths
from cram_sfi.loader.model import Resolution
from cram_sfi.loader.systems import (
    SearchDirectory,
    SystemSearch,
    source_registry_directories,
    system_search,
)

DATA = Path(__file__).parent / "data" / "asdf_systems"
GRAPH = DATA / "graph"
APP = GRAPH / "app" / "app.asd"


def load(paths=(), names=(), directories=(GRAPH,), features=None):
    search = SystemSearch(tuple(SearchDirectory(Path(d)) for d in directories), tuple(names))
    options = {} if features is None else {"features": frozenset(features)}
    return load_paths([str(path) for path in paths], systems=search, **options)


def loaded_files(result, root: Path = DATA) -> list[str]:
    return [str(Path(source.path).relative_to(root)) for source in result.files]


def resolutions(result) -> list[tuple[str, str]]:
    return [(system.name, system.resolution.value) for system in result.systems]


def codes(result) -> list[str]:
    return [diagnostic.code for diagnostic in result.diagnostics]


# -- dependency order --------------------------------------------------------------------------

def test_dependencies_load_first_each_once_in_written_order():
    result = load([APP])
    assert loaded_files(result, GRAPH) == [
        "builder/builder.lisp", "util/util.lisp", "lib/src/package.lisp",
        "lib/src/pieces/part.lisp", "lib/src/code.lisp", "lib/src/native.lisp",
        "sbcl-only/sbcl-only.lisp", "optional/optional.lisp", "app/app.lisp", "app/tests.lisp"]
    assert not result.has_errors


def test_systems_are_listed_in_load_order_with_their_resolution():
    assert resolutions(load([APP])) == [
        ("builder", "source"), ("util", "source"), ("lib", "source"),
        ("sbcl-only", "source"), ("sb-posix", "substitute"), ("optional", "source"),
        ("app", "source"), ("app/tests", "source")]


def test_who_needs_a_system_is_recorded():
    util = next(system for system in load([APP]).systems if system.name == "util")
    assert util.needed_by == ("lib", "app")


def test_defsystem_depends_on_comes_before_depends_on():
    names = [system.name for system in load([APP]).systems]
    assert names.index("builder") < names.index("util")


def test_a_secondary_system_is_found_in_its_primary_asd():
    result = load(names=["app/tests"], directories=[GRAPH])
    assert [system.name for system in result.systems][-2:] == ["app", "app/tests"]


def test_a_system_named_on_the_command_line_is_found_in_the_search_directories():
    result = load(names=["lib"], directories=[GRAPH])
    assert resolutions(result) == [("util", "source"), ("lib", "source")]


def test_named_systems_load_before_the_paths():
    result = load([GRAPH / "optional" / "optional.lisp"], names=["util"], directories=[GRAPH])
    assert loaded_files(result, GRAPH) == ["util/util.lisp", "optional/optional.lisp"]


# -- components ---------------------------------------------------------------------------------

def test_serial_components_follow_the_one_written_before(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :serial t :components '
                                    '((:file "a" :depends-on ("b")) (:file "b")))')
    for name in ("a", "b"):
        (tmp_path / f"{name}.lisp").write_text("")
    result = load([tmp_path / "s.asd"])
    [message] = [d.message for d in result.diagnostics if d.severity == "error"]
    assert "circular :depends-on: a -> b -> a" in message


def test_module_and_system_pathnames_name_directories():
    files = loaded_files(load([GRAPH / "lib" / "lib.asd"]), GRAPH)
    assert "lib/src/pieces/part.lisp" in files


def test_pathnames_name_directories_and_files(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :pathname #p"src/" :components '
                                    '((:module "m" :pathname #p"sub/" :components '
                                    '((:file "a" :pathname #p"b.lisp")))))')
    (tmp_path / "src" / "sub").mkdir(parents=True)
    (tmp_path / "src" / "sub" / "b.lisp").write_text("")
    assert loaded_files(load([tmp_path / "s.asd"]), tmp_path) == ["src/sub/b.lisp"]


def test_a_systems_pathname_counts_by_its_directory_part(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :pathname #p"src/ignored" '
                                    ':components ((:file "a")))')
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "a.lisp").write_text("")
    assert loaded_files(load([tmp_path / "s.asd"]), tmp_path) == ["src/a.lisp"]


def test_a_files_pathname_gives_its_directory_name_and_type(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :components ((:module "m" :components '
                                    '((:file "a" :pathname #p"../up/b.lsp")))))')
    (tmp_path / "up").mkdir()
    (tmp_path / "up" / "b.lsp").write_text("")
    result = load([tmp_path / "s.asd"])
    assert loaded_files(result, tmp_path) == ["up/b.lsp"] and result.diagnostics == []


def test_a_files_pathname_without_a_type_is_a_lisp_file(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :components ((:file "a" :pathname #p"b")))')
    (tmp_path / "b.lisp").write_text("")
    assert loaded_files(load([tmp_path / "s.asd"]), tmp_path) == ["b.lisp"]


def test_a_wild_pathname_is_an_error(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :pathname #p"*/" :components ())')
    [error] = [d for d in load([tmp_path / "s.asd"]).diagnostics if d.severity == "error"]
    assert ":pathname of s: a wild or unknown directory part" in error.message


# -- features -----------------------------------------------------------------------------------

def test_features_choose_components_and_dependencies():
    result = load([APP], features={"COMMON-LISP"})
    files = loaded_files(result, GRAPH)
    assert "lib/src/plain.lisp" in files
    assert not {"lib/src/code.lisp", "lib/src/native.lisp", "sbcl-only/sbcl-only.lisp"} \
        & set(files)


def test_a_feature_dependency_that_does_not_hold_is_not_needed():
    result = load([APP], features={"COMMON-LISP"})
    assert "never" in [system.name for system in result.systems]
    assert "sbcl-only" not in [system.name for system in result.systems]


# -- dependency forms ---------------------------------------------------------------------------

def test_a_version_dependency_names_its_system():
    util = next(system for system in load([APP]).systems if system.name == "util")
    assert "app" in util.needed_by


def test_a_require_dependency_is_the_hosts_module():
    sb_posix = next(system for system in load([APP]).systems if system.name == "sb-posix")
    assert sb_posix.resolution is Resolution.SUBSTITUTE


@pytest.mark.parametrize(("dependency", "expected"), [
    ("42", "a dependency must be a system name"),
    ("(:version)", "a dependency must be a system name"),
    ("(:feature 3 \"x\")", "a (:feature ...) dependency: invalid feature expression"),
])
def test_a_malformed_dependency_is_an_error(tmp_path, dependency, expected):
    (tmp_path / "s.asd").write_text(f'(defsystem "s" :depends-on ({dependency}) '
                                    f':components ())')
    [error] = [d for d in load([tmp_path / "s.asd"]).diagnostics if d.severity == "error"]
    assert error.code == "asd-error" and expected in error.message


def test_a_weak_dependency_is_loaded_when_found_and_ignored_when_not():
    result = load([APP])
    names = [system.name for system in result.systems]
    assert "optional" in names and "absent-optional" not in names
    assert "missing-system" not in codes(result)


# -- missing systems, substitutes ---------------------------------------------------------------

def test_a_missing_system_is_a_warning_naming_it_and_who_needs_it(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :depends-on ("nowhere") '
                                    ':components ((:file "a")))')
    (tmp_path / "a.lisp").write_text("(defun a () t)")
    result = load([tmp_path / "s.asd"])
    [warning] = [d for d in result.diagnostics if d.code == "missing-system"]
    assert warning.severity == "warning"
    assert "system nowhere is not found (needed by s)" in warning.message
    assert loaded_files(result, tmp_path) == ["a.lisp"]
    assert resolutions(result) == [("nowhere", "missing"), ("s", "source")]


def test_a_missing_system_named_on_the_command_line():
    result = load(names=["nowhere"], directories=[GRAPH])
    [warning] = [d for d in result.diagnostics if d.code == "missing-system"]
    assert "needed by the command line (--system)" in warning.message


def test_an_always_substitute_is_not_loaded_even_when_found():
    result = load([DATA / "substitutes" / "user" / "user.asd"], directories=[DATA])
    assert ("cram-language", "substitute") in resolutions(result)
    assert "cram-language/threads.lisp" not in loaded_files(result)


def test_a_fallback_substitute_is_loaded_from_source_when_found():
    result = load([DATA / "substitutes" / "user" / "user.asd"], directories=[DATA])
    assert ("cram-common-failures", "source") in resolutions(result)
    assert "substitutes/cram-common-failures/failures.lisp" in loaded_files(result)


def test_a_fallback_substitute_stands_in_silently_when_not_found(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :depends-on ("cram-common-failures") '
                                    ':components ())')
    result = load([tmp_path / "s.asd"])
    assert resolutions(result) == [("cram-common-failures", "substitute"), ("s", "source")]
    assert result.diagnostics == []


def test_ros_message_systems_are_substitutes(tmp_path):
    (tmp_path / "s.asd").write_text('(defsystem "s" :depends-on ("geometry_msgs-msg" '
                                    '"std_srvs-srv") :components ())')
    assert resolutions(load([tmp_path / "s.asd"]))[:2] == [
        ("geometry_msgs-msg", "substitute"), ("std_srvs-srv", "substitute")]


# -- duplicates, cycles, unreadable .asd files --------------------------------------------------

def test_of_duplicate_systems_the_first_in_sorted_order_wins_with_a_warning():
    result = load([DATA / "duplicates" / "top.asd"])
    assert loaded_files(result) == ["duplicates/one/first.lisp"]
    [warning] = [d for d in result.diagnostics if d.code == "duplicate-system"]
    assert "one/dup.asd" in warning.message and "two/dup.asd" in warning.message


def test_a_dependency_cycle_is_an_error_naming_it():
    result = load([DATA / "cycle" / "a.asd"])
    [error] = [d for d in result.diagnostics if d.severity == "error"]
    assert error.code == "asd-error" and "circular system dependency: a -> b -> c -> a" \
        in error.message


def test_an_unreadable_asd_found_by_searching_is_a_warning(tmp_path):
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "broken.asd").write_text('(defsystem "broken"')
    (tmp_path / "s.asd").write_text('(defsystem "s" :depends-on ("broken") :components ())')
    result = load([tmp_path / "s.asd"])
    assert not result.has_errors
    assert {"reader-error", "missing-system"} <= set(codes(result))


# -- directories given as paths ------------------------------------------------------------------

def test_a_directory_loads_its_systems_in_dependency_order_then_other_files():
    result = load([DATA / "directory"])
    assert loaded_files(result, DATA / "directory") == [
        "y/y.lisp", "x/package.lisp", "x/x.lisp", "scripts/run.lisp"]
    [warning] = [d for d in result.diagnostics if d.code == "file-outside-systems"]
    assert warning.file.endswith("scripts/run.lisp")


def test_a_directory_without_asd_files_loads_every_file_without_warnings():
    result = load([GRAPH / "lib" / "src"])
    assert loaded_files(result, GRAPH) == [
        "lib/src/package.lisp", "lib/src/code.lisp", "lib/src/native.lisp",
        "lib/src/plain.lisp", "lib/src/pieces/part.lisp"]
    assert result.diagnostics == []


# -- where systems are: --systems, CL_SOURCE_REGISTRY --------------------------------------------

def test_source_registry_entries_are_directories_and_trees():
    assert source_registry_directories("/a:/b//::/c/") == [
        SearchDirectory(Path("/a"), depth=0), SearchDirectory(Path("/b")),
        SearchDirectory(Path("/c"), depth=0)]


def test_an_empty_source_registry_entry_inherits_and_is_ignored():
    assert source_registry_directories(":") == []
    assert source_registry_directories("") == []


def test_a_registry_directory_alone_does_not_look_below_it():
    search = system_search([], ["util"], f"{GRAPH}")
    assert resolutions(load_paths([], systems=search)) == [("util", "missing")]


def test_a_registry_tree_looks_below_it():
    search = system_search([], ["util"], f"{GRAPH}//")
    assert resolutions(load_paths([], systems=search)) == [("util", "source")]


def test_systems_directories_come_before_the_source_registry():
    search = system_search([str(DATA / "duplicates" / "two")], ["dup"],
                           f"{DATA / 'duplicates' / 'one'}//")
    assert loaded_files(load_paths([], systems=search)) == ["duplicates/two/second.lisp"]


def test_system_names_are_taken_in_lower_case():
    assert system_search([], ["LIB"]).names == ("lib",)


def test_the_source_registry_configuration_form_lists_trees_and_directories():
    text = '(:source-registry (:tree "/a") (:directory "/b") (:also-exclude "x") ' \
           ':inherit-configuration)'
    assert source_registry_directories(text) == [SearchDirectory(Path("/a")),
                                                 SearchDirectory(Path("/b"), depth=0)]


@pytest.mark.parametrize(("text", "expected"), [
    ("(:tree \"/a\")", "expected (:source-registry directive ...)"),
    ("(:source-registry (:include \"/x.conf\"))", "unsupported directive (:INCLUDE"),
    ("(:source-registry", "expected ')'"),
])
def test_a_bad_source_registry_form_is_an_input_error(text, expected):
    with pytest.raises(InputError) as raised:
        source_registry_directories(text)
    assert expected in str(raised.value)


def test_a_systems_directory_that_does_not_exist_is_an_error(tmp_path):
    result = load_paths([], systems=system_search([str(tmp_path / "gone")], []))
    [error] = result.diagnostics
    assert (error.severity, error.code) == ("error", "missing-path")


def test_a_source_registry_directory_that_does_not_exist_is_skipped(tmp_path):
    result = load_paths([], systems=system_search([], [], f"{tmp_path / 'gone'}//"))
    assert result.diagnostics == []
