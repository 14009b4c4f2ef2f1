"""Builtins applied to symbolic values: arithmetic and comparisons build z3 terms.

A builtin that only stores or prints its arguments (cons, list, format, ...) runs as usual on
symbolic values; one with a symbolic version below builds a term; any other builtin reached with
a symbolic argument stops the path as incomplete, naming the builtin.
"""

from __future__ import annotations

from fractions import Fraction
from functools import reduce

import z3

from cram_sfi.lisp.data import NIL, T
from cram_sfi.machine.builtins.registry import Builtin, LispError
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import TRUTHY, Atom, Sym

# Builtins that never look inside their arguments.
STRUCTURAL = frozenset({
    "CONS", "LIST", "LIST*", "VECTOR", "IDENTITY", "FORMAT", "PRINC-TO-STRING",
    "PRIN1-TO-STRING", "WRITE-TO-STRING", "PRINT", "PRINC", "PRIN1", "ACONS", "VALUES",
    "SFI-IMPL:PUTHASH", "SYMBOLP", "CONSP", "LISTP", "ATOM", "STRINGP", "CHARACTERP",
    "KEYWORDP", "FUNCTIONP", "HASH-TABLE-P", "VECTORP",
})


def truth_of(value: Sym) -> Sym:
    """The boolean Sym 'value is non-NIL'."""
    if value.sort == "bool":
        return value
    return Sym(TRUTHY(value.term), "bool", value.variables, value.name, literal=value.literal)


def negate(condition: Sym) -> Sym:
    atom = condition.atom.negated() if condition.atom is not None else None
    return Sym(z3.Not(condition.term), "bool", condition.variables, atom=atom,
               literal=condition.literal)


def call_symbolic(m, builtin: Builtin, args: tuple) -> None:
    name = builtin.symbol_name
    if name in STRUCTURAL:
        m.value = builtin.function(m, *args) if builtin.context else builtin.function(*args)
        m.mv = None
        return
    implementation = SYMBOLIC.get(name)
    if implementation is None:
        raise IncompletePath(f"a symbolic value reached {name}, which only takes concrete "
                             "values")
    m.value = implementation(*args)
    m.mv = None


def _numeric(value: object) -> tuple[z3.ExprRef, frozenset[str], str]:
    """(term, variables, sort) of a number, concrete or symbolic."""
    if type(value) is Sym:
        if value.sort not in ("int", "real"):
            raise LispError("TYPE-ERROR", "not a number", DATUM=value)
        return value.term, value.variables, value.sort
    if isinstance(value, bool) or not isinstance(value, int | float | Fraction):
        raise LispError("TYPE-ERROR", "not a number", DATUM=value)
    if isinstance(value, int):
        return z3.IntVal(value), frozenset(), "int"
    return z3.RealVal(Fraction(value)), frozenset(), "real"


def _arithmetic(operator):
    def apply(*args: object) -> Sym:
        terms = [_numeric(arg) for arg in args]
        sort = "int" if all(t[2] == "int" for t in terms) else "real"
        values = [t[0] if sort == "int" or t[2] == "real" else z3.ToReal(t[0]) for t in terms]
        term = reduce(operator, values)
        return Sym(z3.simplify(term), sort, frozenset().union(*(t[1] for t in terms)))
    return apply


def _minus(*args: object) -> Sym:
    if len(args) == 1:
        term, variables, sort = _numeric(args[0])
        return Sym(-term, sort, variables)
    return _arithmetic(lambda a, b: a - b)(*args)


_COMPARATORS = {
    "=": lambda a, b: a == b, "/=": lambda a, b: a != b, "<": lambda a, b: a < b,
    ">": lambda a, b: a > b, "<=": lambda a, b: a <= b, ">=": lambda a, b: a >= b,
}
_MIRRORED = {"==": "==", "!=": "!=", "<": ">", ">": "<", "<=": ">=", ">=": "<="}
_ATOM_OPS = {"=": "==", "/=": "!=", "<": "<", ">": ">", "<=": "<=", ">=": ">="}


