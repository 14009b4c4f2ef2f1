"""Table 1 of "Symbolic Fault Injection for Plan-based Robotics", on our fetch-and-deliver example.

    python benchmarks/table1.py [--time-limit SECONDS] [--plan NAME]... [--memory-limit GIB]
                                [--no-cache-only | --cache-only] [--repeat N] [--out DIR]
                                [--no-plot]

Each of the eight high-level plans of examples/fetch_and_deliver is analysed twice in one run,
with the state cache and without it, under the same time limit (default 3,600 s, the paper's
hour). Every analysis runs in its own Python process, so its peak memory
(resource.getrusage, ru_maxrss) is its own; a process is given --memory-limit GiB of address
space (default 8) and is reported as out of memory past it.

For each run: paths (ended paths explored), states, cache hits, paths represented (the paths an
exploration without the cache would take), solver and z3 calls, findings, verdict, analysis
seconds, total seconds (loading and compiling the plans included, as in the paper's times) and
peak memory. Prints the table laid out like the paper's, with the paper's values beside ours,
then the ratios; writes benchmarks/out/table1.json and draws benchmarks/out/table1.png (our
times and paths against the paper's, log scale; needs matplotlib: `pip install matplotlib`).

The analysis processes may cache Python bytecode (PYTHONDONTWRITEBYTECODE is left out of their
environment), as an installed package has its modules compiled: the times are cram-sfi's, not
those of compiling its sources.

`--repeat N` runs each cached analysis N times (each in its own process) and keeps the run
with the median total time: the cached times are short, and on a shared machine one run can
be a fifth slower than the next. The uncached runs (they hit the time limit) run once.

`--plan` (repeatable) limits the run to some plans, by the paper's name (Fetching) or ours
(fetch). The paper's times are from an Intel Core i5-7200U; they indicate, they do not compare.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "fetch_and_deliver"
OUT = Path(__file__).resolve().parent / "out"
GIB = 1024 ** 3


@dataclass(frozen=True)
class Target:
    name: str         # the paper's name
    kind: str         # "plan" or "action"
    target: str       # our plan function or action type


TARGETS = [
    Target("Navigating", "plan", "navigate"),
    Target("Turning", "plan", "turn-towards"),
    Target("Searching", "plan", "search-for-object"),
    Target("Delivering", "plan", "deliver"),
    Target("Accessing", "action", "accessing"),
    Target("Sealing", "action", "sealing"),
    Target("Fetching", "plan", "fetch"),
    Target("Transporting", "plan", "transport"),
]

# The paper's Table 1: (paths, seconds) with caching and without; None: timeout (> 1 h).
PAPER = {
    "Navigating": ((7, 11), (7, 11)),
    "Turning": ((17, 12), (24, 12)),
    "Searching": ((55, 12), (877, 12)),
    "Delivering": ((373, 14), (47185, 126)),
    "Accessing": ((1841, 18), (7121, 22)),
    "Sealing": ((1841, 18), (7121, 22)),
    "Fetching": ((4105, 37), None),
    "Transporting": ((59161, 568), None),
}


# -- one analysis, in its own process -------------------------------------------------------

def analyse(spec: dict) -> dict:
    """Run one analysis as `spec` says; the measurements as a dictionary."""
    from cram_sfi.explorer.check import CheckOptions, check

    started = time.perf_counter()
    kind = "actions" if spec["kind"] == "action" else "plans"
    options = CheckOptions(paths=[spec["example"]], cache=spec["cache"],
                           time_limit=spec["time_limit"], max_states=10 ** 12,
                           max_steps=10 ** 15, **{kind: [spec["target"]]})
    document, _warnings = check(options)
    [plan] = document["plans"]
    return {"verdict": plan["verdict"], "incomplete_reasons": plan["incomplete_reasons"],
            "findings": [finding_key(f) for f in plan["findings"]],
            "total_seconds": time.perf_counter() - started, **plan["stats"]}


def finding_key(finding: dict) -> str:
    def where(location: dict | None) -> str:
        return f"{Path(location['file']).name}:{location['line']}" if location else "?"

    handlers = ",".join(where(h) for h in finding["handlers"])
    return f"{finding['failure']} @{where(finding['origin'])} [{handlers}]"


def child_main(spec_file: str) -> None:
    """The child process: limit memory, analyse, write the result next to the spec."""
    spec = json.loads(Path(spec_file).read_text())
    if spec["memory_limit"]:
        limit = int(spec["memory_limit"] * GIB)
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    try:
        result = analyse(spec)
    except MemoryError:
        result = {"verdict": "out-of-memory"}
    result["peak_memory_bytes"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    Path(spec["result_file"]).write_text(json.dumps(result))


def run_in_subprocess(spec: dict, script: Path | None = None) -> dict:
    """Run `script --child SPEC` (this file by default) and read back its result."""
    with tempfile.TemporaryDirectory() as scratch:
        spec_file, result_file = Path(scratch, "spec.json"), Path(scratch, "result.json")
        spec_file.write_text(json.dumps({**spec, "result_file": str(result_file)}))
        command = [sys.executable, str(script or Path(__file__)), "--child", str(spec_file)]
        hard_limit = spec["time_limit"] * 1.5 + 300 if spec.get("time_limit") else None
        # Python may cache the modules' bytecode, as an installed package has it (with
        # PYTHONDONTWRITEBYTECODE set, each process would compile cram-sfi's sources again)
        environment = {name: value for name, value in os.environ.items()
                       if name != "PYTHONDONTWRITEBYTECODE"}
        try:
            completed = subprocess.run(command, capture_output=True, text=True,
                                       timeout=hard_limit, cwd=ROOT, env=environment)
        except subprocess.TimeoutExpired:
            return {"verdict": "killed", "error": f"no result after {hard_limit:.0f} s"}
        if not result_file.exists():
            return {"verdict": "crashed", "error": completed.stderr[-2000:]}
        return json.loads(result_file.read_text())


# -- the benchmark -------------------------------------------------------------------------

def measure(targets: list[Target], caches: list[bool], options) -> list[dict]:
    print(f"Table 1: time limit {options.time_limit:g} s per analysis", file=sys.stderr)
    runs = []
    for target in targets:
        for cache in caches:
            spec = {"example": str(EXAMPLE), "kind": target.kind, "target": target.target,
                    "cache": cache, "time_limit": options.time_limit,
                    "memory_limit": options.memory_limit}
            print(f"  {target.name:<13} {'cache' if cache else 'no cache':<9}",
                  end="", flush=True, file=sys.stderr)
            result = median_run([run_in_subprocess(spec)
                                 for _ in range(options.repeat if cache else 1)])
            print(f" {describe(result)}", file=sys.stderr)
            runs.append({"plan": target.name, "target": target.target, "cache": cache,
                         **result})
    return runs


def median_run(results: list[dict]) -> dict:
    """The run with the median total time (the first, if some did not finish)."""
    if not all("total_seconds" in result for result in results):
        return results[0]
    ordered = sorted(results, key=lambda result: result["total_seconds"])
    return ordered[(len(ordered) - 1) // 2]


def describe(result: dict) -> str:
    if "states" not in result:
        return result["verdict"]
    return (f"{result['verdict']}: {result['states']:,} states, {len(result['findings'])} "
            f"findings, {result['total_seconds']:.1f} s, "
            f"{result['peak_memory_bytes'] / GIB:.2f} GiB")


def finished(run: dict | None) -> bool:
    return bool(run) and "states" in run and not run["incomplete_reasons"]


def comparisons(runs: list[dict]) -> list[dict]:
    """Per plan: cache on vs off (states, findings) and our time vs the paper's."""
    rows = []
    for name in dict.fromkeys(run["plan"] for run in runs):
        cached = next((r for r in runs if r["plan"] == name and r["cache"]), None)
        uncached = next((r for r in runs if r["plan"] == name and not r["cache"]), None)
        rows.append({"plan": name, **ratios(name, cached, uncached)})
    return rows


