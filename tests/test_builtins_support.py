"""Shared machinery of the builtin tests (no tests here).

- a small reader for the literal data in case files (no dependency on the project's reader),
- a small evaluator for case forms: builtin calls, QUOTE, FUNCTION, LET* and TYPEP,
- a fake BuiltinContext with a dict heap,
- a converter from Lisp data to the JSON outcome format that tests/data/builtins/record.lisp
  prints from SBCL, so results are compared structurally and floats bit for bit,
- the runner that records or re-checks the expectations with SBCL.

Regenerate the recorded expectations with `python tests/test_builtins_support.py record`.
"""

from __future__ import annotations

import contextlib
import importlib.util
import json
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import types
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import cram_sfi.machine.builtins  # noqa: F401  (fills BUILTINS)
from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    Char,
    Complex,
    Cons,
    LispVector,
    Package,
    PackageRegistry,
    SingleFloat,
    Symbol,
    T,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.machine.builtins.hash_tables import HashTable
from cram_sfi.machine.builtins.predicates import builtin_typep
from cram_sfi.machine.builtins.registry import BUILTINS, LispError, Values

DATA = Path(__file__).parent / "data" / "builtins"
RECORDER = DATA / "record.lisp"
AREAS = ("numbers", "lists", "sequences", "strings", "symbols", "predicates", "hash_tables")
SBCL = shutil.which("sbcl")
needs_sbcl = "sbcl is not installed: the recorded SBCL expectations cannot be re-checked"


# --- reader -------------------------------------------------------------------------------------

TOKEN = re.compile(r"""\s+|;[^\n]*|(?P<open>\#\(|\()|(?P<close>\))|(?P<quote>')|(?P<function>\#')
                       |(?P<string>"(?:[^"\\]|\\.)*")|(?P<char>\#\\(?:.[A-Za-z0-9_]*))
                       |(?P<atom>[^\s()'";]+)""", re.VERBOSE | re.DOTALL)
CHAR_NAMES = {"SPACE": 32, "NEWLINE": 10, "TAB": 9, "RETURN": 13, "NUL": 0, "NULL": 0,
              "LINEFEED": 10, "PAGE": 12, "BACKSPACE": 8, "RUBOUT": 127}
INTEGER = re.compile(r"[+-]?\d+\.?")
RATIO = re.compile(r"[+-]?\d+/\d+")
FLOAT = re.compile(r"[+-]?(\d*\.\d+|\d+(\.\d*)?(?=[esfdl]))([esfdl][+-]?\d+)?", re.IGNORECASE)


class Reader:
    """Reads case forms, interning symbols in one package registry."""

    def __init__(self, registry: PackageRegistry):
        self.registry = registry

    def read(self, text: str) -> object:
        tokens = [match for match in TOKEN.finditer(text) if match.lastgroup]
        form, rest = self._form(tokens, 0)
        assert rest == len(tokens), f"trailing text in {text!r}"
        return form

    def _form(self, tokens: list[re.Match], index: int) -> tuple[object, int]:
        kind, text = tokens[index].lastgroup, tokens[index].group()
        if kind == "open":
            items, tail, index = self._items(tokens, index + 1)
            return (LispVector(items) if text == "#(" else lisp_list(items, tail)), index
        if kind in ("quote", "function"):
            inner, index = self._form(tokens, index + 1)
            head = COMMON_LISP.external["QUOTE" if kind == "quote" else "FUNCTION"]
            return lisp_list([head, inner]), index
        if kind == "string":
            return re.sub(r"\\(.)", r"\1", text[1:-1]), index + 1
        if kind == "char":
            name = text[2:]
            return Char(ord(name) if len(name) == 1 else CHAR_NAMES[name.upper()]), index + 1
        return self._atom(text), index + 1

    def _items(self, tokens: list[re.Match], index: int) -> tuple[list[object], object, int]:
        items: list[object] = []
        tail: object = NIL
        while tokens[index].lastgroup != "close":
            if tokens[index].group() == ".":
                tail, index = self._form(tokens, index + 1)
                continue
            item, index = self._form(tokens, index)
            items.append(item)
        return items, tail, index + 1

    def _atom(self, text: str) -> object:
        if INTEGER.fullmatch(text):
            return int(text.rstrip("."))
        if RATIO.fullmatch(text):
            value = Fraction(text)
            return value.numerator if value.denominator == 1 else value
        if FLOAT.fullmatch(text):
            marker = re.search("[esfdl]", text, re.IGNORECASE)
            double = marker is not None and marker.group().lower() in "dl"
            value = float(re.sub("[esfdl]", "e", text, flags=re.IGNORECASE))
            return value if double else SingleFloat(value)
        return self._symbol(text.upper())

    def _symbol(self, name: str) -> Symbol:
        if name.startswith("#:"):
            return Symbol(name[2:])
        if name.startswith(":"):
            return keyword(name[1:])
        if ":" in name:
            package_name, _, symbol_name = name.partition(":")
            return self.registry.find(package_name).intern(symbol_name.lstrip(":"))
        return self.registry.cl_user.intern(name)


