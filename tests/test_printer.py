"""The printer against SBCL 2.2.9: recorded cases, a re-check of the records, properties.

Every case in tests/data/printer/printer_cases.json holds the Lisp source of an object and what
SBCL's PRIN1-TO-STRING and PRINC-TO-STRING return for it (*package* is CL-USER, using only
COMMON-LISP, unless the case names another package). Re-record after editing the sources with
`python tests/test_printer.py --record` (needs sbcl).

The objects are built from their source by a small reader local to these tests (the project's
reader is tested on its own and must not be trusted here).
"""

from __future__ import annotations

import json
import math
import re
import shutil
import struct
import subprocess
import sys
import tempfile
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cram_sfi.lisp.data import (
    KEYWORD,
    NIL,
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Char,
    Cons,
    LispVector,
    PackageRegistry,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    lisp_list,
    list_items,
)
from cram_sfi.lisp.printer import prin1_to_string, princ_to_string, write_to_string
from cram_sfi.machine.builtins.registry import BUILTINS, LispError

DATA = Path(__file__).parent / "data" / "printer"
PRINTER_CASES = DATA / "printer_cases.json"
SBCL = shutil.which("sbcl")
needs_sbcl = pytest.mark.skipif(SBCL is None, reason="sbcl is not installed: cannot ask SBCL")


# --- the packages every case can use, in Python and in SBCL ---------------------------------

SBCL_PRELUDE = """
(setf sb-ext:*evaluator-mode* :interpret)  ; the cases are many small forms: do not compile them
(unuse-package (remove (find-package "COMMON-LISP") (package-use-list "COMMON-LISP-USER"))
               "COMMON-LISP-USER")
(defpackage "FOO" (:use) (:export "EXT" "SHARED"))
(defpackage "BAR" (:use "FOO"))
(defpackage "lower-pkg" (:use) (:export "EXT"))
(setf *package* (find-package "COMMON-LISP-USER"))
(defun emit (string) (format t "~{~D~^ ~}~%" (map 'list #'char-code string)))
(defun emit-error () (format t "ERROR~%"))
"""


def make_registry() -> PackageRegistry:
    """A registry with the packages SBCL_PRELUDE defines."""
    registry = PackageRegistry()
    foo = registry.define("FOO")
    for name in ("EXT", "SHARED"):
        foo.export(foo.intern(name))
    registry.define("BAR").use_list.append(foo)
    lower = registry.define("lower-pkg")
    lower.export(lower.intern("EXT"))
    return registry


# --- a small reader for the cases' sources --------------------------------------------------

_CHAR_NAMES = {"SPACE": 32, "NEWLINE": 10, "TAB": 9, "NUL": 0, "RUBOUT": 127, "PAGE": 12,
               "RETURN": 13, "BACKSPACE": 8, "LINEFEED": 10, "BEL": 7, "ESC": 27}
_DELIMITERS = set(" \t\n\r\f()'\";`,")
_INTEGER = re.compile(r"[+-]?\d+\.?")
_RATIO = re.compile(r"[+-]?\d+/\d+")
_FLOAT = re.compile(r"[+-]?(\d*\.\d+|\d+\.?\d*)([esfdlESFDL][+-]?\d+)?")


