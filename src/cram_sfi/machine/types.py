"""typep over built-in types, condition classes, classes, DEFTYPE'd types and compound type
specifiers.

A DEFTYPE is an expander function like a macro's (of the type specifier as a form, and an
environment); the expansion of each specifier (a symbol, or a list by identity) is kept, as
types do not change while the program runs (defining a type forgets them all)."""

from __future__ import annotations

from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    Cons,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    iter_list,
    lisp_list,
)
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.values import Closure, ConditionObject, IncompletePath, NativeFunction
from cram_sfi.solver.terms import Sym

OR, AND, NOT, MEMBER, EQL, SATISFIES = (cl_symbol(name) for name in
                                        ("OR", "AND", "NOT", "MEMBER", "EQL", "SATISFIES"))
FUNCTION, CONS, STAR = cl_symbol("FUNCTION"), cl_symbol("CONS"), cl_symbol("*")
COMPILED_FUNCTION = cl_symbol("COMPILED-FUNCTION")
_NUMBER_TYPES = {cl_symbol(n) for n in ("NUMBER", "REAL", "ATOM", "T")}
_INTEGER_TYPES = _NUMBER_TYPES | {cl_symbol(n) for n in ("INTEGER", "RATIONAL", "FIXNUM")}


def typep(image, m, value: object, spec: object) -> bool:
    """Is `value` of type `spec`? Symbolic numbers are treated by their sort (see symbolic.py
    for type tests that depend on a symbolic choice)."""
    if isinstance(spec, Cons):
        return _compound_typep(image, m, value, spec)
    if spec is T:
        return True
    if spec is NIL:
        return False
    if spec in image.type_expanders:
        return typep(image, m, value, expand_type(image, m, spec))
    if type(value) is Sym:
        from cram_sfi.model.assumed_designators import known_designator

        designator = known_designator(m.heap, value) if m is not None else None
        if designator is None:
            return _symbolic_typep(value, spec)
        value = designator  # an opaque value the path assumed to be a designator
    cls = image.condition_classes.get(spec)
    if cls is not None:
        return isinstance(value, ConditionObject) and value.cls.is_subclass_of(cls)
    if spec is FUNCTION or spec is COMPILED_FUNCTION:
        return isinstance(value, Closure | NativeFunction)
    answer = _defined_typep(image, value, spec)
    if answer is None and isinstance(spec, Symbol) and not isinstance(value, ConditionObject) \
            and image.packages_never_defined(spec):
        # A data type of a system not found (cl-transforms:pose): a class nobody defined, so
        # no value the path knows is of it (an opaque value's test is a choice, above). A
        # condition stays unknown: the system may name a failure type of its own for one
        # (a handler's test is then incomplete). A substitute's types are all known.
        answer = False
    if answer is None:
        raise LispError("SIMPLE-ERROR", f"unknown type specifier {_name(spec)}")
    return answer


def _defined_typep(image, value: object, spec: object) -> bool | None:
    """typep of a built-in type or a class; None when `spec` names neither."""
    from cram_sfi.machine.builtins.predicates import builtin_typep

    answer = builtin_typep(value, spec)
    return image.extra_typep(value, spec) if answer is None else answer


def names_type(image, name: Symbol) -> bool:
    """Whether someone defined `name` as a type: a class, a condition class, a DEFTYPE or a
    built-in type (typep also takes the name of a type of a system not found)."""
    return name in (T, NIL, FUNCTION, COMPILED_FUNCTION) or name in image.type_expanders \
        or name in image.condition_classes or _defined_typep(image, NIL, name) is not None


def expand_type(image, m, spec: object) -> object:
    """The type a DEFTYPE'd specifier (a name, or a list headed by one) stands for."""
    cached = image.type_expansions.get(spec)
    if cached is not None:
        return cached
    name = spec.car if isinstance(spec, Cons) else spec
    form = spec if isinstance(spec, Cons) else lisp_list([spec])
    expansion = image.run_concretely(m, image.type_expanders[name], (form, NIL),
                                     f"expanding the type {_name(name)}")
    image.type_expansions[spec] = expansion
    return expansion


