"""What a program may ask about the language: SPECIAL-OPERATOR-P, MACRO-FUNCTION (for the
standard macros too, which are Python transformers here), FBOUNDP's view of them, COMPILE,
COMPILED-FUNCTION-P, FUNCTION-LAMBDA-EXPRESSION, compiler macros (defined, never applied:
an interpreter may ignore them), global symbol macros, DOCUMENTATION and DESCRIBE."""

from __future__ import annotations

from functools import partial

from cram_sfi.lisp.data import COMMON_LISP, NIL, Cons, Symbol, T, cl_symbol, impl_symbol, lisp_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.primitives import SETF_PRIMITIVES, primitive
from cram_sfi.machine.values import Closure, NativeFunction

SPECIAL_OPERATORS = frozenset(cl_symbol(name) for name in (
    "BLOCK", "CATCH", "EVAL-WHEN", "FLET", "FUNCTION", "GO", "IF", "LABELS", "LET", "LET*",
    "LOAD-TIME-VALUE", "LOCALLY", "MACROLET", "MULTIPLE-VALUE-CALL", "MULTIPLE-VALUE-PROG1",
    "PROGN", "PROGV", "QUOTE", "RETURN-FROM", "SETQ", "SYMBOL-MACROLET", "TAGBODY", "THE",
    "THROW", "UNWIND-PROTECT"))


def _deliver(m, value: object) -> None:
    m.value = value
    m.mv = None


@primitive("SPECIAL-OPERATOR-P", 1, 1)
def special_operator_p(m, args, node) -> None:
    """(special-operator-p symbol): true for the 25 special operators of CL, also where this
    machine implements one as a macro."""
    if not isinstance(args[0], Symbol):
        raise LispError("TYPE-ERROR", "not a symbol", DATUM=args[0],
                        EXPECTED_TYPE=cl_symbol("SYMBOL"))
    _deliver(m, T if args[0] in SPECIAL_OPERATORS else NIL)


def macro_function(image, name: object) -> object:
    """The macro function of `name` (a function of a form and an environment), or NIL: user
    macros, the standard macros (Python transformers, given a function object here) and the
    CL macros this machine's compiler implements directly (DEFUN, DEFSTRUCT...: their
    function wraps the form in a PROGN, which the compiler then compiles)."""
    user = image.macros.get(name)
    if user is not None:
        return user
    if not isinstance(name, Symbol) or name in SPECIAL_OPERATORS or \
            name.package is not COMMON_LISP:
        return NIL
    compiler = image.get_compiler()
    if name not in compiler.standard_macros and name not in compiler.special_forms:
        return NIL
    cached = image.standard_macro_functions.get(name)
    if cached is None:
        from cram_sfi.machine.machine import Primitive

        cached = NativeFunction(name, Primitive(name.name, partial(_expand_standard, name), 2, 2))
        image.standard_macro_functions[name] = cached
    return cached


def _expand_standard(name: Symbol, m, args, node) -> None:
    from cram_sfi.machine.compiler import MacroEnvironment, Scope

    form, env = args
    compiler = m.image.get_compiler()
    compiler.machine = m
    transformer = compiler.standard_macros.get(name)
    if transformer is None:
        _deliver(m, lisp_list([cl_symbol("PROGN"), form]))
        return
    scope = env if isinstance(env, Scope) else None
    from cram_sfi.expander.errors import MacroSyntaxError

    try:
        _deliver(m, transformer(form, MacroEnvironment(compiler, scope)))
    except MacroSyntaxError as error:
        raise LispError("PROGRAM-ERROR", str(error)) from None


def is_fbound(image, key: object) -> bool:
    """FBOUNDP: a function, a macro or a special operator."""
    return key in image.functions or key in image.macros or \
        (isinstance(key, Symbol) and (key in SPECIAL_OPERATORS
                                      or macro_function(image, key) is not NIL))


# -- compiling ------------------------------------------------------------------------------

@primitive("COMPILE", 1, 2)
def compile_(m, args, node) -> None:
    """(compile name [definition]): the function, and NIL NIL (no warnings, no failure). With
    a name, the definition (or the name's function) is installed and the name is returned."""
    name = args[0]
    definition = args[1] if len(args) > 1 else None
    function = lisp_list([cl_symbol("FUNCTION"), definition]) \
        if isinstance(definition, Cons) else lisp_list([cl_symbol("QUOTE"), definition])
    if name is NIL:
        result = function
    elif definition is None:
        result = lisp_list([cl_symbol("QUOTE"), name])
    else:
        result = lisp_list([cl_symbol("PROGN"),
                            lisp_list([impl_symbol("%DEFUN"), lisp_list([cl_symbol("QUOTE"),
                                                                         name]), function]),
                            lisp_list([cl_symbol("QUOTE"), name])])
    m.env = ()
    m.node = m.image.compile_toplevel(lisp_list([cl_symbol("VALUES"), result, NIL, NIL]),
                                      None, m)