class _Reader:
    def __init__(self, text: str, registry: PackageRegistry):
        self.text = text
        self.index = 0
        self.registry = registry

    def read(self) -> object:
        self.skip_whitespace()
        ch = self.text[self.index]
        self.index += 1
        if ch == "(":
            return self.read_list(")")
        if ch in "'`,":
            return self.read_quote(ch)
        if ch == '"':
            return self.read_string()
        if ch == "#":
            return self.read_dispatch()
        self.index -= 1
        return self.read_token()

    def skip_whitespace(self) -> None:
        while self.text[self.index] in " \t\n\r\f":
            self.index += 1

    def read_list(self, close: str) -> object:
        items: list[object] = []
        tail: object = NIL
        while True:
            self.skip_whitespace()
            if self.text[self.index] == close:
                self.index += 1
                return lisp_list(items, tail)
            if self.text.startswith(". ", self.index):
                self.index += 1
                tail = self.read()
                continue
            items.append(self.read())

    def read_quote(self, ch: str) -> object:
        if ch == "," and self.text[self.index] == "@":
            self.index += 1
            return lisp_list([UNQUOTE_SPLICING, self.read()])
        marker = {"'": cl_symbol("QUOTE"), "`": QUASIQUOTE, ",": UNQUOTE}[ch]
        return lisp_list([marker, self.read()])

    def read_string(self) -> str:
        chars = []
        while (ch := self.text[self.index]) != '"':
            if ch == "\\":
                self.index += 1
                ch = self.text[self.index]
            chars.append(ch)
            self.index += 1
        self.index += 1
        return "".join(chars)

    def read_dispatch(self) -> object:
        ch = self.text[self.index]
        self.index += 1
        if ch == "'":
            return lisp_list([cl_symbol("FUNCTION"), self.read()])
        if ch == "(":
            return LispVector(list_items(self.read_list(")")))
        if ch == "\\":
            return self.read_char()
        if ch == ":":
            return Symbol(self.read_token_text()[0], None)
        if ch == ".":
            return self.read_eval()
        raise ValueError(f"unsupported #{ch} in {self.text!r}")

    def read_char(self) -> Char:
        start = self.index
        self.index += 1
        while self.index < len(self.text) and self.text[self.index] not in _DELIMITERS:
            self.index += 1
        token = self.text[start:self.index]
        return Char(ord(token) if len(token) == 1 else _CHAR_NAMES[token.upper()])

    def read_eval(self) -> object:
        """The few #. forms the cases use to write floats and characters exactly."""
        form = self.read()
        if isinstance(form, Symbol):
            kind, _, rest = form.name.partition("-FLOAT-")
            value = -math.inf if rest.startswith("NEGATIVE") else math.inf
            return SingleFloat(value) if kind == "SINGLE" else value
        operator, *args = list(form)
        if operator.name == "CODE-CHAR":
            return Char(args[0])
        if operator.name == "MAKE-SINGLE-FLOAT":
            return SingleFloat(struct.unpack("<f", struct.pack("<i", args[0]))[0])
        if operator.name == "MAKE-DOUBLE-FLOAT":
            return struct.unpack("<d", struct.pack("<Ii", args[1], args[0]))[0]
        raise ValueError(f"unsupported #. form in {self.text!r}")

    def read_token(self) -> object:
        text, escaped, markers = self.read_token_text()
        if not escaped and not markers:
            number = _number(text)
            if number is not None:
                return number
        return self.symbol(text, markers)

    def read_token_text(self) -> tuple[str, bool, list[int]]:
        """A token's characters (unescaped ones upcased), whether any were escaped, and the
        positions of unescaped package markers."""
        chars: list[str] = []
        markers: list[int] = []
        escaped = False
        in_bars = False
        while self.index < len(self.text):
            ch = self.text[self.index]
            if not in_bars and ch in _DELIMITERS:
                break
            self.index += 1
            if ch == "|":
                in_bars, escaped = not in_bars, True
            elif ch == "\\":
                chars.append(self.text[self.index])
                self.index += 1
                escaped = True
            elif in_bars:
                chars.append(ch)
            elif ch == ":":
                markers.append(len(chars))
            else:
                upper = ch.upper()
                chars.append(upper if len(upper) == 1 else ch)
        return "".join(chars), escaped, markers

    def symbol(self, text: str, markers: list[int]) -> Symbol:
        if not markers:
            return self.registry.cl_user.intern(text)
        if markers[0] == 0:
            return KEYWORD.intern(text)
        package = self.registry.find(text[:markers[0]])
        name = text[markers[0]:]
        if package is None:  # SB-EXT:... and the like, only meaningful inside #.
            return Symbol(name, None)
        if len(markers) == 1:
            return package.external[name]
        return package.intern(name)


