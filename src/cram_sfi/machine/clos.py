"""CLOS as plan code uses it: defclass, make-instance, slots, generic functions with the
standard method combination (around, before, primary with call-next-method, after).

Classes and generic functions are definitions (made while loading, shared by all states);
an instance's slots live in the heap, so each forked state sees its own.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from functools import partial

import immutables

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Complex,
    Cons,
    LispVector,
    Package,
    Pathname,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.machine.builtins.numbers import FIXNUM_LIMIT
from cram_sfi.machine.builtins.random_states import RandomState
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.nodes import Apply
from cram_sfi.machine.shapes import NeedsShape, shaped_arguments, take_shape
from cram_sfi.machine.streams import LispStream
from cram_sfi.machine.values import (
    Closure,
    ConditionObject,
    IncompletePath,
    Location,
    NativeFunction,
    SlotSpec,
)
from cram_sfi.solver.terms import Sym, is_opaque


@dataclass(eq=False)
class StandardClass:
    name: Symbol
    parents: tuple = ()
    slots: tuple[SlotSpec, ...] = ()
    precedence: tuple = ()
    default_initargs: tuple = ()

    def all_slots(self) -> list[SlotSpec]:
        seen: dict[Symbol, SlotSpec] = {}
        for cls in self.precedence:
            for slot in getattr(cls, "slots", ()):
                seen.setdefault(slot.name, slot)
        return list(seen.values())

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<STANDARD-CLASS {prin1_to_string(self.name)}>"


@dataclass(frozen=True, eq=False, slots=True)
class Instance:
    """A CLOS object: its class and the heap location of its slots (an immutables.Map)."""

    cls: StandardClass
    location: Location

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<{prin1_to_string(self.cls.name)} {{{self.location}}}>"


@dataclass(frozen=True, eq=False)
class Method:
    qualifier: str                  # "primary" "before" "after" "around", or "other"
    specializers: tuple             # per required argument: a class name symbol or ("eql", x)
    function: object                # (lambda (args next) ...)
    qualifiers: tuple = ()          # as written (for other method combinations)
    generic: object = None          # the name of its generic function, once added
    lambda_list: object = NIL       # without specializers

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        name = self.generic[1] if isinstance(self.generic, tuple) else self.generic
        specializers = " ".join(prin1_to_string(s if isinstance(s, Symbol) else
                                                lisp_list([cl_symbol("EQL"), s[1]]))
                                for s in self.specializers)
        return f"#<STANDARD-METHOD {prin1_to_string(name)} ({specializers})>"


@dataclass(eq=False)
class GenericFunction:
    name: object
    methods: list[Method] = field(default_factory=list)
    # None: the standard method combination; else (name, options) of DEFINE-METHOD-COMBINATION
    combination: tuple | None = None

    def add(self, method: Method) -> None:
        self.remove(method.qualifiers, method.specializers)
        self.methods.append(method)

    def remove(self, qualifiers: tuple, specializers: tuple) -> None:
        self.methods = [m for m in self.methods
                        if not (m.qualifiers == qualifiers
                                and _same_specializers(m.specializers, specializers))]

    def find(self, qualifiers: tuple, specializers: tuple) -> Method | None:
        return next((m for m in self.methods if m.qualifiers == qualifiers
                     and _same_specializers(m.specializers, specializers)), None)


def _same_specializers(these: tuple, those: tuple) -> bool:
    from cram_sfi.machine.builtins.predicates import is_eql

    return len(these) == len(those) and all(
        a is b or (isinstance(a, tuple) and isinstance(b, tuple) and is_eql(a[1], b[1]))
        for a, b in zip(these, those, strict=True))


STANDARD_OBJECT = cl_symbol("STANDARD-OBJECT")


@dataclass(eq=False)
class BuiltInClass:
    """A class of the standard that is no defclass: INTEGER, CONS, HASH-TABLE, STANDARD-CLASS...
    (`metaclass` is the name of the class it is an instance of)."""

    name: Symbol
    metaclass: str = "BUILT-IN-CLASS"

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<{self.metaclass} {prin1_to_string(self.name)}>"


# The classes of COMMON-LISP that FIND-CLASS knows besides the condition types, defclasses
# and STRUCTURE-OBJECT, with their metaclass (BUILT-IN-CLASS unless said).
_STANDARD_CLASSES = {
    **dict.fromkeys(
        "ARRAY BASE-STRING BIGNUM BIT-VECTOR BROADCAST-STREAM CHARACTER COMPLEX "
        "CONCATENATED-STREAM CONS DOUBLE-FLOAT ECHO-STREAM FILE-STREAM FIXNUM FLOAT FUNCTION "
        "HASH-TABLE INTEGER LIST LOGICAL-PATHNAME NULL NUMBER PACKAGE PATHNAME RANDOM-STATE "
        "RATIO RATIONAL READTABLE REAL SEQUENCE SIMPLE-ARRAY SIMPLE-BASE-STRING "
        "SIMPLE-BIT-VECTOR SIMPLE-STRING SIMPLE-VECTOR SINGLE-FLOAT STREAM STRING "
        "STRING-STREAM SYMBOL SYNONYM-STREAM T TWO-WAY-STREAM VECTOR".split(),
        "BUILT-IN-CLASS"),
    **dict.fromkeys("BUILT-IN-CLASS CLASS METHOD METHOD-COMBINATION STANDARD-CLASS "
                    "STANDARD-METHOD STRUCTURE-CLASS".split(), "STANDARD-CLASS"),
    **dict.fromkeys("GENERIC-FUNCTION STANDARD-GENERIC-FUNCTION".split(),
                    "FUNCALLABLE-STANDARD-CLASS"),
    "RESTART": "STRUCTURE-CLASS",
}


def define_standard_classes(image) -> None:
    """FIND-CLASS of every class of the standard gives a class object."""
    from cram_sfi.machine.structures import structure_object_class

    for name, metaclass in _STANDARD_CLASSES.items():
        image.classes[cl_symbol(name)] = BuiltInClass(cl_symbol(name), metaclass)
    _standard_object(image)
    structure_object_class(image)


def class_typep(image, value: object, cls: object) -> bool:
    """Is `value` an instance of the class `cls` (or of a subclass)?"""
    if isinstance(value, Instance) and not isinstance(cls, BuiltInClass):
        return cls in value.cls.precedence
    return cls.name in class_precedence_names(image, value)


# -- classes ------------------------------------------------------------------------------------

def define_class(image, form: Cons, thunks: tuple) -> Symbol:
    """Run-time part of (defclass name (parent...) (slot...) option...)."""
    from cram_sfi.machine.conditions import _option, _options, _pairs

    parts = list(iter_list(form.cdr))
    name, parent_names = parts[0], list(iter_list(parts[1]))
    remaining = list(thunks)
    slots = []
    for slot in iter_list(parts[2]) if len(parts) > 2 else []:
        slot_name = slot.car if isinstance(slot, Cons) else slot
        options = list(iter_list(slot.cdr)) if isinstance(slot, Cons) else []
        initform = remaining.pop(0) if _option(options, "INITFORM") is not None else None
        readers = tuple(_options(options, "READER") + _options(options, "ACCESSOR"))
        slots.append(SlotSpec(slot_name, tuple(_options(options, "INITARG")), initform, readers))
        for writer in _options(options, "WRITER"):
            _add_writer(image, _writer_key(writer), slot_name, name)
        for accessor in _options(options, "ACCESSOR"):
            _add_writer(image, ("SETF", accessor), slot_name, name)
    default_initargs = ()
    for option in parts[3:]:
        if isinstance(option, Cons) and option.car is keyword("DEFAULT-INITARGS"):
            default_initargs = tuple(_pairs(list(iter_list(option.cdr))))
    parents = tuple(_superclass(image, p) for p in parent_names)
    for parent in parents:
        _check_superclass(parent, name)
    cls = StandardClass(name, parents or (_standard_object(image),), tuple(slots),
                        default_initargs=default_initargs)
    cls.precedence = _precedence(cls)
    forward = image.classes.get(name)
    image.classes[name] = cls
    if forward in image.forward_classes:
        _replace_forward_class(image, forward, cls)
    for spec in slots:
        for reader in spec.readers:
            generic_function(image, reader).add(
                Method("primary", (name,), _native(reader, partial(_read_slot, spec.name))))
    return name


def _check_superclass(parent, name: Symbol) -> None:
    """A standard class cannot inherit from a built-in class or a structure (SBCL's
    INVALID-SUPERCLASS, an error)."""
    metaclass = _metaclass(parent)
    if metaclass in (None, "STANDARD-CLASS"):
        return
    raise LispError("SIMPLE-ERROR", f"The class {_label(parent.name)} was specified as "
                    f"a superclass of the class {_label(name)}, but the metaclass "
                    f"{metaclass} is not compatible with STANDARD-CLASS.")


def _standard_object(image) -> StandardClass:
    return root_class(image, STANDARD_OBJECT, StandardClass)


def root_class(image, name: Symbol, make):
    """The class `name` at the root of a hierarchy (STANDARD-OBJECT, STRUCTURE-OBJECT), made
    with `make` on first use."""
    cls = image.classes.get(name)
    if cls is None:
        cls = make(name)
        cls.precedence = (cls,)
        image.classes[name] = cls
    return cls


def _precedence(cls: StandardClass) -> tuple:
    from cram_sfi.machine.image import class_precedence_list

    return class_precedence_list(cls)


def _superclass(image, name: object):
    """A superclass named in a defclass: a class nobody has defined yet is forward-referenced,
    as in SBCL (a library not loaded, say): an empty class until a defclass defines it (then
    the defclass replaces it, and `image.forward_classes` keeps only what is still forward)."""
    if isinstance(name, Symbol) and name not in image.classes \
            and name not in image.condition_classes:
        forward = StandardClass(name, (_standard_object(image),), ())
        forward.precedence = _precedence(forward)
        image.classes[name] = forward
        image.forward_classes.add(forward)
    return find_class(image, name)


def _replace_forward_class(image, forward: StandardClass, cls: StandardClass) -> None:
    """A forward-referenced class is defined at last: its subclasses now inherit from it."""
    image.forward_classes.discard(forward)
    changed = [other for other in image.classes.values()
               if isinstance(other, StandardClass) and forward in other.precedence]
    for other in changed:
        other.parents = tuple(cls if parent is forward else parent for parent in other.parents)
    for other in changed:
        other.precedence = _precedence(other)


def find_class(image, name: object):
    if isinstance(name, StandardClass):
        return name
    cls = image.classes.get(name) or image.condition_classes.get(name)
    if cls is None:
        raise LispError("SIMPLE-ERROR", f"there is no class named {_label(name)}")
    return cls


def _label(name: object) -> str:
    return name.qualified_name() if isinstance(name, Symbol) else repr(name)


def _writer_key(writer: object) -> object:
    """:writer names a function: a symbol, or (setf name)."""
    from cram_sfi.machine.compiler import function_key

    return function_key(writer)


def _add_writer(image, writer_name: object, slot: Symbol, class_name: Symbol) -> None:
    generic_function(image, writer_name).add(
        Method("primary", (T, class_name), _native(writer_name, partial(_write_slot, slot))))


def _native(name: object, function) -> NativeFunction:
    from cram_sfi.machine.machine import Primitive

    label = name if isinstance(name, Symbol) else name[1]
    return NativeFunction(label, Primitive(label.name, function, 2, 2))


def _read_slot(slot: Symbol, m, args, node) -> None:
    arguments, _next = args
    m.value = slot_value(m, next(iter_list(arguments)), slot)
    m.mv = None


def _write_slot(slot: Symbol, m, args, node) -> None:
    arguments, _next = args
    new, instance = list(iter_list(arguments))[:2]
    set_slot_value(m, instance, slot, new)
    m.value = new
    m.mv = None


# -- instances ------------------------------------------------------------------------------

def make_instance(m, cls: StandardClass, initargs: list, then) -> None:
    """A new instance of `cls` from initargs and initforms; then `then(m, instance)`."""
    from cram_sfi.machine.conditions import fill_initforms, initial_slots

    _, slots, pending = initial_slots(cls, initargs, "MAKE-INSTANCE")
    fill_initforms(m, slots, pending, partial(_instance_made, cls, then))


def _instance_made(cls, then, m, slots: dict) -> None:
    then(m, Instance(cls, m.allocate(immutables.Map(slots))))


def slot_value(m, instance: object, slot: Symbol) -> object:
    if isinstance(instance, ConditionObject):
        for key, value in instance.slots.items():
            if key is slot or (isinstance(key, Symbol) and key.name == slot.name):
                return value
    elif isinstance(instance, Instance):
        slots = m.heap[instance.location]
        if slot in slots:
            return slots[slot]
        if any(cls in m.image.forward_classes for cls in instance.cls.precedence):
            return _unknown_slot(m, instance, slot, slots)
        if any(spec.name is slot for spec in instance.cls.all_slots()):
            raise LispError("UNBOUND-SLOT", f"the slot {slot.name} is unbound", NAME=slot,
                            INSTANCE=instance)
    elif type(instance) is Sym:
        raise IncompletePath(f"SLOT-VALUE {slot.name} of a symbolic value")
    raise LispError("SIMPLE-ERROR", f"the object has no slot named {slot.name}")


def _unknown_slot(m, instance: Instance, slot: Symbol, slots: immutables.Map) -> Sym:
    """A slot no loaded class defines, of an instance of a class with a superclass nobody
    defined: that superclass's slot, of any value, the same at every read until set."""
    value = m.fresh("object", slot.name)
    m.heap = m.heap.set(instance.location, slots.set(slot, value))
    return value


