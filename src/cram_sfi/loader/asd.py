"""ASDF `.asd` files, read (never evaluated): the systems they define, each system's
dependencies, and the Lisp files of its `:components` in load order.

`(defsystem name :pathname "dir" :depends-on (...) :components (...))`: components are
`(:file "name")` (the file name.lisp), `(:module "name" :components (...))` (a sub-directory, or
`:pathname`), and static files (ignored); a component's `:depends-on` siblings come before it,
under `:serial t` each component comes after the one written before it, and `:if-feature` is
tested against the feature set. A `:pathname` is a string or a pathname (`#p"..."`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, InputError, error, warning
from cram_sfi.lisp.data import NIL, PackageRegistry, Pathname, Span, Symbol, is_list, list_items
from cram_sfi.loader.packages import apply_defpackage, apply_in_package, elements_with_spans
from cram_sfi.loader.text import read_source_text
from cram_sfi.reader import Reader, ReaderError
from cram_sfi.reader.features import FeatureError, feature_matches
from cram_sfi.reader.packages import operator_name

_FILE_TYPES = ("FILE", "CL-SOURCE-FILE")
_IGNORED_TYPES = ("STATIC-FILE", "DOC-FILE", "HTML-FILE")
# System options that name other systems, in the order ASDF needs them.
_DEPENDENCY_OPTIONS = ("DEFSYSTEM-DEPENDS-ON", "DEPENDS-ON", "WEAKLY-DEPENDS-ON")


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


@dataclass(frozen=True, slots=True)
class SystemDefinition:
    """One `defsystem` form of an .asd file, as read."""

    name: str
    asd: Path
    component: _Component

    @property
    def span(self) -> Span:
        return self.component.span


@dataclass(frozen=True, slots=True)
class Dependency:
    """A system named by a system's `:depends-on` (or `:defsystem-depends-on`, or
    `:weakly-depends-on`: `weak`, loaded only when found)."""

    name: str
    weak: bool
    span: Span


def read_asd(asd: Path, features: frozenset[str],
             diagnostics: list[Diagnostic]) -> list[SystemDefinition]:
    """The systems `asd` defines, in written order (those before a reader error, if any)."""
    text = read_source_text(str(asd), diagnostics)
    if text is None:
        return []
    forms, complete = _systems(text, str(asd), features, diagnostics)
    if not forms and complete:
        diagnostics.append(error("asd-error", "no defsystem form found: expected "
                                 "(defsystem \"name\" :components (...))", file=str(asd)))
    definitions = []
    for form, span in forms:
        try:
            system = _component("SYSTEM", elements_with_spans(form, span)[1:], span)
        except _AsdError as problem:
            diagnostics.append(error("asd-error", problem.message, problem.span))
            continue
        definitions.append(SystemDefinition(system.name, asd, system))
    return definitions


def system_files(definition: SystemDefinition, features: frozenset[str],
                 diagnostics: list[Diagnostic]) -> list[str]:
    """The .lisp files of the system's components, in load order."""
    system = definition.component
    try:
        pathname = _directory_option(system)
        return _components_files(system, definition.asd.parent / (pathname or ""), features,
                                 diagnostics)
    except _AsdError as problem:
        diagnostics.append(error("asd-error", problem.message, problem.span))
        return []


def system_dependencies(definition: SystemDefinition, features: frozenset[str],
                        diagnostics: list[Diagnostic]) -> list[Dependency]:
    """The systems this one needs, in the order ASDF loads them: `:defsystem-depends-on`,
    `:depends-on`, then `:weakly-depends-on`. A dependency is a name, `(:version name
    version)`, `(:feature expression dependency)` (only when the expression holds) or
    `(:require name)`; a malformed one is an error, and skipped."""
    dependencies = []
    for option in _DEPENDENCY_OPTIONS:
        entry = definition.component.options.get(option)
        if entry is None or not is_list(entry[0]):
            continue
        for element, span in elements_with_spans(entry[0], entry[1]):
            try:
                name = _dependency_name(element, features, span)
            except _AsdError as problem:
                diagnostics.append(error("asd-error", problem.message, problem.span))
                continue
            if name is not None:
                dependencies.append(Dependency(name, option == "WEAKLY-DEPENDS-ON", span))
    return dependencies


