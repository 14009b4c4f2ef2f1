"""Exploring executions: sessions (an image with prelude, sources and model loaded) and the
entry points the CLI and tests use (`evaluate_source`, `Session`); the search itself is in
search.py, the state cache in cache.py.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path

from cram_sfi.explorer.search import DEFAULT_LIMITS, Exploration, Explorer, Limits
from cram_sfi.lisp.data import (
    NIL,
    Cons,
    PackageRegistry,
    Symbol,
    cl_symbol,
    keyword,
    lisp_list,
    list_items,
)
from cram_sfi.loader.model import Resolution
from cram_sfi.loader.systems import NO_SEARCH, SystemSearch
from cram_sfi.machine.image import Image
from cram_sfi.machine.machine import RunResult, display_name
from cram_sfi.machine.nodes import TopLevelForms
from cram_sfi.machine.state import empty_state
from cram_sfi.solver import Solver

__all__ = ["Exploration", "Explorer", "Limits", "Session", "evaluate_source"]


@dataclass(frozen=True)
class Outcome:
    kind: str           # "value" | "condition" | "incomplete"
    printed: str        # a condition by its class's full name: COMMON-LISP:TYPE-ERROR
    result: RunResult | None = field(default=None, compare=False, hash=False)
    # As reports show it, when that differs: the class with its package's shortest name
    # (CL:TYPE-ERROR), as check names it.
    label: str | None = field(default=None, compare=False, hash=False)

    @property
    def shown(self) -> str:
        return self.label or self.printed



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
        self.loading_limits = _LOADING_LIMITS  # the prelude's: no time limit
        for directory in PRELUDE_DIRECTORIES:
            for path in sorted(directory.glob("*.lisp")):
                self.load_text(path.read_text(), str(path))
        from cram_sfi.model import load_model
        from cram_sfi.model.runtime import install_model, install_runtime

        install_runtime(self.image)
        install_model(self.image, load_model(self.image))
        for package in frozenset(self.registry.all()) - {
                self.registry.common_lisp, self.registry.keyword, self.registry.cl_user}:
            package.substitute = True  # cram-sfi's own packages: its substitutes
        self.set_limits(limits)

    def set_limits(self, limits: Limits) -> None:
        """The limits of the analyses, and the time limit of loading the sources: a form
        still running at the run's deadline is a load error (no analysis can start from a
        system partly loaded)."""
        self.limits = limits
        self.loading_limits = replace(_LOADING_LIMITS, time_limit=limits.time_limit,
                                      deadline=limits.deadline, reporting_reserve=0.0)

    def use_model(self, path: str | None) -> None:
        """The default model extended by the user's model file (after loading the sources,
        whose failure types it may name)."""
        from cram_sfi.explorer.notes import model_entry_notes, undefined_function_notes
        from cram_sfi.model import load_model
        from cram_sfi.model.runtime import install_model

        model = load_model(self.image, path)
        if path is not None:  # the user's own entries: what the default model does not have
            default = load_model(self.image)
            entries = [symbol for symbol in model.functions if symbol not in default.functions]
            plans = [mapping.function for kind, mapping in model.plans.items()
                     if kind not in default.plans]
            self.warnings.extend(model_entry_notes(self.image, entries, plans, path,
                                                   model.unmentioned_predicates))
        install_model(self.image, model)
        self.warnings.extend(undefined_function_notes(self.image))

    def load_text(self, text: str, filename: str) -> None:
        """Load the forms of a text (a prelude file) as `load` would; errors raise."""
        from cram_sfi.diagnostics import InputError
        from cram_sfi.loader import LoadResult, load_file
        from cram_sfi.reader import DEFAULT_FEATURES

        loaded = LoadResult(self.registry)
        load_file(filename, DEFAULT_FEATURES, loaded, SessionEvaluator(self, prelude=True), text)
        if loaded.has_errors:
            raise InputError(*[d for d in loaded.diagnostics if d.severity == "error"])

    def load_paths(self, paths: list[str], features: frozenset[str] | None = None,
                   systems: SystemSearch = NO_SEARCH) -> None:
        """Load plan sources as ASDF would build them; bad input raises InputError."""
        from cram_sfi.diagnostics import InputError

        loaded = self.load(paths, features, systems)
        if loaded.has_errors:
            raise InputError(*[d for d in loaded.diagnostics if d.severity == "error"])

    def load(self, paths: list[str], features: frozenset[str] | None = None,
             systems: SystemSearch = NO_SEARCH, compile_only: bool = False):
        """Load plan sources as ASDF would build them, each form run as it is read, up to the
        first that cannot be loaded; the loader's result (files, definitions, diagnostics).
        With `compile_only`, only what compiling the files runs is run (packages, macros,
        `eval-when (:compile-toplevel)`), and what fails there is a warning."""
        from cram_sfi.loader import load_paths
        from cram_sfi.reader import DEFAULT_FEATURES

        preloaded = frozenset(self.registry.all())
        self.set_features(features or DEFAULT_FEATURES)
        self.image.compiler_options(file_compilation=True, user_code=True)
        self.image.cons_changes = []  # the sources change conses in place, as in SBCL
        try:
            loaded = load_paths(paths, features or DEFAULT_FEATURES, self.registry,
                                SessionEvaluator(self, compile_only), systems)
        finally:
            self.image.compiler_options(file_compilation=False, user_code=False)
            self.image.cons_changes = None
        loaded.preloaded_packages = preloaded
        if not compile_only:  # only loading compiles everything (and defines the classes)
            from cram_sfi.explorer.notes import load_notes

            loaded.diagnostics.extend(load_notes(self.image, (
                top.form for source in loaded.files for top in source.forms)))
        self.warnings = [d for d in loaded.diagnostics if d.severity != "error"]
        self.plan_names = [d.name for d in loaded.definitions if d.kind == "plan"]
        return loaded

    def current_package(self):
        return self.state.globals.get(cl_symbol("*PACKAGE*")) or self.registry.cl_user

    def begin_file(self, path: str) -> dict:
        """What `load` binds for a file: *package* (it starts as COMMON-LISP-USER),
        *readtable*, *load-pathname* and *load-truename*; their values before, for
        `end_file`."""
        from cram_sfi.lisp.pathnames import parse_namestring

        globals_ = self.state.globals
        bound = {symbol: globals_.get(symbol) for symbol in _LOAD_BINDINGS}
        pathname = parse_namestring(os.path.abspath(path))
        globals_ = globals_.set(cl_symbol("*PACKAGE*"), self.registry.cl_user)
        for variable in ("*LOAD-PATHNAME*", "*LOAD-TRUENAME*"):
            globals_ = globals_.set(cl_symbol(variable), pathname)
        self.state = self.state.with_changes(globals=globals_)
        return bound

    def set_features(self, features: frozenset[str]) -> None:
        """*features*: what `#+`/`#-` test (the user's --feature set)."""
        value = lisp_list([keyword(name) for name in sorted(features)])
        self.state = self.state.with_changes(
            globals=self.state.globals.set(cl_symbol("*FEATURES*"), value))

    def end_file(self, bound: dict) -> None:
        globals_ = self.state.globals
        for symbol, value in bound.items():
            if value is not None:  # a file that gives the variable its first value keeps it
                globals_ = globals_.set(symbol, value)
        self.state = self.state.with_changes(globals=globals_)

    def cram_functions(self) -> list:
        """The def-cram-functions of the loaded sources, in the order they were defined."""
        return list(dict.fromkeys(self.plan_names))

    def load_forms(self, forms: list[tuple[object, object]]) -> None:
        """Run top-level forms one by one, on one concrete path each."""
        for form, package in forms:
            # Loading follows one concrete path: the state cache has nothing to find there,
            # and its fingerprints would cost a walk over every global at each form. The
            # analysis's limits are the analysis's: loading has the default ones, with the
            # run's time limit (set_limits).
            changes = self.image.cons_changes
            exploration = self.run(TopLevelForms(((form, package),)), self.loading_limits)
            results = exploration.results
            # Conses changed in place after a fork may have been changed on another path than
            # the one that ended: such a form is left out too, as are its changes.
            forked = len(results) > 1 or (exploration.states > 1 and bool(changes))
            if forked or len(results) != 1 or results[0].kind != "value":
                _undo(changes)
                raise LoadForked(form) if forked else \
                    LoadError(describe_failure(exploration), form)
            if changes:
                changes.clear()
            # What loading did is no part of any execution analysed afterwards: no call site,
            # no witness steps.
            self.state = results[0].state.with_changes(node=None, kont=self.state.kont,
                                                       env=(), mv=None, site=None, trace=None)

    def leave_out(self, forked: LoadForked, span):
        """A top-level form whose outcome depends on values not known while loading (of code
        not loaded, or of the host: it forked over them): its effects are left out, and a
        variable it defines (defvar, defparameter) has an unknown value. The warning says
        so."""
        from cram_sfi.diagnostics import warning

        form = forked.form
        defined = ""
        if isinstance(form, Cons) and form.car in _VARIABLE_DEFINITIONS \
                and isinstance(form.cdr, Cons) and isinstance(form.cdr.car, Symbol):
            name = form.cdr.car
            self.image.specials.add(name)
            self.image.unknown_globals.add(name)
            defined = f"; {name.name} has an unknown value"
        return warning("unknown-load-outcome",
                       f"this form's outcome depends on values not known while loading (of code "
                       f"not loaded, or of the host): it has more than one, so its effects are "
                       f"left out{defined}", span)

    def reader_options(self) -> dict:
        """Hooks for the reader of the next file, that run `#.` and reader macros on this
        session."""
        from cram_sfi.machine.reading import state_hooks

        return {"hooks": state_hooks(self.image, self.solver, self)}

    def run(self, node, limits: Limits | None = None) -> Exploration:
        initial = self.state.with_changes(node=node, env=())
        return Explorer(self.image, self.solver, limits or self.limits).explore(initial)

    def outcomes(self, exploration: Exploration) -> list[Outcome]:
        """Distinct outcomes in the order first reached."""
        seen: dict[tuple[str, str], Outcome] = {}
        for result in exploration.results:
            outcome = to_outcome(result, self.registry)
            seen.setdefault((outcome.kind, outcome.printed), outcome)
        return list(seen.values())


# A second path that ends settles a form's outcome: it forked (its effects are left out).
_LOADING_LIMITS = replace(DEFAULT_LIMITS, cache=False, max_results=2)
_LOAD_BINDINGS = tuple(cl_symbol(name) for name in (
    "*PACKAGE*", "*READTABLE*", "*LOAD-PATHNAME*", "*LOAD-TRUENAME*"))


class SessionEvaluator:
    """Runs the forms of the files a session loads as they are read (the loader's
    TopLevelEvaluator)."""

    def __init__(self, session: Session, compile_only: bool = False, prelude: bool = False):
        self.session = session
        self.compile_only = compile_only
        self.prelude = prelude
        self.diagnostics: list = []
        self.bound: dict = {}
        self.not_loaded: list[str] = []  # the systems of this load not loaded from source
        self.missing: list[str] = []     # ... and of those, the ones found nowhere
        self.warned_operators: set = set()

    def reader_options(self) -> dict:
        return self.session.reader_options()

    def begin_file(self, path: str) -> None:
        self.bound = self.session.begin_file(path)

    def end_file(self) -> None:
        self.session.end_file(self.bound)

    def configure(self, reader) -> None:
        from cram_sfi.machine.machine import Machine
        from cram_sfi.machine.reading import configure_reader

        if not self.prelude:  # the prelude defines the reader's variables: it reads as is
            configure_reader(reader, Machine(self.session.image, self.session.solver,
                                             self.session.state))

    def systems_resolved(self, systems: list) -> None:
        self.not_loaded = [system.name for system in systems
                           if system.resolution is not Resolution.SOURCE]
        self.missing = [system.name for system in systems
                        if system.resolution is Resolution.MISSING]

    def evaluate(self, form: object, span, package):
        from cram_sfi.diagnostics import InputError, error, warning

        try:
            if self.compile_only:
                self._run_at_compile_time(form, package)
            else:
                self._load(form, span, package)
        except LoadError as failure:
            if not self.compile_only:
                raise InputError(error("load-error", failure.message, span)) from None
            self.diagnostics.append(warning(
                "compile-time-error", f"{failure.message} (while running what compiling this "
                f"form runs; `inventory --load` loads everything)", span))
        finally:
            self._warn_skipped_forms(span)
        return self.session.current_package()

    def _load(self, form: object, span, package) -> None:
        """Run a top-level form; the forms of a top-level `progn` or `eval-when` one by one,
        as top-level forms themselves (CLHS 3.2.3.1), so that one whose outcome is not known
        while loading is left out alone."""
        for part, part_package in _top_level_parts(form, package):
            try:
                self.session.load_forms([(part, part_package)])
            except LoadForked as forked:
                where = part.pos if isinstance(part, Cons) and part.pos is not None else span
                self.diagnostics.append(self.session.leave_out(forked, where))

    def _warn_skipped_forms(self, span) -> None:
        """A warning for the first top-level form headed by each operator of code that is not
        loaded (the compiler skips them: SkippedForm)."""
        skipped = self.session.image.skipped_forms
        for form, packages in skipped:
            if form.car not in self.warned_operators:
                self.warned_operators.add(form.car)
                self.diagnostics.append(self._skipped_warning(form, packages, form.pos or span))
        skipped.clear()

    def _skipped_warning(self, form: Cons, packages: tuple, span):
        from cram_sfi.diagnostics import warning

        origins = "; ".join(f"{package.name}: {self._origin(package)}" for package in packages)
        return warning("unknown-operator", (
            f"{form.car.name} is defined nowhere: it may be a macro of a package of code that "
            f"is not loaded ({origins}); this top-level form and every later one it heads "
            f"are skipped, and what they would define is unknown"), span)

    def _origin(self, package) -> str:
        """Which system that is not loaded a package belongs to, as far as names tell."""
        names = {package.name, *package.nicknames}
        systems = [name for name in self.not_loaded if name.upper() in names]
        if systems:
            return f"system {', '.join(systems)}"
        if not package.placeholder:
            return "a substitute of cram-sfi's"
        if self.missing:
            return f"never defined; systems not found: {', '.join(self.missing)}"
        return "never defined"

    def _run_at_compile_time(self, form: object, package) -> None:
        """What compile-file runs of a top-level form (CLHS 3.2.3.1): package forms, macro
        definitions and `eval-when (:compile-toplevel)` bodies; progn and locally are looked
        into. Macro calls are not expanded (their expanders may need what only loading
        defines)."""
        operator = form.car if isinstance(form, Cons) else None
        if operator in _COMPILE_TIME_WRAPPERS:
            for subform in list_items(form.cdr):
                self._run_at_compile_time(subform, package)
        elif operator is cl_symbol("EVAL-WHEN"):
            situations = list_items(form.cdr.car) if isinstance(form.cdr, Cons) else []
            if any(situation.name in ("COMPILE-TOPLEVEL", "COMPILE")
                   for situation in situations if isinstance(situation, Symbol)):
                self.session.load_forms([(Cons(cl_symbol("PROGN"), form.cdr.cdr, form.pos),
                                          package)])
        elif operator in _COMPILE_TIME_DEFINERS:
            self.session.load_forms([(form, package)])


def _top_level_parts(form: object, package) -> Iterator[tuple[object, object]]:
    """The top-level forms `form` is made of when loaded, each with the package to read it
    in: the first the one `form` was read in, the others whatever the forms before them
    made current (None). `eval-when` in a file runs its body in every situation named."""
    body = None
    arguments = _proper_items(form.cdr) if isinstance(form, Cons) else None
    if arguments is not None and form.car is _PROGN:
        body = arguments
    elif arguments and form.car is _EVAL_WHEN:
        situations = _proper_items(arguments[0]) or []
        if any(isinstance(situation, Symbol) and situation.name in _SITUATIONS
               for situation in situations):
            body = arguments[1:]
    if body is None:
        yield form, package
        return
    for position, subform in enumerate(body):
        yield from _top_level_parts(subform, package if position == 0 else None)


def _proper_items(value: object) -> list | None:
    """The elements of a proper list; None for anything else (the compiler says why)."""
    items = []
    while isinstance(value, Cons):
        items.append(value.car)
        value = value.cdr
    return items if value is NIL else None


_PROGN = cl_symbol("PROGN")
_EVAL_WHEN = cl_symbol("EVAL-WHEN")
_SITUATIONS = frozenset({"EXECUTE", "EVAL", "LOAD-TOPLEVEL", "LOAD", "COMPILE-TOPLEVEL",
                         "COMPILE"})
_COMPILE_TIME_WRAPPERS = (cl_symbol("PROGN"), cl_symbol("LOCALLY"))
_COMPILE_TIME_DEFINERS = tuple(cl_symbol(name) for name in (
    "DEFPACKAGE", "IN-PACKAGE", "DEFMACRO", "DEFINE-SYMBOL-MACRO", "DEFINE-COMPILER-MACRO",
    "DEFSETF", "DEFINE-SETF-EXPANDER", "DEFINE-MODIFY-MACRO", "DEFTYPE"))


class LoadForked(LoadError):
    """A top-level form had more than one outcome: it depends on values of unknown shape."""

    def __init__(self, form: object):
        super().__init__("loading depends on symbolic values (more than one outcome)", form)


_VARIABLE_DEFINITIONS = (cl_symbol("DEFVAR"), cl_symbol("DEFPARAMETER"))


def _undo(changes: list | None) -> None:
    """Give the conses a left-out form changed in place their contents back, last first."""
    while changes:
        cons, car, cdr = changes.pop()
        cons.car, cons.cdr = car, cdr


def describe_failure(exploration: Exploration) -> str:
    for result in exploration.results:
        if result.kind == "escaped":
            return f"loading signalled {condition_name(result.condition)}: " \
                   f"{_report(result.condition)}"
        if result.kind == "incomplete":
            return f"loading stopped: {result.reason}"
    if exploration.incomplete_reasons:
        return "loading stopped: " + "; ".join(exploration.incomplete_reasons)
    return "loading did not finish"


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
    """What one result of an evaluation is, named as check names it (a package's shortest
    name)."""
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.machine.structures import printable
    from cram_sfi.machine.values import ConditionObject

    if result.kind == "value":
        value = printable(result.state.heap.__getitem__, result.value, registry.cl_user)
        return Outcome("value", prin1_to_string(value, registry.cl_user, pretty=False), result)
    if result.kind == "escaped":
        condition = result.condition
        label = display_name(condition.cls.name) if isinstance(condition, ConditionObject) \
            else None
        return Outcome("condition", condition_name(condition), result, label)
    if result.kind == "cycle":
        return Outcome("incomplete", RUNS_FOREVER, result)
    return Outcome("incomplete", result.reason, result)


# The outcome of a path that came back to a state it was in.
RUNS_FOREVER = "can run forever: it comes back to a state it was in (a retry without a bound, " \
    "or a loop that never ends)"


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
    return evaluate_in_session(Session(limits), source, assume_unknown, filename)


def evaluate_in_session(session: Session, expression: str, assume_unknown: bool = False,
                        filename: str = "<expr>") -> EvalResult:
    """Every possible outcome of the forms in `expression`, after what the session loaded."""
    forms = read_toplevel(expression, filename, session.registry)
    globals_before = dict(session.image.assumed_globals)
    exploration = session.run(TopLevelForms(tuple(forms)))
    assumed = sorted(display_name(symbol) for symbol, count in
                     session.image.assumed_globals.items()
                     if count > globals_before.get(symbol, 0))
    return evaluation_result(session, exploration, assume_unknown, assumed)


def evaluation_result(session: Session, exploration: Exploration, assume_unknown: bool,
                      assumed_globals: list[str]) -> EvalResult:
    unknown = sorted({_function_label(name) for result in exploration.results
                      if result.state is not None
                      for name in result.state.unknown_functions})
    reasons = list(dict.fromkeys(exploration.incomplete_reasons))
    if any(result.kind == "cycle" for result in exploration.results):
        reasons.append(RUNS_FOREVER)
    if unknown and not assume_unknown:
        reasons.append("unknown functions assumed to return any value: " + ", ".join(unknown))
    if assumed_globals and not assume_unknown:
        reasons.append("unknown global variables assumed to have any value: "
                       + ", ".join(assumed_globals))
    return EvalResult(session.outcomes(exploration), not reasons, reasons, unknown, exploration)


def _function_label(name: object) -> str:
    if isinstance(name, Symbol):
        return display_name(name)
    if isinstance(name, tuple):
        kind, symbol = name
        if kind == "CLASS":
            return f"class {display_name(symbol)}"
        return f"({kind} {display_name(symbol)})"
    return str(name)
