"""The reader's standard # syntaxes, readtables and hooks (CLHS 2.4), read with the Reader alone.

What SBCL reads the same way is compared with SBCL in test_reader_sbcl.py; these tests check
the objects themselves, the errors, and what needs hooks.
"""

import math
from fractions import Fraction

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cram_sfi.lisp.data import (
    NIL,
    BitVector,
    Char,
    Complex,
    Cons,
    LispArray,
    LispVector,
    PackageRegistry,
    Pathname,
    SingleFloat,
    Symbol,
    keyword,
    lisp_list,
    list_items,
)
from cram_sfi.lisp.pathnames import namestring, parse_namestring
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.reader import EOF, Reader, ReaderError
from cram_sfi.reader.characters import name_char
from cram_sfi.reader.readtable import ReadtableCase, standard_readtable
from cram_sfi.reader.stream import ReaderStream


def read_one(text, **options):
    reader = Reader(text, "test.lisp", PackageRegistry(), **options)
    form = reader.read()
    assert reader.read() is EOF
    return form


def reader_error(text, **options):
    with pytest.raises(ReaderError) as raised:
        read_one(text, **options)
    return raised.value


def names(form):
    return [item.name for item in list_items(form)]


class RecordingHooks:
    """Hooks that evaluate nothing: they record what they were asked and answer from tables."""

    def __init__(self, macros=None):
        self.evaluated = []
        self.structures = []
        self.macros = macros or {}

    def read_eval(self, form, span):
        self.evaluated.append(form)
        return ("evaluated", form)

    def call_reader_macro(self, function, stream, arguments, span):
        return self.macros[function](stream, *arguments)

    def make_structure(self, name, initargs, span):
        self.structures.append((name, initargs))
        return ("structure", name.name)


# -- arrays, bit vectors -------------------------------------------------------------------------

def test_two_dimensional_array_has_row_major_items():
    array = read_one("#2A((1 2 3) (4 5 6))")
    assert isinstance(array, LispArray)
    assert array.dimensions == (2, 3)
    assert array.items == (1, 2, 3, 4, 5, 6)


def test_array_contents_may_be_vectors_and_strings():
    array = read_one('#2A(#(1 2) "ab")')
    assert array.items == (1, 2, Char(ord("a")), Char(ord("b")))


def test_rank_zero_array_holds_one_object():
    array = read_one("#0A(1 2)")
    assert array.dimensions == ()
    assert isinstance(array.items[0], Cons)


def test_rank_one_array_is_a_vector():
    vector = read_one("#1A(a b)")
    assert isinstance(vector, LispVector)
    assert [item.name for item in vector.items] == ["A", "B"]


def test_array_with_an_empty_dimension():
    assert read_one("#2A(() ())").dimensions == (2, 0)
    assert read_one("#2A()").dimensions == (0, 0)


def test_ragged_array_contents_are_an_error():
    assert "dimensions" in reader_error("#2A((1 2) (3))").message


def test_array_without_rank_is_an_error():
    assert "rank" in reader_error("#A((1))").message


def test_bit_vector():
    bits = read_one("#*10110")
    assert isinstance(bits, BitVector)
    assert bits.items == (1, 0, 1, 1, 0)


def test_bit_vector_with_length_repeats_the_last_bit():
    assert read_one("#6*101").items == (1, 0, 1, 1, 1, 1)


def test_empty_bit_vector():
    assert read_one("#*").items == ()


def test_bit_vector_with_other_digits_is_an_error():
    assert "0 and 1" in reader_error("#*102").message


def test_vector_with_length_repeats_the_last_element():
    assert read_one("#4(1 2)").items == (1, 2, 2, 2)


# -- numbers -------------------------------------------------------------------------------------

def test_complex_with_integer_parts():
    assert read_one("#C(1 -2)") == Complex(1, -2)


def test_complex_with_zero_imaginary_rational_part_is_the_rational():
    assert read_one("#c(1/2 0)") == Fraction(1, 2)


def test_complex_float_part_makes_both_parts_floats():
    number = read_one("#C(1 2.5)")
    assert number == Complex(SingleFloat(1.0), SingleFloat(2.5))
    assert type(number.real) is SingleFloat


def test_complex_double_float_wins_over_single():
    number = read_one("#C(1.0 2d0)")
    assert type(number.real) is float and type(number.imag) is float


def test_complex_with_a_float_zero_imaginary_part_stays_complex():
    assert read_one("#C(1.0 0.0)") == Complex(SingleFloat(1.0), SingleFloat(0.0))


def test_complex_needs_two_reals():
    assert "two reals" in reader_error("#C(1)").message
    assert "two reals" in reader_error("#C(a 1)").message