def set_slot_value(m, instance: object, slot: Symbol, value: object) -> None:
    if not isinstance(instance, Instance):
        if type(instance) is Sym:
            raise IncompletePath(f"setting slot {slot.name} of a symbolic value")
        raise LispError("SIMPLE-ERROR", f"cannot set the slot {slot.name} of this object")
    m.heap = m.heap.set(instance.location, m.heap[instance.location].set(slot, value))


# -- generic functions -------------------------------------------------------------------------

def generic_function(image, name: object) -> GenericFunction:
    """The generic function `name`, made (and installed as the function) on first use."""
    existing = image.generics.get(name)
    if existing is not None:
        return existing
    from cram_sfi.machine.machine import Primitive

    generic = GenericFunction(name)
    image.generics[name] = generic
    label = name if isinstance(name, Symbol) else name[1]
    image.functions[name] = NativeFunction(label, Primitive(label.name,
                                                            partial(_dispatch, generic), 0, None))
    return generic


def _dispatch(generic: GenericFunction, m, args, node) -> None:
    args = shaped_arguments(m.heap, args)
    for position, arg in enumerate(args):
        if is_opaque(arg):
            cases = _dispatch_cases(m.image, generic, position)
            if cases:
                need = NeedsShape(arg, "INSTANCE", _label(generic.name), cases)
                take_shape(m, need, Apply(m.image.functions[generic.name], args), m.heap)
                return
    applicable = applicable_methods(m.image, generic, args)
    if generic.combination is not None:
        runner = m.image.functions[m.image.symbol_for("SFI-IMPL:RUN-METHOD-COMBINATION")]
        name, options = generic.combination
        m.apply(runner, (m.image.functions[generic.name], lisp_list(applicable), name,
                         options, lisp_list(args)), node)
        return
    by_kind = {kind: [method.function for method in applicable if method.qualifier == kind]
               for kind in ("around", "before", "primary", "after")}
    if not by_kind["primary"] and not by_kind["around"]:
        no_applicable_method(m, generic, args, node)
        return
    by_kind["after"].reverse()
    runner = m.image.functions[m.image.symbol_for("SFI-IMPL:RUN-STANDARD-COMBINATION")]
    m.apply(runner, tuple(lisp_list(by_kind[kind]) for kind in
                          ("around", "before", "primary", "after")) + (lisp_list(args),), node)


