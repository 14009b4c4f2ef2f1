"""Lazy initialisation: a value nothing is known of (an unknown function's result) takes a shape
when an operation first needs one, forking over the shapes the operation tells apart, and keeps
it on the rest of its path."""

from __future__ import annotations

from cram_sfi.explorer import Session, evaluate_source
from cram_sfi.machine.shapes import MAX_DEPTH, MAX_LENGTH, needed_shape, shape_class_of_type


def evaluated(source: str):
    return evaluate_source(source, assume_unknown=True)


def outcomes(source: str) -> set[tuple[str, str]]:
    return {(outcome.kind, outcome.printed) for outcome in evaluated(source).outcomes}


def values(source: str) -> set[str]:
    result = evaluated(source)
    assert result.complete, result.incomplete_reasons
    assert all(outcome.kind == "value" for outcome in result.outcomes), result.outcomes
    return {outcome.printed for outcome in result.outcomes}


def test_an_unknown_value_used_as_a_list_is_nil_or_a_cons():
    assert values("(if (car (unknown-list)) :element :nil-or-nil-element)") \
        == {":ELEMENT", ":NIL-OR-NIL-ELEMENT"}


def test_an_unknown_list_searched_by_find_has_the_item_or_not():
    result = evaluated("(if (find :cad-model (unknown-properties) :key #'car) :found :absent)")
    assert {outcome.printed for outcome in result.outcomes if outcome.kind == "value"} \
        == {":FOUND", ":ABSENT"}
    assert all(f"after {MAX_LENGTH + 1} elements" in reason
               for reason in result.incomplete_reasons)


def test_a_value_keeps_its_shape_on_the_rest_of_its_path():
    assert values("""(let ((x (unknown-list)))
                       (car x)
                       (if (and (null x) (consp x)) :contradiction (if (null x) :nil :cons)))
                  """) == {":NIL", ":CONS"}


def test_a_type_test_before_the_shape_is_taken_is_kept():
    assert outcomes("(let ((x (unknown))) (if (numberp x) (car x) :not-a-number))") \
        == {("condition", "COMMON-LISP:TYPE-ERROR"), ("value", ":NOT-A-NUMBER")}


def test_an_unknown_value_in_arithmetic_is_a_number():
    assert values("(numberp (+ (unknown-distance) 1))") == {"T"}


def test_an_unknown_value_compared_takes_both_answers():
    assert values("(if (< (unknown-distance) 0.5) :near :far)") == {":NEAR", ":FAR"}


def test_atan_of_unknown_numbers_is_within_its_bounds():
    assert values("(if (<= -4 (atan (unknown-y) (unknown-x)) 4) :within :outside)") \
        == {":WITHIN"}


def test_sqrt_of_a_symbolic_number_is_not_negative():
    assert values("(if (minusp (sqrt (* (unknown-x) (unknown-x)))) :negative :not-negative)") \
        == {":NOT-NEGATIVE"}


def test_destructuring_an_unknown_value_takes_the_patterns_shape():
    assert values("""(destructuring-bind (a b) (unknown-pair)
                       (list (if a :a :no-a) (if b :b :no-b)))""") \
        == {"(:A :B)", "(:A :NO-B)", "(:NO-A :B)", "(:NO-A :NO-B)"}


def test_destructuring_an_unknown_value_with_an_optional_element_forks_on_its_length():
    assert values("(destructuring-bind (a &optional (b :none)) (unknown-list) a b)") \
        == {":NONE", "#<SYMBOLIC UNKNOWN-LIST.car!4>"}


def test_destructuring_an_unknown_value_takes_a_pattern_longer_than_the_walk_bound():
    names = " ".join(f"e{i}" for i in range(MAX_LENGTH + 8))
    (first_and_last,) = values(f"(destructuring-bind ({names}) (unknown-grounding) "
                               f"(declare (ignorable {names})) (list e0 e{MAX_LENGTH + 7}))")
    first, last = first_and_last.strip("()").split("> ")
    assert first.startswith("#<SYMBOLIC UNKNOWN-GROUNDING.car") and first + ">" != last


def test_funcall_of_an_unknown_value_calls_an_unknown_function():
    result = evaluated("(funcall (unknown-callback) 1 2)")
    assert result.complete and [o.kind for o in result.outcomes] == ["value"]
    assert "SFI-IMPL:UNKNOWN-CALLBACK.function" in result.unknown_functions


def test_a_method_is_chosen_for_an_unknown_value_by_each_specialised_class():
    assert outcomes("""(defclass arm () ())
                       (defclass gripper () ())
                       (defgeneric part-kind (part))
                       (defmethod part-kind ((part arm)) :arm)
                       (defmethod part-kind ((part gripper)) :gripper)
                       (case (part-kind (unknown-part))
                         (:arm :arm) (:gripper :gripper) (t :other))""") \
        == {("value", ":ARM"), ("value", ":GRIPPER"), ("value", ":OTHER")}


def test_an_instance_of_a_class_with_an_undefined_superclass_has_its_own_slots():
    assert values("""(defclass reasoning-world (world-of-a-library-not-loaded)
                       ((objects :initarg :objects :reader objects)))
                     (let ((world (make-instance 'reasoning-world :objects '(a b))))
                       (list (objects world) (if (slot-value world 'gravity) :some :none)))""") \
        == {"((A B) :SOME)", "((A B) :NONE)"}


