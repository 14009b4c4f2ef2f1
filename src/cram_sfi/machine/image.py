"""The global environment of one analysis: functions, macros, specials, condition classes.

Definitions are made while loading source (on one concrete path), before any exploration forks,
so these tables are shared by every state of the analysis. Values of global variables are not
here: they live in each state's `globals` map, keyed by their symbol.
"""

from __future__ import annotations

from collections.abc import Callable

from cram_sfi.lisp.data import (
    COMMON_LISP,
    NIL,
    PackageRegistry,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
)
from cram_sfi.machine.builtins.registry import BUILTINS, LispError
from cram_sfi.machine.types import typep
from cram_sfi.machine.values import (
    Closure,
    ConditionClass,
    ConditionObject,
    IncompletePath,
    NativeFunction,
    SlotSpec,
)

_PACKAGE = cl_symbol("*PACKAGE*")


class Image:
    def __init__(self, registry: PackageRegistry | None = None):
        import cram_sfi.machine.builtins  # noqa: F401  (fills BUILTINS)
        import cram_sfi.machine.definitions  # noqa: F401  (fills PRIMITIVES with its own)
        import cram_sfi.machine.host  # noqa: F401  (registers the host's primitives)
        import cram_sfi.machine.reading  # noqa: F401  (its primitives)
        import cram_sfi.machine.sbcl  # noqa: F401  (what SBCL's packages do not model)
        from cram_sfi.machine.primitives import PRIMITIVES, SETF_PRIMITIVES

        self.registry = registry or PackageRegistry()
        self.functions: dict[object, object] = {}
        self.macros: dict[Symbol, object] = {}
        self.specials: set[Symbol] = set()
        # Global variables whose initial value depends on code that is not loaded (loading
        # their defvar forked): read before assigned, each is assumed (any value).
        self.unknown_globals: set[Symbol] = set()
        self.constants: dict[Symbol, object] = {NIL: NIL, T: T}
        self.condition_classes: dict[Symbol, ConditionClass] = {}
        self.gensym_counter = 0
        self._unknown_function_objects: dict[object, NativeFunction] = {}
        for name, builtin in BUILTINS.items():
            symbol = self.symbol_for(name)
            self.functions[symbol] = NativeFunction(symbol, builtin)
        for name, primitive in PRIMITIVES.items():
            symbol = self.symbol_for(name)
            self.functions[symbol] = NativeFunction(symbol, primitive)
        for name, primitive in SETF_PRIMITIVES.items():
            self.functions[("SETF", cl_symbol(name))] = NativeFunction(cl_symbol(name), primitive)
        self.specials.update({cl_symbol("*PACKAGE*"), cl_symbol("*PRINT-PRETTY*")})
        define_standard_conditions(self)
        self.compiler = None  # made on first use (get_compiler)
        self.model = None     # the worst-case model (cram_sfi.model), once installed
        self.classes: dict[Symbol, object] = {}     # defclass name -> clos.StandardClass
        # Superclasses named before any defclass defined them (clos._superclass).
        self.forward_classes: set = set()
        self.generics: dict[object, object] = {}    # function name -> clos.GenericFunction
        # defstruct :type list/vector name -> structures.StructureClass (no class, a type)
        self.typed_structures: dict[Symbol, object] = {}
        # accessor -> (template, variable): (accessor x) is the place `template` with x for
        # `variable` (typed structures' slots)
        self.place_aliases: dict[Symbol, tuple] = {}
        # accessor -> function of (form env) returning the list of the five values of
        # GET-SETF-EXPANSION (defsetf, define-setf-expander)
        self.setf_expanders: dict[Symbol, object] = {}
        self.symbol_macros: dict[Symbol, object] = {}    # define-symbol-macro
        self.compiler_macros: dict[object, object] = {}  # define-compiler-macro (never run)
        self.standard_macro_functions: dict[Symbol, object] = {}  # see language.macro_function
        self.type_expanders: dict[Symbol, object] = {}   # deftype name -> expander function
        self.type_expansions: dict[object, object] = {}  # type specifier -> what it stands for
        from cram_sfi.machine.clos import define_standard_classes

        define_standard_classes(self)
        # def-fact-group name -> (predicates, rules), as written (for action groundings)
        self.fact_groups: dict[Symbol, tuple] = {}
        # What compiling the analysed sources met (for load-time notes, explorer/notes.py):
        # calls of functions not defined when compiled (name -> first call form), and forms
        # that compiled into a compile-time error ((message, form), in order).
        self.calls_of_undefined: dict[object, object] = {}
        self.compile_problems: list[tuple[str, object]] = []
        # Calls of functions nobody defined, by name, over everything explored.
        self.unknown_calls: dict[object, int] = {}
        # Global variables nobody defines, read unbound (each got an assumed value), by name.
        self.assumed_globals: dict[Symbol, int] = {}
        # Top-level forms skipped while loading, for the loader's warnings (SkippedForm).
        self.skipped_forms: list[tuple] = []
        # While the sources load, conses are changed in place, and each change is kept here,
        # (cons, its car and cdr before), so that a top-level form left out can be undone
        # (explorer: Session.load_forms); None: conses are immutable (the prelude, analysis).
        self.cons_changes: list[tuple] | None = None
        # Whether code has asked a designator for an older member of its chain (first-desig,
        # newest-effective-designator): until then the state cache need not tell apart what
        # only those could show (cram_sfi.model.designators.chain_view).
        self.chain_history_observed = False
        # The names of the classes of a value of the model's own (a designator), most
        # specific first, for method dispatch and TYPEP: the model sets it (install_runtime).
        self.foreign_class_names: Callable[[object], list[Symbol]] = lambda value: []

    # -- names ----------------------------------------------------------------------------------

    def symbol_for(self, name: str) -> Symbol:
        """The symbol for a builtin's registered name: "CAR" (COMMON-LISP) or "PKG:NAME"."""
        if ":" not in name:
            return cl_symbol(name) if name in COMMON_LISP.external else impl_symbol(name)
        package_name, symbol_name = name.split(":", 1)
        if package_name == "SFI-IMPL":
            return impl_symbol(symbol_name)
        package = self.registry.define(package_name)
        symbol = package.intern(symbol_name)
        package.export(symbol)
        return symbol

    def cl(self, name: str) -> Symbol:
        return cl_symbol(name)

    def summarise(self, name: Symbol) -> None:
        """Let calls of the function `name` be summarised: a call whose inputs equal those of
        an earlier call that ran closed (one value, no fork, no signal, no effect on what
        existed before it) is replayed from it instead of run (the explorer's CallSummaries).
        For costly functions of their inputs alone, such as the Prolog engine's queries."""
        function = self.functions.get(name)
        if isinstance(function, Closure):
            function.info.summarised = True

    def next_gensym(self) -> int:
        self.gensym_counter += 1
        return self.gensym_counter

    def current_package(self, m):
        location = m.dyn.get(_PACKAGE)  # bound by LET or PROGV
        package = m.heap.get(location) if location is not None else m.globals.get(_PACKAGE)
        return package if package is not None else self.registry.cl_user

    # -- functions ------------------------------------------------------------------------------

    def function_object(self, name: object) -> object:
        """The value of (function name); an unknown name gives a stand-in that returns any value."""
        function = self.functions.get(name)
        if function is not None:
            return function
        stand_in = self._unknown_function_objects.get(name)
        if stand_in is None:
            from cram_sfi.machine.primitives import unknown_function_primitive

            stand_in = NativeFunction(name if isinstance(name, Symbol) else impl_symbol("?"),
                                      unknown_function_primitive(name))
            self._unknown_function_objects[name] = stand_in
        return stand_in

    def unknown_function_value(self, label: str) -> NativeFunction:
        """A function value nobody knows (an unknown value taken to be a function): calling it
        is calling an unknown function."""
        return self.function_object(impl_symbol(f"{label}.function"))

    def define_function(self, name: object, function: object) -> None:
        if isinstance(function, Closure) and function.info.name is None:
            function.info.name = name
        self.functions[name] = function

    def assumable_global(self, symbol: Symbol) -> bool:
        """Whether an unbound global variable may belong to code that is not loaded, so that
        its value is assumed (see packages_not_loaded_for). A variable of loaded code that is
        unbound is unbound."""
        return symbol in self.unknown_globals or bool(self.packages_not_loaded(symbol))

    def packages_not_loaded_for(self, operator: Symbol) -> list:
        """The packages of code that is not loaded which could define `operator`, an operator
        nobody defined. Empty: `operator` is simply undefined."""
        from cram_sfi.machine.language import is_fbound

        if is_fbound(self, operator):
            return []
        return self.packages_not_loaded(operator)

    def packages_not_loaded(self, symbol: Symbol) -> list:
        """The packages of code that is not loaded that `symbol` could belong to: its own
        package if it is a substitute's, else packages_never_defined."""
        package = symbol.package
        if package is not None and package.substitute:
            return [package]
        return self.packages_never_defined(symbol)

    def packages_never_defined(self, symbol: Symbol) -> list:
        """The packages nobody defined (of systems not found) that `symbol` could belong to:
        its own, else those its package uses (whose exports are unknown: reading a name they
        export interned it in the using package, where SBCL would have found theirs)."""
        package = symbol.package
        if package is None:
            return []
        if package.placeholder:
            return [package]
        return [used for used in package.use_list if used.placeholder]

    def action_property_keys(self, action_type: str) -> list[Symbol]:
        """The properties the grounding rules of an action type read (model/groundings.py)."""
        from cram_sfi.model.groundings import property_keys

        return property_keys(self.fact_groups, action_type)

    def constant_value(self, symbol: Symbol) -> object:
        return self.constants.get(symbol)

    # -- compiling ------------------------------------------------------------------------------

    def compiler_options(self, *, file_compilation: bool | None = None,
                         user_code: bool | None = None) -> None:
        compiler = self.get_compiler()
        if file_compilation is not None:
            compiler.file_compilation = file_compilation
        if user_code is not None:
            compiler.user_code = user_code

    def get_compiler(self):
        from cram_sfi.machine.compiler import Compiler

        if self.compiler is None:
            self.compiler = Compiler(self)
        return self.compiler

    def compile_toplevel(self, form: object, package, m):
        return self.get_compiler().compile_toplevel(form, package, m)

    # -- conditions -----------------------------------------------------------------------------

    def define_condition_class(self, name: Symbol, parent_names: list[Symbol],
                               slots: tuple[SlotSpec, ...] = (), report: object = None,
                               default_initargs: tuple = ()) -> ConditionClass:
        parents = tuple(self.condition_class(p) for p in parent_names) or (
            (self.condition_classes[cl_symbol("CONDITION")],)
            if name is not cl_symbol("CONDITION") else ())
        cls = ConditionClass(name, parents, slots, report=report,
                             default_initargs=default_initargs)
        cls.precedence = class_precedence_list(cls)
        self.condition_classes[name] = cls
        return cls

    def condition_class(self, name: Symbol) -> ConditionClass:
        cls = self.condition_classes.get(name)
        if cls is None:
            raise LispError("SIMPLE-ERROR", f"unknown condition type {name.qualified_name()}")
        return cls

    def condition_from_error(self, error: LispError) -> ConditionObject:
        name = self._condition_type_symbol(error.condition_type)
        cls = self.condition_classes.get(name) or self.condition_classes[cl_symbol("ERROR")]
        slots = {_slot_key("FORMAT-CONTROL"): error.message, _slot_key("FORMAT-ARGUMENTS"): NIL}
        for key, value in error.slots.items():
            slots[_slot_key(key.replace("_", "-"))] = value
        return ConditionObject(cls, slots)

    def _condition_type_symbol(self, type_name: str) -> Symbol:
        if ":" in type_name:
            return self.symbol_for(type_name)
        return cl_symbol(type_name)

    def run_concretely(self, m, function: object, args: tuple, purpose: str) -> object:
        """Call `function` on a copy of m's state to completion, on one path (macro expanders).

        Heap effects are kept (an expander may count in a global); a condition that escapes is
        raised as ExpansionError, a fork or limit as IncompletePath."""
        from cram_sfi.machine.machine import Machine
        from cram_sfi.machine.nodes import HALT, Apply

        state = m.snapshot(node=Apply(function, args), kont=HALT, env=(), handlers=None,
                           mv=None)
        result = Machine(self, m.solver, state).run(EXPANSION_STEP_LIMIT)
        if result.kind == "value":
            m.heap = result.state.heap
            m.globals = result.state.globals
            m.next_location = result.state.next_location
            return result.value
        if result.kind == "escaped":
            raise ExpansionError(result.condition)
        raise IncompletePath(f"{purpose}: " + (result.reason or "it depends on a symbolic value"
                             if result.kind != "budget" else "step limit reached"))

    def on_unhandled_error(self, m, condition: ConditionObject) -> None:
        """No handler took a non-local exit: the debugger (INVOKE-DEBUGGER when a
        *debugger-hook* is set). For us: the error escapes."""
        if m.special_is_bound(_DEBUGGER_HOOK) and m.special_value(_DEBUGGER_HOOK) is not NIL:
            m.apply(self.functions[cl_symbol("INVOKE-DEBUGGER")], (condition,))
            return
        m.stop_escaped(condition)

    # -- types ----------------------------------------------------------------------------------

    def extra_typep(self, value: object, spec: object) -> bool | None:
        """typep for CLOS classes; None when `spec` names none."""
        cls = self.classes.get(spec)
        if cls is None:
            return None
        from cram_sfi.machine.clos import class_typep

        return class_typep(self, value, cls)

    def typep(self, m, value: object, spec: object) -> bool:
        return typep(self, m, value, spec)


