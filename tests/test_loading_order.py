"""Loading runs each top-level form as soon as it is read, before the next one is read, as
SBCL's `load` does; `inventory` runs only what compiling the files runs, `inventory --load`
everything; unknown global variables are assumed, like unknown functions."""

from __future__ import annotations

import json

from cram_sfi.cli import main
from cram_sfi.explorer import Session, evaluate_source

PACKAGE_BY_MACRO = """
(defmacro define-plans-package (name)
  `(defpackage ,name (:use :common-lisp) (:export #:go-home)))
(define-plans-package :made-by-macro)
(in-package :made-by-macro)
(defun go-home () :home)
"""


def write(tmp_path, files: dict[str, str]) -> list[str]:
    paths = []
    for name, text in files.items():
        (tmp_path / name).write_text(text)
        paths.append(str(tmp_path / name))
    return paths


def test_a_package_defined_by_a_macro_is_there_for_the_next_in_package(tmp_path):
    session = Session()
    loaded = session.load(write(tmp_path, {"plans.lisp": PACKAGE_BY_MACRO}))
    assert [d.code for d in loaded.diagnostics] == []
    package = session.registry.find("MADE-BY-MACRO")
    assert session.image.functions.get(package.find_symbol("GO-HOME")) is not None


def test_each_file_starts_in_common_lisp_user(tmp_path):
    session = Session()
    session.load(write(tmp_path, {"a.lisp": "(defpackage :pa (:use :cl)) (in-package :pa)",
                                  "b.lisp": "(defun where-am-i () :b)"}))
    assert session.registry.cl_user.find_symbol("WHERE-AM-I") is not None


def test_loading_stops_at_the_first_form_that_fails(tmp_path):
    session = Session()
    loaded = session.load(write(tmp_path, {"a.lisp": "(defun before () 1)\n(error \"no\")\n"
                                                     "(defun after () 2)"}))
    assert [(d.code, d.span.line) for d in loaded.diagnostics] == [("load-error", 2)]
    assert session.registry.cl_user.find_symbol("AFTER") is None


def test_inventory_runs_no_function_definitions(tmp_path, capsys):
    paths = write(tmp_path, {"a.lisp": "(defun f () 1)\n(f)\n(error \"at load\")\n"})
    assert main(["inventory", *paths]) == 0
    assert "load-error" not in capsys.readouterr().err


def test_inventory_runs_eval_when_compile_toplevel(tmp_path, capsys):
    text = ('(eval-when (:compile-toplevel :load-toplevel :execute)\n'
            '  (defparameter *exports* (list "GO")))\n'
            '(defpackage :p (:use :cl) (:export #.(first *exports*)))\n')
    paths = write(tmp_path, {"a.lisp": text})
    assert main(["inventory", "--format", "json", *paths]) == 0
    (package,) = [d for d in json.loads(capsys.readouterr().out)["files"][0]["definitions"]
                  if d["kind"] == "package"]
    assert package["name"] == "P"


def test_inventory_load_exits_2_on_a_load_error(tmp_path, capsys):
    paths = write(tmp_path, {"a.lisp": "(defun f () 1)\n(error \"at load\")\n"})
    assert main(["inventory", "--load", *paths]) == 2
    assert "a.lisp:2:0: error: loading signalled COMMON-LISP:SIMPLE-ERROR" \
        in capsys.readouterr().err


def test_inventory_knows_the_built_in_packages(tmp_path, capsys):
    paths = write(tmp_path, {"a.lisp": "(cpl:def-cram-function p () (cpl:fail))"})
    main(["inventory", "--format", "json", *paths])
    report = json.loads(capsys.readouterr().out)
    assert report["undefined_packages"] == [] and report["diagnostics"] == []


def test_an_unknown_global_variable_is_assumed_the_same_at_every_read():
    result = evaluate_source("(eq cram-tf:*fixed-frame* cram-tf:*fixed-frame*)")
    assert [o.printed for o in result.outcomes] == ["T"]
    assert result.incomplete_reasons == [
        "unknown global variables assumed to have any value: CRAM-TF:*FIXED-FRAME*"]


def test_an_assumed_global_keeps_an_assigned_value():
    result = evaluate_source("(progn (setq cram-tf:*frame* 1) cram-tf:*frame*)")
    assert [o.printed for o in result.outcomes] == ["1"] and result.complete


def test_a_variable_of_a_built_in_substitute_nobody_defines_is_assumed():
    result = evaluate_source("cpl:*no-such-cpl-variable*")
    assert result.incomplete_reasons == ["unknown global variables assumed to have any value: "
                                         "CPL:*NO-SUCH-CPL-VARIABLE*"]


def test_an_unbound_variable_of_loaded_code_is_unbound_as_in_sbcl():
    result = evaluate_source("(progn (defpackage :mine (:use :cl)) (in-package :mine) *typo*)")
    assert [o.printed for o in result.outcomes] == ["COMMON-LISP:UNBOUND-VARIABLE"]


def test_a_declared_but_unbound_variable_is_still_unbound():
    result = evaluate_source("(progn (defvar cram-tf:*declared*) cram-tf:*declared*)")
    assert [o.printed for o in result.outcomes] == ["COMMON-LISP:UNBOUND-VARIABLE"]


def test_assume_unknown_covers_assumed_globals():
    result = evaluate_source("btr:*current-bullet-world*", assume_unknown=True)
    assert result.complete


def test_the_check_report_lists_assumed_globals(tmp_path, capsys):
    paths = write(tmp_path, {"a.lisp": "(cpl:def-cram-function p () (when btr:*world* "
                                       "(cpl:fail)))"})
    main(["check", "--format", "json", "--quiet", "--all-plans", *paths])
    (plan,) = json.loads(capsys.readouterr().out)["plans"]
    assert plan["assumed_globals"] == ["BTR:*WORLD*"]
    assert plan["verdict"] == "escapes"


def test_an_instance_of_a_class_over_a_library_not_loaded_is_an_instance_of_it():
    result = evaluate_source("(defclass world (bullet:bt-world) ((name :initarg :name)))"
                             "(slot-value (make-instance 'world :name :kitchen) 'name)")
    assert [(o.kind, o.printed) for o in result.outcomes] == [("value", ":KITCHEN")]
    assert result.complete
