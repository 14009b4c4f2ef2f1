"""Packages at run time: exporting, importing, shadowing, using, making, renaming and deleting
packages, and the lists DO-SYMBOLS and WITH-PACKAGE-ITERATOR (in the prelude) walk.

Packages are shared by every state of an analysis, like the definitions: they change while
files load, on the one concrete path loading follows. A name conflict is a PACKAGE-ERROR, as in
SBCL. COMMON-LISP, KEYWORD and cram-sfi's own package are locked (their symbols are shared by
every analysis in the process): changing them is a PACKAGE-ERROR, as SBCL's package locks make
it for COMMON-LISP.
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    NIL,
    SFI_IMPL,
    Cons,
    Package,
    Symbol,
    T,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.builtins.strings import string_designator
from cram_sfi.machine.builtins.symbols import (
    accessible_symbol,
    find_package_named,
    require_package,
)

_LOCKED = (COMMON_LISP, KEYWORD, SFI_IMPL)


def _package(ctx: BuiltinContext, designator: object) -> Package:
    """The package argument: the current package when not given."""
    package = ctx.current_package() if designator is None else require_package(ctx, designator)
    return package


def _unlocked(ctx: BuiltinContext, designator: object, operation: str) -> Package:
    package = _package(ctx, designator)
    if package in _LOCKED:
        raise package_error(package, f"{operation}: the package {package.name} is locked.")
    return package


def package_error(package: object, message: str) -> LispError:
    return LispError("PACKAGE-ERROR", message, PACKAGE=package)


def _symbols(value: object) -> list[Symbol]:
    """A symbol or a list of symbols."""
    items = list(iter_list(value)) if isinstance(value, Cons) else [value]
    if value is NIL:
        return []
    for item in items:
        if type(item) is not Symbol:
            raise type_error(value, "LIST")
    return items


def _names(value: object) -> list[str]:
    """A string designator or a list of them."""
    if value is NIL:
        return []
    items = list(iter_list(value)) if isinstance(value, Cons) else [value]
    return [string_designator(item) for item in items]


def _packages(ctx: BuiltinContext, value: object) -> list[Package]:
    """A package designator or a list of them."""
    if value is NIL:
        return []
    items = list(iter_list(value)) if isinstance(value, Cons) else [value]
    return [require_package(ctx, item) for item in items]


def _present(package: Package, name: str) -> Symbol | None:
    return package.external.get(name) or package.internal.get(name)


def _conflict(operation: str, package: Package, symbols: tuple[Symbol, Symbol]) -> LispError:
    names = ", ".join(symbol.qualified_name() for symbol in symbols)
    return package_error(package, f"{operation} causes name-conflicts in {package.name} "
                                  f"between the following symbols: {names}")


def _users(ctx: BuiltinContext, package: Package) -> list[Package]:
    return [other for other in ctx.registry().all() if package in other.use_list]


# --- exporting and importing --------------------------------------------------------------------

@builtin("EXPORT", context=True)
def export(ctx: BuiltinContext, symbols: object, package: object = None) -> object:
    """(export symbols &optional package): each must be accessible there; an inherited one
    is imported first."""
    home = _unlocked(ctx, package, "EXPORT")
    chosen = _symbols(symbols)
    missing = [s for s in chosen if (accessible_symbol(home, s.name) or (None,))[0] is not s]
    if missing:
        names = " ".join(symbol.qualified_name() for symbol in missing)
        raise package_error(home, f"These symbols are not accessible in the {home.name} "
                                  f"package: ({names})")
    for symbol in chosen:
        for user in _users(ctx, home):
            found = accessible_symbol(user, symbol.name)
            if found is not None and found[0] is not symbol \
                    and symbol.name not in user.shadowed:
                raise _conflict(f"EXPORT {symbol.qualified_name()}", user, (found[0], symbol))
    for symbol in chosen:
        home.export(symbol)
    return T


@builtin("UNEXPORT", context=True)
def unexport(ctx: BuiltinContext, symbols: object, package: object = None) -> object:
    """(unexport symbols &optional package): an external symbol becomes internal."""
    home = _unlocked(ctx, package, "UNEXPORT")
    for symbol in _symbols(symbols):
        if (accessible_symbol(home, symbol.name) or (None,))[0] is not symbol:
            raise package_error(home, f"{symbol.qualified_name()} is not accessible in "
                                      f"the {home.name} package.")
        if home.external.get(symbol.name) is symbol:
            del home.external[symbol.name]
            home.internal[symbol.name] = symbol
    return T


@builtin("IMPORT", context=True)
def import_(ctx: BuiltinContext, symbols: object, package: object = None) -> object:
    """(import symbols &optional package): present as internal symbols; a symbol with no
    home package gets this one."""
    home = _unlocked(ctx, package, "IMPORT")
    chosen = _symbols(symbols)
    for symbol in chosen:
        found = accessible_symbol(home, symbol.name)
        if found is not None and found[0] is not symbol:
            raise _conflict(f"IMPORT {symbol.qualified_name()}", home, (symbol, found[0]))
    for symbol in chosen:
        if _present(home, symbol.name) is None:
            home.internal[symbol.name] = symbol
        if symbol.package is None:
            symbol.package = home
    return T


@builtin("SHADOW", context=True)
def shadow(ctx: BuiltinContext, names: object, package: object = None) -> object:
    """(shadow symbol-names &optional package): a symbol of each name present here (a new
    one unless one is present already), hiding any inherited one."""
    home = _unlocked(ctx, package, "SHADOW")
    for name in _names(names):
        if _present(home, name) is None:
            home.internal[name] = Symbol(name, home)
        home.shadowed.add(name)
    return T


@builtin("SHADOWING-IMPORT", context=True)
def shadowing_import(ctx: BuiltinContext, symbols: object, package: object = None) -> object:
    """(shadowing-import symbols &optional package): imported, replacing a present symbol of
    the same name, and hiding inherited ones."""
    home = _unlocked(ctx, package, "SHADOWING-IMPORT")
    for symbol in _symbols(symbols):
        present = _present(home, symbol.name)
        if present is not symbol:
            if present is not None:
                _remove(home, present)
            home.internal[symbol.name] = symbol
        home.shadowed.add(symbol.name)
    return T


def _remove(package: Package, symbol: Symbol) -> None:
    package.internal.pop(symbol.name, None)
    package.external.pop(symbol.name, None)
    package.shadowed.discard(symbol.name)
    if symbol.package is package:
        symbol.package = None


@builtin("UNINTERN", context=True)
def unintern(ctx: BuiltinContext, symbol: object, package: object = None) -> object:
    """(unintern symbol &optional package): T if it was present there."""
    if type(symbol) is not Symbol:
        raise type_error(symbol, "SYMBOL")
    home = _unlocked(ctx, package, "UNINTERN")
    if _present(home, symbol.name) is not symbol:
        return NIL
    _remove(home, symbol)
    return T


# --- using packages -----------------------------------------------------------------------------

@builtin("USE-PACKAGE", context=True)
def use_package(ctx: BuiltinContext, packages: object, package: object = None) -> object:
    """(use-package packages &optional package): their external symbols become accessible;
    one whose name another accessible symbol has (not shadowing it) is a name conflict."""
    user = _unlocked(ctx, package, "USE-PACKAGE")
    for used in _packages(ctx, packages):
        if used is KEYWORD:
            raise package_error(used, "Can't use the KEYWORD package.")
        if used in user.use_list or used is user:
            continue
        for name, symbol in used.external.items():
            found = accessible_symbol(user, name)
            if found is not None and found[0] is not symbol and name not in user.shadowed:
                raise _conflict(f"USE-PACKAGE {used.name}", user, (found[0], symbol))
        user.use_list.append(used)
    return T


@builtin("UNUSE-PACKAGE", context=True)
def unuse_package(ctx: BuiltinContext, packages: object, package: object = None) -> object:
    user = _unlocked(ctx, package, "UNUSE-PACKAGE")
    for used in _packages(ctx, packages):
        if used in user.use_list:
            user.use_list.remove(used)
    return T


@builtin("PACKAGE-USE-LIST", context=True)
def package_use_list(ctx: BuiltinContext, package: object) -> object:
    return lisp_list(require_package(ctx, package).use_list)


@builtin("PACKAGE-USED-BY-LIST", context=True)
def package_used_by_list(ctx: BuiltinContext, package: object) -> object:
    return lisp_list(_users(ctx, require_package(ctx, package)))


@builtin("PACKAGE-NICKNAMES", context=True)
def package_nicknames(ctx: BuiltinContext, package: object) -> object:
    return lisp_list(require_package(ctx, package).nicknames)


@builtin("PACKAGE-SHADOWING-SYMBOLS", context=True)
def package_shadowing_symbols(ctx: BuiltinContext, package: object) -> object:
    home = require_package(ctx, package)
    present = (_present(home, name) for name in sorted(home.shadowed))
    return lisp_list(symbol for symbol in present if symbol is not None)


# --- making, renaming, deleting -----------------------------------------------------------------

def _check_free(ctx: BuiltinContext, names: list[str], package: Package | None) -> None:
    for name in names:
        existing = ctx.registry().find(name)
        if existing is not None and existing is not package:
            raise package_error(name, f'A package named "{name}" already exists.')


@builtin("MAKE-PACKAGE", context=True)
def make_package(ctx: BuiltinContext, name: object, *keywords: object) -> Package:
    """(make-package name &key nicknames use): SBCL uses no package by default."""
    options = parse_keywords(keywords, ("NICKNAMES", "USE"), "MAKE-PACKAGE")
    package_name = string_designator(name)
    nicknames = _names(options.get("NICKNAMES", NIL))
    _check_free(ctx, [package_name, *nicknames], None)
    used = _packages(ctx, options.get("USE", NIL))
    package = ctx.registry().define(package_name, nicknames)
    package.use_list.extend(used)
    return package


@builtin("RENAME-PACKAGE", context=True)
def rename_package(ctx: BuiltinContext, package: object, new_name: object,
                   new_nicknames: object = NIL) -> Package:
    """(rename-package package new-name &optional new-nicknames): the old names are gone."""
    renamed = _unlocked(ctx, package, "RENAME-PACKAGE")
    name = string_designator(new_name)
    nicknames = _names(new_nicknames)
    _check_free(ctx, [name, *nicknames], renamed)
    registry = ctx.registry()
    registry.forget(renamed)
    renamed.name, renamed.nicknames = name, nicknames
    registry.register(renamed)
    return renamed


@builtin("DELETE-PACKAGE", context=True)
def delete_package(ctx: BuiltinContext, package: object) -> object:
    """(delete-package package): T; NIL for a package deleted before. Its symbols lose their
    home package; a package other packages use is not deleted (a PACKAGE-ERROR)."""
    if type(package) is Package and package.name is None:
        return NIL
    if find_package_named(ctx, package) is None:
        raise package_error(package, f'There is no package named '
                                     f'"{string_designator(package)}".')
    doomed = _unlocked(ctx, package, "DELETE-PACKAGE")
    users = _users(ctx, doomed)
    if users:
        names = " ".join(f'"{user.name}"' for user in users)
        raise package_error(doomed, f'Package "{doomed.name}" is used by packages: ({names})')
    ctx.registry().forget(doomed)
    for symbol in [*doomed.internal.values(), *doomed.external.values()]:
        if symbol.package is doomed:
            symbol.package = None
    doomed.use_list.clear()
    doomed.name, doomed.nicknames = None, []
    return T


@builtin("LIST-ALL-PACKAGES", context=True)
def list_all_packages(ctx: BuiltinContext) -> object:
    """Every package but cram-sfi's own."""
    return lisp_list(package for package in ctx.registry().all() if package is not SFI_IMPL)


