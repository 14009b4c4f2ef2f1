"""The search: a worklist of states, each run until its path ends, forks or checkpoints.

With the state cache on (the default) the states taken from the worklist at checkpoints
(after a handler exits, a task returns, ...) are looked up by their fingerprint (cache.py), and
a state seen before is not explored again, since everything after it was already produced. The
successors of a fork are looked up only every few forks: they differ from each other by
the outcome just chosen and almost never meet a state seen before (under 1 % of the hits on
the example plans), while a fingerprint costs more than running to the next fork; looking up
one in every few still ends a cycle that passes no checkpoint. A loop that runs long without
forking stops at a checkpoint now and then too (machine.Machine.jumped), so that a loop that
comes back to the same state is found to be a cycle, and a long path honours the time limit.

The search keeps the graph of explored states (tree edges to successors, and an alias edge
from a cache hit to the state it repeats), so it can say exactly how many paths an
exploration without the cache would take, and how many of them end in each result, and which
of those paths is each finding's shortest witness (witnesses.py). A hit on a state's own
ancestor is a cycle: under the worst case the plan can repeat forever (an unbounded retry, or
a loop that never ends), reported instead of looped.
"""

from __future__ import annotations

import gc
import time
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass, field

from cram_sfi.machine.machine import Machine, RunResult
from cram_sfi.machine.shapes import tails_taken
from cram_sfi.machine.state import State


@dataclass(frozen=True)
class Limits:
    max_steps: int = 50_000_000       # machine steps over all paths
    max_states: int = 1_000_000       # states taken from the worklist
    time_limit: float | None = None   # seconds
    # time.monotonic() by which the exploration's report must be built: a run's time limit
    # shared among its plans (check.py); None: `time_limit` seconds after it begins
    deadline: float | None = None
    search: str = "dfs"               # "dfs" | "bfs"
    cache: bool = True                # the state cache (off: the paper's right-hand columns)
    summaries: bool = True            # summaries of calls (summaries.py)
    forks_between_lookups: int = 4    # fork successors not looked up in a row
    # of the time limit, the seconds kept for building the report (witnesses)
    reporting_reserve: float = 0.1
    # stop once this many paths have ended (None: explore them all)
    max_results: int | None = None


    def deadline_from(self, started: float) -> float | None:
        """When an exploration begun at `started` must have built its report."""
        if self.deadline is not None:
            return self.deadline
        return None if self.time_limit is None else started + self.time_limit


DEFAULT_LIMITS = Limits()


@dataclass
class Exploration:
    results: list[RunResult] = field(default_factory=list)
    # For each result, how many paths of the uncached exploration end in it.
    multiplicities: list[int] = field(default_factory=list)
    incomplete_reasons: list[str] = field(default_factory=list)
    states: int = 0
    steps: int = 0
    paths: int = 0
    solver_queries: int = 0
    solver_z3_calls: int = 0
    cache_hits: int = 0
    summaries_replayed: int = 0  # calls replayed from a summary (summaries.py)
    # Cache hits on an ancestor by a loop walking a lazily made list: each stands for the
    # loop's further rounds over longer lists, which the uncached path count leaves out.
    list_walks: int = 0
    paths_represented: int = 0   # paths an exploration without the state cache would take
    # the explored graph, to find each finding's shortest witness (witnesses.Witnesses)
    witnesses: object = field(default=None, repr=False)
    deadline: float | None = None  # time.monotonic() by which the report must be built

    @property
    def complete(self) -> bool:
        return not self.incomplete_reasons


@dataclass(slots=True)
class GraphNode:
    parent: int | None
    length: int                     # witness steps (trace events) of the node's state
    children: list[int] = field(default_factory=list)
    alias: int | None = None        # a cache hit: this node stands for that node's future
    result: int | None = None       # index into Exploration.results (a path ended here)


