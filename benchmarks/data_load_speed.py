"""Reading and loading plain data forms: megabytes of source per CPU second, for reading alone
and for loading as `cram-sfi check` loads a file (each form read, compiled and run).

A generated file of `(defparameter *row-N* '(N "text N" :key-N (1.5 N/7) #(a b c)))` forms,
the kind of data (fact tables, poses, object lists) plan systems carry.

Usage: python benchmarks/data_load_speed.py [--megabytes 5] [--repeat 3]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from cram_sfi.explorer import Session
from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.reader import read_all


def data_text(megabytes: float) -> str:
    rows = []
    size = 0
    number = 0
    while size < megabytes * 1_000_000:
        row = (f'(defparameter *row-{number}* \'({number} "text {number}" :key-{number} '
               f'(1.5 {number}/7) #(a b c)))\n')
        rows.append(row)
        size += len(row)
        number += 1
    return "".join(rows)


def reading_seconds(text: str) -> float:
    start = time.process_time()
    read_all(text, "data.lisp", PackageRegistry())
    return time.process_time() - start


def loading_seconds(path: Path) -> float:
    session = Session()
    start = time.process_time()
    loaded = session.load([str(path)])
    seconds = time.process_time() - start
    errors = [d for d in loaded.diagnostics if d.severity == "error"]
    assert not errors, errors[:3]
    return seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--megabytes", type=float, default=5.0)
    parser.add_argument("--repeat", type=int, default=3)
    options = parser.parse_args()
    text = data_text(options.megabytes)
    megabytes = len(text.encode()) / 1_000_000
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "data.lisp"
        path.write_text(text)
        reading = min(reading_seconds(text) for _ in range(options.repeat))
        loading = min(loading_seconds(path) for _ in range(options.repeat))
    forms = text.count("\n")
    print(f"{megabytes:.1f} MB, {forms} forms")
    print(f"reading: {reading:.2f} s CPU, {megabytes / reading:.2f} MB/s")
    print(f"loading: {loading:.2f} s CPU, {megabytes / loading:.2f} MB/s, "
          f"{loading / forms * 1e6:.0f} us per form")


if __name__ == "__main__":
    main()
