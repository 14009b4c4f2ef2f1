"""Symbolic Lisp values as z3 terms."""

from __future__ import annotations

from dataclasses import dataclass, field

import z3

OBJECT_SORT = z3.DeclareSort("LispObject")
TRUTHY = z3.Function("truthy", OBJECT_SORT, z3.BoolSort())


@dataclass(frozen=True, slots=True)
class Atom:
    """A constraint of the simple form `variable OP constant` (fast paths use it, not z3)."""

    op: str           # one of == != < <= > >=
    variable: str
    constant: int

    def negated(self) -> Atom:
        return Atom(_NEGATED[self.op], self.variable, self.constant)


_NEGATED = {"==": "!=", "!=": "==", "<": ">=", ">=": "<", ">": "<=", "<=": ">"}


@dataclass(frozen=True, eq=False, slots=True)
class Sym:
    """A symbolic Lisp value: an integer, real, generalised boolean or opaque object as a z3 term.

    `variables` names the free symbols of the term (for slicing the path condition); `atom` is set
    for simple comparisons `x OP k`, so the solver's fast paths can decide them without z3.
    """

    term: z3.ExprRef
    sort: str                          # "int" | "real" | "bool" | "object"
    variables: frozenset[str]
    name: str = ""
    atom: Atom | None = field(default=None)
    # A lone boolean variable (or its negation, or truthy(o) of a lone object variable):
    # satisfiable either way on its own, which the solver's fast path needs to know.
    literal: bool = False

    def lisp_print(self, escape: bool) -> str:
        return f"#<SYMBOLIC {self.name or self.term}>"

    def truth_term(self) -> z3.BoolRef | bool:
        """When this value is non-NIL, as a z3 formula (or a constant truth value)."""
        if self.sort == "bool":
            return self.term
        if self.sort == "object":
            return TRUTHY(self.term)
        return True  # a number is never NIL


def fresh_symbol(sort: str, name: str) -> Sym:
    maker = {"int": z3.Int, "real": z3.Real, "bool": z3.Bool}.get(sort)
    term = maker(name) if maker else z3.Const(name, OBJECT_SORT)
    return Sym(term, sort, frozenset([name]), name, literal=sort in ("bool", "object"))
