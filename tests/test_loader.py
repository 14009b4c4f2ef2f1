"""load_paths: files and directories -> forms, packages and definitions, without executing."""

import pytest

from cram_sfi.lisp.data import PackageRegistry, Span
from cram_sfi.loader import load_paths
from cram_sfi.loader.inventory import inventory_report, render_json


def write(directory, files):
    for name, text in files.items():
        path = directory / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return str(directory)


def load_text(tmp_path, text, **options):
    return load_paths([write(tmp_path, {"plan.lisp": text})], **options)


def only_definition(tmp_path, text):
    [definition] = load_text(tmp_path, text).definitions
    return definition


def codes(result):
    return [diagnostic.code for diagnostic in result.diagnostics]


# -- files and forms ---------------------------------------------------------------------------

def test_file_forms_are_kept_in_read_order_with_their_spans(tmp_path):
    result = load_text(tmp_path, "(in-package :cl-user)\n(defun f ())\n42\n")
    [source] = result.files
    assert [top.span.line for top in source.forms] == [1, 2, 3]
    assert source.forms[2].form == 42
    assert source.forms[2].span == Span(source.path, 3, 0, 3, 2)


def test_each_form_records_the_package_it_was_read_in(tmp_path):
    result = load_text(tmp_path, "(defpackage :plans (:use :cl))\n(in-package :plans)\n(f)")
    packages = [top.package.name for top in result.files[0].forms]
    assert packages == ["COMMON-LISP-USER", "COMMON-LISP-USER", "PLANS"]


def test_symbols_after_in_package_belong_to_that_package(tmp_path):
    result = load_text(tmp_path, "(defpackage :plans (:use :cl))\n(in-package :plans)\n"
                                 "(defun fetch ())")
    assert result.definitions[-1].name.package.name == "PLANS"


def test_every_file_starts_in_common_lisp_user(tmp_path):
    directory = write(tmp_path, {"a.lisp": "(in-package :other)", "b.lisp": "(defun f ())"})
    result = load_paths([directory])
    assert result.files[1].forms[0].package is result.registry.cl_user


def test_given_registry_is_used(tmp_path):
    registry = PackageRegistry()
    assert load_text(tmp_path, "(defpackage :plans)", registry=registry).registry is registry
    assert registry.find("PLANS") is not None


def test_features_decide_which_definitions_exist(tmp_path):
    result = load_text(tmp_path, "#+real-robot (defun move ()) #-real-robot (defun simulate ())",
                       features=frozenset({"REAL-ROBOT"}))
    assert [definition.name.name for definition in result.definitions] == ["MOVE"]


def test_loading_twice_gives_identical_results(tmp_path):
    directory = write(tmp_path, {"package.lisp": "(defpackage :p (:use :cl) (:nicknames :q))",
                                 "plans.lisp": "(in-package :q) (cpl:def-cram-function f (x) x)"})
    first = render_json(inventory_report(load_paths([directory])))
    second = render_json(inventory_report(load_paths([directory])))
    assert first == second


# -- definitions -------------------------------------------------------------------------------

def test_defun(tmp_path):
    definition = only_definition(tmp_path, '(defun fetch (x &key y) "Fetch X." x)')
    assert (definition.kind, definition.name.name) == ("function", "FETCH")
    assert definition.details["docstring"] == "Fetch X."
    assert [item.name for item in definition.details["lambda_list"]] == ["X", "&KEY", "Y"]


def test_lone_string_body_is_not_a_docstring(tmp_path):
    assert only_definition(tmp_path, '(defun name () "value")').details["docstring"] is None


def test_docstring_after_declarations(tmp_path):
    definition = only_definition(tmp_path, '(defun f (x) (declare (ignore x)) "Doc." nil)')
    assert definition.details["docstring"] == "Doc."


def test_setf_function_name(tmp_path):
    definition = only_definition(tmp_path, "(defun (setf location) (value object) value)")
    assert (definition.name.name, definition.details["setf"]) == ("LOCATION", True)


def test_defmacro(tmp_path):
    assert only_definition(tmp_path, "(defmacro with-x ((x) &body body) body)").kind == "macro"