EXPANSION_STEP_LIMIT = 10_000_000
_DEBUGGER_HOOK = cl_symbol("*DEBUGGER-HOOK*")


class ExpansionError(Exception):
    """A macro expander signalled a condition that no handler took."""

    def __init__(self, condition: ConditionObject):
        super().__init__("macro expansion failed")
        self.condition = condition


def _slot_key(name: str) -> Symbol:
    """Condition slots are keyed by the keyword of their initarg name (see make_condition)."""
    from cram_sfi.lisp.data import keyword

    return keyword(name)


def class_precedence_list(cls: ConditionClass) -> tuple[ConditionClass, ...]:
    """The class precedence list by the CLHS 4.3.5 topological sort."""
    classes: list[ConditionClass] = []
    pending = [cls]
    while pending:
        current = pending.pop()
        if current not in classes:
            classes.append(current)
            pending.extend(current.parents)
    constraints: set[tuple[int, int]] = set()
    for current in classes:
        chain = [current, *current.parents]
        for before, after in zip(chain, chain[1:], strict=False):
            constraints.add((id(before), id(after)))
    result: list[ConditionClass] = []
    remaining = list(classes)
    while remaining:
        candidates = [c for c in remaining
                      if not any((id(o), id(c)) in constraints for o in remaining if o is not c)]
        if not candidates:
            raise LispError("SIMPLE-ERROR",
                            f"inconsistent superclasses for {cls.name.qualified_name()}")
        chosen = _rightmost_subclass_choice(candidates, result)
        result.append(chosen)
        remaining.remove(chosen)
    return tuple(result)


