"""`cram-sfi inventory`: what loading found, per file. One report; text and JSON are views of it."""

from __future__ import annotations

import json
import math
import re
from decimal import Decimal
from fractions import Fraction

from cram_sfi.diagnostics import Diagnostic
from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    QUASIQUOTE,
    SFI_IMPL,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Char,
    Cons,
    LispVector,
    Package,
    SingleFloat,
    Symbol,
    cl_symbol,
)
from cram_sfi.loader.model import Definition, LoadResult
from cram_sfi.reader.reader import CHARACTER_NAMES

# Kinds in the order the summary counts them: (singular, plural).
_KINDS = {
    "package": ("package", "packages"), "plan": ("plan", "plans"),
    "function": ("function", "functions"), "macro": ("macro", "macros"),
    "condition": ("condition", "conditions"), "class": ("class", "classes"),
    "generic": ("generic function", "generic functions"), "method": ("method", "methods"),
    "variable": ("variable", "variables"), "constant": ("constant", "constants"),
    "fact-group": ("fact group", "fact groups"), "other": ("other form", "other forms"),
}


def inventory_report(result: LoadResult) -> dict:
    """The canonical inventory: JSON-ready data, deterministic for the same input."""
    by_file: dict[str, list[dict]] = {source.path: [] for source in result.files}
    for definition in result.definitions:
        by_file[definition.file].append(_entry(definition))
    defined = {definition.name.name for definition in result.definitions
               if definition.kind == "package"}
    return {
        "files": [{"path": path, "definitions": entries} for path, entries in by_file.items()],
        "undefined_packages": sorted(
            package.name for package in result.registry.all()
            if package.name not in defined and not _standard(package, result)),
        "summary": _summary(result),
        "diagnostics": [_diagnostic_entry(diagnostic) for diagnostic in result.diagnostics],
    }


def _standard(package: Package, result: LoadResult) -> bool:
    return package in (COMMON_LISP, KEYWORD, SFI_IMPL, result.registry.cl_user)


def _summary(result: LoadResult) -> dict:
    counts = {kind: 0 for kind in _KINDS}
    rules = 0
    for definition in result.definitions:
        counts[definition.kind] += 1
        rules += len(definition.details.get("rules", ()))
    top_level = sum(1 for definition in result.definitions
                    if definition.details.get("top_level"))
    errors = sum(1 for diagnostic in result.diagnostics if diagnostic.severity == "error")
    return {"files": len(result.files), "definitions": counts, "top_level_plans": top_level,
            "rules": rules, "errors": errors,
            "warnings": sum(1 for d in result.diagnostics if d.severity == "warning")}


def _entry(definition: Definition) -> dict:
    details = definition.details
    package = details["package"]
    entry: dict = {"kind": definition.kind, "name": _name(definition),
                   "line": definition.span.line, "column": definition.span.column}
    if "lambda_list" in details:
        entry["lambda_list"] = render_form(details["lambda_list"], package)
    if details.get("docstring"):
        entry["docstring"] = details["docstring"]
    if definition.kind == "plan":
        entry["top_level"] = details["top_level"]
    if "parents" in details:
        entry["parents"] = [parent.qualified_name() for parent in details["parents"]]
    if definition.kind == "package":
        entry["nicknames"] = details["nicknames"]
        entry["use"] = details["use"]
    if definition.kind == "fact-group":
        entry["predicates"] = [render_form(predicate, package)
                               for predicate in details["predicates"]]
        entry["rules"] = [{"head": render_form(head, package), "line": span.line}
                          for head, span in details["rules"]]
    if definition.kind == "other":
        entry["form"] = _shortened(render_form(details["form"], package))
    return entry


def _name(definition: Definition) -> str:
    if definition.kind == "package":
        return definition.name.name
    return definition.name.qualified_name()


def _shortened(text: str, limit: int = 60) -> str:
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _diagnostic_entry(diagnostic: Diagnostic) -> dict:
    span = diagnostic.span
    return {"severity": diagnostic.severity, "code": diagnostic.code,
            "message": diagnostic.message, "file": diagnostic.file,
            "line": span.line if span else None, "column": span.column if span else None}


# -- views -------------------------------------------------------------------------------------

def render_json(report: dict) -> str:
    return json.dumps(report, indent=2, sort_keys=True, ensure_ascii=False)


def render_text(report: dict) -> str:
    lines: list[str] = []
    for file in report["files"]:
        lines.append(file["path"])
        lines.extend(_entry_lines(entry) for entry in file["definitions"])
        if not file["definitions"]:
            lines.append("        (no top-level forms)")
        lines.append("")
    if report["undefined_packages"]:
        lines.append("packages used but not defined in these files (created automatically): "
                     + ", ".join(report["undefined_packages"]))
    lines.append(_summary_line(report["summary"]))
    return "\n".join(lines)