@pytest.mark.parametrize("definer", ["cpl:def-cram-function", "cpl-impl:def-cram-function",
                                     "cram-language:def-cram-function", "def-cram-function"])
def test_plan_definers_are_recognised_by_name_in_any_package(tmp_path, definer):
    definition = only_definition(tmp_path, f"({definer} fetch (?object) ?object)")
    assert (definition.kind, definition.details["top_level"]) == ("plan", False)


def test_plain_def_cram_function_in_a_package_using_cpl(tmp_path):
    result = load_text(tmp_path, "(defpackage :plans (:use :cl :cram-language))\n"
                                 "(in-package :plans)\n(def-cram-function go-to (?pose) ?pose)")
    assert result.definitions[-1].kind == "plan"


def test_top_level_plan(tmp_path):
    definition = only_definition(tmp_path, "(cpl:def-top-level-cram-function demo () (run))")
    assert (definition.kind, definition.details["top_level"]) == ("plan", True)


def test_define_condition_with_parents_and_slots(tmp_path):
    definition = only_definition(
        tmp_path, "(define-condition object-lost (common-fail:high-level-failure cpl:plan-failure)"
                  " ((object :initarg :object) location))")
    assert definition.kind == "condition"
    assert [parent.qualified_name() for parent in definition.details["parents"]] == [
        "COMMON-FAIL:HIGH-LEVEL-FAILURE", "CPL:PLAN-FAILURE"]
    assert [slot.name for slot in definition.details["slots"]] == ["OBJECT", "LOCATION"]


def test_defclass(tmp_path):
    definition = only_definition(tmp_path, "(defclass robot (agent) ((name)))")
    assert (definition.kind, definition.details["parents"][0].name) == ("class", "AGENT")


def test_defgeneric(tmp_path):
    assert only_definition(tmp_path, "(defgeneric grasp (object arm))").kind == "generic"


def test_defmethod_with_qualifier(tmp_path):
    definition = only_definition(tmp_path, "(defmethod grasp :around ((o cup) arm) o)")
    assert definition.kind == "method"
    assert [qualifier.name for qualifier in definition.details["qualifiers"]] == ["AROUND"]


@pytest.mark.parametrize(("text", "kind"), [
    ("(defparameter *retries* 3)", "variable"), ("(defvar *log*)", "variable"),
    ("(defconstant +max+ 10)", "constant"),
])
def test_special_variables_and_constants(tmp_path, text, kind):
    assert only_definition(tmp_path, text).kind == kind


def test_fact_group_with_rule_heads(tmp_path):
    definition = only_definition(tmp_path, """
(prolog:def-fact-group groundings (desig:action-grounding)
  (<- (desig:action-grounding ?d (navigate ?pose))
    (spec:property ?d (:type :navigating)))
  (prolog:<- (desig:action-grounding ?d (look ?target))))""")
    assert definition.kind == "fact-group"
    assert [predicate.name for predicate in definition.details["predicates"]] == [
        "ACTION-GROUNDING"]
    heads = [head for head, _span in definition.details["rules"]]
    assert [head.cdr.cdr.car.car.name for head in heads] == ["NAVIGATE", "LOOK"]
    assert [span.line for _head, span in definition.details["rules"]] == [3, 5]


def test_unknown_top_level_form_is_kept_as_other(tmp_path):
    definition = only_definition(tmp_path, "(declaim (optimize speed))")
    assert (definition.kind, definition.name.name) == ("other", "DECLAIM")


def test_top_level_atom_is_other(tmp_path):
    assert only_definition(tmp_path, "42").kind == "other"


@pytest.mark.parametrize("wrapper", ["(progn {})", "(eval-when (:compile-toplevel :load-toplevel "
                                     ":execute) {})", "(locally (declare (optimize speed)) {})"])
def test_wrappers_are_looked_into(tmp_path, wrapper):
    result = load_text(tmp_path, wrapper.format("(defun a ()) (defmacro b ())"))
    assert [definition.kind for definition in result.definitions] == ["function", "macro"]


def test_defpackage_inside_eval_when_is_applied(tmp_path):
    result = load_text(tmp_path, "(eval-when (:compile-toplevel) (defpackage :plans))")
    assert result.registry.find("PLANS") is not None


