"""MachineReaderHooks: the reader runs `#.`, Lisp reader macros and `#S` on a session's machine,
form by form, as a loader that interleaves reading and evaluating does."""

import pytest

from cram_sfi.explorer import Session
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.machine import Machine
from cram_sfi.machine.reading import configure_reader, state_hooks
from cram_sfi.reader import EOF, Reader, ReaderError


@pytest.fixture(scope="module")
def session():
    return Session()


def load_and_print_last(session, text):
    """Read and load `text` form by form; the printed value of the last form."""
    reader = Reader(text, "test.lisp", session.registry,
                    hooks=state_hooks(session.image, session.solver, session))
    value = None
    while True:
        configure_reader(reader, Machine(session.image, session.solver, session.state))
        form = reader.read()
        if form is EOF:
            return value
        value = evaluate(session, form, reader.package)


def evaluate(session, form, package):
    from cram_sfi.explorer import TopLevelForms

    exploration = session.run(TopLevelForms(((form, package),)))
    [result] = exploration.results
    assert result.kind == "value", result
    session.state = result.state.with_changes(node=None, kont=session.state.kont, env=(),
                                              mv=None, site=None, trace=None)
    return prin1_to_string(result.value, session.registry.cl_user)


def test_read_eval_sees_what_was_loaded_before(session):
    assert load_and_print_last(session, "(defconstant +width+ 5) '#.(* +width+ 2)") == "10"


def test_dispatch_macro_defined_at_compile_time_reads_the_next_form(session):
    text = """
    (eval-when (:compile-toplevel :load-toplevel :execute)
      (defun sharp-l-reader (stream sub-char argument)
        (declare (ignore sub-char argument))
        (list 'lambda '(!1) (read stream t nil t)))
      (setf *readtable* (copy-readtable *readtable*))
      (set-dispatch-macro-character #\\# #\\L #'sharp-l-reader))
    (funcall #L(list !1 !1) 3)
    """
    assert load_and_print_last(session, text) == "(3 3)"


def test_macro_character_function_reads_characters_from_the_text(session):
    text = """
    (defun read-bracketed (stream char)
      (declare (ignore char))
      (coerce (loop for c = (read-char stream) until (char= c #\\]) collect c) 'string))
    (setf *readtable* (copy-readtable nil))
    (set-macro-character #\\[ #'read-bracketed)
    (list [abc] [d e])
    """
    assert load_and_print_last(session, text) == '("abc" "d e")'


def test_structure_is_made_by_its_constructor(session):
    text = """
    (defun make-point (&key x y) (list :point x y))
    '#S(point :x 1 :y 2)
    """
    assert load_and_print_last(session, text) == "(:POINT 1 2)"


def test_error_in_read_eval_is_a_reader_error_at_its_position(session):
    with pytest.raises(ReaderError) as raised:
        load_and_print_last(session, "\n  #.(error \"no\")")
    assert (raised.value.span.line, raised.value.span.column) == (2, 2)
    assert "SIMPLE-ERROR" in raised.value.message and "no" in raised.value.message


def test_read_eval_that_forks_is_a_reader_error(session):
    with pytest.raises(ReaderError, match="one path"):
        load_and_print_last(session, "#.(if (sfi:sym-bool) 1 2)")


def test_read_eval_of_a_value_known_only_at_run_time_is_a_reader_error(tmp_path):
    from cram_sfi.explorer import Session

    (tmp_path / "a.lisp").write_text("(defparameter *x* '#.(get-universal-time))\n")
    loaded = Session().load([str(tmp_path / "a.lisp")])
    assert [(d.code, d.span.line) for d in loaded.diagnostics] == [("reader-error", 1)]