def _number(text: str) -> object:
    if _INTEGER.fullmatch(text):
        return int(text.rstrip("."))
    if _RATIO.fullmatch(text):
        value = Fraction(text)
        return value.numerator if value.denominator == 1 else value
    if _FLOAT.fullmatch(text) and text not in "+-.":
        mantissa, marker, exponent = re.fullmatch(r"(.*?)(?:([esfdlESFDL])(.*))?", text).groups()
        value = Fraction(mantissa) * Fraction(10) ** int(exponent or 0)
        sign = -1.0 if text.startswith("-") else 1.0  # keeps the sign of -0.0
        if marker and marker in "dDlL":
            return math.copysign(float(value), sign)
        return SingleFloat(math.copysign(_nearest_single(value), sign))
    return None


def _nearest_single(value: Fraction) -> SingleFloat:
    """The single-float nearest to `value`, ties to even (as SBCL's reader rounds)."""
    guess = SingleFloat(float(value))
    bits = struct.unpack("<i", struct.pack("<f", guess))[0]
    candidates = [struct.unpack("<f", struct.pack("<i", b))[0] for b in (bits - 1, bits, bits + 1)
                  if -2**31 <= b < 2**31]
    finite = [c for c in candidates if math.isfinite(c)]
    best = min(finite, key=lambda c: (abs(Fraction(c) - value),
                                      struct.unpack("<i", struct.pack("<f", c))[0] & 1))
    return SingleFloat(best)


def read_lisp(text: str, registry: PackageRegistry) -> object:
    return _Reader(text, registry).read()


# --- running SBCL ----------------------------------------------------------------------------


def sbcl_string(text: str) -> str:
    """A Lisp expression for the string `text` (immune to the script file's encoding)."""
    return "(map 'string #'code-char '(" + " ".join(str(ord(c)) for c in text) + "))"


def run_sbcl(body: str) -> list[str | None]:
    """Run SBCL_PRELUDE and `body` in one SBCL; the strings it EMITs (None for ERROR)."""
    with tempfile.NamedTemporaryFile("w", suffix=".lisp", delete=False) as script:
        script.write(SBCL_PRELUDE + body)
    try:
        output = subprocess.run([SBCL, "--script", script.name], capture_output=True,
                                text=True, check=True, timeout=600).stdout
    finally:
        Path(script.name).unlink()
    return [None if line == "ERROR" else "".join(chr(int(c)) for c in line.split())
            for line in output.splitlines()]


def sbcl_printer_outputs(cases: list[dict]) -> list[dict]:
    """What SBCL prints for each case: {"prin1": ..., "princ": ...}."""
    forms = []
    for case in cases:
        package = case.get("package", "COMMON-LISP-USER")
        forms.append(f"""(handler-case
  (let ((object (read-from-string {sbcl_string(case["source"])})))
    (let ((*package* (find-package {sbcl_string(package)})))
      (emit (prin1-to-string object))
      (emit (princ-to-string object))))
  (error () (emit-error) (emit-error)))""")
    lines = run_sbcl("\n".join(forms))
    return [{"prin1": prin1, "princ": princ} for prin1, princ in zip(lines[0::2], lines[1::2],
                                                                    strict=True)]


def load_cases(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))


def record(path: Path, outputs: callable) -> None:
    """Re-record the expectations of the cases in `path` by asking SBCL."""
    cases = load_cases(path)
    for case, output in zip(cases, outputs(cases), strict=True):
        case.update(output)
    path.write_text(json.dumps(cases, indent=1) + "\n", encoding="utf-8")


# --- recorded cases --------------------------------------------------------------------------

CASES = load_cases(PRINTER_CASES)
REGISTRY = make_registry()