def test_radix_r_reads_any_base_up_to_36():
    assert read_one("#36rZz") == 36 * 35 + 35
    assert read_one("#3r-21/12") == Fraction(-7, 5)


def test_radix_r_needs_a_radix_in_range():
    assert "2 to 36" in reader_error("#37r1").message
    assert "2 to 36" in reader_error("#r1").message


def test_digit_outside_the_radix_is_an_error():
    assert "base 3" in reader_error("#3r123").message


def test_integer_of_more_than_4300_digits():
    assert read_one("1" * 5000) == int("1" * 4000) * 10 ** 1000 + int("1" * 1000)


def test_long_ratio():
    assert read_one("1/" + "2" * 4500) == Fraction(1, int("2" * 4000) * 10 ** 500 + int("2" * 500))


def test_read_base_sixteen_reads_letters_as_digits():
    assert read_one("ff", read_base=16) == 255
    assert read_one("-1a/2", read_base=16) == -13


def test_read_base_keeps_decimal_point_integers_decimal():
    assert read_one("10.", read_base=16) == 10


def test_read_base_leaves_floats_decimal():
    assert read_one("1.5", read_base=16) == SingleFloat(1.5)


def test_read_base_token_with_non_digits_is_a_symbol():
    assert read_one("fg", read_base=16).name == "FG"


def test_double_float_default_format():
    assert type(read_one("1.5", double_floats=True)) is float
    assert type(read_one("1.5e0", double_floats=True)) is float
    assert type(read_one("1.5f0", double_floats=True)) is SingleFloat


# -- pathnames -----------------------------------------------------------------------------------

def test_pathname_components():
    pathname = read_one('#P"/usr/lib/x.tar.gz"')
    assert isinstance(pathname, Pathname)
    assert (pathname.host, pathname.device, pathname.name, pathname.type, pathname.version) == (
        NIL, NIL, "x.tar", "gz", keyword("NEWEST"))
    assert list_items(pathname.directory) == [keyword("ABSOLUTE"), "usr", "lib"]


def test_relative_directory_pathname_has_no_name_or_version():
    pathname = read_one('#p"a/../b/"')
    assert list_items(pathname.directory) == [keyword("RELATIVE"), "a", keyword("UP"), "b"]
    assert pathname.name is NIL and pathname.version is NIL


def test_pathname_needs_a_string():
    assert "namestring" in reader_error("#P(a)").message


# -- characters ----------------------------------------------------------------------------------

@pytest.mark.parametrize(("name", "code"), [
    ("Esc", 27), ("Escape", 27), ("Altmode", 27), ("Null", 0), ("Nul", 0), ("Del", 127),
    ("Rubout", 127), ("U+41", 65), ("u41", 65), ("LATIN_SMALL_LETTER_A", 97),
    ("latin_small_letter_a", 97), ("^A", 1), ("^[", 27), ("Bel", 7), ("Bell", 0x1F514),
    ("No-break_space", 160), ("Next-Line", 133), ("UNICODE_PAGE", 0x1F5CF),
])
def test_character_names_sbcl_accepts(name, code):
    assert name_char(name) == code
    assert read_one("#\\" + name) == Char(code)


@pytest.mark.parametrize("name", ["latin small letter a", "Latin_Small-Letter_A", "^?",
                                  "U+110000", "CJK_UNIFIED_IDEOGRAPH-4E00", "Nbsp"])
def test_character_names_sbcl_refuses(name):
    assert name_char(name) is None


def test_unknown_character_name_is_an_error():
    assert "unknown character name" in reader_error("#\\NoSuchName").message


# -- labels: shared and circular structure -------------------------------------------------------

def test_label_reference_is_the_same_object():
    form = read_one("(#1=(a) #1#)")
    first, second = list_items(form)
    assert first is second


def test_circular_list():
    form = read_one("#1=(a b . #1#)")
    assert form.cdr.cdr is form


def test_circular_vector():
    vector = read_one("#1=#(x #1#)")
    assert vector.items[1] is vector


def test_label_inside_its_own_car():
    form = read_one("#1=(#1#)")
    assert form.car is form


def test_labels_are_per_top_level_form():
    reader = Reader("#1=(a) #1#", "test.lisp", PackageRegistry())
    reader.read()
    with pytest.raises(ReaderError, match="refers to no label"):
        reader.read()


def test_label_defined_twice_is_an_error():
    assert "defined twice" in reader_error("(#1=a #1=b)").message


def test_label_as_itself_is_an_error():
    assert "itself" in reader_error("#1=#1#").message


# -- read-time evaluation, structures ------------------------------------------------------------

def test_read_eval_without_hooks_is_an_error_at_its_position():
    error = reader_error("(a #.(+ 1 2))")
    assert "#." in error.message
    assert (error.span.line, error.span.column) == (1, 3)