class Explorer:
    def __init__(self, image, solver, limits: Limits | None = None, on_progress=None):
        self.image = image
        self.solver = solver
        self.limits = limits or DEFAULT_LIMITS
        self.on_progress = on_progress

    def explore(self, initial: State, stop_at_first_escape: bool = False) -> Exploration:
        started = time.monotonic()
        history_observed = self.image.chain_history_observed
        with fewer_collections():
            exploration = self._explore(initial, stop_at_first_escape, started)
            if self.limits.cache and not history_observed and self.image.chain_history_observed:
                # States were merged on the understanding that no code looks at older members
                # of designator chains; some does, so explore again telling them apart.
                exploration = self._explore(initial, stop_at_first_escape, started)
        return exploration

    def _explore(self, initial: State, stop_at_first: bool, started: float) -> Exploration:
        from cram_sfi.explorer.witnesses import Witnesses

        exploration = Exploration(deadline=self.limits.deadline_from(started))
        queries, z3_calls = self.solver.stats.queries, self.solver.stats.z3_calls
        search = _Search(self, exploration, stop_at_first, started)
        try:
            search.run(initial)
        finally:
            exploration.solver_queries = self.solver.stats.queries - queries
            exploration.solver_z3_calls = self.solver.stats.z3_calls - z3_calls
            if search.summaries is not None:
                exploration.summaries_replayed = search.summaries.replayed
            order = search.count_paths()
            exploration.witnesses = Witnesses(self, initial, search.graph, exploration.results,
                                              search.result_lengths, order)
        return exploration

    def run_state(self, state: State, max_steps: int, in_time=lambda: True, summaries=None
                  ) -> tuple[RunResult, int]:
        """Run a state until its path ends, forks or checkpoints, in slices of steps so that
        a long path honours the time limit (`in_time`); the result and the steps taken."""
        steps = jumps = 0
        while True:
            machine = Machine(self.image, self.solver, state)
            machine.checkpoints = self.limits.cache
            machine.summaries = summaries
            machine.jumps = jumps  # one run, in slices: a loop's `go`s count over them all
            result = machine.run(max(1, min(_SLICE_STEPS, max_steps - steps)))
            steps, jumps = steps + machine.steps, machine.jumps
            if result.kind != "budget" or steps >= max_steps or not in_time():
                return result, steps
            state = result.state


_SLICE_STEPS = 20_000  # steps run between two looks at the clock


@contextmanager
def fewer_collections():
    """Run the cyclic garbage collector less often: loading and exploring make many small
    objects that live long (nodes, states, frames, the cache's memo) and almost no cycles, and
    with CPython's default thresholds collecting took a fifth of the analysis time
    (Transporting: 29.0 s -> 23.0 s, the same peak memory)."""
    thresholds = gc.get_threshold()
    gc.set_threshold(50_000, 20, 100)
    try:
        yield
    finally:
        gc.set_threshold(*thresholds)


