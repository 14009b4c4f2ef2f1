"""Conditionals, sequencing and small binding macros: WHEN UNLESS COND AND OR, the CASE and
TYPECASE families, PROG1 PROG2 PROG PROG* RETURN LAMBDA, and the multiple-value macros."""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, keyword

from .forms import call, form, let, progn, quoted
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

OTHERWISE = cl_symbol("OTHERWISE")
CATCH_ALL = object()  # the keys of an OTHERWISE or T clause


@macro("WHEN")
def when(whole: Cons, env: MacroEnvironment) -> object:
    """(when test form...)

    `(if test (progn form...) nil)`.
    """
    test, *body = arguments(whole, 1)
    return call(whole, "IF", test, progn(whole, body), NIL)


@macro("UNLESS")
def unless(whole: Cons, env: MacroEnvironment) -> object:
    """(unless test form...)

    `(if test nil (progn form...))`.
    """
    test, *body = arguments(whole, 1)
    return call(whole, "IF", test, NIL, progn(whole, body))


@macro("COND")
def cond(whole: Cons, env: MacroEnvironment) -> object:
    """(cond (test form...)...)

    A chain of IFs; a clause without forms yields its test's primary value.
    """
    clauses = arguments(whole)
    chain: object = NIL
    for index in reversed(range(len(clauses))):
        clause = clauses[index]
        expect(isinstance(clause, Cons), whole)
        test, *body = proper_items(clause, whole)
        if body:
            chain = call(clause, "IF", test, progn(clause, body), chain)
        elif index == len(clauses) - 1:
            chain = call(clause, "VALUES", test)
        else:
            chain = call(clause, "OR", test, chain)
    return chain


@macro("AND")
def and_(whole: Cons, env: MacroEnvironment) -> object:
    """(and form...)

    T with no forms, else `(if first (and rest...) nil)`; the last form gives all its values.
    """
    forms = arguments(whole)
    if not forms:
        return T
    if len(forms) == 1:
        return forms[0]
    return call(whole, "IF", forms[0], call(whole, "AND", *forms[1:]), NIL)


@macro("OR")
def or_(whole: Cons, env: MacroEnvironment) -> object:
    """(or form...)

    NIL with no forms; each form but the last is tested by its primary value, which is returned
    when true; the last form gives all its values.
    """
    forms = arguments(whole)
    if not forms:
        return NIL
    if len(forms) == 1:
        return forms[0]
    value = env.gensym("OR")
    rest = call(whole, "OR", *forms[1:])
    return let(whole, "LET", [(value, forms[0])], [call(whole, "IF", value, value, rest)])


def _case_chain(whole: Cons, env: MacroEnvironment, matcher, failure, exhaustive: bool) -> object:
    """The shared expansion of the CASE and TYPECASE families.

    `matcher(key, keys, clause)` builds the test of one clause; `failure(key, all_keys)` the form
    run when nothing matches (NIL for the non-exhaustive forms). Only those have a catch-all
    OTHERWISE or T clause; the exhaustive forms take T and OTHERWISE as ordinary keys, as SBCL does.
    """
    keyform, *clauses = arguments(whole, 1)
    key = env.gensym("KEY")
    parsed = [_case_clause(whole, clause, exhaustive) for clause in clauses]
    chain = failure(key, [keys for keys, _body, _clause in parsed if keys is not CATCH_ALL])
    for index in reversed(range(len(parsed))):
        keys, body, clause = parsed[index]
        if keys is CATCH_ALL:
            expect(index == len(parsed) - 1, clause,
                   "an OTHERWISE or T clause must be the last clause")
            chain = progn(clause, body)
        else:
            chain = call(clause, "IF", matcher(key, keys, clause), progn(clause, body), chain)
    return let(whole, "LET", [(key, keyform)], [chain])


