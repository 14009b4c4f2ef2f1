"""From the paths a user gives (files, directories, .asd files) to .lisp files in load order."""

from __future__ import annotations

import os
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, error, warning
from cram_sfi.loader.asd import asd_files

_PACKAGE_FILES = ("package.lisp", "packages.lisp")


def source_files(paths: list[str], features: frozenset[str],
                 diagnostics: list[Diagnostic]) -> list[str]:
    """The .lisp files the paths stand for, each once (first occurrence), in load order."""
    files: list[str] = []
    seen: set[str] = set()
    for given in paths:
        for file in _files_for(given, features, diagnostics):
            identity = os.path.realpath(file)
            if identity not in seen:
                seen.add(identity)
                files.append(file)
    return files


def _files_for(given: str, features: frozenset[str], diagnostics: list[Diagnostic]) -> list[str]:
    path = Path(given)
    if not path.exists():
        diagnostics.append(error("missing-path", "no such file or directory: expected a .lisp "
                                 "file, a directory or an .asd file", file=given))
        return []
    if path.is_dir():
        try:
            files = [os.path.normpath(file) for file in lisp_files_below(path)]
        except OSError as problem:
            diagnostics.append(error("unreadable-file", f"cannot list the directory "
                                     f"{problem.filename}: {problem.strerror}", file=given))
            return []
        if not files:
            diagnostics.append(warning("no-lisp-files", "no .lisp files in this directory",
                                       file=given))
        return files
    if path.suffix == ".asd":
        return asd_files(path, features, diagnostics)
    return [os.path.normpath(path)]


def lisp_files_below(directory: Path) -> list[Path]:
    """Every *.lisp file below `directory`, depth first in name order; in each directory
    package.lisp / packages.lisp come first, then the other files, then the sub-directories.
    Hidden and symlinked directories are not entered."""
    entries = sorted(directory.iterdir(), key=lambda entry: entry.name)
    files = sorted((entry for entry in entries if entry.suffix == ".lisp" and entry.is_file()),
                   key=lambda file: (file.name not in _PACKAGE_FILES, file.name))
    subdirectories = [entry for entry in entries if entry.is_dir() and not entry.is_symlink()
                      and not entry.name.startswith(".")]
    return files + [file for subdirectory in subdirectories
                    for file in lisp_files_below(subdirectory)]