def _case_id(case: dict) -> str:
    return case["source"][:60]


def _printed(case: dict) -> tuple[str, str]:
    obj = read_lisp(case["source"], REGISTRY)
    package = REGISTRY.find(case.get("package", "COMMON-LISP-USER"))
    return prin1_to_string(obj, package), princ_to_string(obj, package)


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_prin1_matches_sbcl(case):
    assert _printed(case)[0] == case["prin1"]


@pytest.mark.parametrize("case", CASES, ids=_case_id)
def test_princ_matches_sbcl(case):
    assert _printed(case)[1] == case["princ"]


@needs_sbcl
def test_recorded_printer_cases_are_still_what_sbcl_prints():
    outputs = sbcl_printer_outputs(CASES)
    recorded = [{"prin1": case["prin1"], "princ": case["princ"]} for case in CASES]
    assert outputs == recorded


# --- behaviour that needs no SBCL ------------------------------------------------------------


def test_default_package_is_a_cl_user_using_only_common_lisp():
    registry = PackageRegistry()
    assert prin1_to_string(registry.cl_user.intern("X")) == "X"
    assert prin1_to_string(cl_symbol("CAR")) == "CAR"
    assert prin1_to_string(REGISTRY.find("FOO").intern("INT")) == "FOO::INT"


def test_symbol_of_current_package_prints_without_prefix():
    registry = PackageRegistry()
    assert prin1_to_string(registry.cl_user.intern("X"), registry.cl_user) == "X"


def test_objects_with_lisp_print_choose_their_text():
    class Closure:
        def lisp_print(self, escape: bool) -> str:
            return "#<FUNCTION (LAMBDA (X))>" if escape else "closure"

    assert prin1_to_string(lisp_list([1, Closure()])) == "(1 #<FUNCTION (LAMBDA (X))>)"
    assert princ_to_string(Closure()) == "closure"


def test_deeply_nested_car_chain_prints_without_recursion_limit():
    nested: object = NIL
    for _ in range(5000):
        nested = Cons(nested, NIL)
    assert prin1_to_string(nested) == "(" * 5000 + "NIL" + ")" * 5000


def test_deeply_nested_quote_chain_prints_without_recursion_limit():
    nested: object = 1
    for _ in range(5000):
        nested = lisp_list([cl_symbol("QUOTE"), nested])
    assert prin1_to_string(nested) == "'" * 5000 + "1"


def test_long_list_prints_without_recursion_limit():
    text = prin1_to_string(lisp_list(range(20000)))
    assert text.startswith("(0 1 2") and text.endswith("19999)")


def test_write_to_string_breaks_lines_relative_to_the_start_column():
    items = lisp_list(range(25))
    assert "\n" not in write_to_string(items, escape=True, column=0)
    assert "\n" in write_to_string(items, escape=True, column=60)


def test_print_base_applies_to_integers_and_ratios():
    items = lisp_list([255, Fraction(1, 16)])
    assert write_to_string(items, escape=False, base=16) == "(FF 1/10)"


def test_huge_integers_print_all_their_digits():
    assert prin1_to_string(10 ** 10000) == "1" + "0" * 10000


# --- the printing builtins ---------------------------------------------------------------------


class OutputContext:
    """The part of the machine the printing builtins use; it knows its output's column."""

    def __init__(self, registry: PackageRegistry = REGISTRY) -> None:
        self.written = ""
        self.package = registry.cl_user

    def write_output(self, text: str) -> None:
        self.written += text

    def output_column(self) -> int:
        return len(self.written) - self.written.rfind("\n") - 1

    def current_package(self):
        return self.package

    def heap_get(self, location: int) -> object:
        raise AssertionError("nothing printed here lives in the heap")


def _call(name: str, ctx: OutputContext, *args: object) -> object:
    return BUILTINS[name].function(ctx, *args)