def of_unknown_class(m, args) -> bool:
    """Is one of `args` an instance of a class with a superclass nobody defined? Then methods
    of the library that defines it may apply where no loaded method does."""
    forward = m.image.forward_classes
    return bool(forward) and any(
        isinstance(arg, Instance) and any(cls in forward for cls in arg.cls.precedence)
        for arg in args)


_LIST_CLASSES = frozenset({"LIST", "CONS", "NULL", "SEQUENCE"})
_NUMBER_CLASSES = frozenset({"NUMBER", "REAL", "FLOAT", "DOUBLE-FLOAT", "SINGLE-FLOAT",
                             "RATIONAL", "RATIO"})
_INTEGER_CLASSES = frozenset({"INTEGER", "FIXNUM", "BIGNUM"})


def _dispatch_cases(image, generic: GenericFunction, position: int) -> tuple:
    """The shapes a value of unknown shape may take, as the methods of `generic` tell them
    apart at argument `position`: an instance of an unknown subclass of each class a method
    is specialised on, a list or a number where one is, and an instance of a class nothing
    loaded knows. Empty: no method looks at that argument."""
    classes = []
    for method in generic.methods:
        if position >= len(method.specializers):
            continue
        specializer = method.specializers[position]
        if specializer is T or specializer in classes:
            continue
        if isinstance(specializer, tuple):
            raise IncompletePath(f"method dispatch of {_label(generic.name)} on a value of "
                                 "unknown shape (an EQL specializer)")
        classes.append(specializer)
    if not classes:
        return ()
    cases: list = [("INSTANCE", None)]
    for name in classes:
        cls = image.classes.get(name)
        if isinstance(cls, StandardClass):
            cases.append(("INSTANCE", cls))
        elif name.name in _LIST_CLASSES and name.package is T.package:
            cases.extend(case for case in ("NIL", "CONS") if case not in cases)
        elif name.name in _NUMBER_CLASSES | _INTEGER_CLASSES and name.package is T.package:
            case = "INTEGER" if name.name in _INTEGER_CLASSES else "REAL"
            if case not in cases:
                cases.append(case)
        elif name.name != "STANDARD-OBJECT":
            raise IncompletePath(f"method dispatch of {_label(generic.name)} on a value of "
                                 f"unknown shape (a method specialised on {_label(name)})")
    return tuple(cases)


