"""Whatever bytes a source file holds, loading it through the command line succeeds or fails
cleanly: exit 0, or exit 2 with every error at file:line:col; never a traceback, never the
internal-error exit 4, never past its time."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cram_sfi.cli import main
from cram_tree import cram_root

FUZZ_SETTINGS = settings(max_examples=25, deadline=None, derandomize=True, database=None,
                         suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                HealthCheck.too_slow])

LISP_BITS = [b"(", b")", b"'", b"`", b",", b",@", b"#(", b"#\\", b"#x", b"#b", b"#.", b"#+",
             b"#|", b"|#", b"|", b"\\", b'"', b";", b".", b":", b"::", b" ", b"\n", b"\t",
             b"defun", b"f", b"cpl:", b"common-fail:", b"1", b"1/3", b"1e5", b"-",
             b"(in-package :cl-user)", b"(defpackage :p (:use :cl))", b"(defvar *x* 1)"]
SPOILERS = [b"\x00", b"\xef\xbb\xbf", b"\xff", b"\xfe", b"\xc3", b"\xe2\x82", b"\xed\xa0\x80",
            b"\x80", b"\r", b"\x0c"]
# Each example loads in about a second (measured: 0.4 to 1.3 s on a loaded machine); one that
# takes this long hangs.
LOAD_SECONDS = 30


def load_cleanly(tmp_path: Path, content: bytes, capsys) -> None:
    path = tmp_path / "fuzz.lisp"
    path.write_bytes(content)
    started = time.monotonic()
    code = main(["inventory", "--load", str(path)])
    elapsed = time.monotonic() - started
    err = capsys.readouterr().err
    assert elapsed < LOAD_SECONDS, f"loading took {elapsed:.1f} s"
    assert "Traceback" not in err
    assert code in (0, 2), err
    errors = [line for line in err.splitlines() if ": error: " in line]
    if code == 2:
        assert errors, err
    for line in errors:
        assert re.match(rf"{re.escape(str(path))}:\d+:\d+: error: ", line), line


def lisp_like(pieces: list[bytes]) -> bytes:
    return b"".join(pieces)


@FUZZ_SETTINGS
@given(content=st.binary(max_size=200))
def test_random_bytes_load_or_fail_at_a_position(tmp_path, capsys, content):
    load_cleanly(tmp_path, content, capsys)


@FUZZ_SETTINGS
@given(pieces=st.lists(st.sampled_from(LISP_BITS + SPOILERS), max_size=60))
def test_lisp_like_text_with_nuls_boms_and_bad_utf8_loads_or_fails_at_a_position(
        tmp_path, capsys, pieces):
    load_cleanly(tmp_path, lisp_like(pieces), capsys)


@FUZZ_SETTINGS
@given(depth=st.integers(1, 20_000), closed=st.integers(0, 20_000),
       inner=st.sampled_from([b"", b"1", b"progn", b"let ((x 1))", b"quote"]))
def test_deep_nesting_loads_or_fails_at_a_position(tmp_path, capsys, depth, closed, inner):
    load_cleanly(tmp_path, b"(" * depth + inner + b")" * closed, capsys)


@FUZZ_SETTINGS
@given(digits=st.integers(4_000, 20_000), form=st.sampled_from(
    [b"(defvar *n* %s)", b"(defvar *n* -%s/7)", b"(defvar *n* #x%s)", b"(defvar *n* %s.5e3)",
     b"(defvar *n* 1e%s)", b"(defvar *n* (* %s %s))"]))
def test_huge_numbers_load_or_fail_at_a_position(tmp_path, capsys, digits, form):
    number = b"7" * digits
    load_cleanly(tmp_path, form.replace(b"%s", number), capsys)


@pytest.fixture
def cram_sources() -> list[Path]:
    return sorted(cram_root().rglob("*.lisp"))


@FUZZ_SETTINGS
@given(data=st.data())
def test_truncated_real_cram_files_load_or_fail_at_a_position(tmp_path, capsys, cram_sources,
                                                              data):
    source = data.draw(st.sampled_from(cram_sources), label="file")
    content = source.read_bytes()
    cut = data.draw(st.integers(0, len(content)), label="cut")
    load_cleanly(tmp_path, content[:cut], capsys)
