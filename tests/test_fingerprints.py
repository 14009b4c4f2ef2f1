"""Fingerprints of single states (explorer/cache.py): sharing, atoms and cycles. Shape
numbers are those of one Fingerprinter, so each test compares the fingerprints of one."""

from __future__ import annotations

import immutables

from cram_sfi.explorer.cache import Fingerprinter
from cram_sfi.machine.state import empty_state
from cram_sfi.machine.values import Closure


def fingerprints(*values: object) -> list[tuple]:
    """The fingerprint of a state delivering each value, by one Fingerprinter."""
    fingerprinter = Fingerprinter(immutables.Map())
    return [fingerprinter.fingerprint(empty_state().with_changes(value=value))
            for value in values]


def self_reaching_closure() -> Closure:
    closure = Closure(print, None)
    closure.env = ((None, closure), 5)  # reaches itself through its environment's parent
    return closure


def test_a_structure_shared_twice_is_described_like_two_equal_copies():
    shared = (1, ("a", 2))
    first, second = fingerprints((shared, shared), ((1, ("a", 2)), (1, ("a", 2))))
    assert first == second


def test_different_atoms_give_different_fingerprints():
    first, second = fingerprints((1, 2), (1, 3))
    assert first != second


def test_equal_numbers_of_different_types_give_different_fingerprints():
    first, second = fingerprints((1,), (1.0,))
    assert first != second


def test_a_state_whose_structure_reaches_itself_is_not_cached():
    [described] = fingerprints(self_reaching_closure())
    assert described[0] == "not cached"


def test_a_state_that_is_not_cached_is_equal_to_no_other():
    closure = self_reaching_closure()
    first, second = fingerprints(closure, closure)
    assert first != second


def test_instances_of_different_structure_classes_give_different_fingerprints():
    from cram_sfi.lisp.data import Symbol
    from cram_sfi.machine.structures import StructureClass, StructureInstance
    from cram_sfi.machine.values import Location

    first, second = fingerprints(StructureInstance(StructureClass(Symbol("A")), Location(1)),
                                 StructureInstance(StructureClass(Symbol("B")), Location(1)))
    assert first != second
