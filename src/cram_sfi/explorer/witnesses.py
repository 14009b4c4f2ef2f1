"""Each finding's witness: the shortest of the paths that produce it, whatever the cache did.

The search's graph (search.py) has a node for every state taken from the worklist: tree edges
to the states its run reached, and an alias edge from a cache hit to the state it repeats.
Unfolded, the graph has exactly the paths an exploration without the cache takes. A path's
length is its number of witness steps (trace events). Of the paths that end in a finding's
results, the witness is one with the fewest steps; among those, the first in the order the
machine offers outcomes: where two such paths part, at a fork, the one taking the earlier
successor (the order in which a depth-first search without the cache meets them). So the
witness depends on the plan only, not on the cache or the search order.

A path through a cache hit was not run as one (after the hit, the steps are those of the state
it repeats): it is run again, taking the chosen successor at each fork, so that its trace and
its path condition, which give the witness's concrete values, belong to one execution.
"""

from __future__ import annotations

import time

from cram_sfi.machine.machine import RunResult

_NOT_REACHED = float("inf")


class Witnesses:
    def __init__(self, explorer, initial, graph: list, results: list[RunResult],
                 result_lengths: list[int], order: list[int]):
        self.explorer = explorer
        self.initial = initial
        self.graph = graph
        self.results = results
        self.result_lengths = result_lengths
        self.order = order                  # the nodes in a topological order
        self.fewest: list | None = None     # per node: fewest steps of a path to it
        self.aliased_by: dict[int, list[int]] | None = None
        self.result_nodes = {node.result: index for index, node in enumerate(graph)
                             if node.result is not None}

    def length(self, result: int) -> int:
        """The steps of the shortest path that ends in `result`."""
        node = self.result_nodes[result]
        return self._fewest()[node] + self.result_lengths[result] - self.graph[node].length

    def shortest(self, results: list[int], deadline: float | None = None) -> RunResult:
        """The result that ends the witness of these results (indices into the exploration's
        results), with the state of that path: run again when the path passes a cache hit
        (None when the deadline passes first)."""
        best = min(self.length(result) for result in results)
        targets = {self.result_nodes[result]: result for result in results
                   if self.length(result) == best}
        path = self._first_path(self._on_shortest_paths(targets), targets)
        ending = targets[path[-1][0]]
        original = self.results[ending]
        if not any(self.graph[node].alias is not None for node, _ in path):
            return original
        return self._replay(path, original, deadline)

    # -- the shortest paths ---------------------------------------------------------------------

    def _fewest(self) -> list:
        if self.fewest is None:
            graph = self.graph
            fewest = [_NOT_REACHED] * len(graph)
            if graph:
                fewest[0] = graph[0].length
            for index in self.order:
                steps, node = fewest[index], graph[index]
                for child in node.children:
                    candidate = steps + graph[child].length - node.length
                    if candidate < fewest[child]:
                        fewest[child] = candidate
                if node.alias is not None and steps < fewest[node.alias]:
                    fewest[node.alias] = steps
            self.fewest = fewest
        return self.fewest

    def _tight(self, parent: int, child: int) -> bool:
        """The tree edge parent -> child is on a shortest path to the child."""
        fewest, graph = self.fewest, self.graph
        return fewest[parent] + graph[child].length - graph[parent].length == fewest[child]

    def _on_shortest_paths(self, targets: dict[int, int]) -> set[int]:
        """The nodes on some shortest path to a target (walking back along tight edges)."""
        if self.aliased_by is None:
            self.aliased_by = {}
            for index, node in enumerate(self.graph):
                if node.alias is not None:
                    self.aliased_by.setdefault(node.alias, []).append(index)
        fewest = self.fewest
        marked: set[int] = set()
        pending = list(targets)
        while pending:
            index = pending.pop()
            if index in marked:
                continue
            marked.add(index)
            parent = self.graph[index].parent
            if parent is not None and self._tight(parent, index):
                pending.append(parent)
            pending.extend(source for source in self.aliased_by.get(index, ())
                           if fewest[source] == fewest[index])
        return marked

    def _first_path(self, marked: set[int], targets: dict[int, int]) -> list[tuple[int, int]]:
        """From the root, at each fork the first successor still on a shortest path: the path
        as (node, position of the successor taken) pairs, an alias hop with position -1."""
        path = []
        index = 0
        while index not in targets:
            node = self.graph[index]
            if node.alias is not None:
                path.append((index, -1))
                index = node.alias
                continue
            position = next((position for position, child in enumerate(node.children)
                             if child in marked and self._tight(index, child)), None)
            if position is None:  # not reached from the root (the graph has a cycle)
                return [(target, -1) for target in sorted(targets)[:1]]
            path.append((index, position))
            index = node.children[position]
        path.append((index, -1))
        return path

    # -- running a path again -------------------------------------------------------------------

    def _replay(self, path: list[tuple[int, int]], original: RunResult,
                deadline: float | None) -> RunResult | None:
        """Run the path again from the initial state; the original result (the path the
        exploration ran) if the run does not go where the graph says."""
        state = self.initial

        def in_time() -> bool:
            return deadline is None or time.monotonic() < deadline

        for _node, position in path[:-1]:
            if position < 0:  # a cache hit: the same state as the one it repeats
                continue
            result, _ = self.explorer.run_state(state, self.explorer.limits.max_steps, in_time)
            if not in_time():
                return None
            successors = result.successors if result.kind == "fork" else \
                (result.state,) if result.kind == "checkpoint" else ()
            if position >= len(successors):
                return original
            state = successors[position]
        if original.kind == "cycle":
            return RunResult("cycle", state, value=original.value)
        result, _ = self.explorer.run_state(state, self.explorer.limits.max_steps, in_time)
        if not in_time():
            return None
        return result if result.kind == original.kind else original
