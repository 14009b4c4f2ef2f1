"""Loading speed on the real CRAM tree: the fetch-and-deliver plans with every system they
depend on, loaded as `cram-sfi check` loads them (CPU seconds, the prelude apart), and reading
every .lisp file of the tree (lines per CPU second).

Usage: CRAM_ROOT=path/to/cram python benchmarks/load_speed.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

from cram_sfi.explorer import Session
from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.loader.systems import system_search
from cram_sfi.reader import Reader, ReaderError

FETCH_DELIVER = "cram_pr2/cram_pr2_fetch_deliver_plans/cram-pr2-fetch-deliver-plans.asd"


def load_seconds(root: Path) -> tuple[float, int, int, list[str]]:
    """CPU seconds to load the fetch-and-deliver system with its dependencies; the files and
    top-level forms loaded and the load errors."""
    session = Session()
    start = time.process_time()
    loaded = session.load([str(root / FETCH_DELIVER)], systems=system_search([str(root)], []))
    seconds = time.process_time() - start
    forms = sum(len(source.forms) for source in loaded.files)
    errors = [str(d) for d in loaded.diagnostics if d.severity == "error"]
    return seconds, len(loaded.files), forms, errors


def reading_speed(root: Path) -> tuple[int, float, int]:
    """Lines of every .lisp file of the tree, the CPU seconds to read them (without running
    anything: `#.` and reader macros are errors here, counted), and the files with one."""
    files = sorted(root.rglob("*.lisp"))
    texts = [(str(path), path.read_text(errors="replace")) for path in files]
    lines = sum(text.count("\n") + 1 for _path, text in texts)
    refused = 0
    start = time.process_time()
    for path, text in texts:
        try:
            for _form in Reader(text, path, PackageRegistry()):
                pass
        except ReaderError:
            refused += 1
    return lines, time.process_time() - start, refused


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs; the median is shown")
    options = parser.parse_args()
    root = Path(os.environ["CRAM_ROOT"])
    runs = [load_seconds(root) for _ in range(options.repeat)]
    seconds = statistics.median(run[0] for run in runs)
    _, files, forms, errors = runs[0]
    print(f"fetch-and-deliver with its dependencies: {files} files, {forms} top-level forms "
          f"loaded in {seconds:.2f} CPU s (median of {options.repeat}); "
          f"{len(errors)} load error(s)")
    for error in errors:
        print(f"  {error}")
    lines, read_seconds, refused = reading_speed(root)
    print(f"reading every .lisp file of the tree: {lines:,} lines in {read_seconds:.2f} CPU s, "
          f"{lines / read_seconds:,.0f} lines/s ({refused} files stop at code the reader "
          f"would have to run)")


if __name__ == "__main__":
    main()