def unknown_subclass(image, parent: StandardClass | None) -> StandardClass:
    """A class nothing loaded defines, below `parent` (None: below STANDARD-OBJECT only): what
    an object of unknown shape is an instance of, when a method is chosen for it. It counts
    as forward-referenced, so its slots are unknown (see `slot_value`)."""
    key = ("unknown subclass", parent)
    known = image.classes.get(key)
    if known is None:
        label = f"unknown subclass of {parent.name.name}" if parent else "unknown class"
        known = StandardClass(Symbol(label.upper(), None), (parent or _standard_object(image),),
                              ())
        known.precedence = _precedence(known)
        image.classes[key] = known
        image.forward_classes.add(known)
    return known


def no_applicable_method(m, generic: GenericFunction, args: tuple, node) -> None:
    """(apply #'no-applicable-method generic-function args); its default method signals.
    For an instance of a class with an undefined superclass, a method of the library not
    loaded may apply: the call is one of an unknown function."""
    if of_unknown_class(m, args):
        m.call_unknown(("METHOD", generic.name), args)
        return
    if generic.name is _NO_APPLICABLE_METHOD:
        raise LispError("ERROR", f"no applicable method for {_label(args[0].name)} "
                        f"on these arguments" if isinstance(args[0], NativeFunction) else
                        "no applicable method")
    m.apply(m.image.functions[_NO_APPLICABLE_METHOD], (m.image.functions[generic.name], *args),
            node)