def _comparison(name: str):
    compare = _COMPARATORS[name]

    def apply(*args: object) -> Sym:
        terms = [_numeric(arg) for arg in args]
        if name == "/=":
            clauses = [compare(a[0], b[0]) for i, a in enumerate(terms) for b in terms[i + 1:]]
        else:
            clauses = [compare(a[0], b[0]) for a, b in zip(terms, terms[1:], strict=False)]
        term = clauses[0] if len(clauses) == 1 else z3.And(*clauses)
        variables = frozenset().union(*(t[1] for t in terms))
        return Sym(term, "bool", variables, atom=_atom_of(name, args))
    return apply


def _atom_of(name: str, args: tuple) -> Atom | None:
    """`x OP k` for a symbolic integer variable x and an integer constant k."""
    if len(args) != 2:
        return None
    left, right = args
    op = _ATOM_OPS[name]
    if type(right) is Sym and type(left) is not Sym:
        left, right, op = right, left, _MIRRORED[op]
    if (type(left) is Sym and left.sort == "int" and z3.is_const(left.term)
            and len(left.variables) == 1 and isinstance(right, int)
            and not isinstance(right, bool)):
        return Atom(op, next(iter(left.variables)), right)
    return None


def _truth_term(value: object) -> z3.BoolRef | bool:
    if type(value) is Sym:
        return value.truth_term()
    return value is not NIL


def _not(value: Sym) -> object:
    truth = value.truth_term()
    if truth is True:
        return NIL
    return Sym(z3.Not(truth), "bool", value.variables, literal=value.literal)


def _eq(left: object, right: object) -> object:
    if left is right:
        return T
    if type(left) is not Sym:
        left, right = right, left
    if right is NIL:
        return _not(left)
    if left.sort in ("int", "real") and (type(right) is Sym or isinstance(right, int)):
        return _comparison("=")(left, right)
    if type(right) is Sym and right.sort == left.sort:
        return Sym(left.term == right.term, "bool", left.variables | right.variables)
    if right is T and left.sort == "bool":
        return left
    raise IncompletePath("comparing a symbolic value with a concrete object")


def _predicate(test):
    def apply(value: object) -> object:
        term, variables, _ = _numeric(value)
        return Sym(test(term), "bool", variables)
    return apply


def _extremum(pick_first):
    def apply(*args: object) -> Sym:
        terms = [_numeric(arg) for arg in args]
        sort = "int" if all(t[2] == "int" for t in terms) else "real"
        best = terms[0][0]
        for term, _, _ in terms[1:]:
            best = z3.If(pick_first(best, term), best, term)
        return Sym(best, sort, frozenset().union(*(t[1] for t in terms)))
    return apply


SYMBOLIC = {
    "+": _arithmetic(lambda a, b: a + b),
    "*": _arithmetic(lambda a, b: a * b),
    "-": _minus,
    "1+": lambda x: _arithmetic(lambda a, b: a + b)(x, 1),
    "1-": lambda x: _arithmetic(lambda a, b: a - b)(x, 1),
    **{name: _comparison(name) for name in _COMPARATORS},
    "NOT": _not,
    "NULL": _not,
    "EQ": _eq,
    "EQL": _eq,
    "EQUAL": _eq,
    "ZEROP": _predicate(lambda t: t == 0),
    "PLUSP": _predicate(lambda t: t > 0),
    "MINUSP": _predicate(lambda t: t < 0),
    "ABS": lambda x: _extremum(lambda a, b: a >= b)(x, _minus(x)),
    "MAX": _extremum(lambda a, b: a >= b),
    "MIN": _extremum(lambda a, b: a <= b),
    "NUMBERP": lambda x: T if type(x) is Sym and x.sort in ("int", "real") else NIL,
    "INTEGERP": lambda x: T if type(x) is Sym and x.sort == "int" else NIL,
    "REALP": lambda x: T if type(x) is Sym and x.sort in ("int", "real") else NIL,
}

