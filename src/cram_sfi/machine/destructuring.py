"""Destructuring lambda lists (destructuring-bind, defmacro, macrolet) as plain LET* code.

`(destructuring-bind (a (b c) &optional (d 1) &key e) expr body...)` becomes a LET* that walks
the list with CAR/CDR, checked by `sfi-impl::%check-destructuring` (argument count) and
`sfi-impl::%check-keys` (keywords), both of which signal PROGRAM-ERROR as SBCL does.
"""

from __future__ import annotations

from collections.abc import Callable

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, impl_symbol, keyword, lisp_list

IF, CAR, CDR, CADR, QUOTE, LET_STAR, LAMBDA, BLOCK, DECLARE = (
    cl_symbol(name) for name in
    ("IF", "CAR", "CDR", "CADR", "QUOTE", "LET*", "LAMBDA", "BLOCK", "DECLARE"))
WHOLE, ENVIRONMENT, OPTIONAL, REST, BODY, KEY, AUX, ALLOW = (
    cl_symbol(name) for name in ("&WHOLE", "&ENVIRONMENT", "&OPTIONAL", "&REST", "&BODY",
                                 "&KEY", "&AUX", "&ALLOW-OTHER-KEYS"))
CHECK_DESTRUCTURING = impl_symbol("%CHECK-DESTRUCTURING")
CHECK_KEYS = impl_symbol("%CHECK-KEYS")
KEY_TAIL = impl_symbol("%KEY-TAIL")

Gensym = Callable[[str], Symbol]


class DestructuringSyntaxError(Exception):
    pass


def expand_destructuring_bind(form: Cons, gensym: Gensym) -> object:
    """(destructuring-bind lambda-list expression body...)"""
    from cram_sfi.machine.compiler import CompileError, _proper

    parts = _proper(form.cdr, form)
    if len(parts) < 2:
        raise CompileError("DESTRUCTURING-BIND: expected "
                           "(destructuring-bind lambda-list expression body...)")
    source = gensym("SOURCE")
    try:
        bindings = [(source, parts[1]), *destructure(parts[0], source, gensym)]
    except DestructuringSyntaxError as error:
        raise CompileError(f"DESTRUCTURING-BIND: {error}") from None
    return let_star(bindings, parts[2:])


def macro_lambda(name: Symbol, lambda_list: object, body: list, gensym: Gensym) -> Cons:
    """The expander (lambda (form env) ...) of a macro with this lambda list."""
    from cram_sfi.machine.compiler import CompileError

    whole, environment = gensym("FORM"), gensym("ENV")
    items, tail = _split(lambda_list)
    prefix: list[tuple[Symbol, object]] = []
    if items and items[0] is WHOLE:
        if len(items) < 2:
            raise CompileError(f"DEFMACRO {name.name}: &WHOLE needs a variable")
        prefix.append((items[1], whole))
        items = items[2:]
    if ENVIRONMENT in items:
        position = items.index(ENVIRONMENT)
        prefix.append((items[position + 1], environment))
        items = items[:position] + items[position + 2:]
    if body and isinstance(body[0], str) and len(body) > 1:
        body = body[1:]
    arguments = gensym("ARGS")
    try:
        bindings = [*prefix, (arguments, lisp_list([CDR, whole])),
                    *destructure(lisp_list(items, tail), arguments, gensym)]
    except DestructuringSyntaxError as error:
        raise CompileError(f"DEFMACRO {name.name}: {error}") from None
    inner = let_star(bindings, body)
    return lisp_list([LAMBDA, lisp_list([whole, environment]),
                      lisp_list([BLOCK, name, inner])])


def let_star(bindings: list[tuple[Symbol, object]], body: list) -> Cons:
    return lisp_list([LET_STAR, lisp_list([lisp_list([v, f]) for v, f in bindings]), *body])