def ratios(name: str, cached: dict | None, uncached: dict | None) -> dict:
    paper_cached = PAPER[name][0]
    row: dict = {"paper_seconds_cached": paper_cached[1]}
    if finished(cached):
        row["faster_than_paper"] = paper_cached[1] / cached["total_seconds"]
    if cached and uncached and "states" in cached and "states" in uncached:
        row.update(fewer_states(cached, uncached))
    if finished(cached) and finished(uncached):
        row["same_findings"] = cached["findings"] == uncached["findings"]
    return row


def fewer_states(cached: dict, uncached: dict) -> dict:
    """How many times fewer states the cache explores. An uncached run that did not finish
    explores at least one state per path, and the cached run counts those paths exactly."""
    if finished(uncached):
        return {"fewer_states_with_cache": uncached["states"] / max(cached["states"], 1),
                "uncached_finished": True}
    at_least = uncached["states"]
    if finished(cached):
        at_least = max(at_least, cached["paths_represented"])
    return {"fewer_states_with_cache": at_least / max(cached["states"], 1),
            "uncached_finished": False}


def document(runs: list[dict], options) -> dict:
    return {"benchmark": "table1", "example": str(EXAMPLE.relative_to(ROOT)),
            "time_limit": options.time_limit, "memory_limit_gib": options.memory_limit,
            "machine": machine(), "paper": {k: list(v) if v else None for k, v in PAPER.items()},
            "targets": [asdict(t) for t in TARGETS], "runs": runs,
            "comparisons": comparisons(runs)}


