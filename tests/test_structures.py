"""Structures beyond what the SBCL conformance cases show: the #S constructor the reader's
hook calls, and printing structures that the machine keeps in its heap."""

import pytest

from cram_sfi.explorer import Session, evaluate_in_session, evaluate_source
from cram_sfi.lisp.data import keyword
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.machine import Machine
from cram_sfi.machine.structures import make_structure, printable


def session_with(source: str) -> Session:
    session = Session()
    session.load_text(source, "<test>")
    return session


def machine(session: Session) -> Machine:
    return Machine(session.image, session.solver, session.state)


def test_make_structure_calls_the_keyword_constructor_with_the_initargs():
    session = session_with("(defstruct point x (y 7))")
    m = machine(session)
    name = session.registry.cl_user.find_symbol("POINT")
    point = make_structure(session.image, m, name, [keyword("X"), 1])
    printed = printable(m.heap_get, point, session.registry.cl_user)
    assert printed.lisp_print(True) == "#S(POINT :X 1 :Y 7)"


def test_make_structure_of_a_name_that_is_no_structure_is_an_error():
    session = session_with("(defclass not-a-structure () ())")
    name = session.registry.cl_user.find_symbol("NOT-A-STRUCTURE")
    with pytest.raises(LispError):
        make_structure(session.image, machine(session), name, [])


def test_princ_and_format_print_structure_slots():
    result = evaluate_source("""
        (defstruct item name (count 0))
        (let ((i (make-item :name "cup")))
          (list (princ-to-string i) (prin1-to-string i) (format nil "~a / ~s" i (list i))))""")
    assert [o.printed for o in result.outcomes] == [
        '("#S(ITEM :NAME cup :COUNT 0)" "#S(ITEM :NAME \\"cup\\" :COUNT 0)" '
        '"#S(ITEM :NAME cup :COUNT 0) / (#S(ITEM :NAME \\"cup\\" :COUNT 0))")']


def test_a_structure_containing_itself_prints_without_looping():
    result = evaluate_source("""
        (defstruct node next)
        (let ((n (make-node))) (setf (node-next n) n) (prin1-to-string n))""")
    assert [o.printed for o in result.outcomes] == ['"#S(NODE :NEXT #S(NODE))"']


def test_forked_paths_each_see_their_own_structure_slots():
    session = session_with("(defstruct counter (n 0))")
    result = evaluate_in_session(session, """
        (let ((c (make-counter)))
          (if (sfi:sym-bool "b") (setf (counter-n c) 1) (setf (counter-n c) 2))
          (counter-n c))""")
    assert sorted(o.printed for o in result.outcomes) == ["1", "2"]
