"""The Lisp files an ASDF `.asd` file lists, found by reading it (never by evaluating it).

`(defsystem name :pathname "dir" :components (...))`: components are `(:file "name")` (the file
name.lisp), `(:module "name" :components (...))` (a sub-directory, or `:pathname`), and static
files (ignored), taken in written order; a component's `:depends-on` siblings come before it, and
`:if-feature` is tested against the feature set.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, InputError, error
from cram_sfi.lisp.data import PackageRegistry, Span, Symbol, is_list
from cram_sfi.loader.packages import apply_defpackage, apply_in_package, elements_with_spans
from cram_sfi.loader.text import read_source_text
from cram_sfi.reader import Reader
from cram_sfi.reader.features import FeatureError, feature_matches
from cram_sfi.reader.packages import operator_name

_FILE_TYPES = ("FILE", "CL-SOURCE-FILE")
_IGNORED_TYPES = ("STATIC-FILE", "DOC-FILE", "HTML-FILE")


class _AsdError(Exception):
    def __init__(self, message: str, span: Span):
        super().__init__(message)
        self.message = message
        self.span = span


@dataclass(frozen=True, slots=True)
class _Component:
    type: str
    name: str
    options: dict[str, tuple[object, Span]]
    span: Span

    def option(self, key: str) -> object | None:
        value = self.options.get(key)
        return None if value is None else value[0]


def asd_files(asd: Path, features: frozenset[str], diagnostics: list[Diagnostic],
              loading: set[Path] | None = None) -> list[str]:
    """The .lisp files of every system defined in `asd`, in load order, after those of the
    systems they `:depends-on` that are defined by an .asd file nearby (see `_find_system`).
    Other dependencies (CRAM's own systems, libraries) are not loaded."""
    loading = set() if loading is None else loading
    loading.add(asd.resolve())
    text = read_source_text(str(asd), diagnostics)
    if text is None:
        return []
    systems, complete = _systems(text, str(asd), features, diagnostics)
    if not systems and complete:
        diagnostics.append(error("asd-error", "no defsystem form found: expected "
                                 "(defsystem \"name\" :components (...))", file=str(asd)))
    files: list[str] = []
    for form, span in systems:
        for dependency in _system_dependencies(form, span, asd):
            if dependency.resolve() not in loading:
                files.extend(asd_files(dependency, features, diagnostics, loading))
        files.extend(_system_files(form, span, asd.parent, features, diagnostics))
    return files


def _system_dependencies(form: object, span: Span, asd: Path) -> list[Path]:
    try:
        system = _component("SYSTEM", elements_with_spans(form, span)[1:], span)
    except _AsdError:
        return []  # reported when its files are listed
    found = (_find_system(name, asd) for name in _dependency_names(system))
    return [path for path in found if path is not None]


def _find_system(name: str, asd: Path) -> Path | None:
    """`name.asd` beside `asd`, up to three folders below its folder, or below the folder
    above it (sibling systems of one repository); the first in sorted order."""
    file_name = f"{name.split('/')[0].lower()}.asd"
    for root in (asd.parent, asd.parent.parent):
        for depth in range(4):
            pattern = "/".join(["*"] * depth + [file_name])
            candidates = sorted(path for path in root.glob(pattern)
                                if not any(part.startswith(".") for part in path.parts))
            if candidates:
                return candidates[0]
    return None


def _systems(text: str, file: str, features: frozenset[str],
             diagnostics: list[Diagnostic]) -> tuple[list[tuple[object, Span]], bool]:
    """The defsystem forms of an .asd text, and whether all of it was readable.

    The .asd's own packages (asdf-user, ...) live in a registry of their own.
    """
    registry = PackageRegistry()
    reader = Reader(text, file, registry, features=features)
    systems = []
    try:
        for form in reader:
            operator = operator_name(form)
            if operator == "DEFSYSTEM":
                systems.append((form, reader.last_span))
            elif operator == "DEFPACKAGE":
                apply_defpackage(form, registry, reader.last_span)
            elif operator == "IN-PACKAGE":
                reader.package = apply_in_package(form, registry, reader.last_span)
    except InputError as problem:
        diagnostics.extend(problem.diagnostics)
        return systems, False
    return systems, True


def _system_files(form: object, span: Span, directory: Path, features: frozenset[str],
                  diagnostics: list[Diagnostic]) -> list[str]:
    try:
        system = _component("SYSTEM", elements_with_spans(form, span)[1:], span)
        pathname = _string_option(system, "PATHNAME")
        return _components_files(system, directory / (pathname or ""), features, diagnostics)
    except _AsdError as problem:
        diagnostics.append(error("asd-error", problem.message, problem.span))
        return []


def _components_files(parent: _Component, directory: Path, features: frozenset[str],
                      diagnostics: list[Diagnostic]) -> list[str]:
    """The files of `parent`'s `:components`, in load order."""
    components = []
    for element, span in _component_elements(parent):
        try:
            components.append(_parse_component(element, span))
        except _AsdError as problem:
            diagnostics.append(error("asd-error", problem.message, problem.span))
    files: list[str] = []
    for component in _dependency_order(components, diagnostics):
        try:
            if _included(component, features):
                files.extend(_component_files(component, directory, features, diagnostics))
        except _AsdError as problem:
            diagnostics.append(error("asd-error", problem.message, problem.span))
    return files


def _component_elements(parent: _Component) -> list[tuple[object, Span]]:
    entry = parent.options.get("COMPONENTS")
    if entry is None:
        return []
    value, span = entry
    if not is_list(value):
        raise _AsdError(":components must be a list of components such as (:file \"name\")",
                        span)
    return elements_with_spans(value, span)


def _component_files(component: _Component, directory: Path, features: frozenset[str],
                     diagnostics: list[Diagnostic]) -> list[str]:
    pathname = _string_option(component, "PATHNAME")
    if component.type in _FILE_TYPES:
        path = directory / (pathname or component.name)
        if not path.suffix or pathname is None:
            path = path.with_name(path.name + ".lisp")
        if not path.is_file():
            raise _AsdError(f"the component file {os.path.normpath(path)} does not exist",
                            component.span)
        return [os.path.normpath(path)]
    if component.type == "MODULE":
        subdirectory = directory / (component.name if pathname is None else pathname)
        return _components_files(component, subdirectory, features, diagnostics)
    return []


def _parse_component(element: object, span: Span) -> _Component:
    elements = elements_with_spans(element, span)
    head = elements[0][0] if elements else None
    if not (isinstance(head, Symbol) and head.is_keyword):
        raise _AsdError("a component must be a list such as (:file \"name\") or "
                        "(:module \"name\" :components (...))", span)
    if head.name not in (*_FILE_TYPES, "MODULE", *_IGNORED_TYPES):
        raise _AsdError(f"unknown component type :{head.name.lower()}: expected :file, "
                        f":module or :static-file", span)
    return _component(head.name, elements[1:], span)


def _component(component_type: str, elements: list[tuple[object, Span]],
               span: Span) -> _Component:
    """A component (or system) from its name and its `:key value` options."""
    given = elements[0][0] if elements else None
    if isinstance(given, Symbol):
        name = given.name.lower()
    elif isinstance(given, str):
        name = given
    else:
        raise _AsdError(f"a {component_type.lower()} needs a name (a string or a symbol)", span)
    options = elements[1:]
    if len(options) % 2:
        raise _AsdError(f"the options of {component_type.lower()} {name} must be pairs "
                        f":key value", span)
    parsed: dict[str, tuple[object, Span]] = {}
    for (key, key_span), (value, value_span) in zip(options[::2], options[1::2], strict=True):
        if not (isinstance(key, Symbol) and key.is_keyword):
            raise _AsdError(f"expected a keyword such as :components in {name}'s options",
                            key_span)
        parsed[key.name] = (value, value_span)
    return _Component(component_type, name, parsed, span)


def _string_option(component: _Component, key: str) -> str | None:
    value = component.option(key)
    if value is not None and not isinstance(value, str):
        raise _AsdError(f":{key.lower()} of {component.name} must be a string",
                        component.options[key][1])
    return value


def _included(component: _Component, features: frozenset[str]) -> bool:
    expression = component.option("IF-FEATURE")
    if expression is None:
        return True
    try:
        return feature_matches(expression, features)
    except FeatureError as problem:
        raise _AsdError(f":if-feature of {component.name}: {problem.message}",
                        component.options["IF-FEATURE"][1]) from None


def _dependency_order(components: list[_Component],
                      diagnostics: list[Diagnostic]) -> list[_Component]:
    """Written order, except that a component's `:depends-on` siblings come first."""
    by_name = {component.name: component for component in components}
    ordered: list[_Component] = []
    done: set[str] = set()

    def visit(component: _Component, chain: tuple[str, ...]) -> None:
        if component.name in done:
            return
        if component.name in chain:
            diagnostics.append(error("asd-error", f"circular :depends-on: "
                                     f"{' -> '.join((*chain, component.name))}", component.span))
            return
        for dependency in _dependency_names(component):
            if dependency in by_name:
                visit(by_name[dependency], (*chain, component.name))
        done.add(component.name)
        ordered.append(component)

    for component in components:
        visit(component, ())
    return ordered


def _dependency_names(component: _Component) -> list[str]:
    depends_on = component.option("DEPENDS-ON")
    if not is_list(depends_on):
        return []
    names = []
    for dependency, _span in elements_with_spans(depends_on, component.span):
        if isinstance(dependency, str):
            names.append(dependency)
        elif isinstance(dependency, Symbol):
            names.append(dependency.name.lower())
    return names
