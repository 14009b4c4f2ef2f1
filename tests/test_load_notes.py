"""Load-time notes on plans, as SBCL's compiler gives them: misspelt failure classes, macros,
package prefixes and retry counters are errors at their file:line:col with a did-you-mean."""

import textwrap
from pathlib import Path

from cram_sfi.cli import main

EXAMPLE = str(Path(__file__).parent.parent / "examples" / "fetch_and_deliver")
PLANS = """\
(defpackage :typo-plans (:use :cl))
(in-package :typo-plans)

(cpl:def-cram-function go-somewhere ()
  (cpl:with-failure-handling
      (({handler} (e)
         (declare (ignore e))
         (return nil)))
    (exe:perform (desig:a motion (type going)))))
"""


def check(capsys, tmp_path, text: str, *argv: str) -> tuple[int, str]:
    path = tmp_path / "plans.lisp"
    path.write_text(textwrap.dedent(text))
    code = main(["check", str(path), "--all-plans", "--quiet", *argv])
    return code, capsys.readouterr().err


def test_a_misspelt_failure_class_is_an_error_at_the_handler(capsys, tmp_path):
    code, err = check(capsys, tmp_path,
                      PLANS.format(handler="common-fail:navigation-low-level-failur"))
    assert code == 2
    assert "plans.lisp:6:7: error: a handler for COMMON-FAIL:NAVIGATION-LOW-LEVEL-FAILUR, " \
           "which names no condition class or type; did you mean " \
           "COMMON-FAIL:NAVIGATION-LOW-LEVEL-FAILURE? [undefined-failure-class]" in err
    assert "Traceback" not in err


def test_a_misspelt_package_prefix_suggests_the_class_and_the_package(capsys, tmp_path):
    code, err = check(capsys, tmp_path,
                      PLANS.format(handler="comon-fail:navigation-low-level-failure"))
    assert code == 2
    assert "plans.lisp:6:7: error: a handler for COMON-FAIL:NAVIGATION-LOW-LEVEL-FAILURE, " \
           "which names no condition class or type; did you mean " \
           "COMMON-FAIL:NAVIGATION-LOW-LEVEL-FAILURE?" in err


def test_the_warnings_of_loading_are_said_with_its_errors(capsys, tmp_path):
    code, err = check(capsys, tmp_path, PLANS.format(
        handler="comon-fail:navigation-low-level-failure"))
    assert code == 2
    assert "warning: package COMON-FAIL is not defined in the files read so far" in err
    assert "error: a handler for COMON-FAIL:NAVIGATION-LOW-LEVEL-FAILURE" in err


def test_a_misspelt_package_prefix_warning_suggests_the_package(capsys, tmp_path):
    path = tmp_path / "plans.lisp"
    path.write_text("(defun locate () (comon-fail:whatever))\n")
    main(["inventory", str(path)])
    assert "package COMON-FAIL is not defined in the files read so far: created it " \
           "(using COMMON-LISP); a later defpackage of it takes it over; did you mean " \
           "COMMON-FAIL? [unknown-package]" in capsys.readouterr().err


def test_a_handler_for_a_class_of_a_system_not_loaded_is_a_warning(capsys, tmp_path):
    code, err = check(capsys, tmp_path, PLANS.format(handler="unloaded-lib:its-failure"))
    assert code != 2
    assert "warning: a handler for UNLOADED-LIB:ITS-FAILURE, which names no condition " \
           "class or type (its package is defined nowhere" in err


def test_a_handler_for_a_class_of_a_system_not_loaded_makes_the_path_incomplete(capsys,
                                                                              tmp_path):
    path = tmp_path / "plans.lisp"
    path.write_text(PLANS.format(handler="unloaded-lib:its-failure"))
    code = main(["check", str(path), "--all-plans", "--quiet"])
    assert code == 3
    assert "incomplete: a handler's type cannot be tested (unknown type specifier " \
           "UNLOADED-LIB:ITS-FAILURE)" in capsys.readouterr().out


