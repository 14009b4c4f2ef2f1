"""The environment: what Lisp this is and where it runs, and the development tools (room, ed,
inspect, dribble, disassemble), which do nothing a plan could see.

cram-sfi answers as the SBCL whose semantics it follows (2.2.9, on x86-64 Linux); what only
the host knows (the machine's model and name, the site) is NIL, which the standard allows.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Symbol, keyword, lisp_list
from cram_sfi.machine.builtins.registry import BuiltinContext, Values, builtin
from cram_sfi.machine.builtins.strings import string_designator
from cram_sfi.machine.builtins.symbols import require_package
from cram_sfi.reader.features import DEFAULT_FEATURES

SBCL_VERSION = "2.2.9"


def features_value(features: frozenset[str]) -> object:
    """*features* for a feature set as the reader tests it (the integrator sets the variable
    to this when --feature replaces the default set)."""
    return lisp_list(keyword(name) for name in sorted(features))


@builtin("SFI-IMPL:%DEFAULT-FEATURES")
def default_features() -> object:
    return features_value(DEFAULT_FEATURES)


@builtin("LISP-IMPLEMENTATION-TYPE")
def lisp_implementation_type() -> str:
    return "SBCL"


@builtin("LISP-IMPLEMENTATION-VERSION")
def lisp_implementation_version() -> str:
    return SBCL_VERSION


@builtin("MACHINE-TYPE")
def machine_type() -> str:
    return "X86-64"


@builtin("SOFTWARE-TYPE")
def software_type() -> str:
    return "Linux"


def _unknown() -> object:
    return NIL


for _name in ("MACHINE-VERSION", "MACHINE-INSTANCE", "SOFTWARE-VERSION", "SHORT-SITE-NAME",
              "LONG-SITE-NAME"):
    builtin(_name)(_unknown)


@builtin("ROOM")
def room(detail: object = NIL) -> Values:
    return Values(())


@builtin("ED")
def ed(thing: object = NIL) -> object:
    return NIL


@builtin("INSPECT")
def inspect(thing: object) -> Values:
    return Values(())


@builtin("DRIBBLE")
def dribble(pathname: object = NIL) -> Values:
    return Values(())


@builtin("DISASSEMBLE")
def disassemble(function: object, *keywords: object) -> object:
    return NIL


@builtin("APROPOS-LIST", context=True)
def apropos_list(ctx: BuiltinContext, text: object, package: object = NIL,
                 external_only: object = NIL) -> object:
    """(apropos-list string &optional package external-only): the symbols whose names
    contain the string (in any case), each once, in the order of their names (APROPOS, in
    the prelude, describes them)."""
    symbols = _matching(ctx, string_designator(text), package, external_only)
    return lisp_list(sorted(symbols, key=lambda symbol: symbol.name))


def _matching(ctx: BuiltinContext, text: str, package: object,
              external_only: object) -> list[Symbol]:
    wanted = text.upper()
    packages = ctx.registry().all() if package is NIL else [require_package(ctx, package)]
    found: dict[Symbol, None] = {}
    for home in packages:
        tables = (home.external,) if external_only is not NIL else (home.external,
                                                                   home.internal)
        for table in tables:
            for name, symbol in table.items():
                if wanted in name.upper():
                    found[symbol] = None
    return list(found)
