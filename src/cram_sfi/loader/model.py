"""What loading produces: files with their top-level forms, definitions, diagnostics."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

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


class Resolution(Enum):
    """How a system that was needed was resolved; the values never change."""

    SOURCE = "source"          # its files were loaded, from its .asd
    SUBSTITUTE = "substitute"  # cram-sfi's own version stands in (loader/substitutes.py)
    MISSING = "missing"        # found nowhere: what it defines is unknown to the analysis


@dataclass(frozen=True, slots=True)
class ResolvedSystem:
    """A system in load order: how it was resolved, the .asd it was read from (if found), the
    systems that needed it (none for one given on the command line) and its files (those of a
    system loaded from source)."""

    name: str
    resolution: Resolution
    asd: str | None = None
    needed_by: tuple[str, ...] = ()
    files: tuple[str, ...] = ()
    # A substitute's own files, when found: never loaded, only read for the names of its
    # packages (loader.packages.lend_package_names).
    package_files: tuple[str, ...] = ()


@dataclass(slots=True)
class LoadResult:
    registry: PackageRegistry
    files: list[SourceFile] = field(default_factory=list)
    definitions: list[Definition] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    systems: list[ResolvedSystem] = field(default_factory=list)
    # Packages that existed before loading (cram-sfi's own: CPL, DESIG, ...): not "undefined".
    preloaded_packages: frozenset[Package] = frozenset()

    @property
    def has_errors(self) -> bool:
        return any(diagnostic.severity == "error" for diagnostic in self.diagnostics)
