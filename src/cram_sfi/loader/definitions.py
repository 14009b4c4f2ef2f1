"""Top-level definitions, recognised by the operator's symbol name whatever its package.

CRAM's packages are usually not loaded, so `cpl:def-cram-function`, `cpl-impl:def-cram-function`
and a plain `def-cram-function` read in a package that uses cpl are all the same definer here.

Details by kind (besides `form` and `package`, which every definition has):
- plan: lambda_list, docstring, top_level (True for def-top-level-cram-function)
- function, macro, generic: lambda_list, docstring (setf: True for `(setf name)` functions)
- method: qualifiers, lambda_list
- condition, class: parents, slots (names)
- variable: definer (DEFVAR or DEFPARAMETER); constant: nothing more
- fact-group: predicates, rules (a list of (head, span) for every `<-` rule)
"""

from __future__ import annotations

from collections.abc import Callable

from cram_sfi.diagnostics import InputError, error
from cram_sfi.lisp.data import NIL, Cons, Package, Span, Symbol, is_list, list_items
from cram_sfi.loader.model import Definition
from cram_sfi.loader.packages import elements_with_spans
from cram_sfi.reader.packages import operator_name


class _Malformed(Exception):
    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def definition_of(form: object, span: Span, file: str, package: Package) -> Definition:
    """What the top-level `form` defines (kind `other` when it is no known definition)."""
    operator = operator_name(form)
    recogniser = _DEFINERS.get(operator) if operator is not None else None
    base = {"form": form, "package": package}
    if recogniser is None:
        name = form.car if isinstance(form, Cons) and isinstance(form.car, Symbol) else NIL
        return Definition("other", name, span, file, base)
    kind, parse = recogniser
    try:
        name, details = parse(elements_with_spans(form, span)[1:], operator)
    except _Malformed as problem:
        raise InputError(error("malformed-definition",
                               f"({operator.lower()} ...): {problem.message}", span)) from None
    return Definition(kind, name, span, file, base | details)


Elements = list[tuple[object, Span]]


def _function_like(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (defun name lambda-list [docstring] body...), likewise defmacro, defgeneric, ...
    name, setf = _function_name(elements)
    lambda_list = _lambda_list(elements, 1)
    body = [element for element, _span in elements[2:]]
    details = {"lambda_list": lambda_list, "docstring": _docstring(body)}
    if setf:
        details["setf"] = True
    return name, details


def _plan(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    name, details = _function_like(elements, operator)
    return name, details | {"top_level": operator == "DEF-TOP-LEVEL-CRAM-FUNCTION"}


def _method(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (defmethod name qualifier... specialized-lambda-list body...)
    name, setf = _function_name(elements)
    rest = [element for element, _span in elements[1:]]
    qualifiers = []
    while rest and not is_list(rest[0]):
        qualifiers.append(rest.pop(0))
    if not rest:
        raise _Malformed("expected a specialized lambda list after the name and qualifiers")
    details = {"qualifiers": qualifiers, "lambda_list": rest[0]}
    if setf:
        details["setf"] = True
    return name, details


def _class_like(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (define-condition name (parent...) (slot...) option...), likewise defclass
    name = _symbol_name(elements)
    parents = _list_at(elements, 1, "a list of parent classes")
    if not all(isinstance(parent, Symbol) for parent in parents):
        raise _Malformed("parent classes must be symbols")
    slots = _list_at(elements, 2, "a list of slots") if len(elements) > 2 else []
    slot_names = [slot.car if isinstance(slot, Cons) else slot for slot in slots]
    return name, {"parents": parents, "slots": slot_names}


def _variable(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (defvar name [value [docstring]]), (defparameter name value [docstring])
    return _symbol_name(elements), {"definer": operator}


def _constant(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (defconstant name value [docstring])
    return _symbol_name(elements), {}


def _fact_group(elements: Elements, operator: str) -> tuple[Symbol, dict]:
    # (def-fact-group name (predicate...) (<- head goal...)...)
    name = _symbol_name(elements)
    predicates = _list_at(elements, 1, "a list of predicate names") if len(elements) > 1 else []
    rules = []
    for rule, rule_span in elements[2:]:
        if operator_name(rule) == "<-":
            heads = list_items(rule.cdr)
            if not heads:
                raise _Malformed("a (<- head goal...) rule needs a head")
            rules.append((heads[0], rule_span))
    return name, {"predicates": predicates, "rules": rules}


def _symbol_name(elements: Elements) -> Symbol:
    if not elements or not isinstance(elements[0][0], Symbol):
        raise _Malformed("expected a symbol naming what is defined")
    return elements[0][0]


def _function_name(elements: Elements) -> tuple[Symbol, bool]:
    """The function name: a symbol, or `(setf symbol)` (then the flag is True)."""
    if elements and operator_name(elements[0][0]) == "SETF":
        parts = list_items(elements[0][0])
        if len(parts) == 2 and isinstance(parts[1], Symbol):
            return parts[1], True
    return _symbol_name(elements), False


def _lambda_list(elements: Elements, index: int) -> object:
    if len(elements) <= index or not is_list(elements[index][0]):
        raise _Malformed("expected a lambda list (a list of parameters) after the name")
    return elements[index][0]


def _list_at(elements: Elements, index: int, expected: str) -> list[object]:
    if len(elements) <= index or not is_list(elements[index][0]):
        raise _Malformed(f"expected {expected} after the name")
    return list_items(elements[index][0])


def _docstring(body: list[object]) -> str | None:
    """The documentation string: a string before the last body form, among the declarations."""
    for index, form in enumerate(body):
        if isinstance(form, str):
            return form if index < len(body) - 1 else None
        if operator_name(form) != "DECLARE":
            return None
    return None


_Parser = Callable[[Elements, str], tuple[Symbol, dict]]
_DEFINERS: dict[str, tuple[str, _Parser]] = {
    "DEFUN": ("function", _function_like),
    "DEFMACRO": ("macro", _function_like),
    "DEF-CRAM-FUNCTION": ("plan", _plan),
    "DEF-TOP-LEVEL-CRAM-FUNCTION": ("plan", _plan),
    "DEFGENERIC": ("generic", _function_like),
    "DEFMETHOD": ("method", _method),
    "DEFINE-CONDITION": ("condition", _class_like),
    "DEFCLASS": ("class", _class_like),
    "DEFVAR": ("variable", _variable),
    "DEFPARAMETER": ("variable", _variable),
    "DEFCONSTANT": ("constant", _constant),
    "DEF-FACT-GROUP": ("fact-group", _fact_group),
}