def test_printing_builtins_are_registered_with_a_context():
    names = ["PRIN1-TO-STRING", "PRINC-TO-STRING", "WRITE-TO-STRING", "PRINT", "PRIN1", "PRINC",
             "TERPRI", "FRESH-LINE", "WRITE-STRING", "WRITE-LINE"]
    assert all(BUILTINS[name].context for name in names)


def test_print_writes_a_newline_the_object_and_a_space():
    ctx = OutputContext()
    assert _call("PRINT", ctx, "a") == "a"
    assert ctx.written == '\n"a" '


def test_prin1_and_princ_write_the_object_and_return_it():
    ctx = OutputContext()
    symbol = REGISTRY.cl_user.intern("X")
    assert _call("PRIN1", ctx, "s") == "s" and _call("PRINC", ctx, "s", T) == "s"
    assert _call("PRIN1", ctx, symbol, NIL) is symbol
    assert ctx.written == '"s"sX'


def test_prin1_breaks_long_lists_relative_to_the_output_column():
    ctx = OutputContext()
    ctx.write_output("x" * 70)
    _call("PRIN1", ctx, lisp_list(range(10)))
    indent = "\n" + " " * 71
    assert ctx.written == "x" * 70 + "(0 1 2 3" + indent + "4 5 6 7" + indent + "8 9)"


def test_terpri_writes_a_newline_and_returns_nil():
    ctx = OutputContext()
    assert _call("TERPRI", ctx) is NIL
    assert ctx.written == "\n"


def test_fresh_line_writes_a_newline_only_inside_a_line():
    ctx = OutputContext()
    assert _call("FRESH-LINE", ctx) is NIL
    ctx.write_output("text")
    assert _call("FRESH-LINE", ctx) is T
    assert ctx.written == "text\n"


def test_write_string_and_write_line_honour_start_and_end():
    ctx = OutputContext()
    start, end = KEYWORD.intern("START"), KEYWORD.intern("END")
    assert _call("WRITE-STRING", ctx, "hello", NIL, start, 1, end, 3) == "hello"
    _call("WRITE-LINE", ctx, "world", T)
    assert ctx.written == "elworld\n"


def test_write_string_with_bad_bounds_is_a_type_error():
    with pytest.raises(LispError) as caught:
        _call("WRITE-STRING", OutputContext(), "abc", NIL, KEYWORD.intern("END"), 9)
    assert caught.value.condition_type == "TYPE-ERROR"


def test_a_stream_other_than_t_or_nil_is_a_type_error():
    with pytest.raises(LispError) as caught:
        _call("PRINC", OutputContext(), 1, 5)
    assert caught.value.condition_type == "TYPE-ERROR"


def test_to_string_builtins_print_relative_to_the_current_package():
    ctx = OutputContext()
    ctx.package = REGISTRY.find("FOO")
    ext = REGISTRY.find("FOO").external["EXT"]
    assert _call("PRIN1-TO-STRING", ctx, ext) == "EXT"
    assert _call("PRIN1-TO-STRING", OutputContext(), ext) == "FOO:EXT"
    assert _call("PRINC-TO-STRING", OutputContext(), ext) == "EXT"
    assert _call("WRITE-TO-STRING", OutputContext(), "s", KEYWORD.intern("PRETTY"), NIL) == '"s"'


# --- properties, checked against SBCL in one batch per example -------------------------------

# An example is a whole batch of objects, so examples are big and slow by design.
BATCH_HEALTH_CHECKS = [HealthCheck.too_slow, HealthCheck.large_base_example,
                        HealthCheck.data_too_large]

_NAME_CHARS = st.sampled_from("ABCXYZabc019+-.*/:|\\ ()#'\"_^=<>é")
_symbols = st.builds(lambda name, package: REGISTRY.find(package).intern(name),
                     st.text(_NAME_CHARS, max_size=6),
                     st.sampled_from(["COMMON-LISP-USER", "FOO", "KEYWORD"]))
