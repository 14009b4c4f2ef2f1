"""Primitives of the definition forms that primitives.py does not have (DEFTYPE, global symbol
macros: language.py); importing this module also registers those of the
modules it names."""

from __future__ import annotations

from cram_sfi.machine import clos_protocol, language, setf, structures  # noqa: F401
from cram_sfi.machine.primitives import primitive


@primitive("SFI-IMPL:%DEFTYPE", 2, 2)
def define_type(m, args, node) -> None:
    """(%deftype 'name expander)"""
    name, expander = args
    m.image.type_expanders[name] = expander
    m.image.type_expansions.clear()
    m.deliver(name)
