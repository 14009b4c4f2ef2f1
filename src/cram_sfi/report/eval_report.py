"""The outcomes of `cram-sfi eval`, as text lines or JSON."""

from __future__ import annotations

import json

from cram_sfi.explorer import EvalResult


def eval_json(result: EvalResult) -> dict:
    return {
        "outcomes": [{"kind": o.kind, "printed": o.shown} for o in result.outcomes],
        "complete": result.complete,
        "incomplete_reasons": result.incomplete_reasons,
        "unknown_functions": result.unknown_functions,
    }


def render_eval_text(result: EvalResult) -> str:
    lines = [f"{o.kind}: {o.shown}" for o in result.outcomes]
    lines += [f"note: incomplete: {reason}" for reason in result.incomplete_reasons
              if not any(o.kind == "incomplete" and o.printed == reason
                         for o in result.outcomes)]
    return "\n".join(lines)


def render_eval_json(result: EvalResult) -> str:
    return json.dumps(eval_json(result), indent=2, sort_keys=True)
