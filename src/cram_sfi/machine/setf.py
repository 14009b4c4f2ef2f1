"""Places the program defines (DEFSETF, DEFINE-SETF-EXPANDER, typed structure accessors) and
GET-SETF-EXPANSION.

An expander is a function of (form env) returning the list of GET-SETF-EXPANSION's five
values (the Lisp macros in prelude/03-definitions.lisp make them); the compiler runs it when
SETF and friends analyse a place whose operator has one (places.py, `_user_place`).
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Symbol, iter_list, lisp_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.primitives import primitive


def setf_expansion(compiler, place: Cons, scope) -> object:
    """What the MacroEnvironment answers places.py (see syntax.MacroEnvironment)."""
    operator = place.car
    image = compiler.image
    if not (operator in image.place_aliases or operator in image.setf_expanders) \
            or compiler.lookup_operator(operator, scope) is not None:
        return None
    alias = image.place_aliases.get(operator)
    if alias is not None:
        template, variable = alias
        return _substitute(template, variable, place.cdr.car if isinstance(place.cdr, Cons)
                           else NIL)
    values = compiler.run_expander(image.setf_expanders[operator], place, scope)
    parts = list(iter_list(values))
    if len(parts) != 5:
        raise LispError("PROGRAM-ERROR", f"the setf expander of {operator.name} did not "
                        "return five values")
    temporaries, forms, stores = (list(iter_list(part)) for part in parts[:3])
    return temporaries, forms, stores, parts[3], parts[4]


def _substitute(template: object, variable: Symbol, replacement: object) -> object:
    if template is variable:
        return replacement
    if isinstance(template, Cons):
        return Cons(_substitute(template.car, variable, replacement),
                    _substitute(template.cdr, variable, replacement))
    return template


@primitive("SFI-IMPL:%DEFINE-SETF-EXPANDER", 2, 2)
def define_setf_expander(m, args, node) -> None:
    """(%define-setf-expander access-fn expander)"""
    name, expander = args
    m.image.setf_expanders[name] = expander
    m.image.place_aliases.pop(name, None)
    m.deliver(name)


@primitive("GET-SETF-EXPANSION", 1, 2)
def get_setf_expansion(m, args, node) -> None:
    """(get-setf-expansion place &optional environment): temporaries, their value forms, the
    store variables, the storing form and the accessing form."""
    from cram_sfi.expander.places import analyse_place
    from cram_sfi.machine.compiler import MacroEnvironment, Scope

    compiler = m.image.get_compiler()
    compiler.machine = m
    scope = args[1] if len(args) > 1 and isinstance(args[1], Scope) else None
    env = MacroEnvironment(compiler, scope)
    place = analyse_place(args[0], env)
    store = compiler.gensym("NEW")
    temporaries = lisp_list([variable for variable, _ in place.bindings])
    forms = lisp_list([value for _, value in place.bindings])
    items = (temporaries, forms, lisp_list([store]), place.write(args[0], store, env), place.read)
    m.value, m.mv = items[0], items