# --- evaluator ----------------------------------------------------------------------------------

@dataclass
class FakeFunction:
    """What #'name evaluates to here: a function object naming its function."""

    lisp_function_name: Symbol


@dataclass
class FakeContext:
    """A BuiltinContext over a dict heap."""

    packages: PackageRegistry = field(default_factory=PackageRegistry)
    heap: dict[int, object] = field(default_factory=dict)
    output: list[str] = field(default_factory=list)
    gensym_counter: int = 0

    def heap_get(self, location: int) -> object:
        return self.heap[location]

    def heap_set(self, location: int, value: object) -> None:
        self.heap[location] = value

    def allocate(self, value: object) -> int:
        location = len(self.heap)
        self.heap[location] = value
        return location

    def write_output(self, text: str) -> None:
        self.output.append(text)

    def change_cons(self, cons: Cons, car: object, cdr: object) -> bool:
        return False  # conses are immutable, as when analysing

    def current_package(self) -> Package:
        return self.packages.cl_user

    def registry(self) -> PackageRegistry:
        return self.packages

    def gensym_counter_next(self) -> int:
        self.gensym_counter += 1
        return self.gensym_counter - 1


def builtin_name(symbol: Symbol) -> str:
    if symbol.package is COMMON_LISP:
        return symbol.name
    return f"{symbol.package.name}:{symbol.name}"


def _cl(name: str) -> Symbol:
    return COMMON_LISP.external[name]


class Evaluator:
    def __init__(self, context: FakeContext):
        self.context = context

    def evaluate(self, form: object, variables: dict[Symbol, object]) -> object:
        """The value(s) of `form`: a `Values` for a builtin returning several."""
        if isinstance(form, Symbol):
            if form.is_keyword or form is T or form is NIL:
                return form
            return variables[form]
        if not isinstance(form, Cons):
            return form
        head, arguments = form.car, list(iter_list(form.cdr))
        if head is _cl("QUOTE"):
            return arguments[0]
        if head is _cl("FUNCTION"):
            return FakeFunction(arguments[0])
        if head is _cl("LET*"):
            return self._let_star(arguments, dict(variables))
        values = [primary(self.evaluate(argument, variables)) for argument in arguments]
        if head is _cl("TYPEP"):
            answer = builtin_typep(values[0], values[1])
            assert answer is not None, f"builtin_typep cannot decide {values[1]!r}"
            return T if answer else NIL
        builtin = BUILTINS[builtin_name(head)]
        if builtin.context:
            return builtin.function(self.context, *values)
        return builtin.function(*values)

    def _let_star(self, arguments: list[object], variables: dict[Symbol, object]) -> object:
        for binding in iter_list(arguments[0]):
            name, value_form = list(iter_list(binding))
            variables[name] = primary(self.evaluate(value_form, variables))
        result: object = NIL
        for body_form in arguments[1:]:
            result = self.evaluate(body_form, variables)
        return result


def primary(result: object) -> object:
    if isinstance(result, Values):
        return result.items[0] if result.items else NIL
    return result


# --- outcomes -----------------------------------------------------------------------------------

