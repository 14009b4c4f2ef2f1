"""The expander's standard macros: Common Lisp's macros as transformers into the core language."""

from .errors import MacroSyntaxError
from .standard_macros import IMPL_FUNCTIONS, STANDARD_MACROS, MacroEnvironment

__all__ = ["IMPL_FUNCTIONS", "STANDARD_MACROS", "MacroEnvironment", "MacroSyntaxError"]