def _dependency_name(element: object, features: frozenset[str], span: Span) -> str | None:
    """The system `element` names, or None for a feature dependency that does not hold."""
    if isinstance(element, str | Symbol):
        return _name_of(element)
    items = list_items(element) if is_list(element) else []
    head = items[0].name if items and isinstance(items[0], Symbol) else None
    if head in ("VERSION", "REQUIRE") and len(items) >= 2 and _name_of(items[1]):
        return _name_of(items[1])
    if head == "FEATURE" and len(items) == 3:
        try:
            holds = feature_matches(items[1], features)
        except FeatureError as problem:
            raise _AsdError(f"a (:feature ...) dependency: {problem.message}", span) from None
        return _dependency_name(items[2], features, span) if holds else None
    raise _AsdError("a dependency must be a system name, (:version name version), "
                    "(:feature expression name) or (:require name)", span)


def _name_of(designator: object) -> str | None:
    """A system or component name as ASDF takes it: a string, or a symbol's name in lower
    case."""
    if isinstance(designator, Symbol):
        return designator.name.lower()
    return designator if isinstance(designator, str) else None


def _systems(text: str, file: str, features: frozenset[str],
             diagnostics: list[Diagnostic]) -> tuple[list[tuple[object, Span]], bool]:
    """The defsystem forms of an .asd text, and whether all of it was readable.

    The .asd's own packages (asdf-user, ...) live in a registry of their own.
    """
    registry = PackageRegistry()
    reader = Reader(text, file, registry, features=features, hooks=_UnevaluatedAsd())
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


class _UnevaluatedAsd:
    """Reader hooks for an .asd, which is never evaluated: `#.form` reads as an unknown value
    (an uninterned symbol), so that a defsystem with a value computed at read time (fiveam's
    `:version`) is still read; `#S` and reader macros cannot be read in an .asd."""

    def read_eval(self, form: object, span: Span) -> object:
        return Symbol("READ-TIME-VALUE")

    def make_structure(self, name: object, initargs: list, span: Span) -> object:
        raise ReaderError("#S cannot be read in an .asd file: it is never evaluated", span)

    def call_reader_macro(self, function: object, stream: object, arguments: tuple,
                          span: Span) -> tuple:
        raise ReaderError("a reader macro cannot be read in an .asd file: it is never "
                          "evaluated", span)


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
    serial = parent.option("SERIAL") not in (None, NIL)
    for component in _dependency_order(components, serial, features, diagnostics):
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
    if component.type in _FILE_TYPES:
        path = os.path.normpath(_file_path(component, directory))
        if not os.path.isfile(path):
            raise _AsdError(f"the component file {path} does not exist", component.span)
        return [path]
    if component.type == "MODULE":
        pathname = _directory_option(component)
        subdirectory = directory / (component.name if pathname is None else pathname)
        return _components_files(component, subdirectory, features, diagnostics)
    if component.type not in _IGNORED_TYPES:
        diagnostics.append(warning(
            "unsupported-component", f"the component {component.name} is of type "
            f"{component.type.lower()}, an ASDF extension's (expected :file, :module or "
            f":static-file): it is not loaded, and what it defines is unknown",
            component.span))
    return []


def _file_path(component: _Component, directory: Path) -> Path:
    """name.lisp, or the `:pathname` (.lisp added to a string without a type)."""
    given = component.option("PATHNAME")
    if isinstance(given, Pathname):
        return directory / _pathname_text(given, component, "lisp")
    pathname = _string_option(component, "PATHNAME")
    path = directory / (pathname or component.name)
    if not path.suffix or pathname is None:
        path = path.with_name(path.name + ".lisp")
    return path


