"""How analysis time and explored states grow with the size of a fetch-and-deliver plan system.

    python benchmarks/scaling.py [--time-limit SECONDS] [--max-budget B] [--max-depth N]
                                 [--nesting-budget B] [--out DIR] [--no-plot]

The plan systems are generated from examples/fetch_and_deliver, so they keep its shape: the
same plans, handlers, atomic actions and model. Two series, each analysed with the state
cache and without it, every analysis in its own process under the same time limit (default
300 s); a series stops for one mode once that mode has not finished a size:

  budget   larger retry budgets: the example with every retry budget (relocations, placing
           poses, perception, regrasps, ...) set to B = 0, 1, 2, ...; the plan analysed is
           fetch.
  nesting  more nested plans: the example with every retry budget set to --nesting-budget
           (default 0) plus generated plans TIDY-UP-1 ... TIDY-UP-N. TIDY-UP-k performs
           fetching and delivering for object k, skipping the object (a clause for
           object-unfetchable that logs and returns) when it cannot be fetched, then performs
           tidying-up-(k-1): plans nested N deep, each running the example's fetching and
           delivering. The plan analysed is TIDY-UP-N.

Prints a table, writes benchmarks/out/scaling.json and draws benchmarks/out/scaling.png
(seconds and states against size, log scale; needs matplotlib).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
import tempfile
from pathlib import Path

from table1 import EXAMPLE, GIB, OUT, finished, run_in_subprocess

TABLE1 = Path(__file__).resolve().parent / "table1.py"


# -- generating plan systems ----------------------------------------------------------------

def with_budgets(destination: Path, budget: int) -> Path:
    """A copy of the example with every retry budget set to `budget`."""
    shutil.copytree(EXAMPLE, destination)
    for path in destination.rglob("*.lisp"):
        text = re.sub(r"\(([\w-]+-retries) \d+\)", rf"(\1 {budget})", path.read_text())
        text = re.sub(r"(\(defparameter \*[\w-]+-retries\*) \d+", rf"\g<1> {budget}", text)
        path.write_text(text)
    return destination


def tidy_up_source(level: int) -> str:
    """TIDY-UP-<level>: fetch and deliver object <level>, then tidy up the others."""
    rest = "" if level == 1 else f"""
  (exe:perform (desig:an action (type tidying-up-{level - 1})
                         (objects-location ?objects-location) (target ?target-location)
                         (arm ?arm)))"""
    return f"""
(cpl:def-cram-function tidy-up-{level} (?objects-location ?target-location ?arm)
  "Bring object {level} from ?OBJECTS-LOCATION to ?TARGET-LOCATION, then the other objects.
An object that cannot be fetched is skipped."
  (cpl:with-failure-handling
      ((common-fail:object-unfetchable (e)
         (roslisp:ros-warn (fd-plans tidy-up) "Skipping object {level}: ~a" e)
         (return)))
    (let ((?held (exe:perform (desig:an action (type fetching)
                                        (object (desig:an object (name item-{level})
                                                          (location ?objects-location)))
                                        (arm ?arm)))))
      (exe:perform (desig:an action (type delivering) (object ?held)
                             (target ?target-location) (arm ?arm))))){rest})
"""


def tidy_up_model(level: int) -> str:
    return f"""
