"""The rest of CLOS's functional interface over clos.py: methods as objects (FIND-METHOD,
ADD-METHOD, REMOVE-METHOD, COMPUTE-APPLICABLE-METHODS, METHOD-QUALIFIERS), ENSURE-GENERIC-
FUNCTION, FUNCTION-KEYWORDS, slots (SLOT-EXISTS-P, SLOT-MAKUNBOUND), instances
(ALLOCATE-INSTANCE, SHARED-INITIALIZE's default, CHANGE-CLASS's default) and the helpers of
the method combinations of prelude/16-clos-more.lisp."""

from __future__ import annotations

from functools import partial

import immutables

from cram_sfi.lisp.data import NIL, Cons, Symbol, T, cl_symbol, iter_list, lisp_list
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.clos import (
    GenericFunction,
    Instance,
    Method,
    StandardClass,
    applicable_methods,
    find_class,
    generic_function,
)
from cram_sfi.machine.primitives import primitive
from cram_sfi.machine.values import NativeFunction


def _deliver(m, value: object) -> None:
    m.value = value
    m.mv = None


def generic_of(image, function: object) -> GenericFunction:
    """The generic function a function object (or name) stands for."""
    from cram_sfi.machine.compiler import function_key

    name = function.name if isinstance(function, NativeFunction) else function_key(function)
    generic = image.generics.get(name)
    if generic is None or (isinstance(function, NativeFunction)
                           and image.functions.get(name) is not function):
        raise LispError("TYPE-ERROR", "not a generic function", DATUM=function,
                        EXPECTED_TYPE=cl_symbol("GENERIC-FUNCTION"))
    return generic


def _specializer_key(specializer: object) -> object:
    """A method's specializer from what FIND-METHOD is given: a class, a name, (eql x)."""
    if isinstance(specializer, Cons):
        return ("eql", specializer.cdr.car)
    return specializer if isinstance(specializer, Symbol) else specializer.name


# -- methods --------------------------------------------------------------------------------

@primitive("FIND-METHOD", 3, 4)
def find_method(m, args, node) -> None:
    """(find-method generic-function qualifiers specializers [errorp])"""
    generic = generic_of(m.image, args[0])
    specializers = tuple(_specializer_key(s) for s in iter_list(args[2]))
    method = generic.find(tuple(iter_list(args[1])), specializers)
    if method is None and (len(args) < 4 or args[3] is not NIL):
        raise LispError("SIMPLE-ERROR", "FIND-METHOD: there is no such method")
    _deliver(m, method if method is not None else NIL)


@primitive("ADD-METHOD", 2, 2)
def add_method(m, args, node) -> None:
    generic, method = generic_of(m.image, args[0]), args[1]
    if not isinstance(method, Method):
        raise LispError("TYPE-ERROR", "not a method", DATUM=method,
                        EXPECTED_TYPE=cl_symbol("METHOD"))
    generic.add(Method(method.qualifier, method.specializers, method.function,
                       method.qualifiers, generic.name))
    _deliver(m, args[0])


@primitive("REMOVE-METHOD", 2, 2)
def remove_method(m, args, node) -> None:
    generic, method = generic_of(m.image, args[0]), args[1]
    generic.methods = [each for each in generic.methods if each is not method]
    _deliver(m, args[0])


@primitive("COMPUTE-APPLICABLE-METHODS", 2, 2)
def compute_applicable_methods(m, args, node) -> None:
    generic = generic_of(m.image, args[0])
    _deliver(m, lisp_list(applicable_methods(m.image, generic, tuple(iter_list(args[1])))))


@primitive("METHOD-QUALIFIERS", 1, 1)
def method_qualifiers(m, args, node) -> None:
    _deliver(m, lisp_list(_method(args[0]).qualifiers))


@primitive("SFI-IMPL:%METHOD-FUNCTION", 1, 1)
def method_function(m, args, node) -> None:
    """The function (lambda (arguments next) ...) of a method."""
    _deliver(m, _method(args[0]).function)


@primitive("SFI-IMPL:%MAKE-METHOD", 1, 1)
def make_method(m, args, node) -> None:
    """A method of no generic function whose function is the given (lambda (arguments next))
    (MAKE-METHOD in an effective method form)."""
    _deliver(m, Method("primary", (), args[0]))


def _method(value: object) -> Method:
    if not isinstance(value, Method):
        raise LispError("TYPE-ERROR", "not a method", DATUM=value,
                        EXPECTED_TYPE=cl_symbol("METHOD"))
    return value


@primitive("ENSURE-GENERIC-FUNCTION", 1)
def ensure_generic_function(m, args, node) -> None:
    """(ensure-generic-function name &key ...): the generic function, made if need be."""
    from cram_sfi.machine.compiler import function_key

    key = function_key(args[0])
    generic_function(m.image, key)
    _deliver(m, m.image.functions[key])


@primitive("FUNCTION-KEYWORDS", 1, 1)
def function_keywords(m, args, node) -> None:
    """(function-keywords method): the keywords of its lambda list, and whether it allows
    other keys."""
    from cram_sfi.lisp.data import keyword

    keys, mode = [], None
    items = list(iter_list(_method(args[0]).lambda_list))
    for item in items:
        if isinstance(item, Symbol) and item.name.startswith("&"):
            mode = item.name
        elif mode == "&KEY":
            name = item.car if isinstance(item, Cons) else item
            keys.append(name.car if isinstance(name, Cons) else keyword(name.name))
    others = T if cl_symbol("&ALLOW-OTHER-KEYS") in items else NIL
    m.value, m.mv = lisp_list(keys), (lisp_list(keys), others)