def test_a_misspelt_macro_is_an_error_at_its_call(capsys, tmp_path):
    text = PLANS.format(handler="common-fail:navigation-low-level-failure").replace(
        "cpl:with-failure-handling", "cpl:with-failure-handlng")
    code, err = check(capsys, tmp_path, text)
    assert code == 2
    assert "plans.lisp:5:2: error: CPL:WITH-FAILURE-HANDLNG is not defined as a macro or " \
           "function, and its arguments are binding forms (a misspelt macro?); did you mean " \
           "CPL:WITH-FAILURE-HANDLING? [undefined-operator]" in err
    assert "PROGRAM-ERROR" not in err


def test_a_symbol_not_external_in_its_package_is_a_warning_with_a_suggestion(capsys,
                                                                            tmp_path):
    path = tmp_path / "plans.lisp"
    path.write_text("(defun f () (cpl:with-failure-handlng))\n")
    main(["inventory", str(path)])
    assert "plans.lisp:1:13: warning: WITH-FAILURE-HANDLNG is not an external symbol of the " \
           "package CRAM-LANGUAGE (SBCL's reader rejects cpl:with-failure-handlng); did you " \
           "mean CRAM-LANGUAGE:WITH-FAILURE-HANDLING? [not-external]" in capsys.readouterr().err


def test_a_misspelt_retry_counter_is_an_error_at_the_do_retry(capsys, tmp_path):
    code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (cpl:def-cram-function go-again ()
          (cpl:with-retry-counters ((tries 2))
            (cpl:with-failure-handling
                ((common-fail:navigation-low-level-failure (e)
                   (declare (ignore e))
                   (cpl:do-retry trys (cpl:retry))))
              (exe:perform (desig:a motion (type going))))))
        """)
    assert code == 2
    assert "plans.lisp:8:11: error: (cpl:do-retry trys ...): no enclosing with-retry-counters " \
           "binds TRYS (counters here: tries); did you mean tries? [undefined-retry-counter]" \
           in err


def test_a_retry_counter_a_user_macro_binds_is_no_error(capsys, tmp_path):
    code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (defmacro with-tries (&body body)
          `(cpl:with-retry-counters ((tries 2)) ,@body))
        (cpl:def-cram-function go-again ()
          (with-tries
            (cpl:with-failure-handling
                ((common-fail:navigation-low-level-failure (e)
                   (declare (ignore e))
                   (cpl:do-retry tries (cpl:retry))))
              (exe:perform (desig:a motion (type going))))))
        """)
    assert "undefined-retry-counter" not in err
    assert code == 1


def test_an_undefined_function_is_a_note_with_a_suggestion(capsys, tmp_path):
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (defun distance-to (x) x)
        (cpl:def-cram-function measure () (distance-too 1))
        """)
    assert "plans.lisp:4:34: note: undefined function TYPO-PLANS::DISTANCE-TOO (assumed to " \
           "return any value); did you mean TYPO-PLANS::DISTANCE-TO? [undefined-function]" in err


def test_a_function_the_model_declares_gets_no_undefined_note(capsys, tmp_path):
    (tmp_path / "cram-sfi.toml").write_text(
        '[functions."typo-plans::distance-to"]\nreasoning = true\nresult = "int"\n')
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (cpl:def-cram-function measure () (distance-to 1))
        """)
    assert "undefined-function" not in err


def test_an_unknown_plan_is_an_error_with_suggestions(capsys, tmp_path):
    code, err = check(capsys, tmp_path, PLANS.format(
        handler="common-fail:navigation-low-level-failure"), "--plan", "go-somwhere")
    assert code == 2
    assert "error: no plan or function named go-somwhere was loaded; did you mean " \
           "TYPO-PLANS:GO-SOMEWHERE? [unknown-plan]" in err


