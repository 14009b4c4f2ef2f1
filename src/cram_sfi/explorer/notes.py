"""Load-time notes on the analysed sources, like SBCL's compiler notes: each at its
file:line:col, with a did-you-mean where a close name exists.

- `undefined-operator` (error): a call of an operator nobody defines whose arguments are
  binding forms, `(cpl:with-failure-handlng ((failure (e) ...)) ...)`: a misspelt macro.
- `undefined-failure-class` (error; a warning when no close name exists and its package is
  one nobody defined, or one of cram-sfi's substitutes: the system that defines it is not
  loaded, or the substitute lacks it): a handler's type names no condition class or type.
- `undefined-retry-counter` (error): `do-retry`, `reset-counter` or `get-counter` of a name
  no enclosing `with-retry-counters` binds.
- `undefined-function` (note, once the model is installed: `undefined_function_notes`): a
  function called from the sources that neither they nor the model define.
- `compile-error` (warning): any other form that compiles into an error (it signals
  PROGRAM-ERROR when reached, as in SBCL).
- `unused-model-entry` (warning, `model_entry_notes`): a model file's entry names a function
  the sources neither define nor call, a plan they do not define, or a predicate they never
  mention (a misspelt name?).
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Iterator

from cram_sfi.diagnostics import Diagnostic, error, warning
from cram_sfi.lisp.data import (
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Cons,
    Symbol,
    cl_symbol,
    list_items,
)
from cram_sfi.machine.language import is_fbound
from cram_sfi.machine.types import names_type

_LAMBDA = cl_symbol("LAMBDA")
_QUOTE = cl_symbol("QUOTE")
_OR_AND_NOT = (cl_symbol("OR"), cl_symbol("AND"), cl_symbol("NOT"))
_COUNTER_USES = ("DO-RETRY", "RESET-COUNTER", "GET-COUNTER")
# Code that runs where it is expanded, not where it is written: a backquote template, a macro.
_TEMPLATES = (QUASIQUOTE, cl_symbol("DEFMACRO"), cl_symbol("MACROLET"),
              cl_symbol("DEFINE-COMPILER-MACRO"))


def load_notes(image, forms: Iterable[object]) -> list[Diagnostic]:
    """The notes on the top-level `forms` loaded into `image` (their calls and compile-time
    errors were recorded while they were compiled)."""
    walker = _SourceWalker(image)
    for form in forms:
        walker.walk(form)
    notes = walker.notes + _undefined_operators(image, walker)
    flagged = walker.flagged
    for message, form in image.compile_problems:
        if id(form) not in flagged and isinstance(form, Cons) and form.pos is not None:
            flagged.add(id(form))
            notes.append(warning("compile-error", f"{message} (it signals PROGRAM-ERROR when "
                                                  f"reached)", form.pos))
    return sorted(notes, key=_position)


def _position(note: Diagnostic) -> tuple:
    span = note.span
    return (span.file, span.line, span.column) if span is not None else ("", 0, 0)


def did_you_mean(name: str, candidates: Iterable[str], cutoff: float = 0.8) -> str:
    """`; did you mean X?`, or nothing when no candidate is close to `name`."""
    close = difflib.get_close_matches(name, sorted(set(candidates)), n=1, cutoff=cutoff)
    if not close:
        return ""
    return f"; did you mean {' or '.join(close)}?"


def written(symbol: Symbol) -> str:
    """`symbol` as a user writes it: its package's shortest name, and `::` when internal."""
    package = symbol.package
    if package is None:
        return f"#:{symbol.name}"
    if package.name == "KEYWORD":
        return f":{symbol.name}"
    prefix = min([package.name, *package.nicknames], key=len)
    colons = ":" if package.external.get(symbol.name) is symbol else "::"
    return f"{prefix}{colons}{symbol.name}"


def _suggestion(symbol: Symbol, candidates: Iterable[Symbol]) -> str:
    """A did-you-mean for `symbol` among `candidates`: the same name in another package first,
    then close names."""
    pool = [candidate for candidate in candidates
            if isinstance(candidate, Symbol) and candidate is not symbol
            and candidate.package is not None]
    same_name = sorted({written(candidate) for candidate in pool
                        if candidate.name == symbol.name})
    if same_name:
        return f"; did you mean {' or '.join(same_name[:3])}?"
    by_name: dict[str, set[str]] = {}
    for candidate in pool:
        by_name.setdefault(candidate.name, set()).add(written(candidate))
    close = difflib.get_close_matches(symbol.name, sorted(by_name), n=1, cutoff=0.8)
    suggestions = sorted(name for found in close for name in by_name[found])[:3]
    return f"; did you mean {' or '.join(suggestions)}?" if suggestions else ""