class _Search:
    def __init__(self, explorer: Explorer, exploration: Exploration, stop_at_first: bool,
                 started: float):
        self.explorer = explorer
        self.limits = explorer.limits
        self.exploration = exploration
        self.stop_at_first = stop_at_first
        self.graph: list[GraphNode] = []
        self.result_lengths: list[int] = []  # witness steps of each result's state
        self.seen: dict[tuple, int] = {}
        self.tails: dict[int, int] = {}  # node -> tails_taken of its state (see `known`)
        self.summaries = None  # the CallSummaries of `run`
        self.started = started
        deadline = exploration.deadline
        self.stop_at = None if deadline is None else \
            started + (deadline - started) * (1 - self.limits.reporting_reserve)

    def run(self, initial: State) -> None:
        from cram_sfi.explorer.cache import Fingerprinter
        from cram_sfi.explorer.summaries import CallSummaries

        # Without the cache nothing is fingerprinted (but an unbounded retry needs the cache),
        # and the summaries make a Fingerprinter at their first call: making one walks every
        # global variable.
        fingerprinter = _Lazily(lambda: Fingerprinter(initial.globals, self.explorer.image))
        fingerprint = fingerprinter().fingerprint if self.limits.cache else None
        summaries = self.summaries = CallSummaries(fingerprinter) \
            if self.limits.summaries else None
        # (state, graph node, fork successors since the last lookup on this path)
        worklist: deque[tuple[State, int, int]] = deque(
            [(initial, self.add_node(None, _events_since(initial.trace, None)[0]), 0)])
        depth_first = self.limits.search == "dfs"
        exploration = self.exploration
        image = self.explorer.image
        history_observed = image.chain_history_observed
        while worklist:
            if self.limits.cache and image.chain_history_observed and not history_observed:
                return  # merged states may differ now: the explorer explores again (explore)
            if self.stop_at_first and any(r.kind == "escaped" for r in exploration.results[-1:]):
                return
            if self.limits.max_results is not None and \
                    len(exploration.results) >= self.limits.max_results:
                return
            if self.out_of_budget():
                return
            state, node, unchecked = worklist.pop() if depth_first else worklist.popleft()
            if self.limits.cache and unchecked == 0 and \
                    self.known(fingerprint(state), node, state):
                continue
            exploration.states += 1
            if self.explorer.on_progress is not None and exploration.states % 500 == 0:
                self.explorer.on_progress(exploration)
            result, steps = self.explorer.run_state(
                state, self.limits.max_steps - exploration.steps, self.in_time, summaries)
            exploration.steps += steps
            successors = self.record(result, node, unchecked, state)
            worklist.extend(reversed(successors) if depth_first else successors)

    def add_node(self, parent: int | None, length: int) -> int:
        self.graph.append(GraphNode(parent, length))
        if parent is not None:
            self.graph[parent].children.append(len(self.graph) - 1)
        return len(self.graph) - 1

    def known(self, key: tuple, node: int, state: State) -> bool:
        """A state seen before: alias this node to it (or report the cycle)."""
        earlier = self.seen.get(key)
        if earlier is None:
            self.seen[key] = node
            self.tails[node] = tails_taken(state.heap)
            return False
        self.exploration.cache_hits += 1
        if self.is_ancestor(earlier, node):
            if tails_taken(state.heap) > self.tails[earlier]:
                # each round walked further down a lazily made list: it ends with the list,
                # and every way out of the loop was explored from the earlier state
                self.exploration.list_walks += 1
                return True
            # its value: how many of the last witness steps repeat
            repeated = self.graph[node].length - self.graph[earlier].length
            self.add_result(RunResult("cycle", state, value=repeated), node,
                            self.graph[node].length)
        else:
            self.graph[node].alias = earlier
        return True

    def is_ancestor(self, ancestor: int, node: int) -> bool:
        current = self.graph[node].parent
        while current is not None:
            if current == ancestor:
                return True
            current = self.graph[current].parent
        return False

    def record(self, result: RunResult, node: int, unchecked: int, ran: State
               ) -> list[tuple[State, int, int]]:
        kind = result.kind
        if kind == "fork":
            unchecked = (unchecked + 1) % (self.limits.forks_between_lookups + 1)
            return [(successor, self.add_node(node, self.length_after(node, ran, successor)),
                     unchecked) for successor in result.successors]
        if kind == "checkpoint":
            return [(result.state, self.add_node(node, self.length_after(node, ran,
                                                                         result.state)), 0)]
        if kind == "budget":
            if self.in_time():
                self.exploration.incomplete_reasons.append(
                    f"step limit reached ({self.limits.max_steps} steps)")
            else:
                self.exploration.incomplete_reasons.append(self.time_reason())
        elif kind != "infeasible":
            self.add_result(result, node, self.length_after(node, ran, result.state))
            if kind == "incomplete":
                self.exploration.incomplete_reasons.append(result.reason)
        return []

    def add_result(self, result: RunResult, node: int, length: int) -> None:
        self.graph[node].result = len(self.exploration.results)
        self.exploration.results.append(result)
        self.result_lengths.append(length)
        self.exploration.paths += 1

    def length_after(self, node: int, ran: State, reached: State) -> int:
        """The witness steps of `reached`, a state the run of `node`'s state `ran` reached."""
        added, from_start = _events_since(reached.trace, ran.trace)
        return added if from_start else self.graph[node].length + added

    def in_time(self) -> bool:
        return self.stop_at is None or time.monotonic() < self.stop_at

    def time_reason(self) -> str:
        return f"time limit reached ({self.limits.time_limit:g} s)"

    def out_of_budget(self) -> bool:
        limits, exploration = self.limits, self.exploration
        reason = None
        if exploration.steps >= limits.max_steps:
            reason = f"step limit reached ({limits.max_steps} steps)"
        elif exploration.states >= limits.max_states:
            reason = f"state limit reached ({limits.max_states} states)"
        elif not self.in_time():
            reason = self.time_reason()
        if reason is not None:
            exploration.incomplete_reasons.append(reason)
        return reason is not None

    # -- counting the paths the cache stands for ------------------------------------------------

    def count_paths(self) -> list[int]:
        """How many root-to-end paths of the unfolded tree reach each result; the nodes in a
        topological order."""
        reaching, order = self.paths_reaching()
        multiplicities = [0] * len(self.exploration.results)
        for index, node in enumerate(self.graph):
            if node.result is not None:
                multiplicities[node.result] = reaching[index]
        self.exploration.multiplicities = multiplicities
        self.exploration.paths_represented = sum(multiplicities)
        return order

    def paths_reaching(self) -> tuple[list[int], list[int]]:
        """Forward counts over the graph, and the order they were made in: a topological
        order (Kahn's algorithm)."""
        graph = self.graph
        incoming = [0] * len(graph)
        for node in graph:
            for target in self.edges(node):
                incoming[target] += 1
        reaching = [0] * len(graph)
        if graph:
            reaching[0] = 1
        ready = [index for index, count in enumerate(incoming) if count == 0]
        order = []
        while ready:
            index = ready.pop()
            order.append(index)
            for target in self.edges(graph[index]):
                reaching[target] += reaching[index]
                incoming[target] -= 1
                if incoming[target] == 0:
                    ready.append(target)
        return reaching, order

    @staticmethod
    def edges(node: GraphNode) -> list[int]:
        return node.children + ([node.alias] if node.alias is not None else [])


class _Lazily:
    """A value made at the first call, the same one at every later call."""

    def __init__(self, make):
        self.make = make
        self.value = None

    def __call__(self):
        if self.value is None:
            self.value = self.make()
        return self.value


def _events_since(chain: object, older: object) -> tuple[int, bool]:
    """How many events the trace `chain` has before it reaches `older` (a trace it grew
    from), and False when it does not reach it (then: all its events)."""
    count = 0
    while chain is not older:
        if chain is None:
            return count, True
        chain = chain[1]
        count += 1
    return count, False