_atoms = st.one_of(st.integers(-10**30, 10**30), st.text(max_size=8), _symbols,
                   st.builds(Char, st.integers(0, 0x2FFF)))
_trees = st.recursive(_atoms, lambda items: st.lists(items, max_size=6).map(lisp_list),
                      max_leaves=30)


def _sbcl_constructor(obj: object) -> str:
    """A Lisp expression that builds `obj` without going through any printer."""
    if isinstance(obj, Cons):
        return "(list " + " ".join(_sbcl_constructor(item) for item in obj) + ")"
    if isinstance(obj, Symbol):
        return f"(intern {sbcl_string(obj.name)} {sbcl_string(obj.package.name)})"
    if isinstance(obj, str):
        return sbcl_string(obj)
    if isinstance(obj, Char):
        return f"(code-char {obj.code})"
    return "nil" if obj is NIL else str(obj)


def _sbcl_prints_and_reads_back(objects: list[object]) -> list[tuple[str, str]]:
    forms = [f"""(let ((object {_sbcl_constructor(obj)}))
  (emit (prin1-to-string object))
  (emit (if (equal (read-from-string (prin1-to-string object)) object) "T" "NIL")))"""
             for obj in objects]
    lines = run_sbcl("\n".join(forms))
    return list(zip(lines[0::2], lines[1::2], strict=True))


@needs_sbcl
@settings(max_examples=4, deadline=None, suppress_health_check=BATCH_HEALTH_CHECKS)
@given(st.lists(_trees, min_size=40, max_size=40))
def test_prin1_of_random_trees_is_sbcls_and_reads_back_equal(trees):
    results = _sbcl_prints_and_reads_back(trees)
    assert [prin1_to_string(tree, REGISTRY.cl_user) for tree in trees] == [
        printed for printed, _ in results]
    assert all(read_back == "T" for _, read_back in results)


def _sbcl_float_prints(floats: list[tuple[bool, int]]) -> list[str]:
    forms = []
    for single, bits in floats:
        if single:
            maker = f"(sb-kernel:make-single-float {bits})"
        else:
            maker = f"(sb-kernel:make-double-float {bits >> 32} {bits & 0xFFFFFFFF})"
        forms.append(f"(emit (prin1-to-string {maker}))")
    return run_sbcl("\n".join(forms))


def float_from_bits(single: bool, bits: int) -> float:
    if single:
        return SingleFloat(struct.unpack("<f", struct.pack("<i", bits))[0])
    return struct.unpack("<d", struct.pack("<q", bits))[0]


def _signed(bits: int, width: int) -> int:
    return bits - (1 << width) if bits >> (width - 1) else bits


def float_bits(single: bool) -> st.SearchStrategy[tuple[bool, int]]:
    """Bit patterns of finite floats, subnormals among them, either sign."""
    width, fraction_bits = (32, 23) if single else (64, 52)
    exponent_limit = (1 << (width - fraction_bits - 1)) - 1
    exponents = st.one_of(st.integers(0, exponent_limit - 1), st.just(0))
    return st.builds(
        lambda sign, exponent, fraction: (single, _signed(
            sign << (width - 1) | exponent << fraction_bits | fraction, width)),
        st.integers(0, 1), exponents, st.integers(0, (1 << fraction_bits) - 1))


@needs_sbcl
@settings(max_examples=4, deadline=None, suppress_health_check=BATCH_HEALTH_CHECKS)
@given(st.lists(st.one_of(float_bits(True), float_bits(False)), min_size=300, max_size=300))
def test_random_floats_print_as_sbcl_prints_them(floats):
    expected = _sbcl_float_prints(floats)
    assert [prin1_to_string(float_from_bits(*f)) for f in floats] == expected


if __name__ == "__main__" and sys.argv[1:] == ["--record"]:
    record(PRINTER_CASES, sbcl_printer_outputs)