[plans.tidying-up-{level}]
function = "fd-plans:tidy-up-{level}"
arguments = ["objects-location", "target", "arm"]
"""


def with_nesting(destination: Path, depth: int, budget: int) -> Path:
    """The example (budgets set to `budget`) plus TIDY-UP-1 ... TIDY-UP-<depth>."""
    with_budgets(destination, budget)
    plans = "".join(tidy_up_source(level) for level in range(1, depth + 1))
    (destination / "src" / "high-level" / "tidying-up.lisp").write_text(
        "(in-package :fd-plans)\n" + plans)
    with (destination / "cram-sfi.toml").open("a") as model:
        model.write("".join(tidy_up_model(level) for level in range(1, depth + 1)))
    return destination


# -- measuring ------------------------------------------------------------------------------

def measure(system: Path, plan: str, cache: bool, options) -> dict:
    spec = {"example": str(system), "kind": "plan", "target": plan, "cache": cache,
            "time_limit": options.time_limit, "memory_limit": options.memory_limit}
    return run_in_subprocess(spec, TABLE1)


def series(name: str, sizes: range, build, plan_of, options) -> list[dict]:
    points, stopped = [], {True: False, False: False}
    for size in sizes:
        for cache in (True, False):
            if stopped[cache]:
                continue
            with tempfile.TemporaryDirectory() as scratch:
                system = build(Path(scratch, "fetch_and_deliver"), size)
                result = measure(system, plan_of(size), cache, options)
            stopped[cache] = not finished(result)
            point = {"series": name, "size": size, "cache": cache, **result}
            print(f"  {name} {size} {'cache' if cache else 'no cache'}: {summary(point)}",
                  file=sys.stderr, flush=True)
            points.append(point)
        if all(stopped.values()):
            break
    return points


def summary(point: dict) -> str:
    if "states" not in point:
        return point["verdict"]
    state = "" if finished(point) else " (cut short)"
    return (f"{point['states']:,} states, {point['seconds']:.1f} s, "
            f"{point['peak_memory_bytes'] / GIB:.2f} GiB{state}")


# -- report ---------------------------------------------------------------------------------

def render(points: list[dict]) -> str:
    header = (f"{'series':<9}{'size':>5}{'cache':>7}{'verdict':>12}{'states':>12}{'paths':>10}"
              f"{'represented':>14}{'findings':>9}{'seconds':>10}{'memory':>10}")
    lines = [header, "-" * len(header)]
    for p in points:
        start = f"{p['series']:<9}{p['size']:>5}{'on' if p['cache'] else 'off':>7}"
        if "states" not in p:
            lines.append(f"{start}{p['verdict']:>12}")
            continue
        verdict = p["verdict"] if finished(p) else "time limit"
        lines.append(f"{start}{verdict:>12}{p['states']:>12,}{p['paths']:>10,}"
                     f"{represented(p):>14}{len(p['findings']):>9}{p['seconds']:>9.1f}s"
                     f"{p['peak_memory_bytes'] / GIB:>8.2f}Gi")
    return "\n".join(lines)


def represented(point: dict) -> str:
    value = point["paths_represented"]
    return f"{value:,}" if value < 10 ** 9 else f"{value:.2e}"


def plot(points: list[dict], path: Path) -> bool:
    try:
        import matplotlib
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): no plot", file=sys.stderr)
        return False
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(dict.fromkeys(p["series"] for p in points))
    figure, axes = plt.subplots(len(names), 2, figsize=(11, 4 * len(names)), squeeze=False)
    for row, name in enumerate(names):
        for column, (key, label) in enumerate((("seconds", "seconds"), ("states", "states"))):
            axis = axes[row][column]
            for cache in (True, False):
                draw(axis, [p for p in points if p["series"] == name and p["cache"] == cache
                            and "states" in p], key, "caching" if cache else "no caching")
            axis.set_yscale("log")
            axis.set_xlabel({"budget": "retry budget B", "nesting": "nested plans N"}[name])
            axis.set_ylabel(f"{label} (log)")
            axis.set_title(f"{name}: {label}", fontsize=10)
            axis.legend(fontsize=8)
    figure.suptitle("Scaling the fetch-and-deliver plans (open marker: cut short by the "
                    "time limit, a lower bound)", fontsize=10)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return True


def draw(axis, points: list[dict], key: str, label: str) -> None:
    sizes = [p["size"] for p in points]
    values = [max(p[key], 1e-3) for p in points]
    line = axis.plot(sizes, values, marker="o", label=label)[0]
    for p, value in zip(points, values, strict=True):
        if not finished(p):
            axis.plot([p["size"]], [value], marker="o", markerfacecolor="white",
                      color=line.get_color())


def parse(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="Scaling the fetch-and-deliver plans.")
    parser.add_argument("--time-limit", type=float, default=300.0, metavar="SECONDS")
    parser.add_argument("--max-budget", type=int, default=10, metavar="B")
    parser.add_argument("--max-depth", type=int, default=10, metavar="N")
    parser.add_argument("--nesting-budget", type=int, default=0, metavar="B")
    parser.add_argument("--memory-limit", type=float, default=8.0, metavar="GIB")
    parser.add_argument("--out", type=Path, default=OUT, metavar="DIR")
    parser.add_argument("--no-plot", action="store_true")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    options = parse(argv)
    points = series("budget", range(options.max_budget + 1), with_budgets,
                    lambda size: "fetch", options)
    points += series("nesting", range(1, options.max_depth + 1),
                     lambda path, size: with_nesting(path, size, options.nesting_budget),
                     lambda size: f"tidy-up-{size}", options)
    options.out.mkdir(parents=True, exist_ok=True)
    document = {"benchmark": "scaling", "time_limit": options.time_limit,
                "nesting_budget": options.nesting_budget, "points": points}
    (options.out / "scaling.json").write_text(json.dumps(document, indent=2) + "\n")
    print(render(points))
    if not options.no_plot and plot(points, options.out / "scaling.png"):
        print(f"\nwrote {options.out / 'scaling.json'} and {options.out / 'scaling.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
