"""The reader accepts every syntax element of CPL.md section 1 and reads it as Common Lisp does."""

from fractions import Fraction

import pytest

from cram_sfi.lisp.data import (
    COMMON_LISP,
    KEYWORD,
    NIL,
    QUASIQUOTE,
    UNQUOTE,
    UNQUOTE_SPLICING,
    Char,
    LispVector,
    PackageRegistry,
    SingleFloat,
    Symbol,
    cl_symbol,
    keyword,
    list_items,
)
from cram_sfi.reader import DEFAULT_FEATURES, EOF, Reader, read_all


def read_one(text, registry=None, **options):
    forms = read_all(text, "test.lisp", registry or PackageRegistry(), **options)
    assert len(forms) == 1, forms
    return forms[0]


def names(form):
    return [item.name for item in list_items(form)]


# -- symbols -----------------------------------------------------------------------------------

def test_symbols_are_case_folded_to_upper_case():
    registry = PackageRegistry()
    symbols = read_all("fetch Fetch FETCH", "test.lisp", registry)
    assert symbols[0] is symbols[1] is symbols[2]
    assert symbols[0].name == "FETCH"


def test_unqualified_symbols_are_interned_in_common_lisp_user():
    registry = PackageRegistry()
    assert read_one("fetch", registry).package is registry.cl_user


def test_common_lisp_symbols_are_inherited():
    assert read_one("car") is cl_symbol("CAR")


def test_nil_reads_as_the_empty_list():
    assert read_one("nil") is NIL
    assert read_one("()") is NIL


def test_bars_keep_case():
    assert read_one("|Mixed|").name == "Mixed"


def test_bars_inside_a_token_keep_case_of_their_part_only():
    assert read_one("ab|cD|e").name == "ABcDE"


def test_backslash_escapes_one_character():
    assert read_one(r"a\bc").name == "AbC"


def test_escaped_colon_is_not_a_package_marker():
    registry = PackageRegistry()
    symbol = read_one("|a:b|", registry)
    assert symbol.name == "a:b"
    assert symbol.package is registry.cl_user


def test_escaped_digits_make_a_symbol_not_a_number():
    assert read_one(r"\1").name == "1"


def test_keyword():
    assert read_one(":fetching") is keyword("FETCHING")


def test_double_colon_keyword():
    assert read_one("::fetching") is keyword("FETCHING")


def test_package_qualified_external_symbol():
    registry = PackageRegistry()
    symbol = read_one("cpl:fail", registry)
    assert symbol.name == "FAIL"
    assert symbol.package is registry.find("CPL")
    assert registry.find("CPL").external["FAIL"] is symbol


def test_package_qualified_internal_symbol():
    registry = PackageRegistry()
    symbol = read_one("exe::perform-internal", registry)
    assert symbol.package is registry.find("EXE")
    assert "PERFORM-INTERNAL" not in registry.find("EXE").external


def test_qualified_and_unqualified_reference_in_the_same_package_are_one_symbol():
    registry = PackageRegistry()
    forms = read_all("(in-package :cpl) fail cpl:fail cpl::fail", "test.lisp", registry)
    assert forms[1] is forms[2] is forms[3]


def test_qualified_symbol_through_a_nickname():
    registry = PackageRegistry()
    registry.define("CRAM-LANGUAGE", nicknames=["CPL"])
    assert read_one("cpl:fail", registry).package.name == "CRAM-LANGUAGE"


def test_unknown_package_is_created_using_common_lisp():
    registry = PackageRegistry()
    read_one("desig:an", registry)
    assert registry.find("DESIG").use_list == [COMMON_LISP]


def test_unknown_package_gives_a_warning():
    reader = Reader("desig:an", "test.lisp", PackageRegistry())
    reader.read()
    [warning] = reader.diagnostics
    assert (warning.severity, warning.code) == ("warning", "unknown-package")
    assert "DESIG" in warning.message