def test_an_unknown_superclass_slot_reads_the_same_value_each_time():
    assert values("""(defclass reasoning-world (world-of-a-library-not-loaded) ())
                     (let ((world (make-instance 'reasoning-world)))
                       (eq (slot-value world 'lock) (slot-value world 'lock)))""") == {"T"}


def test_call_next_method_into_an_undefined_superclass_returns_an_unknown_value():
    result = evaluated("""(defclass reasoning-world (world-of-a-library-not-loaded) ())
                          (defgeneric state-of (world))
                          (defmethod state-of ((world reasoning-world)) (call-next-method))
                          (state-of (make-instance 'reasoning-world))""")
    assert result.complete
    assert [outcome.kind for outcome in result.outcomes] == ["value"]


def test_lazily_made_structure_nested_past_the_bound_is_incomplete_with_the_reason():
    access = "(unknown-tree)"
    for _ in range(MAX_DEPTH + 1):
        access = f"(car {access})"
    result = evaluated(access)
    assert not result.complete
    assert any(f"the bound is {MAX_DEPTH}" in reason for reason in result.incomplete_reasons)


def test_a_lazily_made_list_longer_than_the_bound_is_incomplete_with_the_reason():
    result = evaluated("(length (unknown-list))")
    lengths = {outcome.printed for outcome in result.outcomes if outcome.kind == "value"}
    assert lengths == {str(n) for n in range(MAX_LENGTH + 1)}
    assert any(f"after {MAX_LENGTH + 1} elements" in reason
               for reason in result.incomplete_reasons)


def test_a_load_time_form_that_forks_is_left_out_and_its_variable_is_unknown(tmp_path):
    source = tmp_path / "world.lisp"
    source.write_text("(defvar *world* (if (car (unknown-objects)) :full :empty))\n"
                      "(defun world () *world*)\n")
    session = Session()
    loaded = session.load([str(source)])
    assert [d.code for d in loaded.diagnostics if d.severity != "info"] \
        == ["unknown-load-outcome"]
    from cram_sfi.explorer import evaluate_in_session

    result = evaluate_in_session(session, "(world)", assume_unknown=True)
    assert [outcome.kind for outcome in result.outcomes] == ["value"]


def test_the_shape_an_argument_needs_is_what_sbcl_declares():
    assert needed_shape("CAR", 0) == "LIST"
    assert needed_shape("NTH", 0) == "INTEGER"
    assert needed_shape("+", 5) == "NUMBER"
    assert needed_shape("EQL", 0) is None


def test_a_type_error_names_the_shape_its_type_takes():
    assert shape_class_of_type("(UNSIGNED-BYTE 4)") == "INTEGER"
    assert shape_class_of_type("DOUBLE-FLOAT") == "NUMBER"
    assert shape_class_of_type("STRING") is None



def test_a_value_found_eql_to_a_float_is_that_float():
    assert values("(let ((x (unknown))) (if (eql x 1.5) (if (= (+ x 1) 2.5) :yes :no) :other))") \
        == {":YES", ":OTHER"}


def test_a_value_found_eql_to_a_float_is_no_integer():
    assert outcomes("(let ((x (unknown))) (if (eql x 1.5) (nth x '(a b)) :other))") \
        == {("condition", "COMMON-LISP:TYPE-ERROR"), ("value", ":OTHER")}


# -- hash tables -------------------------------------------------------------------------------

def test_an_unknown_hash_table_has_the_key_with_any_value_or_not():
    assert values("""(multiple-value-bind (value found) (gethash "torso" (unknown-table))
                       (if found (if (eq value (unknown-table)) :same :stored) :absent))""") \
        == {":SAME", ":STORED", ":ABSENT"}


def test_an_unknown_hash_table_answers_a_key_the_same_each_time():
    assert values("""(let ((table (unknown-table)))
                       (list (eq (gethash :a table) (gethash :a table))
                             (eq (nth-value 1 (gethash :a table))
                                 (nth-value 1 (gethash :a table)))))""") == {"(T T)"}


def test_an_unknown_hash_table_keeps_what_is_stored_and_removed():
    assert values("""(let ((table (unknown-table)))
                       (setf (gethash :a table) 1)
                       (remhash :b table)
                       (list (gethash :a table) (nth-value 1 (gethash :b table))))""") \
        == {"(1 NIL)"}


def test_counting_an_unknown_hash_table_is_incomplete_at_its_position():
    result = evaluated("(hash-table-count (unknown-table))")
    assert not result.complete
    assert any("HASH-TABLE-COUNT of a hash table whose entries are unknown" in reason
               for reason in result.incomplete_reasons)


def test_a_key_of_unknown_value_may_be_any_stored_key():
    assert values("""(let ((table (make-hash-table)))
                       (setf (gethash 1 table) :one)
                       (if (nth-value 1 (gethash (unknown-key) table)) :found :absent))""") \
        == {":FOUND", ":ABSENT"}


def test_a_key_of_unknown_value_is_in_no_empty_table():
    assert values("(nth-value 1 (gethash (unknown-key) (make-hash-table)))") == {"NIL"}
