"""The CRAM tree's systems as cram-sfi resolves and loads them: one row per system defined by
an .asd (CRAM's own, then the libraries of cram_3rdparty), each resolved alone with
`--systems $CRAM_ROOT`, then (with --load) loaded alone in a fresh session as `check` loads
it: the outcome is `loads` (naming the operators of code not loaded whose top-level forms
were skipped, if any) or the first load error, and the CPU seconds it took; a system cram-sfi
substitutes is not loaded from source, and its row says so.

Usage: CRAM_ROOT=path/to/cram python benchmarks/cram_systems.py [--load] [--output FILE]
(default benchmarks/out/cram_systems.md)
"""

from __future__ import annotations

import argparse
import os
import time
from collections import Counter
from pathlib import Path

from cram_sfi.loader.model import Resolution, ResolvedSystem
from cram_sfi.loader.systems import (
    SearchDirectory,
    SystemRegistry,
    SystemResolver,
    asd_files_below,
)
from cram_sfi.reader import DEFAULT_FEATURES

LIBRARIES = "cram_3rdparty"
Row = tuple[str, Path, list[ResolvedSystem]]
SUBSTITUTED = ("substituted: its code needs threads, ROS, foreign code or the host, or the "
               "model stands in for it (docs/model.md, \"Built-in substitutes\", says which)")
HEADER = ("| system | .asd | resolution | systems it needs: source / substitute / missing | "
          "missing | files | load | seconds |\n| --- | --- | --- | --- | --- | --- | --- | --- |")


def cram_systems(root: Path) -> tuple[list[Row], list[Row]]:
    """(name, .asd, the systems resolved for it in load order, itself last) per system: CRAM's
    own, and those of the libraries."""
    registry = SystemRegistry(DEFAULT_FEATURES, [])
    registry.add_directory(SearchDirectory(root))
    own: list[Row] = []
    libraries: list[Row] = []
    for asd in asd_files_below(root):
        rows = libraries if LIBRARIES in asd.relative_to(root).parts else own
        for definition in registry.read(asd, given=False):
            resolver = SystemResolver(registry, DEFAULT_FEATURES, [])
            resolver.require(definition.name)
            rows.append((definition.name, asd, resolver.finish()))
    return own, libraries


def reading_time(root: Path) -> float:
    """Seconds to find and read every .asd of the tree (the registry of `--systems`)."""
    start = time.perf_counter()
    registry = SystemRegistry(DEFAULT_FEATURES, [])
    for asd in asd_files_below(root):
        registry.read(asd, given=False)
    return time.perf_counter() - start


def load_outcome(root: Path, name: str) -> tuple[str, float]:
    """`loads`, or the first load error, of the system `name` loaded alone as `check` loads
    it; and the CPU seconds loading took (the prelude excluded)."""
    from cram_sfi.explorer import Session
    from cram_sfi.loader.systems import system_search

    session = Session()
    start = time.process_time()
    loaded = session.load([], systems=system_search([str(root)], [name]))
    seconds = time.process_time() - start
    errors = [d for d in loaded.diagnostics if d.severity == "error"]
    if not errors:
        skipped = [d.message.split()[0] for d in loaded.diagnostics
                   if d.code == "unknown-operator"]
        return ("loads" + (f" (skipped top-level forms of {', '.join(skipped)})" if skipped
                           else "")), seconds
    where = errors[0].location or ""
    where = where.replace(str(root) + "/", "")
    return f"{where}: {errors[0].message}".replace("|", "\\|")[:300], seconds


def table_row(name: str, asd: Path, root: Path, systems: list[ResolvedSystem],
              load: bool) -> str:
    itself = next(system for system in systems if system.name == name)
    needed = [system for system in systems if system.name != name]
    counts = Counter(system.resolution for system in needed)
    missing = ", ".join(system.name for system in needed
                        if system.resolution is Resolution.MISSING)
    files = sum(len(system.files) for system in systems)
    outcome, seconds = load_outcome(root, name) if load and \
        itself.resolution is Resolution.SOURCE else ("", 0.0)
    if load and itself.resolution is Resolution.SUBSTITUTE:
        outcome = SUBSTITUTED
    return (f"| {name} | {asd.relative_to(root)} | {itself.resolution.value} | "
            f"{counts[Resolution.SOURCE]} / {counts[Resolution.SUBSTITUTE]} / "
            f"{counts[Resolution.MISSING]} | {missing} | {files} | {outcome} | "
            f"{seconds:.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="benchmarks/out/cram_systems.md")
    parser.add_argument("--load", action="store_true",
                        help="also load each system (a fresh session each; minutes)")
    options = parser.parse_args()
    root = Path(os.environ["CRAM_ROOT"])
    reading = reading_time(root)
    start = time.perf_counter()
    own, libraries = cram_systems(root)
    elapsed = time.perf_counter() - start
    lines = [f"# CRAM's systems ({len(own)}) and its libraries' ({len(libraries)}) as cram-sfi "
             f"resolves them", "",
             f"Reading every .asd of the tree: {reading:.2f} s. Each system resolved alone with "
             f"`--systems $CRAM_ROOT`: {elapsed:.2f} s for all.", ""]
    for title, rows in (("CRAM", own), (f"Libraries ({LIBRARIES})", libraries)):
        table = [table_row(name, asd, root, systems, options.load)
                 for name, asd, systems in rows]
        loads = sum("| loads" in row for row in table)
        substituted = sum(SUBSTITUTED in row for row in table)
        summary = [f"{loads} of {len(rows)} load with no error; {substituted} are never "
                   f"loaded from source (substituted); {len(rows) - loads - substituted} "
                   f"stop at a load error.", ""] if options.load else []
        lines += [f"## {title}", "", *summary, HEADER, *table, ""]
    output = Path(options.output)
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text("\n".join(lines))
    print(f"read every .asd in {reading:.2f} s; resolved {len(own)} + {len(libraries)} systems "
          f"in {elapsed:.2f} s -> {output}")


if __name__ == "__main__":
    main()