# -- slots and instances --------------------------------------------------------------------

@primitive("SLOT-EXISTS-P", 2, 2)
def slot_exists_p(m, args, node) -> None:
    instance, slot = args
    cls = getattr(instance, "cls", None)
    exists = cls is not None and any(spec.name is slot for spec in cls.all_slots())
    _deliver(m, T if exists else NIL)


@primitive("SLOT-MAKUNBOUND", 2, 2)
def slot_makunbound(m, args, node) -> None:
    instance, slot = args
    if not isinstance(instance, Instance):
        raise LispError("SIMPLE-ERROR", "SLOT-MAKUNBOUND: not an instance with slots")
    m.heap = m.heap.set(instance.location, m.heap[instance.location].delete(slot)
                        if slot in m.heap[instance.location] else m.heap[instance.location])
    _deliver(m, instance)


@primitive("ALLOCATE-INSTANCE", 1)
def allocate_instance(m, args, node) -> None:
    """(allocate-instance class &rest initargs): an instance with every slot unbound."""
    from cram_sfi.machine.structures import StructureClass, StructureInstance

    cls = args[0]
    if isinstance(cls, StructureClass):
        _deliver(m, StructureInstance(cls, m.allocate(immutables.Map(
            {spec.name: NIL for spec in cls.slots}))))
        return
    if not isinstance(cls, StandardClass):
        raise LispError("TYPE-ERROR", "not a standard class", DATUM=cls,
                        EXPECTED_TYPE=cl_symbol("STANDARD-CLASS"))
    _deliver(m, Instance(cls, m.allocate(immutables.Map())))


@primitive("SFI-IMPL:%SHARED-INITIALIZE", 3, 3)
def shared_initialize(m, args, node) -> None:
    """The default SHARED-INITIALIZE: slots given by initargs take them; the unbound slots
    named by slot-names (T: all) take their initforms."""
    from cram_sfi.machine.conditions import fill_initforms

    instance, slot_names, initargs = args[0], args[1], list(iter_list(args[2]))
    if len(initargs) % 2:
        raise LispError("PROGRAM-ERROR", "odd number of initargs")
    given = {}
    for key, value in zip(initargs[0::2], initargs[1::2], strict=True):
        given.setdefault(key, value)
    slots = dict(m.heap[instance.location])
    pending = []
    named = None if slot_names is T else set(iter_list(slot_names))
    for spec in instance.cls.all_slots():
        supplied = next((given[k] for k in spec.initargs if k in given), _MISSING)
        if supplied is not _MISSING:
            slots[spec.name] = supplied
        elif spec.name not in slots and spec.initform is not None \
                and (named is None or spec.name in named):
            pending.append(spec)
    fill_initforms(m, slots, tuple(pending), partial(_store_slots, instance))


_MISSING = object()


def _store_slots(instance: Instance, m, slots: dict) -> None:
    m.heap = m.heap.set(instance.location, immutables.Map(slots))
    _deliver(m, instance)


@primitive("SFI-IMPL:%CHANGE-CLASS", 2, 2)
def change_class(m, args, node) -> None:
    """Give `instance` the class `new-class`, keeping the values of the slots both have; the
    previous class and slots are returned (a copy, for UPDATE-INSTANCE-FOR-DIFFERENT-CLASS).

    The instance object itself changes class, on every path that shares it: exact when the
    exploration has not forked since it was made (as when a world is set up while loading)."""
    instance, new_class = args[0], find_class(m.image, args[1])
    if not isinstance(instance, Instance) or not isinstance(new_class, StandardClass):
        raise LispError("SIMPLE-ERROR", "CHANGE-CLASS: only standard objects change class")
    old_slots = m.heap[instance.location]
    previous = Instance(instance.cls, m.allocate(old_slots))
    names = {spec.name for spec in new_class.all_slots()}
    m.heap = m.heap.set(instance.location, immutables.Map(
        {name: value for name, value in old_slots.items() if name in names}))
    object.__setattr__(instance, "cls", new_class)
    _deliver(m, previous)


@primitive("MAKE-INSTANCES-OBSOLETE", 1, 1)
def make_instances_obsolete(m, args, node) -> None:
    """Instances keep their slots when a class is redefined here: nothing to do."""
    _deliver(m, args[0])


@primitive("SFI-IMPL:%CLASS-SLOT-NAMES", 1, 1)
def class_slot_names(m, args, node) -> None:
    """The names of the slots of a class (or of an instance's class), in order."""
    cls = getattr(args[0], "cls", args[0])
    _deliver(m, lisp_list([spec.name for spec in getattr(cls, "all_slots", tuple)()]))


def _set_find_class(m, args, node) -> None:
    """(setf (find-class name) class): NIL removes the name."""
    cls, name = args[0], args[1]
    if cls is NIL:
        m.image.classes.pop(name, None)
    else:
        m.image.classes[name] = cls
    _deliver(m, cls)


def _set_class_name(m, args, node) -> None:
    new, cls = args[0], args[1]
    cls.name = new
    _deliver(m, new)


def _install_setf_primitives() -> None:
    from cram_sfi.machine.machine import Primitive
    from cram_sfi.machine.primitives import SETF_PRIMITIVES

    SETF_PRIMITIVES["FIND-CLASS"] = Primitive("(SETF FIND-CLASS)", _set_find_class, 2, 4)
    SETF_PRIMITIVES["CLASS-NAME"] = Primitive("(SETF CLASS-NAME)", _set_class_name, 2, 2)


_install_setf_primitives()
