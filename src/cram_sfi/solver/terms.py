"""Symbolic Lisp values as z3 terms."""

from __future__ import annotations

from dataclasses import dataclass, field

import z3

OBJECT_SORT = z3.DeclareSort("LispObject")
TRUTHY = z3.Function("truthy", OBJECT_SORT, z3.BoolSort())


# Concrete Lisp values an opaque symbolic object was compared with, as distinct z3 constants,
# and the type predicates asked of opaque objects. The solver adds their axioms to every
# query: literals are pairwise distinct, non-NIL, and of the types their values have.
LITERALS: dict[object, tuple[z3.ExprRef, object]] = {}
TYPE_PREDICATES: dict[str, tuple[z3.FuncDeclRef, object]] = {}


def literal(key: object, value: object) -> z3.ExprRef:
    """The z3 constant standing for the concrete value `value` (identified by `key`)."""
    found = LITERALS.get(key)
    if found is None:
        found = LITERALS[key] = (z3.Const(f"lit{len(LITERALS)}", OBJECT_SORT), value)
    return found[0]


def type_predicate(name: str, test) -> z3.FuncDeclRef:
    """An uninterpreted predicate 'is of type `name`' over objects; `test(value)` is its
    truth for a concrete value (for the literals' axioms)."""
    found = TYPE_PREDICATES.get(name)
    if found is None:
        found = TYPE_PREDICATES[name] = (z3.Function(f"is-{name}", OBJECT_SORT, z3.BoolSort()),
                                         test)
    return found[0]


def axioms() -> list[z3.BoolRef]:
    constants = [term for term, _ in LITERALS.values()]
    facts: list[z3.BoolRef] = [TRUTHY(term) for term in constants]
    if len(constants) > 1:
        facts.append(z3.Distinct(*constants))
    for predicate, test in TYPE_PREDICATES.values():
        facts.extend(predicate(term) if test(value) else z3.Not(predicate(term))
                     for term, value in LITERALS.values())
    return facts


@dataclass(frozen=True, slots=True)
class Atom:
    """A constraint of the simple form `variable OP constant` (fast paths use it, not z3):
    an integer comparison, or (`==`/`!=` only) an object's equality with a literal key."""

    op: str           # one of == != < <= > >=
    variable: str
    constant: object  # an int, or ("literal", key)

    def negated(self) -> Atom:
        return Atom(_NEGATED[self.op], self.variable, self.constant)


_NEGATED = {"==": "!=", "!=": "==", "<": ">=", ">=": "<", ">": "<=", "<=": ">"}


@dataclass(frozen=True, eq=False, slots=True)
class Sym:
    """A symbolic Lisp value: an integer, real, generalised boolean or opaque object as a z3 term.

    `variables` names the free symbols of the term (for slicing the path condition); `atom` is set
    for simple comparisons `x OP k`, so the solver's fast paths can decide them without z3.
    """

    made_term: z3.ExprRef | None       # None: a fresh variable, made in z3 when first needed
    sort: str                          # "int" | "real" | "bool" | "object"
    variables: frozenset[str]
    name: str = ""
    atom: Atom | None = field(default=None)
    # A lone boolean variable (or its negation, or truthy(o) of a lone object variable):
    # satisfiable either way on its own, which the solver's fast path needs to know.
    literal: bool = False
    fresh: bool = False                # a variable of its own (made by fresh_symbol)

    @property
    def term(self) -> z3.ExprRef:
        """The z3 term (most fresh values, the slots of injected failures among them, are
        never compared or constrained: their z3 constants are made only when asked for)."""
        term = self.made_term
        if term is None:
            maker = _VARIABLE_MAKERS.get(self.sort)
            term = maker(self.name) if maker else z3.Const(self.name, OBJECT_SORT)
            object.__setattr__(self, "made_term", term)
        return term

    def lisp_print(self, escape: bool) -> str:
        return f"#<SYMBOLIC {self.name or self.term}>"

    def truth_term(self) -> z3.BoolRef | bool:
        """When this value is non-NIL, as a z3 formula (or a constant truth value)."""
        if self.sort == "bool":
            return self.term
        if self.sort == "object":
            return TRUTHY(self.term)
        return True  # a number is never NIL


_VARIABLE_MAKERS = {"int": z3.Int, "real": z3.Real, "bool": z3.Bool}


def is_opaque(value: object) -> bool:
    """An opaque symbolic object of its own (a fresh variable): a value nothing is known of,
    which may take a shape (machine/shapes.py)."""
    return type(value) is Sym and value.sort == "object" and value.fresh


def fresh_symbol(sort: str, name: str) -> Sym:
    return Sym(None, sort, frozenset([name]), name, literal=sort in ("bool", "object"),
               fresh=True)