_NO_APPLICABLE_METHOD = cl_symbol("NO-APPLICABLE-METHOD")


def applicable_methods(image, generic: GenericFunction, args: tuple) -> list[Method]:
    """The methods of `generic` applicable to `args`, most specific first."""
    ranked = [(method, _specificity(image, method, args)) for method in generic.methods]
    ranked = [(method, rank) for method, rank in ranked if rank is not None]
    ranked.sort(key=lambda pair: pair[1])
    return [method for method, _ in ranked]


def _specificity(image, method: Method, args: tuple) -> tuple | None:
    """Ranks per argument (lower: more specific), or None when the method does not apply."""
    if len(args) < len(method.specializers):
        return None
    ranks = []
    for specializer, arg in zip(method.specializers, args, strict=False):
        if isinstance(specializer, tuple):
            from cram_sfi.machine.builtins.predicates import is_eql

            if type(arg) is Sym:
                raise IncompletePath("method dispatch on a symbolic value (an EQL specializer)")
            if not is_eql(arg, specializer[1]):
                return None
            ranks.append(-1)
            continue
        if specializer is T:
            ranks.append(1_000)
            continue
        if type(arg) is Sym:
            raise IncompletePath(f"method dispatch on a symbolic value "
                                 f"(a method specialised on {_label(specializer)})")
        names = class_precedence_names(image, arg)
        if specializer not in names:
            return None
        ranks.append(names.index(specializer))
    return tuple(ranks)


