"""The CRAM tree's systems as cram-sfi resolves them: one row per system defined by an .asd
(CRAM's own, then the libraries of cram_3rdparty), each resolved alone with
`--systems $CRAM_ROOT`.

Usage: CRAM_ROOT=path/to/cram python benchmarks/cram_systems.py [--output FILE]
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
HEADER = ("| system | .asd | resolution | systems it needs: source / substitute / missing | "
          "missing | files |\n| --- | --- | --- | --- | --- | --- |")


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


def table_row(name: str, asd: Path, root: Path, systems: list[ResolvedSystem]) -> str:
    itself = next(system for system in systems if system.name == name)
    needed = [system for system in systems if system.name != name]
    counts = Counter(system.resolution for system in needed)
    missing = ", ".join(system.name for system in needed
                        if system.resolution is Resolution.MISSING)
    files = sum(len(system.files) for system in systems)
    return (f"| {name} | {asd.relative_to(root)} | {itself.resolution.value} | "
            f"{counts[Resolution.SOURCE]} / {counts[Resolution.SUBSTITUTE]} / "
            f"{counts[Resolution.MISSING]} | {missing} | {files} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="benchmarks/out/cram_systems.md")
    options = parser.parse_args()
    root = Path(os.environ["CRAM_ROOT"])
    reading = reading_time(root)
    start = time.perf_counter()
    own, libraries = cram_systems(root)
    elapsed = time.perf_counter() - start
    lines = [f"# CRAM's systems ({len(own)}) and its libraries' ({len(libraries)}) as cram-sfi "
             f"resolves them", "",
             f"Reading every .asd of the tree: {reading:.2f} s. Each system resolved alone with "
             f"`--systems {root}`: {elapsed:.2f} s for all.", ""]
    for title, rows in (("CRAM", own), (f"Libraries ({LIBRARIES})", libraries)):
        lines += [f"## {title}", "", HEADER,
                  *(table_row(name, asd, root, systems) for name, asd, systems in rows), ""]
    output = Path(options.output)
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text("\n".join(lines))
    print(f"read every .asd in {reading:.2f} s; resolved {len(own)} + {len(libraries)} systems "
          f"in {elapsed:.2f} s -> {output}")


if __name__ == "__main__":
    main()
