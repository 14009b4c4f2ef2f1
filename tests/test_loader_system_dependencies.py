"""An .asd's system-level :depends-on loads first the systems defined by .asd files below its
folder, or in the systems directories."""

from __future__ import annotations

from cram_sfi.loader import load_paths
from cram_sfi.loader.systems import system_search


def write_system(folder, name: str, depends_on: str, defines: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.asd").write_text(
        f'(defsystem "{name}" :depends-on ({depends_on}) :components ((:file "code")))\n')
    (folder / "code.lisp").write_text(f"(defun {defines} () t)\n")


def loaded_functions(path, systems_folder=None) -> list[str]:
    """The functions loading `path` defines, in order (with `--systems systems_folder`)."""
    search = system_search([str(systems_folder)], []) if systems_folder else None
    result = load_paths([str(path)], **({"systems": search} if search else {}))
    return [d.name.name for d in result.definitions if d.kind == "function"]


def test_a_dependency_below_the_systems_folder_is_loaded_first(tmp_path):
    write_system(tmp_path, "top", '"base"', "top-fn")
    write_system(tmp_path / "base", "base", "", "base-fn")
    assert loaded_functions(tmp_path / "top.asd") == ["BASE-FN", "TOP-FN"]


def test_a_sibling_system_is_found_in_the_systems_directories(tmp_path):
    write_system(tmp_path / "app", "app", '#:lib', "app-fn")
    write_system(tmp_path / "lib", "lib", "", "lib-fn")
    assert loaded_functions(tmp_path / "app" / "app.asd", tmp_path) == ["LIB-FN", "APP-FN"]


def test_a_sibling_system_is_not_looked_for_beside_the_folder(tmp_path):
    write_system(tmp_path / "app", "app", '#:lib', "app-fn")
    write_system(tmp_path / "lib", "lib", "", "lib-fn")
    assert loaded_functions(tmp_path / "app" / "app.asd") == ["APP-FN"]


def test_dependencies_nobody_defines_nearby_are_not_an_error(tmp_path):
    write_system(tmp_path, "top", '"cram-language" "cl-transforms"', "top-fn")
    result = load_paths([str(tmp_path / "top.asd")])
    assert not result.has_errors
    assert [d.name.name for d in result.definitions if d.kind == "function"] == ["TOP-FN"]


def test_a_system_shared_by_two_dependents_is_loaded_once(tmp_path):
    write_system(tmp_path, "top", '"left" "right"', "top-fn")
    write_system(tmp_path / "left", "left", '"base"', "left-fn")
    write_system(tmp_path / "right", "right", '"base"', "right-fn")
    write_system(tmp_path / "base", "base", "", "base-fn")
    assert loaded_functions(tmp_path / "top.asd") == ["BASE-FN", "LEFT-FN", "RIGHT-FN",
                                                      "TOP-FN"]


def test_the_dependencies_of_a_substitute_found_on_disk_are_loaded_from_source(tmp_path):
    write_system(tmp_path / "app", "app", '"cram-designators"', "app-fn")
    write_system(tmp_path / "designators", "cram-designators", '"helpers"', "never-loaded")
    write_system(tmp_path / "helpers", "helpers", "", "helper-fn")
    assert loaded_functions(tmp_path / "app" / "app.asd", tmp_path) == ["HELPER-FN", "APP-FN"]