def class_precedence_names(image, value: object) -> list[Symbol]:
    if isinstance(value, Instance | ConditionObject):
        return [cls.name for cls in value.cls.precedence] + [T]
    names = _builtin_precedence(value)
    if not names:
        return [*image.foreign_class_names(value), T]
    return [cl_symbol(name) for name in names] + [T]


def _builtin_precedence(value: object) -> list[str]:
    if isinstance(value, Method):
        return ["STANDARD-METHOD", "METHOD", "STANDARD-OBJECT"]
    metaclass = _metaclass(value)
    if metaclass is not None:
        return [metaclass, "CLASS", "STANDARD-OBJECT"]
    if isinstance(value, Symbol):
        return ["NULL", "SYMBOL", "LIST", "SEQUENCE"] if value is NIL else ["SYMBOL"]
    if isinstance(value, bool):
        return []
    if isinstance(value, int):
        size = "FIXNUM" if -FIXNUM_LIMIT <= value < FIXNUM_LIMIT else "BIGNUM"
        return [size, "INTEGER", "RATIONAL", "REAL", "NUMBER"]
    if isinstance(value, Complex):
        return ["COMPLEX", "NUMBER"]
    if isinstance(value, RandomState):
        return ["RANDOM-STATE", "STRUCTURE-OBJECT"]
    if isinstance(value, Fraction):
        return ["RATIO", "RATIONAL", "REAL", "NUMBER"]
    if isinstance(value, float):
        kind = "SINGLE-FLOAT" if isinstance(value, SingleFloat) else "DOUBLE-FLOAT"
        return [kind, "FLOAT", "REAL", "NUMBER"]
    if isinstance(value, str):
        return ["STRING", "VECTOR", "ARRAY", "SEQUENCE"]
    if isinstance(value, Cons):
        return ["CONS", "LIST", "SEQUENCE"]
    if isinstance(value, Char):
        return ["CHARACTER"]
    if isinstance(value, LispVector):
        return ["SIMPLE-VECTOR", "VECTOR", "ARRAY", "SEQUENCE"]
    if isinstance(value, NativeFunction) and _is_generic(value):
        return ["STANDARD-GENERIC-FUNCTION", "GENERIC-FUNCTION", "FUNCTION"]
    if isinstance(value, Closure | NativeFunction):
        return ["FUNCTION"]
    if type(value).__name__ == "HashTable":
        return ["HASH-TABLE"]
    from cram_sfi.machine.builtins.arrays import array_class_names, is_other_array

    if is_other_array(value):
        return array_class_names(value)
    if isinstance(value, LispStream):
        return list(value.class_names)
    if isinstance(value, Pathname):
        return ["LOGICAL-PATHNAME", "PATHNAME"] if isinstance(value.host, str) else ["PATHNAME"]
    if isinstance(value, Package):
        return ["PACKAGE"]
    return []


def _is_generic(function: NativeFunction) -> bool:
    implementation = getattr(function.implementation, "function", None)
    return isinstance(implementation, partial) and implementation.func is _dispatch


def _metaclass(value: object) -> str | None:
    """The name of the class of a class object, or None for other values."""
    from cram_sfi.machine.structures import StructureClass

    if isinstance(value, StandardClass):
        return "STANDARD-CLASS"
    if isinstance(value, BuiltInClass):
        return value.metaclass
    if isinstance(value, StructureClass):
        return "STRUCTURE-CLASS"
    return None


def add_method(image, name: object, qualifiers: list, specializers: list,
               function: object, lambda_list: object = NIL) -> Method:
    generic = generic_function(image, name)
    qualifier = _standard_role(qualifiers)
    if generic.combination is None and qualifier == "other":
        raise LispError("SIMPLE-ERROR", f"invalid method qualifiers {qualifiers!r} for the "
                        "standard method combination")
    specs = tuple(("eql", s.cdr.car) if isinstance(s, Cons) else s for s in specializers)
    method = Method(qualifier, specs, function, tuple(qualifiers), name, lambda_list)
    generic.add(method)
    return method


def _standard_role(qualifiers: list) -> str:
    """The method's role in the standard method combination ("other": it has none)."""
    if not qualifiers:
        return "primary"
    if len(qualifiers) == 1 and isinstance(qualifiers[0], Symbol) and qualifiers[0].is_keyword:
        return {"BEFORE": "before", "AFTER": "after", "AROUND": "around"}.get(
            qualifiers[0].name, "other")
    return "other"