def _directory_option(component: _Component) -> str | None:
    """The directory a system's or module's `:pathname` names (a pathname's name and type, if
    any, do not count: ASDF merges the children's names over them)."""
    given = component.option("PATHNAME")
    if isinstance(given, Pathname):
        return _pathname_text(Pathname(given.host, given.device, given.directory, NIL, NIL,
                                       NIL), component, None)
    return _string_option(component, "PATHNAME")


def _pathname_text(pathname: Pathname, component: _Component, default_type: str | None) -> str:
    parts = []
    directory = list_items(pathname.directory) if is_list(pathname.directory) else []
    for part in directory[1:]:
        if isinstance(part, str):
            parts.append(part)
        elif isinstance(part, Symbol) and part.name in ("UP", "BACK"):
            parts.append("..")
        else:
            raise _AsdError(f":pathname of {component.name}: a wild or unknown directory part",
                            component.options["PATHNAME"][1])
    absolute = bool(directory) and isinstance(directory[0], Symbol) \
        and directory[0].name == "ABSOLUTE"
    if isinstance(pathname.name, str):
        file_type = pathname.type if isinstance(pathname.type, str) else default_type
        parts.append(pathname.name if file_type is None else f"{pathname.name}.{file_type}")
    return ("/" if absolute else "") + "/".join(parts)


def _parse_component(element: object, span: Span) -> _Component:
    """A component; its type is a symbol (a keyword, or a class of an ASDF extension such as
    cffi-grovel:grovel-file)."""
    elements = elements_with_spans(element, span)
    head = elements[0][0] if elements else None
    if not isinstance(head, Symbol):
        raise _AsdError("a component must be a list such as (:file \"name\") or "
                        "(:module \"name\" :components (...))", span)
    return _component(head.name, elements[1:], span)


def _component(component_type: str, elements: list[tuple[object, Span]],
               span: Span) -> _Component:
    """A component (or system) from its name and its `:key value` options."""
    name = _name_of(elements[0][0]) if elements else None
    if name is None:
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
        raise _AsdError(f":{key.lower()} of {component.name} must be a string or a pathname",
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


def _dependency_order(components: list[_Component], serial: bool, features: frozenset[str],
                      diagnostics: list[Diagnostic]) -> list[_Component]:
    """Written order, except that a component's `:depends-on` siblings (and under `:serial t`
    the sibling written before it) come first."""
    by_name = {component.name: component for component in components}
    previous = {later.name: earlier.name for earlier, later
                in zip(components, components[1:], strict=False)}
    ordered: list[_Component] = []
    done: set[str] = set()

    def visit(component: _Component, chain: tuple[str, ...]) -> None:
        if component.name in done:
            return
        if component.name in chain:
            diagnostics.append(error("asd-error", f"circular :depends-on: "
                                     f"{' -> '.join((*chain, component.name))}", component.span))
            return
        dependencies = _component_dependencies(component, features, diagnostics)
        if serial and component.name in previous:
            dependencies.insert(0, previous[component.name])
        for dependency in dependencies:
            if dependency in by_name:
                visit(by_name[dependency], (*chain, component.name))
        done.add(component.name)
        ordered.append(component)

    for component in components:
        visit(component, ())
    return ordered


def _component_dependencies(component: _Component, features: frozenset[str],
                            diagnostics: list[Diagnostic]) -> list[str]:
    """The siblings a component's `:depends-on` names, written as system dependencies are."""
    depends_on = component.option("DEPENDS-ON")
    if not is_list(depends_on):
        return []
    names = []
    for dependency, span in elements_with_spans(depends_on, component.span):
        try:
            name = _dependency_name(dependency, features, span)
        except _AsdError as problem:
            diagnostics.append(error("asd-error", problem.message, problem.span))
            continue
        if name is not None:
            names.append(name)
    return names