@primitive("COMPILED-FUNCTION-P", 1, 1)
def compiled_function_p(m, args, node) -> None:
    """Every function is compiled (SBCL compiles everything it runs)."""
    _deliver(m, T if isinstance(args[0], Closure | NativeFunction) else NIL)


@primitive("FUNCTION-LAMBDA-EXPRESSION", 1, 1)
def function_lambda_expression(m, args, node) -> None:
    """(function-lambda-expression function): NIL (no expression kept, as SBCL without high
    debug), whether it may close over something, and its name."""
    function = args[0]
    if not isinstance(function, Closure | NativeFunction):
        raise LispError("TYPE-ERROR", "not a function", DATUM=function,
                        EXPECTED_TYPE=cl_symbol("FUNCTION"))
    name = function.lisp_function_name
    if isinstance(name, tuple):
        name = lisp_list([cl_symbol("SETF"), name[1]])
    closure = T if isinstance(function, Closure) and function.env else NIL
    m.value, m.mv = NIL, (NIL, closure, NIL if name is None else name)


# -- compiler macros and global symbol macros -----------------------------------------------

@primitive("SFI-IMPL:%DEFINE-COMPILER-MACRO", 2, 2)
def define_compiler_macro(m, args, node) -> None:
    m.image.compiler_macros[_function_key(args[0])] = args[1]
    _deliver(m, args[0])


@primitive("COMPILER-MACRO-FUNCTION", 1, 2)
def compiler_macro_function(m, args, node) -> None:
    _deliver(m, m.image.compiler_macros.get(_function_key(args[0]), NIL))


def _set_compiler_macro_function(m, args, node) -> None:
    function, name = args[0], args[1]
    if function is NIL:
        m.image.compiler_macros.pop(_function_key(name), None)
    else:
        m.image.compiler_macros[_function_key(name)] = function
    _deliver(m, function)


def _function_key(name: object) -> object:
    from cram_sfi.machine.compiler import CompileError, function_key

    try:
        return function_key(name)
    except CompileError as error:
        raise LispError("TYPE-ERROR", error.message, DATUM=name) from None


@primitive("SFI-IMPL:%DEFINE-SYMBOL-MACRO", 2, 2)
def define_symbol_macro(m, args, node) -> None:
    symbol, expansion = args
    if symbol in m.image.specials or symbol in m.image.constants:
        raise LispError("PROGRAM-ERROR", f"{symbol.name} names a global variable; it cannot "
                        "be a symbol macro")
    m.image.symbol_macros[symbol] = expansion
    _deliver(m, symbol)


# -- documentation --------------------------------------------------------------------------

@primitive("DOCUMENTATION", 2, 2)
def documentation(m, args, node) -> None:
    """(documentation object doc-type): the string set with (setf documentation), else NIL
    (docstrings are not kept)."""
    _deliver(m, m.globals.get(("documentation", _documented(args[0]), args[1]), NIL))


def _set_documentation(m, args, node) -> None:
    value, subject, doc_type = args
    m.globals = m.globals.set(("documentation", _documented(subject), doc_type), value)
    _deliver(m, value)


def _documented(subject: object) -> object:
    return _function_key(subject) if isinstance(subject, Cons) else subject


@primitive("DESCRIBE", 1, 2)
def describe(m, args, node) -> None:
    """(describe object [stream]): one line, the object as PRIN1 prints it; no values."""
    from cram_sfi.lisp.printer import prin1_to_string
    from cram_sfi.machine.structures import printable

    package = m.current_package()
    m.write_output("\n" + prin1_to_string(printable(m.heap_get, args[0], package), package,
                                          pretty=False) + "\n")
    m.value, m.mv = NIL, ()


def _set_macro_function(m, args, node) -> None:
    """(setf (macro-function symbol) function)"""
    function, name = args[0], args[1]
    if function is NIL:
        m.image.macros.pop(name, None)
    else:
        m.image.macros[name] = function
    _deliver(m, function)


def _install_setf_primitives() -> None:
    from cram_sfi.machine.machine import Primitive

    SETF_PRIMITIVES["COMPILER-MACRO-FUNCTION"] = Primitive(
        "(SETF COMPILER-MACRO-FUNCTION)", _set_compiler_macro_function, 2, 3)
    SETF_PRIMITIVES["DOCUMENTATION"] = Primitive("(SETF DOCUMENTATION)", _set_documentation,
                                                 3, 3)
    SETF_PRIMITIVES["MACRO-FUNCTION"] = Primitive("(SETF MACRO-FUNCTION)", _set_macro_function,
                                                  2, 3)


_install_setf_primitives()


@primitive("SFI-IMPL:%IDENTITY", 1, 1)
def identity(m, args, node) -> None:
    """A number that tells the object apart, printed where SBCL prints an address
    (PRINT-UNREADABLE-OBJECT's :identity): a heap object's location, else 0."""
    location = getattr(args[0], "location", 0)
    _deliver(m, int(location) if isinstance(location, int) else 0)