def _undefined_operators(image, walker: _SourceWalker) -> list[Diagnostic]:
    notes = []
    fbound = [key for key in (*image.functions, *image.macros) if isinstance(key, Symbol)]
    for name, form in image.calls_of_undefined.items():
        if not isinstance(name, Symbol) or is_fbound(image, name) or form.pos is None:
            continue
        binding_forms = [argument for argument in _arguments(form) if _is_binding_form(argument)]
        hint = _suggestion(name, fbound)
        if binding_forms:
            walker.flagged.update(id(argument) for argument in binding_forms)
            message = f"{written(name)} is not defined as a macro or function, and its " \
                      f"arguments are binding forms (a misspelt macro?){hint}"
            package = name.package
            if hint or package is None or not (package.placeholder or package.substitute):
                notes.append(error("undefined-operator", message, form.pos))
            else:  # a macro of code not loaded, or one cram-sfi's substitute lacks
                notes.append(warning("undefined-operator", f"{message}; its package "
                                     f"{package.name} is {_not_loaded(package)}", form.pos))
    return notes


def _not_loaded(package) -> str:
    return "defined nowhere (a system not loaded?)" if package.placeholder \
        else "cram-sfi's substitute, which may lack it"


def undefined_function_notes(image) -> list[Diagnostic]:
    """A note for each function the sources call that neither they nor the model define (once
    the model is installed), in a package that is defined (the functions of a package nobody
    defined are those of a system not loaded: its warning said so)."""
    notes = []
    fbound = [key for key in (*image.functions, *image.macros) if isinstance(key, Symbol)]
    for name, form in image.calls_of_undefined.items():
        if not isinstance(name, Symbol) or is_fbound(image, name) or form.pos is None \
                or any(_is_binding_form(argument) for argument in _arguments(form)):
            continue
        hint = _suggestion(name, fbound)
        if hint or not (name.package is None or name.package.placeholder):
            notes.append(Diagnostic("note", "undefined-function",
                                    f"undefined function {written(name)} (assumed to return "
                                    f"any value){hint}", form.pos, form.pos.file))
    return sorted(notes, key=_position)


def model_entry_notes(image, functions: list[Symbol], plans: list[Symbol],
                      model_file: str, predicates: list[Symbol] = ()) -> list[Diagnostic]:
    """Warnings for the model file's entries that name nothing of the loaded sources (before
    the model is installed: its functions replace the sources')."""
    fbound = [key for key in (*image.functions, *image.macros) if isinstance(key, Symbol)]
    notes = []
    for symbol in functions:
        if not is_fbound(image, symbol) and symbol not in image.calls_of_undefined:
            notes.append(warning(
                "unused-model-entry", f"[functions.\"{written(symbol).lower()}\"] names a "
                f"function the sources neither define nor call"
                f"{_suggestion(symbol, [*fbound, *image.calls_of_undefined])}",
                file=model_file))
    for symbol in plans:
        if not is_fbound(image, symbol):
            notes.append(warning(
                "unused-model-entry", f"a [plans] entry calls {written(symbol).lower()}, which "
                f"the sources do not define{_suggestion(symbol, fbound)}", file=model_file))
    for symbol in predicates:
        package = symbol.package
        known = [*package.external.values(), *package.internal.values()] if package else []
        notes.append(warning(
            "unused-model-entry", f"[predicates.\"{written(symbol).lower()}\"] names a "
            f"predicate the sources never mention{_suggestion(symbol, known)}",
            file=model_file))
    return notes


def _arguments(form: Cons) -> list[object]:
    arguments = []
    rest = form.cdr
    while isinstance(rest, Cons):
        arguments.append(rest.car)
        rest = rest.cdr
    return arguments


def _is_binding_form(argument: object) -> bool:
    """`((name ...) ...)`: not an expression (an illegal function call if evaluated)."""
    return isinstance(argument, Cons) and isinstance(argument.car, Cons) \
        and argument.car.car is not _LAMBDA


