"""From the paths a user gives (files, directories, .asd files) and the systems named to load,
to .lisp files in load order and the systems they belong to.

An .asd file stands for its systems, a directory holding .asd files for the systems defined
below it (then for its .lisp files of no system, with a warning), each resolved with its
dependencies (loader/systems.py). The registry searches the paths given first, then the
directories of the `SystemSearch`, then, for a given .asd, its own folder (up to three folders
below it: the subsystems of one project).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, error, note, warning
from cram_sfi.loader.asd import system_files
from cram_sfi.loader.model import ResolvedSystem
from cram_sfi.loader.systems import (
    NO_SEARCH,
    SearchDirectory,
    SystemRegistry,
    SystemResolver,
    SystemSearch,
    asd_files_below,
)

_PACKAGE_FILES = ("package.lisp", "packages.lisp")
# What a file given by name may end in (Common Lisp's usual source file types); below a
# directory only *.lisp files are read.
LISP_SUFFIXES = (".lisp", ".lsp", ".cl")
_OWN_FOLDER_DEPTH = 3
# The model file beside the sources (model/): read, though it is no Lisp source.
MODEL_FILE_NAME = "cram-sfi.toml"


@dataclass(frozen=True, slots=True)
class Sources:
    """The .lisp files to load, in order, and the systems resolved, in load order."""

    files: list[str]
    systems: list[ResolvedSystem]


def sources(paths: list[str], features: frozenset[str], diagnostics: list[Diagnostic],
            search: SystemSearch = NO_SEARCH) -> Sources:
    """The files of the systems `search` names (first), then those the paths stand for, each
    once (first occurrence), in load order."""
    registry = _registry(paths, features, diagnostics, search)
    resolver = SystemResolver(registry, features, diagnostics)
    files: list[str] = []
    for name in search.names:
        files += resolver.require(name)
    for given in paths:
        files += _files_for(given, registry, resolver, diagnostics)
    return Sources(_first_occurrences(files), resolver.finish())


def _registry(paths: list[str], features: frozenset[str], diagnostics: list[Diagnostic],
              search: SystemSearch) -> SystemRegistry:
    registry = SystemRegistry(features, diagnostics)
    given = [Path(path) for path in paths]
    for path in given:
        if path.suffix == ".asd" and path.is_file():
            registry.read(path)
        elif path.is_dir():
            registry.add_directory(SearchDirectory(path))
    for entry in search.directories:
        registry.add_directory(entry)
    for path in given:
        if path.suffix == ".asd" and path.is_file():
            registry.add_directory(SearchDirectory(path.parent, _OWN_FOLDER_DEPTH))
    return registry


def _first_occurrences(files: list[str]) -> list[str]:
    unique: dict[str, str] = {}
    for file in files:
        unique.setdefault(os.path.realpath(file), file)
    return list(unique.values())


def _files_for(given: str, registry: SystemRegistry, resolver: SystemResolver,
               diagnostics: list[Diagnostic]) -> list[str]:
    path = Path(given)
    if not path.exists():
        diagnostics.append(error("missing-path", "no such file or directory: expected a .lisp "
                                 "file, a directory or an .asd file", file=given))
        return []
    if path.is_dir():
        return _directory_files(path, registry, resolver, diagnostics)
    if path.suffix == ".asd":
        files: list[str] = []
        for definition in registry.read(path):
            files += resolver.require(definition.name, span=definition.span)
        return files
    if path.suffix.lower() not in LISP_SUFFIXES:
        diagnostics.append(error("not-lisp-file", f"not a Lisp source file (its name does not "
                                 f"end in {', '.join(LISP_SUFFIXES)}): expected a .lisp file, "
                                 f"a directory or an .asd file", file=given))
        return []
    return [os.path.normpath(path)]


def _directory_files(directory: Path, registry: SystemRegistry, resolver: SystemResolver,
                     diagnostics: list[Diagnostic]) -> list[str]:
    """The files of the systems defined below `directory` (in dependency order), then its
    other .lisp files (today's order, with a warning each)."""
    try:
        every = _files_below(directory)
    except OSError as problem:
        diagnostics.append(error("unreadable-file", f"cannot list the directory "
                                 f"{problem.filename}: {problem.strerror}", file=str(directory)))
        return []
    below = [os.path.normpath(file) for file in every if file.suffix == ".lisp"]
    if not below:
        diagnostics.append(warning("no-lisp-files", "no .lisp files were found in this "
                                   "directory or below it", file=str(directory)))
    definitions = [definition for asd in asd_files_below(directory)
                   for definition in registry.read(asd, given=False)]
    files: list[str] = []
    for definition in definitions:
        files += resolver.require(definition.name, span=definition.span)
    if not definitions:
        _note_skipped(directory, every, diagnostics)
        return below
    owned = {os.path.realpath(file) for definition in definitions
             for file in system_files(definition, registry.features, [])}
    for file in below:
        if os.path.realpath(file) not in owned:
            diagnostics.append(warning("file-outside-systems", "no system of this directory's "
                                       ".asd files lists this file: it is loaded after their "
                                       "files", file=file))
            files.append(file)
    return files


_SKIPPED_NAMES_SHOWN = 5


def _note_skipped(directory: Path, every: list[Path], diagnostics: list[Diagnostic]) -> None:
    """A note naming the files below a directory of no system that are not read (their names
    do not end in .lisp; hidden files and the model file are not named)."""
    skipped = [file for file in every if file.suffix != ".lisp"
               and not file.name.startswith(".") and file.name != MODEL_FILE_NAME]
    if not skipped:
        return
    names = ", ".join(str(file.relative_to(directory)) for file in
                      skipped[:_SKIPPED_NAMES_SHOWN])
    more = len(skipped) - _SKIPPED_NAMES_SHOWN
    shown = f"{names} and {more} more" if more > 0 else names
    what = "a file below this directory is not read, its name not ending" if len(skipped) == 1 \
        else f"{len(skipped)} files below this directory are not read, their names not ending"
    diagnostics.append(note("files-not-read", f"{what} in .lisp: {shown}",
                            file=str(directory)))


def _files_below(directory: Path) -> list[Path]:
    """Every file below `directory`, depth first in name order; in each directory
    package.lisp / packages.lisp come first, then the other files, then the sub-directories.
    Hidden and symlinked directories are not entered."""
    entries = sorted(directory.iterdir(), key=lambda entry: entry.name)
    files = sorted((entry for entry in entries if entry.is_file()),
                   key=lambda file: (file.name not in _PACKAGE_FILES, file.name))
    subdirectories = [entry for entry in entries if entry.is_dir() and not entry.is_symlink()
                      and not entry.name.startswith(".")]
    return files + [file for subdirectory in subdirectories
                    for file in _files_below(subdirectory)]
