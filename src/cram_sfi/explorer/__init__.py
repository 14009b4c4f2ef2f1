"""Exploring executions: sessions (an image with prelude, sources and model loaded) and the
entry points the CLI and tests use (`evaluate_source`, `Session`); the search itself is in
search.py, the state cache in cache.py.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from cram_sfi.explorer.search import DEFAULT_LIMITS, Exploration, Explorer, Limits
from cram_sfi.lisp.data import Cons, PackageRegistry, Symbol, cl_symbol
from cram_sfi.machine.image import Image
from cram_sfi.machine.machine import RunResult
from cram_sfi.machine.nodes import TopLevelForms
from cram_sfi.machine.state import empty_state
from cram_sfi.solver import Solver

__all__ = ["Exploration", "Explorer", "Limits", "Session", "evaluate_source"]


@dataclass(frozen=True)
class Outcome:
    kind: str           # "value" | "condition" | "incomplete"
    printed: str
    result: RunResult | None = field(default=None, compare=False, hash=False)



# ---------------------------------------------------------------------------------------------
# Sessions: an image with the prelude and the user's sources loaded

PRELUDE_DIRECTORIES = (Path(__file__).resolve().parent.parent / "machine" / "prelude",
                       Path(__file__).resolve().parent.parent / "model" / "prelude")


class LoadError(Exception):
    """Loading the sources failed (a condition escaped a top-level form, or it forked)."""

    def __init__(self, message: str, form: object = None):
        super().__init__(message)
        self.message = message
        self.form = form

    def diagnostic(self):
        from cram_sfi.diagnostics import Diagnostic

        span = self.form.pos if isinstance(self.form, Cons) else None
        return Diagnostic("error", "load-error", self.message, span,
                          span.file if span else None)


class Session:
    """An image with the prelude and sources loaded, and the state after loading them."""

    def __init__(self, limits: Limits = DEFAULT_LIMITS):
        self.registry = PackageRegistry()
        self.image = Image(self.registry)
        self.solver = Solver()
        self.limits = limits
        self.state = empty_state()
        self.warnings: list = []
        self.plan_names: list = []
        for directory in PRELUDE_DIRECTORIES:
            for path in sorted(directory.glob("*.lisp")):
                self.load_text(path.read_text(), str(path))
        from cram_sfi.model import load_model
        from cram_sfi.model.runtime import install_model, install_runtime

        install_runtime(self.image)
        install_model(self.image, load_model(self.image))

    def use_model(self, path: str | None) -> None:
        """The default model extended by the user's model file (after loading the sources,
        whose failure types it may name)."""
        from cram_sfi.model import load_model
        from cram_sfi.model.runtime import install_model

        install_model(self.image, load_model(self.image, path))

    def load_text(self, text: str, filename: str) -> None:
        self.load_forms(read_toplevel(text, filename, self.registry))

    def load_paths(self, paths: list[str], features: frozenset[str] | None = None) -> None:
        """Load plan sources as ASDF would build them; bad input raises InputError."""
        from cram_sfi.diagnostics import InputError
        from cram_sfi.loader import load_paths
        from cram_sfi.reader import DEFAULT_FEATURES

        loaded = load_paths(paths, features or DEFAULT_FEATURES, self.registry)
        self.warnings = [d for d in loaded.diagnostics if d.severity != "error"]
        self.plan_names = [d.name for d in loaded.definitions if d.kind == "plan"]
        if loaded.has_errors:
            raise InputError(*[d for d in loaded.diagnostics if d.severity == "error"])
        self.image.compiler_options(file_compilation=True, user_code=True)
        try:
            for source in loaded.files:
                self.load_forms([(top.form, top.package) for top in source.forms])
        finally:
            self.image.compiler_options(file_compilation=False, user_code=False)

    def cram_functions(self) -> list:
        """The def-cram-functions of the loaded sources, in the order they were defined."""
        return list(dict.fromkeys(self.plan_names))

    def load_forms(self, forms: list[tuple[object, object]]) -> None:
        """Run top-level forms one by one, on one concrete path each."""
        for form, package in forms:
            exploration = self.run(TopLevelForms(((form, package),)))
            results = exploration.results
            if len(results) != 1 or results[0].kind != "value":
                raise LoadError(describe_failure(exploration), form)
            # What loading did is no part of any execution analysed afterwards: no call site,
            # no witness steps.
            self.state = results[0].state.with_changes(node=None, kont=self.state.kont,
                                                       env=(), mv=None, site=None, trace=None)

    def run(self, node) -> Exploration:
        initial = self.state.with_changes(node=node, env=())
        return Explorer(self.image, self.solver, self.limits).explore(initial)

    def outcomes(self, exploration: Exploration) -> list[Outcome]:
        """Distinct outcomes in the order first reached."""
        seen: dict[tuple[str, str], Outcome] = {}
        for result in exploration.results:
            outcome = to_outcome(result, self.registry)
            seen.setdefault((outcome.kind, outcome.printed), outcome)
        return list(seen.values())


def describe_failure(exploration: Exploration) -> str:
    for result in exploration.results:
        if result.kind == "escaped":
            return f"loading signalled {condition_name(result.condition)}: " \
                   f"{_report(result.condition)}"
        if result.kind == "incomplete":
            return f"loading stopped: {result.reason}"
    if len(exploration.results) > 1:
        return "loading depends on symbolic values (it forked)"
    return "; ".join(exploration.incomplete_reasons) or "loading did not finish"


def _report(condition: object) -> str:
    from cram_sfi.lisp.printer import princ_to_string

    return princ_to_string(condition, pretty=False)


def read_toplevel(text: str, filename: str, registry: PackageRegistry) -> list[tuple]:
    """The forms of a source text with the package each was read in."""
    from cram_sfi.loader import apply_defpackage, apply_in_package
    from cram_sfi.reader import EOF, Reader

    reader = Reader(text, filename, registry)
    forms = []
    while True:
        form = reader.read()
        if form is EOF:
            return forms
        forms.append((form, reader.package))
        if isinstance(form, Cons) and isinstance(form.car, Symbol):
            if form.car is cl_symbol("IN-PACKAGE"):
                reader.package = apply_in_package(form, registry, reader.last_span)
            elif form.car is cl_symbol("DEFPACKAGE"):
                apply_defpackage(form, registry, reader.last_span)


def condition_name(condition: object) -> str:
    from cram_sfi.machine.values import ConditionObject

    if isinstance(condition, ConditionObject):
        return condition.cls.name.qualified_name()
    return "UNKNOWN"


def to_outcome(result: RunResult, registry: PackageRegistry) -> Outcome:
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.machine.builtins.arrays import resolved

    if result.kind == "value":
        value = resolved(result.state.heap.__getitem__, result.value)
        return Outcome("value", prin1_to_string(value, registry.cl_user, pretty=False), result)
    if result.kind == "escaped":
        return Outcome("condition", condition_name(result.condition), result)
    return Outcome("incomplete", result.reason, result)


@dataclass
class EvalResult:
    outcomes: list[Outcome]
    complete: bool
    incomplete_reasons: list[str]
    unknown_functions: list[str]
    exploration: Exploration


def evaluate_source(source: str, filename: str = "<eval>", limits: Limits = DEFAULT_LIMITS,
                    assume_unknown: bool = False) -> EvalResult:
    """Every possible outcome of evaluating the forms of `source` in order (the last one's)."""
    session = Session(limits)
    forms = read_toplevel(source, filename, session.registry)
    exploration = session.run(TopLevelForms(tuple(forms)))
    return evaluation_result(session, exploration, assume_unknown)


def evaluate_in_session(session: Session, expression: str,
                        assume_unknown: bool = False) -> EvalResult:
    """Every possible outcome of the forms in `expression`, after what the session loaded."""
    forms = read_toplevel(expression, "<expr>", session.registry)
    return evaluation_result(session, session.run(TopLevelForms(tuple(forms))), assume_unknown)


def evaluation_result(session: Session, exploration: Exploration,
                      assume_unknown: bool) -> EvalResult:
    unknown = sorted({_function_label(name) for result in exploration.results
                      if result.state is not None
                      for name in result.state.unknown_functions})
    reasons = list(dict.fromkeys(exploration.incomplete_reasons))
    if unknown and not assume_unknown:
        reasons.append("unknown functions assumed to return any value: " + ", ".join(unknown))
    return EvalResult(session.outcomes(exploration), not reasons, reasons, unknown, exploration)


def _function_label(name: object) -> str:
    if isinstance(name, Symbol):
        return name.qualified_name()
    if isinstance(name, tuple):
        kind, symbol = name
        if kind == "CLASS":
            return f"class {symbol.qualified_name()}"
        return f"({kind} {symbol.qualified_name()})"
    return str(name)
