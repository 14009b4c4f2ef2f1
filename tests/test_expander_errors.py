"""Malformed macro uses: each raises MacroSyntaxError naming the macro, quoting the expected shape,
and pointing at the offending form's source position. Also the public table and positions."""

import pytest

from cram_sfi.expander import IMPL_FUNCTIONS, STANDARD_MACROS, MacroSyntaxError
from cram_sfi.lisp.data import QUASIQUOTE, Cons, cl_symbol, impl_symbol
from expander_support import ExpansionEnvironment, read_form


def expand_once(text: str):
    form = read_form(text, file="plan.lisp")
    return STANDARD_MACROS[form.car](form, ExpansionEnvironment())


MALFORMED = [
    ("(dolist x)", "DOLIST: expected (dolist (var list-form [result]) declaration... "
                   "statement...)"),
    ("(dolist (1 '(1)))", "DOLIST: expected (dolist (var list-form [result]) declaration... "
                          "statement...)"),
    ("(dolist)", "DOLIST: expected (dolist (var list-form [result]) declaration... "
                 "statement...)"),
    ("(dotimes (i))", "DOTIMES: expected (dotimes (var count-form [result]) declaration... "
                      "statement...)"),
    ("(do ((x 1 2 3)) (t))", "DO: expected (do ((var [init [step]])...) (end-test result...) "
                             "declaration... statement...)"),
    ("(do (x))", "DO: expected (do ((var [init [step]])...) (end-test result...) declaration... "
                 "statement...)"),
    ("(do* ((1 2)) (t))", "DO*: expected (do* ((var [init [step]])...) (end-test result...) "
                          "declaration... statement...)"),
    ("(loop for)", "LOOP: expected a variable or a destructuring pattern after FOR"),
    ("(loop for 3 in l)", "LOOP: expected a variable or a destructuring pattern after FOR"),
    ("(loop for x)", "LOOP: expected IN, ON, =, ACROSS, BEING or FROM/TO/BELOW/... after FOR X"),
    ("(loop for x over l)", "LOOP: expected IN, ON, =, ACROSS, BEING or FROM/TO/BELOW/... after "
                            "FOR X"),
    ("(loop for x in)", "LOOP: expected a form after IN"),
    ("(loop for x from 1 to)", "LOOP: expected a form after TO"),
    ("(loop for x upfrom 1 downto 0)", "LOOP: FOR X cannot count both up and down"),
    ("(loop for x downto 0)", "LOOP: counting down in FOR X needs FROM or DOWNFROM"),
    ("(loop for x from 1 from 2)", "LOOP: FROM given twice in FOR X"),
    ("(loop for (a b) from 1)", "LOOP: expected a variable before FROM, not a destructuring "
                                "pattern"),
    ("(loop foo)", "LOOP: expected a loop keyword, got FOO"),
    ("(loop for x in l (print x))", "LOOP: expected a loop keyword, got a compound form (is a DO "
                                    "missing?)"),
    ("(loop collect)", "LOOP: expected a form after COLLECT"),
    ("(loop collect x into)", "LOOP: expected a variable after COLLECT ... INTO"),
    ("(loop do)", "LOOP: expected a compound form after DO"),
    ("(loop do x)", "LOOP: expected a compound form after DO"),
    ("(loop when x)", "LOOP: expected a clause after WHEN"),
    ("(loop when x collect y and)", "LOOP: expected a clause after AND"),
    ("(loop when x foo)", "LOOP: expected an accumulation, DO, RETURN or WHEN clause, got FOO"),
    ("(loop for x in l and)", "LOOP: expected a variable or a destructuring pattern after FOR"),
    ("(loop do (f) for x in l)", "LOOP: FOR after a main clause is not supported: put FOR, AS, "
                                 "WITH and REPEAT clauses before the body clauses"),
    ("(loop for x in l collect x sum x)", "LOOP: SUM cannot accumulate into the same result as a "
                                          "different kind of accumulation"),
    ("(loop for x in l collect x always x)", "LOOP: ALWAYS cannot be combined with an unnamed "
                                             "accumulation"),
    ("(loop for x in l always x collect x)", "LOOP: COLLECT cannot be combined with ALWAYS, NEVER "
                                             "or THEREIS"),
    ("(loop named)", "LOOP: expected a block name after NAMED"),
    ("(loop named (x))", "LOOP: expected a block name after NAMED"),
    ("(loop for k being the keys of h)", "LOOP: expected HASH-KEYS, HASH-VALUES, SYMBOLS, "
                                         "PRESENT-SYMBOLS or EXTERNAL-SYMBOLS after BEING THE"),
    ("(loop with)", "LOOP: expected a variable after WITH"),
    ("(loop initially)", "LOOP: expected a compound form after INITIALLY"),
    ("(loop repeat)", "LOOP: expected a form after REPEAT"),
    ("(loop for x in l . y)", "LOOP: expected (loop compound-form...) | (loop [named name] "
                              "clause...)"),
    ("(case)", "CASE: expected (case keyform ((key...) form...)... [(otherwise form...)])"),
    ("(case x a)", "CASE: expected (case keyform ((key...) form...)... [(otherwise form...)])"),
    ("(case x (otherwise 1) (a 2))", "CASE: an OTHERWISE or T clause must be the last clause"),
    ("(case x (t 1) (a 2))", "CASE: an OTHERWISE or T clause must be the last clause"),
    ("(ecase)", "ECASE: expected (ecase keyform ((key...) form...)...)"),
    ("(typecase)", "TYPECASE: expected (typecase keyform (type form...)... [(otherwise form...)])"),
    ("(etypecase x 5)", "ETYPECASE: expected (etypecase keyform (type form...)...)"),
    ("(cond x)", "COND: expected (cond (test form...)...)"),
    ("(cond ())", "COND: expected (cond (test form...)...)"),
    ("(when)", "WHEN: expected (when test form...)"),
    ("(unless)", "UNLESS: expected (unless test form...)"),
    ("(and . x)", "AND: expected (and form...)"),
    ("(prog1)", "PROG1: expected (prog1 first-form form...)"),
    ("(prog2 1)", "PROG2: expected (prog2 first-form second-form form...)"),
    ("(prog x)", "PROG: expected (prog (var | (var [init])...) declaration... statement...)"),
    ("(return 1 2)", "RETURN: expected (return [result])"),
    ("(lambda)", "LAMBDA: expected (lambda lambda-list body...)"),
    ("(lambda x)", "LAMBDA: expected (lambda lambda-list body...)"),
    ("(multiple-value-bind x (f))", "MULTIPLE-VALUE-BIND: expected (multiple-value-bind (var...) "
                                    "values-form declaration... form...)"),
    ("(multiple-value-bind (1) (f))", "MULTIPLE-VALUE-BIND: expected (multiple-value-bind "
                                      "(var...) values-form declaration... form...)"),
    ("(multiple-value-list)", "MULTIPLE-VALUE-LIST: expected (multiple-value-list form)"),
    ("(nth-value 1)", "NTH-VALUE: expected (nth-value n form)"),
    ("(setf x)", "SETF: expected (setf {place value}*)"),
    ("(setf 1 2)", "SETF: expected a place: a variable or an accessor form (accessor argument...)"),
    ("(setf nil 2)", "SETF: expected a place: a variable or an accessor form (accessor "
                     "argument...)"),
    ("(setf (1 2) 3)", "SETF: expected a place: a variable or an accessor form (accessor "
                       "argument...)"),
    ("(setf (car) 3)", "SETF: expected (setf {place value}*)"),
    ("(setf (gethash k) 3)", "SETF: expected (setf {place value}*)"),
    ("(psetf a)", "PSETF: expected (psetf {place value}*)"),
    ("(psetq (car x) 1)", "PSETQ: expected (psetq {var value}*)"),
    ("(incf)", "INCF: expected (incf place [delta])"),
    ("(decf x 1 2)", "DECF: expected (decf place [delta])"),
    ("(push 1)", "PUSH: expected (push item place)"),
    ("(pushnew 1 x :tests #'eq)", "PUSHNEW: expected (pushnew item place [:key key] [:test test] "
                                  "[:test-not test-not])"),
    ("(pop)", "POP: expected (pop place)"),
    ("(pop 5)", "POP: expected a place: a variable or an accessor form (accessor argument...)"),
    ("(shiftf x)", "SHIFTF: expected (shiftf place... new-value)"),
    ("(rotatef 1)", "ROTATEF: expected a place: a variable or an accessor form (accessor "
                    "argument...)"),
    ("(multiple-value-setq x (f))", "MULTIPLE-VALUE-SETQ: expected (multiple-value-setq (var...) "
                                    "form)"),
    ("(handler-case)", "HANDLER-CASE: expected (handler-case form (type ([var]) body...)... "
                       "[(:no-error lambda-list body...)])"),
    ("(handler-case x (error))", "HANDLER-CASE: expected (handler-case form (type ([var]) "
                                 "body...)... [(:no-error lambda-list body...)])"),
    ("(handler-case x (error (a b)))", "HANDLER-CASE: expected (handler-case form (type ([var]) "
                                       "body...)... [(:no-error lambda-list body...)])"),
    ("(handler-case x (:no-error (a)) (:no-error (b)))", "HANDLER-CASE: at most one :NO-ERROR "
                                                         "clause is allowed"),
    ("(assert)", "ASSERT: expected (assert test-form [(place...) [datum-form argument-form...]])"),
    ("(assert x y)", "ASSERT: expected (assert test-form [(place...) [datum-form "
                     "argument-form...]])"),
    ("(check-type x)", "CHECK-TYPE: expected (check-type place typespec [string])"),
    ("(check-type x integer 5)", "CHECK-TYPE: expected (check-type place typespec [string])"),
    ("(with-slots x o)", "WITH-SLOTS: expected (with-slots (slot | (variable slot)...) "
                         "instance-form declaration... form...)"),
    ("(with-accessors (x) o)", "WITH-ACCESSORS: expected (with-accessors ((variable accessor)...)"
                               " instance-form declaration... form...)"),
    ("(with-accessors ((x)) o)", "WITH-ACCESSORS: expected (with-accessors ((variable "
                                 "accessor)...) instance-form declaration... form...)"),
    (",x", "UNQUOTE: a comma is only valid inside a backquote"),
    (",@x", "UNQUOTE-SPLICING: a comma is only valid inside a backquote"),
    ("`,@x", "QUASIQUOTE: `,@form` is only valid inside a list"),
    ("`(a . ,@b)", "QUASIQUOTE: `,@form` is not allowed after a dot"),
]


