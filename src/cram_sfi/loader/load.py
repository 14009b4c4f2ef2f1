"""Loading: read every file in order, form by form, and collect its top-level definitions.

With a `TopLevelEvaluator` (a session of the machine), each form is run as soon as it is read,
before the next one is read, as SBCL's `load` and ASDF's compile-and-load do: a `#.` or a read
macro then sees everything loaded before it, and `in-package` takes effect through the machine.
Without one nothing is executed: `(in-package ...)` and `(defpackage ...)` are applied to the
package registry as they are read. Each file starts in COMMON-LISP-USER. `progn`, `eval-when`
and `locally` at top level are looked into for definitions.
"""

from __future__ import annotations

from typing import Protocol

from cram_sfi.diagnostics import Diagnostic, InputError
from cram_sfi.lisp.data import Cons, Package, PackageRegistry, Span, Symbol, list_items
from cram_sfi.loader.definitions import definition_of
from cram_sfi.loader.model import Definition, LoadResult, SourceFile, TopLevelForm
from cram_sfi.loader.packages import (
    apply_defpackage,
    apply_in_package,
    elements_with_spans,
    lend_package_names,
)
from cram_sfi.loader.paths import sources
from cram_sfi.loader.systems import NO_SEARCH, SystemSearch
from cram_sfi.loader.text import read_source_text
from cram_sfi.reader import DEFAULT_FEATURES, Reader, ReaderError
from cram_sfi.reader.packages import designator_name, operator_name

# Wrapper operator -> how many leading elements (the operator included) precede its body forms.
_WRAPPERS = {"PROGN": 1, "EVAL-WHEN": 2, "LOCALLY": 1}


class TopLevelEvaluator(Protocol):
    """Runs top-level forms as they are read (implemented by the explorer's sessions)."""

    diagnostics: list[Diagnostic]  # warnings of the forms run so far; the loader takes them

    def reader_options(self) -> dict:
        """Keyword arguments for the Reader of the next file (read-time evaluation hooks, the
        current readtable)."""

    def begin_file(self, path: str) -> None:
        """A file starts: bind what `load` binds (the current package, the readtable)."""

    def end_file(self) -> None:
        """The file ended: restore what `begin_file` bound."""

    def evaluate(self, form: object, span: Span, package: Package) -> Package:
        """Run `form`, read in `package`; the package current afterwards. Raises InputError
        when the form cannot be loaded."""

    def systems_resolved(self, systems: list) -> None:
        """The systems of this load, in load order, before any file is loaded."""

    def configure(self, reader: Reader) -> None:
        """Give `reader` what the next form is read with (*package*, *readtable*, *read-base*,
        *features*, ...: the forms before may have changed them)."""


def load_paths(paths: list[str], features: frozenset[str] = DEFAULT_FEATURES,
               registry: PackageRegistry | None = None,
               evaluator: TopLevelEvaluator | None = None,
               systems: SystemSearch = NO_SEARCH) -> LoadResult:
    """Read the systems `systems` names, then the files, directories and .asd files in `paths`
    (in that order), with the systems they depend on, into `registry`, running each form with
    `evaluator` if one is given. Loading stops at the first form that cannot be loaded (as
    SBCL's load does)."""
    result = LoadResult(registry if registry is not None else PackageRegistry())
    found = sources(paths, features, result.diagnostics, systems)
    result.systems = found.systems
    for system in found.systems:
        for path in system.package_files:
            text = read_source_text(path, [])
            if text is not None:
                lend_package_names(text, path, features, result.registry)
    if evaluator is not None:
        evaluator.systems_resolved(found.systems)
    for file in found.files:
        if not load_file(file, features, result, evaluator):
            break
    return result


def load_file(path: str, features: frozenset[str], result: LoadResult,
              evaluator: TopLevelEvaluator | None = None, text: str | None = None) -> bool:
    """Read (and run) one file into `result`; False when a form could not be loaded."""
    text = read_source_text(path, result.diagnostics) if text is None else text
    if text is None:
        return True
    options = {} if evaluator is None else evaluator.reader_options()
    reader = Reader(text, path, result.registry, result.registry.cl_user, features, **options)
    source = SourceFile(path)
    result.files.append(source)
    if evaluator is not None:
        evaluator.begin_file(path)
        evaluator.configure(reader)
    try:
        for form in reader:
            top = TopLevelForm(form, reader.last_span, reader.package)
            source.forms.append(top)
            _take_warnings(reader.diagnostics, result)
            if evaluator is not None:
                reader.package = evaluator.evaluate(form, top.span, top.package)
                evaluator.configure(reader)
                _take_warnings(evaluator.diagnostics, result)
            _process(form, top.span, top.package, reader, result, evaluator is None)
    except ReaderError as problem:
        result.diagnostics.extend(problem.diagnostics)
    except InputError as problem:
        result.diagnostics.extend(problem.diagnostics)
        return False
    finally:
        _take_warnings(reader.diagnostics, result)
        if evaluator is not None:
            evaluator.end_file()
            _take_warnings(evaluator.diagnostics, result)
    return True


def _take_warnings(diagnostics: list[Diagnostic], result: LoadResult) -> None:
    result.diagnostics.extend(diagnostics)
    diagnostics.clear()


def _process(form: object, span: Span, package: Package, reader: Reader,
             result: LoadResult, apply_packages: bool) -> None:
    """Apply a package form, or record the definition `form` makes (looking into wrappers)."""
    operator = operator_name(form)
    try:
        if operator in _WRAPPERS:
            for subform, subspan in elements_with_spans(form, span)[_WRAPPERS[operator]:]:
                if operator_name(subform) != "DECLARE":
                    _process(subform, subspan, package, reader, result, apply_packages)
        elif operator == "DEFPACKAGE":
            result.definitions.append(_package_definition(form, span, package, result,
                                                          apply_packages))
        elif operator == "IN-PACKAGE":
            if apply_packages:
                reader.package = apply_in_package(form, result.registry, span,
                                                  result.diagnostics)
        else:
            result.definitions.append(definition_of(form, span, span.file, package))
    except InputError as problem:
        result.diagnostics.extend(problem.diagnostics)


def _package_definition(form: object, span: Span, package: Package, result: LoadResult,
                        apply_packages: bool) -> Definition:
    """The definition a defpackage makes (defining the package here unless the evaluator ran
    the form already)."""
    defined = None if apply_packages else _package_named(form, result.registry)
    if defined is None:
        defined = apply_defpackage(form, result.registry, span, result.diagnostics)
    details = {"form": form, "package": package, "nicknames": list(defined.nicknames),
               "use": [used.name for used in defined.use_list]}
    return Definition("package", Symbol(defined.name), span, span.file, details)


def _package_named(form: object, registry: PackageRegistry) -> Package | None:
    arguments = list_items(form.cdr) if isinstance(form, Cons) else []
    name = designator_name(arguments[0]) if arguments else None
    return registry.find(name) if name is not None else None
