"""Output streams, files and the host on the machine: what the SBCL-differential cases
(tests/conformance/cases/output_streams.lisp and neighbours) cannot show, since SBCL runs one
path: per-path contents, worst-case answers, and the interfaces other stages use."""

from cram_sfi.explorer import evaluate_source
from cram_sfi.lisp.data import keyword, list_items
from cram_sfi.machine.builtins.environment import features_value
from cram_sfi.machine.state import linked_items


def printed_outcomes(source: str) -> set[str]:
    result = evaluate_source(source)
    assert result.complete, result.reasons
    return {outcome.printed for outcome in result.outcomes}


def test_string_stream_contents_are_per_path():
    source = """(let ((s (make-string-output-stream)))
                  (write-string "x" s)
                  (if (sfi:sym-bool "B") (write-string "a" s) (write-string "b" s))
                  (get-output-stream-string s))"""
    assert printed_outcomes(source) == {'"xa"', '"xb"'}


def test_closing_a_stream_on_one_path_leaves_it_open_on_the_other():
    source = """(let ((s (make-string-output-stream)))
                  (when (sfi:sym-bool "B") (close s))
                  (open-stream-p s))"""
    assert printed_outcomes(source) == {"T", "NIL"}


def test_y_or_n_p_answers_either_way():
    assert printed_outcomes("(if (y-or-n-p \"Go?\") :yes :no)") == {":YES", ":NO"}


def test_yes_or_no_p_answers_either_way():
    assert printed_outcomes("(if (yes-or-no-p) :yes :no)") == {":YES", ":NO"}


def test_standard_output_is_the_program_output():
    result = evaluate_source('(format t "a~a" 1) (write-line "b") (princ 2 *error-output*)')
    state = result.outcomes[0].result.state
    assert "".join(linked_items(state.output)) == "a1b\n2"


def test_format_t_inside_with_output_to_string_is_not_program_output():
    result = evaluate_source('(with-output-to-string (*standard-output*) (format t "x"))')
    state = result.outcomes[0].result.state
    assert state.output is None


def test_features_value_lists_features_as_keywords_in_name_order():
    value = features_value(frozenset({"SBCL", "ROS", "COMMON-LISP"}))
    assert list_items(value) == [keyword("COMMON-LISP"), keyword("ROS"), keyword("SBCL")]


def test_output_to_a_file_is_dropped_and_the_file_never_exists():
    source = """(with-open-file (s "/tmp/plan.log" :direction :output) (write-line "x" s))
                (probe-file "/tmp/plan.log")"""
    assert printed_outcomes(source) == {"NIL"}
