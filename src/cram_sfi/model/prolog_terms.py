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

from cram_sfi.lisp.data import NIL, Cons, Symbol, iter_list, keyword, lisp_list, substituted
from cram_sfi.machine.builtins.predicates import is_equal
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.solver.terms import Sym

NO_MATCH = keyword("NO-MATCH")
SYMBOLIC = keyword("SYMBOLIC")
UNFILTERED = keyword("UNFILTERED")
TYPE = keyword("TYPE")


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
    return substituted(term, lambda part: walk(part, bindings))


def term_variables(term: object, found: object) -> object:
    """The named variables of TERM, in order of first occurrence, after the list FOUND."""
    known = set(iter_list(found))
    new = []
    pending = [term]
    while pending:
        item = pending.pop()
        if type(item) is Cons:
            pending += (item.cdr, item.car)
        elif is_variable(item) and item.name not in ("?", "?_") and item not in known:
            known.add(item)
            new.append(item)
    return lisp_list([*iter_list(found), *new]) if new else found


def renaming_for(variables: object) -> object:
    """A new (uninterned) variable for each of VARIABLES: a rule is renamed apart per use."""
    return lisp_list(Cons(variable, Symbol(variable.name)) for variable in iter_list(variables))


def renamed(term: object, renaming: object) -> object:
    """TERM with the variables of RENAMING (an alist variable -> new variable) replaced."""
    table: dict[Symbol, object] = {}
    while type(renaming) is Cons:
        pair = renaming.car
        if type(pair) is Cons and type(pair.car) is Symbol:
            table.setdefault(pair.car, pair.cdr)
        renaming = renaming.cdr
    if not table:
        return term
    return substituted(term, lambda part: table.get(part, part) if type(part) is Symbol
                       else part)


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
        except LispError as problem:  # a heap string: compared by the machine
            raise _AskTheMachine from problem


def _bind(variable: Symbol, value: object, bindings: object) -> object:
    if variable.name in ("?", "?_"):
        return bindings
    return Cons(Cons(variable, value), bindings)


def rules_of_type(rules: object, goal: object, bindings: object) -> object:
    """The rules of RULES (the engine's entries: (variables type-guard barrier head goal...))
    that a goal whose first argument is a designator of known properties may match: a rule
    guarded by a type none of its properties can be is left out (the engine's
    EXCLUDED-BY-TYPE-P, for all rules at once). :UNFILTERED where the first argument is no
    such designator (the engine then asks rule by rule)."""
    from cram_sfi.model.designators import Designator

    argument = goal.cdr.car if type(goal) is Cons and type(goal.cdr) is Cons else None
    designator = walk(argument, bindings)
    if type(designator) is not Designator:
        return UNFILTERED
    properties = list(iter_list(designator.properties))
    kept = [rule for rule in iter_list(rules) if not _excluded(_guard(rule), properties)]
    return lisp_list(kept)


def _guard(rule: object) -> object:
    return rule.cdr.car if type(rule) is Cons and type(rule.cdr) is Cons else NIL


def _excluded(guard: object, properties: list) -> bool:
    return guard is not NIL and all(_other_property(prop, guard) for prop in properties)


def _other_property(prop: object, guard: object) -> bool:
    """PROP is plainly not (:type GUARD), nor of any type of the list GUARD: another key, or
    another type (symbols only)."""
    if type(prop) is not Cons:
        return False
    key = prop.car
    if type(key) is not Symbol or is_variable(key):
        return False
    if key is not TYPE:
        return True
    value = prop.cdr.car if type(prop.cdr) is Cons else NIL
    if type(value) is not Symbol or is_variable(value):
        return False
    if type(guard) is Cons:  # the types of an OR
        return all(value is not kind for kind in iter_list(guard))
    return value is not guard


def _primitive(function):
    def call(m, args, node) -> None:
        m.value = function(*args)
        m.mv = None
    return call


# name -> (machine primitive, lowest and highest argument count)
TERM_FUNCTIONS = {
    "SFI-IMPL:%WALK": (_primitive(walk), 2, 2),
    "SFI-IMPL:%INSTANTIATE": (_primitive(instantiate), 2, 2),
    "SFI-IMPL:%TERM-VARIABLES": (_primitive(term_variables), 2, 2),
    "SFI-IMPL:%RENAMING-FOR": (_primitive(renaming_for), 1, 1),
    "SFI-IMPL:%RENAMED": (_primitive(renamed), 2, 2),
    "SFI-IMPL:%UNIFY": (_primitive(unify), 3, 3),
    "SFI-IMPL:%RULES-OF-TYPE": (_primitive(rules_of_type), 3, 3),
}
