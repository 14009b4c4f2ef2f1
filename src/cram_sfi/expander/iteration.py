"""The iteration macros DOLIST DOTIMES DO DO*: a BLOCK NIL around a TAGBODY loop."""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Symbol

from .forms import call, is_constant, let, progn
from .syntax import (
    MacroEnvironment,
    Malformed,
    arguments,
    expect,
    is_variable,
    macro,
    proper_items,
    split_declarations,
)


def _loop_header(whole: Cons, header: object) -> tuple[Symbol, object, object]:
    """(var, form, result) from `(var form [result])`."""
    expect(isinstance(header, Cons), whole)
    items = proper_items(header, whole)
    expect(len(items) in (2, 3) and is_variable(items[0]), whole)
    return items[0], items[1], items[2] if len(items) == 3 else None


@macro("DOLIST")
def dolist(whole: Cons, env: MacroEnvironment) -> object:
    """(dolist (var list-form [result]) declaration... statement...)

    Binds var afresh to each element in turn; the result form sees var bound to NIL.
    """
    header, *body = arguments(whole, 1)
    var, list_form, result = _loop_header(whole, header)
    declarations, statements = split_declarations(body)
    rest, next_tag, end_tag = env.gensym("LIST"), env.gensym("NEXT"), env.gensym("END")
    element = let(whole, "LET", [(var, call(whole, "CAR", rest))], [
        *declarations,
        call(whole, "SETQ", rest, call(whole, "CDR", rest)),
        call(whole, "TAGBODY", *statements)])
    iterate = call(whole, "TAGBODY",
                   next_tag,
                   call(whole, "IF", call(whole, "ENDP", rest), call(whole, "GO", end_tag), NIL),
                   element,
                   call(whole, "GO", next_tag),
                   end_tag)
    finish = [] if result is None else [let(whole, "LET", [(var, NIL)], [result])]
    return call(whole, "BLOCK", NIL, let(whole, "LET", [(rest, list_form)], [iterate, *finish]))


@macro("DOTIMES")
def dotimes(whole: Cons, env: MacroEnvironment) -> object:
    """(dotimes (var count-form [result]) declaration... statement...)

    Steps one binding of var from 0 below the count; the result form sees var = count.
    """
    header, *body = arguments(whole, 1)
    var, count_form, result = _loop_header(whole, header)
    declarations, statements = split_declarations(body)
    next_tag, end_tag = env.gensym("NEXT"), env.gensym("END")
    bindings = [(var, 0)]
    count = count_form
    if not is_constant(count_form):
        count = env.gensym("COUNT")
        bindings.insert(0, (count, count_form))
    iterate = call(whole, "TAGBODY",
                   next_tag,
                   call(whole, "IF", call(whole, ">=", var, count), call(whole, "GO", end_tag),
                        NIL),
                   *statements,
                   call(whole, "SETQ", var, call(whole, "1+", var)),
                   call(whole, "GO", next_tag),
                   end_tag)
    finish = [] if result is None else [result]
    return call(whole, "BLOCK", NIL,
                let(whole, "LET*", bindings, [*declarations, iterate, *finish]))


def _do_variable(whole: Cons, spec: object) -> tuple[Symbol, object, object | None]:
    """(var, init, step or None) from `var`, `(var)`, `(var init)` or `(var init step)`."""
    if is_variable(spec):
        return spec, NIL, None
    expect(isinstance(spec, Cons), whole)
    items = proper_items(spec, whole)
    expect(1 <= len(items) <= 3 and is_variable(items[0]), spec)
    init = items[1] if len(items) > 1 else NIL
    return items[0], init, items[2] if len(items) == 3 else None


def _do(whole: Cons, env: MacroEnvironment, binder: str, stepper: str) -> object:
    specs, end_clause, *body = arguments(whole, 2)
    variables = [_do_variable(whole, spec) for spec in proper_items(specs, whole)]
    if not isinstance(end_clause, Cons):
        raise Malformed(whole)
    end_test, *results = proper_items(end_clause, whole)
    declarations, statements = split_declarations(body)
    next_tag = env.gensym("NEXT")
    steps = [item for var, _init, step in variables if step is not None for item in (var, step)]
    stepping = [call(whole, stepper, *steps)] if steps else []
    finish = call(whole, "RETURN-FROM", NIL, progn(whole, results))
    iterate = call(whole, "TAGBODY",
                   next_tag,
                   call(whole, "IF", end_test, finish, NIL),
                   *statements,
                   *stepping,
                   call(whole, "GO", next_tag))
    bindings = [(var, init) for var, init, _step in variables]
    return call(whole, "BLOCK", NIL, let(whole, binder, bindings, [*declarations, iterate]))


@macro("DO")
def do(whole: Cons, env: MacroEnvironment) -> object:
    """(do ((var [init [step]])...) (end-test result...) declaration... statement...)

    Binds in parallel, tests before each iteration, steps in parallel (PSETQ).
    """
    return _do(whole, env, "LET", "PSETQ")


@macro("DO*")
def do_star(whole: Cons, env: MacroEnvironment) -> object:
    """(do* ((var [init [step]])...) (end-test result...) declaration... statement...)

    Binds in sequence, tests before each iteration, steps in sequence (SETQ).
    """
    return _do(whole, env, "LET*", "SETQ")


