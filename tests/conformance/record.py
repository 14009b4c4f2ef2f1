"""Re-record expected.tsv: run every conformance case under SBCL and write its outcome.

Usage: python tests/conformance/record.py
"""

from __future__ import annotations

import sys

from cl_conformance import (
    EXPECTED,
    load_cases,
    parse_outcomes,
    run_driver,
    sbcl_path,
    sbcl_version,
)


def main() -> int:
    sbcl = sbcl_path()
    if sbcl is None:
        print("record.py: sbcl is not on PATH", file=sys.stderr)
        return 1
    cases = load_cases()
    output = run_driver(sbcl)
    outcomes = parse_outcomes(output)
    problems = [f"{c.name}: no outcome from the driver" for c in cases if c.name not in outcomes]
    # An unreadable object (#<FUNCTION ... {1001A2B3}>) prints differently on every run.
    problems += [f"{n}: unreadable value {o}" for n, o in outcomes.items() if "#<" in o]
    if problems:
        print("record.py: not recorded:\n  " + "\n  ".join(problems), file=sys.stderr)
        return 1
    header = f"# Recorded by record.py with {sbcl_version(sbcl)}; do not edit by hand.\n"
    EXPECTED.write_text(header + output, encoding="utf-8")
    print(f"record.py: {len(outcomes)} cases recorded in {EXPECTED}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
