"""The SARIF 2.1.0 view of the canonical report (docs/report.md), for GitHub code scanning.

Derived only from the canonical dictionary: one rule per failure type, one result per finding
at its origin, the witness as the result's code flow, the handlers it passed as related
locations. Within GitHub's limits: one code flow per result, at most `MAX_FLOW_STEPS` thread
flow locations (the steps nearest the escape are kept), at most `MAX_RELATED` related
locations and `MAX_RESULTS` results per run. SARIF columns count from 1, ours from 0.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from urllib.parse import quote

from cram_sfi.report.canonical import exit_code

SARIF_SCHEMA = ("https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/"
                "sarif-schema-2.1.0.json")
FINGERPRINT_KEY = "cramSfiFinding/v1"
MAX_FLOW_STEPS = 1000     # GitHub shows 1,000 thread flow locations per result
MAX_RELATED = 100         # GitHub shows 100 locations per result
MAX_RESULTS = 25_000      # GitHub rejects more results per run


def render_sarif(document: dict) -> str:
    return json.dumps(sarif_log(document), indent=2, sort_keys=True) + "\n"


def sarif_log(document: dict) -> dict:
    """The SARIF log of a canonical report: one run of cram-sfi."""
    findings = [(plan, finding) for plan in document["plans"] for finding in plan["findings"]]
    rule_ids = sorted({rule_id(finding) for _, finding in findings})
    index = {rule: position for position, rule in enumerate(rule_ids)}
    results = [_result(plan, finding, index) for plan, finding in findings[:MAX_RESULTS]]
    tool = document["tool"]
    return {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {"name": tool["name"], "version": tool["version"],
                                "rules": [_rule(rule) for rule in rule_ids]}},
            "columnKind": "unicodeCodePoints",
            "results": results,
            "invocations": [_invocation(document)],
            "properties": {"schema": document["schema"],
                           "plans": [_plan_summary(plan) for plan in document["plans"]],
                           "resultsOmitted": len(findings) - len(results)},
        }],
    }


def rule_id(finding: dict) -> str:
    """The failure type; another kind of finding than an escape is prefixed by its kind."""
    if finding["kind"] == "escaped-failure":
        return finding["failure"]
    if finding["failure"] is None:  # a loop that never ends
        return f"{finding['kind']}/"
    return f"{finding['kind']}/{finding['failure']}"


def _rule(identifier: str) -> dict:
    kind, _, failure = identifier.rpartition("/")
    kind = kind or "escaped-failure"
    short, full = f"{failure} can escape the plan", \
        f"Under the worst case, a failure of type {failure} can leave the analysed plan ({kind})."
    if not failure:
        short, full = "The plan can run forever", \
            "Under the worst case, a loop of the analysed plan can come back to a state it " \
            "was in, and run forever (non-termination)."
    return {
        "id": identifier,
        "shortDescription": {"text": short},
        "fullDescription": {"text": full},
        "defaultConfiguration": {"level": "error"},
        "properties": {"tags": ["cram-sfi", kind]},
    }


def _result(plan: dict, finding: dict, index: dict[str, int]) -> dict:
    identifier = rule_id(finding)
    result = {
        "ruleId": identifier,
        "ruleIndex": index[identifier],
        "level": "error",
        "message": {"text": _message(plan, finding)},
        "partialFingerprints": {FINGERPRINT_KEY: fingerprint(plan, finding)},
        "properties": {"plan": plan["plan"], "paths": finding["paths"]},
    }
    location = _primary_location(finding)
    if location is not None:
        result["locations"] = [_location(location)]
    related = [_location(handler, position, "handler")
               for position, handler in enumerate(finding["handlers"][:MAX_RELATED])]
    if related:
        result["relatedLocations"] = related
    flow = _code_flow(finding["witness"])
    if flow is not None:
        result["codeFlows"] = [flow]
    return result


def _message(plan: dict, finding: dict) -> str:
    text = f"{finding['failure']} escapes {plan['plan']}" if finding["failure"] else \
        f"{plan['plan']} can run forever"
    handlers = len(finding["handlers"])
    if handlers:
        text += f", through {handlers} handler{'s' if handlers != 1 else ''}"
    paths = finding["paths"]
    return text + f" ({paths} path{'s' if paths != 1 else ''})."


def fingerprint(plan: dict, finding: dict) -> str:
    """A hash of what makes the finding one class: plan, kind, failure, origin, handlers.
    The witness is left out: a shorter witness found later is the same finding."""
    identity = [plan["plan"], finding["kind"], finding["failure"],
                _place(finding["origin"]), [_place(h) for h in finding["handlers"]]]
    text = json.dumps(identity, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _place(location: dict | None) -> list | None:
    if location is None:
        return None
    return [artifact_uri(location["file"]), location["line"], location["column"]]


def _primary_location(finding: dict) -> dict | None:
    """The origin; else the first handler, else the last located witness step."""
    if finding["origin"] is not None:
        return finding["origin"]
    if finding["handlers"]:
        return finding["handlers"][0]
    located = [step["location"] for step in finding["witness"] if step["location"]]
    return located[-1] if located else None


def _location(location: dict, identifier: int | None = None, text: str | None = None) -> dict:
    sarif = {"physicalLocation": {
        "artifactLocation": {"uri": artifact_uri(location["file"])},
        "region": {"startLine": location["line"],
                   "startColumn": location["column"] + 1},
    }}
    if identifier is not None:
        sarif["id"] = identifier
    if text is not None:
        sarif["message"] = {"text": text}
    return sarif


def artifact_uri(file: str) -> str:
    """Relative to the current directory when the file is below it, else a file: URI."""
    path = Path(file)
    absolute = path if path.is_absolute() else Path.cwd() / path
    try:
        relative = Path(os.path.normpath(absolute)).relative_to(Path.cwd())
    except ValueError:
        return Path(os.path.normpath(absolute)).as_uri()
    return quote(relative.as_posix())


def _code_flow(witness: list[dict]) -> dict | None:
    steps = [step for step in witness if step["location"] is not None]
    if not steps:
        return None
    kept = steps[-MAX_FLOW_STEPS:]
    flow: dict = {"threadFlows": [{"locations": [
        {"location": _location(step["location"], text=step["text"]),
         "executionOrder": position, "properties": {"step": step["step"]}}
        for position, step in enumerate(kept, start=len(steps) - len(kept))]}]}
    dropped = len(witness) - len(kept)
    if dropped:
        flow["message"] = {"text": f"{dropped} witness steps left out (without a source "
                                   f"location, or before the last {MAX_FLOW_STEPS})"}
    return flow


def _invocation(document: dict) -> dict:
    notifications = [{"level": "warning",
                      "message": {"text": f"{plan['plan']}: incomplete: {reason}"}}
                     for plan in document["plans"] for reason in plan["incomplete_reasons"]]
    invocation = {"executionSuccessful": True, "exitCode": exit_code(document)}
    if notifications:
        invocation["toolExecutionNotifications"] = notifications
    return invocation


def _plan_summary(plan: dict) -> dict:
    return {"plan": plan["plan"], "verdict": plan["verdict"],
            "incomplete_reasons": plan["incomplete_reasons"],
            "findings": len(plan["findings"])}
