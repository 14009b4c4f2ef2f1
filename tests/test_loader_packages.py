"""defpackage and in-package, applied without evaluating anything."""

import pytest

from cram_sfi.diagnostics import InputError
from cram_sfi.lisp.data import COMMON_LISP, PackageRegistry, cl_symbol
from cram_sfi.loader import apply_defpackage, apply_in_package
from cram_sfi.reader import Reader, read_all


def define(text, registry=None, diagnostics=None):
    registry = registry or PackageRegistry()
    reader = Reader(text, "package.lisp", registry)
    form = reader.read()
    return apply_defpackage(form, registry, reader.last_span, diagnostics), registry


def codes(diagnostics):
    return [diagnostic.code for diagnostic in diagnostics]


@pytest.mark.parametrize("name", [":fd-plans", '"FD-PLANS"', "#:fd-plans", "fd-plans"])
def test_package_names_as_keyword_string_uninterned_or_plain_symbol(name):
    package, registry = define(f"(defpackage {name})")
    assert package.name == "FD-PLANS"
    assert registry.find("FD-PLANS") is package


def test_nicknames_find_the_package():
    package, registry = define("(defpackage :cram-fetch-deliver (:nicknames #:fd-plans :fdp))")
    assert registry.find("FD-PLANS") is registry.find("FDP") is package


def test_use_makes_external_symbols_accessible():
    package, _ = define("(defpackage :plans (:use :common-lisp))")
    assert package.find_symbol("DEFUN") is cl_symbol("DEFUN")


def test_without_use_nothing_is_inherited():
    package, _ = define("(defpackage :bare)")
    assert package.use_list == []


def test_use_of_an_unknown_package_creates_it_with_a_warning():
    diagnostics = []
    package, registry = define("(defpackage :plans (:use :cl :cram-language))",
                               diagnostics=diagnostics)
    assert registry.find("CRAM-LANGUAGE") in package.use_list
    assert codes(diagnostics) == ["unknown-package"]


def test_export_makes_symbols_external():
    package, _ = define("(defpackage :plans (:export #:fetch :deliver \"CARRY\"))")
    assert set(package.external) == {"FETCH", "DELIVER", "CARRY"}


def test_exported_symbols_are_seen_by_using_packages():
    _, registry = define("(defpackage :fail (:export #:object-lost))")
    using, _ = define("(defpackage :plans (:use :fail))", registry)
    assert using.find_symbol("OBJECT-LOST") is registry.find("FAIL").external["OBJECT-LOST"]


def test_export_of_an_inherited_symbol_reexports_it_whatever_the_written_order():
    package, _ = define("(defpackage :plans (:export #:car) (:use :cl))")
    assert package.external["CAR"] is cl_symbol("CAR")


def test_shadow_hides_an_inherited_symbol():
    package, _ = define("(defpackage :plans (:use :cl) (:shadow #:step))")
    assert package.find_symbol("STEP") is not cl_symbol("STEP")
    assert package.find_symbol("STEP").package is package


def test_import_from_shares_the_symbol():
    _, registry = define("(defpackage :prolog (:export #:<-))")
    package, _ = define("(defpackage :plans (:import-from :prolog #:<-))", registry)
    assert package.find_symbol("<-") is registry.find("PROLOG").external["<-"]


def test_import_from_an_unknown_package_creates_it():
    package, registry = define("(defpackage :plans (:import-from :cram-prolog #:<-))")
    assert package.find_symbol("<-").package is registry.find("CRAM-PROLOG")


def test_shadowing_import_from_wins_over_inherited_symbols():
    _, registry = define("(defpackage :cpl (:export #:sleep))")
    package, _ = define("(defpackage :plans (:use :cl) (:shadowing-import-from :cpl #:sleep))",
                        registry)
    assert package.find_symbol("SLEEP").package is registry.find("CPL")


def test_documentation_is_accepted_silently():
    diagnostics = []
    define('(defpackage :plans (:documentation "Plans."))', diagnostics=diagnostics)
    assert diagnostics == []


def test_unused_option_gives_a_warning():
    diagnostics = []
    define("(defpackage :plans (:local-nicknames (:a :alexandria)))", diagnostics=diagnostics)
    assert codes(diagnostics) == ["ignored-package-option"]


