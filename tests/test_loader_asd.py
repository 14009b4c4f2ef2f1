"""ASDF .asd files are read, never evaluated: their :components tree gives the files in order."""

import pytest

from cram_sfi.loader import load_paths


def write(directory, files):
    for name, text in files.items():
        path = directory / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def loaded_names(tmp_path, asd_text, files, **options):
    write(tmp_path, {"system.asd": asd_text, **{name: "" for name in files}})
    result = load_paths([str(tmp_path / "system.asd")], **options)
    return [source.path.removeprefix(str(tmp_path) + "/") for source in result.files], result


def asd_errors(tmp_path, asd_text, files=()):
    _names, result = loaded_names(tmp_path, asd_text, files)
    return [(d.code, d.message) for d in result.diagnostics if d.severity == "error"]


def test_files_in_written_order(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components ((:file "b") (:file "a")))',
                            ["a.lisp", "b.lisp"])
    assert names == ["b.lisp", "a.lisp"]


def test_module_is_a_subdirectory(tmp_path):
    names, _ = loaded_names(
        tmp_path, '(asdf:defsystem :s :serial t :components ((:file "package") '
                  '(:module "src" :components ((:file "plans")))))',
        ["package.lisp", "src/plans.lisp"])
    assert names == ["package.lisp", "src/plans.lisp"]


def test_module_pathname_overrides_its_name(tmp_path):
    names, _ = loaded_names(
        tmp_path, '(defsystem "s" :components ((:module "plans" :pathname "source/plans" '
                  ':components ((:file "a")))))', ["source/plans/a.lisp"])
    assert names == ["source/plans/a.lisp"]


def test_empty_module_pathname_means_the_same_directory(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components ((:module "m" :pathname "" '
                                      ':components ((:file "a")))))', ["a.lisp"])
    assert names == ["a.lisp"]


def test_system_pathname(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :pathname "src" :components ((:file "a")))',
                            ["src/a.lisp"])
    assert names == ["src/a.lisp"]


def test_file_pathname(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components ((:file "a" :pathname "b")))',
                            ["b.lisp"])
    assert names == ["b.lisp"]


def test_symbol_component_names_are_lower_case(tmp_path):
    names, _ = loaded_names(tmp_path, "(defsystem :s :components ((:file #:plans)))",
                            ["plans.lisp"])
    assert names == ["plans.lisp"]


def test_depends_on_puts_dependencies_first(tmp_path):
    names, _ = loaded_names(
        tmp_path, '(defsystem "s" :components ((:file "plans" :depends-on ("package")) '
                  '(:file "package")))', ["plans.lisp", "package.lisp"])
    assert names == ["package.lisp", "plans.lisp"]


def test_if_feature_is_tested(tmp_path):
    names, _ = loaded_names(
        tmp_path, '(defsystem "s" :components ((:file "pr2" :if-feature :pr2) '
                  '(:file "sim" :if-feature (:not :pr2))))', ["pr2.lisp", "sim.lisp"])
    assert names == ["sim.lisp"]


