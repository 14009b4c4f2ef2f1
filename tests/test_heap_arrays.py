"""Arrays that are not simple live in the heap: shared, changed in place, per path."""

from __future__ import annotations

import immutables

from cram_sfi.explorer import evaluate_source
from cram_sfi.explorer.cache import Fingerprinter
from cram_sfi.lisp.data import T
from cram_sfi.machine.builtins.heap_arrays import ArrayContents, HeapArray
from cram_sfi.machine.state import empty_state
from cram_sfi.machine.values import Location


def outcomes(source: str) -> set[str]:
    return {outcome.printed for outcome in evaluate_source(source).outcomes}


def test_forked_paths_each_see_their_own_pushes():
    assert outcomes("""
        (let ((v (make-array 0 :adjustable t :fill-pointer 0)))
          (vector-push-extend 0 v)
          (if (sfi:sym-bool)
              (vector-push-extend 1 v)
              (progn (vector-push-extend 2 v) (vector-push-extend 3 v)))
          (list (coerce v 'list) (length v)))""") == {"((0 1) 2)", "((0 2 3) 3)"}


def test_a_push_in_a_function_is_seen_by_its_caller():
    assert outcomes("""
        (defun add (item vector) (vector-push-extend item vector) nil)
        (let ((v (make-array 0 :element-type 'character :adjustable t :fill-pointer 0)))
          (add #\\a v) (add #\\b v)
          v)""") == {'"ab"'}


def fingerprints(*contents: ArrayContents) -> list[tuple]:
    """The fingerprints, by one Fingerprinter, of states delivering a vector with a fill
    pointer holding each of `contents`."""
    fingerprinter = Fingerprinter(immutables.Map())
    location = Location(1)
    array = HeapArray(location, T, 1, True)
    return [fingerprinter.fingerprint(empty_state().with_changes(
        value=array, heap=immutables.Map({location: each}))) for each in contents]


def test_fingerprints_of_heap_arrays_tell_their_contents_apart():
    first, second = fingerprints(ArrayContents((2,), (1, 2), 2), ArrayContents((2,), (1, 3), 2))
    assert first != second


def test_fingerprints_of_heap_arrays_tell_their_fill_pointers_apart():
    first, second = fingerprints(ArrayContents((2,), (1, 2), 1), ArrayContents((2,), (1, 2), 2))
    assert first != second


def test_fingerprints_of_heap_arrays_with_equal_contents_are_equal():
    first, second = fingerprints(ArrayContents((2,), (1, 2), 2), ArrayContents((2,), (1, 2), 2))
    assert first == second
