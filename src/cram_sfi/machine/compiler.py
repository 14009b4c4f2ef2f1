"""From forms to nodes: macroexpansion, lexical addressing, one small function per special form.

The compile-time environment is a chain of scopes. A *rib* scope stands for one rib of the
run-time environment (a tuple `(parent, slot1, slot2, ...)`), so a variable, local function,
block or tagbody is addressed by (depth, index). A *static* scope holds what exists only at
compile time: local macros, symbol macros, free special declarations.

Errors in the code (a malformed special form, an unknown block) are compiled into nodes that
signal the condition SBCL would signal when the form runs, so they are outcomes, not crashes.
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    NIL,
    Cons,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.machine import nodes as n
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.image import ExpansionError
from cram_sfi.machine.lambda_lists import LambdaInfo, Step, VariableBinding
from cram_sfi.machine.values import Closure


class Scope:
    __slots__ = ("parent", "rib", "entries", "size")

    def __init__(self, parent: Scope | None, rib: bool):
        self.parent = parent
        self.rib = rib
        self.entries: dict[tuple, object] = {}
        self.size = 0  # rib slots so far

    def add_slot(self, key: tuple, entry: object) -> int:
        self.size += 1
        self.entries[key] = (self.size, entry)
        return self.size

    def lisp_print(self, escape: bool) -> str:
        return "#<LEXENV>"


class CompileError(Exception):
    """A form the compiler cannot accept; compiled into a node that signals `condition_type`."""

    def __init__(self, message: str, condition_type: str = "PROGRAM-ERROR"):
        super().__init__(message)
        self.message = message
        self.condition_type = condition_type


class SignalError(n.Node):
    """Signals a Lisp error when reached (a compile-time problem, reported at run time)."""

    __slots__ = ("error",)

    def __init__(self, error: LispError, form: object = None):
        self.error = error
        self.form = form

    def eval(self, m) -> None:
        raise self.error


class SkippedForm(n.Node):
    """A top-level form of loaded sources headed by an operator nobody defined, of a package of
    code that is not loaded (Image.packages_not_loaded_for): it may be a macro, whose arguments
    are no forms to evaluate, so it is skipped, noted for the loader's warning, and is NIL."""

    __slots__ = ("packages",)

    def __init__(self, form: Cons, packages: tuple):
        self.form = form
        self.packages = packages

    def eval(self, m) -> None:
        m.image.skipped_forms.append((self.form, self.packages))
        m.value = NIL
        m.mv = None


def _sym(name: str) -> Symbol:
    return cl_symbol(name)


DECLARE = _sym("DECLARE")
SPECIAL = _sym("SPECIAL")
LAMBDA = _sym("LAMBDA")
SETF = _sym("SETF")
LAMBDA_KEYWORDS = {_sym(k) for k in ("&OPTIONAL", "&REST", "&BODY", "&KEY", "&AUX",
                                     "&ALLOW-OTHER-KEYS", "&WHOLE", "&ENVIRONMENT")}


def function_key(name: object) -> object:
    """A hashable function name: a symbol, or ("SETF", symbol) for (setf symbol)."""
    if isinstance(name, Symbol):
        return name
    if isinstance(name, Cons) and name.car is SETF and isinstance(name.cdr, Cons) \
            and isinstance(name.cdr.car, Symbol) and name.cdr.cdr is NIL:
        return ("SETF", name.cdr.car)
    raise CompileError(f"invalid function name {_show(name)}")


def _show(form: object) -> str:
    from cram_sfi.lisp.printer import prin1_to_string

    text = prin1_to_string(form, pretty=False)
    return text if len(text) < 80 else text[:77] + "..."


def _where(form: object) -> str:
    pos = form.pos if isinstance(form, Cons) else None
    return f" at {pos}" if pos is not None else ""


