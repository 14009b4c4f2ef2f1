"""PRINT-UNREADABLE-OBJECT writes #<, the type, the body's output, an identity and > as SBCL
does, with a number of the machine's where SBCL writes an address."""

import re

from cram_sfi.explorer import evaluate_source
from cram_sfi.machine.state import linked_items


def output_of(source: str) -> str:
    (path,) = evaluate_source(source).exploration.results
    return "".join(linked_items(path.state.output))


CLASS = "(defclass pose () ((x :initarg :x :reader pose-x)))\n"


def test_type_and_body():
    assert output_of(CLASS + """(print-unreadable-object ((make-instance 'pose :x 3) t :type t)
                                  (format t "x=~a" 3))""") == "#<POSE x=3>"


def test_type_and_identity_without_a_body():
    text = output_of(CLASS + "(print-unreadable-object ((make-instance 'pose) t :type t "
                             ":identity t))")
    assert re.fullmatch(r"#<POSE \{[0-9A-F]+\}>", text)


def test_body_only():
    assert output_of("(print-unreadable-object (3 t) (princ 'inside))") == "#<INSIDE>"


def test_a_print_object_method_using_it_runs_when_called():
    assert output_of(CLASS + """
        (defmethod print-object ((p pose) stream)
          (print-unreadable-object (p stream :type t) (format stream "~a" (pose-x p))))
        (print-object (make-instance 'pose :x 7) t)""") == "#<POSE 7>"