def test_symbol_not_exported_from_a_defined_package_is_accepted():
    registry = PackageRegistry()
    registry.define("PLANS")
    assert read_one("plans:helper", registry).name == "HELPER"


def test_uninterned_symbol():
    symbol = read_one("#:fetch-object")
    assert symbol.name == "FETCH-OBJECT"
    assert symbol.package is None


def test_uninterned_symbols_are_distinct():
    first, second = read_all("#:x #:x", "test.lisp", PackageRegistry())
    assert first is not second


@pytest.mark.parametrize("text", ["1+", "+", "-", "a.b", "1.2.3", "+.", "?object", "<-", "1/-2"])
def test_tokens_that_are_not_numbers_are_symbols(text):
    assert isinstance(read_one(text), Symbol)


# -- numbers -----------------------------------------------------------------------------------

@pytest.mark.parametrize(("text", "value"), [
    ("42", 42), ("-7", -7), ("+3", 3), ("1.", 1), ("12345678901234567890", 12345678901234567890),
])
def test_integers(text, value):
    assert read_one(text) == value
    assert type(read_one(text)) is int


@pytest.mark.parametrize(("text", "value"), [
    ("1/2", Fraction(1, 2)), ("-2/4", Fraction(-1, 2)), ("+3/9", Fraction(1, 3)),
])
def test_ratios(text, value):
    assert read_one(text) == value


def test_ratio_with_denominator_dividing_the_numerator_is_an_integer():
    assert type(read_one("4/2")) is int
    assert read_one("4/2") == 2


@pytest.mark.parametrize(("text", "value"), [
    ("1.0", 1.0), ("1.0e0", 1.0), ("1.0f0", 1.0), ("1.0s0", 1.0), ("1.5E3", 1500.0),
    (".5", 0.5), ("-.5", -0.5), ("1e3", 1000.0), ("1.e2", 100.0), ("0.1", SingleFloat(0.1)),
])
def test_floats_without_double_marker_are_single_floats(text, value):
    assert type(read_one(text)) is SingleFloat
    assert read_one(text) == value


@pytest.mark.parametrize(("text", "value"), [
    ("1.0d0", 1.0), ("-1.5d-3", -0.0015), ("2D1", 20.0), ("1.5l0", 1.5), ("0.1d0", 0.1),
])
def test_floats_with_d_or_l_marker_are_double_floats(text, value):
    assert type(read_one(text)) is float
    assert read_one(text) == value


@pytest.mark.parametrize(("text", "value"), [
    ("#x1F", 31), ("#XfF", 255), ("#x-10", -16), ("#b101", 5), ("#B-11", -3), ("#o17", 15),
    ("#O777", 511), ("#x1/2", Fraction(1, 2)),
])
def test_radix_numbers(text, value):
    assert read_one(text) == value


# -- strings, characters, vectors --------------------------------------------------------------

def test_string():
    assert read_one('"Fetch the cup."') == "Fetch the cup."


def test_string_backslash_escapes_quote_and_backslash():
    assert read_one(r'"say \"hi\" \\ there"') == 'say "hi" \\ there'


def test_string_backslash_before_another_character_keeps_that_character():
    assert read_one(r'"a\nb"') == "anb"


def test_string_can_span_lines():
    assert read_one('"line one\nline two"') == "line one\nline two"


def test_single_character():
    assert read_one(r"#\a") is Char(ord("a"))


def test_character_after_backslash_is_taken_even_if_it_is_a_delimiter():
    assert list_items(read_one(r"(#\( #\))")) == [Char(ord("(")), Char(ord(")"))]


@pytest.mark.parametrize(("name", "code"), [
    ("Space", 32), ("Newline", 10), ("Tab", 9), ("Return", 13), ("Linefeed", 10), ("Page", 12),
    ("Backspace", 8), ("Rubout", 127), ("Nul", 0), ("Escape", 27),
])
def test_named_characters(name, code):
    assert read_one("#\\" + name) is Char(code)