@pytest.mark.parametrize(("text", "message"), MALFORMED, ids=[text for text, _ in MALFORMED])
def test_malformed_use_names_the_expected_shape(text, message):
    with pytest.raises(MacroSyntaxError) as raised:
        expand_once(text)
    assert raised.value.message == message


def test_error_points_at_the_macro_form():
    form = read_form("(progn\n  (dolist x))", file="plan.lisp").cdr.car
    with pytest.raises(MacroSyntaxError) as raised:
        STANDARD_MACROS[form.car](form, ExpansionEnvironment())
    assert raised.value.form is form
    assert str(raised.value) == ("plan.lisp:2:2: DOLIST: expected (dolist (var list-form "
                                 "[result]) declaration... statement...)")


def test_error_points_at_the_offending_part():
    form = read_form("(do ((x 1)\n     (y 2 3 4))\n    (t))", file="plan.lisp")
    with pytest.raises(MacroSyntaxError) as raised:
        STANDARD_MACROS[form.car](form, ExpansionEnvironment())
    assert (raised.value.pos.line, raised.value.pos.column) == (2, 5)


def test_error_in_a_nested_place_points_at_the_place():
    form = read_form("(setf (car\n        (1 2)) 3)", file="plan.lisp")
    with pytest.raises(MacroSyntaxError) as raised:
        STANDARD_MACROS[form.car](form, ExpansionEnvironment())
    assert (raised.value.pos.line, raised.value.pos.column) == (2, 8)