class Compiler:
    def __init__(self, image):
        from cram_sfi.expander.standard_macros import STANDARD_MACROS

        self.image = image
        self.standard_macros = STANDARD_MACROS
        self.machine = None  # the machine whose state macro expanders run in
        # Loading a system's files (as compile-file + load would) rather than `eval`: then
        # (eval-when (:load-toplevel) ...) runs too.
        self.file_compilation = False
        # Compiling the analysed sources (not the prelude): calls there are call sites and
        # functions there are reported in witnesses.
        self.user_code = False
        self.position = None  # the source position of the form being compiled
        # The forms of the top-level form being compiled that are top-level forms too (CLHS
        # 3.2.3.1: the bodies of progn, locally, macrolet, symbol-macrolet and eval-when, and
        # macro expansions), by id.
        self.top_level: dict[int, object] = {}
        self.special_forms = {_sym(name): getattr(self, method)
                              for name, method in _SPECIAL_FORMS.items()}
        self.special_forms.update({impl_symbol(name): getattr(self, method)
                                   for name, method in _IMPL_FORMS.items()})

    # -- entry points ---------------------------------------------------------------------------

    def compile_toplevel(self, form: object, package, m) -> n.Node:
        self.machine = m
        self.position = None
        outer, self.top_level = self.top_level, {id(form): form}  # an expander may `eval`
        if package is not None:
            m.globals = m.globals.set(_sym("*PACKAGE*"), package)
        try:
            return self.compile(form, None)
        finally:
            self.top_level = outer

    def compile(self, form: object, scope: Scope | None) -> n.Node:
        if isinstance(form, Cons):
            if form.pos is None:
                # Made by a macro: it stands where the nearest positioned form around it stands,
                # so origins and witness steps inside macro expansions point into the source.
                form.pos = self.position
            elif form.pos is not self.position:
                outer, self.position = self.position, form.pos
                try:
                    return self._compile_reporting(form, scope)
                finally:
                    self.position = outer
        return self._compile_reporting(form, scope)

    def _compile_reporting(self, form: object, scope: Scope | None) -> n.Node:
        try:
            return self._compile(form, scope)
        except CompileError as error:
            self.note_problem(error.message, form)
            return SignalError(LispError(error.condition_type, error.message + _where(form)),
                               form)
        except LispError as error:
            self.note_problem(error.message, form)
            return SignalError(error, form)
        except ExpansionError as error:
            # As in SBCL's compiled code: an error while expanding a macro is a compile-time
            # error, signalled as a PROGRAM-ERROR when the form is reached.
            from cram_sfi.lisp.printer import princ_to_string

            report = princ_to_string(error.condition, pretty=False)
            self.note_problem(f"error while expanding {_show(form)}: {report}", form)
            message = f"error while expanding {_show(form)}{_where(form)}: {report}"
            return SignalError(LispError("PROGRAM-ERROR", message), form)

    def note_problem(self, message: str, form: object) -> None:
        """Keep a compile-time error of the analysed sources for the load-time notes (SBCL's
        compiler reports them when compiling, we when loading)."""
        if self.user_code:
            self.image.compile_problems.append((message, form))

    def _compile(self, form: object, scope: Scope | None) -> n.Node:
        if isinstance(form, Symbol):
            return self.compile_symbol(form, scope)
        if isinstance(form, Cons):
            return self.compile_compound(form, scope)
        return n.Const(form, form)

    def compile_body(self, forms: list, scope: Scope | None) -> n.Node:
        compiled = tuple(self.compile(form, scope) for form in forms)
        if not compiled:
            return n.Const(NIL)
        return compiled[0] if len(compiled) == 1 else n.Progn(compiled)

    # -- variables ------------------------------------------------------------------------------

    def compile_symbol(self, symbol: Symbol, scope: Scope | None) -> n.Node:
        if symbol is NIL or symbol is T or symbol.is_keyword:
            return n.Const(symbol, symbol)
        found = self.lookup_variable(symbol, scope)
        kind = found[0]
        if kind == "lexical":
            _, depth, index, binding = found
            return n.LexVar(depth, index, binding, symbol)
        if kind == "symbol-macro":
            return self.compile(found[1], scope)
        return n.SpecialVar(symbol, symbol)

    def lookup_variable(self, symbol: Symbol, scope: Scope | None) -> tuple:
        """("lexical", depth, index, binding) | ("symbol-macro", form) | ("special",)."""
        depth = 0
        while scope is not None:
            entries = scope.entries
            if scope.rib:
                found = entries.get(("var", symbol))
                if found is not None:
                    index, binding = found
                    if binding.special:
                        return ("special",)
                    return ("lexical", depth, index, binding)
                depth += 1
            else:
                if ("symbol-macro", symbol) in entries:
                    return ("symbol-macro", entries[("symbol-macro", symbol)])
                if ("special", symbol) in entries:
                    return ("special",)
            scope = scope.parent
        expansion = self.image.symbol_macros.get(symbol)
        if expansion is not None:  # define-symbol-macro
            return ("symbol-macro", expansion)
        return ("special",)

    def lookup_rib_entry(self, key: tuple, scope: Scope | None) -> tuple | None:
        """(depth, index, entry) of a block, tagbody or local function, or None."""
        depth = 0
        while scope is not None:
            if scope.rib:
                found = scope.entries.get(key)
                if found is not None:
                    return depth, found[0], found[1]
                depth += 1
            scope = scope.parent
        return None

    def is_special(self, symbol: Symbol, declared: set[Symbol]) -> bool:
        return symbol in declared or symbol in self.image.specials \
            or symbol in self.image.constants

    # -- compound forms -------------------------------------------------------------------------

    def compile_compound(self, form: Cons, scope: Scope | None) -> n.Node:
        head = form.car
        if isinstance(head, Symbol):
            special = self.special_forms.get(head)
            if special is not None:
                return special(form, scope)
            local = self.lookup_operator(head, scope)
            if local is not None:
                kind, value = local
                if kind == "macro":
                    return self.compile(self.expanded(form, self.run_expander(value, form, scope)),
                                        scope)
                local_call = n.UserLocalCall if self.user_code else n.LocalCall
                return local_call(value, self.compile_args(form, scope), form)
            expansion = self.expand_global_macro(form, scope)
            if expansion is not None:
                return self.compile(self.expanded(form, expansion), scope)
            skipped = self.skipped_form(form)
            if skipped is not None:
                return skipped
            if not self.user_code:
                return n.Call(head, self.compile_args(form, scope), form)
            if head not in self.image.functions:
                self.image.calls_of_undefined.setdefault(head, form)
            return n.UserCall(head, self.compile_args(form, scope), form)
        if isinstance(head, Cons) and head.car is LAMBDA:
            function = self.compile_function_form(head, scope)
            return n.LocalCall(function, self.compile_args(form, scope), form)
        raise CompileError(f"illegal function call {_show(form)}")

    def at_top_level(self, form: Cons, body: list) -> list:
        """`body`, the forms of `form` that are top-level forms when `form` is one."""
        if id(form) in self.top_level:
            self.top_level.update((id(subform), subform) for subform in body)
        return body

    def expanded(self, form: Cons, expansion: object) -> object:
        """The expansion of the macro form `form`: a top-level form when `form` is one."""
        self.at_top_level(form, [expansion])
        return expansion

    def skipped_form(self, form: Cons) -> SkippedForm | None:
        """A SkippedForm for a top-level form of the sources being loaded whose operator may be
        a macro of code that is not loaded; None for any other call."""
        if not (self.user_code and self.file_compilation and id(form) in self.top_level):
            return None
        packages = self.image.packages_not_loaded_for(form.car)
        return SkippedForm(form, tuple(packages)) if packages else None

    def compile_args(self, form: Cons, scope: Scope | None) -> tuple[n.Node, ...]:
        return tuple(self.compile(arg, scope) for arg in _proper(form.cdr, form))

    def lookup_operator(self, name: Symbol, scope: Scope | None):
        """A local function ("function", LexVar) or local macro ("macro", expander)."""
        depth = 0
        while scope is not None:
            if scope.rib:
                found = scope.entries.get(("fun", name))
                if found is not None:
                    return "function", n.LexVar(depth, found[0], found[1])
                depth += 1
            elif ("macro", name) in scope.entries:
                return "macro", scope.entries[("macro", name)]
            scope = scope.parent
        return None

    # -- macros ---------------------------------------------------------------------------------

    def macroexpand_1(self, form: object, scope: Scope | None) -> tuple[object, bool]:
        if isinstance(form, Symbol):
            found = self.lookup_variable(form, scope)
            if found[0] == "symbol-macro":
                return found[1], True
            return form, False
        if not isinstance(form, Cons) or not isinstance(form.car, Symbol):
            return form, False
        if form.car in self.special_forms:
            return form, False
        local = self.lookup_operator(form.car, scope)
        if local is not None:
            if local[0] == "macro":
                return self.run_expander(local[1], form, scope), True
            return form, False
        expansion = self.expand_global_macro(form, scope)
        return (form, False) if expansion is None else (expansion, True)

    def expand_global_macro(self, form: Cons, scope: Scope | None) -> object | None:
        user = self.image.macros.get(form.car)
        if user is not None:
            return self.run_expander(user, form, scope)
        standard = self.standard_macros.get(form.car)
        if standard is not None:
            from cram_sfi.expander.errors import MacroSyntaxError

            try:
                return standard(form, MacroEnvironment(self, scope))
            except MacroSyntaxError as error:
                raise CompileError(str(error)) from None
        return None

    def run_expander(self, expander: object, form: Cons, scope: Scope | None) -> object:
        """Run a macro function on the current state, concretely; its value is the expansion."""
        return self.image.run_concretely(self.machine, expander, (form, scope or NIL),
                                         f"expanding {_show(form.car)}{_where(form)}")

    # -- functions ------------------------------------------------------------------------------

    def compile_function_form(self, form: Cons, scope: Scope | None,
                              name: object = None) -> n.Lambda:
        """(lambda lambda-list body...)"""
        parts = _proper(form.cdr, form)
        if not parts:
            raise CompileError(f"LAMBDA: expected (lambda lambda-list body...), got {_show(form)}")
        info = self.compile_lambda(name, parts[0], parts[1:], scope, form)
        return n.Lambda(info, form)

    def compile_lambda(self, name: object, lambda_list: object, body: list,
                       scope: Scope | None, form: object, block_name: Symbol | None = None
                       ) -> LambdaInfo:
        types = declared_types(body)
        body, declared = parse_body(body, allow_docstring=True)
        rib = Scope(scope, rib=True)
        steps: list[Step] = []
        min_args, max_args = 0, 0
        keywords: set[Symbol] = set()
        has_keys = allow_other_keys = False
        mode = "required"
        for item in _proper(lambda_list, form):
            if item in LAMBDA_KEYWORDS:
                mode = self._lambda_mode(item, mode, lambda_list)
                if item is _sym("&ALLOW-OTHER-KEYS"):
                    allow_other_keys = True
                if mode == "key":
                    has_keys = True
                    max_args = None
                continue
            step = self._lambda_step(mode, item, rib, declared, lambda_list)
            steps.append(step)
            if step.keyword is not None:
                keywords.add(step.keyword)
            if mode == "required":
                min_args += 1
            if mode in ("required", "optional") and max_args is not None:
                max_args += 1
            if mode == "rest":
                max_args = None
        body_scope = self._free_specials(rib, declared)
        info = LambdaInfo(name, tuple(steps), min_args=min_args, max_args=max_args,
                          has_keys=has_keys, allow_other_keys=allow_other_keys, form=form,
                          keywords=frozenset(keywords), user=self.user_code,
                          declared_types=types)
        if block_name is not None:
            info.body = self.compile_block(block_name, body, body_scope, form)
        else:
            info.body = self.compile_body(body, body_scope)
        info.finish()
        return info

    def _lambda_mode(self, marker: Symbol, mode: str, lambda_list: object) -> str:
        new_mode = _LAMBDA_MODES.get(marker.name)
        if new_mode is None or _MODE_ORDER.index(new_mode) <= _MODE_ORDER.index(mode) and \
                not (marker.name == "&ALLOW-OTHER-KEYS" and mode == "key"):
            raise CompileError(f"{marker.name} is misplaced or not allowed in the lambda list "
                               f"{_show(lambda_list)}")
        return new_mode

    def _lambda_step(self, mode: str, item: object, rib: Scope, declared: set[Symbol],
                     lambda_list: object) -> Step:
        default_form, supplied_name, keyword_name = None, None, None
        if mode == "required" or mode == "rest":
            name = item
        elif isinstance(item, Cons):
            parts = list(iter_list(item))
            name = parts[0]
            default_form = parts[1] if len(parts) > 1 else None
            supplied_name = parts[2] if len(parts) > 2 else None
            if mode == "key" and isinstance(name, Cons):
                keyword_name, name = name.car, name.cdr.car
        else:
            name = item
        if not isinstance(name, Symbol) or name is NIL or name is T:
            raise CompileError(f"invalid variable {_show(name)} in lambda list "
                               f"{_show(lambda_list)}")
        default = None
        if default_form is not None or mode == "aux":
            default = self.compile(default_form if default_form is not None else NIL, rib)
        binding = self._add_variable(rib, name, declared)
        supplied = self._add_variable(rib, supplied_name, declared) if supplied_name else None
        if mode == "key" and keyword_name is None:
            keyword_name = keyword(name.name)
        return Step(mode, binding, default, supplied, keyword_name)

    def _add_variable(self, rib: Scope, symbol: Symbol, declared: set[Symbol]) -> VariableBinding:
        binding = VariableBinding(symbol, special=self.is_special(symbol, declared))
        rib.add_slot(("var", symbol), binding)
        return binding

    def _free_specials(self, scope: Scope | None, declared: set[Symbol],
                       binds: bool = True) -> Scope | None:
        """A static scope for special declarations of variables the form does not bind
        (`binds`: `scope` is the rib of the form's own bindings)."""
        bound = {key[1] for key in scope.entries} if binds and scope is not None else set()
        free = [symbol for symbol in declared if symbol not in bound]
        if not free:
            return scope
        static = Scope(scope, rib=False)
        for symbol in free:
            static.entries[("special", symbol)] = True
        return static

    # -- special forms (one method each; see _SPECIAL_FORMS) ------------------------------------

    def form_quote(self, form: Cons, scope) -> n.Node:
        """(quote object)"""
        args = _exactly(form, 1, "(quote object)")
        return n.Const(args[0], form)

    def form_function(self, form: Cons, scope) -> n.Node:
        """(function name) or (function (lambda ...))"""
        (name,) = _exactly(form, 1, "(function name)")
        if isinstance(name, Cons) and name.car is LAMBDA:
            return self.compile_function_form(name, scope)
        key = function_key(name)
        if isinstance(key, Symbol):
            local = self.lookup_operator(key, scope)
            if local is not None and local[0] == "function":
                return local[1]
        return n.GlobalFunction(key, form)

    def form_if(self, form: Cons, scope) -> n.Node:
        """(if test then [else])"""
        args = _proper(form.cdr, form)
        if len(args) not in (2, 3):
            raise CompileError(f"IF: expected (if test then [else]), got {_show(form)}")
        otherwise = self.compile(args[2], scope) if len(args) == 3 else n.Const(NIL)
        return n.If(self.compile(args[0], scope), self.compile(args[1], scope), otherwise, form)

    def form_progn(self, form: Cons, scope) -> n.Node:
        """(progn form...)"""
        return self.compile_body(self.at_top_level(form, _proper(form.cdr, form)), scope)

    def form_let(self, form: Cons, scope, sequential: bool = False) -> n.Node:
        """(let ((var init)...) declaration... body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError(f"{form.car.name}: expected ({form.car.name} (bindings...) "
                               f"body...), got {_show(form)}")
        pairs = [_binding_pair(item, form) for item in _proper(args[0], form)]
        body, declared = parse_body(args[1:])
        rib = Scope(scope, rib=True)
        inits, bindings = [], []
        for variable, init in pairs:
            inits.append(self.compile(init, rib if sequential else scope))
            bindings.append(self._add_variable(rib, variable, declared))
        body_node = self.compile_body(body, self._free_specials(rib, declared))
        return n.Let(tuple(bindings), tuple(inits), body_node, sequential, form)

    def form_let_star(self, form: Cons, scope) -> n.Node:
        """(let* ((var init)...) declaration... body...)"""
        return self.form_let(form, scope, sequential=True)

    def form_setq(self, form: Cons, scope) -> n.Node:
        """(setq var value ...)"""
        args = _proper(form.cdr, form)
        if len(args) % 2:
            raise CompileError(f"SETQ: odd number of arguments in {_show(form)}")
        assignments = [self._assign(args[i], args[i + 1], scope, form)
                       for i in range(0, len(args), 2)]
        if not assignments:
            return n.Const(NIL)
        return assignments[0] if len(assignments) == 1 else n.Progn(tuple(assignments))

    def _assign(self, variable: object, value_form: object, scope, form) -> n.Node:
        if not isinstance(variable, Symbol) or variable is NIL or variable is T \
                or variable.is_keyword or variable in self.image.constants:
            raise CompileError(f"SETQ: {_show(variable)} is not a variable in {_show(form)}")
        found = self.lookup_variable(variable, scope)
        if found[0] == "symbol-macro":
            return self.compile(lisp_list([SETF, found[1], value_form]), scope)
        value = self.compile(value_form, scope)
        if found[0] == "lexical":
            _, depth, index, binding = found
            binding.boxed = True
            return n.SetLexical(n.LexVar(depth, index, binding), value, form)
        return n.SetSpecial(variable, value, form)

    def form_flet(self, form: Cons, scope, recursive: bool = False) -> n.Node:
        """(flet ((name lambda-list body...)...) declaration... body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError(f"{form.car.name}: expected ({form.car.name} (definitions...) "
                               f"body...)")
        definitions = [_proper(d, form) for d in _proper(args[0], form)]
        rib = Scope(scope, rib=True)
        for definition in definitions:
            if len(definition) < 2 or not isinstance(definition[0], Symbol):
                raise CompileError(f"{form.car.name}: malformed definition in {_show(form)}")
            rib.add_slot(("fun", definition[0]), VariableBinding(definition[0]))
        inner = rib if recursive else scope
        infos = tuple(self.compile_lambda(d[0], d[1], d[2:], inner, form, block_name=d[0])
                      for d in definitions)
        body, declared = parse_body(args[1:])
        body_node = self.compile_body(body, self._free_specials(rib, declared))
        return n.Labels(infos, body_node, recursive, form)

    def form_labels(self, form: Cons, scope) -> n.Node:
        """(labels ((name lambda-list body...)...) body...)"""
        return self.form_flet(form, scope, recursive=True)

    def form_macrolet(self, form: Cons, scope) -> n.Node:
        """(macrolet ((name lambda-list body...)...) body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("MACROLET: expected (macrolet (definitions...) body...)")
        static = Scope(scope, rib=False)
        for definition in _proper(args[0], form):
            parts = _proper(definition, form)
            if len(parts) < 2 or not isinstance(parts[0], Symbol):
                raise CompileError(f"MACROLET: malformed definition {_show(definition)}")
            static.entries[("macro", parts[0])] = self.make_macro_function(
                parts[0], parts[1], parts[2:], definition)
        body, declared = parse_body(args[1:])
        return self.compile_body(self.at_top_level(form, body),
                                 self._free_specials(static, declared, binds=False))

    def form_symbol_macrolet(self, form: Cons, scope) -> n.Node:
        """(symbol-macrolet ((symbol expansion)...) body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("SYMBOL-MACROLET: expected (symbol-macrolet (bindings...) body...)")
        static = Scope(scope, rib=False)
        for binding in _proper(args[0], form):
            parts = _proper(binding, form)
            if len(parts) != 2 or not isinstance(parts[0], Symbol):
                raise CompileError(f"SYMBOL-MACROLET: malformed binding {_show(binding)}")
            static.entries[("symbol-macro", parts[0])] = parts[1]
        body, declared = parse_body(args[1:])
        return self.compile_body(self.at_top_level(form, body),
                                 self._free_specials(static, declared, binds=False))

    def form_block(self, form: Cons, scope) -> n.Node:
        """(block name body...)"""
        args = _proper(form.cdr, form)
        if not args or not isinstance(args[0], Symbol):
            raise CompileError(f"BLOCK: expected (block name body...), got {_show(form)}")
        return self.compile_block(args[0], args[1:], scope, form)

    def compile_block(self, name: Symbol, body: list, scope, form) -> n.Node:
        rib = Scope(scope, rib=True)
        rib.add_slot(("block", name), None)
        return n.Block(name, self.compile_body(body, rib), form)

    def form_return_from(self, form: Cons, scope) -> n.Node:
        """(return-from name [value])"""
        args = _proper(form.cdr, form)
        if len(args) not in (1, 2) or not isinstance(args[0], Symbol):
            raise CompileError(f"RETURN-FROM: expected (return-from name [value]), "
                               f"got {_show(form)}")
        found = self.lookup_rib_entry(("block", args[0]), scope)
        if found is None:
            raise CompileError(f"RETURN-FROM: no block named {_show(args[0])} is visible")
        depth, index, _ = found
        value = self.compile(args[1], scope) if len(args) == 2 else n.Const(NIL)
        return n.ReturnFrom(n.LexVar(depth, index, _PLAIN), value, form)

    def form_tagbody(self, form: Cons, scope) -> n.Node:
        """(tagbody {tag | statement}...)"""
        items = _proper(form.cdr, form)
        rib = Scope(scope, rib=True)
        targets: dict[object, int] = {}
        statement_forms = []
        for item in items:
            if isinstance(item, Cons):
                statement_forms.append(item)
            else:
                targets[_tag_key(item)] = len(statement_forms)
        rib.add_slot(("tagbody", id(rib)), None)
        for tag, index in targets.items():
            rib.entries[("tag", tag)] = (1, index)
        statements = tuple(self.compile(item, rib) for item in statement_forms)
        return n.Tagbody(statements, targets, form)

    def form_go(self, form: Cons, scope) -> n.Node:
        """(go tag)"""
        (tag,) = _exactly(form, 1, "(go tag)")
        depth = 0
        key = ("tag", _tag_key(tag))
        while scope is not None:
            if scope.rib:
                found = scope.entries.get(key)
                if found is not None:
                    slot, index = found
                    return n.Go(n.LexVar(depth, slot, _PLAIN), index, form)
                depth += 1
            scope = scope.parent
        raise CompileError(f"GO: no tag {_show(tag)} is visible")

    def form_catch(self, form: Cons, scope) -> n.Node:
        """(catch tag body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("CATCH: expected (catch tag body...)")
        return n.Catch(self.compile(args[0], scope), self.compile_body(args[1:], scope), form)

    def form_throw(self, form: Cons, scope) -> n.Node:
        """(throw tag result)"""
        tag, result = _exactly(form, 2, "(throw tag result)")
        return n.Throw(self.compile(tag, scope), self.compile(result, scope), form)

    def form_unwind_protect(self, form: Cons, scope) -> n.Node:
        """(unwind-protect protected cleanup...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("UNWIND-PROTECT: expected (unwind-protect protected cleanup...)")
        return n.UnwindProtect(self.compile(args[0], scope),
                               self.compile_body(args[1:], scope), form)

    def form_multiple_value_call(self, form: Cons, scope) -> n.Node:
        """(multiple-value-call function form...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("MULTIPLE-VALUE-CALL: expected (multiple-value-call fn form...)")
        return n.MultipleValueCall(self.compile(args[0], scope),
                                   tuple(self.compile(a, scope) for a in args[1:]), form)

    def form_multiple_value_prog1(self, form: Cons, scope) -> n.Node:
        """(multiple-value-prog1 first form...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("MULTIPLE-VALUE-PROG1: expected (multiple-value-prog1 form...)")
        return n.MultipleValueProg1(self.compile(args[0], scope),
                                    self.compile_body(args[1:], scope), form)

    def form_the(self, form: Cons, scope) -> n.Node:
        """(the type form)"""
        value_type, value = _exactly(form, 2, "(the type form)")
        node = self.compile(value, scope)
        if isinstance(value_type, Cons) and value_type.car is _sym("VALUES"):
            return node
        return n.Call(impl_symbol("%CHECK-TYPE"), (node, n.Const(value_type)), form)

    def form_locally(self, form: Cons, scope) -> n.Node:
        """(locally declaration... body...)"""
        body, declared = parse_body(_proper(form.cdr, form))
        return self.compile_body(self.at_top_level(form, body),
                                 self._free_specials(scope, declared, binds=False))

    def form_eval_when(self, form: Cons, scope) -> n.Node:
        """(eval-when (situation...) body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("EVAL-WHEN: expected (eval-when (situations...) body...)")
        situations = {s.name for s in iter_list(args[0]) if isinstance(s, Symbol)}
        executed = {"EXECUTE", "EVAL"}
        if self.file_compilation:  # as ASDF does: compile-file, then load the fasl
            executed |= {"LOAD-TOPLEVEL", "LOAD", "COMPILE-TOPLEVEL", "COMPILE"}
        if situations & executed:
            return self.compile_body(self.at_top_level(form, args[1:]), scope)
        return n.Const(NIL)

    def form_load_time_value(self, form: Cons, scope) -> n.Node:
        """(load-time-value form [read-only-p])"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("LOAD-TIME-VALUE: expected (load-time-value form)")
        return self.compile(args[0], None)

    def form_progv(self, form: Cons, scope) -> n.Node:
        """(progv symbols values body...)"""
        args = _proper(form.cdr, form)
        if len(args) < 2:
            raise CompileError("PROGV: expected (progv symbols values body...)")
        return n.Progv(self.compile(args[0], scope), self.compile(args[1], scope),
                       self.compile_body(args[2:], scope), form)

    def form_handler_bind(self, form: Cons, scope) -> n.Node:
        """(handler-bind ((type handler)...) body...)"""
        args = _proper(form.cdr, form)
        if not args:
            raise CompileError("HANDLER-BIND: expected (handler-bind ((type handler)...) body...)")
        types, handlers = [], []
        for binding in _proper(args[0], form):
            parts = _proper(binding, form)
            if len(parts) != 2:
                raise CompileError(f"HANDLER-BIND: malformed binding {_show(binding)}, "
                                   f"expected (type handler)")
            types.append(parts[0])
            handlers.append(self.compile(parts[1], scope))
        return n.HandlerBind(tuple(types), tuple(handlers),
                             self.compile_body(args[1:], scope), form)

    def form_declare(self, form: Cons, scope) -> n.Node:
        """(declare ...) out of place."""
        raise CompileError("DECLARE is not allowed here")

    def form_destructuring_bind(self, form: Cons, scope) -> n.Node:
        """(destructuring-bind lambda-list expression body...)"""
        from cram_sfi.machine.destructuring import expand_destructuring_bind

        return self.compile(expand_destructuring_bind(form, self.gensym), scope)

    # -- definitions ----------------------------------------------------------------------------

    def form_defun(self, form: Cons, scope) -> n.Node:
        """(defun name lambda-list body...)"""
        args = _proper(form.cdr, form)
        if len(args) < 2:
            raise CompileError(f"DEFUN: expected (defun name lambda-list body...), "
                               f"got {_show(form)}")
        key = function_key(args[0])
        block_name = key if isinstance(key, Symbol) else key[1]
        info = self.compile_lambda(key, args[1], args[2:], scope, form, block_name=block_name)
        return n.Call(impl_symbol("%DEFUN"), (n.Const(key), n.Lambda(info, form)), form)

    def form_defmacro(self, form: Cons, scope) -> n.Node:
        """(defmacro name lambda-list body...)"""
        args = _proper(form.cdr, form)
        if len(args) < 2 or not isinstance(args[0], Symbol):
            raise CompileError(f"DEFMACRO: expected (defmacro name lambda-list body...), "
                               f"got {_show(form)}")
        expander = self.make_macro_function(args[0], args[1], args[2:], form)
        return n.Call(impl_symbol("%DEFMACRO"), (n.Const(args[0]), n.Const(expander)), form)

    def form_macro_lambda(self, form: Cons, scope) -> n.Node:
        """(sfi-impl::%macro-lambda name lambda-list body...): the expander function
        (lambda (form env) ...) of a macro with this lambda list (for DEFINE-SETF-EXPANDER,
        DEFINE-COMPILER-MACRO, DEFTYPE)."""
        from cram_sfi.machine.destructuring import macro_lambda

        args = _proper(form.cdr, form)
        if len(args) < 2 or not isinstance(args[0], Symbol):
            raise CompileError(f"expected (%macro-lambda name lambda-list body...), "
                               f"got {_show(form)}")
        lambda_form = macro_lambda(args[0], args[1], args[2:], self.gensym)
        return self.compile_function_form(lambda_form, scope, args[0])

    def make_macro_function(self, name: Symbol, lambda_list: object, body: list,
                            form: object) -> Closure:
        from cram_sfi.machine.destructuring import macro_lambda

        lambda_form = macro_lambda(name, lambda_list, body, self.gensym)
        return Closure(self.compile_function_form(lambda_form, None, name).info, ())

    def form_defvar(self, form: Cons, scope, always: bool = False) -> n.Node:
        """(defvar name [value [doc]]), (defparameter name value [doc])"""
        args = _proper(form.cdr, form)
        if not args or not isinstance(args[0], Symbol) or (always and len(args) < 2):
            raise CompileError(f"{form.car.name}: malformed {_show(form)}")
        symbol = args[0]
        self.image.specials.add(symbol)
        if len(args) == 1:
            return n.Const(symbol)
        value = self.compile(args[1], scope)
        return n.Call(impl_symbol("%DEFVAR"), (n.Const(symbol), n.Lambda(
            _thunk_info(value, form), form), n.Const(T if always else NIL)), form)

    def form_defparameter(self, form: Cons, scope) -> n.Node:
        return self.form_defvar(form, scope, always=True)

    def form_defconstant(self, form: Cons, scope) -> n.Node:
        """(defconstant name value [doc])"""
        args = _proper(form.cdr, form)
        if len(args) < 2 or not isinstance(args[0], Symbol):
            raise CompileError(f"DEFCONSTANT: malformed {_show(form)}")
        self.image.specials.add(args[0])
        return n.Call(impl_symbol("%DEFCONSTANT"),
                      (n.Const(args[0]), self.compile(args[1], scope)), form)

    def form_declaim(self, form: Cons, scope) -> n.Node:
        """(declaim declaration...)"""
        for specifier in _proper(form.cdr, form):
            if isinstance(specifier, Cons) and specifier.car is SPECIAL:
                self.image.specials.update(s for s in iter_list(specifier.cdr)
                                           if isinstance(s, Symbol))
        return n.Const(NIL)

    def form_define_condition(self, form: Cons, scope) -> n.Node:
        """(define-condition name (parent...) (slot...) option...)"""
        from cram_sfi.machine.conditions import compile_define_condition

        return compile_define_condition(self, form, scope)

    def form_defclass(self, form: Cons, scope) -> n.Node:
        """(defclass name (parent...) (slot...) option...)"""
        from cram_sfi.machine.conditions import compile_define_condition

        return compile_define_condition(self, form, scope, "%DEFCLASS")

    def form_defgeneric(self, form: Cons, scope) -> n.Node:
        """(defgeneric name lambda-list option...)"""
        from cram_sfi.machine.methods import expand_defgeneric

        return self.compile(expand_defgeneric(form), scope)

    def form_defmethod(self, form: Cons, scope) -> n.Node:
        """(defmethod name qualifier... specialized-lambda-list body...)"""
        from cram_sfi.machine.methods import expand_defmethod

        return self.compile(expand_defmethod(form, self.gensym), scope)

    def form_defstruct(self, form: Cons, scope) -> n.Node:
        """(defstruct name-and-options [doc] slot-description...)"""
        from cram_sfi.machine.structures import compile_defstruct

        return self.compile(compile_defstruct(self, form, scope), scope)

    def form_deftype(self, form: Cons, scope) -> n.Node:
        """(deftype name lambda-list [doc] body...)"""
        from cram_sfi.machine.types import expand_deftype

        return self.compile(expand_deftype(form), scope)

    def form_in_package(self, form: Cons, scope) -> n.Node:
        """(in-package name)"""
        (name,) = _exactly(form, 1, "(in-package name)")
        return n.Call(impl_symbol("%IN-PACKAGE"), (n.Const(name),), form)

    def form_defpackage(self, form: Cons, scope) -> n.Node:
        """(defpackage name option...)"""
        return n.Call(impl_symbol("%DEFPACKAGE"), (n.Const(form),), form)

    # -- helpers --------------------------------------------------------------------------------

    def gensym(self, prefix: str = "G") -> Symbol:
        return Symbol(f"{prefix}{self.image.next_gensym()}")


class MacroEnvironment:
    """What the standard macro transformers may ask of the compiler."""

    def __init__(self, compiler: Compiler, scope: Scope | None):
        self.compiler = compiler
        self.scope = scope

    def macroexpand_1(self, form: object) -> tuple[object, bool]:
        return self.compiler.macroexpand_1(form, self.scope)

    def gensym(self, prefix: str = "G") -> Symbol:
        return self.compiler.gensym(prefix)

    def setf_expansion(self, place: Cons) -> object:
        from cram_sfi.machine.setf import setf_expansion

        return setf_expansion(self.compiler, place, self.scope)


class _PlainBinding:
    """The binding of a block or tagbody slot: never boxed."""

    boxed = False
    special = False


_PLAIN = _PlainBinding()


def _thunk_info(body: n.Node, form: object) -> LambdaInfo:
    info = LambdaInfo(None, (), body=body, form=form)
    info.finish()
    return info


def _tag_key(tag: object) -> object:
    if isinstance(tag, Symbol | int):
        return tag
    raise CompileError(f"TAGBODY: {_show(tag)} is not a valid tag")


def _binding_pair(item: object, form: object) -> tuple[Symbol, object]:
    if isinstance(item, Symbol):
        return item, NIL
    parts = _proper(item, form) if isinstance(item, Cons) else []
    if 1 <= len(parts) <= 2 and isinstance(parts[0], Symbol):
        return parts[0], parts[1] if len(parts) == 2 else NIL
    raise CompileError(f"{form.car.name}: malformed binding {_show(item)}, "
                       f"expected var or (var init)")


def _proper(value: object, form: object) -> list:
    items = []
    while isinstance(value, Cons):
        items.append(value.car)
        value = value.cdr
    if value is not NIL:
        raise CompileError(f"dotted list where a proper list is required in {_show(form)}")
    return items


def _exactly(form: Cons, count: int, shape: str) -> list:
    args = _proper(form.cdr, form)
    if len(args) != count:
        raise CompileError(f"{form.car.name}: expected {shape}, got {_show(form)}")
    return args


def parse_body(forms: list, allow_docstring: bool = False) -> tuple[list, set[Symbol]]:
    """Split leading declarations (and a docstring) from a body; the declared specials."""
    declared: set[Symbol] = set()
    index = 0
    while index < len(forms):
        form = forms[index]
        if isinstance(form, Cons) and form.car is DECLARE:
            for specifier in iter_list(form.cdr):
                if isinstance(specifier, Cons) and specifier.car is SPECIAL:
                    declared.update(s for s in iter_list(specifier.cdr)
                                    if isinstance(s, Symbol))
        elif allow_docstring and isinstance(form, str) and index + 1 < len(forms):
            pass
        else:
            break
        index += 1
    return forms[index:], declared


_TYPE_SHORTHANDS = frozenset({"INTEGER", "FIXNUM", "REAL", "FLOAT", "NUMBER", "BOOLEAN",
                              "SINGLE-FLOAT", "DOUBLE-FLOAT", "RATIONAL", "KEYWORD", "SYMBOL",
                              "LIST", "STRING", "CONS"})


def declared_types(forms: list) -> dict[Symbol, object]:
    """Variable -> type from leading (declare (type T v...)) and (declare (T v...))."""
    types: dict[Symbol, object] = {}
    for form in forms:
        if isinstance(form, str):
            continue
        if not (isinstance(form, Cons) and form.car is DECLARE):
            break
        for specifier in iter_list(form.cdr):
            if not isinstance(specifier, Cons) or not isinstance(specifier.car, Symbol):
                continue
            parts = list(iter_list(specifier.cdr))
            if specifier.car is _sym("TYPE") and parts:
                types.update((v, parts[0]) for v in parts[1:] if isinstance(v, Symbol))
            elif specifier.car.name in _TYPE_SHORTHANDS:
                types.update((v, specifier.car) for v in parts if isinstance(v, Symbol))
    return types


_LAMBDA_MODES = {"&OPTIONAL": "optional", "&REST": "rest", "&BODY": "rest", "&KEY": "key",
                 "&AUX": "aux", "&ALLOW-OTHER-KEYS": "key"}
_MODE_ORDER = ["required", "optional", "rest", "key", "aux"]

_SPECIAL_FORMS = {
    "QUOTE": "form_quote", "FUNCTION": "form_function", "IF": "form_if",
    "PROGN": "form_progn", "LET": "form_let", "LET*": "form_let_star", "SETQ": "form_setq",
    "FLET": "form_flet", "LABELS": "form_labels", "MACROLET": "form_macrolet",
    "SYMBOL-MACROLET": "form_symbol_macrolet", "BLOCK": "form_block",
    "RETURN-FROM": "form_return_from", "TAGBODY": "form_tagbody", "GO": "form_go",
    "CATCH": "form_catch", "THROW": "form_throw", "UNWIND-PROTECT": "form_unwind_protect",
    "MULTIPLE-VALUE-CALL": "form_multiple_value_call",
    "MULTIPLE-VALUE-PROG1": "form_multiple_value_prog1", "THE": "form_the",
    "LOCALLY": "form_locally", "EVAL-WHEN": "form_eval_when",
    "LOAD-TIME-VALUE": "form_load_time_value", "PROGV": "form_progv",
    "HANDLER-BIND": "form_handler_bind", "DECLARE": "form_declare",
    "DESTRUCTURING-BIND": "form_destructuring_bind",
    "DEFUN": "form_defun", "DEFMACRO": "form_defmacro", "DEFVAR": "form_defvar",
    "DEFPARAMETER": "form_defparameter", "DEFCONSTANT": "form_defconstant",
    "DECLAIM": "form_declaim", "DEFINE-CONDITION": "form_define_condition",
    "IN-PACKAGE": "form_in_package", "DEFPACKAGE": "form_defpackage",
    "DEFSTRUCT": "form_defstruct", "DEFTYPE": "form_deftype",
    "DEFCLASS": "form_defclass", "DEFGENERIC": "form_defgeneric",
    "DEFMETHOD": "form_defmethod",
}

_IMPL_FORMS: dict[str, str] = {"%MACRO-LAMBDA": "form_macro_lambda"}