def test_an_action_type_nothing_performs_is_an_error_with_suggestions(capsys):
    code = main(["check", EXAMPLE, "--action", "navigatin", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2
    assert "no action-grounding rule or model plan performs actions of type navigatin" in err
    assert "did you mean navigating? [unknown-action]" in err


def test_a_model_entry_naming_a_function_nobody_defines_or_calls_is_a_warning(capsys,
                                                                             tmp_path):
    (tmp_path / "cram-sfi.toml").write_text(
        '[functions."typo-plans::distance-too"]\nreasoning = true\nresult = "int"\n')
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (cpl:def-cram-function measure () (distance-to 1))
        """)
    model = tmp_path / "cram-sfi.toml"
    assert f'{model}: warning: [functions."typo-plans::distance-too"] ' \
           "names a function the sources neither define nor call; did you mean " \
           "TYPO-PLANS::DISTANCE-TO? [unused-model-entry]" in err


def test_a_model_predicate_nothing_mentions_is_a_warning(capsys, tmp_path):
    (tmp_path / "cram-sfi.toml").write_text('[predicates."typo-plans::object-in-hnd"]\n'
                                            '[predicates."typo-plans::object-in-hand"]\n')
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (cpl:def-cram-function holding () (prolog:prolog '(object-in-hand ?object)))
        """)
    model = tmp_path / "cram-sfi.toml"
    assert f'{model}: warning: [predicates."typo-plans::object-in-hnd"] names a predicate ' \
           "the sources never mention; did you mean TYPO-PLANS::OBJECT-IN-HAND? " \
           "[unused-model-entry]" in err
    assert '"typo-plans::object-in-hand"]' not in err


def test_a_handler_for_a_class_a_substitute_package_lacks_is_a_warning(capsys, tmp_path):
    code, err = check(capsys, tmp_path, PLANS.format(handler="desig:no-such-failure-at-all"))
    assert code == 3
    assert "warning: a handler for DESIG:NO-SUCH-FAILURE-AT-ALL, which names no condition " \
           "class or type (cram-sfi's substitute of the package" in err


def test_a_handler_for_a_class_the_sources_package_lacks_is_an_error(capsys, tmp_path):
    code, err = check(capsys, tmp_path, PLANS.format(handler="typo-plans::nothing-like-this"))
    assert code == 2
    assert "error: a handler for TYPO-PLANS::NOTHING-LIKE-THIS, which names no condition " \
           "class or type [undefined-failure-class]" in err


def test_a_retry_counter_in_a_macro_template_is_no_error(capsys, tmp_path):
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (defmacro retry-going () `(cpl:do-retry going-retries (cpl:retry)))
        (cpl:def-cram-function go-again ()
          (cpl:with-retry-counters ((going-retries 2))
            (cpl:with-failure-handling
                ((common-fail:navigation-low-level-failure (e)
                   (declare (ignore e))
                   (retry-going)))
              (exe:perform (desig:a motion (type going))))))
        """)
    assert "undefined-retry-counter" not in err


def test_handler_clauses_spliced_into_a_template_are_not_checked(capsys, tmp_path):
    _code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (defmacro ignoring ((&rest conditions) &body body)
          `(handler-case (progn ,@body)
             ,@(loop for condition in conditions collect `(,condition (c) (values nil c)))))
        (cpl:def-cram-function quietly ()
          (ignoring (error) (exe:perform (desig:a motion (type going)))))
        """)
    assert "undefined-failure-class" not in err


def test_a_misspelt_class_in_handler_case_is_an_error(capsys, tmp_path):
    code, err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (cpl:def-cram-function go-safely ()
          (handler-case (exe:perform (desig:a motion (type going)))
            (common-fail:navigation-goal-not-reachd () nil)))
        """)
    assert code == 2
    assert "plans.lisp:5:4: error: a handler for COMMON-FAIL:NAVIGATION-GOAL-NOT-REACHD" in err


def test_a_circular_source_form_is_walked_once(capsys, tmp_path):
    code, _err = check(capsys, tmp_path, """\
        (defpackage :typo-plans (:use :cl))
        (in-package :typo-plans)
        (defparameter *ring* '#1=(a b . #1#))
        (cpl:def-cram-function go-round () (exe:perform (desig:a motion (type going))))
        """)
    assert code == 1


def test_a_handler_class_read_in_a_package_using_one_of_a_system_not_loaded_is_a_warning(
        capsys, tmp_path):
    plans = PLANS.replace("(:use :cl)", "(:use :cl :tf-library-not-loaded)") \
        .replace("(defpackage :typo-plans",
                 "(tf-library-not-loaded::touch)\n(defpackage :typo-plans")
    code, err = check(capsys, tmp_path, plans.format(handler="transform-stamped-error"))
    assert code == 3
    assert "warning: a handler for TYPO-PLANS::TRANSFORM-STAMPED-ERROR, which names no " \
           "condition class or type (its package uses TF-LIBRARY-NOT-LOADED" in err

