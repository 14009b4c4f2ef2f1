"""The standard Common Lisp macros, as form-to-form transformers over the core language.

`STANDARD_MACROS` maps each macro's symbol (in COMMON-LISP; the backquote markers are SFI-IMPL
symbols) to a transformer `(form, env) -> expansion`. An expansion contains core special forms,
function calls and further macro forms, which the machine expands again until only core is left.
A malformed use raises `MacroSyntaxError`.

The SFI-IMPL functions expansions call (the machine implements them) are `IMPL_FUNCTIONS`;
`places` documents the functional places and what each helper does.
"""

from __future__ import annotations

from cram_sfi.lisp.data import Symbol

# Importing the macro modules registers their transformers in MACROS.
from . import backquote, conditions, control, iteration, loop, objects, places  # noqa: F401
from .errors import MacroSyntaxError
from .forms import IMPL
from .syntax import MACROS, MacroEnvironment, Transformer

STANDARD_MACROS: dict[Symbol, Transformer] = MACROS

IMPL_FUNCTIONS: tuple[Symbol, ...] = tuple(IMPL.values())

__all__ = ["IMPL_FUNCTIONS", "STANDARD_MACROS", "MacroEnvironment", "MacroSyntaxError",
           "Transformer"]