class _SourceWalker:
    """Walks source forms (not their expansions) for handler types and retry counters.
    Iterative: sources nest deeper than Python's recursion limit."""

    def __init__(self, image):
        self.image = image
        self.notes: list[Diagnostic] = []
        self.flagged: set[int] = set()  # forms already reported (no compile-error for them)
        self.roles = _operator_roles(image.registry)
        self.condition_names = [*image.condition_classes, *image.classes]

    def walk(self, top: object) -> None:
        # (form, retry counters in scope or None where a user macro may bind unseen ones)
        stack: list[tuple[object, frozenset | None]] = [(top, frozenset())]
        seen: set[int] = set()  # #1=(... #1#) makes a source form circular
        while stack:
            form, counters = stack.pop()
            if not isinstance(form, Cons) or id(form) in seen:
                continue
            seen.add(id(form))
            head = form.car
            if head is _QUOTE:
                continue
            if head in _TEMPLATES:
                counters = None  # expanded elsewhere, under counters not visible here
            role = self.roles.get(head) if isinstance(head, Symbol) else None
            if role == "failure-handling":
                self._check_clauses(_second(form), form)
            elif role == "handler-case":
                self._check_clauses(_rest(_rest(form)), form)
            elif role == "handler-bind":
                self._check_clauses(_second(form), form)
            elif role == "retry-counters":
                counters = None if counters is None else counters | set(_counter_names(form))
            elif role == "counter-use":
                self._check_counter(form, counters)
            elif isinstance(head, Symbol) and head in self.image.macros \
                    and head.package not in self.image.builtin_packages:
                counters = None  # a user macro: what it binds is not visible here
            stack.extend((item, counters) for item in reversed(list(_items(form))))

    def _check_clauses(self, clauses: object, form: Cons) -> None:
        for clause in list_items_or_empty(clauses):
            if not isinstance(clause, Cons) or clause.car in (UNQUOTE, UNQUOTE_SPLICING):
                continue  # in a backquote template, `,@clauses` are computed where it expands
            for name in _type_names(clause.car):
                if not self._is_type(name):
                    self._undefined_class(name, clause.pos or form.pos)

    def _is_type(self, name: Symbol) -> bool:
        return names_type(self.image, name)

    def _undefined_class(self, name: Symbol, span) -> None:
        hint = _suggestion(name, self.condition_names)
        message = f"a handler for {written(name)}, which names no condition class or type"
        missing = self._used_missing_package(name.package)
        if missing is not None and not hint:
            self.notes.append(warning(
                "undefined-failure-class", f"{message} (its package uses {missing.name}, "
                f"which is defined nowhere: is the system that defines it loaded?); paths "
                f"reaching the handler are incomplete", span))
        elif hint or self._defined_by_the_sources(name.package):
            self.notes.append(error("undefined-failure-class", message + hint, span))
        elif not name.package.placeholder:  # a package of cram-sfi's substitutes
            self.notes.append(warning(
                "undefined-failure-class", f"{message} (cram-sfi's substitute of the package "
                f"{name.package.name} defines no such class); paths reaching the handler are "
                f"incomplete", span))
        else:
            self.notes.append(warning(
                "undefined-failure-class", f"{message} (its package is defined nowhere: is "
                f"the system that defines it loaded?); paths reaching the handler are "
                f"incomplete", span))

    @staticmethod
    def _used_missing_package(package):
        """A package `package` uses that nothing defines (a system not loaded): a symbol read
        in `package` may well have been meant as that package's."""
        return next((used for used in package.use_list if used.placeholder), None)

    def _defined_by_the_sources(self, package) -> bool:
        return not package.placeholder and package not in self.image.builtin_packages

    def _check_counter(self, form: Cons, counters: frozenset | None) -> None:
        name = _second(form)
        if counters is None or not isinstance(name, Symbol) or name in counters:
            return
        self.flagged.add(id(form))
        bound = ", ".join(sorted(counter.name.lower() for counter in counters)) or "none"
        # Few candidates, short names: a looser match than for global names.
        hint = did_you_mean(name.name.lower(), [counter.name.lower() for counter in counters],
                            cutoff=0.6)
        self.notes.append(error(
            "undefined-retry-counter",
            f"({written(form.car).lower()} {name.name.lower()} ...): no enclosing "
            f"with-retry-counters binds {name.name} (counters here: {bound}){hint}",
            form.pos))


def _operator_roles(registry) -> dict[Symbol, str]:
    roles = {cl_symbol("HANDLER-CASE"): "handler-case",
             cl_symbol("HANDLER-BIND"): "handler-bind"}
    cpl = registry.find("CPL")
    if cpl is not None:
        for name, role in (("WITH-FAILURE-HANDLING", "failure-handling"),
                           ("WITH-RETRY-COUNTERS", "retry-counters"),
                           *((use, "counter-use") for use in _COUNTER_USES)):
            symbol = cpl.find_symbol(name)
            if symbol is not None:
                roles[symbol] = role
    return roles


def _type_names(spec: object) -> Iterator[Symbol]:
    """The symbols a handler's type specifier names: itself, or inside or/and/not."""
    if isinstance(spec, Symbol):
        if spec.package is not None and not spec.is_keyword:
            yield spec
    elif isinstance(spec, Cons) and spec.car in _OR_AND_NOT:
        for part in list_items_or_empty(spec.cdr):
            yield from _type_names(part)


def _counter_names(form: Cons) -> list[Symbol]:
    names = []
    for definition in list_items_or_empty(_second(form)):
        name = definition.car if isinstance(definition, Cons) else definition
        if isinstance(name, Symbol):
            names.append(name)
    return names


def _items(form: Cons) -> Iterator[object]:
    """The elements of a list (a dotted tail is no form: it is left out)."""
    while isinstance(form, Cons):
        yield form.car
        form = form.cdr


def _rest(form: object) -> object:
    return form.cdr if isinstance(form, Cons) else None


def _second(form: object) -> object:
    rest = _rest(form)
    return rest.car if isinstance(rest, Cons) else None


def list_items_or_empty(form: object) -> list:
    """The elements of a proper list; [] for anything else."""
    try:
        return list_items(form) if isinstance(form, Cons) else []
    except (TypeError, ValueError, AttributeError):
        return []