def test_reader_features_apply_inside_the_asd(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components (#+ros (:file "ros") '
                                      '#-ros (:file "plain")))', ["ros.lisp", "plain.lisp"])
    assert names == ["ros.lisp"]


def test_static_files_are_ignored(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components ((:static-file "README") '
                                      '(:file "a")))', ["a.lisp"])
    assert names == ["a.lisp"]


def test_every_system_in_the_file(tmp_path):
    names, _ = loaded_names(tmp_path, '(defsystem "s" :components ((:file "a")))\n'
                                      '(defsystem "s/tests" :components ((:file "t")))',
                            ["a.lisp", "t.lisp"])
    assert names == ["a.lisp", "t.lisp"]


def test_asd_with_its_own_package(tmp_path):
    names, result = loaded_names(
        tmp_path, "(defpackage :s-system (:use :cl :asdf))\n(in-package :s-system)\n"
                  '(defsystem "s" :components ((:file "a")))', ["a.lisp"])
    assert names == ["a.lisp"]
    assert result.diagnostics == []


def test_asd_packages_stay_out_of_the_plans_registry(tmp_path):
    _names, result = loaded_names(tmp_path, '(asdf:defsystem "s" :components ((:file "a")))',
                                  ["a.lisp"])
    assert result.registry.find("ASDF") is None


def test_reader_error_in_the_asd(tmp_path):
    [(code, message)] = asd_errors(tmp_path, '(defsystem "s" :components ((:file "a"))')
    assert code == "reader-error" and "expected ')'" in message


def test_asd_without_defsystem(tmp_path):
    [(code, message)] = asd_errors(tmp_path, "(in-package :asdf-user)")
    assert code == "asd-error" and "no defsystem" in message


@pytest.mark.parametrize(("asd_text", "expected"), [
    ('(defsystem "s" :components "a")', ":components must be a list"),
    ('(defsystem "s" :components ((:file "a") :oops))', "a component must be a list"),
    ('(defsystem "s" :components ((:file "missing")))', "missing.lisp does not exist"),
    ('(defsystem "s" :components ((:file 42)))', "needs a name"),
    ('(defsystem "s" :components)', "must be pairs"),
    ('(defsystem "s" "components" ())', "expected a keyword"),
    ('(defsystem "s" :pathname 42 :components ())', ":pathname of s must be a string"),
    ('(defsystem "s" :components ((:file "a" :if-feature 3)))', "invalid feature expression"),
    ('(defsystem "s" :components ((:file "a" :depends-on ("b")) (:file "b" :depends-on ("a"))))',
     "circular :depends-on"),
])
def test_broken_asd(tmp_path, asd_text, expected):
    write(tmp_path, {"a.lisp": "", "b.lisp": ""})
    errors = asd_errors(tmp_path, asd_text)
    assert errors and errors[0][0] == "asd-error"
    assert expected in errors[0][1]


def test_broken_component_does_not_hide_the_others(tmp_path):
    names, result = loaded_names(
        tmp_path, '(defsystem "s" :components ((:file "missing") (:file "a")))', ["a.lisp"])
    assert names == ["a.lisp"]
    assert result.has_errors


def test_asd_error_points_into_the_asd(tmp_path):
    _names, result = loaded_names(tmp_path, '(defsystem "s"\n  :components ((:file "gone")))',
                                  [])
    [diagnostic] = result.diagnostics
    assert str(diagnostic).startswith(f"{tmp_path / 'system.asd'}:2:15: error: ")


def test_a_component_of_an_extensions_type_is_a_warning_and_not_loaded(tmp_path):
    names, result = loaded_names(
        tmp_path, '(defsystem "s" :components ((:cffi-grovel-file "g") (:file "a")))',
        ["a.lisp", "g.lisp"])
    [diagnostic] = result.diagnostics
    assert names == ["a.lisp"]
    assert (diagnostic.severity, diagnostic.code) == ("warning", "unsupported-component")
    assert "the component g is of type cffi-grovel-file" in diagnostic.message


def test_a_read_time_value_in_the_asd_is_unknown_but_the_system_is_read(tmp_path):
    names, result = loaded_names(
        tmp_path, '(defsystem "s" :version #.(read-version) :components ((:file "a")))',
        ["a.lisp"])
    assert names == ["a.lisp"] and result.diagnostics == []


def test_a_structure_cannot_be_read_in_the_asd(tmp_path):
    [(code, message)] = asd_errors(tmp_path, '(defsystem "s" :version #S(v :n 1))')
    assert code == "reader-error" and "#S cannot be read in an .asd file" in message


def test_a_components_feature_dependency_counts_when_the_feature_holds(tmp_path):
    names, _ = loaded_names(
        tmp_path, '(defsystem "s" :components ((:file "plans" :depends-on '
                  '((:feature :sbcl "package") (:feature :nope "extra"))) (:file "package") '
                  '(:file "extra")))', ["plans.lisp", "package.lisp", "extra.lisp"])
    assert names == ["package.lisp", "plans.lisp", "extra.lisp"]
