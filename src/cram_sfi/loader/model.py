"""What loading produces: files with their top-level forms, definitions, diagnostics."""

from __future__ import annotations

from dataclasses import dataclass, field

from cram_sfi.diagnostics import Diagnostic
from cram_sfi.lisp.data import Package, PackageRegistry, Span, Symbol


@dataclass(frozen=True, slots=True)
class TopLevelForm:
    """A form as read at top level, with the package that was current when it was read."""

    form: object
    span: Span
    package: Package


@dataclass(slots=True)
class SourceFile:
    """One file read, with its top-level forms in read order (up to a reader error, if any)."""

    path: str
    forms: list[TopLevelForm] = field(default_factory=list)


@dataclass(frozen=True, slots=True)
class Definition:
    """A top-level definition found without executing anything.

    `kind` is one of: package, plan, function, macro, condition, class, generic, method,
    variable, constant, fact-group, other (a top-level form of no known kind; `name` is its
    operator, or NIL for a top-level atom). `details` always has `form` (the defining form) and
    `package` (the package it was read in); the other keys depend on the kind (see `definitions`).
    """

    kind: str
    name: Symbol
    span: Span
    file: str
    details: dict


@dataclass(slots=True)
class LoadResult:
    registry: PackageRegistry
    files: list[SourceFile] = field(default_factory=list)
    definitions: list[Definition] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    # Packages that existed before loading (cram-sfi's own: CPL, DESIG, ...): not "undefined".
    preloaded_packages: frozenset[Package] = frozenset()

    @property
    def has_errors(self) -> bool:
        return any(diagnostic.severity == "error" for diagnostic in self.diagnostics)
