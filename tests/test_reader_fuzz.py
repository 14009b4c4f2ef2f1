"""Random text never makes the reader fail with anything but a clean ReaderError."""

from hypothesis import given, settings
from hypothesis import strategies as st

from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.reader import ReaderError, read_all

LISP_PIECES = [
    "(", ")", "'", "`", ",", ",@", "#", "#'", "#(", "#\\", "#:", "#x", "#b", "#o", "#+", "#-",
    "#.", "#|", "|#", "|", "\\", '"', ";", ".", ":", "::", " ", "\n", "\t", "a", "Fetch", "cpl",
    "1", "1/2", "1/0", "1.5", "1e5", "1d0", ".5", "-", "+", "e", "d", "(or", "(and", "(not",
    "sbcl", "never", "Space", "\b", "\x7f", "ü",
]

lisp_like_text = st.lists(st.sampled_from(LISP_PIECES), max_size=40).map("".join)


def read_or_reader_error(text):
    try:
        read_all(text, "fuzz.lisp", PackageRegistry())
    except ReaderError as error:
        assert error.span.file == "fuzz.lisp"
        assert str(error).startswith("fuzz.lisp:")


@settings(max_examples=1000, deadline=None)
@given(lisp_like_text)
def test_lisp_like_text_reads_or_fails_cleanly(text):
    read_or_reader_error(text)


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=80))
def test_arbitrary_text_reads_or_fails_cleanly(text):
    read_or_reader_error(text)
