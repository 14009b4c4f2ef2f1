"""A symbolic value stored into a list or an array is kept as it is (the builtins that store
it never look at it); one stored into a string ends the path as incomplete."""

from __future__ import annotations

from cram_sfi.explorer import evaluate_source


def outcomes(source: str) -> set[tuple[str, str]]:
    return {(outcome.kind, outcome.printed) for outcome in evaluate_source(source).outcomes}


def test_setf_car_stores_a_symbolic_value():
    assert outcomes("""(let ((x (list 1 2)))
                         (setf (car x) (sfi:sym-int "a"))
                         (if (> (car x) 3) 'big 'small))""") == {("value", "BIG"),
                                                                 ("value", "SMALL")}


def test_vector_push_extend_stores_a_symbolic_value():
    assert outcomes("""(let ((v (make-array 0 :adjustable t :fill-pointer 0)))
                         (vector-push-extend (sfi:sym-int "a") v)
                         (if (> (aref v 0) 3) 'big 'small))""") == {("value", "BIG"),
                                                                    ("value", "SMALL")}


def test_setf_aref_of_a_simple_vector_stores_a_symbolic_value():
    assert outcomes("""(let ((v (vector 1 2)))
                         (setf (aref v 0) (sfi:sym-value))
                         (length v))""") == {("value", "2")}


def test_a_symbolic_value_stored_into_a_string_is_incomplete():
    [(kind, _)] = outcomes("""(let ((s (make-string 2)))
                                (setf (char s 0) (sfi:sym-value))
                                s)""")
    assert kind == "incomplete"
