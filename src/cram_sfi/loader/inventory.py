"""`cram-sfi inventory`: what loading found, per file. One report; text and JSON are views of it."""

from __future__ import annotations

import json

from cram_sfi.diagnostics import Diagnostic
from cram_sfi.lisp.data import COMMON_LISP, KEYWORD, SFI_IMPL, Package, list_items
from cram_sfi.lisp.printer import is_circular, prin1_to_string
from cram_sfi.loader.model import Definition, LoadResult, Resolution, ResolvedSystem
from cram_sfi.reader.packages import operator_name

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
        "systems": [_system_entry(system) for system in result.systems],
        "files": [{"path": path, "definitions": entries} for path, entries in by_file.items()],
        "undefined_packages": sorted(
            package.name for package in result.registry.all()
            if package.name not in defined and not _standard(package, result)),
        "action_types": _action_types(result),
        "summary": _summary(result),
        "diagnostics": [_diagnostic_entry(diagnostic) for diagnostic in result.diagnostics],
    }


# -- action types the grounding rules map (R20) --------------------------------------------------

def _action_types(result: LoadResult) -> list[dict]:
    """Each mapping of an action type to a plan by an action-grounding rule, in rule order."""
    from cram_sfi.model.groundings import action_groundings

    entries = []
    for definition in (d for d in result.definitions if d.kind == "fact-group"):
        forms = [form for form in list_items(definition.details["form"])[3:]
                 if operator_name(form) == "<-"]
        spans = [span for _head, span in definition.details["rules"]]
        package = definition.details["package"]
        for grounding in action_groundings([(definition.name, forms, spans)]):
            entries.append(_action_type_entry(grounding, definition.file, package))
    return entries


def _action_type_entry(grounding, file: str, package: Package) -> dict:
    return {"type": grounding.action_type.lower(),
            "plan": grounding.function.qualified_name(),
            "arguments": [_argument_entry(argument, package)
                          for argument in grounding.arguments],
            "properties": [prin1_to_string(key) for key in grounding.properties],
            "fact_group": grounding.fact_group.qualified_name(),
            "file": file, "line": grounding.span.line if grounding.span else None}


def _argument_entry(argument, package: Package) -> dict:
    entry: dict = {"from": argument.source}
    if argument.source == "property":
        entry["property"] = prin1_to_string(argument.key)
    elif argument.source in ("constant", "computed"):
        entry["form"] = prin1_to_string(argument.term, package)
    return entry


def _system_entry(system: ResolvedSystem) -> dict:
    return {"name": system.name, "resolution": system.resolution.value, "asd": system.asd,
            "needed_by": list(system.needed_by)}


def _standard(package: Package, result: LoadResult) -> bool:
    return package in (COMMON_LISP, KEYWORD, SFI_IMPL, result.registry.cl_user) \
        or package in result.preloaded_packages or package.substitute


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
        entry["lambda_list"] = prin1_to_string(details["lambda_list"], package)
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
        entry["predicates"] = [prin1_to_string(predicate, package)
                               for predicate in details["predicates"]]
        entry["rules"] = [{"head": prin1_to_string(head, package), "line": span.line}
                          for head, span in details["rules"]]
    if definition.kind == "other":
        form = details["form"]
        entry["form"] = ("#<a circular form>" if is_circular(form)
                         else _shortened(prin1_to_string(form, package)))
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
    lines.extend(_action_type_lines(report["action_types"]))
    lines.extend(_system_lines(report["systems"]))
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


def _action_type_lines(action_types: list[dict]) -> list[str]:
    if not action_types:
        return []
    width = max(len(entry["type"]) for entry in action_types)
    lines = ["action types the grounding rules map (type -> plan (arguments)):"]
    for entry in action_types:
        arguments = ", ".join(_argument_text(argument) for argument in entry["arguments"])
        lines.append(f"  {entry['type']:<{width}} -> {entry['plan']} ({arguments})  "
                     f"{entry['file']}:{entry['line']}")
    return [*lines, ""]


def _system_lines(systems: list[dict]) -> list[str]:
    """One line per system, in load order: name, how it was resolved, where from."""
    if not systems:
        return []
    width = max(len(system["name"]) for system in systems)
    counts = ", ".join(f"{sum(1 for system in systems if system['resolution'] == kind.value)} "
                       f"{kind.value}" for kind in Resolution)
    lines = [f"systems in load order ({counts}):"]
    for system in systems:
        if system["resolution"] == Resolution.MISSING.value:
            where = f"needed by {', '.join(system['needed_by']) or '--system'}"
        else:
            where = system["asd"] or "(not found)"
        lines.append(f"  {system['name']:<{width}}  {system['resolution']:<10}  {where}")
    return [*lines, ""]


def _argument_text(argument: dict) -> str:
    source = argument["from"]
    if source == "property":
        return argument["property"].lower()
    if source == "designator":
        return "the designator"
    if source == "constant":
        return f"'{argument['form']}"
    return f"{argument['form']} (computed)"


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
