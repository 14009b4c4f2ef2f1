"""WITH-SLOTS and WITH-ACCESSORS: symbol macros over an instance evaluated once."""

from __future__ import annotations

from cram_sfi.lisp.data import Cons, Symbol

from .forms import call, form, let, quoted
from .syntax import (
    MacroEnvironment,
    arguments,
    expect,
    is_variable,
    macro,
    proper_items,
    split_declarations,
)


def _slot_entries(whole: Cons, entries: object, accessors: bool) -> list[tuple[Symbol, object]]:
    """(variable, slot name or accessor) for each entry; WITH-SLOTS also takes a bare name."""
    result = []
    for entry in proper_items(entries, whole):
        if is_variable(entry) and not accessors:
            result.append((entry, entry))
            continue
        expect(isinstance(entry, Cons), whole)
        items = proper_items(entry, whole)
        expect(len(items) == 2 and is_variable(items[0]) and isinstance(items[1], Symbol), entry)
        result.append((items[0], items[1]))
    return result


def _with_instance(whole: Cons, env: MacroEnvironment, accessors: bool) -> object:
    entries, instance_form, *body = arguments(whole, 2)
    instance = env.gensym("INSTANCE")
    expansions = []
    for variable, name in _slot_entries(whole, entries, accessors):
        access = (form(whole, name, instance) if accessors
                  else call(whole, "SLOT-VALUE", instance, quoted(whole, name)))
        expansions.append(form(whole, variable, access))
    declarations, forms = split_declarations(body)
    macrolet = call(whole, "SYMBOL-MACROLET", form(whole, *expansions), *declarations, *forms)
    return let(whole, "LET", [(instance, instance_form)], [macrolet])


@macro("WITH-SLOTS")
def with_slots(whole: Cons, env: MacroEnvironment) -> object:
    """(with-slots (slot | (variable slot)...) instance-form declaration... form...)

    Each variable is a symbol macro for (slot-value instance 'slot); the instance is evaluated once.
    """
    return _with_instance(whole, env, accessors=False)


@macro("WITH-ACCESSORS")
def with_accessors(whole: Cons, env: MacroEnvironment) -> object:
    """(with-accessors ((variable accessor)...) instance-form declaration... form...)

    Each variable is a symbol macro for (accessor instance); the instance is evaluated once.
    """
    return _with_instance(whole, env, accessors=True)