def test_character_names_ignore_case():
    assert read_one(r"#\SPACE") is Char(32)
    assert read_one(r"#\space") is Char(32)


def test_vector():
    vector = read_one('#(1 a "s")')
    assert isinstance(vector, LispVector)
    assert vector.items[0] == 1
    assert vector.items[1].name == "A"
    assert vector.items[2] == "s"


def test_empty_vector():
    assert read_one("#()").items == ()


# -- quote, function, backquote ----------------------------------------------------------------

def test_quote():
    form = read_one("'x")
    assert form.car is cl_symbol("QUOTE")
    assert names(form.cdr) == ["X"]


def test_function_shorthand():
    form = read_one("#'identity")
    assert list_items(form) == [cl_symbol("FUNCTION"), cl_symbol("IDENTITY")]


def test_backquote_reads_as_quasiquote():
    form = read_one("`x")
    assert form.car is QUASIQUOTE
    assert form.cdr.car.name == "X"


def test_comma_reads_as_unquote():
    inner = read_one("`(a ,b)").cdr.car
    assert list_items(inner.cdr.car)[0] is UNQUOTE


def test_comma_at_reads_as_unquote_splicing():
    inner = read_one("`(a ,@b)").cdr.car
    assert list_items(inner.cdr.car)[0] is UNQUOTE_SPLICING


def test_comma_dot_reads_as_unquote_splicing():
    inner = read_one("`(a ,.b)").cdr.car
    assert list_items(inner.cdr.car)[0] is UNQUOTE_SPLICING


def test_nested_backquote_allows_doubled_comma():
    form = read_one("``(a ,,b)")
    assert form.car is QUASIQUOTE


# -- lists -------------------------------------------------------------------------------------

def test_list():
    assert names(read_one("(a b c)")) == ["A", "B", "C"]


def test_dotted_pair():
    form = read_one("(a . b)")
    assert (form.car.name, form.cdr.name) == ("A", "B")


def test_dotted_list():
    form = read_one("(a b . c)")
    assert form.cdr.cdr.name == "C"


def test_dot_followed_by_a_list_makes_a_proper_list():
    assert names(read_one("(a . (b c))")) == ["A", "B", "C"]


def test_nested_lists():
    form = read_one("(a (b (c)))")
    assert form.cdr.car.cdr.car.car.name == "C"


# -- comments ----------------------------------------------------------------------------------

def test_line_comment_is_skipped():
    assert names(read_one("(a ; a comment (\n b)")) == ["A", "B"]


def test_block_comment_is_skipped():
    assert names(read_one("(a #| a ( comment |# b)")) == ["A", "B"]


def test_block_comments_nest():
    assert names(read_one("(a #| outer #| inner |# still outer |# b)")) == ["A", "B"]


def test_file_of_only_comments_has_no_forms():
    assert read_all(";; nothing\n#| here |#\n", "test.lisp", PackageRegistry()) == []


def test_sharp_inside_a_token_does_not_start_a_comment():
    assert read_one("a#|x|#").name == "A#x#"


# -- feature expressions -----------------------------------------------------------------------

def test_default_features():
    assert DEFAULT_FEATURES == frozenset({"COMMON-LISP", "SBCL", "ROS"})


def test_plus_feature_present_keeps_the_form():
    assert names(read_one("(a #+sbcl b c)")) == ["A", "B", "C"]


def test_plus_feature_absent_drops_the_form():
    assert names(read_one("(a #+some-feature-that-is-never-set b c)")) == ["A", "C"]


def test_minus_feature_absent_keeps_the_form():
    assert names(read_one("(a #-ccl b c)")) == ["A", "B", "C"]


def test_minus_or_with_a_present_feature_drops_the_form():
    assert names(read_one("(a #-(or ccl sbcl) b c)")) == ["A", "C"]


