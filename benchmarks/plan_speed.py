"""Where an analysis of the example's plans spends its time: quick, in one process.

    python benchmarks/plan_speed.py [--plan NAME]... [--forks-between-lookups N] [--repeat N]

For each plan (ours: navigate, search-for-object, ...; `@accessing` for an action type;
default: the eight of Table 1), the CPU seconds of the analysis alone (loading excluded),
states, cache hits, and how many fingerprints were taken and the CPU seconds they took. For
measuring a change to the machine or the cache before and after (`--repeat`: the fastest of N
analyses, for a steadier figure); benchmarks/table1.py is the
full benchmark (each analysis in its own process, with and without the cache, memory).
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

from cram_sfi.explorer import cache
from cram_sfi.explorer.check import CheckOptions, load_session
from cram_sfi.explorer.plans import action_target, analyse, resolve_plan

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "fetch_and_deliver"
PLANS = ["navigate", "turn-towards", "search-for-object", "deliver", "@accessing", "@sealing",
         "fetch", "transport"]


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


def measure(name: str, forks_between_lookups: int | None, repeat: int) -> str:
    session = load_session(CheckOptions(paths=[str(EXAMPLE)]))
    if forks_between_lookups is not None:
        session.limits = dataclasses.replace(session.limits,
                                             forks_between_lookups=forks_between_lookups)
    if name.startswith("@"):
        target = action_target(session, name[1:])
    else:
        target = resolve_plan(session, name)
    runs = [timed_analysis(session, target) for _ in range(repeat)]
    seconds, exploration, clock = min(runs, key=lambda run: run[0])
    return (f"{target.label:24} {seconds:8.2f} s  {exploration.states:>9,} states  "
            f"{exploration.cache_hits:>8,} hits  {clock.count:>8,} fingerprints "
            f"({clock.seconds:.2f} s)")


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
    options = parser.parse_args()
    for name in options.plan or PLANS:
        print(measure(name, options.forks_between_lookups, options.repeat), flush=True)


if __name__ == "__main__":
    main()