def _entry_lines(entry: dict) -> str:
    kind = "top-level plan" if entry.get("top_level") else entry["kind"]
    text = f"  {entry['line']:>4}  {kind:<14} {entry['name']}"
    if "lambda_list" in entry:
        text += f" {entry['lambda_list']}"
    if entry.get("parents"):
        text += f"  parents: {', '.join(entry['parents'])}"
    if entry.get("nicknames"):
        text += f"  nicknames: {', '.join(entry['nicknames'])}"
    if entry.get("use"):
        text += f"  uses: {', '.join(entry['use'])}"
    if entry.get("predicates"):
        text += f"  predicates: {', '.join(entry['predicates'])}"
    if "form" in entry:
        text += f"  {entry['form']}"
    rules = [f"\n  {rule['line']:>4}    rule         {rule['head']}"
             for rule in entry.get("rules", ())]
    return text + "".join(rules)


def _summary_line(summary: dict) -> str:
    counts = summary["definitions"]
    notes = {"plan": f"{summary['top_level_plans']} top-level",
             "fact-group": _counted(summary["rules"], "rule", "rules")}
    parts = []
    for kind, (singular, plural) in _KINDS.items():
        if counts[kind]:
            note = f" ({notes[kind]})" if kind in notes else ""
            parts.append(_counted(counts[kind], singular, plural) + note)
    return (f"{_counted(summary['files'], 'file', 'files')}: {', '.join(parts) or 'nothing'}; "
            f"{_counted(summary['errors'], 'error', 'errors')}, "
            f"{_counted(summary['warnings'], 'warning', 'warnings')}")


def _counted(count: int, singular: str, plural: str) -> str:
    return f"{count} {singular if count == 1 else plural}"


# -- Lisp forms as text, as `prin1` would write them in `package` ------------------------------

_PREFIXES = {cl_symbol("QUOTE"): "'", cl_symbol("FUNCTION"): "#'", QUASIQUOTE: "`", UNQUOTE: ",",
             UNQUOTE_SPLICING: ",@"}
_CHARACTER_NAMES = {code: name.capitalize() for name, code in reversed(CHARACTER_NAMES.items())}
_NEEDS_BARS = set(" \t\n\r\f()'\";`,|\\:#")
# Tokens that could be numbers in some syntax (CLHS 2.3.1.1) are written between bars.
_POTENTIAL_NUMBER = re.compile(r"[+-]?\.?[0-9][0-9A-Z+\-./^_]*")


def render_form(form: object, package: Package) -> str:
    if isinstance(form, Symbol):
        return _symbol_text(form, package)
    if isinstance(form, Cons):
        return _list_text(form, package)
    if isinstance(form, str):
        return '"' + form.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(form, Char):
        return "#\\" + _CHARACTER_NAMES.get(form.code, form.char)
    if isinstance(form, LispVector):
        return "#(" + " ".join(render_form(item, package) for item in form.items) + ")"
    return _number_text(form)


def _list_text(form: Cons, package: Package) -> str:
    prefix = _PREFIXES.get(form.car)
    rest = form.cdr
    if prefix and isinstance(rest, Cons) and not isinstance(rest.cdr, Cons):
        return prefix + render_form(rest.car, package)
    parts = []
    cell: object = form
    while isinstance(cell, Cons):
        parts.append(render_form(cell.car, package))
        cell = cell.cdr
    if not (isinstance(cell, Symbol) and cell.name == "NIL" and cell.package is COMMON_LISP):
        parts.extend((".", render_form(cell, package)))
    return "(" + " ".join(parts) + ")"


def _symbol_text(symbol: Symbol, package: Package) -> str:
    name = _symbol_name_text(symbol.name)
    if symbol.package is None:
        return "#:" + name
    if symbol.is_keyword:
        return ":" + name
    if package.find_symbol(symbol.name) is symbol:
        return name
    marker = ":" if symbol.package.external.get(symbol.name) is symbol else "::"
    return _symbol_name_text(symbol.package.name) + marker + name


def _symbol_name_text(name: str) -> str:
    """`name` as a token would write it: plain, or between bars when reading it back needs them."""
    if _reads_back_plain(name):
        return name
    return "|" + name.replace("\\", "\\\\").replace("|", "\\|") + "|"


def _reads_back_plain(name: str) -> bool:
    if not name.strip(".") or name != name.upper() or _NEEDS_BARS.intersection(name):
        return False
    return _POTENTIAL_NUMBER.fullmatch(name) is None or name[-1] in "+-"


def _number_text(number: object) -> str:
    if isinstance(number, Fraction):
        return f"{number.numerator}/{number.denominator}"
    if isinstance(number, float) and math.isfinite(number):
        return _float_text(number, single=isinstance(number, SingleFloat))
    return repr(number)


def _float_text(number: float, single: bool) -> str:
    """Shortest digits that read back; fixed notation from 1e-3 to 1e7, as SBCL prints."""
    digits = _shortest_digits(number, single)
    mantissa, exponent = digits.split("e")
    if -3 <= int(exponent) < 7:
        fixed = format(Decimal(digits).normalize(), "f")
        fixed = fixed if "." in fixed else fixed + ".0"
        return fixed if single else fixed + "d0"
    mantissa = mantissa if "." in mantissa else mantissa + ".0"
    return f"{mantissa}{'e' if single else 'd'}{int(exponent)}"


def _shortest_digits(number: float, single: bool) -> str:
    for precision in range(17):
        digits = f"{number:.{precision}e}"
        read_back = SingleFloat(float(digits)) if single else float(digits)
        if read_back == number:
            return digits
    return f"{number:.17e}"