def _case_clause(whole: Cons, clause: object,
                 exhaustive: bool) -> tuple[object, list[object], object]:
    """(keys, body, clause); keys is CATCH_ALL for an OTHERWISE or T clause."""
    if not isinstance(clause, Cons):
        raise Malformed(whole)
    keys, *body = proper_items(clause, whole)
    if keys in (OTHERWISE, T) and not exhaustive:
        keys = CATCH_ALL
    return keys, body, clause


def _key_list(keys: object, clause: object) -> list[object]:
    """The keys a CASE clause names: a list of keys, or one atom."""
    return proper_items(keys, clause) if isinstance(keys, Cons) or keys is NIL else [keys]


def _eql_test(key: Symbol, keys: object, clause: object) -> object:
    """`(eql key 'k)` for one key, `(if (eql key 'k1) t (eql key 'k2))` for more."""
    test: object = NIL
    for each in reversed(_key_list(keys, clause)):
        match = call(clause, "EQL", key, quoted(clause, each))
        test = match if test is NIL else call(clause, "IF", match, T, test)
    return test


def _typep_test(key: Symbol, type_spec: object, clause: object) -> object:
    return call(clause, "TYPEP", key, quoted(clause, type_spec))


def _no_failure(key: Symbol, keys: list[object]) -> object:
    return NIL


def _type_error(origin: Cons, key: Symbol, expected_type: object) -> object:
    """`(error 'type-error :datum key :expected-type 'expected-type)`."""
    return call(origin, "ERROR", quoted(origin, cl_symbol("TYPE-ERROR")),
                keyword("DATUM"), key,
                keyword("EXPECTED-TYPE"), quoted(origin, expected_type))


def _member_failure(whole: Cons):
    def failure(key: Symbol, keys: list[object]) -> object:
        members = [each for clause_keys in keys for each in _key_list(clause_keys, whole)]
        return _type_error(whole, key, form(whole, cl_symbol("MEMBER"), *members))

    return failure


def _or_failure(whole: Cons):
    def failure(key: Symbol, types: list[object]) -> object:
        return _type_error(whole, key, form(whole, cl_symbol("OR"), *types))

    return failure


@macro("CASE")
def case(whole: Cons, env: MacroEnvironment) -> object:
    """(case keyform ((key...) form...)... [(otherwise form...)])

    Tests the key's value with EQL against each clause's keys in turn (a single atom key may
    stand for a list of one; T or OTHERWISE marks the last, catch-all clause).
    """
    return _case_chain(whole, env, _eql_test, _no_failure, exhaustive=False)


@macro("ECASE")
def ecase(whole: Cons, env: MacroEnvironment) -> object:
    """(ecase keyform ((key...) form...)...)

    Like CASE without a catch-all; no match signals a TYPE-ERROR expecting (member keys...).
    """
    return _case_chain(whole, env, _eql_test, _member_failure(whole), exhaustive=True)


@macro("CCASE")
def ccase(whole: Cons, env: MacroEnvironment) -> object:
    """(ccase keyplace ((key...) form...)...)

    As ECASE (the machine has no STORE-VALUE restart to offer).
    """
    return _case_chain(whole, env, _eql_test, _member_failure(whole), exhaustive=True)


@macro("TYPECASE")
def typecase(whole: Cons, env: MacroEnvironment) -> object:
    """(typecase keyform (type form...)... [(otherwise form...)])

    Tests the key's value with TYPEP against each clause's type in turn.
    """
    return _case_chain(whole, env, _typep_test, _no_failure, exhaustive=False)


@macro("ETYPECASE")
def etypecase(whole: Cons, env: MacroEnvironment) -> object:
    """(etypecase keyform (type form...)...)

    Like TYPECASE without a catch-all; no match signals a TYPE-ERROR expecting (or types...).
    """
    return _case_chain(whole, env, _typep_test, _or_failure(whole), exhaustive=True)


@macro("CTYPECASE")
def ctypecase(whole: Cons, env: MacroEnvironment) -> object:
    """(ctypecase keyplace (type form...)...)

    As ETYPECASE (the machine has no STORE-VALUE restart to offer).
    """
    return _case_chain(whole, env, _typep_test, _or_failure(whole), exhaustive=True)