def test_and_needs_every_feature():
    assert names(read_one("(#+(and sbcl ros) x #+(and sbcl ccl) y)")) == ["X"]


def test_not_negates():
    assert names(read_one("(#+(not ccl) x #+(not sbcl) y)")) == ["X"]


def test_empty_and_is_true_and_empty_or_is_false():
    assert names(read_one("(#+(and) x #+(or) y)")) == ["X"]


def test_keyword_feature_names_are_accepted():
    assert names(read_one("(#+:sbcl x)")) == ["X"]


def test_top_level_form_is_dropped():
    forms = read_all("#+never (defun a ()) (defun b ())", "test.lisp", PackageRegistry())
    assert [form.cdr.car.name for form in forms] == ["B"]


def test_feature_expression_is_read_in_keyword_even_after_the_same_token():
    assert names(read_one("(or #+(or sbcl) x)")) == ["OR", "X"]


def test_features_can_be_replaced():
    features = frozenset({"MY-ROBOT"})
    assert names(read_one("(#+my-robot x #+sbcl y)", features=features)) == ["X"]


def test_dropped_form_creates_no_package():
    registry = PackageRegistry()
    read_one("(a #+never unknown-package:b)", registry)
    assert registry.find("UNKNOWN-PACKAGE") is None


def test_dropped_form_may_contain_read_time_evaluation_and_unknown_syntax():
    assert names(read_one('(a #+never (#.(boom) #p"x" #z y) b)')) == ["A", "B"]


def test_feature_test_inside_a_dropped_form_that_holds_drops_one_form():
    # As SBCL: the inner #+sbcl yields A, which the outer test drops.
    assert names(read_one("(#+never #+sbcl a b c)")) == ["B", "C"]


def test_feature_test_inside_a_dropped_form_that_fails_drops_two_forms():
    # As SBCL: the inner #-sbcl yields nothing, so the outer test drops the next form too.
    assert names(read_one("(#+never #-sbcl a b c)")) == ["C"]


def test_dropped_form_before_the_dotted_tail():
    form = read_one("(a . #+never b c)")
    assert form.cdr.name == "C"


# -- the Reader interface ----------------------------------------------------------------------

def test_reader_returns_eof_at_the_end():
    reader = Reader("a", "test.lisp", PackageRegistry())
    reader.read()
    assert reader.read() is EOF


def test_reader_iterates_over_top_level_forms():
    reader = Reader("a (b) 1", "test.lisp", PackageRegistry())
    assert len(list(reader)) == 3


def test_reader_package_can_be_switched_between_forms():
    registry = PackageRegistry()
    plans = registry.define("PLANS")
    reader = Reader("a b", "test.lisp", registry)
    first = reader.read()
    reader.package = plans
    second = reader.read()
    assert (first.package, second.package) == (registry.cl_user, plans)


def test_reader_starts_in_the_given_package():
    registry = PackageRegistry()
    plans = registry.define("PLANS")
    assert Reader("a", "test.lisp", registry, plans).read().package is plans


def test_read_all_honours_in_package():
    registry = PackageRegistry()
    forms = read_all("(in-package :fd-plans) fetch", "test.lisp", registry)
    assert forms[1].package is registry.find("FD-PLANS")


def test_in_package_accepts_string_and_uninterned_names():
    registry = PackageRegistry()
    registry.define("PLANS")
    forms = read_all('(in-package "PLANS") a (in-package #:cl-user) b', "test.lisp", registry)
    assert forms[1].package.name == "PLANS"
    assert forms[3].package is registry.cl_user


def test_symbols_in_feature_expressions_are_keywords():
    registry = PackageRegistry()
    read_one("#+fresh-feature-name x y", registry)
    assert KEYWORD.find_symbol("FRESH-FEATURE-NAME") is not None
    assert registry.cl_user.internal.get("FRESH-FEATURE-NAME") is None