def machine() -> dict:
    return {"python": platform.python_version(), "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(), "cpus": os.cpu_count(),
            "date": time.strftime("%Y-%m-%d %H:%M:%S")}


# -- the table -------------------------------------------------------------------------------

def render(doc: dict) -> str:
    lines = [paper_layout(doc), "", details(doc), "", ratio_table(doc)]
    return "\n".join(lines)


def paper_layout(doc: dict) -> str:
    header = (f"{'plan':<13}| {'#paths (caching)':>20} | {'time (caching)':>18} | "
              f"{'#paths (no caching)':>22} | {'time (no caching)':>20}")
    lines = ["Table 1, ours / the paper's (time: total seconds, with loading)", header,
             "-" * len(header)]
    for name in plan_names(doc):
        cells = [name.ljust(13)]
        for index, cache in enumerate((True, False)):
            run = run_of(doc, name, cache)
            paper = PAPER[name][index]
            cells.append(f" {paths_cell(run):>10} / {paper[0] if paper else 'timeout':>7} ")
            cells.append(f" {time_cell(run):>8} / {f'{paper[1]} s' if paper else '> 1 h':>7} ")
        lines.append("|".join(cells))
    return "\n".join(lines)


def details(doc: dict) -> str:
    columns = ("paths", "states", "cache_hits", "paths_represented", "solver_calls", "z3_calls")
    header = (f"{'plan':<13}{'cache':<6}{'verdict':<11}{'paths':>9}{'states':>11}{'hits':>10}"
              f"{'represented':>14}{'solver':>9}{'z3':>6}{'findings':>9}{'analysis':>10}"
              f"{'total':>9}{'memory':>10}")
    lines = ["All measurements", header, "-" * len(header)]
    for run in doc["runs"]:
        start = f"{run['plan']:<13}{'on' if run['cache'] else 'off':<6}{run['verdict']:<11}"
        if "states" not in run:
            lines.append(start)
            continue
        numbers = [compact(run[c]) for c in columns]
        lines.append(start + "".join(f"{n:>{w}}" for n, w in zip(
            numbers, (9, 11, 10, 14, 9, 6), strict=True))
            + f"{len(run['findings']):>9}{run['seconds']:>9.1f}s{run['total_seconds']:>8.1f}s"
            + f"{run['peak_memory_bytes'] / GIB:>8.2f}Gi")
    return "\n".join(lines)


def ratio_table(doc: dict) -> str:
    lines = ["Ratios", f"{'plan':<13}{'vs paper (cached)':>19}{'states off/on':>15}"
             f"{'same findings':>15}"]
    for row in doc["comparisons"]:
        faster = f"{row['faster_than_paper']:.1f}x" if "faster_than_paper" in row else "-"
        fewer = row.get("fewer_states_with_cache")
        fewer_text = "-" if fewer is None else \
            f"{'' if row['uncached_finished'] else '>= '}{compact_ratio(fewer)}x"
        same = {True: "yes", False: "NO", None: "n/a"}[row.get("same_findings")]
        lines.append(f"{row['plan']:<13}{faster:>19}{fewer_text:>15}{same:>15}")
    return "\n".join(lines)


def plan_names(doc: dict) -> list[str]:
    return list(dict.fromkeys(run["plan"] for run in doc["runs"]))


def run_of(doc: dict, name: str, cache: bool) -> dict | None:
    return next((r for r in doc["runs"] if r["plan"] == name and r["cache"] == cache), None)


def paths_cell(run: dict | None) -> str:
    if run is None:
        return "-"
    if not finished(run):
        return "timeout" if "states" in run else run["verdict"]
    return f"{run['paths']:,}"


def time_cell(run: dict | None) -> str:
    if run is None:
        return "-"
    if not finished(run):
        return f"> {run['seconds']:.0f} s" if "seconds" in run else run["verdict"]
    return f"{run['total_seconds']:.1f} s"


def compact_ratio(ratio: float) -> str:
    return f"{ratio:,.1f}" if ratio < 10 ** 6 else f"{ratio:.1e}"


def compact(number: int) -> str:
    return f"{number:,}" if number < 10 ** 9 else f"{number:.2e}"


# -- the plot --------------------------------------------------------------------------------