def _compound_typep(image, m, value: object, spec: Cons) -> bool:
    head = spec.car
    if head in image.type_expanders:
        return typep(image, m, value, expand_type(image, m, spec))
    parts = list(iter_list(spec.cdr))
    if head is SATISFIES:
        return _satisfies(image, m, value, parts[0])
    if head is CONS:
        return isinstance(value, Cons) and all(
            part is STAR or typep(image, m, element, part)
            for element, part in zip((value.car, value.cdr), parts, strict=False))
    if head is OR:
        return any(typep(image, m, value, part) for part in parts)
    if head is AND:
        return all(typep(image, m, value, part) for part in parts)
    if head is NOT:
        return not typep(image, m, value, parts[0])
    if head is MEMBER:
        from cram_sfi.machine.builtins.predicates import is_eql

        return any(is_eql(value, part) for part in parts)
    if head is EQL:
        from cram_sfi.machine.builtins.predicates import is_eql

        return is_eql(value, parts[0])
    from cram_sfi.machine.builtins.predicates import builtin_typep

    if type(value) is Sym and value.sort in ("int", "real"):
        raise IncompletePath(f"a type test ({_name(head)} ...) on a symbolic number here")
    answer = builtin_typep(value, spec)
    if answer is None:
        raise LispError("SIMPLE-ERROR", f"unsupported type specifier {head!r}")
    return answer


def _satisfies(image, m, value: object, predicate: object) -> bool:
    """(satisfies predicate): the predicate, a global function's name, is true of the value."""
    if type(value) is Sym:
        raise IncompletePath(f"a type test (satisfies {_name(predicate)}) on a symbolic value")
    function = image.functions.get(predicate)
    if function is None:
        raise LispError("UNDEFINED-FUNCTION", f"The function {_name(predicate)} is undefined.",
                        NAME=predicate)
    answer = image.run_concretely(m, function, (value,), f"(satisfies {_name(predicate)})")
    return answer is not NIL


def _symbolic_typep(value: Sym, spec: object) -> bool:
    if value.sort == "int":
        return spec in _INTEGER_TYPES
    if value.sort == "real":
        return spec in _NUMBER_TYPES
    if value.sort == "bool":
        return spec in (cl_symbol("SYMBOL"), cl_symbol("BOOLEAN"), cl_symbol("ATOM"))
    raise IncompletePath(f"a type test ({_name(spec)}) on an opaque symbolic value here")


def _name(spec: object) -> str:
    return spec.qualified_name() if isinstance(spec, Symbol) else repr(spec)


# -- deftype ----------------------------------------------------------------------------------

_OPTIONAL_MARKERS = {cl_symbol("&OPTIONAL"), cl_symbol("&KEY")}
_OTHER_MARKERS = {cl_symbol(k) for k in ("&REST", "&BODY", "&AUX", "&WHOLE", "&ENVIRONMENT",
                                         "&ALLOW-OTHER-KEYS")}


def expand_deftype(form: Cons) -> object:
    """(deftype name lambda-list [doc] body...) -> (%deftype 'name expander): the expander is
    a macro function over the type's arguments, its optional ones defaulting to *."""
    from cram_sfi.machine.compiler import CompileError, _proper

    parts = _proper(form.cdr, form)
    if len(parts) < 2 or not isinstance(parts[0], Symbol):
        raise CompileError("DEFTYPE: expected (deftype name lambda-list body...)")
    name, lambda_list, body = parts[0], _proper(parts[1], form), parts[2:]
    expander = lisp_list([impl_symbol("%MACRO-LAMBDA"), name,
                          lisp_list(_star_defaults(lambda_list)), *body])
    return lisp_list([impl_symbol("%DEFTYPE"), lisp_list([cl_symbol("QUOTE"), name]), expander])


def _star_defaults(lambda_list: list) -> list:
    result, optional = [], False
    for item in lambda_list:
        if item in _OPTIONAL_MARKERS or item in _OTHER_MARKERS:
            optional = item in _OPTIONAL_MARKERS
        elif optional and isinstance(item, Symbol):
            item = lisp_list([item, lisp_list([cl_symbol("QUOTE"), cl_symbol("*")])])
        result.append(item)
    return result


# -- subtypep ---------------------------------------------------------------------------------

