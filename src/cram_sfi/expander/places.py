"""Places and the macros that assign them: SETF PSETF PSETQ SHIFTF ROTATEF PUSH PUSHNEW POP INCF
DECF REMF MULTIPLE-VALUE-SETQ.

A place is analysed once into a `Place`, as CL's GET-SETF-EXPANSION does: temporaries that
evaluate its subforms exactly once, left to right, a form that reads it and a way to write it.

Deliberate deviation from CL: conses, vectors and strings are immutable in this machine, so the
places CAR CDR FIRST..TENTH REST NTH NTHCDR C[AD]{2,4}R GETF AREF SVREF CHAR SCHAR ELT are
*functional*. Writing one rebuilds its structure with an SFI-IMPL helper and writes the rebuilt
structure to the enclosing place: `(setf (car x) v)` stores `(sfi-impl::with-car x v)` into `x`,
`(setf (cadr (gethash k h)) v)` rebuilds the list and stores it with PUTHASH. The enclosing place
is read again when it is written, so several updates of one structure in one form, as in
`(rotatef (car x) (cadr x))`, compose as they would by mutation. The difference is observable only
when the structure is shared: another variable holding the same list keeps seeing the old one.
Where CL would mutate a structure returned by an arbitrary function, `(setf (car (f y)) v)`
calls `(setf f)` with the rebuilt list. (SETF GETF) on a missing key adds `key value` in front,
as CL does.

Other accessors go through their SETF functions: `(setf (get s p) v)` is
`(funcall #'(setf get) v s p)`, as for defclass accessors and user `(defun (setf f) ...)`.

Helpers the machine implements (each returns a fresh structure, old first, new value second):
`(with-car cons new)`, `(with-cdr cons new)`, `(with-nth list new n)`, `(with-nthcdr list new n)`,
`(with-getf plist new indicator)`, `(with-elt sequence new index)`,
`(with-aref array new subscript...)`, `(with-row-major-aref array new index)` (these two change
a non-simple array in place and return it), `(with-ldb integer new bytespec)`,
`(with-mask-field integer new bytespec)`; `(without-property plist indicator)` => the plist
without its first `indicator` property, and whether it had one; and the mutating stores
`(puthash key table new)`, `(set-slot-value object slot-name new)`, which return `new`.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from cram_sfi.lisp.data import COMMON_LISP, NIL, Cons, Symbol, cl_symbol, keyword

from .forms import IMPL, call, form, is_constant, let, progn
from .syntax import (
    MacroEnvironment,
    arguments,
    expect,
    is_variable,
    macro,
    pairs,
    proper_items,
)

PLACE_DETAIL = "expected a place: a variable or an accessor form (accessor argument...)"


@dataclass(frozen=True)
class Place:
    """One analysed place.

    `bindings` evaluate its subforms into temporaries (bind them with LET*); `read` reads it;
    `update(value_form)` stores the value of `value_form` (evaluated once, after the bindings)
    and yields that value if `update_yields_value`, else something else.
    """

    bindings: list[tuple[Symbol, object]]
    read: object
    update: Callable[[object], object]
    update_yields_value: bool

    def write(self, origin: object, value_form: object, env: MacroEnvironment) -> object:
        """A form storing the value of `value_form` and yielding it."""
        if self.update_yields_value:
            return self.update(value_form)
        if _is_temporary(value_form) or is_constant(value_form):
            return call(origin, "PROGN", self.update(value_form), value_form)
        new = env.gensym("NEW")
        return let(origin, "LET", [(new, value_form)], [self.update(new), new])


def _is_temporary(value: object) -> bool:
    """A gensym: nothing but the expansion can change it."""
    return isinstance(value, Symbol) and value.package is None


def analyse_place(place: object, env: MacroEnvironment) -> Place:
    """The `Place` for a place form: variable, symbol macro, accessor form or macro form."""
    if isinstance(place, Symbol):
        expect(is_variable(place), place, PLACE_DETAIL)
        expansion, expanded = env.macroexpand_1(place)
        if expanded:
            return analyse_place(expansion, env)
        return Place([], place, lambda value: call(place, "SETQ", place, value), True)
    expect(isinstance(place, Cons) and isinstance(place.car, Symbol), place, PLACE_DETAIL)
    operator = place.car
    accessor = ACCESSORS.get(operator) or _cxr_accessor(operator)
    if accessor is not None:
        return accessor(place, env)
    user = _user_place(place, env)
    if user is not None:
        return user
    expansion, expanded = env.macroexpand_1(place)
    if expanded:
        return analyse_place(expansion, env)
    return _setf_function_place(place, env)


def _user_place(place: Cons, env: MacroEnvironment) -> Place | None:
    """A place defined by the program (DEFSETF, DEFINE-SETF-EXPANDER, a typed structure's
    accessor), or None."""
    expansion = env.setf_expansion(place)
    if expansion is None:
        return None
    if isinstance(expansion, Cons):  # an alias: the place is this other place
        return analyse_place(expansion, env)
    temporaries, values, stores, store_form, access_form = expansion
    bindings = list(zip(temporaries, values, strict=True))
    if len(stores) == 1:
        def update(value: object) -> object:
            return let(place, "LET", [(stores[0], value)], [store_form])
    else:
        def update(value: object) -> object:
            return call(place, "MULTIPLE-VALUE-BIND", form(place, *stores), value, store_form)
    return Place(bindings, access_form, update, True)


def _temporaries(env: MacroEnvironment, forms: list[object]
                 ) -> tuple[list[tuple[Symbol, object]], list[object]]:
    """Bindings evaluating `forms` once, in order, and what stands for each afterwards."""
    bindings, standing = [], []
    for subform in forms:
        if is_constant(subform) or _is_temporary(subform):
            standing.append(subform)
        else:
            temporary = env.gensym("G")
            bindings.append((temporary, subform))
            standing.append(temporary)
    return bindings, standing


def _arguments_place(place: Cons, env: MacroEnvironment, minimum: int, maximum: int | None,
                     store: Callable[[list[object], object], object]) -> Place:
    """A place `(accessor argument...)` whose arguments are all evaluated: `store(args, value)`
    builds the storing form, which yields the value."""
    bindings, args = _temporaries(env, arguments(place, minimum, maximum))
    read = form(place, place.car, *args)
    return Place(bindings, read, lambda value: store(args, value), True)


def _gethash_place(place: Cons, env: MacroEnvironment) -> Place:
    """(gethash key table [default]) -> (sfi-impl::puthash key table value)"""
    return _arguments_place(place, env, 2, 3,
                            lambda args, value: form(place, IMPL["PUTHASH"], *args[:2], value))


def _slot_value_place(place: Cons, env: MacroEnvironment) -> Place:
    """(slot-value object slot-name) -> (sfi-impl::set-slot-value object slot-name value)"""
    return _arguments_place(place, env, 2, 2,
                            lambda args, value: form(place, IMPL["SET-SLOT-VALUE"], *args, value))


def _symbol_value_place(place: Cons, env: MacroEnvironment) -> Place:
    """(symbol-value symbol) -> (set symbol value)"""
    return _arguments_place(place, env, 1, 1,
                            lambda args, value: call(place, "SET", args[0], value))


def _setf_function_place(place: Cons, env: MacroEnvironment) -> Place:
    """(accessor argument...) -> (funcall #'(setf accessor) value argument...)"""
    setf_name = form(place, cl_symbol("SETF"), place.car)

    def store(args: list[object], value: object) -> object:
        return call(place, "FUNCALL", call(place, "FUNCTION", setf_name), value, *args)

    return _arguments_place(place, env, 0, None, store)


def _the_place(place: Cons, env: MacroEnvironment) -> Place:
    """(the type place) -> the inner place, storing (the type value)"""
    type_spec, inner_form = arguments(place, 2, 2)
    inner = analyse_place(inner_form, env)
    return Place(inner.bindings, call(place, "THE", type_spec, inner.read),
                 lambda value: inner.update(call(place, "THE", type_spec, value)),
                 inner.update_yields_value)


def _values_place(place: Cons, env: MacroEnvironment) -> Place:
    """(values place...) -> each place gets the matching value of the stored form"""
    inners = [analyse_place(item, env) for item in arguments(place)]
    bindings = [binding for inner in inners for binding in inner.bindings]
    news = [env.gensym("NEW") for _ in inners]

    def store(value: object) -> object:
        writes = [inner.write(place, new, env) for inner, new in zip(inners, news, strict=True)]
        return call(place, "MULTIPLE-VALUE-BIND", form(place, *news), value,
                    *writes, call(place, "VALUES", *news))

    return Place(bindings, call(place, "VALUES", *(inner.read for inner in inners)), store, True)


@dataclass(frozen=True)
class Functional:
    """A functional place `(accessor lead... base key...)`, written by storing
    `(helper base new lead... key...)` into the base place.

    `leads` arguments come before the base place (NTH's index), between `keys[0]` and `keys[1]`
    (None: any number) after it; the helper takes the first `stored_keys` of them (GETF's
    default is evaluated but not stored).
    """

    helper: str
    leads: int = 0
    keys: tuple[int, int | None] = (0, 0)
    stored_keys: int | None = None

    def __call__(self, place: Cons, env: MacroEnvironment) -> Place:
        fewest, most = self.keys
        args = arguments(place, self.leads + 1 + fewest,
                         None if most is None else self.leads + 1 + most)
        lead_bindings, leads = _temporaries(env, args[:self.leads])
        base = analyse_place(args[self.leads], env)
        key_bindings, keys = _temporaries(env, args[self.leads + 1:])
        read = form(place, place.car, *leads, base.read, *keys)
        stored = keys[:self.stored_keys]

        def update(value: object) -> object:
            rebuilt = form(place, IMPL[self.helper], base.read, value, *leads, *stored)
            return base.update(rebuilt)

        return Place(lead_bindings + base.bindings + key_bindings, read, update, False)


def _rewritten(rewrite: Callable[[Cons], object]) -> Callable[[Cons, MacroEnvironment], Place]:
    """An accessor analysed as the place `rewrite(place)` (FIRST as CAR, CADR as (CAR (CDR x)))."""
    return lambda place, env: analyse_place(rewrite(place), env)


def _one_argument(place: Cons) -> object:
    (argument,) = arguments(place, 1, 1)
    return argument


def _nth_alias(index: int) -> Callable[[Cons], object]:
    return lambda place: call(place, "NTH", index, _one_argument(place))


def _cxr_accessor(operator: Symbol) -> Callable[[Cons, MacroEnvironment], Place] | None:
    """CADR, CDDAR, ...: composed of CAR and CDR, innermost letter last."""
    if operator.package is not COMMON_LISP:
        return None
    letters = re.fullmatch(r"C([AD]{2,4})R", operator.name)
    if letters is None:
        return None

    def rewrite(place: Cons) -> object:
        result = _one_argument(place)
        for letter in reversed(letters.group(1)):
            result = call(place, "CAR" if letter == "A" else "CDR", result)
        return result

    return _rewritten(rewrite)


_ORDINALS = "SECOND THIRD FOURTH FIFTH SIXTH SEVENTH EIGHTH NINTH TENTH".split()

ACCESSORS: dict[Symbol, Callable[[Cons, MacroEnvironment], Place]] = {
    cl_symbol("GETHASH"): _gethash_place,
    cl_symbol("SLOT-VALUE"): _slot_value_place,
    cl_symbol("SYMBOL-VALUE"): _symbol_value_place,
    cl_symbol("THE"): _the_place,
    cl_symbol("VALUES"): _values_place,
    cl_symbol("CAR"): Functional("WITH-CAR"),
    cl_symbol("CDR"): Functional("WITH-CDR"),
    cl_symbol("NTH"): Functional("WITH-NTH", leads=1),
    cl_symbol("NTHCDR"): Functional("WITH-NTHCDR", leads=1),
    cl_symbol("GETF"): Functional("WITH-GETF", keys=(1, 2), stored_keys=1),
    cl_symbol("ELT"): Functional("WITH-ELT", keys=(1, 1)),
    cl_symbol("AREF"): Functional("WITH-AREF", keys=(0, None)),
    cl_symbol("SVREF"): Functional("WITH-AREF", keys=(1, 1)),
    cl_symbol("CHAR"): Functional("WITH-AREF", keys=(1, 1)),
    cl_symbol("SCHAR"): Functional("WITH-AREF", keys=(1, 1)),
    cl_symbol("LDB"): Functional("WITH-LDB", leads=1),
    cl_symbol("MASK-FIELD"): Functional("WITH-MASK-FIELD", leads=1),
    cl_symbol("BIT"): Functional("WITH-AREF", keys=(0, None)),
    cl_symbol("SBIT"): Functional("WITH-AREF", keys=(0, None)),
    cl_symbol("ROW-MAJOR-AREF"): Functional("WITH-ROW-MAJOR-AREF", keys=(1, 1)),
    cl_symbol("FIRST"): _rewritten(lambda place: call(place, "CAR", _one_argument(place))),
    cl_symbol("REST"): _rewritten(lambda place: call(place, "CDR", _one_argument(place))),
    **{cl_symbol(name): _rewritten(_nth_alias(index + 1)) for index, name in enumerate(_ORDINALS)},
}


def _assign(whole: Cons, env: MacroEnvironment, place_form: object, value: object) -> object:
    place = analyse_place(place_form, env)
    return let(whole, "LET*", place.bindings, [place.write(whole, value, env)])


@macro("SETF")
def setf(whole: Cons, env: MacroEnvironment) -> object:
    """(setf {place value}*)

    Assigns each place in turn; yields the last value (NIL with no pairs).
    """
    assignments = pairs(arguments(whole), whole)
    if len(assignments) == 1:
        return _assign(whole, env, *assignments[0])
    return progn(whole, [call(whole, "SETF", place, value) for place, value in assignments])


def _assign_in_parallel(whole: Cons, env: MacroEnvironment,
                        assignments: list[tuple[object, object]]) -> object:
    """Evaluates every place's subforms and value, left to right, then stores them all; NIL."""
    bindings, updates = [], []
    for place_form, value in assignments:
        place = analyse_place(place_form, env)
        new = env.gensym("NEW")
        bindings += [*place.bindings, (new, value)]
        updates.append(place.update(new))
    return let(whole, "LET*", bindings, [*updates, NIL])


@macro("PSETF")
def psetf(whole: Cons, env: MacroEnvironment) -> object:
    """(psetf {place value}*)

    Evaluates all subforms and values first, then assigns the places; yields NIL.
    """
    return _assign_in_parallel(whole, env, pairs(arguments(whole), whole))


@macro("PSETQ")
def psetq(whole: Cons, env: MacroEnvironment) -> object:
    """(psetq {var value}*)

    Evaluates all values first, then assigns the variables; yields NIL.
    """
    assignments = pairs(arguments(whole), whole)
    for var, _value in assignments:
        expect(is_variable(var), whole)
    return _assign_in_parallel(whole, env, assignments)


def _read_all(env: MacroEnvironment, place_forms: list[object]
              ) -> tuple[list[Place], list[tuple[Symbol, object]], list[Symbol]]:
    """The places, bindings evaluating all their subforms then reading each, and the readings."""
    places = [analyse_place(place_form, env) for place_form in place_forms]
    olds = [env.gensym("OLD") for _ in places]
    bindings = [binding for place in places for binding in place.bindings]
    bindings += [(old, place.read) for place, old in zip(places, olds, strict=True)]
    return places, bindings, olds


@macro("ROTATEF")
def rotatef(whole: Cons, env: MacroEnvironment) -> object:
    """(rotatef place...)

    Each place gets the old value of the next one, the last the old value of the first; NIL.
    """
    places, bindings, olds = _read_all(env, arguments(whole))
    rotated = olds[1:] + olds[:1]
    updates = [place.update(new) for place, new in zip(places, rotated, strict=True)]
    return let(whole, "LET*", bindings, [*updates, NIL])


@macro("SHIFTF")
def shiftf(whole: Cons, env: MacroEnvironment) -> object:
    """(shiftf place... new-value)

    Each place gets the old value of the next one, the last the new value; yields the old value
    of the first place.
    """
    *place_forms, new_value = arguments(whole, 2)
    places, bindings, olds = _read_all(env, place_forms)
    new = env.gensym("NEW")
    shifted = olds[1:] + [new]
    updates = [place.update(value) for place, value in zip(places, shifted, strict=True)]
    return let(whole, "LET*", [*bindings, (new, new_value)], [*updates, olds[0]])


def _modify(whole: Cons, env: MacroEnvironment, place_form: object,
            leading: list[object], trailing: list[object],
            compute: Callable[[list[object], object, list[object]], object]) -> object:
    """Writes `compute(leading, read, trailing)` to the place.

    `leading` forms are evaluated before the place's subforms, `trailing` forms after them,
    each exactly once; the place is read last.
    """
    place = analyse_place(place_form, env)
    trail_bindings, trails = _temporaries(env, trailing)
    evaluated_later = place.bindings or trail_bindings
    lead_bindings, leads = _temporaries(env, leading) if evaluated_later else ([], leading)
    bindings = lead_bindings + place.bindings + trail_bindings
    return let(whole, "LET*", bindings,
               [place.write(whole, compute(leads, place.read, trails), env)])


@macro("INCF")
def incf(whole: Cons, env: MacroEnvironment) -> object:
    """(incf place [delta])

    Adds delta (default 1) to the place; yields the new value.
    """
    place_form, *delta = arguments(whole, 1, 2)
    return _modify(whole, env, place_form, [], delta or [1],
                   lambda _leads, old, trails: call(whole, "+", old, trails[0]))


@macro("DECF")
def decf(whole: Cons, env: MacroEnvironment) -> object:
    """(decf place [delta])

    Subtracts delta (default 1) from the place; yields the new value.
    """
    place_form, *delta = arguments(whole, 1, 2)
    return _modify(whole, env, place_form, [], delta or [1],
                   lambda _leads, old, trails: call(whole, "-", old, trails[0]))


@macro("PUSH")
def push(whole: Cons, env: MacroEnvironment) -> object:
    """(push item place)

    Conses item onto the list in the place; yields the new list.
    """
    item, place_form = arguments(whole, 2, 2)
    return _modify(whole, env, place_form, [item], [],
                   lambda leads, old, _trails: call(whole, "CONS", leads[0], old))


_PUSHNEW_KEYS = {keyword(name) for name in ("KEY", "TEST", "TEST-NOT")}


@macro("PUSHNEW")
def pushnew(whole: Cons, env: MacroEnvironment) -> object:
    """(pushnew item place [:key key] [:test test] [:test-not test-not])

    Conses item onto the list in the place unless ADJOIN finds it there; yields the list.
    """
    item, place_form, *options = arguments(whole, 2)
    option_pairs = pairs(options, whole)
    for name, _value in option_pairs:
        expect(name in _PUSHNEW_KEYS, whole)

    def adjoin(leads: list[object], old: object, trails: list[object]) -> object:
        names = [name for name, _value in option_pairs]
        options_again = [item for pair in zip(names, trails, strict=True) for item in pair]
        return call(whole, "ADJOIN", leads[0], old, *options_again)

    return _modify(whole, env, place_form, [item], [value for _name, value in option_pairs],
                   adjoin)


@macro("POP")
def pop(whole: Cons, env: MacroEnvironment) -> object:
    """(pop place)

    Stores the rest of the list in the place; yields its first element.
    """
    (place_form,) = arguments(whole, 1, 1)
    place = analyse_place(place_form, env)
    old = env.gensym("LIST")
    return let(whole, "LET*", [*place.bindings, (old, place.read)],
               [place.update(call(whole, "CDR", old)), call(whole, "CAR", old)])


@macro("REMF")
def remf(whole: Cons, env: MacroEnvironment) -> object:
    """(remf place indicator)

    Removes the first property `indicator` and its value from the plist in the place; yields
    T if there was one, else NIL.
    """
    place_form, indicator = arguments(whole, 2, 2)
    place = analyse_place(place_form, env)
    indicator_bindings, (indicator_value,) = _temporaries(env, [indicator])
    plist, found = env.gensym("PLIST"), env.gensym("FOUND")
    without = form(whole, IMPL["WITHOUT-PROPERTY"], place.read, indicator_value)
    return let(whole, "LET*", place.bindings + indicator_bindings,
               [call(whole, "MULTIPLE-VALUE-BIND", form(whole, plist, found), without,
                     place.update(plist), found)])


@macro("MULTIPLE-VALUE-SETQ")
def multiple_value_setq(whole: Cons, env: MacroEnvironment) -> object:
    """(multiple-value-setq (var...) form)

    `(values (setf (values var...) form))`: assigns the values, yields the primary one.
    """
    variables, values_form = arguments(whole, 2, 2)
    names = proper_items(variables, whole)
    for name in names:
        expect(is_variable(name), whole)
    if not names:
        return call(whole, "VALUES", values_form)
    places = call(whole, "VALUES", *names)
    return call(whole, "VALUES", call(whole, "SETF", places, values_form))


