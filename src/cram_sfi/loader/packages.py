"""`defpackage` and `in-package`, applied to a package registry without evaluating anything."""

from __future__ import annotations

from collections.abc import Callable

from cram_sfi.diagnostics import Diagnostic, InputError, error, warning
from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    SFI_IMPL,
    Cons,
    Package,
    PackageRegistry,
    Span,
    Symbol,
    iter_list,
)
from cram_sfi.reader.packages import apply_in_package, designator_name, find_or_create_package

__all__ = ["apply_defpackage", "apply_in_package", "elements_with_spans", "lend_package_names"]

_STANDARD_PACKAGES = (COMMON_LISP, KEYWORD, SFI_IMPL)
_ACCEPTED_WITHOUT_EFFECT = ("DOCUMENTATION", "SIZE")


def elements_with_spans(form: object, default: Span) -> list[tuple[object, Span]]:
    """The elements of a read list with their spans (`default` where a span is missing)."""
    pairs = []
    cell = form
    while isinstance(cell, Cons):
        pairs.append((cell.car, cell.car_pos or default))
        cell = cell.cdr
    return pairs


def apply_defpackage(form: object, registry: PackageRegistry, span: Span,
                     diagnostics: list[Diagnostic] | None = None) -> Package:
    """# (defpackage name (:nicknames ...) (:use ...) (:export ...) ...) -> the package.

    Options are applied in the standard order (shadowing before use before import before export),
    whatever order they are written in. Packages named in `:use` and `:import-from` that nobody
    defined are created (with a warning in `diagnostics`).
    """
    sink: list[Diagnostic] = [] if diagnostics is None else diagnostics
    elements = elements_with_spans(form, span)[1:]
    name = designator_name(elements[0][0]) if elements else None
    if name is None:
        raise InputError(error("bad-package-form", "defpackage expects a package name "
                               "(a keyword, a string or a #:symbol), then options", span))
    if registry.find(name) in _STANDARD_PACKAGES:
        raise InputError(error("bad-package-form",
                               f"the standard package {name} cannot be redefined", span))
    package = _defined_package(registry, name)
    options = [_option(option, option_span) for option, option_span in elements[1:]]
    for keyword_name, arguments, option_span in sorted(options, key=_option_rank):
        apply_option = _OPTIONS.get(keyword_name)
        if apply_option is not None:
            apply_option(package, arguments, registry, option_span, sink)
        elif keyword_name not in _ACCEPTED_WITHOUT_EFFECT:
            sink.append(warning("ignored-package-option",
                                f"defpackage option :{keyword_name} is ignored by cram-sfi",
                                option_span))
    return package


def _defined_package(registry: PackageRegistry, name: str) -> Package:
    """The package a defpackage of `name` defines: a placeholder of that name (made for a
    `name:sym` read earlier) is taken over, its use list being the defpackage's alone."""
    package = registry.define(name)
    if package.placeholder:
        package.placeholder = False
        package.use_list.clear()
    return package


def _option(option: object, span: Span) -> tuple[str, list[object], Span]:
    head = option.car if isinstance(option, Cons) else None
    if not (isinstance(head, Symbol) and head.is_keyword):
        raise InputError(error("bad-package-form", "a defpackage option must be a list such as "
                               "(:use ...), (:export ...) or (:nicknames ...)", span))
    return head.name, list(iter_list(option.cdr)), span


def _option_rank(option: tuple[str, list[object], Span]) -> int:
    order = ("NICKNAMES", "SHADOW", "SHADOWING-IMPORT-FROM", "USE", "IMPORT-FROM", "INTERN",
             "EXPORT")
    return order.index(option[0]) if option[0] in order else len(order)


def _names(arguments: list[object], option: str, span: Span) -> list[str]:
    names = [designator_name(argument) for argument in arguments]
    if None in names:
        raise InputError(error("bad-package-form", f"(:{option} ...) expects names: keywords, "
                               f"strings or #:symbols", span))
    return names


def _add_nicknames(package: Package, arguments: list[object], registry: PackageRegistry,
                   span: Span, sink: list[Diagnostic]) -> None:
    for nickname in _names(arguments, "nicknames", span):
        owner = registry.find(nickname)
        if owner is not None and owner.placeholder:
            registry.absorb(owner, package)
        elif owner is not None and owner is not package:
            sink.append(warning("nickname-conflict", f"nickname {nickname} of {package.name} "
                                f"already names the package {owner.name}: ignored it", span))
        else:
            registry.define(package.name, [nickname])


def _use(package: Package, arguments: list[object], registry: PackageRegistry, span: Span,
         sink: list[Diagnostic]) -> None:
    for name in _names(arguments, "use", span):
        used = find_or_create_package(registry, name, span, sink)
        if used is not package and used not in package.use_list:
            package.use_list.append(used)


