"""Input only the host could give: the terminal and the user (docs/semantics.md, Reading)."""

from cram_sfi.explorer import evaluate_source


def outcomes(source):
    result = evaluate_source(source)
    assert result.complete, result
    return sorted(f"{outcome.kind}: {outcome.printed}" for outcome in result.outcomes)


def test_y_or_n_p_may_be_answered_either_way():
    assert outcomes('(if (y-or-n-p "Grasp ~a?" :cup) :yes :no)') == ["value: :NO", "value: :YES"]


def test_yes_or_no_p_may_be_answered_either_way():
    assert sorted(outcomes("(if (yes-or-no-p) :yes :no)")) == ["value: :NO", "value: :YES"]


def test_the_question_is_checked_as_format_reads_it():
    assert outcomes('(y-or-n-p "~a")') == ["condition: COMMON-LISP:ERROR"]


def test_reading_from_the_terminal_meets_the_end_of_file():
    assert outcomes("(handler-case (read-line t) (end-of-file () :no-input))") == [
        "value: :NO-INPUT"]


def test_read_time_code_that_forks_leaves_the_path_incomplete():
    result = evaluate_source('(read-from-string "#.(if (sfi:sym-bool) 1 2)")')
    assert not result.complete
    assert [outcome.kind for outcome in result.outcomes] == ["incomplete"]