def _rightmost_subclass_choice(candidates: list[ConditionClass],
                               so_far: list[ConditionClass]) -> ConditionClass:
    if len(candidates) == 1:
        return candidates[0]
    for placed in reversed(so_far):
        for candidate in candidates:
            if candidate in placed.parents:
                return candidate
    return candidates[0]


_STANDARD_CONDITIONS: list[tuple[str, list[str], list[tuple[str, str]]]] = [
    # (name, parents, [(slot initarg name, reader)])
    ("CONDITION", [], []),
    ("SERIOUS-CONDITION", ["CONDITION"], []),
    ("ERROR", ["SERIOUS-CONDITION"], []),
    ("WARNING", ["CONDITION"], []),
    ("STYLE-WARNING", ["WARNING"], []),
    ("STORAGE-CONDITION", ["SERIOUS-CONDITION"], []),
    ("SIMPLE-CONDITION", ["CONDITION"], [("FORMAT-CONTROL", "SIMPLE-CONDITION-FORMAT-CONTROL"),
                                         ("FORMAT-ARGUMENTS",
                                          "SIMPLE-CONDITION-FORMAT-ARGUMENTS")]),
    ("SIMPLE-ERROR", ["SIMPLE-CONDITION", "ERROR"], []),
    ("SIMPLE-WARNING", ["SIMPLE-CONDITION", "WARNING"], []),
    ("TYPE-ERROR", ["ERROR"], [("DATUM", "TYPE-ERROR-DATUM"),
                               ("EXPECTED-TYPE", "TYPE-ERROR-EXPECTED-TYPE")]),
    ("SIMPLE-TYPE-ERROR", ["SIMPLE-CONDITION", "TYPE-ERROR"], []),
    ("PROGRAM-ERROR", ["ERROR"], []),
    ("CONTROL-ERROR", ["ERROR"], []),
    ("CELL-ERROR", ["ERROR"], [("NAME", "CELL-ERROR-NAME")]),
    ("UNBOUND-VARIABLE", ["CELL-ERROR"], []),
    ("UNDEFINED-FUNCTION", ["CELL-ERROR"], []),
    ("UNBOUND-SLOT", ["CELL-ERROR"], [("INSTANCE", "UNBOUND-SLOT-INSTANCE")]),
    ("ARITHMETIC-ERROR", ["ERROR"], [("OPERATION", "ARITHMETIC-ERROR-OPERATION"),
                                     ("OPERANDS", "ARITHMETIC-ERROR-OPERANDS")]),
    ("DIVISION-BY-ZERO", ["ARITHMETIC-ERROR"], []),
    ("FLOATING-POINT-OVERFLOW", ["ARITHMETIC-ERROR"], []),
    ("FLOATING-POINT-UNDERFLOW", ["ARITHMETIC-ERROR"], []),
    ("FLOATING-POINT-INEXACT", ["ARITHMETIC-ERROR"], []),
    ("FLOATING-POINT-INVALID-OPERATION", ["ARITHMETIC-ERROR"], []),
    ("PACKAGE-ERROR", ["ERROR"], [("PACKAGE", "PACKAGE-ERROR-PACKAGE")]),
    ("PARSE-ERROR", ["ERROR"], []),
    ("STREAM-ERROR", ["ERROR"], [("STREAM", "STREAM-ERROR-STREAM")]),
    ("END-OF-FILE", ["STREAM-ERROR"], []),
    ("READER-ERROR", ["PARSE-ERROR", "STREAM-ERROR"], []),
    ("FILE-ERROR", ["ERROR"], [("PATHNAME", "FILE-ERROR-PATHNAME")]),
    ("PRINT-NOT-READABLE", ["ERROR"], [("OBJECT", "PRINT-NOT-READABLE-OBJECT")]),
]


def define_standard_conditions(image: Image) -> None:
    from cram_sfi.lisp.data import keyword

    for name, parents, slots in _STANDARD_CONDITIONS:
        specs = tuple(SlotSpec(keyword(initarg), (keyword(initarg),), None,
                               (cl_symbol(reader),)) for initarg, reader in slots)
        image.define_condition_class(cl_symbol(name), [cl_symbol(p) for p in parents], specs)
        for spec in specs:
            for reader in spec.readers:
                image.functions[reader] = slot_reader(reader, spec.name)


def slot_reader(reader: Symbol, slot: Symbol) -> NativeFunction:
    from cram_sfi.machine.machine import Primitive

    def read_slot(m, args, node) -> None:
        (condition,) = args
        if not isinstance(condition, ConditionObject) or slot not in condition.slots:
            raise LispError("SIMPLE-ERROR",
                            f"{reader.name}: the slot {slot.name} is unbound or missing")
        m.value = condition.slots[slot]
        m.mv = None

    return NativeFunction(reader, Primitive(reader.name, read_slot, 1, 1))