def test_expansion_keeps_the_source_position():
    form = read_form("(progn\n  (when (f) (g) (h)))", file="plan.lisp").cdr.car
    expansion = STANDARD_MACROS[form.car](form, ExpansionEnvironment())
    assert expansion.car is cl_symbol("IF")
    assert expansion.pos == form.pos
    assert expansion.car_pos == form.car_pos
    body = expansion.cdr.cdr.car
    assert body.pos == form.pos
    assert expansion.cdr.car_pos == form.cdr.car_pos


def test_loop_expansion_keeps_the_source_position():
    form = read_form("(loop for x in l\n      collect x)", file="plan.lisp")
    expansion = STANDARD_MACROS[form.car](form, ExpansionEnvironment())
    assert expansion.pos == form.pos
    assert all(cell.pos == form.pos for cell in _conses(expansion))


def _conses(form):
    while isinstance(form, Cons):
        yield form
        yield from _conses(form.car)
        form = form.cdr


def test_every_documented_macro_is_in_the_table():
    names = ("WHEN UNLESS COND CASE ECASE CCASE TYPECASE ETYPECASE CTYPECASE AND OR DOLIST DOTIMES "
             "DO DO* LOOP PUSH POP PUSHNEW INCF DECF PROG1 PROG2 PROG PROG* PSETQ PSETF SETF "
             "ROTATEF SHIFTF RETURN MULTIPLE-VALUE-BIND MULTIPLE-VALUE-LIST MULTIPLE-VALUE-SETQ "
             "NTH-VALUE ASSERT CHECK-TYPE HANDLER-CASE IGNORE-ERRORS LAMBDA WITH-SLOTS "
             "WITH-ACCESSORS").split()
    assert {cl_symbol(name) for name in names} <= set(STANDARD_MACROS)
    assert QUASIQUOTE in STANDARD_MACROS


def test_core_forms_are_not_macros_here():
    core = "HANDLER-BIND DESTRUCTURING-BIND DEFUN DEFMACRO DECLAIM DEFSTRUCT".split()
    assert not {cl_symbol(name) for name in core} & set(STANDARD_MACROS)


def test_impl_functions_are_sfi_impl_symbols():
    assert impl_symbol("PUTHASH") in IMPL_FUNCTIONS
    assert impl_symbol("SET-SLOT-VALUE") in IMPL_FUNCTIONS
    assert all(symbol.package.name == "SFI-IMPL" for symbol in IMPL_FUNCTIONS)


def test_setf_expands_a_symbol_macro_through_the_environment():
    form = read_form("(setf x 5)")
    env = ExpansionEnvironment()
    env.symbol_macros.append({form.cdr.car: read_form("(slot-value o 'x)")})
    expansion = STANDARD_MACROS[form.car](form, env)
    assert expansion.car is cl_symbol("LET*")
    assert expansion.cdr.cdr.car.car is impl_symbol("SET-SLOT-VALUE")


def test_gensyms_come_from_the_environment():
    env = ExpansionEnvironment()
    expansion = STANDARD_MACROS[cl_symbol("PROG1")](read_form("(prog1 (f) (g))"), env)
    temporary = expansion.cdr.car.car.car
    assert temporary.package is None and temporary.name == "PROG11"