@builtin("FIND-ALL-SYMBOLS", context=True)
def find_all_symbols(ctx: BuiltinContext, name: object) -> object:
    """(find-all-symbols string-designator): every symbol of that name present in a package,
    each once."""
    wanted = string_designator(name)
    found = (_present(package, wanted) for package in ctx.registry().all())
    return lisp_list(dict.fromkeys(symbol for symbol in found if symbol is not None))


# --- iterating ----------------------------------------------------------------------------------

_STATUSES = {name: keyword(name) for name in ("INTERNAL", "EXTERNAL", "INHERITED")}


def package_symbols(package: Package, statuses: set[str]) -> list[tuple[Symbol, Symbol]]:
    """The symbols accessible in `package` with the given statuses, and each one's."""
    entries = []
    if "INTERNAL" in statuses:
        entries.extend((symbol, _STATUSES["INTERNAL"]) for symbol in package.internal.values())
    if "EXTERNAL" in statuses:
        entries.extend((symbol, _STATUSES["EXTERNAL"]) for symbol in package.external.values())
    if "INHERITED" in statuses:
        seen: set[str] = set()
        for used in package.use_list:
            for name, symbol in used.external.items():
                if name not in seen and accessible_symbol(package, name) == (
                        symbol, _STATUSES["INHERITED"]):
                    seen.add(name)
                    entries.append((symbol, _STATUSES["INHERITED"]))
    return entries


