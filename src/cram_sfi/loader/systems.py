"""ASDF systems by name, resolved as ASDF resolves them, without evaluating any .asd.

Where systems are: a *registry* of directories searched in order (each below its depth, hidden
folders skipped), as `--systems DIR` and `CL_SOURCE_REGISTRY` give them. As in ASDF, a system
`foo` or `foo/bar` is looked for in the files `foo.asd`; a name any .asd read so far defines is
found too. When two files define a name, the first found (in registry order, then sorted path
order) wins, with a warning naming both.

Resolving a system loads its dependencies first, each once, depth first in written order;
substitutes (loader/substitutes.py) stand in for the systems cram-sfi cannot run, and a system
found nowhere is a `missing-system` warning naming those that need it.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, InputError, error, warning
from cram_sfi.lisp.data import Cons, PackageRegistry, Span, Symbol, list_items
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.loader.asd import SystemDefinition, read_asd, system_dependencies, system_files
from cram_sfi.loader.model import Resolution, ResolvedSystem
from cram_sfi.loader.substitutes import Substitution, substitution_of
from cram_sfi.reader import Reader

_REGISTRY_VARIABLE = "CL_SOURCE_REGISTRY"
_IGNORED_DIRECTIVES = ("INHERIT-CONFIGURATION", "IGNORE-INHERITED-CONFIGURATION",
                       "IGNORE-INVALID-ENTRIES", "EXCLUDE", "ALSO-EXCLUDE")


@dataclass(frozen=True, slots=True)
class SearchDirectory:
    """A directory of the registry: its .asd files up to `depth` folders below it (None: the
    whole tree, 0: the directory alone). One the user named (`--systems`) must exist; one of
    CL_SOURCE_REGISTRY is skipped when it does not, as ASDF does."""

    directory: Path
    depth: int | None = None
    named: bool = False


@dataclass(frozen=True, slots=True)
class SystemSearch:
    """Where systems are looked for (after the paths given), and the systems to load by name."""

    directories: tuple[SearchDirectory, ...] = ()
    names: tuple[str, ...] = ()


NO_SEARCH = SystemSearch()


def system_search(directories: list[str], names: list[str],
                  source_registry: str | None = None) -> SystemSearch:
    """The trees of `--systems DIR`, then those of the CL_SOURCE_REGISTRY text."""
    trees = [SearchDirectory(Path(directory), named=True) for directory in directories]
    registered = source_registry_directories(source_registry or "")
    return SystemSearch(tuple(trees + registered), tuple(name.lower() for name in names))


def source_registry_directories(text: str) -> list[SearchDirectory]:
    """CL_SOURCE_REGISTRY in ASDF's shell syntax: directories separated by `:`; `DIR//` is the
    tree below DIR, `DIR` the directory alone; an empty entry (inherit the rest of ASDF's
    configuration, which cram-sfi does not have) is ignored. Text that starts with `(` is
    ASDF's configuration form instead (`_configured_directories`)."""
    if text.lstrip().startswith("("):
        return _configured_directories(text)
    entries = []
    for entry in text.split(":"):
        if entry.endswith("//"):
            entries.append(SearchDirectory(Path(entry.rstrip("/") or "/")))
        elif entry:
            entries.append(SearchDirectory(Path(entry), depth=0))
    return entries


def _configured_directories(text: str) -> list[SearchDirectory]:
    """# (:source-registry (:tree "dir") (:directory "dir") :inherit-configuration ...)

    Exclusion patterns and the inheritance directives do not change what cram-sfi finds
    (hidden folders are always skipped, and there is nothing to inherit); anything else is an
    input error, as is unreadable text."""
    form = Reader(text, _REGISTRY_VARIABLE, PackageRegistry()).read()
    items = list_items(form) if isinstance(form, Cons) else []
    if not (items and _keyword_name(items[0]) == "SOURCE-REGISTRY"):
        raise _registry_error("expected (:source-registry directive ...)")
    entries = []
    for directive in items[1:]:
        if _keyword_name(directive) in _IGNORED_DIRECTIVES:
            continue
        parts = list_items(directive) if isinstance(directive, Cons) else []
        kind = _keyword_name(parts[0]) if parts else None
        if kind in _IGNORED_DIRECTIVES:
            continue
        if kind not in ("TREE", "DIRECTORY") or len(parts) != 2 or not isinstance(parts[1], str):
            raise _registry_error(f"unsupported directive {prin1_to_string(directive)}: "
                                  f"expected (:tree \"dir\") or (:directory \"dir\")")
        entries.append(SearchDirectory(Path(parts[1]), None if kind == "TREE" else 0))
    return entries