def test_nickname_of_another_package_gives_a_warning():
    diagnostics = []
    _, registry = define("(defpackage :one (:nicknames :same))")
    define("(defpackage :two (:nicknames :same))", registry, diagnostics)
    assert codes(diagnostics) == ["nickname-conflict"]
    assert registry.find("SAME").name == "ONE"


def test_defpackage_again_adds_to_the_package():
    _, registry = define("(defpackage :plans (:export #:a))")
    package, _ = define("(defpackage :plans (:export #:b))", registry)
    assert set(package.external) == {"A", "B"}


def test_standard_package_cannot_be_redefined():
    with pytest.raises(InputError) as caught:
        define("(defpackage :common-lisp (:export #:my-macro))")
    assert codes(caught.value.diagnostics) == ["bad-package-form"]
    assert "MY-MACRO" not in COMMON_LISP.external


@pytest.mark.parametrize("text", ["(defpackage)", "(defpackage 42)"])
def test_defpackage_without_a_name(text):
    with pytest.raises(InputError) as caught:
        define(text)
    [diagnostic] = caught.value.diagnostics
    assert (diagnostic.code, str(diagnostic.span)) == ("bad-package-form", "package.lisp:1:0")


@pytest.mark.parametrize("text", ["(defpackage :p :use)", "(defpackage :p (:use 42))",
                                  "(defpackage :p (use :cl))"])
def test_malformed_option_is_reported_at_the_option(text):
    with pytest.raises(InputError) as caught:
        define(text)
    [diagnostic] = caught.value.diagnostics
    assert (diagnostic.code, str(diagnostic.span)) == ("bad-package-form", "package.lisp:1:15")


def test_in_package_returns_the_named_package():
    registry = PackageRegistry()
    plans = registry.define("PLANS")
    [form] = read_all("(in-package :plans)", "a.lisp", registry)
    assert apply_in_package(form, registry, form.pos) is plans


def test_in_package_of_an_unknown_package_creates_it_with_a_warning():
    registry = PackageRegistry()
    [form] = read_all("(in-package :nowhere)", "a.lisp", PackageRegistry())
    diagnostics = []
    package = apply_in_package(form, registry, form.pos, diagnostics)
    assert package.name == "NOWHERE"
    assert package.use_list == [COMMON_LISP]
    assert codes(diagnostics) == ["unknown-package"]


@pytest.mark.parametrize("text", ["(in-package)", "(in-package 1)", "(in-package :a :b)"])
def test_malformed_in_package(text):
    registry = PackageRegistry()
    form = Reader(text, "a.lisp", registry).read()
    with pytest.raises(InputError) as caught:
        apply_in_package(form, registry, form.pos)
    assert codes(caught.value.diagnostics) == ["bad-package-form"]


def test_a_defpackage_takes_over_a_package_made_by_an_earlier_qualified_symbol():
    registry = PackageRegistry()
    early = read_all("'pr2-proj:drive", "early.lisp", registry)[0].cdr.car
    package, _ = define("(defpackage :pr2-proj (:use) (:export #:drive))", registry)
    assert package.use_list == [] and not package.placeholder
    assert early.package is package and package.external["DRIVE"] is early


def test_a_nickname_of_a_later_defpackage_takes_over_a_placeholder_of_that_name():
    registry = PackageRegistry()
    early = read_all("'pr2-proj-reasoning:check", "early.lisp", registry)[0].cdr.car
    diagnostics = []
    package, _ = define("(defpackage :cram-pr2-projection-reasoning "
                        "(:nicknames :pr2-proj-reasoning) (:export #:check))", registry,
                        diagnostics)
    assert "nickname-conflict" not in codes(diagnostics)
    assert registry.find("PR2-PROJ-REASONING") is package
    assert early.package is package and package.find_symbol("CHECK") is early


def test_a_nickname_already_owned_by_a_defined_package_is_still_a_conflict():
    registry = PackageRegistry()
    define("(defpackage :first (:nicknames :shared))", registry)
    diagnostics = []
    define("(defpackage :second (:nicknames :shared))", registry, diagnostics)
    assert codes(diagnostics) == ["nickname-conflict"]
