"""How the number of explored states grows with retry budgets and nesting depth, with the state
cache and without it (the issue "State caching: explore each live state once").

    python benchmarks/caching_growth.py [--uncached-limit SECONDS] [--cached-limit SECONDS]
                                        [--quick]

The plans are shaped like BENCHMARK.md's fetch-and-deliver plans: a chain of
`def-cram-function`s LEVEL-0 -> LEVEL-1 -> ... (nested handlers counted across calls). Each
level goes, looks, calls the next level and detects, inside a `with-failure-handling` whose
`(or ...)` clause logs a navigation failure or the next level's high-level failure and retries
under a retry counter, failing with its own high-level failure when the counter runs out; a
second clause logs a PTU failure and `return`s (swallows it); perception failures are handled
nowhere and pass through every level's handlers.

Three series, each for growing size:
  budget   nesting depth 3, a retry counter at every level, budgets 0, 1, 2, ...
  depth    one retry counter (budget 2) at the outermost level, depth 1, 2, 3, ...;
           the inner levels' clauses re-fail with a high-level failure instead of retrying
  nested   a retry counter with budget 1 at every level, depth 1, 2, 3, ...: the counters'
           values are all live, so 2^depth distinct states really exist (no cache can merge
           them); this series shows that cost honestly

For each size: states explored, paths, cache hits, paths represented and seconds, with the
cache and without (under a time limit; a series stops running uncached once a size times out).
Prints a table, writes benchmarks/out/caching_growth.json and, when matplotlib is installed
(`pip install -e '.[bench]'`), benchmarks/out/caching_growth.png with a log-scale y axis.
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from cram_sfi.explorer.check import CheckOptions, check

OUT = Path(__file__).resolve().parent / "out"
PACKAGE = "growth"


# -- the plans ------------------------------------------------------------------------------------

def level_source(level: int, depth: int, budget: int | None) -> str:
    """LEVEL-<level>; `budget` None: no retry counter, the clause re-fails at once."""
    retry = f"\n           (cpl:do-retry retries-{level} (cpl:retry))" if budget is not None else ""
    call = f"\n      (level-{level + 1})" if level + 1 < depth else ""
    handled = f"""(cpl:with-failure-handling
        (((or common-fail:navigation-low-level-failure common-fail:object-unfetchable) (e)
           (roslisp:ros-warn ({PACKAGE}) "level {level}: ~a" e){retry}
           (cpl:fail 'common-fail:object-unfetchable))
         (common-fail:ptu-low-level-failure (e)
           (roslisp:ros-warn ({PACKAGE}) "level {level} ignores ~a" e)
           (return nil)))
      (exe:perform (desig:a motion (type going)))
      (exe:perform (desig:a motion (type looking))){call}
      (exe:perform (desig:a motion (type detecting)))
      nil)"""
    if budget is not None:
        handled = f"(cpl:with-retry-counters ((retries-{level} {budget}))\n    {handled})"
    return f"(cpl:def-cram-function level-{level} ()\n  {handled})\n"


def plan_source(depth: int, budgets: list[int | None]) -> str:
    levels = "\n".join(level_source(level, depth, budgets[level]) for level in range(depth))
    return f"(defpackage :{PACKAGE} (:use :cl))\n(in-package :{PACKAGE})\n\n{levels}"


@dataclass(frozen=True)
class Size:
    series: str
    budget: int
    depth: int

    def source(self) -> str:
        if self.series == "budget":
            budgets: list[int | None] = [self.budget] * self.depth
        elif self.series == "depth":
            budgets = [self.budget] + [None] * (self.depth - 1)
        else:
            budgets = [self.budget] * self.depth
        return plan_source(self.depth, budgets)

    @property
    def x(self) -> int:
        return self.budget if self.series == "budget" else self.depth


def sizes(quick: bool) -> list[Size]:
    top = 4 if quick else 8
    return ([Size("budget", budget, 3) for budget in range(top + 1)]
            + [Size("depth", 2, depth) for depth in range(1, top + 1)]
            + [Size("nested", 1, depth) for depth in range(1, top + 1)])


# -- measuring ------------------------------------------------------------------------------------

@dataclass
class Run:
    states: int
    paths: int
    cache_hits: int
    paths_represented: int
    seconds: float
    complete: bool
    findings: int


def measure(source: str, cache: bool, time_limit: float) -> Run:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plan.lisp"
        path.write_text(source)
        options = CheckOptions(paths=[str(path)], plans=[f"{PACKAGE}::level-0"], cache=cache,
                               time_limit=time_limit, max_states=10_000_000,
                               max_steps=10_000_000_000)
        started = time.monotonic()
        document, _warnings = check(options)
        seconds = time.monotonic() - started
    (plan,) = document["plans"]
    stats = plan["stats"]
    return Run(stats["states"], stats["paths"], stats["cache_hits"], stats["paths_represented"],
               round(seconds, 3), not plan["incomplete_reasons"], len(plan["findings"]))


def run_all(chosen: list[Size], uncached_limit: float, cached_limit: float) -> list[dict]:
    rows, timed_out = [], set()
    for size in chosen:
        cached = measure(size.source(), True, cached_limit)
        uncached = None
        if size.series not in timed_out:
            uncached = measure(size.source(), False, uncached_limit)
            if not uncached.complete:
                timed_out.add(size.series)
        row = {**asdict(size), "cached": asdict(cached),
               "uncached": asdict(uncached) if uncached else None}
        rows.append(row)
        print(table_row(row), flush=True)
    return rows


# -- reporting ------------------------------------------------------------------------------------

HEADER = (f"{'series':7} {'budget':>6} {'depth':>5} | {'states':>7} {'paths':>6} {'hits':>6} "
          f"{'represented':>12} {'s':>7} | {'states':>8} {'paths':>8} {'s':>7}")


def table_row(row: dict) -> str:
    cached, uncached = row["cached"], row["uncached"]
    mark = "" if cached["complete"] else " (limit)"
    represented = count(cached["paths_represented"])
    left = (f"{row['series']:7} {row['budget']:>6} {row['depth']:>5} | {cached['states']:>7} "
            f"{cached['paths']:>6} {cached['cache_hits']:>6} {represented:>12} "
            f"{cached['seconds']:>7.2f}{mark}")
    if uncached is None:
        return left + " | (not run: a smaller size timed out)"
    over = "" if uncached["complete"] else " (timeout)"
    return (left + f" | {uncached['states']:>8} {uncached['paths']:>8} "
            f"{uncached['seconds']:>7.2f}{over}")


def count(number: int) -> str:
    return str(number) if number < 10**9 else f"{number:.3e}"


def growth_summary(rows: list[dict]) -> list[str]:
    """Per series: the degree of a power law through the cached states (log-log slope of the
    last two complete sizes) and the factor per step of the uncached states."""
    lines = []
    for series in dict.fromkeys(row["series"] for row in rows):
        points = [(row["budget"] + 1 if series == "budget" else row["depth"],
                   row["cached"]["states"]) for row in rows
                  if row["series"] == series and row["cached"]["complete"]]
        exact = [row["uncached"]["states"] for row in rows if row["series"] == series
                 and row["uncached"] and row["uncached"]["complete"]]
        parts = [f"{series}:"]
        if len(points) >= 2:
            (x0, y0), (x1, y1) = points[-2], points[-1]
            parts.append(f"cached states ~ n^{math.log(y1 / y0) / math.log(x1 / x0):.2f} "
                         f"and x{y1 / y0:.2f} at the last step")
        if len(exact) >= 2:
            parts.append(f"uncached states x{exact[-1] / exact[-2]:.2f} per step")
        lines.append(" ".join(parts))
    return lines


def plot(rows: list[dict], path: Path) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    series = list(dict.fromkeys(row["series"] for row in rows))
    figure, axes = plt.subplots(1, len(series), figsize=(5 * len(series), 4.2))
    for axis, name in zip(axes, series, strict=True):
        plot_series(axis, [row for row in rows if row["series"] == name], name)
    figure.suptitle("States explored: with the state cache vs. without (log scale)")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    return True


def plot_series(axis, rows: list[dict], name: str) -> None:
    xs = [Size(name, row["budget"], row["depth"]).x for row in rows]
    axis.plot(xs, [row["cached"]["states"] for row in rows], "o-", label="cache: states")
    done = [(x, row["uncached"]) for x, row in zip(xs, rows, strict=True) if row["uncached"]]
    axis.plot([x for x, run in done], [run["states"] for x, run in done], "s--",
              label="no cache: states")
    cut = [(x, run["states"]) for x, run in done if not run["complete"]]
    if cut:
        axis.plot(*zip(*cut, strict=True), "rx", markersize=10, label="no cache: time limit")
    axis.set_yscale("log")
    axis.set_xticks(xs)
    axis.set_xlabel("retry budget" if name == "budget" else "nesting depth")
    axis.set_title({"budget": "budget sweep (depth 3, counter per level)",
                    "depth": "depth sweep (one counter, budget 2)",
                    "nested": "depth sweep (counter per level, budget 1)"}[name])
    axis.legend(fontsize=8)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--uncached-limit", type=float, default=30.0)
    parser.add_argument("--cached-limit", type=float, default=300.0)
    parser.add_argument("--quick", action="store_true", help="sizes up to 4 only")
    parser.add_argument("--plot-only", action="store_true",
                        help="redraw the PNG from the last JSON, without measuring")
    arguments = parser.parse_args()
    if arguments.plot_only:
        plot(json.loads((OUT / "caching_growth.json").read_text())["rows"],
             OUT / "caching_growth.png")
        return
    print(" " * 22 + "| with the state cache" + " " * 26 + "| without the cache")
    print(HEADER)
    rows = run_all(sizes(arguments.quick), arguments.uncached_limit, arguments.cached_limit)
    summary = growth_summary(rows)
    print("\n".join(summary))
    OUT.mkdir(exist_ok=True)
    document = {"uncached_limit": arguments.uncached_limit,
                "cached_limit": arguments.cached_limit, "rows": rows, "summary": summary}
    (OUT / "caching_growth.json").write_text(json.dumps(document, indent=2) + "\n")
    drawn = plot(rows, OUT / "caching_growth.png")
    print(f"wrote {OUT / 'caching_growth.json'}"
          + (f" and {OUT / 'caching_growth.png'}" if drawn else " (no matplotlib: no PNG)"))


if __name__ == "__main__":
    main()
