"""The builtins package: importing it registers everything, with the declared names."""

import cram_sfi.machine.builtins as builtins_package
from cram_sfi.lisp.data import COMMON_LISP
from cram_sfi.machine.builtins.registry import BUILTINS


def test_importing_the_package_registers_the_builtins():
    for name in ("CAR", "+", "GETHASH", "SFI-IMPL:%FIND", "SFI-IMPL:PUTHASH", "STRING="):
        assert name in BUILTINS


def test_unqualified_builtin_names_are_common_lisp_symbols():
    unqualified = [name for name in BUILTINS if ":" not in name]
    assert [name for name in unqualified if name not in COMMON_LISP.external] == []


def test_optional_modules_of_other_owners_are_named():
    assert builtins_package.OPTIONAL_MODULES == ("format", "printing", "places")


def test_context_builtins_are_impure_but_those_that_read_only_heap_arrays():
    pure_with_context = {b.symbol_name for b in BUILTINS.values() if b.pure and b.context}
    assert pure_with_context == {"LENGTH", "ELT", "AREF", "CHAR", "EQUALP"}


def test_builtins_without_context_are_pure_but_those_that_make_fresh_state():
    impure = {b.symbol_name for b in BUILTINS.values() if not b.pure and not b.context}
    assert impure == {"MAKE-RANDOM-STATE"}
