"""How much of the API of the CRAM systems cram-sfi never loads from source (`always` in
src/cram_sfi/loader/substitutes.py) its substitutes define, measured on the real tree.

Usage: CRAM_ROOT=path/to/cram python benchmarks/substitute_coverage.py [--all] [--system NAME]

For each such system found below CRAM_ROOT: the symbols its own defpackage forms export, what
each is in the system's source (macro, function, generic, variable, class, condition, ...),
which of them the other systems use (outside cram_3rdparty), and what a fresh Session's image
(the prelude and the model) defines of each. A use is a qualified name (`prolog:<-`,
`cpl::foo`) or an unqualified one in a file whose package uses the exporting package; names of
COMMON-LISP symbols that a package exports again (cpl exports all of CL) are left out. The
table lists the symbols used and not defined (`--all`: every symbol used), macros first: an
undefined macro breaks loading, an undefined function is assumed.
"""

from __future__ import annotations

import argparse
import os
import re
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from cram_sfi.explorer import Session
from cram_sfi.lisp.data import NIL, Cons, Symbol, list_items
from cram_sfi.loader.asd import system_files
from cram_sfi.loader.substitutes import ALWAYS, SUBSTITUTES
from cram_sfi.loader.systems import SearchDirectory, SystemRegistry
from cram_sfi.machine.machine import Machine
from cram_sfi.machine.reading import state_hooks
from cram_sfi.reader import DEFAULT_FEATURES, Reader, ReaderError

LIBRARIES = "cram_3rdparty"
CL_NAMES = frozenset((Path(__file__).resolve().parent.parent / "src" / "cram_sfi" / "lisp"
                      / "cl_symbols.txt").read_text().split())
DEFINERS = {
    "defmacro": "macro", "def-plan-macro": "macro", "define-hook": "generic",
    "defgeneric": "generic", "defmethod": "method", "defun": "function",
    "def-fluent-operator": "function", "def-prolog-handler": "predicate",
    "defvar": "variable", "defparameter": "variable", "defconstant": "constant",
    "define-condition": "condition", "defclass": "class", "defstruct": "struct",
    "deftype": "type", "def-fact-group": "fact-group", "define-symbol-macro": "symbol-macro",
}
DEFINERS_PATTERN = "|".join(map(re.escape, DEFINERS))
DEFINITION = re.compile(rf"^\s*\(({DEFINERS_PATTERN})\s+\(?([^\s()]+)",
                        re.IGNORECASE | re.MULTILINE)
IN_PACKAGE = re.compile(r"\(in-package\s+[#:'\"]*([^\s()\"]+)", re.IGNORECASE)
TOKEN = re.compile(r"[^\s()'`,\"]+")
COMMENT_OR_STRING = re.compile(r';[^\n]*|"(?:[^"\\]|\\.)*"|#\|.*?\|#', re.DOTALL)


@dataclass
class PackageSpec:
    name: str
    nicknames: list[str] = field(default_factory=list)
    uses: list[str] = field(default_factory=list)
    exports: list[str] = field(default_factory=list)

    def names(self) -> list[str]:
        return [self.name, *self.nicknames]


def designator(value: object) -> str | None:
    if isinstance(value, Symbol):
        return value.name
    return value if isinstance(value, str) else None


def package_specs(form: object) -> list[PackageSpec]:
    """The defpackage forms in FORM (a progn of them counts)."""
    if not isinstance(form, Cons):
        return []
    items = list(list_items(form))
    head = designator(items[0])
    if head == "PROGN":
        return [spec for item in items[1:] for spec in package_specs(item)]
    if head != "DEFPACKAGE" or len(items) < 2:
        return []
    spec = PackageSpec(designator(items[1]) or "?")
    for option in items[2:]:
        if isinstance(option, Cons):
            key, *arguments = list(list_items(option))
            names = [name for name in map(designator, arguments) if name]
            target = {"NICKNAMES": spec.nicknames, "USE": spec.uses,
                      "EXPORT": spec.exports}.get(designator(key) or "")
            if target is not None:
                target.extend(names)
    return [spec]


def read_package_specs(path: Path, session: Session) -> list[PackageSpec]:
    """The packages a file defines (read, `#.` run on SESSION); none if it cannot be read."""
    text = path.read_text(errors="replace")
    if "defpackage" not in text.lower():
        return []
    reader = Reader(text, str(path), session.registry, features=DEFAULT_FEATURES,
                    hooks=state_hooks(session.image, session.solver, session))
    specs: list[PackageSpec] = []
    try:
        for form in reader:
            specs.extend(package_specs(form))
    except ReaderError:
        pass
    return specs


def real_kinds(files: list[Path]) -> dict[str, str]:
    """Symbol name -> what the first top-level definition of it in FILES is."""
    kinds: dict[str, str] = {}
    for path in files:
        for definer, name in DEFINITION.findall(path.read_text(errors="replace")):
            kinds.setdefault(name.split(":")[-1].upper(), DEFINERS[definer.lower()])
    return kinds


def engine_predicate_p(session: Session, symbol: Symbol) -> bool:
    """The model's Prolog engine answers goals of predicate SYMBOL by itself (a builtin, or
    rules of the prelude)."""
    image = session.image
    prolog = session.registry.find("CRAM-PROLOG")
    m = Machine(image, session.solver, session.state)
    builtin = image.run_concretely(m, image.functions[prolog.find_symbol("BUILTIN-HANDLER")],
                                   (symbol,), "coverage")
    rules = image.run_concretely(m, image.functions[image.symbol_for("SFI-IMPL:RULE-INDEX")],
                                 (), "coverage")
    return builtin is not NIL or any(entry.car is symbol for entry in list_items(rules))