def comparable(value: object) -> list:
    """Lisp data in record.lisp's JSON value format."""
    if type(value) is int:
        return ["integer", value]
    if type(value) is Fraction:
        return ["ratio", value.numerator, value.denominator]
    if type(value) is SingleFloat:
        return ["single-float", struct.unpack("<I", struct.pack("<f", value))[0]]
    if type(value) is float:
        return ["double-float", struct.unpack("<Q", struct.pack("<d", value))[0]]
    if type(value) is Complex:
        return ["complex", comparable(value.real), comparable(value.imag)]
    if type(value) is str:
        return ["string", value]
    if type(value) is Char:
        return ["character", value.code]
    if type(value) is Symbol:
        return ["symbol", value.package.name if value.package else None, value.name]
    if type(value) is Cons:
        return _comparable_list(value)
    if type(value) is LispVector:
        return ["vector", [comparable(item) for item in value.items]]
    if type(value) is Package:
        return ["package", value.name]
    if type(value) is HashTable:
        return ["hash-table", value.test.name]
    return ["unknown", repr(value)]


def _comparable_list(value: Cons) -> list:
    items = []
    while isinstance(value, Cons):
        items.append(comparable(value.car))
        value = value.cdr
    if value is NIL:
        return ["list", items]
    return ["dotted-list", items, comparable(value)]


@contextlib.contextmanager
def printer_for_type_errors():
    """registry.type_error needs cram_sfi.lisp.printer; stand in for it while it is missing."""
    if importlib.util.find_spec("cram_sfi.lisp.printer") is not None:
        yield
        return
    stub = types.ModuleType("cram_sfi.lisp.printer")
    stub.prin1_to_string = repr
    sys.modules["cram_sfi.lisp.printer"] = stub
    try:
        yield
    finally:
        del sys.modules["cram_sfi.lisp.printer"]


def python_outcome(form_text: str, context: FakeContext | None = None) -> list:
    """The outcome of a case form evaluated with the builtins."""
    context = context or FakeContext()
    form = Reader(context.packages).read(form_text)
    with printer_for_type_errors():
        try:
            result = Evaluator(context).evaluate(form, {})
        except LispError as error:
            return ["error", error.condition_type]
    items = result.items if isinstance(result, Values) else (result,)
    return ["values", [comparable(item) for item in items]]


def outcomes_agree(python: list, sbcl: list) -> bool:
    """Values must be equal; an error must be of a type the SBCL condition also has."""
    if python[0] == "error" and sbcl[0] == "error":
        return python[1] in sbcl[2]
    return python == sbcl


# --- recorded cases -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Case:
    form: str
    expected: list


def case_lines(area: str) -> list[str]:
    lines = (DATA / f"{area}.lisp").read_text(encoding="utf-8").splitlines()
    return [line for line in lines if line.strip() and not line.lstrip().startswith(";")]


def recorded_cases(area: str) -> list[Case]:
    path = DATA / f"{area}.json"
    records = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]
    return [Case(record["form"], record["outcome"]) for record in records]


def check_case(case: Case) -> None:
    actual = python_outcome(case.form)
    assert outcomes_agree(actual, case.expected), \
        f"{case.form}\n  cram-sfi: {actual}\n  SBCL:     {case.expected}"


def sbcl_outcomes(form_lines: list[str]) -> list[list]:
    """SBCL's outcome for each form line, in one SBCL run."""
    return [record["outcome"] for record in _run_recorder(form_lines)]


def _run_recorder(form_lines: list[str]) -> list[dict]:
    with tempfile.NamedTemporaryFile("w", suffix=".lisp", encoding="utf-8",
                                     delete=False) as cases:
        cases.write("\n".join(form_lines) + "\n")
    try:
        completed = subprocess.run([SBCL, "--script", str(RECORDER), cases.name],
                                   capture_output=True, text=True, encoding="utf-8",
                                   check=True, timeout=300)
    finally:
        Path(cases.name).unlink()
    records = [json.loads(line) for line in completed.stdout.splitlines()]
    assert len(records) == len(form_lines), completed.stderr
    return records


def record_all() -> None:
    for area in AREAS:
        records = _run_recorder(case_lines(area))
        text = "".join(json.dumps(record, ensure_ascii=False) + "\n" for record in records)
        (DATA / f"{area}.json").write_text(text, encoding="utf-8")
        print(f"{area}: {len(records)} cases recorded")


if __name__ == "__main__" and sys.argv[1:] == ["record"]:
    record_all()