def test_package_definition(tmp_path):
    definition = only_definition(tmp_path, "(defpackage :plans (:nicknames :p) (:use :cl))")
    assert (definition.kind, definition.name.name) == ("package", "PLANS")
    assert (definition.details["nicknames"], definition.details["use"]) == (["P"],
                                                                           ["COMMON-LISP"])


def test_definition_records_its_file_and_span(tmp_path):
    result = load_text(tmp_path, "\n\n  (defun f ())")
    [definition] = result.definitions
    assert (definition.file, definition.span.line, definition.span.column) == (
        result.files[0].path, 3, 2)


@pytest.mark.parametrize("text", ["(defun)", "(defun 42 ())", "(defun f x)",
                                  "(define-condition c)", "(define-condition c (1))",
                                  "(defmethod m :around)", "(def-fact-group g () (<-))"])
def test_malformed_definition_is_an_error(tmp_path, text):
    result = load_text(tmp_path, text + "\n(defun ok ())")
    assert codes(result) == ["malformed-definition"]
    assert [definition.name.name for definition in result.definitions] == ["OK"]


# -- directories -------------------------------------------------------------------------------

def test_directory_gives_package_files_first_then_files_then_subdirectories(tmp_path):
    directory = write(tmp_path, {"zeta.lisp": "", "alpha.lisp": "", "package.lisp": "",
                                 "sub/b.lisp": "", "sub/a.lisp": "", "aaa/x.lisp": "",
                                 "notes.txt": "", ".hidden/y.lisp": ""})
    result = load_paths([directory])
    relative = [source.path.removeprefix(directory + "/") for source in result.files]
    assert relative == ["package.lisp", "alpha.lisp", "zeta.lisp", "aaa/x.lisp", "sub/a.lisp",
                        "sub/b.lisp"]


def test_file_given_twice_is_loaded_once(tmp_path):
    directory = write(tmp_path, {"a.lisp": "(defun f ())"})
    result = load_paths([directory, directory + "/a.lisp"])
    assert len(result.files) == 1


def test_empty_directory_gives_a_warning(tmp_path):
    result = load_paths([str(tmp_path)])
    assert codes(result) == ["no-lisp-files"]


# -- bad input ---------------------------------------------------------------------------------

def test_missing_path(tmp_path):
    result = load_paths([str(tmp_path / "nowhere.lisp")])
    [diagnostic] = result.diagnostics
    assert (diagnostic.code, diagnostic.file) == ("missing-path", str(tmp_path / "nowhere.lisp"))
    assert str(diagnostic).startswith(f"{tmp_path / 'nowhere.lisp'}: error: ")


def test_file_that_is_not_utf8(tmp_path):
    (tmp_path / "binary.lisp").write_bytes(b"(defun \xff\xfe ())")
    assert codes(load_paths([str(tmp_path / "binary.lisp")])) == ["unreadable-file"]


def test_reader_error_keeps_the_forms_before_it(tmp_path):
    result = load_text(tmp_path, "(defun before ())\n(defun broken (")
    assert [definition.name.name for definition in result.definitions] == ["BEFORE"]
    [diagnostic] = result.diagnostics
    assert (diagnostic.code, diagnostic.span.line) == ("reader-error", 2)


def test_bad_file_does_not_hide_the_others(tmp_path):
    directory = write(tmp_path, {"a.lisp": "(defun a (", "b.lisp": "(defun b ())",
                                 "c.lisp": "#.(boom)"})
    result = load_paths([directory])
    assert [definition.name.name for definition in result.definitions] == ["B"]
    assert codes(result) == ["reader-error", "reader-error"]
    assert result.has_errors


def test_malformed_package_form_is_reported_and_loading_goes_on(tmp_path):
    result = load_text(tmp_path, "(in-package 42)\n(defun f ())")
    assert codes(result) == ["bad-package-form"]
    assert result.definitions[0].name.name == "F"


def test_unknown_package_is_a_warning_not_an_error(tmp_path):
    result = load_text(tmp_path, "(in-package :cram-fetch-deliver-plans)\n(defun f ())")
    assert codes(result) == ["unknown-package"]
    assert not result.has_errors
