"""Feature expressions of `#+` and `#-`: a feature name, or (and ...), (or ...), (not x)."""

from __future__ import annotations

from cram_sfi.lisp.data import Cons, Symbol, list_items

DEFAULT_FEATURES: frozenset[str] = frozenset({"COMMON-LISP", "SBCL", "ROS"})


class FeatureError(Exception):
    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def feature_name(text: str) -> str:
    """A feature as the user writes it (`ros`, `:ros`) as it is stored (`ROS`)."""
    return text.removeprefix(":").upper()


def feature_matches(expression: object, features: frozenset[str]) -> bool:
    """Whether `expression` (read in the KEYWORD package) holds for `features`."""
    if isinstance(expression, Symbol):
        return expression.is_keyword and expression.name in features
    if isinstance(expression, Cons):
        return _compound_matches(expression, features)
    raise FeatureError("invalid feature expression: expected a feature name or "
                       "(and ...), (or ...), (not ...)")


def _compound_matches(expression: Cons, features: frozenset[str]) -> bool:
    operator = expression.car
    operands = list_items(expression.cdr)
    name = operator.name if isinstance(operator, Symbol) and operator.is_keyword else None
    if name == "AND":
        return all(feature_matches(operand, features) for operand in operands)
    if name == "OR":
        return any(feature_matches(operand, features) for operand in operands)
    if name == "NOT":
        if len(operands) != 1:
            raise FeatureError(f"(not ...) in a feature expression takes one feature, "
                               f"found {len(operands)}")
        return not feature_matches(operands[0], features)
    raise FeatureError("unknown operator in feature expression: expected and, or or not")
