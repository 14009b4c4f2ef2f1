"""Condition macros: HANDLER-CASE IGNORE-ERRORS ASSERT CHECK-TYPE. ASSERT offers a CONTINUE
restart that tests again, CHECK-TYPE a STORE-VALUE restart that stores its value in the place
and checks again (RESTART-CASE is a macro of the prelude, prelude/02-restarts.lisp); neither
asks the user for new values (there is no user)."""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, cl_symbol, keyword

from .forms import call, form, let, quoted
from .syntax import (
    MacroEnvironment,
    arguments,
    expect,
    is_variable,
    macro,
    proper_items,
)

NO_ERROR = keyword("NO-ERROR")


def _handler_clause(whole: Cons, clause: object) -> tuple[object, list[object], list[object]]:
    """(typespec or :no-error, lambda list items, body) of one HANDLER-CASE clause."""
    expect(isinstance(clause, Cons), whole)
    items = proper_items(clause, whole)
    expect(len(items) >= 2, clause)
    type_spec, variables, *body = items
    lambda_list = proper_items(variables, clause)
    if type_spec is not NO_ERROR:
        expect(len(lambda_list) <= 1 and all(map(is_variable, lambda_list)), clause)
    return type_spec, lambda_list, body


@macro("HANDLER-CASE")
def handler_case(whole: Cons, env: MacroEnvironment) -> object:
    """(handler-case form (type ([var]) body...)... [(:no-error lambda-list body...)])

    Runs form; when a condition of a clause's type is signalled, unwinds to the handler-case and
    runs the first such clause with var bound to the condition. Without a condition, the values of
    form go to the :no-error clause, if any.
    """
    expression, *clause_forms = arguments(whole, 1)
    clauses = [_handler_clause(whole, clause) for clause in clause_forms]
    no_errors = [clause for clause in clauses if clause[0] is NO_ERROR]
    expect(len(no_errors) <= 1, whole, "at most one :NO-ERROR clause is allowed")
    if no_errors:
        others = [clause_form for clause_form, clause in zip(clause_forms, clauses, strict=True)
                  if clause[0] is not NO_ERROR]
        return _with_no_error(whole, env, expression, no_errors[0], others)
    if not clauses:
        return expression
    return _handled(whole, env, expression, clauses)


def _handled(whole: Cons, env: MacroEnvironment, expression: object,
             clauses: list[tuple[object, list[object], list[object]]]) -> object:
    """BLOCK, TAGBODY and HANDLER-BIND: a handler saves the condition, unwinds with GO to its
    clause's tag, and the clause's body runs there."""
    block, condition = env.gensym("HANDLER-CASE"), env.gensym("CONDITION")
    handlers, tagged_bodies = [], []
    for type_spec, variables, body in clauses:
        tag, argument = env.gensym("CLAUSE"), env.gensym("C")
        handler = call(whole, "LAMBDA", form(whole, argument),
                       call(whole, "SETQ", condition, argument), call(whole, "GO", tag))
        handlers.append(form(whole, type_spec, call(whole, "FUNCTION", handler)))
        bindings = [(variables[0], condition)] if variables else []
        tagged_bodies += [tag, call(whole, "RETURN-FROM", block, let(whole, "LET", bindings, body))]
    protected = call(whole, "HANDLER-BIND", form(whole, *handlers), expression)
    tagbody = call(whole, "TAGBODY", call(whole, "RETURN-FROM", block, protected), *tagged_bodies)
    return call(whole, "BLOCK", block, let(whole, "LET", [(condition, NIL)], [tagbody]))


def _with_no_error(whole: Cons, env: MacroEnvironment, expression: object,
                   no_error: tuple[object, list[object], list[object]],
                   others: list[object]) -> object:
    """The values of a normal return go to the :no-error clause as its lambda's arguments."""
    _type, lambda_list, body = no_error
    error_return, normal_return = env.gensym("ERROR-RETURN"), env.gensym("NORMAL-RETURN")
    handled = call(whole, "HANDLER-CASE",
                   call(whole, "RETURN-FROM", normal_return, expression), *others)
    values = call(whole, "BLOCK", normal_return, call(whole, "RETURN-FROM", error_return, handled))
    function = call(whole, "FUNCTION", call(whole, "LAMBDA", form(whole, *lambda_list), *body))
    return call(whole, "BLOCK", error_return, call(whole, "MULTIPLE-VALUE-CALL", function, values))


