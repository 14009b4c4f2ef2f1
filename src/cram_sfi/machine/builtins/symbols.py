"""Symbols and packages: names, home packages, creation, interning and lookup.

Package designators are packages, strings, symbols and characters (by name or nickname).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Package, Symbol, T, keyword
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    Values,
    builtin,
    type_error,
)
from cram_sfi.machine.builtins.strings import require_string, string_designator


def require_symbol(value: object) -> Symbol:
    if type(value) is not Symbol:
        raise type_error(value, "SYMBOL")
    return value


@builtin("SYMBOLP")
def symbolp(value: object) -> object:
    return T if type(value) is Symbol else NIL


@builtin("KEYWORDP")
def keywordp(value: object) -> object:
    return T if type(value) is Symbol and value.is_keyword else NIL


@builtin("SYMBOL-NAME")
def symbol_name(symbol: object) -> str:
    return require_symbol(symbol).name


@builtin("SYMBOL-PACKAGE")
def symbol_package(symbol: object) -> object:
    package = require_symbol(symbol).package
    return NIL if package is None else package


@builtin("MAKE-SYMBOL")
def make_symbol(name: object) -> Symbol:
    return Symbol(require_string(name))


@builtin("GENSYM", context=True)
def gensym(ctx: BuiltinContext, prefix: object = "G") -> Symbol:
    """(gensym &optional x): #:<x><counter> for a string x, #:G<x> for an integer x."""
    if type(prefix) is int and prefix >= 0:
        return Symbol(f"G{prefix}")
    return Symbol(f"{require_string(prefix)}{ctx.gensym_counter_next()}")


# --- packages -----------------------------------------------------------------------------------

def find_package_named(ctx: BuiltinContext, designator: object) -> Package | None:
    if type(designator) is Package:
        return designator
    return ctx.registry().find(string_designator(designator))


def require_package(ctx: BuiltinContext, designator: object) -> Package:
    package = find_package_named(ctx, designator)
    if package is None:
        raise LispError("PACKAGE-ERROR", f"The name {string_designator(designator)!r} does not "
                                         "designate any package.", PACKAGE=designator)
    return package


def accessible_symbol(package: Package, name: str) -> tuple[Symbol, Symbol] | None:
    """The symbol `name` accessible in `package` and how: :INTERNAL, :EXTERNAL or :INHERITED."""
    if name in package.external:
        return package.external[name], keyword("EXTERNAL")
    if name in package.internal:
        return package.internal[name], keyword("INTERNAL")
    if name in package.shadowed:
        return None
    for used in package.use_list:
        if name in used.external:
            return used.external[name], keyword("INHERITED")
    return None


def _package_argument(ctx: BuiltinContext, designator: object) -> Package:
    return ctx.current_package() if designator is None else require_package(ctx, designator)


@builtin("INTERN", context=True)
def intern(ctx: BuiltinContext, name: object, package: object = None) -> Values:
    """(intern name &optional package) => symbol, status (NIL when newly created)."""
    home = _package_argument(ctx, package)
    found = accessible_symbol(home, require_string(name))
    if found is not None:
        return Values(found)
    return Values((home.intern(name), NIL))


@builtin("FIND-SYMBOL", context=True)
def find_symbol(ctx: BuiltinContext, name: object, package: object = None) -> Values:
    """(find-symbol name &optional package) => symbol, status; NIL, NIL when absent."""
    found = accessible_symbol(_package_argument(ctx, package), require_string(name))
    return Values((NIL, NIL) if found is None else found)


@builtin("FIND-PACKAGE", context=True)
def find_package(ctx: BuiltinContext, designator: object) -> object:
    package = find_package_named(ctx, designator)
    return NIL if package is None else package


@builtin("PACKAGE-NAME", context=True)
def package_name(ctx: BuiltinContext, designator: object) -> object:
    """The name; NIL for a deleted package."""
    name = require_package(ctx, designator).name
    return NIL if name is None else name


@builtin("PACKAGEP")
def packagep(value: object) -> object:
    return T if type(value) is Package else NIL
