"""The worst-case environment: which calls are atomic, what they may do, and what reasons.

The model is declared in TOML (see docs/model.md): `[motions.TYPE]` and `[actions.TYPE]` make
performing a designator of that kind and type atomic; `[functions."pkg::name"]` replaces a
function by its worst case (an atomic action at the user's cut-off, or a reasoning
subroutine); `[predicates."pkg:name"]` makes a Prolog predicate a fact of the world (any
solution or none); `[plans.TYPE]` maps an action type to the plan that performs it. The default
model for CRAM's own packages ships in `default.toml`; a user's `cram-sfi.toml` (or `--model`)
extends and overrides it, entry by entry.
"""

from __future__ import annotations

import difflib
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from cram_sfi.diagnostics import Diagnostic, InputError
from cram_sfi.lisp.data import Symbol
from cram_sfi.loader.paths import MODEL_FILE_NAME

DEFAULT_MODEL = Path(__file__).with_name("default.toml")
SORTS = ("any", "int", "real", "bool", "designator", "designator-or-nil", "nil")


@dataclass(frozen=True)
class WorstCase:
    """What an atomic action or reasoning subroutine may do: return any value of `result`
    (within [minimum, maximum] for numbers), return NIL too when `nullable`, or fail with any
    of `failures`."""

    label: str
    failures: tuple[Symbol, ...] = ()
    result: str = "any"
    minimum: int | float | None = None
    maximum: int | float | None = None
    per_designator: bool = False   # the same designator always resolves to the same value
    reasoning: bool = False        # a reasoning subroutine (else an atomic action)


@dataclass(frozen=True)
class PlanMapping:
    """An action type performed by calling `function` with properties of the designator."""

    action_type: str
    function: Symbol
    arguments: tuple[Symbol, ...] = ()          # property keys, passed positionally
    keywords: tuple[tuple[Symbol, Symbol], ...] = ()  # (argument keyword, property key)


@dataclass
class Model:
    motions: dict[str, WorstCase] = field(default_factory=dict)
    actions: dict[str, WorstCase] = field(default_factory=dict)
    functions: dict[Symbol, WorstCase] = field(default_factory=dict)
    plans: dict[str, PlanMapping] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)
    # Prolog predicates whose answers are the world's: a goal of one has no solution, or one
    # with its unbound arguments bound to fresh unknown values (their rules are not run).
    predicates: dict[Symbol, str] = field(default_factory=dict)  # symbol -> entry label
    # Predicates of the file whose names nothing loaded mentions (a misspelt name?)
    unmentioned_predicates: list[Symbol] = field(default_factory=list)

    def extended_by(self, other: Model) -> Model:
        return Model({**self.motions, **other.motions}, {**self.actions, **other.actions},
                     {**self.functions, **other.functions}, {**self.plans, **other.plans},
                     self.files + other.files, {**self.predicates, **other.predicates},
                     other.unmentioned_predicates)

    def atomic_designator(self, kind: str, type_name: str | None) -> WorstCase | None:
        table = {"MOTION": self.motions, "ACTION": self.actions}.get(kind)
        if table is None or type_name is None:
            return None
        return table.get(type_name)


_ENTRY_KEYS = {
    "motions": {"failures", "result"},
    "actions": {"failures", "result"},
    "functions": {"failures", "result", "min", "max", "per-designator", "reasoning"},
    "plans": {"function", "arguments", "keywords"},
    "predicates": set(),
}


