"""A top-level form headed by an operator nobody defined, of a package whose system is not
loaded (missing, or a substitute without it), may be a macro call: it is skipped with an
`unknown-operator` warning naming the operator, its package and the system. Inside a function
body such an operator is an unknown function, as before, and so is an undefined operator of
loaded code anywhere."""

from __future__ import annotations

from cram_sfi.explorer import Session
from cram_sfi.loader.systems import system_search

RT_PACKAGE = "(defpackage :mine (:use :cl :rtest)) (in-package :mine)\n"


def load(tmp_path, text: str, system: str | None = None):
    """The session after loading `text` as the file a.lisp (or system `system`, whose .asd
    is in tmp_path), and its diagnostics."""
    (tmp_path / "a.lisp").write_text(text)
    session = Session()
    if system is None:
        loaded = session.load([str(tmp_path / "a.lisp")])
    else:
        loaded = session.load([], systems=system_search([str(tmp_path)], [system]))
    return session, loaded.diagnostics


def defined(session: Session, name: str) -> bool:
    symbol = session.registry.find("MINE").find_symbol(name)
    return symbol in session.image.functions


def codes(diagnostics) -> list[str]:
    return [d.code for d in diagnostics if d.code != "unknown-package"]


def test_a_top_level_form_of_an_operator_of_a_package_nobody_defined_is_skipped(tmp_path):
    session, diagnostics = load(tmp_path, RT_PACKAGE + "(deftest a.1 (+ 1 2) 3)\n"
                                                       "(defun after () :loaded)")
    assert codes(diagnostics) == ["unknown-operator"]
    (warning,) = [d for d in diagnostics if d.code == "unknown-operator"]
    assert "DEFTEST" in warning.message and "(RTEST: never defined)" in warning.message
    assert warning.span.line == 2
    assert defined(session, "AFTER")


def test_only_the_first_form_an_unknown_operator_heads_is_warned_about(tmp_path):
    _, diagnostics = load(tmp_path, RT_PACKAGE + "(deftest a.1 1 1) (deftest a.2 2 2)")
    assert codes(diagnostics) == ["unknown-operator"]


def test_an_operator_a_substitute_lacks_is_skipped_at_top_level(tmp_path):
    _, diagnostics = load(tmp_path, "(roslisp:def-service-callback my-srv (request) request)")
    (warning,) = diagnostics
    assert warning.code == "unknown-operator"
    assert "(ROSLISP: a substitute of cram-sfi's)" in warning.message


def test_the_forms_of_a_top_level_progn_or_macrolet_are_top_level_forms_too(tmp_path):
    session, diagnostics = load(tmp_path, RT_PACKAGE + """
(progn (deftest a.1 1 1) (defun in-progn () 1))
(macrolet ((test (name) `(deftest ,name 1 1)))
  (test a.2)
  (defun in-macrolet () 2))""")
    assert codes(diagnostics) == ["unknown-operator"]
    assert defined(session, "IN-PROGN") and defined(session, "IN-MACROLET")


def test_inside_a_function_an_unknown_operator_is_an_unknown_function(tmp_path):
    session, diagnostics = load(tmp_path, RT_PACKAGE + "(defun runs () (do-tests))")
    assert codes(diagnostics) == [] and defined(session, "RUNS")


def test_an_undefined_operator_of_loaded_code_is_called_as_an_unknown_function(tmp_path):
    session, diagnostics = load(tmp_path, "(defpackage :mine (:use :cl)) (in-package :mine)\n"
                                          "(defvar *ran* nil) (typo (setq *ran* :called))")
    assert codes(diagnostics) == []
    ran = session.registry.find("MINE").find_symbol("*RAN*")
    assert session.state.globals.get(ran).name == "CALLED"


def test_the_warning_names_the_missing_system_of_the_package(tmp_path):
    (tmp_path / "mine.asd").write_text(
        '(defsystem "mine" :depends-on ("lift") :components ((:file "a")))')
    _, diagnostics = load(tmp_path, "(defpackage :mine (:use :cl :lift)) (in-package :mine)\n"
                                    "(deftestsuite my-suite () ())", system="mine")
    (warning,) = [d for d in diagnostics if d.code == "unknown-operator"]
    assert "DEFTESTSUITE" in warning.message and "(LIFT: system lift)" in warning.message
