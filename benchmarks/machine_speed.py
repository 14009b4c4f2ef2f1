"""Machine throughput and the cost of forking.

    python benchmarks/machine_speed.py

1. Steps per second on concrete, loop-heavy programs (a counting loop, naive fib, a dolist
   over a list with a closure), with the prelude loaded as in every analysis.
2. Forking: a state holding 10,000 live bindings (a rib of 10,000 variables and 10,000 heap
   cells) is forked 100,000 times at a symbolic branch; all successor states are kept alive, as
   a worklist would keep them. Reports the time per fork and the memory they take.
"""

from __future__ import annotations

import gc
import resource
import time
import tracemalloc

from cram_sfi.explorer import Session
from cram_sfi.lisp.data import lisp_list
from cram_sfi.machine.machine import Machine, _Stop
from cram_sfi.machine.nodes import Const, If
from cram_sfi.solver.terms import fresh_symbol

PROGRAMS = {
    "counting loop": """
        (defun count-to (n)
          (let ((i 0) (acc 0))
            (loop while (< i n) do (setq acc (+ acc i)) (incf i))
            acc))
        (count-to 300000)""",
    "naive fib": """
        (defun fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2)))))
        (fib 23)""",
    "mapcar and closures": """
        (let ((total 0))
          (dotimes (round 200 total)
            (dolist (x (mapcar (lambda (y) (* y round)) '(1 2 3 4 5 6 7 8 9 10)))
              (incf total x))))""",
}


def measure_steps() -> None:
    for name, source in PROGRAMS.items():
        session = Session()
        from cram_sfi.explorer import read_toplevel
        from cram_sfi.machine.nodes import TopLevelForms

        forms = read_toplevel(source, "<bench>", session.registry)
        started = time.perf_counter()
        exploration = session.run(TopLevelForms(tuple(forms)))
        seconds = time.perf_counter() - started
        print(f"{name:22} {exploration.steps:>10,} steps  {seconds:6.2f} s  "
              f"{exploration.steps / seconds:>12,.0f} steps/s")


def measure_forks(bindings: int = 10_000, forks: int = 100_000) -> None:
    session = Session()
    machine = Machine(session.image, session.solver, session.state)
    machine.env = ((), *range(bindings))
    for index in range(bindings):
        machine.allocate(lisp_list([index]))
    branch = If(Const(None), Const(1), Const(2))
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    kept = []
    started = time.perf_counter()
    for index in range(forks):
        condition = fresh_symbol("bool", f"b{index}")
        try:
            machine.fork_on(condition, branch.then, branch.otherwise, branch)
        except _Stop as stop:
            kept.extend(stop.result.successors)
    seconds = time.perf_counter() - started
    used = tracemalloc.get_traced_memory()[0] - before
    tracemalloc.stop()
    peak_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"forks: {forks:,} of a state with {bindings:,} bindings -> {len(kept):,} states "
          f"in {seconds:.2f} s ({seconds / forks * 1e6:.1f} us per fork); "
          f"memory held by them {used / 2**20:.1f} MiB; peak RSS {peak_rss:.0f} MiB")


if __name__ == "__main__":
    measure_steps()
    measure_forks()
