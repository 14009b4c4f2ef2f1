"""Loading: read every file in order and collect its top-level definitions, executing nothing.

Each file starts in COMMON-LISP-USER; `(in-package ...)` switches the package for the forms after
it and `(defpackage ...)` defines a package, both as soon as they are read, as `load` would.
`progn`, `eval-when` and `locally` at top level are looked into.
"""

from __future__ import annotations

from cram_sfi.diagnostics import InputError
from cram_sfi.lisp.data import Package, PackageRegistry, Span, Symbol
from cram_sfi.loader.definitions import definition_of
from cram_sfi.loader.model import Definition, LoadResult, SourceFile, TopLevelForm
from cram_sfi.loader.packages import apply_defpackage, apply_in_package, elements_with_spans
from cram_sfi.loader.paths import sources
from cram_sfi.loader.systems import NO_SEARCH, SystemSearch
from cram_sfi.loader.text import read_source_text
from cram_sfi.reader import DEFAULT_FEATURES, Reader, ReaderError
from cram_sfi.reader.packages import operator_name

# Wrapper operator -> how many leading elements (the operator included) precede its body forms.
_WRAPPERS = {"PROGN": 1, "EVAL-WHEN": 2, "LOCALLY": 1}


def load_paths(paths: list[str], features: frozenset[str] = DEFAULT_FEATURES,
               registry: PackageRegistry | None = None,
               systems: SystemSearch = NO_SEARCH) -> LoadResult:
    """Read the systems `systems` names, then the files, directories and .asd files in `paths`
    (in that order), with the systems they depend on, into `registry`."""
    result = LoadResult(registry if registry is not None else PackageRegistry())
    found = sources(paths, features, result.diagnostics, systems)
    result.systems = found.systems
    for file in found.files:
        _load_file(file, features, result)
    return result


def _load_file(path: str, features: frozenset[str], result: LoadResult) -> None:
    text = read_source_text(path, result.diagnostics)
    if text is None:
        return
    reader = Reader(text, path, result.registry, result.registry.cl_user, features)
    source = SourceFile(path)
    result.files.append(source)
    try:
        for form in reader:
            top = TopLevelForm(form, reader.last_span, reader.package)
            source.forms.append(top)
            _take_warnings(reader, result)
            _process(form, top.span, top.package, reader, result)
    except ReaderError as problem:
        result.diagnostics.extend(problem.diagnostics)
    _take_warnings(reader, result)


def _take_warnings(reader: Reader, result: LoadResult) -> None:
    result.diagnostics.extend(reader.diagnostics)
    reader.diagnostics.clear()


def _process(form: object, span: Span, package: Package, reader: Reader,
             result: LoadResult) -> None:
    """Apply a package form, or record the definition `form` makes (looking into wrappers)."""
    operator = operator_name(form)
    try:
        if operator in _WRAPPERS:
            for subform, subspan in elements_with_spans(form, span)[_WRAPPERS[operator]:]:
                if operator_name(subform) != "DECLARE":
                    _process(subform, subspan, package, reader, result)
        elif operator == "DEFPACKAGE":
            defined = apply_defpackage(form, result.registry, span, result.diagnostics)
            result.definitions.append(_package_definition(defined, form, span, package))
        elif operator == "IN-PACKAGE":
            reader.package = apply_in_package(form, result.registry, span, result.diagnostics)
        else:
            result.definitions.append(definition_of(form, span, span.file, package))
    except InputError as problem:
        result.diagnostics.extend(problem.diagnostics)


def _package_definition(defined: Package, form: object, span: Span,
                        package: Package) -> Definition:
    details = {"form": form, "package": package, "nicknames": list(defined.nicknames),
               "use": [used.name for used in defined.use_list]}
    return Definition("package", Symbol(defined.name), span, span.file, details)
