"""Unreadable text gives a ReaderError naming where and what was expected, never another error."""

import pytest

from cram_sfi.diagnostics import InputError
from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.reader import ReaderError, read_all


def reader_error(text):
    with pytest.raises(ReaderError) as caught:
        read_all(text, "plan.lisp", PackageRegistry())
    return caught.value


def where(error):
    return error.span.line, error.span.column


@pytest.mark.parametrize(("text", "message", "line", "column"), [
    ("(defun f ()\n  (g)", "expected ')'", 1, 0),
    ("(a (b c)", "expected ')'", 1, 0),
    ("a)", "unmatched ')'", 1, 1),
    (")", "unmatched ')'", 1, 0),
])
def test_unbalanced_parentheses(text, message, line, column):
    error = reader_error(text)
    assert message in error.message
    assert where(error) == (line, column)


def test_unterminated_string_points_at_its_start():
    error = reader_error('(format t "oops)\n(more)')
    assert "expected '\"'" in error.message
    assert where(error) == (1, 10)


def test_unterminated_block_comment_points_at_its_start():
    error = reader_error("(a)\n#| open #| nested |# still open")
    assert "expected |#" in error.message
    assert where(error) == (2, 0)


@pytest.mark.parametrize("text", ["pkg:::x", "a:b:c", ":a:b"])
def test_too_many_colons(text):
    assert "too many colons" in reader_error(text).message


@pytest.mark.parametrize("text", ["pkg:", ":", "pkg::"])
def test_missing_symbol_name_after_the_colon(text):
    assert "no symbol name" in reader_error(text).message


def test_ratio_with_zero_denominator():
    assert "division by zero" in reader_error("(f 1/0)").message


def test_float_too_large():
    assert "too large" in reader_error("1e39").message
    assert "too large" in reader_error("1d309").message


def test_lone_dot_at_top_level():
    assert "lone '.'" in reader_error(".").message


@pytest.mark.parametrize("text", ["..", "..."])
def test_token_of_only_dots(text):
    assert "only dots" in reader_error(text).message


def test_nothing_before_the_dot():
    assert "nothing before '.'" in reader_error("( . a)").message


def test_nothing_after_the_dot():
    assert "nothing after '.'" in reader_error("(a . )").message


def test_more_than_one_element_after_the_dot():
    assert "more than one element after '.'" in reader_error("(a . b c)").message


def test_dot_in_a_vector():
    assert "#( )" in reader_error("#(a . b)").message


def test_read_time_evaluation_is_refused():
    error = reader_error("(defparameter *x* #.(+ 1 2))")
    assert "#." in error.message and "refused" in error.message
    assert where(error) == (1, 18)


@pytest.mark.parametrize("text", ["#z", "#;(a)", "#<object>", "# a"])
def test_unknown_dispatch(text):
    assert "unknown # syntax" in reader_error(text).message


def test_comma_outside_backquote():
    assert "comma is not inside a backquote" in reader_error("(a ,b)").message


def test_doubled_comma_inside_a_single_backquote():
    assert "comma is not inside a backquote" in reader_error("`(a ,,b)").message


def test_unknown_character_name():
    error = reader_error(r"#\Bogus")
    assert "unknown character name" in error.message and "Space" in error.message


@pytest.mark.parametrize("text", ["#xZZ", "#b102", "#o8", "#x1.5"])
def test_bad_radix_number(text):
    assert "is not a rational" in reader_error(text).message


def test_radix_ratio_with_zero_denominator():
    assert "division by zero" in reader_error("#x1/0").message


def test_uninterned_symbol_with_package_marker():
    assert "package marker" in reader_error("#:a:b").message


def test_uninterned_symbol_with_number_syntax():
    assert "looks like a number" in reader_error("#:123").message


@pytest.mark.parametrize(("text", "after"), [
    ("'", "after '"), ("#'", "after #'"), ("`", "after `"), ("#+sbcl", "feature expression"),
    ("#+", "after #+"), ("(a #-ccl)", "feature expression"), ("(a ')", "after '"),
])
def test_missing_form(text, after):
    error = reader_error(text)
    assert after in error.message and "expected a form" in error.message


def test_end_of_file_after_sharp():
    assert "dispatch character" in reader_error("(a) #").message


def test_end_of_file_after_sharp_backslash():
    assert "expected a character" in reader_error("#\\").message


@pytest.mark.parametrize(("text", "message"), [
    ("#+(xor a) x", "unknown operator"), ("#+1 x", "invalid feature expression"),
    ('#+"sbcl" x', "invalid feature expression"), ("#+(not a b) x", "takes one feature"),
])
def test_bad_feature_expression(text, message):
    assert message in reader_error(text).message


def test_unterminated_multiple_escape():
    error = reader_error("(a |open")
    assert "expected '|'" in error.message
    assert where(error) == (1, 3)


def test_backslash_at_end_of_file():
    assert "after \\" in reader_error("abc\\").message


def test_invalid_constituent_character():
    assert "Backspace" in reader_error("a\bb").message


def test_locked_common_lisp_package():
    assert "COMMON-LISP has no symbol named FETCH" in reader_error("cl:fetch").message


def test_deep_nesting_is_a_reader_error():
    error = reader_error("(" * 5000 + ")" * 5000)
    assert "nested too deeply" in error.message


def test_error_prints_as_file_line_column_error_message():
    error = reader_error("\n  (a")
    assert str(error) == "plan.lisp:2:2: error: end of file inside a list that starts here: " \
                         "expected ')'"


def test_reader_error_is_an_input_error_with_a_reader_error_diagnostic():
    error = reader_error("(a")
    assert isinstance(error, InputError)
    [diagnostic] = error.diagnostics
    assert (diagnostic.code, diagnostic.span) == ("reader-error", error.span)