def _keyword_name(value: object) -> str | None:
    return value.name if isinstance(value, Symbol) and value.is_keyword else None


def _registry_error(message: str) -> InputError:
    return InputError(error("bad-source-registry", f"{_REGISTRY_VARIABLE}: {message}"))


def asd_files_below(directory: Path, depth: int | None = None) -> list[Path]:
    """The .asd files in `directory` and up to `depth` folders below it, depth first in name
    order; hidden and symlinked folders are not entered."""
    found = []
    for root, folders, files in os.walk(directory):
        level = len(Path(root).relative_to(directory).parts)
        folders[:] = sorted(folder for folder in folders if not folder.startswith(".")
                            and not os.path.islink(os.path.join(root, folder))
                            and (depth is None or level < depth))
        found.extend(Path(root) / name for name in sorted(files) if name.endswith(".asd"))
    return sorted(found, key=lambda path: path.parts)


class SystemRegistry:
    """System names -> their definitions, read from .asd files when first needed.

    An .asd read because it was given on the command line reports its problems as errors; one
    read because a name was looked up, as warnings (its systems are then unknown)."""

    def __init__(self, features: frozenset[str], diagnostics: list[Diagnostic]):
        self.features = features
        self.diagnostics = diagnostics
        self._candidates: dict[str, list[Path]] = {}   # file stem -> .asd files, in order
        self._read: dict[Path, list[SystemDefinition]] = {}
        self._definitions: dict[str, SystemDefinition] = {}

    def add_directory(self, entry: SearchDirectory) -> None:
        if not entry.directory.is_dir():
            if entry.named:
                self.diagnostics.append(error(
                    "missing-path", "no such directory: expected a directory of systems "
                    "(.asd files) after --systems", file=str(entry.directory)))
            return
        for asd in asd_files_below(entry.directory, entry.depth):
            self._candidates.setdefault(asd.stem.lower(), []).append(asd)

    def read(self, asd: Path, given: bool = True) -> list[SystemDefinition]:
        """The systems `asd` defines (read once), registered under their names."""
        key = asd.resolve()
        if key not in self._read:
            problems: list[Diagnostic] = []
            self._read[key] = read_asd(asd, self.features, problems)
            self.diagnostics.extend(problems if given else map(_as_warning, problems))
            for definition in self._read[key]:
                self._register(definition)
        return self._read[key]

    def find(self, name: str) -> SystemDefinition | None:
        """The definition of system `name`: one read already, else the first in the files
        `primary.asd` (all of them are read, to warn of duplicates)."""
        if name not in self._definitions:
            for asd in self._candidates.get(name.split("/")[0], ()):
                self.read(asd, given=False)
        return self._definitions.get(name)

    def _register(self, definition: SystemDefinition) -> None:
        known = self._definitions.setdefault(definition.name, definition)
        if known is not definition and known.asd.resolve() != definition.asd.resolve():
            self.diagnostics.append(warning(
                "duplicate-system", f"system {definition.name} is defined in {known.asd} and "
                f"in {definition.asd}: the first is used", definition.span))


def _as_warning(diagnostic: Diagnostic) -> Diagnostic:
    if diagnostic.severity != "error":
        return diagnostic
    return warning(diagnostic.code, f"{diagnostic.message} (the systems of this .asd are "
                   f"unknown)", diagnostic.span, diagnostic.file)


