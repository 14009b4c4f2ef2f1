"""The canonical report (schema "cram-sfi/1", documented in docs/report.md).

Every other format is a view of this dictionary. It is deterministic: the same input gives the
same report, byte for byte, except `seconds`.
"""

from __future__ import annotations

import json

from cram_sfi import __version__
from cram_sfi.report.findings import (
    Finding,
    Location,
    Verdict,
    assumed_designators,
    assumed_predicates,
)

SCHEMA = "cram-sfi/1"


def plan_report(analysis, verdict: Verdict) -> dict:
    exploration = analysis.exploration
    return {
        "plan": analysis.target.label,
        "kind": analysis.target.kind,
        "verdict": verdict.verdict,
        "incomplete_reasons": verdict.incomplete_reasons,
        "findings": [finding_report(f) for f in verdict.findings],
        "unknown_functions": [{"name": name, "calls": calls}
                              for name, calls in analysis.unknown_calls.items()],
        "assumed_globals": analysis.assumed_globals,
        "assumed_predicates": assumed_predicates(exploration),
        "assumed_designators": assumed_designators(exploration, analysis.arguments),
        "stats": {
            "paths": exploration.paths,
            "states": exploration.states,
            "cache_hits": exploration.cache_hits,
            "paths_represented": exploration.paths_represented,
            "solver_calls": exploration.solver_queries,
            "z3_calls": exploration.solver_z3_calls,
            "steps": exploration.steps,
            "seconds": round(analysis.seconds, 3),
        },
    }


def finding_report(finding: Finding) -> dict:
    return {
        "kind": finding.kind,
        "failure": finding.failure,
        "origin": _location(finding.origin),
        "handlers": [h.as_json() for h in finding.handlers],
        "paths": finding.paths,
        "arguments": finding.arguments,
        "repeats_from": finding.repeats_from,
        "witness": [{"step": event.kind, "text": event.text,
                     "location": _location(Location.of(event.span))}
                    for event in finding.witness],
    }


def _location(location: Location | None) -> dict | None:
    return location.as_json() if location is not None else None


def report(plans: list[dict]) -> dict:
    return {"schema": SCHEMA, "tool": {"name": "cram-sfi", "version": __version__},
            "plans": plans}


def render_json(document: dict) -> str:
    return json.dumps(document, indent=2, sort_keys=True) + "\n"


def exit_code(document: dict) -> int:
    """0 all proven, 1 a failure escapes (or a plan can run forever), 3 nothing escaped but
    something is incomplete."""
    verdicts = {plan["verdict"] for plan in document["plans"]}
    if verdicts & {"escapes", "non-terminating"}:
        return 1
    if "incomplete" in verdicts:
        return 3
    return 0
