"""What the command line says of inputs that are no Lisp sources: empty directories, other
files, bytes that are no UTF-8."""

from cram_sfi.cli import main


def inventory(capsys, *paths) -> tuple[int, str]:
    code = main(["inventory", *map(str, paths)])
    return code, capsys.readouterr().err


def test_an_empty_directory_says_no_lisp_files_were_found_there(capsys, tmp_path):
    _code, err = inventory(capsys, tmp_path)
    assert f"{tmp_path}: warning: no .lisp files were found in this directory or below it " \
           f"[no-lisp-files]" in err


def test_a_non_lisp_file_given_by_name_is_an_error_naming_it(capsys, tmp_path):
    notes = tmp_path / "notes.txt"
    notes.write_text("hello\n")
    code, err = inventory(capsys, notes)
    assert code == 2
    assert f"{notes}: error: not a Lisp source file" in err
    assert "[not-lisp-file]" in err


def test_a_non_lisp_file_below_a_directory_is_skipped_with_a_note(capsys, tmp_path):
    (tmp_path / "notes.txt").write_text("(this is not lisp\n")
    (tmp_path / "plans.lisp").write_text("(defun f () 1)\n")
    code, err = inventory(capsys, tmp_path)
    assert code == 0
    assert f"{tmp_path}: note: a file below this directory is not read, its name not ending " \
           f"in .lisp: notes.txt [files-not-read]" in err
    assert "reader-error" not in err


def test_the_note_on_files_not_read_names_the_first_five(capsys, tmp_path):
    (tmp_path / "docs").mkdir()
    for name in ("a.txt", "b.lsp", "c.md", "d.cl", "e.org", "f.xml"):
        (tmp_path / "docs" / name).write_text("x\n")
    (tmp_path / ".gitignore").write_text("x\n")
    (tmp_path / "cram-sfi.toml").write_text("")  # the model: read
    _code, err = inventory(capsys, tmp_path)
    assert "6 files below this directory are not read, their names not ending in .lisp: " \
           "docs/a.txt, docs/b.lsp, docs/c.md, docs/d.cl, docs/e.org and 1 more" in err
    assert ".gitignore" not in err and "cram-sfi.toml" not in err


def test_check_of_an_empty_directory_says_no_lisp_files_were_found_there(capsys, tmp_path):
    code = main(["check", str(tmp_path), "--all-plans"])
    err = capsys.readouterr().err
    assert code == 2
    assert f"{tmp_path}: warning: no .lisp files were found in this directory or below it " \
           f"[no-lisp-files]" in err


def test_a_lisp_file_with_another_common_lisp_suffix_is_read(capsys, tmp_path):
    source = tmp_path / "plans.cl"
    source.write_text("(defun f () 1)\n")
    code, _err = inventory(capsys, source)
    assert code == 0


def test_undecodable_bytes_are_reported_at_their_line_and_column(capsys, tmp_path):
    source = tmp_path / "plans.lisp"
    source.write_bytes('(defun f ()\n  "äb\xff")\n'.encode().replace(b"\xc3\xbf", b"\xff"))
    code, err = inventory(capsys, source)
    assert code == 2
    assert f"{source}:2:5: error: not UTF-8 text (the byte 0xff here is no UTF-8)" in err


def test_a_load_error_at_a_top_level_atom_names_its_line_and_column(capsys, tmp_path):
    source = tmp_path / "plans.lisp"
    source.write_text('(defun f () 1)\n\n  "text" 42\n bar\n')
    code = main(["inventory", "--load", str(source)])
    assert code == 2
    assert capsys.readouterr().err.startswith(
        f"{source}:4:1: error: loading signalled COMMON-LISP:UNBOUND-VARIABLE")
