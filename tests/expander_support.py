"""Test plumbing for the standard macros, independent of the project's reader and printer.

- `read_forms`: a tiny s-expression reader (symbols up-cased and interned in a test registry's
  CL-USER, numbers, strings, characters, quote, backquote, `#'`, `#(`), with source positions.
- `print_form`: a printer whose output SBCL reads back (package prefixes, `sfi-impl::`,
  uninterned symbols as `#1=#:G1` ... `#1#` so every occurrence is the same symbol).
- `ExpansionEnvironment` and `expand_all`: expand the standard macros everywhere in a form (a small
  code walker over the core language), recording the operators left in function position.
- `DifferentialSuite`: runs each case's original code and its expansion in one SBCL process per
  test module and compares them; `expected.json` keeps SBCL's results and the verified expansions
  so the suite still means something without SBCL.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import pytest

from cram_sfi.expander import STANDARD_MACROS
from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Char,
    Cons,
    LispVector,
    PackageRegistry,
    SingleFloat,
    Span,
    Symbol,
    cl_symbol,
    keyword,
)

DATA = Path(__file__).parent / "data" / "expander"
EXPECTED = DATA / "expected.json"
RECORD_VARIABLE = "CRAM_SFI_RECORD_EXPANDER"

# ---------------------------------------------------------------------------------------- reader

_TOKEN = re.compile(r"""
    (?P<space>\s+|;[^\n]*)
  | (?P<vector>\#\() | (?P<function>\#') | (?P<open>\() | (?P<close>\))
  | (?P<quote>') | (?P<backquote>`) | (?P<splice>,@) | (?P<comma>,)
  | (?P<string>"(?:[^"\\]|\\.)*")
  | (?P<char>\#\\(?:[A-Za-z]{2,}|.))
  | (?P<atom>[^\s()'`,";]+)
""", re.VERBOSE)

_PREFIXES = {"quote": cl_symbol("QUOTE"), "function": cl_symbol("FUNCTION"),
             "backquote": QUASIQUOTE, "comma": UNQUOTE, "splice": UNQUOTE_SPLICING}
_CHAR_NAMES = {"SPACE": " ", "NEWLINE": "\n", "TAB": "\t"}


class _Reader:
    """Reads forms from text; `read` gives (value, start offset, end offset)."""

    def __init__(self, text: str, registry: PackageRegistry, file: str):
        self.registry, self.file, self.text = registry, file, text
        matches = list(_TOKEN.finditer(text))
        if sum(match.end() - match.start() for match in matches) != len(text):
            raise ValueError(f"unreadable characters in {text!r}")
        self.tokens = [(match.lastgroup, match.group(), match.start(), match.end())
                       for match in matches if match.lastgroup != "space"]
        self.index = 0

    def span(self, start: int, end: int) -> Span:
        def line_and_column(offset: int) -> tuple[int, int]:
            return (self.text.count("\n", 0, offset) + 1,
                    offset - (self.text.rfind("\n", 0, offset) + 1))

        return Span(self.file, *line_and_column(start), *line_and_column(end))

    def read_all(self) -> list[object]:
        forms = []
        while self.index < len(self.tokens):
            forms.append(self.read()[0])
        return forms

    def read(self) -> tuple[object, int, int]:
        kind, text, start, end = self.tokens[self.index]
        self.index += 1
        if kind in _PREFIXES:
            inner, inner_start, inner_end = self.read()
            span = self.span(start, inner_end)
            inner_cell = Cons(inner, NIL, span, self.span(inner_start, inner_end))
            return Cons(_PREFIXES[kind], inner_cell, span, self.span(start, end)), start, inner_end
        if kind == "open":
            return self.read_list(start)
        if kind == "vector":
            items, _start, end = self.read_list(start)
            return LispVector(iter_items(items)), start, end
        if kind == "string":
            return re.sub(r"\\(.)", r"\1", text[1:-1]), start, end
        if kind == "char":
            name = text[2:]
            return Char(ord(_CHAR_NAMES.get(name.upper(), name))), start, end
        if kind == "atom":
            return self.atom(text), start, end
        raise ValueError(f"unexpected {text!r} at {self.span(start, end)}")

    def read_list(self, start: int) -> tuple[object, int, int]:
        items: list[tuple[object, int, int]] = []
        tail: object = NIL
        while self.tokens[self.index][0] != "close":
            if self.tokens[self.index][1] == ".":
                self.index += 1
                tail = self.read()[0]
            else:
                items.append(self.read())
        end = self.tokens[self.index][3]
        self.index += 1
        result = tail
        for index in reversed(range(len(items))):
            item, item_start, item_end = items[index]
            result = Cons(item, result, self.span(items[index][1] if index else start, end),
                          self.span(item_start, item_end))
        return result, start, end

    def atom(self, text: str) -> object:
        if re.fullmatch(r"[+-]?\d+\.?", text):
            return int(text.rstrip("."))
        if re.fullmatch(r"[+-]?\d+/\d+", text):
            value = Fraction(text)
            return value.numerator if value.denominator == 1 else value
        if re.fullmatch(r"[+-]?(\d*\.\d+|\d+(\.\d*)?[eEdD][+-]?\d+|\d*\.\d+[eEdD][+-]?\d+)", text):
            if re.search("[dD]", text):
                return float(re.sub("[dD]", "e", text))
            return SingleFloat(float(text))
        return self.symbol(text.upper())

    def symbol(self, name: str) -> Symbol:
        if name.startswith(":"):
            return keyword(name[1:])
        if ":" in name:
            package_name, symbol_name = re.fullmatch(r"(.*?)::?(.*)", name).groups()
            package = self.registry.find(package_name)
            if package is None:
                raise ValueError(f"unknown package {package_name}")
            return package.intern(symbol_name)
        return self.registry.cl_user.intern(name)


def iter_items(value: object) -> list[object]:
    items = []
    while isinstance(value, Cons):
        items.append(value.car)
        value = value.cdr
    return items


REGISTRY = PackageRegistry()


def read_forms(text: str, file: str = "case.lisp") -> list[object]:
    """Every form in `text`."""
    return _Reader(text, REGISTRY, file).read_all()


def read_form(text: str, file: str = "case.lisp") -> object:
    (form,) = read_forms(text, file)
    return form


# --------------------------------------------------------------------------------------- printer

_PLAIN_NAME = re.compile(r"[A-Z0-9*+\-/<>=!?%&$^~._@\[\]{}]+")


def print_form(value: object, labels: dict[Symbol, int] | None = None) -> str:
    """Lisp text for `value` that SBCL reads back as the same structure."""
    labels = {} if labels is None else labels
    if isinstance(value, Symbol):
        return _print_symbol(value, labels)
    if isinstance(value, Cons):
        parts, cell = [], value
        while isinstance(cell, Cons):
            parts.append(print_form(cell.car, labels))
            cell = cell.cdr
        tail = "" if cell is NIL else " . " + print_form(cell, labels)
        return "(" + " ".join(parts) + tail + ")"
    if isinstance(value, bool):
        raise TypeError("a Python bool is not a Lisp value")
    if isinstance(value, SingleFloat):
        text = repr(float(value))
        return text if "e" in text or "." in text else text + ".0"
    if isinstance(value, float):
        text = repr(value)
        return text.replace("e", "d") if "e" in text else text + "d0"
    if isinstance(value, (int, Fraction)):
        return str(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, Char):
        names = {" ": "Space", "\n": "Newline", "\t": "Tab"}
        return "#\\" + names.get(value.char, value.char)
    if isinstance(value, LispVector):
        return "#(" + " ".join(print_form(item, labels) for item in value.items) + ")"
    raise TypeError(f"cannot print {value!r}")


def _print_symbol(symbol: Symbol, labels: dict[Symbol, int]) -> str:
    name = symbol.name if _PLAIN_NAME.fullmatch(symbol.name) and not re.fullmatch(
        r"[+-]?\d+\.?", symbol.name) else "|" + symbol.name.replace("|", "\\|") + "|"
    if symbol.package is None:
        if symbol in labels:
            return f"#{labels[symbol]}#"
        labels[symbol] = len(labels) + 1
        return f"#{labels[symbol]}=#:{name}"
    if symbol.is_keyword:
        return ":" + name
    if symbol.package is COMMON_LISP or symbol.package is REGISTRY.cl_user:
        return name
    return f"{symbol.package.name}::{name}"


# ---------------------------------------------------------------------------------------- walker

CORE_OPERATORS = set(
    "QUOTE FUNCTION IF PROGN LET LET* SETQ FLET LABELS MACROLET SYMBOL-MACROLET BLOCK "
    "RETURN-FROM TAGBODY GO CATCH THROW UNWIND-PROTECT MULTIPLE-VALUE-CALL MULTIPLE-VALUE-PROG1 "
    "THE LOCALLY EVAL-WHEN PROGV LOAD-TIME-VALUE LAMBDA HANDLER-BIND DESTRUCTURING-BIND DEFUN "
    "DEFMACRO DEFVAR DEFPARAMETER DEFCONSTANT DEFINE-CONDITION DEFCLASS DEFGENERIC DEFMETHOD "
    "DEFSTRUCT DEFTYPE DECLAIM IN-PACKAGE DEFPACKAGE DECLARE".split()
    # macros of the machine's Lisp prelude, which SBCL has as standard macros
    + ["RESTART-CASE"])

ExtraMacro = Callable[[Cons, "ExpansionEnvironment"], object]


class ExpansionEnvironment:
    """A MacroEnvironment that knows the standard macros, test-local macros and the symbol macros
    of the SYMBOL-MACROLETs the walker is inside."""

    def __init__(self, extra_macros: dict[Symbol, ExtraMacro] | None = None):
        self.extra_macros = extra_macros or {}
        self.symbol_macros: list[dict[Symbol, object]] = []
        self.counter = 0

    def gensym(self, prefix: str = "G") -> Symbol:
        self.counter += 1
        return Symbol(f"{prefix}{self.counter}")

    def setf_expansion(self, place: object) -> object:
        return None

    def macroexpand_1(self, form: object) -> tuple[object, bool]:
        if isinstance(form, Symbol):
            for scope in reversed(self.symbol_macros):
                if form in scope:
                    expansion = scope[form]
                    return (form, False) if expansion is None else (expansion, True)
            return form, False
        if isinstance(form, Cons) and isinstance(form.car, Symbol):
            transformer = self.extra_macros.get(form.car) or STANDARD_MACROS.get(form.car)
            if transformer is not None:
                return transformer(form, self), True
        return form, False


class Walker:
    """Expands every standard macro in a form, walking the core special forms."""

    def __init__(self, env: ExpansionEnvironment):
        self.env = env
        self.called: set[Symbol] = set()

    def walk(self, form: object) -> object:
        if not isinstance(form, Cons):
            return form
        head = form.car
        if isinstance(head, Cons):
            return Cons(self.walk_lambda(head), self.walk_each(form.cdr), form.pos, form.car_pos)
        expansion, expanded = self.env.macroexpand_1(form)
        if expanded:
            return self.walk(expansion)
        special = _SPECIAL.get(head.name) if head.package is COMMON_LISP else None
        if special is not None:
            return special(self, form)
        self.called.add(head)
        return Cons(head, self.walk_each(form.cdr), form.pos, form.car_pos)

    def walk_each(self, forms: object) -> object:
        if not isinstance(forms, Cons):
            return forms
        return Cons(self.walk(forms.car), self.walk_each(forms.cdr), forms.pos, forms.car_pos)

    def walk_body(self, body: object) -> object:
        """A body: leading declarations (and docstrings) stay, the forms are walked."""
        if isinstance(body, Cons) and (_is_declaration(body.car) or isinstance(body.car, str)):
            return Cons(body.car, self.walk_body(body.cdr), body.pos, body.car_pos)
        return self.walk_each(body)

    def keep(self, form: Cons, count: int, rest: Callable[[object], object]) -> object:
        """`form` with its first `count` elements kept and `rest` applied to the others."""
        if count == 0:
            return rest(form)
        return Cons(form.car, self.keep(form.cdr, count - 1, rest), form.pos, form.car_pos)

    def walk_lambda(self, lambda_form: Cons) -> object:
        return self.keep(lambda_form, 2, self.walk_body)

    def walk_function(self, form: Cons) -> object:
        target = form.cdr.car
        if isinstance(target, Cons) and target.car is cl_symbol("LAMBDA"):
            return self.keep(form, 1, lambda rest: Cons(self.walk_lambda(target), NIL))
        return form

    def walk_setq(self, form: Cons) -> object:
        items = iter_items(form.cdr)
        walked = [item if index % 2 == 0 else self.walk(item) for index, item in enumerate(items)]
        return _rebuild(form, [form.car, *walked])

    def walk_let(self, form: Cons) -> object:
        bindings = [binding if not isinstance(binding, Cons)
                    else _rebuild(binding, [binding.car, *map(self.walk, iter_items(binding.cdr))])
                    for binding in iter_items(form.cdr.car)]
        names = [binding.car if isinstance(binding, Cons) else binding for binding in bindings]
        with self.shadowing(names):
            body = self.walk_body(form.cdr.cdr)
        return Cons(form.car, Cons(_rebuild(form.cdr.car, bindings), body), form.pos,
                    form.car_pos)

    def walk_flet(self, form: Cons) -> object:
        definitions = [self.keep(definition, 2, self.walk_body)
                       for definition in iter_items(form.cdr.car)]
        return Cons(form.car, Cons(_rebuild(form.cdr.car, definitions),
                                   self.walk_body(form.cdr.cdr)), form.pos, form.car_pos)

    def walk_symbol_macrolet(self, form: Cons) -> object:
        scope = {binding.car: binding.cdr.car for binding in iter_items(form.cdr.car)}
        self.env.symbol_macros.append(scope)
        try:
            return self.keep(form, 2, self.walk_body)
        finally:
            self.env.symbol_macros.pop()

    def walk_tagbody(self, form: Cons) -> object:
        statements = [self.walk(item) if isinstance(item, Cons) else item
                      for item in iter_items(form.cdr)]
        return _rebuild(form, [form.car, *statements])

    def walk_handler_bind(self, form: Cons) -> object:
        handlers = [_rebuild(handler, [handler.car, *map(self.walk, iter_items(handler.cdr))])
                    for handler in iter_items(form.cdr.car)]
        return Cons(form.car, Cons(_rebuild(form.cdr.car, handlers), self.walk_body(form.cdr.cdr)),
                    form.pos, form.car_pos)

    def walk_defmethod(self, form: Cons) -> object:
        count = 2
        while not (isinstance(iter_items(form)[count], Cons) or iter_items(form)[count] is NIL):
            count += 1
        return self.keep(form, count + 1, self.walk_body)

    def shadowing(self, names: list[object]):
        return _Shadow(self.env, names)


class _Shadow:
    """Within a LET, its variables are not the symbol macros of an enclosing SYMBOL-MACROLET."""

    def __init__(self, env: ExpansionEnvironment, names: list[object]):
        self.env, self.names = env, names

    def __enter__(self) -> None:
        self.env.symbol_macros.append(dict.fromkeys(self.names))

    def __exit__(self, *exc: object) -> None:
        self.env.symbol_macros.pop()


def _rebuild(original: Cons, items: list[object]) -> object:
    result: object = NIL
    for item in reversed(items):
        result = Cons(item, result, original.pos, item.pos if isinstance(item, Cons) else None)
    return result


def _is_declaration(value: object) -> bool:
    return isinstance(value, Cons) and value.car is cl_symbol("DECLARE")


def _walk_arguments_after(count: int) -> Callable[[Walker, Cons], object]:
    return lambda walker, form: walker.keep(form, count, walker.walk_each)


def _walk_body_after(count: int) -> Callable[[Walker, Cons], object]:
    return lambda walker, form: walker.keep(form, count, walker.walk_body)


def _unwalked(walker: Walker, form: Cons) -> object:
    return form


def _no_macrolet(walker: Walker, form: Cons) -> object:
    raise NotImplementedError("the test walker does not expand inside MACROLET")


_SPECIAL: dict[str, Callable[[Walker, Cons], object]] = {
    **{name: _unwalked for name in (
        "QUOTE GO DECLARE DEFCLASS DEFSTRUCT DEFINE-CONDITION DEFTYPE DECLAIM IN-PACKAGE "
        "DEFPACKAGE DEFGENERIC").split()},
    **{name: _walk_arguments_after(1) for name in (
        "IF PROGN MULTIPLE-VALUE-CALL MULTIPLE-VALUE-PROG1 UNWIND-PROTECT CATCH THROW PROGV "
        "LOAD-TIME-VALUE").split()},
    **{name: _walk_arguments_after(2) for name in "BLOCK RETURN-FROM THE EVAL-WHEN".split()},
    "LOCALLY": _walk_body_after(1),
    "DEFUN": _walk_body_after(3), "DEFMACRO": _walk_body_after(3),
    "DESTRUCTURING-BIND": lambda walker, form: walker.keep(
        form, 2, lambda rest: Cons(walker.walk(rest.car), walker.walk_body(rest.cdr))),
    **{name: _walk_arguments_after(2) for name in "DEFVAR DEFPARAMETER DEFCONSTANT".split()},
    "FUNCTION": Walker.walk_function, "SETQ": Walker.walk_setq,
    "LET": Walker.walk_let, "LET*": Walker.walk_let,
    "FLET": Walker.walk_flet, "LABELS": Walker.walk_flet,
    "SYMBOL-MACROLET": Walker.walk_symbol_macrolet, "MACROLET": _no_macrolet,
    "TAGBODY": Walker.walk_tagbody, "HANDLER-BIND": Walker.walk_handler_bind,
    "DEFMETHOD": Walker.walk_defmethod,
}


def expand_all(form: object, env: ExpansionEnvironment | None = None) -> tuple[object, set[Symbol]]:
    """`form` with every standard macro expanded, and the operators it calls as functions."""
    walker = Walker(env or ExpansionEnvironment())
    return walker.walk(form), walker.called


# ---------------------------------------------------------------------------------- differential


@dataclass(frozen=True)
class Case:
    """Lisp code using a macro. Its expansion must give what SBCL gives for `reference` (default:
    the code itself; another reference only where the expansion deliberately differs from CL)."""

    name: str
    code: str
    reference: str | None = None


@dataclass
class Outcome:
    """What one run printed: its result (values or normalised error) and its output."""

    result: str
    output: str

    def describe(self) -> str:
        return self.result + (f" [output {self.output}]" if self.output != '""' else "")


@dataclass
class SbclRun:
    """The outcomes of one SBCL run: {case: (reference, expansion)}, and the COMMON-LISP macros
    the expansions still call (there should be none but core forms)."""

    outcomes: dict[str, tuple[Outcome, Outcome]]
    leftover_macros: list[str]


@dataclass
class DifferentialSuite:
    """The cases of one test module, run in one SBCL process."""

    topic: str
    cases: list[Case]
    extra_macros: dict[Symbol, ExtraMacro] = field(default_factory=dict)

    def __post_init__(self) -> None:
        names = [case.name for case in self.cases]
        duplicates = {name for name in names if names.count(name) > 1}
        assert not duplicates, f"duplicate case names: {duplicates}"

    def expansion(self, case: Case) -> tuple[str, set[Symbol]]:
        """The printed expansion of the case's code, and the operators it calls."""
        env = ExpansionEnvironment(self.extra_macros)
        texts, called = [], set()
        for form in read_forms(case.code):
            expanded, operators = expand_all(form, env)
            texts.append(print_form(expanded))
            called |= operators
        return "\n".join(texts), called

    def run_sbcl(self) -> SbclRun:
        """Runs every case's reference and expansion in one SBCL."""
        calls, called = [], set()
        for case in self.cases:
            expansion, operators = self.expansion(case)
            called |= operators
            calls.append(f"(sfi-expander-test:run-case {_lisp_string(case.name + '/reference')} "
                         f"{_lisp_string(case.reference or case.code)})")
            calls.append(f"(sfi-expander-test:run-case {_lisp_string(case.name + '/expansion')} "
                         f"{_lisp_string(expansion)})")
        names = sorted(symbol.name for symbol in called if symbol.package is COMMON_LISP)
        calls.append("(sfi-expander-test:report-macros '(" + " ".join(
            _lisp_string(name) for name in names) + "))")
        outcomes, macros = _run_batch(calls)
        pairs = {case.name: (outcomes[case.name + "/reference"], outcomes[case.name + "/expansion"])
                 for case in self.cases}
        return SbclRun(pairs, [name for name in macros if name not in CORE_OPERATORS])

    def record(self, run: SbclRun) -> None:
        """Store SBCL's results and the expansions it verified in expected.json."""
        names = {f"{self.topic}/{case.name}" for case in self.cases}
        recorded = {name: entry for name, entry in load_expected().items()
                    if not name.startswith(f"{self.topic}/") or name in names}
        for case in self.cases:
            reference, expansion = run.outcomes[case.name]
            if reference == expansion:
                recorded[f"{self.topic}/{case.name}"] = {
                    "code": case.code, "result": reference.describe(),
                    "expansion": self.expansion(case)[0]}
        EXPECTED.write_text(json.dumps(dict(sorted(recorded.items())), indent=1) + "\n")

    def check_against_sbcl(self, case: Case, run: SbclRun) -> None:
        reference, expansion = run.outcomes[case.name]
        assert expansion == reference, (
            f"{case.name}: SBCL gives {reference.describe()} for the original but "
            f"{expansion.describe()} for the expansion\n{self.expansion(case)[0]}")
        recorded = load_expected().get(f"{self.topic}/{case.name}")
        if recorded is not None and recorded["code"] == case.code:
            assert recorded["result"] == reference.describe(), (
                f"{case.name}: expected.json is stale; re-record with {RECORD_VARIABLE}=1")

    def check_recorded(self, case: Case) -> None:
        recorded = load_expected().get(f"{self.topic}/{case.name}")
        assert recorded is not None and recorded["code"] == case.code, (
            f"{case.name}: no recorded expectation for this code; run the tests with sbcl and "
            f"{RECORD_VARIABLE}=1 to record it")
        assert self.expansion(case)[0] == recorded["expansion"], (
            f"{case.name}: the expansion differs from the one SBCL verified (result "
            f"{recorded['result']}); check it with sbcl and re-record with {RECORD_VARIABLE}=1")


    def sbcl_run(self) -> SbclRun:
        """The module's SBCL run (skipping without sbcl), recorded when asked to."""
        if shutil.which("sbcl") is None:
            pytest.skip("sbcl is not on PATH: the expansions are checked against the "
                        "SBCL-verified ones recorded in tests/data/expander/expected.json instead")
        run = self.run_sbcl()
        if os.environ.get(RECORD_VARIABLE) == "1":
            self.record(run)
        return run


def load_expected() -> dict[str, dict[str, str]]:
    return json.loads(EXPECTED.read_text()) if EXPECTED.exists() else {}


def _lisp_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


_RESULT = re.compile(r"^@@CASE ([^\n]*)\n(.*?)\n@@OUTPUT (.*?)\n@@END$", re.MULTILINE | re.DOTALL)


def _run_batch(calls: list[str]) -> tuple[dict[str, Outcome], list[str]]:
    """Runs the driver calls in one SBCL; the outcomes by run name and the reported macros."""
    with tempfile.TemporaryDirectory() as directory:
        script = Path(directory) / "batch.lisp"
        script.write_text("\n".join([
            f"(load {_lisp_string(str(DATA / 'sfi-impl.lisp'))})",
            f"(load {_lisp_string(str(DATA / 'driver.lisp'))})",
            *calls]) + "\n")
        completed = subprocess.run(["sbcl", "--script", str(script)], capture_output=True,
                                   text=True, timeout=600, check=False)
    outcomes = {match.group(1): Outcome(match.group(2), match.group(3))
                for match in _RESULT.finditer(completed.stdout)}
    macros = re.search(r"^@@MACROS(.*)$", completed.stdout, re.MULTILINE)
    if macros is None:
        raise RuntimeError(f"the SBCL driver failed:\n{completed.stdout[-2000:]}\n"
                           f"{completed.stderr[-2000:]}")
    return outcomes, macros.group(1).split()
