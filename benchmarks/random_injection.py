"""Random fault injection, the simulation-style baseline, against the exhaustive analysis.

    python benchmarks/random_injection.py [--plan NAME]... [--one-retry] [--time-limit SECONDS]
                                          [--factor N] [--max-seconds SECONDS]
                                          [--failure-rate P] [--seed N] [--out DIR]

For each high-level plan of examples/fetch_and_deliver, first the exhaustive analysis runs (with
the state cache, under --time-limit): its findings are the reference and its analysis time T is
the budget. Then the same plan is run again and again, each run one execution with random
outcomes, until it has produced every reference finding or until --factor x T (default 100 x T,
at most --max-seconds) has passed. Reported per plan: how many runs and how many seconds the
random runs needed to see every finding, and which findings they still missed after T and
after the whole budget.

How a random run works. The runs use cram-sfi's own machine, the model and the plan exactly as
the analysis does, with one change in the explorer: where the analysis follows every successor
of a fork, a random run follows one and forgets the others (a Python hook over
`Machine.run`). At an atomic action or a reasoning subroutine that may fail (the successors
that signal an injected failure), the run fails with probability --failure-rate (default 0.2),
with one of the failures chosen uniformly, and otherwise takes one of the successful outcomes
uniformly; at any other fork (a reasoning result such as a collision check being true or
false, a next solution or none) it chooses uniformly. This is what a simulation with random
faults does: one concrete outcome per action, drawn from a seeded pseudo-random generator
(Python's random.Random(--seed)), so a run is reproducible. The arguments stay symbolic, as in
the analysis, so a run stands for an execution in any world consistent with its choices.

--one-retry analyses a copy of the example with every retry budget above 1 cut to 1 (as the
tests do; the findings are the same and the analysis finishes for every plan). Writes
benchmarks/out/random_injection.json.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from cram_sfi.explorer.check import CheckOptions, check, load_session
from cram_sfi.explorer.plans import (
    CallWithSymbolicArguments,
    PerformSymbolicAction,
    resolve_plan,
)
from cram_sfi.machine.machine import Machine, display_name
from cram_sfi.machine.values import ConditionObject
from cram_sfi.model.runtime import SignalFailure
from table1 import EXAMPLE, OUT, TARGETS, Target, chosen_targets, finding_key

STEPS_PER_RUN = 5_000_000


# -- the exhaustive reference ---------------------------------------------------------------

def exhaustive(example: Path, target: Target, time_limit: float) -> dict:
    kind = "actions" if target.kind == "action" else "plans"
    options = CheckOptions(paths=[str(example)], time_limit=time_limit, max_states=10 ** 12,
                           max_steps=10 ** 15, **{kind: [target.target]})
    document, _warnings = check(options)
    [plan] = document["plans"]
    return {"findings": sorted(finding_key(f) for f in plan["findings"]),
            "seconds": plan["stats"]["seconds"], "complete": not plan["incomplete_reasons"],
            "states": plan["stats"]["states"]}


# -- random runs ----------------------------------------------------------------------------

class RandomRunner:
    """Runs one plan again and again, one random outcome at every fork."""

    def __init__(self, example: Path, target: Target, failure_rate: float, seed: int):
        kind = "actions" if target.kind == "action" else "plans"
        self.session = load_session(CheckOptions(paths=[str(example)],
                                                 **{kind: [target.target]}))
        self.initial = self.session.state.with_changes(node=self.start_node(target), env=())
        self.failure_rate = failure_rate
        self.random = random.Random(seed)
        self.steps = 0

    def start_node(self, target: Target):
        if target.kind == "action":
            return PerformSymbolicAction(target.target.upper(), {})
        return CallWithSymbolicArguments(resolve_plan(self.session, target.target).function, {})

    def run_once(self) -> str | None:
        """One execution; the finding it ends in, or None (it succeeded or was cut short)."""
        state, budget = self.initial, STEPS_PER_RUN
        while budget > 0:
            machine = Machine(self.session.image, self.session.solver, state)
            machine.checkpoints = False
            result = machine.run(budget)
            budget -= machine.steps
            self.steps += machine.steps
            if result.kind != "fork":
                return escaped_finding(result) if result.kind == "escaped" else None
            state = self.choose(result.successors)
        return None

    def choose(self, successors: tuple) -> object:
        failing = [s for s in successors if isinstance(s.node, SignalFailure)]
        succeeding = [s for s in successors if not isinstance(s.node, SignalFailure)]
        if failing and succeeding:
            pool = failing if self.random.random() < self.failure_rate else succeeding
            return self.random.choice(pool)
        return self.random.choice(successors)


def escaped_finding(result) -> str:
    """The finding key of an escaped condition, as the report names it (see table1)."""
    condition = result.condition
    origin, handlers = result.state.histories.get(condition, (None, ()))
    name = display_name(condition.cls.name) if isinstance(condition, ConditionObject) \
        else "UNKNOWN"

    def where(span) -> str:
        return f"{Path(span.file).name}:{span.line}" if span is not None else "?"

    return f"{name} @{where(origin)} [{','.join(where(h) for h in handlers)}]"


@dataclass
class Sampling:
    runs: int = 0
    seconds: float = 0.0
    seen: dict[str, tuple[int, float]] = field(default_factory=dict)  # finding -> (run, s)
    runs_at_budget: int = 0
    seen_at_budget: list[str] = field(default_factory=list)
    all_seen_after: tuple[int, float] | None = None


def sample(runner: RandomRunner, reference: set[str], budget: float, limit: float) -> Sampling:
    """Random runs until every reference finding was seen or `limit` seconds passed."""
    sampling, started = Sampling(), time.perf_counter()
    while sampling.seconds < limit:
        finding = runner.run_once()
        sampling.runs += 1
        sampling.seconds = time.perf_counter() - started
        if finding is not None and finding not in sampling.seen:
            sampling.seen[finding] = (sampling.runs, sampling.seconds)
        if sampling.seconds <= budget:
            sampling.runs_at_budget = sampling.runs
            sampling.seen_at_budget = sorted(sampling.seen)
        if reference <= set(sampling.seen):
            sampling.all_seen_after = (sampling.runs, sampling.seconds)
            break
    return sampling


# -- one plan -------------------------------------------------------------------------------

def compare(example: Path, target: Target, options) -> dict:
    reference = exhaustive(example, target, options.time_limit)
    budget = max(reference["seconds"], 0.001)
    limit = min(budget * options.factor, options.max_seconds)
    runner = RandomRunner(example, target, options.failure_rate, options.seed)
    sampling = sample(runner, set(reference["findings"]), budget, limit)
    expected = set(reference["findings"])
    return {
        "plan": target.name, "target": target.target, "analysis": reference,
        "budget_seconds": budget, "limit_seconds": limit, "runs": sampling.runs,
        "random_seconds": sampling.seconds, "steps": runner.steps,
        "runs_within_budget": sampling.runs_at_budget,
        "missed_within_budget": sorted(expected - set(sampling.seen_at_budget)),
        "missed_within_limit": sorted(expected - set(sampling.seen)),
        "beyond_the_analysis": sorted(set(sampling.seen) - expected),
        "all_seen_after_runs": sampling.all_seen_after[0] if sampling.all_seen_after else None,
        "all_seen_after_seconds":
            sampling.all_seen_after[1] if sampling.all_seen_after else None,
        "first_seen": {k: {"run": v[0], "seconds": round(v[1], 3)}
                       for k, v in sorted(sampling.seen.items())},
    }


def one_retry_copy(destination: Path) -> Path:
    """The example with every retry budget above 1 cut to 1 (lines unchanged)."""
    shutil.copytree(EXAMPLE, destination)
    for path in destination.rglob("*.lisp"):
        text = re.sub(r"\(([\w-]+-retries) (\d+)\)",
                      lambda m: f"({m.group(1)} {min(int(m.group(2)), 1)})", path.read_text())
        text = re.sub(r"(\(defparameter \*[\w-]+-retries\*) (\d+)",
                      lambda m: f"{m.group(1)} {min(int(m.group(2)), 1)}", text)
        path.write_text(text)
    return destination


# -- report ---------------------------------------------------------------------------------

def render(rows: list[dict]) -> str:
    header = (f"{'plan':<13}{'findings':>9}{'analysis':>10}{'runs in T':>11}{'missed in T':>12}"
              f"{'all seen after':>24}{'missed in budget':>17}{'budget':>10}")
    lines = [header, "-" * len(header)]
    for row in rows:
        analysis = row["analysis"]
        found = f"{len(analysis['findings'])}{'' if analysis['complete'] else '+'}"
        if row["all_seen_after_runs"] is not None:
            after = f"{row['all_seen_after_runs']:,} runs, {row['all_seen_after_seconds']:.2f} s"
        else:
            after = "never"
        lines.append(f"{row['plan']:<13}{found:>9}{row['budget_seconds']:>9.2f}s"
                     f"{row['runs_within_budget']:>11,}{len(row['missed_within_budget']):>12}"
                     f"{after:>24}{len(row['missed_within_limit']):>17}"
                     f"{row['limit_seconds']:>9.0f}s")
    lines.append("(findings: + marks an analysis cut short by its time limit, whose findings "
                 "are a lower bound; T: the analysis time; budget: the random runs' whole budget)")
    for row in rows:
        for finding in row["missed_within_limit"]:
            lines.append(f"  {row['plan']}: never seen: {finding}")
    return "\n".join(lines)


def parse(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="Random fault injection vs. the analysis.")
    parser.add_argument("--plan", action="append", default=[], metavar="NAME")
    parser.add_argument("--one-retry", action="store_true",
                        help="analyse the example with every retry budget above 1 cut to 1")
    parser.add_argument("--time-limit", type=float, default=600.0, metavar="SECONDS",
                        help="for the exhaustive analysis (default 600)")
    parser.add_argument("--factor", type=float, default=100.0,
                        help="random runs get this many times the analysis time (default 100)")
    parser.add_argument("--max-seconds", type=float, default=3600.0, metavar="SECONDS",
                        help="but at most this long per plan (default 3600)")
    parser.add_argument("--failure-rate", type=float, default=0.2, metavar="P")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, default=OUT, metavar="DIR")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    options = parse(argv)
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        example = one_retry_copy(Path(scratch, "fetch_and_deliver")) if options.one_retry \
            else EXAMPLE
        for target in chosen_targets(options.plan) if options.plan else TARGETS:
            print(f"  {target.name} ...", file=sys.stderr, flush=True)
            rows.append(compare(example, target, options))
    options.out.mkdir(parents=True, exist_ok=True)
    name = "random_injection_one_retry.json" if options.one_retry else "random_injection.json"
    document = {"benchmark": "random_injection", "one_retry": options.one_retry,
                "failure_rate": options.failure_rate, "seed": options.seed,
                "factor": options.factor, "plans": rows}
    (options.out / name).write_text(json.dumps(document, indent=2) + "\n")
    print(render(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
