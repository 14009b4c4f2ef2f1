"""Every incomplete reason says where in the sources it happened."""

from __future__ import annotations

from cram_sfi.explorer import Session, evaluate_in_session


def test_an_incomplete_reason_names_the_analysed_call_it_happened_in(tmp_path):
    source = tmp_path / "plan.lisp"
    source.write_text("(defun shout (name)\n  (string-upcase (symbol-name name)))\n"
                      "(defun greet () (shout (unknown-name)))\n")
    session = Session()
    session.load([str(source)])
    result = evaluate_in_session(session, "(greet)", assume_unknown=True)
    assert not result.complete
    assert any(f"{source}:2:" in reason or f"{source}:3:" in reason
               for reason in result.incomplete_reasons), result.incomplete_reasons


def test_an_incomplete_reason_that_says_where_already_is_kept_as_it_is(tmp_path):
    from cram_sfi.machine.machine import Machine

    reason = "unsupported construct SB-ALIEN:DEREF at plan.lisp:4:2: not modelled"
    assert Machine.located(_NoSite(), reason, None) == reason


class _NoSite:
    site = None