@dataclass(slots=True)
class _Resolving:
    name: str
    resolution: Resolution
    asd: str | None
    needed_by: list[str] = field(default_factory=list)
    files: tuple[str, ...] = ()
    first_need: Span | None = None
    package_files: tuple[str, ...] = ()


class SystemResolver:
    """Resolves systems into load order, each once; `.finish()` gives the result."""

    def __init__(self, registry: SystemRegistry, features: frozenset[str],
                 diagnostics: list[Diagnostic]):
        self.registry = registry
        self.features = features
        self.diagnostics = diagnostics
        self._resolved: dict[str, _Resolving] = {}
        self._chain: list[str] = []

    def require(self, name: str, needed_by: str | None = None, span: Span | None = None,
                weak: bool = False) -> list[str]:
        """Resolve system `name` and its dependencies; the files that are new to load."""
        if name in self._resolved:
            self._note_need(self._resolved[name], needed_by, span)
            return []
        if name in self._chain:
            cycle = " -> ".join([*self._chain[self._chain.index(name):], name])
            self.diagnostics.append(error("asd-error", f"circular system dependency: {cycle}",
                                          span))
            return []
        substitution = substitution_of(name)
        definition = self.registry.find(name)
        if substitution is Substitution.ALWAYS or (definition is None and substitution is not None):
            return self._substitute(name, definition, needed_by, span)
        if definition is None:
            if weak:
                return []
            return self._record(_Resolving(name, Resolution.MISSING, None), needed_by, span)
        return self._load(definition, needed_by, span)

    def finish(self) -> list[ResolvedSystem]:
        """The systems resolved, in load order; adds a warning for each missing one (call it
        once, when everything is resolved)."""
        for system in self._resolved.values():
            if system.resolution is Resolution.MISSING:
                self.diagnostics.append(_missing_warning(system))
        return [ResolvedSystem(system.name, system.resolution, system.asd,
                               tuple(system.needed_by), system.files, system.package_files)
                for system in self._resolved.values()]

    def _substitute(self, name: str, definition: SystemDefinition | None,
                    needed_by: str | None, span: Span | None) -> list[str]:
        """A substitute stands in for the system's own files, not for its dependencies: those
        the real .asd names are resolved as the real system's (code over the substitute may
        use what they define, as it could over the real one)."""
        files: list[str] = []
        own: list[str] = []
        if definition is not None:
            files = self._dependencies(definition)
            own = system_files(definition, self.features, [])  # read for its packages alone
        system = _Resolving(name, Resolution.SUBSTITUTE,
                            None if definition is None else str(definition.asd),
                            package_files=tuple(own))
        return files + self._record(system, needed_by, span)

    def _dependencies(self, definition: SystemDefinition) -> list[str]:
        files: list[str] = []
        self._chain.append(definition.name)
        for dependency in system_dependencies(definition, self.features, self.diagnostics):
            files += self.require(dependency.name, definition.name, dependency.span,
                                  dependency.weak)
        self._chain.pop()
        return files

    def _load(self, definition: SystemDefinition, needed_by: str | None,
              span: Span | None) -> list[str]:
        files = self._dependencies(definition)
        own = system_files(definition, self.features, self.diagnostics)
        system = _Resolving(definition.name, Resolution.SOURCE, str(definition.asd),
                            files=tuple(own))
        return files + self._record(system, needed_by, span)

    def _record(self, system: _Resolving, needed_by: str | None, span: Span | None) -> list[str]:
        self._resolved[system.name] = system
        self._note_need(system, needed_by, span)
        return list(system.files)

    @staticmethod
    def _note_need(system: _Resolving, needed_by: str | None, span: Span | None) -> None:
        if needed_by is not None and needed_by not in system.needed_by:
            system.needed_by.append(needed_by)
        if system.first_need is None:
            system.first_need = span


def _missing_warning(system: _Resolving) -> Diagnostic:
    needers = ", ".join(system.needed_by) or "the command line (--system)"
    return warning("missing-system", f"system {system.name} is not found (needed by "
                   f"{needers}): what it defines is unknown to the analysis; say where it is "
                   f"with --systems DIR or CL_SOURCE_REGISTRY", system.first_need)
