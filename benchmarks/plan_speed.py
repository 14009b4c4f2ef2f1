"""Where an analysis of the example's plans spends its time: quick, in one process.

    python benchmarks/plan_speed.py [--plan NAME]... [--forks-between-lookups N] [--repeat N]
                                    [--cram] [--max-steps N] [--no-summaries]

For each plan (ours: navigate, search-for-object, ...; `@accessing` for an action type;
default: the eight of Table 1), the CPU seconds of the analysis alone (loading excluded),
states, cache hits, machine steps, calls replayed from summaries, and how many fingerprints
were taken and the CPU seconds they took. For measuring a change to the machine or the cache
before and after (`--repeat`: the fastest of N analyses, for a steadier figure);
benchmarks/table1.py is the full benchmark (each analysis in its own process, with and without
the cache, memory).

`--cram`: CRAM's real fetch-and-deliver plans instead (CRAM_ROOT names the CRAM tree, loaded as
`cram-sfi check --systems $CRAM_ROOT ... --assume-unknown` loads it); the plans are then action
types (navigating, searching, ...; default: the eight of Table 1), and benchmarks/real_table1.py
is the full benchmark. `--max-steps` lowers the step limit, to measure a part of a long analysis.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time
from pathlib import Path

from cram_sfi.explorer import cache
from cram_sfi.explorer.check import CheckOptions, load_session
from cram_sfi.explorer.plans import action_target, analyse, resolve_plan

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "fetch_and_deliver"
PLANS = ["navigate", "turn-towards", "search-for-object", "deliver", "@accessing", "@sealing",
         "fetch", "transport"]
CRAM_ACTIONS = ["navigating", "turning-towards", "searching", "delivering", "accessing",
                "sealing", "fetching", "transporting"]
CRAM_SYSTEM = Path("cram_pr2", "cram_pr2_fetch_deliver_plans", "cram-pr2-fetch-deliver-plans.asd")


class FingerprintClock:
    """Counts the fingerprints taken and the CPU time they take."""

    def __init__(self):
        self.count, self.seconds = 0, 0.0
        self.original = cache.Fingerprinter.fingerprint

    def __enter__(self) -> FingerprintClock:
        clock, original = self, self.original

        def timed(fingerprinter, state):
            started = time.process_time()
            try:
                return original(fingerprinter, state)
            finally:
                clock.count += 1
                clock.seconds += time.process_time() - started

        cache.Fingerprinter.fingerprint = timed
        return self

    def __exit__(self, *exc_info) -> None:
        cache.Fingerprinter.fingerprint = self.original


def session_for(options) -> object:
    if options.cram:
        from cram_sfi.loader.systems import system_search

        root = os.environ.get("CRAM_ROOT")
        if not root:
            raise SystemExit("plan_speed: --cram needs CRAM_ROOT (the CRAM tree)")
        check_options = CheckOptions(paths=[str(Path(root, CRAM_SYSTEM))],
                                     systems=system_search([root], []), assume_unknown=True)
    else:
        check_options = CheckOptions(paths=[str(EXAMPLE)])
    return load_session(check_options)


def measure(name: str, options) -> str:
    session = session_for(options)
    changes = {"summaries": not options.no_summaries}
    if options.forks_between_lookups is not None:
        changes["forks_between_lookups"] = options.forks_between_lookups
    if options.max_steps is not None:
        changes["max_steps"] = options.max_steps
    session.limits = dataclasses.replace(session.limits, **changes)
    if options.cram or name.startswith("@"):
        target = action_target(session, name.removeprefix("@"))
    else:
        target = resolve_plan(session, name)
    runs = [timed_analysis(session, target) for _ in range(options.repeat)]
    seconds, exploration, clock = min(runs, key=lambda run: run[0])
    ending = "complete" if exploration.complete else "incomplete"
    return (f"{target.label:24} {seconds:8.2f} s  {exploration.states:>9,} states  "
            f"{exploration.cache_hits:>8,} hits  {exploration.steps:>11,} steps  "
            f"{exploration.summaries_replayed:>7,} replayed  {clock.count:>8,} fingerprints "
            f"({clock.seconds:.2f} s)  {exploration.paths:,} paths, {ending}")


def timed_analysis(session, target) -> tuple:
    """(CPU seconds, exploration, fingerprint clock) of one analysis."""
    with FingerprintClock() as clock:
        started = time.process_time()
        exploration = analyse(session, target).exploration
        return time.process_time() - started, exploration, clock


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", action="append", default=[], metavar="NAME")
    parser.add_argument("--forks-between-lookups", type=int, metavar="N")
    parser.add_argument("--repeat", type=int, default=1, metavar="N")
    parser.add_argument("--cram", action="store_true",
                        help="CRAM's real plans (CRAM_ROOT), by action type")
    parser.add_argument("--max-steps", type=int, metavar="N")
    parser.add_argument("--no-summaries", action="store_true")
    options = parser.parse_args()
    for name in options.plan or (CRAM_ACTIONS if options.cram else PLANS):
        print(measure(name, options), flush=True)


if __name__ == "__main__":
    main()
