"""What only the host can answer (random numbers, the clock, sleeping): any answer in range."""

from __future__ import annotations

from cram_sfi.explorer import evaluate_source


def outcomes(source: str) -> list[str]:
    return [o.printed for o in evaluate_source(source).outcomes]


def test_random_integer_may_be_any_integer_below_its_limit():
    assert outcomes("(case (random 3) (0 :zero) (1 :one) (2 :two) (t :outside))") \
        == [":ZERO", ":ONE", ":TWO"]


def test_random_integer_is_never_negative_nor_at_its_limit():
    assert outcomes("(let ((r (random 10))) (if (or (< r 0) (>= r 10)) :outside :inside))") \
        == [":INSIDE"]


def test_random_float_is_a_number_below_its_limit():
    assert outcomes("(let ((r (random 1.0))) (if (and (numberp r) (<= 0 r) (< r 1)) :in :out))"
                    ) == [":IN"]


def test_random_of_a_non_positive_limit_is_a_type_error():
    assert outcomes("(handler-case (random 0) (type-error () :type-error))") == [":TYPE-ERROR"]


def test_random_accepts_a_random_state():
    assert outcomes("(if (< (random 5 (make-random-state t)) 5) :below :not)") == [":BELOW"]


def test_random_of_a_symbolic_limit_ends_the_path_as_incomplete():
    result = evaluate_source("(random (sfi:sym-int))")
    assert not result.complete and any("RANDOM" in reason for reason in result.incomplete_reasons)


def test_random_state_is_a_random_state():
    assert outcomes("(list (random-state-p *random-state*) (typep *random-state* 'random-state))"
                    ) == ["(T T)"]


def test_universal_time_is_any_non_negative_integer():
    source = "(let ((now (get-universal-time))) (if (and (integerp now) (>= now 0)) :ok :no))"
    assert outcomes(source) == [":OK"]


def test_internal_times_are_non_negative_integers_that_may_differ():
    source = """(let ((start (get-internal-real-time)) (run (get-internal-run-time)))
                  (list (if (>= start 0) :ok :no) (if (>= run 0) :ok :no)
                        (if (= start (get-internal-real-time)) :same :later)))"""
    assert outcomes(source) == ["(:OK :OK :SAME)", "(:OK :OK :LATER)"]


def test_decoded_time_fields_are_in_their_ranges():
    source = """(multiple-value-bind (s m h date month year day) (get-decoded-time)
                  (when (and (<= 0 s 59) (<= 0 m 59) (<= 0 h 23) (<= 1 date 31) (<= 1 month 12)
                       (>= year 1900) (<= 0 day 6)) :in-range))"""
    assert outcomes(source) == [":IN-RANGE"]


def test_sleep_returns_nil_at_once():
    assert outcomes("(sleep 10)") == ["NIL"]


def test_sleep_of_a_negative_time_is_a_type_error():
    assert outcomes("(handler-case (sleep -1) (type-error () :type-error))") == [":TYPE-ERROR"]


def test_cpl_sleep_still_returns_nil():
    assert outcomes("(cpl:sleep 1)") == ["NIL"]


def test_time_evaluates_its_form_and_prints_nothing():
    result = evaluate_source("(time (values 1 2))")
    assert [o.printed for o in result.outcomes] == ["1"]