@macro("PROG1")
def prog1(whole: Cons, env: MacroEnvironment) -> object:
    """(prog1 first-form form...)

    Evaluates every form in order and returns the primary value of the first.
    """
    first, *rest = arguments(whole, 1)
    value = env.gensym("PROG1")
    return let(whole, "LET", [(value, first)], [*rest, value])


@macro("PROG2")
def prog2(whole: Cons, env: MacroEnvironment) -> object:
    """(prog2 first-form second-form form...)

    `(progn first-form (prog1 second-form form...))`.
    """
    first, second, *rest = arguments(whole, 2)
    return call(whole, "PROGN", first, call(whole, "PROG1", second, *rest))


def _prog(whole: Cons, operator: str) -> object:
    bindings, *body = arguments(whole, 1)
    proper_items(bindings, whole)
    declarations, statements = split_declarations(body)
    tagbody = call(whole, "TAGBODY", *statements)
    return call(whole, "BLOCK", NIL, call(whole, operator, bindings, *declarations, tagbody))


@macro("PROG")
def prog(whole: Cons, env: MacroEnvironment) -> object:
    """(prog (var | (var [init])...) declaration... statement...)

    `(block nil (let (bindings) declarations... (tagbody statements...)))`.
    """
    return _prog(whole, "LET")


@macro("PROG*")
def prog_star(whole: Cons, env: MacroEnvironment) -> object:
    """(prog* (var | (var [init])...) declaration... statement...)

    `(block nil (let* (bindings) declarations... (tagbody statements...)))`.
    """
    return _prog(whole, "LET*")


@macro("RETURN")
def return_(whole: Cons, env: MacroEnvironment) -> object:
    """(return [result])

    `(return-from nil result)`.
    """
    return call(whole, "RETURN-FROM", NIL, *arguments(whole, 0, 1))


@macro("LAMBDA")
def lambda_(whole: Cons, env: MacroEnvironment) -> object:
    """(lambda lambda-list body...)

    `(function (lambda lambda-list body...))`.
    """
    lambda_list, *_body = arguments(whole, 1)
    expect(lambda_list is NIL or isinstance(lambda_list, Cons), whole)
    return call(whole, "FUNCTION", whole)


@macro("MULTIPLE-VALUE-BIND")
def multiple_value_bind(whole: Cons, env: MacroEnvironment) -> object:
    """(multiple-value-bind (var...) values-form declaration... form...)

    `(multiple-value-call (function (lambda (&optional var... &rest ignored) body...)) form)`.
    """
    variables, values_form, *body = arguments(whole, 2)
    names = proper_items(variables, whole)
    for name in names:
        expect(is_variable(name), whole)
    ignored = env.gensym("REST")
    lambda_list = form(whole, cl_symbol("&OPTIONAL"), *names, cl_symbol("&REST"), ignored)
    ignore = call(whole, "DECLARE", call(whole, "IGNORE", ignored))
    function = call(whole, "FUNCTION", call(whole, "LAMBDA", lambda_list, ignore, *body))
    return call(whole, "MULTIPLE-VALUE-CALL", function, values_form)


@macro("MULTIPLE-VALUE-LIST")
def multiple_value_list(whole: Cons, env: MacroEnvironment) -> object:
    """(multiple-value-list form)

    `(multiple-value-call (function list) form)`.
    """
    (values_form,) = arguments(whole, 1, 1)
    return call(whole, "MULTIPLE-VALUE-CALL", call(whole, "FUNCTION", cl_symbol("LIST")),
                values_form)


@macro("NTH-VALUE")
def nth_value(whole: Cons, env: MacroEnvironment) -> object:
    """(nth-value n form)

    `(nth n (multiple-value-list form))`.
    """
    index, values_form = arguments(whole, 2, 2)
    return call(whole, "NTH", index, call(whole, "MULTIPLE-VALUE-LIST", values_form))