def test_read_eval_asks_the_hooks():
    hooks = RecordingHooks()
    value = read_one("#.(+ 1 2)", hooks=hooks)
    assert value[0] == "evaluated"
    assert hooks.evaluated[0].car.name == "+"


def test_read_eval_refused_when_read_eval_is_false():
    assert "*read-eval*" in reader_error("#.x", hooks=RecordingHooks(), read_eval=False).message


def test_structure_asks_the_hooks():
    hooks = RecordingHooks()
    assert read_one("#S(point :x 1 :y 2)", hooks=hooks) == ("structure", "POINT")
    name, initargs = hooks.structures[0]
    assert name.name == "POINT"
    assert [getattr(item, "name", item) for item in initargs] == ["X", 1, "Y", 2]


def test_structure_without_hooks_is_an_error():
    assert "#S" in reader_error("#S(point :x 1)").message


@pytest.mark.parametrize("text", ["#.(error)", "#S(nothing)", "#2A((1) (2 3))", "#C(a)",
                                  "#P(1)", "#*12", "#1#", "#\\NoName", "#9r9", "!x"])
def test_suppressed_syntax_is_read_without_being_checked(text):
    assert read_one(f"(#+nil {text} ok)").car.name == "OK"


# -- readtables ----------------------------------------------------------------------------------

def test_readtable_case_downcase():
    readtable = standard_readtable()
    readtable.set_case(ReadtableCase.DOWNCASE)
    assert read_one("FooBar", readtable=readtable).name == "foobar"


def test_readtable_case_preserve():
    readtable = standard_readtable()
    readtable.set_case(ReadtableCase.PRESERVE)
    assert read_one("FooBar", readtable=readtable).name == "FooBar"


def test_readtable_case_invert_inverts_one_case_tokens_only():
    readtable = standard_readtable()
    readtable.set_case(ReadtableCase.INVERT)
    assert names(read_one("(foo FOO Foo)", readtable=readtable)) == ["FOO", "foo", "Foo"]


def test_readtable_case_invert_ignores_escaped_characters():
    readtable = standard_readtable()
    readtable.set_case(ReadtableCase.INVERT)
    assert read_one("ab|C|", readtable=readtable).name == "ABC"


def test_macro_character_defined_by_a_lisp_function_needs_hooks():
    readtable = standard_readtable()
    readtable.set_macro_character("!", "bang", non_terminating=False)
    assert "!" in reader_error("!x", readtable=readtable).message


def test_user_macro_reads_on_from_the_readers_position():
    def bang(stream, char):
        assert isinstance(stream, ReaderStream)
        return (lisp_list([Symbol("BANG"), stream.reader.read_next(True, True)]),)

    readtable = standard_readtable()
    readtable.set_macro_character("!", "bang", non_terminating=False)
    form = read_one("(a !b c)", readtable=readtable, hooks=RecordingHooks({"bang": bang}))
    assert [getattr(item, "name", None) for item in list_items(form)] == ["A", None, "C"]
    assert list_items(list_items(form)[1])[1].name == "B"


def test_user_macro_of_no_values_reads_as_nothing():
    def skip_char(stream, char):
        stream.reader.read_char()
        return ()

    readtable = standard_readtable()
    readtable.set_macro_character("%", "skip", non_terminating=False)
    form = read_one("(1 %x 2)", readtable=readtable, hooks=RecordingHooks({"skip": skip_char}))
    assert list_items(form) == [1, 2]


def test_terminating_macro_character_ends_a_token():
    readtable = standard_readtable()
    readtable.set_macro_character("!", "bang", non_terminating=False)
    hooks = RecordingHooks({"bang": lambda stream, char: (keyword("BANG"),)})
    assert names(read_one("(ab!cd)", readtable=readtable, hooks=hooks)) == ["AB", "BANG", "CD"]


def test_non_terminating_macro_character_inside_a_token_is_a_constituent():
    readtable = standard_readtable()
    readtable.set_macro_character("!", "bang", non_terminating=True)
    hooks = RecordingHooks({"bang": lambda stream, char: (keyword("BANG"),)})
    assert names(read_one("(ab!cd !)", readtable=readtable, hooks=hooks)) == ["AB!CD", "BANG"]


def test_dispatch_macro_gets_sub_character_and_argument():
    seen = []

    def sharp_l(stream, sub_char, argument):
        seen.append((sub_char, argument))
        return (stream.reader.read_next(True, True),)

    readtable = standard_readtable()
    readtable.set_dispatch_macro_character("#", "L", "sharp-l")
    hooks = RecordingHooks({"sharp-l": sharp_l})
    assert list_items(read_one("(#l x #12L y)", readtable=readtable, hooks=hooks))
    assert seen == [(Char(ord("l")), NIL), (Char(ord("L")), 12)]


