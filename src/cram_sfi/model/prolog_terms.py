"""The Prolog engine's term walks, native (model/prelude/45-prolog-engine.lisp calls them).

Renaming a rule apart, following a variable's bindings and instantiating a term are done for
every rule a goal is tried against: written in the machine's Lisp they were most of the
machine steps of a perform (each grounding query tries every action-grounding rule). They
only take terms apart and build new ones, so they need no machine: a symbolic value is an
atom of a term, never looked into. Unification is native too, up to two atoms one of which is
symbolic: comparing those is a question for the machine (it may fork), so the Lisp version
unifies them.

Terms are Lisp data; a variable is a symbol, not a keyword, whose name starts with ?; ? and ?_
are anonymous. Bindings are an alist ((variable . value) ...), newest first.
"""

from __future__ import annotations

from cram_sfi.lisp.data import Cons, Symbol, keyword
from cram_sfi.machine.builtins.predicates import is_equal
from cram_sfi.solver.terms import Sym

NO_MATCH = keyword("NO-MATCH")
SYMBOLIC = keyword("SYMBOLIC")


def is_variable(term: object) -> bool:
    return type(term) is Symbol and term.name.startswith("?") and not term.is_keyword


def _binding(variable: Symbol, bindings: object) -> Cons | None:
    while type(bindings) is Cons:
        pair = bindings.car
        if type(pair) is Cons and pair.car is variable:
            return pair
        bindings = bindings.cdr
    return None


def walk(term: object, bindings: object) -> object:
    """TERM, or what the variable TERM is bound to, followed through variables."""
    while is_variable(term):
        pair = _binding(term, bindings)
        if pair is None:
            break
        term = pair.cdr
    return term


def instantiate(term: object, bindings: object) -> object:
    """TERM with every bound variable replaced by its value, recursively (a cons that holds
    no bound variable is kept)."""
    term = walk(term, bindings)
    if type(term) is not Cons:
        return term
    cells, tail = [], term
    while type(tail) is Cons:  # along the list without recursion, into its elements with it
        cells.append(tail)
        tail = walk(tail.cdr, bindings)
    result = tail
    for cell in reversed(cells):
        first = instantiate(cell.car, bindings)
        result = cell if first is cell.car and result is cell.cdr else Cons(first, result)
    return result


def renamed(term: object, renaming: object) -> object:
    """TERM with the variables of RENAMING (an alist variable -> new variable) replaced."""
    table: dict[Symbol, object] = {}
    while type(renaming) is Cons:
        pair = renaming.car
        if type(pair) is Cons and type(pair.car) is Symbol:
            table.setdefault(pair.car, pair.cdr)
        renaming = renaming.cdr
    return _renamed(term, table) if table else term


def _renamed(term: object, table: dict[Symbol, object]) -> object:
    if type(term) is Symbol:
        return table.get(term, term)
    if type(term) is not Cons:
        return term
    cells, tail = [], term
    while type(tail) is Cons:
        cells.append(tail)
        tail = tail.cdr
    result = table.get(tail, tail) if type(tail) is Symbol else tail
    for cell in reversed(cells):
        first = _renamed(cell.car, table)
        result = cell if first is cell.car and result is cell.cdr else Cons(first, result)
    return result


class _AskTheMachine(Exception):
    """Two atoms whose comparison the machine must make (a symbolic value, a heap string)."""


def unify(x: object, y: object, bindings: object) -> object:
    """BINDINGS extended so that X and Y are equal, :NO-MATCH, or :SYMBOLIC where an atom's
    comparison is the machine's (the Lisp version unifies them then). The bindings are the
    Lisp version's, in its order."""
    try:
        return _unify(x, y, bindings)
    except _AskTheMachine:
        return SYMBOLIC


def _unify(x: object, y: object, bindings: object) -> object:
    while True:
        x, y = walk(x, bindings), walk(y, bindings)
        if is_variable(x):
            if is_variable(y) and x is y:
                return bindings
            return _bind(x, y, bindings)
        if is_variable(y):
            return _bind(y, x, bindings)
        if type(x) is Cons:
            if type(y) is not Cons:
                return NO_MATCH
            bindings = _unify(x.car, y.car, bindings)
            if bindings is NO_MATCH:
                return NO_MATCH
            x, y = x.cdr, y.cdr
            continue
        if type(y) is Cons:
            return NO_MATCH
        if type(x) is Sym or type(y) is Sym:
            raise _AskTheMachine
        try:
            return bindings if is_equal(x, y) else NO_MATCH
        except Exception as problem:  # a heap string: compared by the machine
            raise _AskTheMachine from problem


def _bind(variable: Symbol, value: object, bindings: object) -> object:
    if variable.name in ("?", "?_"):
        return bindings
    return Cons(Cons(variable, value), bindings)


def _primitive(function):
    def call(m, args, node) -> None:
        m.value = function(*args)
        m.mv = None
    return call


# name -> (machine primitive, lowest and highest argument count)
TERM_FUNCTIONS = {
    "SFI-IMPL:%WALK": (_primitive(walk), 2, 2),
    "SFI-IMPL:%INSTANTIATE": (_primitive(instantiate), 2, 2),
    "SFI-IMPL:%RENAMED": (_primitive(renamed), 2, 2),
    "SFI-IMPL:%UNIFY": (_primitive(unify), 3, 3),
}