# The built-in type names subtypep knows, each with its direct supertypes.
_SUPERTYPES = {name: tuple(parents.split()) for name, parents in {
    "BIT": "FIXNUM", "FIXNUM": "INTEGER", "BIGNUM": "INTEGER", "INTEGER": "RATIONAL",
    "RATIO": "RATIONAL", "RATIONAL": "REAL", "SINGLE-FLOAT": "FLOAT", "DOUBLE-FLOAT": "FLOAT",
    "SHORT-FLOAT": "FLOAT", "LONG-FLOAT": "FLOAT", "FLOAT": "REAL", "REAL": "NUMBER",
    "COMPLEX": "NUMBER", "NUMBER": "ATOM", "STANDARD-CHAR": "BASE-CHAR",
    "BASE-CHAR": "CHARACTER", "EXTENDED-CHAR": "CHARACTER", "CHARACTER": "ATOM",
    "KEYWORD": "SYMBOL", "BOOLEAN": "SYMBOL", "NULL": "SYMBOL LIST BOOLEAN", "SYMBOL": "ATOM",
    "CONS": "LIST", "LIST": "SEQUENCE", "SIMPLE-STRING": "STRING SIMPLE-ARRAY",
    "BASE-STRING": "STRING", "SIMPLE-BASE-STRING": "BASE-STRING SIMPLE-STRING",
    "STRING": "VECTOR", "SIMPLE-VECTOR": "VECTOR SIMPLE-ARRAY", "BIT-VECTOR": "VECTOR",
    "SIMPLE-BIT-VECTOR": "BIT-VECTOR SIMPLE-ARRAY", "VECTOR": "ARRAY SEQUENCE",
    "SIMPLE-ARRAY": "ARRAY", "ARRAY": "ATOM", "SEQUENCE": "", "HASH-TABLE": "ATOM",
    "COMPILED-FUNCTION": "FUNCTION", "FUNCTION": "ATOM", "PACKAGE": "ATOM",
    "PATHNAME": "ATOM", "LOGICAL-PATHNAME": "PATHNAME", "STREAM": "ATOM",
    "RANDOM-STATE": "ATOM", "READTABLE": "ATOM", "ATOM": "",
}.items()}


def subtypep(image, m, sub: object, sup: object) -> tuple[bool, bool]:
    """(subtypep sub sup): whether it is, and whether that is certain (CLHS: NIL NIL when it
    cannot tell)."""
    sub, sup = _expanded(image, m, sub), _expanded(image, m, sup)
    if sub is sup or sup is T or sub is NIL:
        return True, True
    if isinstance(sup, Cons) and sup.car is OR and any(
            subtypep(image, m, sub, part)[0] for part in iter_list(sup.cdr)):
        return True, True
    if isinstance(sub, Cons) and sub.car in (OR, AND):
        answers = [subtypep(image, m, part, sup) for part in iter_list(sub.cdr)]
        if sub.car is OR and all(yes for yes, _ in answers):
            return True, True
        if sub.car is AND and any(yes for yes, _ in answers):
            return True, True
    if isinstance(sup, Cons) and sup.car is AND:
        answers = [subtypep(image, m, sub, part) for part in iter_list(sup.cdr)]
        if all(yes for yes, _ in answers):
            return True, True
    if isinstance(sub, Cons) and sub.car in (MEMBER, EQL):
        return all(typep(image, m, item, sup) for item in iter_list(sub.cdr)), True
    if isinstance(sub, Cons) and isinstance(sub.car, Symbol) and sub.car.name in _RANGE_HEADS \
            and isinstance(sup, Symbol):
        sub = cl_symbol(_RANGE_HEADS[sub.car.name])  # (integer 0 9) is an INTEGER
    return _named_subtypep(image, sub, sup)


_RANGE_HEADS = {"INTEGER": "INTEGER", "MOD": "INTEGER", "SIGNED-BYTE": "INTEGER",
                "UNSIGNED-BYTE": "INTEGER", "RATIONAL": "RATIONAL", "REAL": "REAL",
                "FLOAT": "FLOAT", "SINGLE-FLOAT": "SINGLE-FLOAT", "DOUBLE-FLOAT": "DOUBLE-FLOAT"}


def _expanded(image, m, spec: object) -> object:
    while spec in image.type_expanders or (isinstance(spec, Cons)
                                           and spec.car in image.type_expanders):
        spec = expand_type(image, m, spec)
    return spec


def _named_subtypep(image, sub: object, sup: object) -> tuple[bool, bool]:
    sub_names, sup_known = _supertype_names(image, sub), _supertype_names(image, sup)
    if sub_names is None or sup_known is None:
        return False, False
    if sup is cl_symbol("ATOM"):
        return not ({cl_symbol("CONS"), cl_symbol("LIST"), cl_symbol("SEQUENCE")} & sub_names), True
    return sup in sub_names, True


def _supertype_names(image, spec: object) -> set | None:
    """The type names `spec` is a subtype of (itself included), or None for a type this
    cannot tell about."""
    if not isinstance(spec, Symbol):
        return None
    cls = image.condition_classes.get(spec) or image.classes.get(spec)
    if cls is not None and hasattr(cls, "precedence") and cls.precedence:
        return {c.name for c in cls.precedence} | {T}
    if spec.package is not COMMON_LISP or spec.name not in _SUPERTYPES:
        return None
    names, pending = set(), [spec.name]
    while pending:
        name = pending.pop()
        if name not in names:
            names.add(name)
            pending.extend(_SUPERTYPES.get(name, ()))
    return {cl_symbol(name) for name in names} | {T}