def _export(package: Package, arguments: list[object], registry: PackageRegistry, span: Span,
            sink: list[Diagnostic]) -> None:
    for name in _names(arguments, "export", span):
        package.export(package.intern(name))


def _intern(package: Package, arguments: list[object], registry: PackageRegistry, span: Span,
            sink: list[Diagnostic]) -> None:
    for name in _names(arguments, "intern", span):
        package.intern(name)


def _shadow(package: Package, arguments: list[object], registry: PackageRegistry, span: Span,
            sink: list[Diagnostic]) -> None:
    for name in _names(arguments, "shadow", span):
        if name not in package.internal and name not in package.external:
            package.internal[name] = Symbol(name, package)
        package.shadowed.add(name)


def _import_from(package: Package, arguments: list[object], registry: PackageRegistry,
                 span: Span, sink: list[Diagnostic]) -> None:
    for symbol in _imported_symbols(arguments, "import-from", registry, span, sink):
        if package.find_symbol(symbol.name) is not symbol:
            package.internal[symbol.name] = symbol


def _shadowing_import_from(package: Package, arguments: list[object],
                           registry: PackageRegistry, span: Span,
                           sink: list[Diagnostic]) -> None:
    for symbol in _imported_symbols(arguments, "shadowing-import-from", registry, span, sink):
        package.external.pop(symbol.name, None)
        package.internal[symbol.name] = symbol
        package.shadowed.add(symbol.name)


def _imported_symbols(arguments: list[object], option: str, registry: PackageRegistry,
                      span: Span, sink: list[Diagnostic]) -> list[Symbol]:
    names = _names(arguments, option, span)
    if not names:
        raise InputError(error("bad-package-form",
                               f"(:{option} package name...) expects a package name", span))
    source = find_or_create_package(registry, names[0], span, sink)
    symbols = []
    for name in names[1:]:
        symbol = source.find_symbol(name)
        if symbol is None and source in _STANDARD_PACKAGES:
            raise InputError(error("bad-package-form", f"{source.name} has no symbol "
                                   f"named {name} to import", span))
        symbols.append(symbol or source.intern(name))
    return symbols


_OptionHandler = Callable[[Package, list[object], PackageRegistry, Span, list[Diagnostic]], None]
_OPTIONS: dict[str, _OptionHandler] = {
    "NICKNAMES": _add_nicknames,
    "USE": _use,
    "EXPORT": _export,
    "INTERN": _intern,
    "SHADOW": _shadow,
    "IMPORT-FROM": _import_from,
    "SHADOWING-IMPORT-FROM": _shadowing_import_from,
}


def lend_package_names(text: str, path: str, features: frozenset[str],
                       registry: PackageRegistry) -> None:
    """A substituted system's own file `text` gives the substitute's packages the real ones'
    names, nicknames and exports: each `defpackage` it holds at top level (read, not run, in a
    registry of its own: nothing else it names is made) makes or extends the package of that
    name, as the substitute's. Its use list and shadows are not taken: the substitute's
    symbols are its own, and what it does not define of the exports is unknown. Reading stops
    at the first form the reader cannot read without running code."""
    from cram_sfi.reader import Reader, ReaderError
    from cram_sfi.reader.packages import operator_name

    scratch = PackageRegistry()
    try:
        for form in Reader(text, path, scratch, scratch.cl_user, features):
            if operator_name(form) == "DEFPACKAGE":
                _lend(form, registry)
    except (ReaderError, InputError):
        return


def _lend(form: Cons, registry: PackageRegistry) -> None:
    elements = list(iter_list(form.cdr))
    name = designator_name(elements[0]) if elements else None
    if name is None:
        return
    options = [(option.car.name, list(iter_list(option.cdr))) for option in elements[1:]
               if isinstance(option, Cons) and isinstance(option.car, Symbol)]
    names = {option: [designator_name(argument) for argument in arguments]
             for option, arguments in options if option in ("NICKNAMES", "EXPORT")}
    package = registry.find(name)
    if package is None or package.placeholder:
        package = registry.define(name)
        if not package.use_list:
            package.use_list.append(registry.common_lisp)
        package.placeholder = False
        package.substitute = True
    if package in _STANDARD_PACKAGES or not package.substitute:
        return  # a package of the sources, or a standard one, is not a substitute's to extend
    for nickname in filter(None, names.get("NICKNAMES", ())):
        owner = registry.find(nickname)
        if owner is None:
            registry.define(package.name, [nickname])
        elif owner.placeholder:
            registry.absorb(owner, package)
    for exported in filter(None, names.get("EXPORT", ())):
        package.export(package.intern(exported))
