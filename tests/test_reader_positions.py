"""Every form and sub-form read from source has its span: file, line (1-based), column (0-based),
end line and end column (exclusive)."""

from cram_sfi.lisp.data import PackageRegistry, Span
from cram_sfi.reader import Reader, read_all


def read_one(text):
    [form] = read_all(text, "plan.lisp", PackageRegistry())
    return form


def spans_of_elements(form):
    spans = []
    while form is not None and hasattr(form, "car_pos"):
        spans.append(form.car_pos)
        form = form.cdr
    return spans


def test_list_has_its_own_span_on_its_first_cons():
    assert read_one("(a b)").pos == Span("plan.lisp", 1, 0, 1, 5)


def test_span_starts_after_blanks_and_comments():
    form = read_one(";; header\n\n   (fetch)")
    assert form.pos == Span("plan.lisp", 3, 3, 3, 10)


def test_every_cons_has_the_span_of_its_element():
    assert spans_of_elements(read_one("(ab c  12)")) == [
        Span("plan.lisp", 1, 1, 1, 3), Span("plan.lisp", 1, 4, 1, 5),
        Span("plan.lisp", 1, 7, 1, 9)]


def test_nested_list_has_its_span_as_element_and_as_list():
    form = read_one("(a (b c))")
    inner = form.cdr.car
    assert form.cdr.car_pos == inner.pos == Span("plan.lisp", 1, 3, 1, 8)


def test_multi_line_list_ends_on_its_last_line():
    assert read_one("(defun f ()\n  (g))").pos == Span("plan.lisp", 1, 0, 2, 6)


def test_element_on_a_later_line():
    form = read_one("(progn\n  (first)\n    second)")
    assert form.cdr.cdr.car_pos == Span("plan.lisp", 3, 4, 3, 10)


def test_string_span_covers_its_quotes():
    assert read_one('(f "two\nlines")').cdr.car_pos == Span("plan.lisp", 1, 3, 2, 6)


def test_quote_form_spans_the_quote_and_its_object():
    form = read_one("(f 'x)")
    quoted = form.cdr.car
    assert quoted.pos == Span("plan.lisp", 1, 3, 1, 5)
    assert quoted.car_pos == Span("plan.lisp", 1, 3, 1, 4)
    assert quoted.cdr.car_pos == Span("plan.lisp", 1, 4, 1, 5)


def test_function_shorthand_spans():
    form = read_one("#'car")
    assert form.pos == Span("plan.lisp", 1, 0, 1, 5)
    assert form.car_pos == Span("plan.lisp", 1, 0, 1, 2)


def test_backquote_and_comma_spans():
    form = read_one("`(a ,b)")
    unquoted = form.cdr.car.cdr.car
    assert form.pos == Span("plan.lisp", 1, 0, 1, 7)
    assert unquoted.pos == Span("plan.lisp", 1, 4, 1, 6)


def test_element_kept_by_a_feature_test_has_its_own_span():
    form = read_one("(a #+sbcl b)")
    assert form.cdr.car_pos == Span("plan.lisp", 1, 10, 1, 11)


def test_element_after_a_dropped_form_has_its_own_span():
    form = read_one("(a #+never b c)")
    assert form.cdr.car_pos == Span("plan.lisp", 1, 13, 1, 14)


def test_dotted_pair_element_span():
    assert read_one("(a . b)").car_pos == Span("plan.lisp", 1, 1, 1, 2)


def test_vector_element_spans_the_whole_vector():
    assert read_one("(f #(1 2))").cdr.car_pos == Span("plan.lisp", 1, 3, 1, 9)


def test_character_span():
    assert read_one(r"(f #\Space)").cdr.car_pos == Span("plan.lisp", 1, 3, 1, 10)


def test_last_span_is_the_span_of_a_top_level_atom():
    reader = Reader("\n  :keyword", "plan.lisp", PackageRegistry())
    reader.read()
    assert reader.last_span == Span("plan.lisp", 2, 2, 2, 10)


def test_last_span_follows_each_top_level_form():
    reader = Reader("(a)\n(bb)", "plan.lisp", PackageRegistry())
    reader.read()
    reader.read()
    assert reader.last_span == Span("plan.lisp", 2, 0, 2, 4)


def test_span_prints_as_file_line_column():
    assert str(read_one("\n (x)").pos) == "plan.lisp:2:1"


def test_columns_count_characters_not_bytes():
    form = read_one('("ü" x)')
    assert form.cdr.car_pos == Span("plan.lisp", 1, 5, 1, 6)


def test_spans_equal_and_hash_like_spans_built_directly():
    span = read_one("(a b)").pos
    direct = Span("plan.lisp", 1, 0, 1, 5)
    assert span == direct and hash(span) == hash(direct)
