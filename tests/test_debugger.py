"""The debugger is where an unhandled condition escapes: *DEBUGGER-HOOK* is called first
(INVOKE-DEBUGGER and unhandled errors), BREAK enters it (so its condition escapes), and so
does signalling a condition of the type *BREAK-ON-SIGNALS* names."""

from cram_sfi.explorer import evaluate_source


def outcomes(source: str) -> list[tuple[str, str]]:
    return [(o.kind, o.printed) for o in evaluate_source(source).outcomes]


def test_debugger_hook_is_called_for_an_unhandled_error():
    assert outcomes("""
        (block done
          (let ((*debugger-hook* (lambda (condition hook)
                                   (declare (ignore hook))
                                   (return-from done (list 'hooked (type-of condition))))))
            (error 'program-error)))""") == [("value", "(HOOKED PROGRAM-ERROR)")]


def test_debugger_hook_is_not_called_for_a_handled_error():
    assert outcomes("""
        (let ((*debugger-hook* (lambda (c h) (declare (ignore c h)) (error "hook called"))))
          (handler-case (error "x") (error () 'handled)))""") == [("value", "HANDLED")]


def test_invoke_debugger_calls_the_hook_then_escapes():
    assert outcomes("""
        (defvar *seen* nil)
        (let ((*debugger-hook* (lambda (c h) (declare (ignore c h)) (setq *seen* t))))
          (invoke-debugger (make-condition 'simple-error :format-control "x"
                                                         :format-arguments nil)))
        """) == [("condition", "COMMON-LISP:SIMPLE-ERROR")]


def test_break_enters_the_debugger():
    assert outcomes('(progn (break "stop here") 1)') == [
        ("condition", "COMMON-LISP:SIMPLE-CONDITION")]


def test_break_is_not_seen_by_handlers():
    assert outcomes("(handler-case (break) (condition () 'caught))") == [
        ("condition", "COMMON-LISP:SIMPLE-CONDITION")]


def test_break_on_signals_enters_the_debugger_before_handlers_run():
    assert outcomes("""
        (let ((*break-on-signals* 'simple-error))
          (handler-case (error "x") (error () 'handled)))""") == [
        ("condition", "COMMON-LISP:SIMPLE-ERROR")]


def test_break_on_signals_of_another_type_changes_nothing():
    assert outcomes("""
        (let ((*break-on-signals* 'type-error))
          (handler-case (error "x") (error () 'handled)))""") == [("value", "HANDLED")]
