"""defstruct: structure classes, their instances, and the functions a definition makes.

`(defstruct ...)` is expanded into ordinary definitions (constructors, accessors and their
setf functions, predicate, copier) over three primitives: %MAKE-STRUCTURE, %STRUCTURE-REF and
%STRUCTURE-SET. The class is made when the form is expanded, as SBCL's compiler does, so that
a later `(:include name)` in the same file knows its slots. An instance is a CLOS `Instance`
whose slots live in the heap, so an accessor's setf is seen through every reference, and each
forked state sees its own. Structures of `:type list` or `:type vector` are plain lists and
vectors, with accessors over NTH and ELT that SETF sees through (place aliases, setf.py).
Printing a structure needs its slots from the heap: printers pass values through `printable`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import immutables

from cram_sfi.lisp.data import (
    NIL,
    Cons,
    LispVector,
    Symbol,
    T,
    cl_symbol,
    impl_symbol,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.machine.builtins.arrays import resolved
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.clos import Instance, root_class
from cram_sfi.machine.primitives import primitive
from cram_sfi.machine.values import SlotSpec

STRUCTURE_OBJECT = cl_symbol("STRUCTURE-OBJECT")
(QUOTE, DEFUN, PROGN, LIST, VECTOR, THE, FUNCTION, SETF, NTH, ELT, TYPEP, AND, CONSP, EQ,
 VECTORP, KEY, DEFMETHOD, FUNCALL) = (
    cl_symbol(name) for name in (
        "QUOTE", "DEFUN", "PROGN", "LIST", "VECTOR", "THE", "FUNCTION", "SETF", "NTH", "ELT",
        "TYPEP", "AND", "CONSP", "EQ", "VECTORP", "&KEY", "DEFMETHOD", "FUNCALL"))
LAMBDA_KEYWORDS = {cl_symbol(name) for name in ("&OPTIONAL", "&REST", "&KEY", "&AUX", "&BODY",
                                                "&ALLOW-OTHER-KEYS")}


@dataclass(eq=False)
class StructureClass:
    """A structure type: its slots (the included ones first), in order."""

    name: Symbol
    parent: StructureClass | None = None
    slots: tuple[SlotSpec, ...] = ()
    precedence: tuple = ()
    descriptions: tuple[StructureSlot, ...] = ()
    constructor: Symbol | None = None  # the keyword constructor (#S uses it), if any
    representation: object = None      # None (a structure object), LIST or VECTOR
    # A typed structure's elements: NIL or 0 (an :initial-offset place), a name (:named), or the
    # StructureSlot stored there.
    layout: tuple = ()

    def all_slots(self) -> tuple[SlotSpec, ...]:
        return self.slots

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#<STRUCTURE-CLASS {prin1_to_string(self.name)}>"


@dataclass(frozen=True)
class StructureSlot:
    """A slot as defstruct declares it (with the initform as written)."""

    name: Symbol
    initform: object = None  # None: no initform
    type: object = T
    read_only: bool = False


@dataclass(frozen=True, eq=False, slots=True)
class StructureInstance(Instance):
    """An instance of a structure class (printed as #S(...) by `printable`)."""

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import prin1_to_string

        return f"#S({prin1_to_string(self.cls.name)})"


def structure_object_class(image) -> StructureClass:
    return root_class(image, STRUCTURE_OBJECT, StructureClass)


# -- expanding a definition -----------------------------------------------------------------

@dataclass
class _Options:
    name: Symbol
    package: object                                  # where the made names are interned
    conc_name: str
    constructors: list = field(default_factory=list)  # (name, boa lambda list or None)
    copier: Symbol | None = None
    predicate: Symbol | None = None
    include: tuple = ()                              # (parent name, slot overrides...)
    printer: tuple | None = None                     # (option name, function form)
    representation: object = None
    named: bool = False
    offset: int = 0


def expand_defstruct(image, form: Cons, package) -> object:
    """(defstruct name-and-options [doc] slot-description...) -> the definitions."""
    from cram_sfi.machine.compiler import CompileError, _proper

    parts = _proper(form.cdr, form)
    if not parts:
        raise CompileError("DEFSTRUCT: expected (defstruct name-and-options slot...)")
    options = _parse_options(parts[0], package)
    descriptions = [d for d in parts[1:] if not isinstance(d, str)]
    cls = _make_class(image, options, descriptions)
    definitions = [*(_constructor(cls, name, boa) for name, boa in options.constructors),
                   *_accessors(cls, options)]
    obj = impl_symbol("OBJECT")
    if options.predicate is not None and _name_position(cls) is not None:
        definitions.append(_defun(options.predicate, [obj], _type_test(cls, obj)))
    if options.copier is not None:
        copy = cl_symbol("COPY-SEQ") if cls.representation else cl_symbol("COPY-STRUCTURE")
        definitions.append(_defun(options.copier, [obj], lisp_list([copy, obj])))
    if options.printer is not None:
        definitions.append(_print_method(cls, *options.printer))
    install = lisp_list([impl_symbol("%DEFSTRUCT"), _quote(cls)])
    return lisp_list([PROGN, install, *definitions, _quote(cls.name)])


def _parse_options(head: object, package) -> _Options:
    from cram_sfi.machine.compiler import CompileError

    name, items = (head, []) if isinstance(head, Symbol) else (head.car, list(iter_list(head.cdr)))
    if not isinstance(name, Symbol):
        raise CompileError(f"DEFSTRUCT: the name must be a symbol, got {_show(name)}")
    options = _Options(name, package, f"{name.name}-")
    given = set()
    for item in items:
        key, args = (item, []) if isinstance(item, Symbol) else (item.car,
                                                               list(iter_list(item.cdr)))
        if not (isinstance(key, Symbol) and key.is_keyword):
            raise CompileError(f"DEFSTRUCT {name.name}: bad option {_show(item)}")
        given.add(key.name)
        _apply_option(options, key.name, args)
    if "CONSTRUCTOR" not in given:
        options.constructors.append((package.intern(f"MAKE-{name.name}"), None))
    if "COPIER" not in given:
        options.copier = package.intern(f"COPY-{name.name}")
    if "PREDICATE" not in given:
        options.predicate = package.intern(f"{name.name}-P")
    return options


def _apply_option(options: _Options, key: str, args: list) -> None:
    if key == "CONC-NAME":
        prefix = args[0] if args else NIL
        options.conc_name = "" if prefix is NIL else _string(prefix)
    elif key == "CONSTRUCTOR":
        constructor = args[0] if args else options.package.intern(f"MAKE-{options.name.name}")
        if constructor is not NIL:
            options.constructors.append((constructor, args[1] if len(args) > 1 else None))
    elif key in ("COPIER", "PREDICATE"):
        name = args[0] if args else NIL
        setattr(options, key.lower(), None if name is NIL else name)
    elif key == "INCLUDE":
        options.include = tuple(args)
    elif key in ("PRINT-FUNCTION", "PRINT-OBJECT") and args:
        options.printer = (key, args[0])
    elif key == "TYPE":
        options.representation = args[0].car if isinstance(args[0], Cons) else args[0]
    elif key == "NAMED":
        options.named = True
    elif key == "INITIAL-OFFSET":
        options.offset = args[0]


def _string(designator: object) -> str:
    return designator.name if isinstance(designator, Symbol) else str(designator)


def _show(value: object) -> str:
    from cram_sfi.lisp.printer import prin1_to_string

    return prin1_to_string(value, pretty=False)


def _make_class(image, options: _Options, descriptions: list) -> StructureClass:
    parent, inherited, layout = None, [], []
    if options.include:
        parent = image.classes.get(options.include[0]) or \
            image.typed_structures.get(options.include[0])
        if not isinstance(parent, StructureClass):
            from cram_sfi.machine.compiler import CompileError

            raise CompileError(f"DEFSTRUCT {options.name.name}: :INCLUDE of "
                               f"{_show(options.include[0])}, which is no structure")
        overrides = {s.name.name: s for s in map(_slot_description, options.include[1:])}
        replaced = {id(s): overrides.get(s.name.name, s) for s in parent.descriptions}
        inherited = [replaced[id(s)] for s in parent.descriptions]
        layout = [replaced.get(id(e), e) for e in parent.layout]
    own = [_slot_description(d) for d in descriptions]
    layout += [0 if options.representation is VECTOR else NIL] * options.offset  # as SBCL
    if options.named and options.representation is not None:
        layout.append(options.name)
    layout += own
    slots = (*inherited, *own)
    cls = StructureClass(options.name, parent,
                         tuple(SlotSpec(s.name, (keyword(s.name.name),)) for s in slots),
                         descriptions=slots, representation=options.representation,
                         layout=tuple(layout) if options.representation is not None else ())
    cls.precedence = (cls, *(parent.precedence if parent else
                             (structure_object_class(image),)))
    cls.constructor = next((name for name, boa in options.constructors if boa is None), None)
    table = image.classes if options.representation is None else image.typed_structures
    table[cls.name] = cls
    return cls


def _slot_description(description: object) -> StructureSlot:
    if isinstance(description, Symbol):
        return StructureSlot(description)
    parts = list(iter_list(description))
    name, initform, rest = parts[0], parts[1] if len(parts) > 1 else None, parts[2:]
    slot_type, read_only = T, False
    for key, value in zip(rest[0::2], rest[1::2], strict=False):
        if key is keyword("TYPE"):
            slot_type = value
        elif key is keyword("READ-ONLY"):
            read_only = value is not NIL
    return StructureSlot(name, initform, slot_type, read_only)


def _quote(value: object) -> Cons:
    return lisp_list([QUOTE, value])


def _defun(name: object, lambda_list: list, *body: object) -> Cons:
    return lisp_list([DEFUN, name, lisp_list(lambda_list), *body])


def _name_position(cls: StructureClass) -> int | None:
    """Where a typed structure keeps its name (None: unnamed); 0 for structure objects."""
    if cls.representation is None:
        return 0
    for index, entry in enumerate(cls.layout):
        if entry is cls.name:
            return index
    return None


def _type_test(cls: StructureClass, variable: Symbol) -> object:
    if cls.representation is None:
        return lisp_list([TYPEP, variable, _quote(cls.name)])
    index = _name_position(cls)
    if cls.representation is LIST:
        test, element = lisp_list([CONSP, variable]), lisp_list([NTH, index, variable])
    else:
        test, element = lisp_list([VECTORP, variable]), lisp_list([ELT, variable, index])
    return lisp_list([AND, test, lisp_list([cl_symbol("IGNORE-ERRORS"),
                                            lisp_list([EQ, element, _quote(cls.name)])])])


# -- constructors ---------------------------------------------------------------------------

def _constructor(cls: StructureClass, name: Symbol, boa: object) -> Cons:
    slots = cls.descriptions
    if boa is None:
        lambda_list = [KEY, *(lisp_list([s.name, NIL if s.initform is None else s.initform])
                              for s in slots)]
        supplied = {s.name for s in slots}
    else:
        lambda_list, supplied = _boa_lambda_list(list(iter_list(boa)), slots)
    values = {s.name: _slot_value_form(s, s.name if s.name in supplied else s.initform)
              for s in slots}
    if cls.representation is None:
        body = lisp_list([impl_symbol("%MAKE-STRUCTURE"), _quote(cls),
                          lisp_list([LIST, *values.values()])])
    else:
        items = [e if isinstance(e, int) else _quote(e) if isinstance(e, Symbol)
                 else values[e.name] for e in cls.layout]
        body = lisp_list([LIST if cls.representation is LIST else VECTOR, *items])
    return _defun(name, lambda_list, body)


def _slot_value_form(slot: StructureSlot, value: object) -> object:
    value = NIL if value is None else value
    return value if slot.type is T else lisp_list([THE, slot.type, value])


def _boa_lambda_list(items: list, slots: tuple) -> tuple[list, set]:
    """A BOA lambda list with the slots' initforms as the defaults it leaves out."""
    initforms = {s.name: s.initform for s in slots}
    result, supplied, mode = [], set(), "required"
    for item in items:
        if item in LAMBDA_KEYWORDS:
            mode = item.name
            result.append(item)
            continue
        variable = item.car if isinstance(item, Cons) else item
        if isinstance(variable, Cons):  # ((:keyword variable) default)
            variable = variable.cdr.car
        supplied.add(variable)
        if mode in ("&OPTIONAL", "&KEY") and not isinstance(item, Cons) \
                and initforms.get(variable) is not None:
            item = lisp_list([item, initforms[variable]])
        result.append(item)
    return result, supplied


# -- accessors ------------------------------------------------------------------------------

def _accessors(cls: StructureClass, options: _Options) -> list:
    definitions = []
    instance, new = impl_symbol("INSTANCE"), impl_symbol("NEW")
    for slot in cls.descriptions:
        accessor = options.package.intern(options.conc_name + slot.name.name)
        if cls.representation is None:
            read = lisp_list([impl_symbol("%STRUCTURE-REF"), instance, _quote(cls),
                              _quote(slot.name)])
            write = lisp_list([impl_symbol("%STRUCTURE-SET"), instance, _quote(cls),
                               _quote(slot.name), _slot_value_form(slot, new)])
            definitions.append(_defun(accessor, [instance], read))
            if not slot.read_only:
                definitions.append(_defun(lisp_list([SETF, accessor]), [new, instance], write))
        else:
            definitions.append(_typed_accessor(cls, accessor, slot))
    return definitions


def _typed_accessor(cls: StructureClass, accessor: Symbol, slot: StructureSlot) -> Cons:
    """A typed structure's accessor is a place like NTH's or ELT's: defined by a macro-like
    rewrite that places.py's SETF sees through (see %DEFINE-PLACE-ALIAS)."""
    index = next(i for i, e in enumerate(cls.layout) if e is slot)
    instance = impl_symbol("INSTANCE")
    read = lisp_list([NTH, index, instance]) if cls.representation is LIST \
        else lisp_list([ELT, instance, index])
    return lisp_list([PROGN, _defun(accessor, [instance], read),
                      lisp_list([impl_symbol("%DEFINE-PLACE-ALIAS"), _quote(accessor),
                                 _quote(read), _quote(instance)])])


def _print_method(cls: StructureClass, option: str, function: object) -> Cons:
    obj, stream = impl_symbol("OBJECT"), impl_symbol("STREAM")
    if isinstance(function, Symbol) or (isinstance(function, Cons)
                                        and function.car is cl_symbol("LAMBDA")):
        function = lisp_list([FUNCTION, function])
    args = [obj, stream] if option == "PRINT-OBJECT" else [obj, stream, 0]
    return lisp_list([DEFMETHOD, cl_symbol("PRINT-OBJECT"),
                      lisp_list([lisp_list([obj, cls.name]), stream]),
                      lisp_list([FUNCALL, function, *args]), obj])


def compile_defstruct(compiler, form: Cons, scope) -> object:
    """The expansion of a defstruct form, its names interned in the current package."""
    return expand_defstruct(compiler.image, form,
                            compiler.image.current_package(compiler.machine))


# -- run time -------------------------------------------------------------------------------

def make_structure_instance(m, cls: StructureClass, values: list) -> StructureInstance:
    slots = immutables.Map({spec.name: value for spec, value in zip(cls.slots, values,
                                                                      strict=True)})
    return StructureInstance(cls, m.allocate(slots))


def structure_ref(m, instance: object, cls: StructureClass, slot: Symbol) -> object:
    _check_instance(instance, cls)
    return m.heap[instance.location][slot]


def structure_set(m, instance: object, cls: StructureClass, slot: Symbol, value: object) -> None:
    _check_instance(instance, cls)
    m.heap = m.heap.set(instance.location, m.heap[instance.location].set(slot, value))


def _check_instance(instance: object, cls: StructureClass) -> None:
    if not (isinstance(instance, StructureInstance) and cls in instance.cls.precedence):
        from cram_sfi.machine.values import IncompletePath
        from cram_sfi.solver.terms import Sym

        if type(instance) is Sym:
            raise IncompletePath(f"a structure accessor of {cls.name.name} on a symbolic value")
        raise LispError("TYPE-ERROR", f"The value is not of type {cls.name.name}",
                        DATUM=instance, EXPECTED_TYPE=cls.name)


def copy_structure(m, instance: object) -> StructureInstance:
    if not isinstance(instance, StructureInstance):
        raise LispError("TYPE-ERROR", "The value is not of type STRUCTURE-OBJECT",
                        DATUM=instance, EXPECTED_TYPE=STRUCTURE_OBJECT)
    return StructureInstance(instance.cls, m.allocate(m.heap[instance.location]))


def make_structure(image, m, name: Symbol, initargs: list) -> object:
    """The structure #S(name initarg value...) reads as: its keyword constructor called with
    the initargs (slot names as keywords). For the reader's `ReaderHooks.make_structure`."""
    cls = image.classes.get(name) or image.typed_structures.get(name)
    if not isinstance(cls, StructureClass) or cls.constructor is None:
        raise LispError("SIMPLE-ERROR", f"{_string(name)} is not a structure with a standard "
                        "constructor (#S needs one)")
    arguments = []
    for key, value in zip(initargs[0::2], initargs[1::2], strict=False):
        arguments += [keyword(_string(key)), value]
    return image.run_concretely(m, image.functions[cls.constructor], tuple(arguments),
                                f"#S({_string(name)} ...)")


# -- printing -------------------------------------------------------------------------------

class _PrintedStructure:
    """What `printable` puts in place of a structure: its name and (slot keyword, value)
    pairs, printed as #S(NAME :SLOT value ...) (the slot keywords keep their colon even
    without escapes, as SBCL prints them)."""

    __slots__ = ("name", "pairs", "package")

    def __init__(self, name: Symbol, pairs: list, package):
        self.name = name
        self.pairs = pairs
        self.package = package

    def lisp_print(self, escape: bool) -> str:
        from cram_sfi.lisp.printer import write_to_string

        def text(value: object, escaped: bool) -> str:
            return write_to_string(value, escape=escaped, package=self.package, pretty=False)

        parts = [text(self.name, escape)]
        for key, value in self.pairs:
            parts += [text(key, True), text(value, escape)]
        return "#S(" + " ".join(parts) + ")"


def printable(heap_get, value: object, package) -> object:
    """`value` with each structure instance in it replaced by what prints as its #S(...)
    form (as SBCL prints a structure without a print function), and each array that lives in
    the heap by a simple copy, for printing with *package* `package`; `heap_get` reads a heap
    location. A value without either is returned as it is."""
    def replace(instance: StructureInstance, slots: list) -> object:
        pairs = [(keyword(spec.name.name), value)
                 for spec, value in zip(instance.cls.slots, slots, strict=False)]
        return _PrintedStructure(instance.cls.name, pairs, package)

    return _with_structures_replaced(heap_get, resolved(heap_get, value), replace, frozenset(),
                                     lambda slot: resolved(heap_get, slot))


def comparable(heap_get, value: object) -> object:
    """`value` with each structure instance in it replaced by a vector of its class and slot
    values: EQUALP of two such values is EQUALP of the originals."""
    def replace(instance: StructureInstance, slots: list) -> object:
        return LispVector([instance.cls, *slots])

    return _with_structures_replaced(heap_get, value, replace, frozenset())


def _with_structures_replaced(heap_get, value: object, replace, seen: frozenset,
                              slot_view=None) -> object:
    kind = type(value)
    if kind is StructureInstance:
        if value.location in seen:
            return replace(value, [])
        inner = seen | {value.location}
        slots = heap_get(value.location)
        view = slot_view or _unchanged
        return replace(value, [_with_structures_replaced(heap_get,
                                                         view(slots.get(spec.name, NIL)),
                                                         replace, inner, slot_view)
                               for spec in value.cls.slots])
    if kind is Cons:
        items, tail, changed = [], value, False
        while type(tail) is Cons:
            item = _with_structures_replaced(heap_get, tail.car, replace, seen, slot_view)
            changed = changed or item is not tail.car
            items.append(item)
            tail = tail.cdr
        return lisp_list(items, tail) if changed else value
    if kind is LispVector:
        items = [_with_structures_replaced(heap_get, item, replace, seen, slot_view)
                 for item in value.items]
        if all(new is old for new, old in zip(items, value.items, strict=True)):
            return value
        return LispVector(items)
    return value


def _unchanged(value: object) -> object:
    return value


# -- primitives -----------------------------------------------------------------------------

@primitive("SFI-IMPL:%DEFSTRUCT", 1, 1)
def _define_structure(m, args, node) -> None:
    cls = args[0]
    table = m.image.classes if cls.representation is None else m.image.typed_structures
    table[cls.name] = cls
    m.deliver(cls.name)


@primitive("SFI-IMPL:%MAKE-STRUCTURE", 2, 2)
def _make(m, args, node) -> None:
    m.deliver(make_structure_instance(m, args[0], list(iter_list(args[1]))))


@primitive("SFI-IMPL:%STRUCTURE-REF", 3, 3)
def _ref(m, args, node) -> None:
    m.deliver(structure_ref(m, *args))


@primitive("SFI-IMPL:%STRUCTURE-SET", 4, 4)
def _set(m, args, node) -> None:
    structure_set(m, *args)
    m.deliver(args[3])


@primitive("COPY-STRUCTURE", 1, 1)
def _copy(m, args, node) -> None:
    m.deliver(copy_structure(m, args[0]))


@primitive("SFI-IMPL:%DEFINE-PLACE-ALIAS", 3, 3)
def _define_place_alias(m, args, node) -> None:
    """(%define-place-alias accessor template variable): (accessor x) is the place `template`
    with x for `variable` (a typed structure's slot: NTH or ELT of x)."""
    m.image.place_aliases[args[0]] = (args[1], args[2])
    m.deliver(args[0])
