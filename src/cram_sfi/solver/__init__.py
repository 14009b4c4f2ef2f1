"""Path conditions and the feasibility solver: fast paths first, z3 for the rest.

A `PathCondition` is immutable: adding a constraint returns a new one sharing the old. Besides the
list of constraints it keeps, for every integer variable constrained only by simple atoms
(`x OP k`), the exact set of values still possible (`Domain`); queries that are atoms over such a
variable, or that share no variable with the path condition, are decided without z3.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import immutables
import z3

from cram_sfi.solver.terms import Atom, Sym, axioms


@dataclass(frozen=True, slots=True)
class Domain:
    """The integers in [low, high] (None: unbounded) minus `excluded`."""

    low: int | None = None
    high: int | None = None
    excluded: frozenset[int] = frozenset()

    def restrict(self, atom: Atom) -> Domain:
        k, low, high, excluded = atom.constant, self.low, self.high, self.excluded
        if not isinstance(k, int):  # an object: only == and != a literal
            if atom.op == "!=":
                return Domain(low, high, excluded | {k})
            if low is not None and low != k:
                return Domain(low, k, excluded)  # two different literals: empty
            return Domain(k, k, excluded)
        if atom.op == "==":
            return Domain(k, k, excluded) if self.contains(k) else Domain(1, 0)
        if atom.op == "!=":
            return Domain(low, high, excluded | {k})
        if atom.op in ("<", "<="):
            bound = k - 1 if atom.op == "<" else k
            return Domain(low, bound if high is None else min(high, bound), excluded)
        bound = k + 1 if atom.op == ">" else k
        return Domain(bound if low is None else max(low, bound), high, excluded)

    def contains(self, value: int) -> bool:
        return ((self.low is None or value >= self.low)
                and (self.high is None or value <= self.high)
                and value not in self.excluded)

    def is_empty(self) -> bool:
        if self.low is None or self.high is None:
            return False
        if not isinstance(self.low, int):  # an object equal to a literal
            return self.low != self.high or self.low in self.excluded
        if self.low > self.high:
            return True
        inside = sum(1 for value in self.excluded if self.low <= value <= self.high)
        return self.high - self.low + 1 <= inside


@dataclass(frozen=True, slots=True)
class PathCondition:
    """The constraints a path has assumed, newest first, with the exact integer domains."""

    constraints: tuple | None = None  # linked (constraint, older) chain, newest first
    domains: immutables.Map = field(default_factory=immutables.Map)
    # Variables that appear in some constraint that is not a simple atom.
    complex_variables: frozenset[str] = frozenset()

    def add(self, condition: Sym) -> PathCondition:
        atom = condition.atom
        domains, complex_variables = self.domains, self.complex_variables
        if atom is not None and atom.variable not in complex_variables:
            current = domains.get(atom.variable, Domain())
            domains = domains.set(atom.variable, current.restrict(atom))
        else:
            complex_variables = complex_variables | condition.variables
        return PathCondition((condition, self.constraints), domains, complex_variables)

    def __iter__(self):
        """The constraints, newest first."""
        chain = self.constraints
        while chain is not None:
            constraint, chain = chain
            yield constraint

    def variables(self) -> frozenset[str]:
        return frozenset(self.domains.keys()) | self.complex_variables

    def terms(self) -> list[z3.BoolRef]:
        return [c.term for c in reversed(list(self))]


@dataclass
class SolverStats:
    queries: int = 0
    z3_calls: int = 0


class Solver:
    """Decides whether a condition can hold on a path. Counts queries and z3 calls."""

    def __init__(self) -> None:
        self.stats = SolverStats()
        self._cache: dict[tuple[int, ...], tuple[bool, list[z3.BoolRef]]] = {}

    def feasible(self, path: PathCondition, condition: Sym) -> bool:
        """Can `condition` (a boolean Sym) be true together with `path`?"""
        self.stats.queries += 1
        decided = _decide_by_domains(path, condition)
        if decided is not None:
            return decided
        sliced = _slice(path, condition.variables)
        return self._z3_satisfiable([c.term for c in sliced] + [condition.term] + axioms())

    def z3_model(self, path: PathCondition) -> z3.ModelRef | None:
        """One model of the path (a concrete execution), None if it has none."""
        solver = z3.Solver()
        solver.add(*path.terms(), *axioms())
        self.stats.z3_calls += 1
        return solver.model() if solver.check() == z3.sat else None

    def _z3_satisfiable(self, terms: list[z3.BoolRef]) -> bool:
        key = tuple(sorted(term.get_id() for term in terms))
        cached = self._cache.get(key)
        if cached is None:
            self.stats.z3_calls += 1
            solver = z3.Solver()
            solver.add(*terms)
            verdict = solver.check()
            if verdict == z3.unknown:
                raise SolverUnknown(str(terms))
            # The terms are kept with the answer: z3 gives a freed term's id to a new one.
            cached = self._cache[key] = (verdict == z3.sat, terms)
        return cached[0]


class SolverUnknown(Exception):
    """z3 could not decide a query; the path is reported incomplete."""


def _decide_by_domains(path: PathCondition, condition: Sym) -> bool | None:
    atom = condition.atom
    if atom is not None and atom.variable not in path.complex_variables:
        return not path.domains.get(atom.variable, Domain()).restrict(atom).is_empty()
    if (atom is not None or condition.literal) and _independent(path, condition):
        return True
    return None


def _independent(path: PathCondition, condition: Sym) -> bool:
    """No constraint of the path mentions the condition's variables."""
    for variable in condition.variables:
        if variable in path.domains or variable in path.complex_variables:
            return False
    return True


def _slice(path: PathCondition, variables: frozenset[str]) -> list[Sym]:
    """The constraints connected to `variables` through shared variables."""
    wanted = set(variables)
    remaining = list(path)
    chosen: list[Sym] = []
    changed = True
    while changed:
        changed = False
        for constraint in list(remaining):
            if constraint.variables & wanted:
                chosen.append(constraint)
                wanted |= constraint.variables
                remaining.remove(constraint)
                changed = True
    return chosen
