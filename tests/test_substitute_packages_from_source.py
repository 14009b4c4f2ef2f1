"""A substituted system found on disk lends its substitute the names of its real packages: the
`defpackage` forms of its own files (read, never run) give the names, nicknames and exports,
so code over it reads as it would over the real system; nothing else of those files is
loaded."""

from __future__ import annotations

from cram_sfi.explorer import Session, evaluate_in_session
from cram_sfi.loader.systems import system_search

# cram-tf is always substituted (a tf listener: ROS); its real package has a nickname.
CRAM_TF_ASD = '(defsystem "cram-tf" :components ((:file "package") (:file "tf")))\n'
CRAM_TF_PACKAGE = """\
(defpackage :cram-tf
  (:nicknames :ctf)
  (:use :cl :roslisp)
  (:export #:frame-of #:*fixed-frame*))
"""
CRAM_TF_CODE = "(in-package :cram-tf)\n(defun frame-of (x) (roslisp:ros-info x))\n"
PLANS_ASD = '(defsystem "plans" :depends-on ("cram-tf") :components ((:file "plans")))\n'
PLANS = """\
(defpackage :plans (:use :cl))
(in-package :plans)
(defun frame () (list (eq 'ctf:frame-of 'cram-tf:frame-of) cram-tf:*fixed-frame*))
"""


def test_a_substitute_has_the_real_packages_names_nicknames_and_exports(tmp_path):
    tf = tmp_path / "cram_tf"
    tf.mkdir()
    (tf / "cram-tf.asd").write_text(CRAM_TF_ASD)
    (tf / "package.lisp").write_text(CRAM_TF_PACKAGE)
    (tf / "tf.lisp").write_text(CRAM_TF_CODE)
    (tmp_path / "plans.asd").write_text(PLANS_ASD)
    (tmp_path / "plans.lisp").write_text(PLANS)
    session = Session()
    loaded = session.load([str(tmp_path / "plans.asd")], systems=system_search([str(tmp_path)], []))
    assert [d.code for d in loaded.diagnostics if d.severity != "info"] == []
    assert [str(file.path) for file in loaded.files] == [str(tmp_path / "plans.lisp")]
    result = evaluate_in_session(session, "(list (plans::frame) (fboundp 'ctf:frame-of) "
                                          "(mapcar #'package-name (package-use-list :ctf)))",
                                 assume_unknown=True)
    (outcome,) = result.outcomes
    # *fixed-frame* nobody defines: an assumed value
    assert outcome.printed.startswith("((T ") and outcome.printed.endswith(
        ") NIL (\"COMMON-LISP\"))")
