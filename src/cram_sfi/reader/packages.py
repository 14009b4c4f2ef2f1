"""Package designators, `in-package`, and packages created on first use.

An unknown package is not an error: plans name many packages whose `defpackage` is not among the
files analysed. It is created (using COMMON-LISP) with an `unknown-package` warning.
"""

from __future__ import annotations

import difflib

from cram_sfi.diagnostics import Diagnostic, InputError, error, warning
from cram_sfi.lisp.data import Char, Cons, Package, PackageRegistry, Span, Symbol, list_items


def designator_name(designator: object) -> str | None:
    """The name a string designator (`:kw`, `"NAME"`, `#:sym`, `#\\c`) stands for, else None."""
    if isinstance(designator, str):
        return designator
    if isinstance(designator, Symbol):
        return designator.name
    if isinstance(designator, Char):
        return designator.char
    return None


def operator_name(form: object) -> str | None:
    """The name of the symbol heading a list form, whatever its package, else None."""
    if isinstance(form, Cons) and isinstance(form.car, Symbol):
        return form.car.name
    return None


def find_or_create_package(registry: PackageRegistry, name: str, span: Span | None,
                           diagnostics: list[Diagnostic]) -> Package:
    """The package `name`; created (using COMMON-LISP, with a warning) if nobody defined it."""
    package = registry.find(name)
    if package is None:
        hint = _close_package_name(registry, name)
        package = registry.define(name)
        package.use_list.append(registry.common_lisp)
        package.placeholder = True
        diagnostics.append(warning(
            "unknown-package",
            f"package {name} is not defined in the files read so far: "
            f"created it (using COMMON-LISP); a later defpackage of it takes it over{hint}",
            span))
    return package


def _close_package_name(registry: PackageRegistry, name: str) -> str:
    """`; did you mean P?` for the package name or nickname closest to a misspelt `name`."""
    names = sorted({alias for package in registry.all() if not package.placeholder
                    for alias in (package.name, *package.nicknames)})
    close = difflib.get_close_matches(name, names, n=1, cutoff=0.8)
    return f"; did you mean {close[0]}?" if close else ""


def apply_in_package(form: object, registry: PackageRegistry, span: Span,
                     diagnostics: list[Diagnostic] | None = None) -> Package:
    """# (in-package name) -> the package to read the following forms in."""
    arguments = list_items(form.cdr) if isinstance(form, Cons) else []
    name = designator_name(arguments[0]) if len(arguments) == 1 else None
    if name is None:
        raise InputError(error(
            "bad-package-form",
            "in-package expects one package name (a keyword, a string or a #:symbol)", span))
    return find_or_create_package(registry, name, span, [] if diagnostics is None else diagnostics)
