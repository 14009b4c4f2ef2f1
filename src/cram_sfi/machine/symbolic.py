"""Builtins applied to symbolic values: arithmetic and comparisons build z3 terms.

A builtin that only stores or prints its arguments (cons, list, format, ...) runs as usual on
symbolic values; one with a symbolic version below builds a term; any other builtin reached with
a symbolic argument stops the path as incomplete, naming the builtin.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import reduce

import z3

from cram_sfi.lisp.data import NIL, Char, Cons, Symbol, T, cl_symbol
from cram_sfi.machine.builtins.predicates import ATOMIC_TYPES, NUMBER_TYPES
from cram_sfi.machine.builtins.registry import Builtin, LispError, Values
from cram_sfi.machine.shapes import NeedsShape, needed_shape
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import TRUTHY, Atom, Sym, is_opaque, literal, type_predicate

# Builtins that never look inside their arguments.
STRUCTURAL = frozenset({
    "CONS", "LIST", "LIST*", "VECTOR", "IDENTITY", "FORMAT", "PRINC-TO-STRING",
    "PRIN1-TO-STRING", "WRITE-TO-STRING", "PRINT", "PRINC", "PRIN1", "ACONS", "VALUES",
    "SFI-IMPL:PUTHASH", "SFI-IMPL:LOG-MESSAGE",
})

# Builtins that take symbolic values themselves (a key of unknown value; a table of unknown
# shape asks for one: machine/builtins/hash_tables.py).
HANDLES_SYMBOLIC = frozenset({
    "GETHASH", "REMHASH", "CLRHASH", "HASH-TABLE-COUNT", "HASH-TABLE-SIZE", "HASH-TABLE-TEST",
    "SFI-IMPL:HASH-TABLE-PAIRS",
})

# Builtins that store one argument (by position) without looking at it: a symbolic value there
# is stored as it is.
STORED_ARGUMENT = {
    "SFI-IMPL:WITH-CAR": 1, "SFI-IMPL:WITH-CDR": 1, "SFI-IMPL:WITH-NTH": 1,
    "SFI-IMPL:WITH-NTHCDR": 1, "SFI-IMPL:WITH-GETF": 1, "SFI-IMPL:WITH-ELT": 1,
    "SFI-IMPL:WITH-AREF": 1, "SFI-IMPL:WITH-ROW-MAJOR-AREF": 1, "VECTOR-PUSH": 0,
    "VECTOR-PUSH-EXTEND": 0, "FILL": 1,
}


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
    if name in STRUCTURAL or name in HANDLES_SYMBOLIC or _only_stored_symbolic(name, args):
        _deliver(m, builtin.function(m, *args) if builtin.context else builtin.function(*args))
        return
    if name in _DECIDED_FOR_DESIGNATORS:
        decided = _decided_for_designator(m, builtin, args)
        if decided is not None:
            m.value = decided
            m.mv = None
            return
    implementation = SYMBOLIC.get(name)
    if implementation is None and name in BOUNDED_RESULTS:
        _bounded_result(m, name, args)
        return
    if implementation is None:
        _ask_for_shapes(name, args)
        raise IncompletePath(f"a symbolic value reached {name}, which only takes concrete "
                             "values")
    _deliver(m, implementation(*args))


def _deliver(m, result: object) -> None:
    if type(result) is Values:
        m.value, m.mv = result.items[0], result.items
    else:
        m.value, m.mv = result, None


_PI = Fraction(math.pi)
_ABOVE_PI = Fraction(3141593, 1000000)  # bounds hold for every double the function returns
BOUNDED_RESULTS = {  # function -> (lowest, highest) of its real results (None: no bound)
    "ATAN": (-_ABOVE_PI, _ABOVE_PI), "ASIN": (-_ABOVE_PI / 2, _ABOVE_PI / 2),
    "ACOS": (0, _ABOVE_PI), "SIN": (-1, 1), "COS": (-1, 1), "TAN": (None, None),
    "SQRT": (0, None), "EXP": (0, None), "LOG": (None, None), "EXPT": (None, None),
    "SINH": (None, None), "COSH": (1, None), "TANH": (-1, 1), "ASINH": (None, None),
    "ACOSH": (0, None), "ATANH": (None, None), "CIS": None, "PHASE": (-_ABOVE_PI, _ABOVE_PI),
}
del BOUNDED_RESULTS["CIS"]  # complex results: no real stands for them


def _bounded_result(m, name: str, args: tuple) -> None:
    """A function with no exact z3 form, of symbolic numbers: a fresh real within the bounds
    that hold for the function (atan in [-pi, pi], sqrt non-negative, ...). Each argument
    must be a number (a value of unknown shape becomes one)."""
    for arg in args:
        _numeric(arg)
    result = m.fresh("real", name.lower())
    low, high = BOUNDED_RESULTS[name]
    for bound, compare in ((low, ">="), (high, "<=")):
        if bound is not None:
            m.path = m.path.add(_comparison(compare)(result, bound))
    m.value, m.mv = result, None


def _ask_for_shapes(name: str, args: tuple) -> None:
    """A value of unknown shape passed where the function needs a list, a number, ... takes
    that shape (the function then runs on it)."""
    for position, arg in enumerate(args):
        if is_opaque(arg):
            shape_class = needed_shape(name, position)
            if shape_class is not None:
                raise NeedsShape(arg, shape_class, name)


def _only_stored_symbolic(name: str, args: tuple) -> bool:
    stored = STORED_ARGUMENT.get(name)
    return stored is not None and all(type(arg) is not Sym
                                      for index, arg in enumerate(args) if index != stored)


def _decided_for_designator(m, builtin: Builtin, args: tuple) -> object | None:
    """A type test of an opaque value the path assumed to be a designator is decided (it is
    a designator: a non-NIL atom of no other built-in type); so is its `eq` with any concrete
    object (a designator object is never the one it stands for: plans only ever hold the
    value itself). None: not so."""
    from cram_sfi.model.assumed_designators import known_designator

    if builtin.symbol_name in ("EQ", "EQL", "EQUAL"):
        if len(args) == 2:
            for value, other in (args, args[::-1]):
                if type(other) is not Sym and known_designator(m.heap, value):
                    return NIL
        return None
    designator = known_designator(m.heap, args[0]) if len(args) == 1 else None
    if designator is None:
        return None
    return builtin.function(m, designator) if builtin.context else builtin.function(designator)


def _numeric(value: object) -> tuple[z3.ExprRef, frozenset[str], str]:
    """(term, variables, sort) of a number, concrete or symbolic."""
    if type(value) is Sym:
        if is_opaque(value):
            raise NeedsShape(value, "NUMBER")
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
    if left.sort == "object":
        return object_equals(left, right)
    raise IncompletePath("comparing a symbolic value with a concrete object")


def object_equals(value: Sym, concrete: object) -> object:
    """'The opaque value is (eql to) this concrete value': a choice the path records."""
    key = _literal_key(concrete)
    if key is None:
        raise IncompletePath("comparing a symbolic value with a list or other structure")
    term = value.term == literal(key, concrete)
    variable = next(iter(value.variables)) if len(value.variables) == 1 else None
    atom = Atom("==", variable, ("literal", key)) if variable and value.literal else None
    return Sym(term, "bool", value.variables, atom=atom)


def _literal_key(value: object) -> tuple | None:
    """How a concrete atom is identified as a literal (None: not an atom)."""
    if isinstance(value, Symbol):
        return ("symbol", id(value))
    if isinstance(value, bool) or not isinstance(value, int | float | Fraction | str | Char):
        return None
    return (type(value).__name__, value.code if isinstance(value, Char) else value)


def _object_type_test(name: str, concrete_test, number_answer: bool, boolean_answer):
    """A type predicate: a fresh choice for an opaque object, the answer for other sorts."""
    def apply(value: object) -> object:
        if type(value) is not Sym:
            return T if concrete_test(value) else NIL
        if value.sort in ("int", "real"):
            return T if number_answer else NIL
        if value.sort == "bool":
            return boolean_answer(value)
        predicate = type_predicate(name, concrete_test)
        return Sym(predicate(value.term), "bool", value.variables)
    return apply


def _type_tests() -> dict:
    import cram_sfi.machine.builtins  # noqa: F401  (registers the concrete predicates)
    from cram_sfi.machine.builtins.registry import BUILTINS

    def concrete(builtin_name: str):
        function = BUILTINS[builtin_name].function
        return lambda value: function(value) is not NIL

    def nil_or_t(answer_when_t: bool, answer_when_nil: bool):
        def decide(value: Sym) -> object:
            if answer_when_t == answer_when_nil:
                return T if answer_when_t else NIL
            condition = value.term if answer_when_t else z3.Not(value.term)
            return Sym(condition, "bool", value.variables)
        return decide

    specs = {  # name: (answer for numbers, answer for T, answer for NIL)
        "SYMBOLP": (False, True, True), "KEYWORDP": (False, False, False),
        "CONSP": (False, False, False), "LISTP": (False, False, True),
        "ATOM": (True, True, True), "STRINGP": (False, False, False),
        "CHARACTERP": (False, False, False), "FUNCTIONP": (False, False, False),
        "HASH-TABLE-P": (False, False, False), "VECTORP": (False, False, False),
    }
    tests = {name: _object_type_test(name, concrete(name), numbers, nil_or_t(when_t, when_nil))
             for name, (numbers, when_t, when_nil) in specs.items() if name in BUILTINS}
    for name, sorts in (("NUMBERP", ("int", "real")), ("REALP", ("int", "real")),
                        ("INTEGERP", ("int",)), ("FLOATP", ("real",))):
        tests[name] = _number_type_test(name, concrete(name), sorts)
    return tests


def _number_type_test(name: str, concrete_test, sorts: tuple[str, ...]):
    """A numeric type predicate: decided by the sort of a symbolic number (a real stands for
    a float), a fresh choice for an opaque object (it may be a number)."""
    of_object = _object_type_test(name, concrete_test, False, lambda value: NIL)

    def apply(value: object) -> object:
        if type(value) is Sym and value.sort in ("int", "real"):
            return T if value.sort in sorts else NIL
        return of_object(value)
    return apply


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


def _divide(number: object, *divisors: object) -> Sym:
    """(/ x d...) by concrete non-zero numbers: a symbolic real (whether it is an integer, a
    ratio or a float is not tracked, as for any symbolic real)."""
    if not divisors:
        raise IncompletePath("/ of a symbolic value alone (its reciprocal)")
    term, variables, _ = _numeric(number)
    for divisor in divisors:
        if type(divisor) is Sym:
            raise IncompletePath("/ by a symbolic value")
        _numeric(divisor)  # a number
        if divisor == 0:
            raise LispError("DIVISION-BY-ZERO", "arithmetic error DIVISION-BY-ZERO signalled "
                                                "by /")
        term = z3.ToReal(term) / z3.RealVal(Fraction(divisor)) if term.is_int() \
            else term / z3.RealVal(Fraction(divisor))
    return Sym(z3.simplify(term), "real", variables)


def _float(number: object, prototype: object = None) -> Sym:
    """The same symbolic number, as a real (its float format is not tracked)."""
    term, variables, _ = _numeric(number)
    return Sym(z3.ToReal(term) if term.is_int() else term, "real", variables)


def _symbolic_integer(value: object, function_name: str) -> tuple[z3.ExprRef, frozenset[str]]:
    term, variables, sort = _numeric(value)
    if sort != "int":
        raise IncompletePath(f"{function_name} of a symbolic real")
    return term, variables


def _concrete_index(value: object, function_name: str) -> int:
    if type(value) is Sym:
        raise IncompletePath(f"{function_name} with a symbolic shift, position or size")
    if type(value) is not int:
        raise LispError("TYPE-ERROR", f"{function_name}: not an integer", DATUM=value)
    return value


def _ash(integer: object, count: object) -> Sym:
    """x * 2^k, or x div 2^-k (z3's div rounds down for a positive divisor, as ASH does)."""
    term, variables = _symbolic_integer(integer, "ASH")
    shift = _concrete_index(count, "ASH")
    return Sym(term * (1 << shift) if shift >= 0 else term / (1 << -shift), "int", variables)


def _byte(bytespec: object, function_name: str) -> tuple[int, int]:
    if type(bytespec) is Sym or not isinstance(bytespec, Cons):
        raise IncompletePath(f"{function_name} of a byte specifier that is not concrete")
    return _concrete_index(bytespec.car, function_name), \
        _concrete_index(bytespec.cdr, function_name)


def _ldb(bytespec: object, integer: object) -> Sym:
    """(x div 2^position) mod 2^size: z3's mod is never negative, as LDB of a negative x."""
    size, position = _byte(bytespec, "LDB")
    term, variables = _symbolic_integer(integer, "LDB")
    return Sym((term / (1 << position)) % (1 << size), "int", variables)


def _ldb_test(bytespec: object, integer: object) -> Sym:
    field = _ldb(bytespec, integer)
    return Sym(field.term != 0, "bool", field.variables)


def _mask_field_term(term: z3.ExprRef, size: int, position: int) -> z3.ExprRef:
    """The bits of the byte in place: x mod 2^(size+position) - x mod 2^position."""
    return term % (1 << (size + position)) - term % (1 << position)


def _mask_field(bytespec: object, integer: object) -> Sym:
    size, position = _byte(bytespec, "MASK-FIELD")
    term, variables = _symbolic_integer(integer, "MASK-FIELD")
    return Sym(_mask_field_term(term, size, position), "int", variables)


def _dpb(newbyte: object, bytespec: object, integer: object) -> Sym:
    """x with its byte replaced: x - (mask-field x) + (new mod 2^size) 2^position."""
    size, position = _byte(bytespec, "DPB")
    (term, variables), (new, new_variables) = (_symbolic_integer(value, "DPB")
                                               for value in (integer, newbyte))
    return Sym(term - _mask_field_term(term, size, position)
               + (new % (1 << size)) * (1 << position), "int", variables | new_variables)


def _lognot(integer: object) -> Sym:
    term, variables = _symbolic_integer(integer, "LOGNOT")
    return Sym(-term - 1, "int", variables)


def _logbitp(index: object, integer: object) -> Sym:
    term, variables = _symbolic_integer(integer, "LOGBITP")
    bit = _concrete_index(index, "LOGBITP")
    return Sym((term / (1 << bit)) % 2 == 1, "bool", variables)


def _logand(*integers: object) -> Sym:
    """Of one symbolic integer and low-bit masks 2^k - 1 only: x mod 2^k."""
    symbolic = [value for value in integers if type(value) is Sym]
    masks = [_concrete_index(value, "LOGAND") for value in integers if type(value) is not Sym]
    mask = reduce(lambda a, b: a & b, masks, -1)
    if len(symbolic) != 1 or mask < 0 or mask & (mask + 1):
        raise IncompletePath("LOGAND of symbolic integers other than with a mask of low bits")
    term, variables = _symbolic_integer(symbolic[0], "LOGAND")
    return Sym(term % (mask + 1), "int", variables)


def _parity(remainder: int, function_name: str):
    def apply(integer: object) -> Sym:
        term, variables = _symbolic_integer(integer, function_name)
        return Sym(term % 2 == remainder, "bool", variables)
    return apply


def _positive_divisor(number: object, divisor: object, function_name: str
                      ) -> tuple[z3.ExprRef, frozenset[str], int]:
    if type(divisor) is Sym or type(divisor) is not int or divisor <= 0:
        raise IncompletePath(f"{function_name} of a symbolic value other than an integer by a "
                             "positive integer")
    term, variables = _symbolic_integer(number, function_name)
    return term, variables, divisor


def _mod(number: object, divisor: object) -> Sym:
    """Of a symbolic integer by a positive integer (z3's mod is then MOD)."""
    term, variables, divisor = _positive_divisor(number, divisor, "MOD")
    return Sym(term % divisor, "int", variables)


def _floor(number: object, divisor: object = 1) -> Values:
    """Quotient and remainder: z3's div and mod round down for a positive divisor."""
    term, variables, divisor = _positive_divisor(number, divisor, "FLOOR")
    return Values((Sym(term / divisor, "int", variables), Sym(term % divisor, "int", variables)))


def _ceiling(number: object, divisor: object = 1) -> Values:
    term, variables, divisor = _positive_divisor(number, divisor, "CEILING")
    quotient = -((-term) / divisor)
    return Values((Sym(quotient, "int", variables),
                   Sym(term - quotient * divisor, "int", variables)))


def _truncate(number: object, divisor: object = 1) -> Values:
    term, variables, divisor = _positive_divisor(number, divisor, "TRUNCATE")
    quotient = z3.If(term >= 0, term / divisor, -((-term) / divisor))
    return Values((Sym(quotient, "int", variables),
                   Sym(term - quotient * divisor, "int", variables)))


def _rem(number: object, divisor: object) -> Sym:
    return _truncate(number, divisor).items[1]


_STAR = cl_symbol("*")
_ANY_NUMBER = frozenset({"NUMBER", "REAL", "ATOM", "T"})
_NOT_INTEGERS = frozenset({"FLOAT", "SINGLE-FLOAT", "DOUBLE-FLOAT", "SHORT-FLOAT", "LONG-FLOAT",
                           "RATIO", "COMPLEX"})
_FIXNUM_RANGE = (-(1 << 62), (1 << 62) - 1)


def numeric_type_condition(value: Sym, spec: object) -> object | None:
    """TYPEP of a symbolic integer or real and a number type: T, NIL or a symbolic boolean
    (`(integer 0 10)` is 0 <= x <= 10); None when `spec` names no number type."""
    head, arguments = _type_parts(spec)
    if head in _ANY_NUMBER and not arguments:
        return T
    if head in ("OR", "AND", "NOT"):
        return _combined_type_condition(value, head, arguments)
    if not arguments and head in ATOMIC_TYPES and head not in NUMBER_TYPES:
        return NIL  # LIST, SYMBOL, STRING, ...: no number is one
    if value.sort == "int":
        return _integer_type_condition(value, head, arguments)
    if head == "REAL":
        return _within(value, *_bounds(arguments))
    if head in _NUMBER_TYPES:
        raise IncompletePath(f"a type test ({head}) of a symbolic real here")
    return None


def _combined_type_condition(value: Sym, head: str, specs: list[object]) -> object | None:
    """(or ...), (and ...), (not ...) of number types; None if a part is no number type."""
    parts = [numeric_type_condition(value, spec) for spec in specs]
    if None in parts:
        return None
    if head == "NOT":
        return (NIL if parts[0] is T else T) if type(parts[0]) is not Sym else _not(parts[0])
    decided, short_circuit = (NIL, T) if head == "OR" else (T, NIL)
    symbolic = [part for part in parts if type(part) is Sym]
    if short_circuit in parts:
        return short_circuit
    if not symbolic:
        return decided
    terms = [part.term for part in symbolic]
    term = z3.Or(*terms) if head == "OR" else z3.And(*terms)
    return Sym(term, "bool", frozenset().union(*(part.variables for part in symbolic)))


def _type_parts(spec: object) -> tuple[str | None, list[object]]:
    """The name of a COMMON-LISP type specifier's head and its arguments (`*` as None)."""
    from cram_sfi.lisp.data import COMMON_LISP, iter_list

    head, arguments = (spec.car, list(iter_list(spec.cdr))) if isinstance(spec, Cons) \
        else (spec, [])
    if not isinstance(head, Symbol) or head.package is not COMMON_LISP:
        return None, []
    return head.name, [None if argument is _STAR else argument for argument in arguments]


def _integer_type_condition(value: Sym, head: str | None, arguments: list[object]) -> object:
    if head in ("INTEGER", "RATIONAL", "REAL"):
        return _within(value, *_bounds(arguments))
    size = arguments[0] if arguments else None
    if head in ("SIGNED-BYTE", "UNSIGNED-BYTE", "MOD") and isinstance(size, int):
        return _within(value, *{"MOD": (0, size - 1), "UNSIGNED-BYTE": (0, (1 << size) - 1),
                                "SIGNED-BYTE": (-(1 << (size - 1)),
                                                (1 << (size - 1)) - 1)}[head])
    ranges = {"SIGNED-BYTE": (None, None), "UNSIGNED-BYTE": (0, None), "BIT": (0, 1),
              "FIXNUM": _FIXNUM_RANGE}
    if head in ranges:
        return _within(value, *ranges[head])
    if head == "BIGNUM":
        return _not(_within(value, *_FIXNUM_RANGE))
    if head in _NOT_INTEGERS:
        return NIL
    return None


_NUMBER_TYPES = frozenset({"INTEGER", "RATIONAL", "MOD", "SIGNED-BYTE", "UNSIGNED-BYTE", "BIT",
                           "FIXNUM", "BIGNUM", *_NOT_INTEGERS})


def _bounds(arguments: list[object]) -> tuple[object, object]:
    """(low, high) of a range type: None for none, a number, or (number) for an open bound."""
    low, high = (arguments + [None, None])[:2]
    return low, high


def _within(value: Sym, low: object, high: object) -> object:
    clauses = []
    for bound, inclusive, exclusive in ((low, ">=", ">"), (high, "<=", "<")):
        if bound is None:
            continue
        if isinstance(bound, Cons):
            clauses.append(_comparison(exclusive)(value, bound.car))
        else:
            clauses.append(_comparison(inclusive)(value, bound))
    if not clauses:
        return T
    if len(clauses) == 1:
        return clauses[0]
    return Sym(z3.And(*(clause.term for clause in clauses)), "bool", value.variables)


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
    "/": _divide,
    "FLOAT": _float,
    "ASH": _ash,
    "LDB": _ldb,
    "LDB-TEST": _ldb_test,
    "MASK-FIELD": _mask_field,
    "DPB": _dpb,
    "LOGNOT": _lognot,
    "LOGBITP": _logbitp,
    "LOGAND": _logand,
    "EVENP": _parity(0, "EVENP"),
    "ODDP": _parity(1, "ODDP"),
    "MOD": _mod,
    "FLOOR": _floor,
    "CEILING": _ceiling,
    "TRUNCATE": _truncate,
    "REM": _rem,
}

_TYPE_TESTS = _type_tests()
SYMBOLIC.update(_TYPE_TESTS)
_DECIDED_FOR_DESIGNATORS = frozenset({*_TYPE_TESTS, "EQ", "EQL", "EQUAL", "NOT", "NULL"})