def plot(doc: dict, path: Path, title: str = "Table 1: our fetch-and-deliver example") -> bool:
    try:
        import matplotlib
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): no plot", file=sys.stderr)
        return False
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = plan_names(doc)
    figure, (times, paths) = plt.subplots(1, 2, figsize=(13, 4.8))
    series = [("ours, caching", True, None), ("ours, no caching", False, None),
              ("paper, caching", None, 0), ("paper, no caching", None, 1)]
    width = 0.2
    for offset, (label, cache, paper_index) in enumerate(series):
        positions = [i + (offset - 1.5) * width for i in range(len(names))]
        time_values, path_values, hatches = [], [], []
        for name in names:
            value_t, value_p, lower_bound = bar_values(doc, name, cache, paper_index)
            time_values.append(value_t)
            path_values.append(value_p)
            hatches.append("//" if lower_bound else "")
        for axis, values in ((times, time_values), (paths, path_values)):
            bars = axis.bar(positions, values, width, label=label)
            for bar, hatch in zip(bars, hatches, strict=True):
                bar.set_hatch(hatch)
    decorate(times, names, "seconds (log)", "Time per plan")
    decorate(paths, names, "paths (log)", "Paths explored per plan")
    handles, labels = times.get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=4, fontsize=8)
    figure.suptitle(f"{title} vs. the paper "
                    "(hatched: time limit or out of memory, a lower bound)", fontsize=10)
    figure.tight_layout(rect=(0, 0.06, 1, 1))
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return True


def bar_values(doc: dict, name: str, cache: bool | None, paper_index: int | None):
    """(seconds, paths, lower_bound) of one bar."""
    if paper_index is not None:
        paper = PAPER[name][paper_index]
        return (3600, 0, True) if paper is None else (paper[1], paper[0], False)
    run = run_of(doc, name, cache)
    if run is None or "states" not in run:
        return 0, 0, True
    return run["total_seconds"], run["paths"], not finished(run)


def decorate(axis, names: list[str], ylabel: str, title: str) -> None:
    axis.set_yscale("log")
    axis.set_xticks(range(len(names)))
    axis.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
    axis.set_ylabel(ylabel)
    axis.set_title(title, fontsize=10)


# -- the command line ------------------------------------------------------------------------

def table_parser(description: str, time_limit: float, plan_help: str
                 ) -> argparse.ArgumentParser:
    """The options of a Table 1 benchmark (this one, real_table1.py)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--time-limit", type=float, default=time_limit, metavar="SECONDS",
                        help=f"per analysis, the same with and without the cache "
                             f"(default {time_limit:g})")
    parser.add_argument("--plan", action="append", default=[], metavar="NAME", help=plan_help)
    parser.add_argument("--memory-limit", type=float, default=8.0, metavar="GIB",
                        help="address space per analysis process, 0 for none (default 8)")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--cache-only", action="store_true", help="only the cached runs")
    which.add_argument("--no-cache-only", action="store_true", help="only the uncached runs")
    parser.add_argument("--repeat", type=int, default=1, metavar="N",
                        help="cached runs per plan; the median is kept (default 1)")
    parser.add_argument("--out", type=Path, default=OUT, metavar="DIR")
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--from-json", type=Path, metavar="FILE",
                        help="measure nothing: print and plot an earlier run's JSON")
    return parser


def choose(targets: list, names: list[str], ours: str, program: str) -> list:
    """The targets named (by the paper's name or by their attribute `ours`); all for none."""
    if not names:
        return targets
    wanted = {name.lower() for name in names}
    chosen = [t for t in targets if t.name.lower() in wanted or getattr(t, ours) in wanted]
    if len(chosen) != len(wanted):
        known = ", ".join(f"{t.name} ({getattr(t, ours)})" for t in targets)
        raise SystemExit(f"{program}: unknown plan in {sorted(wanted)}; known: {known}")
    return chosen


def parse(argv: list[str] | None) -> argparse.Namespace:
    return table_parser("Table 1 on the fetch-and-deliver example.", 3600.0,
                        "only this plan (the paper's name or ours; repeatable)").parse_args(argv)


def chosen_targets(names: list[str]) -> list[Target]:
    return choose(TARGETS, names, "target", "table1")


def caches_of(options) -> list[bool]:
    if options.cache_only:
        return [True]
    return [False] if options.no_cache_only else [True, False]


def main(argv: list[str] | None = None) -> int:
    options = parse(argv)
    options.out.mkdir(parents=True, exist_ok=True)
    if options.from_json:
        doc = json.loads(options.from_json.read_text())
        doc["comparisons"] = comparisons(doc["runs"])
    else:
        doc = document(measure(chosen_targets(options.plan), caches_of(options), options),
                       options)
        (options.out / "table1.json").write_text(json.dumps(doc, indent=2) + "\n")
    print(render(doc))
    if not options.no_plot and plot(doc, options.out / "table1.png"):
        print(f"\nwrote {options.out / 'table1.json'} and {options.out / 'table1.png'}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        child_main(sys.argv[2])
    else:
        sys.exit(main())
