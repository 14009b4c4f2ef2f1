"""typep over built-in types, condition classes and compound type specifiers."""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, iter_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.values import Closure, ConditionObject, IncompletePath, NativeFunction
from cram_sfi.solver.terms import Sym

OR, AND, NOT, MEMBER, EQL, SATISFIES = (cl_symbol(name) for name in
                                        ("OR", "AND", "NOT", "MEMBER", "EQL", "SATISFIES"))
FUNCTION = cl_symbol("FUNCTION")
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
    from cram_sfi.machine.builtins.predicates import builtin_typep

    answer = builtin_typep(value, spec)
    if answer is None:
        answer = image.extra_typep(value, spec)
    if answer is None:
        name = spec.qualified_name() if isinstance(spec, Symbol) else repr(spec)
        raise LispError("SIMPLE-ERROR", f"unknown type specifier {name}")
    return answer


def _compound_typep(image, m, value: object, spec: Cons) -> bool:
    head = spec.car
    parts = list(iter_list(spec.cdr))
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