def substitute_kind(session: Session, package_names: list[str], name: str) -> str:
    """What the session's image defines NAME of the package of PACKAGE_NAMES (its name and
    nicknames: the substitute may have one package where CRAM has two) as, or '-'."""
    package = next(filter(None, map(session.registry.find, package_names)), None)
    symbol = package.find_symbol(name) if package else None
    image = session.image
    if symbol is None:
        return "-"
    if engine_predicate_p(session, symbol):
        return "predicate"
    checks = (("macro", image.macros), ("generic", image.generics),
              ("function", image.functions), ("variable", image.specials),
              ("constant", image.constants), ("condition", image.condition_classes),
              ("class", image.classes))
    for kind, table in checks:
        if symbol in table:
            return kind
    return "-"


@dataclass
class SubstitutedSystem:
    name: str
    directory: Path
    files: list[Path]
    packages: list[PackageSpec]


def substituted_systems(root: Path, session: Session) -> list[SubstitutedSystem]:
    registry = SystemRegistry(DEFAULT_FEATURES, [])
    registry.add_directory(SearchDirectory(root))
    systems = []
    for name, substitution in SUBSTITUTES.items():
        definition = registry.find(name) if substitution is ALWAYS else None
        if definition is None:
            continue
        files = [Path(file) for file in system_files(definition, DEFAULT_FEATURES, [])]
        packages = [spec for path in files for spec in read_package_specs(path, session)]
        systems.append(SubstitutedSystem(name, definition.asd.parent, files, packages))
    return systems


def corpus_packages(root: Path, session: Session) -> dict[str, PackageSpec]:
    """Every package CRAM's own systems define, by each of its names."""
    by_name: dict[str, PackageSpec] = {}
    for path in root.rglob("*.lisp"):
        if LIBRARIES not in path.parts:
            for spec in read_package_specs(path, session):
                for name in spec.names():
                    by_name[name.upper()] = spec
    return by_name


def uses_in(path: Path, exporters: dict[str, dict[str, set[str]]],
            packages: dict[str, PackageSpec]) -> set[tuple[str, str]]:
    """(package, name) of every use in PATH of a symbol exported by one of EXPORTERS
    (package name or nickname -> {'package': ..., 'exports': ...})."""
    text = path.read_text(errors="replace")
    found: set[tuple[str, str]] = set()
    in_package = IN_PACKAGE.findall(text)
    home = packages.get(in_package[0].upper()) if in_package else None
    used = [exporters[name.upper()] for name in (home.uses if home else ())
            if name.upper() in exporters]
    for token in TOKEN.findall(COMMENT_OR_STRING.sub(" ", text)):
        token = token.upper().lstrip("#'")
        prefix, colons, name = token.rpartition(":")
        prefix = prefix.rstrip(":")
        if colons and prefix in exporters:
            exporter = exporters[prefix]
            if name in exporter["exports"]:
                found.add((exporter["package"], name))
        elif not colons:
            found.update((exporter["package"], token) for exporter in used
                         if token in exporter["exports"])
    return found


def coverage(root: Path) -> list[tuple[SubstitutedSystem, dict]]:
    """Per substituted system: {(package, name): (real kind, users, substitute kind)}."""
    session = Session()
    systems = substituted_systems(root, session)
    packages = corpus_packages(root, session)
    results = []
    for system in systems:
        exporters = {}
        names_of = {}
        for spec in system.packages:
            exports = {name for name in spec.exports if name not in CL_NAMES}
            names_of[spec.name] = spec.names()
            for name in spec.names():
                exporters[name.upper()] = {"package": spec.name, "exports": exports}
        users: dict[tuple[str, str], set[Path]] = defaultdict(set)
        for path in root.rglob("*.lisp"):
            if LIBRARIES in path.parts or system.directory in path.parents:
                continue
            for use in uses_in(path, exporters, packages):
                users[use].add(path)
        kinds = real_kinds(system.files)
        results.append((system, {use: (kinds.get(use[1], "?"), paths,
                                       substitute_kind(session, names_of[use[0]], use[1]))
                                 for use, paths in sorted(users.items())}))
    return results


def exported_count(system: SubstitutedSystem) -> int:
    return len({(spec.name, name) for spec in system.packages for name in spec.exports
                if name not in CL_NAMES})


def report(results: list[tuple[SubstitutedSystem, dict]], show_all: bool) -> list[str]:
    lines = ["| system | exported | used by other systems | defined by the substitute | "
             "macros used / defined |", "| --- | --- | --- | --- | --- |"]
    for system, uses in results:
        defined = [use for use, (_, _, kind) in uses.items() if kind != "-"]
        macros = [use for use, (kind, _, _) in uses.items() if kind == "macro"]
        macros_defined = [use for use in macros if uses[use][2] == "macro"]
        lines.append(f"| {system.name} | {exported_count(system)} | {len(uses)} | "
                     f"{len(defined)} | {len(macros)} / {len(macros_defined)} |")
    for system, uses in results:
        rows = sorted(((kind != "macro", package, name, kind, len(paths), sub)
                       for (package, name), (kind, paths, sub) in uses.items()
                       if show_all or sub == "-"))
        if rows:
            lines += ["", f"## {system.name}", "", "| symbol | in the source | files using it "
                      "| substitute |", "| --- | --- | --- | --- |"]
            lines += [f"| {package}:{name} | {kind} | {count} | {sub} |"
                      for _, package, name, kind, count, sub in rows]
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--all", action="store_true", help="list defined symbols too")
    parser.add_argument("--system", action="append", help="only this system (repeatable)")
    options = parser.parse_args()
    results = coverage(Path(os.environ["CRAM_ROOT"]))
    if options.system:
        results = [(system, uses) for system, uses in results if system.name in options.system]
    print("\n".join(report(results, options.all)))


if __name__ == "__main__":
    main()