def test_readtable_change_between_forms_is_seen_by_the_next_form():
    readtable = standard_readtable()
    reader = Reader("a !b", "test.lisp", PackageRegistry(), readtable=readtable,
                    hooks=RecordingHooks({"bang": lambda stream, char: (keyword("BANG"),)}))
    assert reader.read().name == "A"
    readtable.set_macro_character("!", "bang", non_terminating=False)
    assert reader.read().name == "BANG"


def test_syntax_from_semicolon_makes_a_comment_character():
    readtable = standard_readtable()
    readtable.set_syntax_from_char("%", ";", standard_readtable())
    assert list_items(read_one("(1 %two\n 3)", readtable=readtable)) == [1, 3]


def test_syntax_from_space_makes_whitespace():
    readtable = standard_readtable()
    readtable.set_syntax_from_char("!", " ", standard_readtable())
    assert names(read_one("(a!b)", readtable=readtable)) == ["A", "B"]


def test_syntax_from_a_constituent_removes_a_macro_character():
    readtable = standard_readtable()
    readtable.set_syntax_from_char("'", "a", standard_readtable())
    assert read_one("a'b", readtable=readtable).name == "A'B"


def test_copied_readtable_is_independent():
    original = standard_readtable()
    copy = original.copy()
    copy.set_macro_character("!", "bang", non_terminating=False)
    assert original.get_macro_character("!") is None
    assert read_one("!x", readtable=original).name == "!X"


def test_block_comment_after_a_numeric_argument():
    assert names(read_one("(a #3| x #| y |# |# b)")) == ["A", "B"]


# -- printing and reading back -------------------------------------------------------------------

_integers = st.integers(min_value=-10**30, max_value=10**30)


@st.composite
def _arrays(draw):
    """Arrays whose printed contents tell their dimensions (after a 0 every dimension is 0:
    #2A() is read as 0 by 0, as in SBCL)."""
    dimensions = draw(st.lists(st.integers(min_value=0, max_value=3), min_size=0, max_size=3))
    if 0 in dimensions:
        dimensions = dimensions[:dimensions.index(0)] + [0] * (len(dimensions)
                                                                - dimensions.index(0))
    items = draw(st.lists(_integers, min_size=math.prod(dimensions),
                          max_size=math.prod(dimensions)))
    return LispArray(dimensions, items) if len(dimensions) != 1 else LispVector(items)


@settings(max_examples=200, deadline=None)
@given(_arrays())
def test_printed_arrays_read_back(array):
    again = read_one(prin1_to_string(array))
    assert getattr(again, "dimensions", (len(again.items),)) == getattr(
        array, "dimensions", (len(array.items),))
    assert again.items == array.items


@settings(max_examples=200, deadline=None)
@given(st.lists(st.integers(min_value=0, max_value=1), max_size=40))
def test_printed_bit_vectors_read_back(bits):
    assert read_one(prin1_to_string(BitVector(bits))).items == tuple(bits)


@settings(max_examples=200, deadline=None)
@given(_integers, _integers.filter(lambda imag: imag != 0))
def test_printed_complex_numbers_read_back(real, imag):
    assert read_one(prin1_to_string(Complex(real, imag))) == Complex(real, imag)


# (Not ~: SBCL reads \~/x as (:relative "~") but writes it ~/x, which is (:absolute :home).)
_path_piece = st.lists(st.sampled_from(["a", "b", ".", "*", "-", "\\.", "\\*", "\\\\", "\\a"]),
                       max_size=5).map("".join)


@settings(max_examples=300, deadline=None)
@given(st.lists(_path_piece, max_size=4).map("/".join))
def test_namestring_of_a_parsed_pathname_parses_the_same(text):
    pathname = parse_namestring(text)
    # SBCL writes a directory named ".." (\.\./) as ../, which reads as :up.
    assume(".." not in list_items(pathname.directory))
    again = parse_namestring(namestring(pathname))
    assert prin1_to_string(again.directory) == prin1_to_string(pathname.directory)
    assert (again.name, again.type, again.version) == (
        pathname.name, pathname.type, pathname.version)


def test_character_given_the_syntax_of_a_double_quote_delimits_strings():
    readtable = standard_readtable()
    readtable.set_syntax_from_char("'", '"', standard_readtable())
    assert read_one("'it\\'s'", readtable=readtable) == "it's"


def test_other_single_escape_character_in_strings():
    readtable = standard_readtable()
    readtable.set_syntax_from_char("!", "\\", standard_readtable())
    assert read_one('"a!"b"', readtable=readtable) == 'a"b'
