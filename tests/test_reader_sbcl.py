"""Differential test: our reader and SBCL's read the same snippets as the same data (each
side prints what it read with its own printer)."""

import shutil
import subprocess

import pytest

from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.reader import Reader, read_all

SNIPPETS = [
    # symbols
    "fetch", "Fetch", "|Mixed|", "ab|cD|e", r"a\bc", "|a:b|", ":kw", "::kw", "#:un", "1+",
    "a.b", "1.2.3", "+.", "-", "?object", "<-", "1/-2",
    # numbers
    "42", "-7", "+3", "1.", "1/2", "-2/4", "4/2", "1.0", "1.5e3", "1.0e7", "123456.7", "0.001",
    "1.0e-4", "-0.0", "1d20", "2.5d-7", ".5", "-.5", "1e3", "1.e2", "1.0d0", "-1.5d-3", "2D1",
    "#x1F", "#b101", "#o17", "#x1/2", "#X-ff",
    # strings, characters, vectors
    '"a\\"b\\\\c"', '"a\\nb"', r"#\a", r"#\(", r"#\Space", r"#\Newline", r"#\Tab", r"#\Page",
    "#(1 a \"s\")", "#()",
    # quote, function, backquote, lists
    "'x", "#'car", "`(a ,b ,@c)", "(a . b)", "(a b . c)", "(a . (b c))", "()", "nil",
    # comments and feature expressions
    "(a #| c |# b ; d\n)", "(a #+sbcl b #-sbcl c)", "(a #-(or ccl sbcl) b c)",
    "(#+(and sbcl (not ccl)) x)", "(#+nil #+sbcl a b c)", "(#+nil #-sbcl a b c)",
    "(a . #+nil b c)",
    # arrays, bit vectors, complex numbers, pathnames
    "#*1011", "#*", "#5*10", "#3(a b)", "#2A((1 2) (3 4))", "#0A5", "#1A(1 2)", "#2A(() ())",
    "#3A(((1 2)) ((3 4)))", '#2A("ab" "cd")', "#C(1 2)", "#C(1.0 2)", "#C(1/2 0)", "#C(0 1d0)",
    "#C(-1.5 0.0)", '#P"/a/b.c"', '#P"a.b.c"', '#P"~/x"', '#P"../x.y"', '#P"/a/"', '#P""',
    '#P"a\\\\.b"', '#P"/tmp/*.lisp"', '#P"\\\\*"', '#P"a.\\\\."', '#P"a\\\\.b.c\\\\.d"',
    '#P".\\\\."', '#P"a..b"', '#P"..."', '#P"/**/x"',
    "(defparameter *pose* #2A((1.0 0.0 0.0 0.123456) (0.0 1.0 0.0 0.123456) "
    "(0.0 0.0 1.0 0.123456) (0.0 0.0 0.0 1.0)))",
    "#2A((" + " ".join(["12345"] * 40) + "))", "#2A(" + "(12345 12345) " * 6 + ")",
    "#3A(((1 2) (3 4)) ((5 6) (7 8)))", "(a #0A(1 2) #2A() #2A(() ()))",
    # radixes, labels, character names, long integers
    "#36rZZ", "#3r-21/12", "#16r1F", "#2r-101", "(#1=(x) #1# #1#)", "#(a #1=b #1#)",
    r"#\Esc", r"#\Null", r"#\Bell", r"#\Del", r"#\U+41", r"#\u41", r"#\LATIN_SMALL_LETTER_A",
    r"#\^A", r"#\U+1F600", r"#\Nul", r"#\Altmode", r"#\No-break_space", r"#\Linefeed",
    "9" * 5000, "-" + "7" * 4400, "#x" + "f" * 5000,
    # feature expressions and suppressed syntax
    "(#+nil #2A((1) (2 3)) #+nil #.(error) #+nil #S(x) #+nil #1# #+nil #\\NoName a)",
    "(#-(and sbcl (or x (not y))) a b)", "#+(or) 1 2",
]


SEPARATOR = "-- end of snippet --"  # what SBCL prints may take several lines


def sbcl_prints(snippets):
    program = "\n".join(
        f'(format t "~a~%{SEPARATOR}~%" (let ((*package* (find-package "CL-USER"))) '
        f'(prin1-to-string (read-from-string {lisp_string(snippet)}))))'
        for snippet in snippets)
    completed = subprocess.run(["sbcl", "--script"], input=program, capture_output=True,
                               text=True, check=True, timeout=60)
    return completed.stdout.split(f"\n{SEPARATOR}\n")[:-1]


def lisp_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def our_print(snippet):
    registry = PackageRegistry()
    [form] = read_all(snippet, "snippet.lisp", registry, features=frozenset({"SBCL"}))
    return prin1_to_string(form, registry.cl_user)


@pytest.mark.skipif(shutil.which("sbcl") is None, reason="needs sbcl")
def test_snippets_read_as_sbcl_reads_them():
    expected = sbcl_prints(SNIPPETS)
    assert [our_print(snippet) for snippet in SNIPPETS] == expected


BASE_TOKENS = ["10", "2", "a", "a.", "10.", "1e5", "1.5", "-ff", "+1/2", "ff/a", "z", ".5",
               "1e", "-", "+.", "1.e3", "12/", "/1"]
BASES = [2, 8, 16, 36]


@pytest.mark.skipif(shutil.which("sbcl") is None, reason="needs sbcl")
def test_tokens_read_in_other_bases_as_sbcl_reads_them():
    program = "\n".join(
        f'(write-line (let ((*package* (find-package "CL-USER")) (*read-base* {base})) '
        f'(prin1-to-string (read-from-string {lisp_string(token)}))))'
        for base in BASES for token in BASE_TOKENS)
    completed = subprocess.run(["sbcl", "--script"], input=program, capture_output=True,
                               text=True, check=True, timeout=60)
    ours = []
    for base in BASES:
        for token in BASE_TOKENS:
            registry = PackageRegistry()
            form = Reader(token, "snippet.lisp", registry, read_base=base).read()
            ours.append(prin1_to_string(form, registry.cl_user))
    assert ours == completed.stdout.splitlines()