@macro("IGNORE-ERRORS")
def ignore_errors(whole: Cons, env: MacroEnvironment) -> object:
    """(ignore-errors form...)

    The values of the forms, or NIL and the condition when an ERROR is signalled.
    """
    body = arguments(whole)
    condition = env.gensym("CONDITION")
    on_error = form(whole, cl_symbol("ERROR"), form(whole, condition),
                    call(whole, "VALUES", NIL, condition))
    return call(whole, "HANDLER-CASE", call(whole, "PROGN", *body), on_error)


def _error_call(origin: Cons, condition_type: str, *initargs: object) -> object:
    """`(error 'condition-type :initarg value ...)`, initargs given as "NAME", value pairs."""
    args = [keyword(item) if index % 2 == 0 else item for index, item in enumerate(initargs)]
    return call(origin, "ERROR", quoted(origin, cl_symbol(condition_type)), *args)


@macro("ASSERT")
def assert_(whole: Cons, env: MacroEnvironment) -> object:
    """(assert test-form [(place...) [datum-form argument-form...]])

    NIL if test-form is true, else signals: `(error datum-form argument-form...)` when a datum
    is given, else a SIMPLE-ERROR "The assertion ~S failed."; its CONTINUE restart tests again.
    """
    test, *rest = arguments(whole, 1)
    if rest:
        proper_items(rest[0], whole)
    if len(rest) >= 2:
        failure = call(whole, "ERROR", *rest[1:])
    else:
        failure = _error_call(whole, "SIMPLE-ERROR",
                              "FORMAT-CONTROL", "The assertion ~S failed.",
                              "FORMAT-ARGUMENTS", call(whole, "LIST", quoted(whole, test)))
    return _until(whole, env, [], test, failure, ("CONTINUE", [], [], "Retry assertion."))


def _until(whole: Cons, env: MacroEnvironment, bindings: list, test: object, failure: object,
           restart: tuple) -> object:
    """NIL once `test` is true (with `bindings` made before each test); until then, `failure`
    is signalled with the restart (name, lambda list, body, report) that runs its body and
    tests again."""
    name, lambda_list, body, report = restart
    again = env.gensym("AGAIN")
    clause = form(whole, cl_symbol(name), form(whole, *lambda_list), keyword("REPORT"), report,
                  *body, call(whole, "GO", again))
    attempt = [call(whole, "WHEN", test, call(whole, "RETURN", NIL)),
               call(whole, "RESTART-CASE", failure, clause)]
    return call(whole, "BLOCK", NIL,
                call(whole, "TAGBODY", again, let(whole, "LET", bindings, attempt)))


@macro("CHECK-TYPE")
def check_type(whole: Cons, env: MacroEnvironment) -> object:
    """(check-type place typespec [string])

    NIL if the place's value is of the type, else signals a SIMPLE-TYPE-ERROR, whose
    STORE-VALUE restart stores its argument in the place and checks again.
    """
    place, type_spec, *description = arguments(whole, 2, 3)
    expect(not description or isinstance(description[0], str), whole)
    value, new = env.gensym("VALUE"), env.gensym("NEW")
    if description:
        control, what = "The value of ~S is ~S, which is not ~A.", description[0]
    else:
        control, what = "The value of ~S is ~S, which is not of type ~S.", quoted(whole, type_spec)
    arguments_list = call(whole, "LIST", quoted(whole, place), value, what)
    failure = _error_call(whole, "SIMPLE-TYPE-ERROR",
                          "DATUM", value, "EXPECTED-TYPE", quoted(whole, type_spec),
                          "FORMAT-CONTROL", control, "FORMAT-ARGUMENTS", arguments_list)
    test = call(whole, "TYPEP", value, quoted(whole, type_spec))
    store = call(whole, "SETF", place, new)
    return _until(whole, env, [(value, place)], test, failure,
                  ("STORE-VALUE", [new], [store], "Supply a new value."))