def _statuses(kinds: object) -> set[str]:
    statuses = {kind.name for kind in iter_list(kinds) if type(kind) is Symbol}
    unknown = statuses - set(_STATUSES)
    if unknown or not statuses:
        raise LispError("PROGRAM-ERROR", "WITH-PACKAGE-ITERATOR: the symbol types must be "
                                         ":INTERNAL, :EXTERNAL or :INHERITED")
    return statuses


@builtin("SFI-IMPL:%PACKAGE-SYMBOLS", context=True)
def package_symbols_builtin(ctx: BuiltinContext, package: object, kinds: object) -> object:
    """The symbols DO-SYMBOLS (kinds all three) or DO-EXTERNAL-SYMBOLS visits."""
    home = _package(ctx, package)
    return lisp_list(symbol for symbol, _ in package_symbols(home, _statuses(kinds)))


@builtin("SFI-IMPL:%ALL-SYMBOLS", context=True)
def all_symbols(ctx: BuiltinContext) -> object:
    """The symbols DO-ALL-SYMBOLS visits: those present in every package."""
    statuses = {"INTERNAL", "EXTERNAL"}
    return lisp_list(symbol for package in ctx.registry().all()
                     for symbol, _ in package_symbols(package, statuses))


@builtin("SFI-IMPL:%PACKAGE-ITERATOR-ENTRIES", context=True)
def package_iterator_entries(ctx: BuiltinContext, packages: object, kinds: object) -> object:
    """WITH-PACKAGE-ITERATOR's entries: (symbol status package) lists."""
    statuses = _statuses(kinds)
    return lisp_list(lisp_list((symbol, status, package))
                     for package in _packages(ctx, packages)
                     for symbol, status in package_symbols(package, statuses))