def destructure(pattern: object, source: Symbol, gensym: Gensym) -> list[tuple[Symbol, object]]:
    """LET* bindings that bind the variables of `pattern` from the list in `source`."""
    if isinstance(pattern, Symbol) and pattern is not NIL:
        return [(pattern, source)]
    items, tail = _split(pattern)
    bindings: list[tuple[Symbol, object]] = []
    if items and items[0] is WHOLE:
        bindings.extend(destructure(_variable(items, 1), source, gensym))
        items = items[2:]
    sections = _sections(items)
    required, optional = sections["required"], sections["optional"]
    rest = sections["rest"] or ([tail] if tail is not NIL else [])
    has_keys = "key" in sections["markers"]
    maximum = None if rest or has_keys else len(required) + len(optional)
    bindings.append((gensym("CHECK"), lisp_list([
        CHECK_DESTRUCTURING, source, len(required), NIL if maximum is None else maximum])))
    cursor = source
    for element in required:
        bindings.extend(_bind_element(element, lisp_list([CAR, cursor]), gensym))
        cursor = _advance(cursor, bindings, gensym)
    for element in optional:
        variable, default, supplied = _optional_parts(element)
        value = lisp_list([IF, cursor, lisp_list([CAR, cursor]), default])
        bindings.extend(_bind_element(variable, value, gensym))
        if supplied is not None:
            bindings.append((supplied, lisp_list([IF, cursor, T, NIL])))
        cursor = _advance(cursor, bindings, gensym)
    if rest:
        bindings.extend(destructure(rest[0], cursor, gensym))
    if has_keys:
        bindings.extend(_key_bindings(sections["key"], cursor, "allow" in sections["markers"],
                                      gensym))
    for element in sections["aux"]:
        variable, init, _ = _optional_parts(element)
        bindings.append((variable, init))
    return bindings


def _bind_element(element: object, value: object, gensym: Gensym) -> list:
    if isinstance(element, Symbol):
        return [(element, value)]
    holder = gensym("PART")
    return [(holder, value), *destructure(element, holder, gensym)]


def _advance(cursor: Symbol, bindings: list, gensym: Gensym) -> Symbol:
    following = gensym("REST")
    bindings.append((following, lisp_list([CDR, cursor])))
    return following


def _key_bindings(keys: list, cursor: Symbol, allow_other: bool, gensym: Gensym) -> list:
    specs = [_key_parts(element) for element in keys]
    bindings: list[tuple[Symbol, object]] = [(gensym("KEYS"), lisp_list([
        CHECK_KEYS, cursor, lisp_list([QUOTE, lisp_list([k for k, _, _, _ in specs])]),
        T if allow_other else NIL]))]
    for keyword_symbol, variable, default, supplied in specs:
        found = gensym("FOUND")
        bindings.append((found, lisp_list([KEY_TAIL, cursor,
                                           lisp_list([QUOTE, keyword_symbol])])))
        value = lisp_list([IF, found, lisp_list([CADR, found]), default])
        bindings.extend(_bind_element(variable, value, gensym))
        if supplied is not None:
            bindings.append((supplied, lisp_list([IF, found, T, NIL])))
    return bindings


def _key_parts(element: object) -> tuple[Symbol, object, object, Symbol | None]:
    variable, default, supplied = _optional_parts(element)
    if isinstance(variable, Cons):
        keyword_symbol, variable = variable.car, variable.cdr.car
        return keyword_symbol, variable, default, supplied
    if not isinstance(variable, Symbol):
        raise DestructuringSyntaxError(f"bad &key parameter {variable!r}")
    return keyword(variable.name), variable, default, supplied


def _optional_parts(element: object) -> tuple[object, object, Symbol | None]:
    if isinstance(element, Cons):
        parts = list(element)
        default = parts[1] if len(parts) > 1 else NIL
        return parts[0], default, parts[2] if len(parts) > 2 else None
    return element, NIL, None


def _sections(items: list) -> dict:
    sections: dict = {"required": [], "optional": [], "rest": [], "key": [], "aux": [],
                      "markers": set()}
    mode = "required"
    markers = {OPTIONAL: "optional", REST: "rest", BODY: "rest", KEY: "key", AUX: "aux",
               ALLOW: "allow"}
    for item in items:
        if item in markers:
            mode = markers[item]
            sections["markers"].add(mode)
            if mode == "allow":
                mode = "key"
            continue
        if isinstance(item, Symbol) and item.name.startswith("&"):
            raise DestructuringSyntaxError(f"{item.name} is not allowed here")
        sections[mode].append(item)
    if len(sections["rest"]) > 1:
        raise DestructuringSyntaxError("more than one &rest variable")
    return sections


def _split(pattern: object) -> tuple[list, object]:
    """The proper elements of a lambda list and its dotted tail (NIL when proper)."""
    items = []
    while isinstance(pattern, Cons):
        items.append(pattern.car)
        pattern = pattern.cdr
    if pattern is not NIL and not isinstance(pattern, Symbol):
        raise DestructuringSyntaxError(f"bad lambda list tail {pattern!r}")
    return items, pattern


def _variable(items: list, index: int) -> object:
    if index >= len(items):
        raise DestructuringSyntaxError("a lambda-list keyword needs a variable")
    return items[index]