class ModelReader:
    """Reads one model file against the loaded image (for symbols and condition classes)."""

    def __init__(self, path: str, image, only_loaded_packages: bool = False):
        """`only_loaded_packages`: an entry naming a package nobody defined is left out (the
        default model covers CRAM systems a user may not load), not an error."""
        self.path = path
        self.image = image
        self.only_loaded_packages = only_loaded_packages
        self.text = Path(path).read_text() if Path(path).exists() else None
        self.errors: list[Diagnostic] = []

    def read(self) -> Model:
        if self.text is None:
            raise InputError(Diagnostic("error", "model-error", "model file not found",
                                        None, self.path))
        try:
            data = tomllib.loads(self.text)
        except tomllib.TOMLDecodeError as problem:
            raise InputError(self._syntax_error(problem)) from None
        model = Model(files=[self.path])
        for section, entries in data.items():
            if section not in _ENTRY_KEYS:
                self._error(f"unknown section [{section}]; expected one of "
                            f"{', '.join(sorted(_ENTRY_KEYS))}", section)
                continue
            if not isinstance(entries, dict):
                self._error(f"[{section}] must be a table of entries", section)
                continue
            for name, entry in entries.items():
                self._read_entry(model, section, name, entry)
        if self.errors:
            raise InputError(*self.errors)
        return model

    def _read_entry(self, model: Model, section: str, name: str, entry: object) -> None:
        if not isinstance(entry, dict):
            self._error(f"[{section}.{name}] must be a table", section, name)
            return
        for key in entry:
            if key not in _ENTRY_KEYS[section]:
                self._error(f"unknown key '{key}' in [{section}.{name}]; expected one of "
                            f"{', '.join(sorted(_ENTRY_KEYS[section]))}", section, name, key)
        if section == "plans":
            mapping = self._plan(name, entry)
            if mapping is not None:
                model.plans[name.upper()] = mapping
            return
        if section == "predicates":
            mentioned = self._mentioned(name)
            symbol = self._symbol(name, section, name)
            if symbol is not None:
                model.predicates[symbol] = f"predicate {name}"
                if not mentioned:
                    model.unmentioned_predicates.append(symbol)
            return
        worst = self._worst_case(section, name, entry)
        if worst is None:
            return
        if section == "functions":
            symbol = self._symbol(name, section, name)
            if symbol is not None:
                model.functions[symbol] = worst
        else:
            getattr(model, section)[name.upper()] = worst

    def _worst_case(self, section: str, name: str, entry: dict) -> WorstCase | None:
        failures = tuple(self._failure(f, section, name) for f in self._strings(
            entry.get("failures", []), section, name, "failures"))
        result = entry.get("result", "any" if section == "functions" else "any")
        if result not in SORTS:
            self._error(f"'result' must be one of {', '.join(SORTS)}, not {result!r}",
                        section, name, "result")
        bounds = [entry.get(key) for key in ("min", "max")]
        for key, bound in zip(("min", "max"), bounds, strict=True):
            if bound is not None and not isinstance(bound, int | float):
                self._error(f"'{key}' must be a number", section, name, key)
        for key in ("per-designator", "reasoning"):
            if not isinstance(entry.get(key, False), bool):
                self._error(f"'{key}' must be true or false", section, name, key)
        if any(f is None for f in failures):
            return None
        label = f"{section[:-1]} {name}"
        return WorstCase(label, failures, result, bounds[0], bounds[1],
                         bool(entry.get("per-designator", False)),
                         bool(entry.get("reasoning", False)))

    def _plan(self, name: str, entry: dict) -> PlanMapping | None:
        function_name = entry.get("function")
        if not isinstance(function_name, str):
            self._error("'function' (the plan to call, e.g. \"my-plans::fetch\") is required",
                        "plans", name, "function")
            return None
        function = self._symbol(function_name, "plans", name, "function")
        from cram_sfi.lisp.data import keyword

        arguments = tuple(keyword(a.upper()) for a in self._strings(
            entry.get("arguments", []), "plans", name, "arguments"))
        keywords_table = entry.get("keywords", {})
        if not isinstance(keywords_table, dict):
            self._error("'keywords' must be a table of argument = \"property\"", "plans", name,
                        "keywords")
            keywords_table = {}
        keywords = tuple((keyword(k.upper()), keyword(str(v).upper()))
                         for k, v in keywords_table.items())
        if function is None:
            return None
        return PlanMapping(name.upper(), function, arguments, keywords)

    def _strings(self, value: object, section: str, name: str, key: str) -> list[str]:
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            self._error(f"'{key}' must be a list of strings", section, name, key)
            return []
        return value

    def _mentioned(self, text: str) -> bool:
        """Whether the loaded code has read the symbol `text` names (reading it here interns
        it). Only a plain `pkg:name` or `pkg::name` is looked up; anything else counts."""
        package_name, _, name = text.rpartition(":")
        package_name = package_name.rstrip(":")
        if "|" in text or "\\" in text or not package_name:
            return True
        package = self.image.registry.find(package_name.upper())
        return package is None or package.find_symbol(name.upper()) is not None

    def _symbol(self, text: str, section: str, name: str, key: str | None = None):
        from cram_sfi.reader import Reader, ReaderError

        package_name, colon, _ = text.partition(":")
        if colon and package_name and self.image.registry.find(package_name.upper()) is None:
            if not self.only_loaded_packages:
                self._error(f"{text!r}: no package {package_name.upper()} is defined by the "
                            f"loaded sources", section, name, key)
            return None
        try:
            symbol = Reader(text, self.path, self.image.registry).read()
        except ReaderError:
            symbol = None
        if not isinstance(symbol, Symbol):
            self._error(f"{text!r} is not a Lisp symbol name", section, name, key)
            return None
        return symbol

    def _failure(self, text: str, section: str, name: str) -> Symbol | None:
        symbol = self._symbol(text, section, name, "failures")
        if symbol is None:
            return None
        if symbol not in self.image.condition_classes:
            known = [cls.qualified_name().lower() for cls in self.image.condition_classes]
            close = difflib.get_close_matches(symbol.qualified_name().lower(), known, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            self._error(f"unknown failure type {text}{hint}", section, name, "failures")
            return None
        return symbol

    def _error(self, message: str, section: str, name: str | None = None,
               key: str | None = None) -> None:
        line = self._line_of(section, name, key)
        self.errors.append(Diagnostic("error", "model-error", message,
                                      None, f"{self.path}:{line}" if line else self.path))

    def _line_of(self, section: str, name: str | None, key: str | None) -> int | None:
        """The line of [section.name] (and of `key` below it), found in the text."""
        lines = self.text.splitlines()
        subsection = (r"\s*\.\s*(\"?)" + re.escape(name) + r"\1\s*" if name
                      else r"(\s*\..*)?")
        header = re.compile(r"^\s*\[\s*" + re.escape(section) + subsection + r"\]")
        start = next((i for i, line in enumerate(lines) if header.match(line)), None)
        if start is None:
            return None
        if key is not None:
            for i in range(start + 1, len(lines)):
                if lines[i].lstrip().startswith("["):
                    break
                if re.match(r"^\s*" + re.escape(key) + r"\s*=", lines[i]):
                    return i + 1
        return start + 1

    def _syntax_error(self, problem: tomllib.TOMLDecodeError) -> Diagnostic:
        found = re.search(r"line (\d+)", str(problem))
        location = f"{self.path}:{found.group(1)}" if found else self.path
        return Diagnostic("error", "model-error", f"invalid TOML: {problem}", None, location)


def find_model_file(paths: list[str]) -> str | None:
    """A cram-sfi.toml beside (or in) the first analysed path that has one."""
    for path in paths:
        candidate = Path(path)
        folder = candidate if candidate.is_dir() else candidate.parent
        for directory in (folder, *folder.parents):
            model = directory / MODEL_FILE_NAME
            if model.is_file():
                return str(model)
            if (directory / ".git").exists():
                break
    return None


def load_model(image, user_model: str | None = None) -> Model:
    model = ModelReader(str(DEFAULT_MODEL), image, only_loaded_packages=True).read()
    if user_model is not None:
        model = model.extended_by(ModelReader(user_model, image).read())
    return model
