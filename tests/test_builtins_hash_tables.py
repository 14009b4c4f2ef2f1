"""Hash tables: recorded SBCL cases, heap persistence, printing, and forking."""

import immutables
import pytest

from cram_sfi.lisp.data import NIL, T, cl_symbol, keyword
from cram_sfi.machine.builtins.hash_tables import (
    HashContents,
    HashTable,
    gethash,
    hash_table_count,
    make_hash_table,
    puthash,
)
from cram_sfi.machine.builtins.registry import DeferToLisp
from test_builtins_support import FakeContext, FakeFunction, check_case, recorded_cases


@pytest.mark.parametrize("case", recorded_cases("hash_tables"), ids=lambda case: case.form)
def test_hash_table_builtin_agrees_with_sbcl(case):
    check_case(case)


def test_table_contents_live_in_the_heap_as_a_persistent_map():
    context = FakeContext()
    table = make_hash_table(context)
    puthash(context, "k", table, 1)
    contents = context.heap[table.location]
    assert isinstance(contents, HashContents)
    assert isinstance(contents.entries, immutables.Map)


def test_forked_heap_keeps_its_own_table_contents():
    context = FakeContext()
    table = make_hash_table(context, keyword("TEST"), cl_symbol("EQUAL"))
    puthash(context, "a", table, 1)
    fork = FakeContext(packages=context.packages, heap=dict(context.heap))
    puthash(fork, "b", table, 2)
    assert hash_table_count(context, table) == 1
    assert hash_table_count(fork, table) == 2
    assert gethash(context, "b", table).items == (NIL, NIL)


def test_make_hash_table_accepts_a_function_object_as_test():
    table = make_hash_table(FakeContext(), keyword("TEST"), FakeFunction(cl_symbol("EQUALP")))
    assert table.test is cl_symbol("EQUALP")


def test_make_hash_table_leaves_other_tests_to_lisp():
    with pytest.raises(DeferToLisp) as raised:
        make_hash_table(FakeContext(), keyword("TEST"), cl_symbol("STRING="))
    assert raised.value.function_name == "SFI-IMPL:MAKE-CUSTOM-HASH-TABLE"


def test_hash_table_prints_its_test():
    assert HashTable(0, cl_symbol("EQUAL")).lisp_print(True) == "#<HASH-TABLE :TEST EQUAL>"


def test_stored_nil_value_is_present():
    context = FakeContext()
    table = make_hash_table(context)
    puthash(context, 1, table, NIL)
    assert gethash(context, 1, table).items == (NIL, T)
