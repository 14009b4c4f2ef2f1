"""Table 1 of "Symbolic Fault Injection for Plan-based Robotics", on CRAM's real plans.

    CRAM_ROOT=DIR python benchmarks/real_table1.py [--time-limit SECONDS] [--plan NAME]...
                                                   [--memory-limit GIB] [--cache-only |
                                                   --no-cache-only] [--repeat N] [--out DIR]
                                                   [--no-plot] [--from-json FILE]

The eight action types of CRAM's fetch-and-deliver plans (cram_pr2/cram_pr2_fetch_deliver_plans
under CRAM_ROOT, loaded with everything they depend on, as `cram-sfi check --systems
$CRAM_ROOT ... --action ACTION --assume-unknown` loads them) are analysed with the state cache
and without it, each in its own process (benchmarks/table1.py's harness: peak memory is the
process's own), under cram-sfi's default limits and --time-limit (default 600 s).

For each run: verdict, incomplete reasons, paths, states, cache hits, paths represented, solver
and z3 calls, machine steps, findings, analysis and total seconds (loading included, as in the
paper's times) and peak memory, with the paper's figures beside ours; writes
benchmarks/out/real_table1.json and, with matplotlib, benchmarks/out/real_table1.png.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import table1

OUT = Path(__file__).resolve().parent / "out"
SYSTEM = Path("cram_pr2", "cram_pr2_fetch_deliver_plans", "cram-pr2-fetch-deliver-plans.asd")


@dataclass(frozen=True)
class Target:
    name: str         # the paper's name
    action: str       # the action type that reaches the plan


TARGETS = [
    Target("Navigating", "navigating"),
    Target("Turning", "turning-towards"),
    Target("Searching", "searching"),
    Target("Delivering", "delivering"),
    Target("Accessing", "accessing"),
    Target("Sealing", "sealing"),
    Target("Fetching", "fetching"),
    Target("Transporting", "transporting"),
]


def analyse(spec: dict) -> dict:
    """One analysis as `spec` says (in the child process); the measurements."""
    from cram_sfi.explorer.check import CheckOptions, check
    from cram_sfi.loader.systems import system_search

    started = time.perf_counter()
    root = spec["cram_root"]
    options = CheckOptions(paths=[str(Path(root, SYSTEM))], systems=system_search([root], []),
                           actions=[spec["target"]], assume_unknown=True, cache=spec["cache"],
                           time_limit=spec["time_limit"])
    document, _warnings = check(options)
    [plan] = document["plans"]
    return {"verdict": plan["verdict"], "incomplete_reasons": plan["incomplete_reasons"],
            "findings": [table1.finding_key(f) for f in plan["findings"]],
            "total_seconds": time.perf_counter() - started, **plan["stats"]}


def child_main(spec_file: str) -> None:
    table1.analyse = analyse  # the harness's child, with this benchmark's analysis
    table1.child_main(spec_file)


def measure(root: Path, targets: list[Target], caches: list[bool], options) -> list[dict]:
    print(f"Table 1 on the real plans ({root}): time limit {options.time_limit:g} s per "
          f"analysis", file=sys.stderr)
    runs = []
    for target in targets:
        for cache in caches:
            spec = {"cram_root": str(root), "target": target.action, "cache": cache,
                    "time_limit": options.time_limit, "memory_limit": options.memory_limit}
            print(f"  {target.name:<13} {'cache' if cache else 'no cache':<9}",
                  end="", flush=True, file=sys.stderr)
            result = table1.median_run([table1.run_in_subprocess(spec, Path(__file__))
                                        for _ in range(options.repeat if cache else 1)])
            print(f" {table1.describe(result)}", file=sys.stderr)
            runs.append({"plan": target.name, "target": target.action, "cache": cache,
                         **result})
    return runs


def document(runs: list[dict], root: Path, options) -> dict:
    return {"benchmark": "real_table1", "cram_root": str(root), "system": str(SYSTEM),
            "time_limit": options.time_limit, "memory_limit_gib": options.memory_limit,
            "machine": table1.machine(),
            "paper": {k: list(v) if v else None for k, v in table1.PAPER.items()},
            "targets": [asdict(t) for t in TARGETS], "runs": runs,
            "comparisons": table1.comparisons(runs)}


def steps_table(doc: dict) -> str:
    """What table1's tables leave out: the machine steps and the incomplete reasons."""
    lines = ["Steps and incomplete reasons", f"{'plan':<13}{'cache':<6}{'steps':>14}  reasons"]
    for run in doc["runs"]:
        if "steps" in run:
            reasons = "; ".join(run["incomplete_reasons"]) or "-"
            lines.append(f"{run['plan']:<13}{'on' if run['cache'] else 'off':<6}"
                         f"{run['steps']:>14,}  {reasons}")
    return "\n".join(lines)


def parse(argv: list[str] | None) -> argparse.Namespace:
    parser = table1.table_parser(
        "Table 1 on CRAM's real plans (CRAM_ROOT).", 600.0,
        "only this plan (the paper's name or the action type; repeatable)")
    return parser.parse_args(argv)


def chosen_targets(names: list[str]) -> list[Target]:
    return table1.choose(TARGETS, names, "action", "real_table1")


def main(argv: list[str] | None = None) -> int:
    options = parse(argv)
    options.out.mkdir(parents=True, exist_ok=True)
    if options.from_json:
        doc = json.loads(options.from_json.read_text())
        doc["comparisons"] = table1.comparisons(doc["runs"])
    else:
        root = os.environ.get("CRAM_ROOT")
        if not root or not Path(root, SYSTEM).is_file():
            raise SystemExit(f"real_table1: set CRAM_ROOT to a CRAM tree (with {SYSTEM})")
        runs = measure(Path(root), chosen_targets(options.plan), table1.caches_of(options),
                       options)
        doc = document(runs, Path(root), options)
        (options.out / "real_table1.json").write_text(json.dumps(doc, indent=2) + "\n")
    print(table1.render(doc))
    print()
    print(steps_table(doc))
    if not options.no_plot and table1.plot(doc, options.out / "real_table1.png",
                                           "Table 1: CRAM's real fetch-and-deliver plans"):
        print(f"\nwrote {options.out / 'real_table1.json'} and "
              f"{options.out / 'real_table1.png'}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        child_main(sys.argv[2])
    else:
        sys.exit(main())
