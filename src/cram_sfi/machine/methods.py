"""defgeneric and defmethod as forms over the CLOS primitives (see clos.py).

A method function takes the arguments (a list) and the next method (a function of a list of
arguments, or NIL); `call-next-method` and `next-method-p` are local functions of its body:

    (lambda (args next)
      (flet ((call-next-method (&rest new) (sfi-impl::call-next next (or new args)))
             (next-method-p () (if next t nil)))
        (apply (lambda plain-lambda-list (block name body...)) args)))
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, impl_symbol, keyword, lisp_list

LAMBDA, FLET, APPLY, BLOCK, IF, OR, QUOTE, LIST, PROGN, DECLARE, IGNORABLE, FUNCTION = (
    cl_symbol(name) for name in ("LAMBDA", "FLET", "APPLY", "BLOCK", "IF", "OR", "QUOTE",
                                 "LIST", "PROGN", "DECLARE", "IGNORABLE", "FUNCTION"))
LET = cl_symbol("LET")
KEY, ALLOW_OTHER_KEYS, AUX = (cl_symbol(k) for k in ("&KEY", "&ALLOW-OTHER-KEYS", "&AUX"))
METHOD_COMBINATION, STANDARD = keyword("METHOD-COMBINATION"), cl_symbol("STANDARD")
CALL_NEXT_METHOD, NEXT_METHOD_P, EQL, REST = (
    cl_symbol(name) for name in ("CALL-NEXT-METHOD", "NEXT-METHOD-P", "EQL", "&REST"))
LAMBDA_KEYWORDS = {cl_symbol(k) for k in ("&OPTIONAL", "&REST", "&KEY", "&AUX", "&BODY",
                                          "&ALLOW-OTHER-KEYS")}


def expand_defgeneric(form: Cons) -> object:
    """(defgeneric name lambda-list option...) ->
    (let ((generic (%defgeneric 'name ['(combination option...)]))) methods... generic)"""
    from cram_sfi.machine.compiler import CompileError, _proper

    parts = _proper(form.cdr, form)
    if len(parts) < 2:
        raise CompileError("DEFGENERIC: expected (defgeneric name lambda-list option...)")
    name = parts[0]
    methods = [lisp_list([cl_symbol("DEFMETHOD"), name, *_proper(option.cdr, form)])
               for option in parts[2:]
               if isinstance(option, Cons) and isinstance(option.car, Symbol)
               and option.car.is_keyword and option.car.name == "METHOD"]
    combination = [lisp_list([QUOTE, option.cdr]) for option in parts[2:]
                   if isinstance(option, Cons) and option.car is METHOD_COMBINATION
                   and isinstance(option.cdr, Cons) and option.cdr.car is not STANDARD]
    define = lisp_list([impl_symbol("%DEFGENERIC"), lisp_list([QUOTE, name]), *combination[:1]])
    generic = impl_symbol("GENERIC")
    return lisp_list([LET, lisp_list([lisp_list([generic, define])]), *methods, generic])


def expand_defmethod(form: Cons, gensym) -> object:
    """(defmethod name qualifier... specialized-lambda-list body...)"""
    from cram_sfi.machine.compiler import CompileError, _proper, function_key

    parts = _proper(form.cdr, form)
    if len(parts) < 2:
        raise CompileError("DEFMETHOD: expected (defmethod name qualifier... lambda-list body...)")
    name, rest = parts[0], parts[1:]
    qualifiers = []
    while rest and isinstance(rest[0], Symbol) and rest[0] is not NIL:
        qualifiers.append(rest.pop(0))
    if not rest:
        raise CompileError(f"DEFMETHOD {_name(name)}: missing the lambda list")
    lambda_list, body = rest[0], rest[1:]
    plain, specializers = _split_specializers(_proper(lambda_list, form), form)
    key = function_key(name)
    block_name = key if isinstance(key, Symbol) else key[1]
    function = _method_lambda(plain, body, block_name, gensym)
    return lisp_list([impl_symbol("%DEFMETHOD"), lisp_list([QUOTE, name]),
                      lisp_list([QUOTE, lisp_list(qualifiers)]),
                      lisp_list([LIST, *specializers]), function,
                      lisp_list([QUOTE, lisp_list(plain)])])


def _split_specializers(items: list, form: Cons) -> tuple[list, list]:
    """The plain lambda list and the specializer forms of the required parameters."""
    from cram_sfi.machine.compiler import CompileError

    plain, specializers = [], []
    required = True
    for item in items:
        if item in LAMBDA_KEYWORDS:
            required = False
        if required and isinstance(item, Cons):
            variable, specializer = item.car, item.cdr.car if isinstance(item.cdr, Cons) else T
            if isinstance(specializer, Cons) and specializer.car is EQL:
                specializers.append(lisp_list([LIST, lisp_list([QUOTE, EQL]),
                                               specializer.cdr.car]))
            elif isinstance(specializer, Symbol):
                specializers.append(lisp_list([QUOTE, specializer]))
            else:
                raise CompileError(f"DEFMETHOD: bad specializer {specializer!r}")
            plain.append(variable)
        else:
            if required:
                specializers.append(lisp_list([QUOTE, T]))
            plain.append(item)
    return plain, specializers


def _method_lambda(plain: list, body: list, block_name: Symbol, gensym) -> Cons:
    from cram_sfi.machine.compiler import parse_body

    arguments, following = gensym("ARGS"), gensym("NEXT")
    rest_body, _ = parse_body(body, allow_docstring=True)
    declarations = body[:len(body) - len(rest_body)]
    declarations = [d for d in declarations if not isinstance(d, str)]
    required = [v for v in plain if isinstance(v, Symbol) and v not in LAMBDA_KEYWORDS]
    inner = lisp_list([LAMBDA, lisp_list(_accepting_other_keys(plain)),
                       lisp_list([DECLARE, lisp_list([IGNORABLE, *required[:1]])]),
                       *declarations, lisp_list([BLOCK, block_name, *rest_body])])
    new_arguments = gensym("NEW")
    local_functions = lisp_list([
        lisp_list([CALL_NEXT_METHOD, lisp_list([REST, new_arguments]),
                   lisp_list([impl_symbol("CALL-NEXT"), following,
                              lisp_list([OR, new_arguments, arguments])])]),
        lisp_list([NEXT_METHOD_P, NIL, lisp_list([IF, following, T, NIL])]),
    ])
    return lisp_list([FUNCTION, lisp_list([
        LAMBDA, lisp_list([arguments, following]),
        lisp_list([FLET, local_functions,
                   lisp_list([DECLARE, lisp_list([IGNORABLE,
                                                  lisp_list([FUNCTION, CALL_NEXT_METHOD]),
                                                  lisp_list([FUNCTION, NEXT_METHOD_P])])]),
                   lisp_list([APPLY, inner, arguments])])])])


def _accepting_other_keys(plain: list) -> list:
    """A method accepts the keywords of every applicable method (CLHS 7.6.5), so its own
    lambda list allows other keys (the generic function does not check them either)."""
    if KEY not in plain or ALLOW_OTHER_KEYS in plain:
        return plain
    position = plain.index(AUX) if AUX in plain else len(plain)
    return [*plain[:position], ALLOW_OTHER_KEYS, *plain[position:]]


def _name(name: object) -> str:
    return name.name if isinstance(name, Symbol) else str(name)
