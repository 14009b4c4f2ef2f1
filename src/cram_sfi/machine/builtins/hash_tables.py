"""Hash tables: a `HashTable` names a heap location; its contents live in the machine's heap.

The contents are a persistent `HashContents`, so a forked machine state sees its own table.
Each entry sits in a numbered slot, and iteration (`sfi-impl:hash-table-pairs`) follows the slot
numbers. Like SBCL, a new key takes the slot most recently freed by `remhash`, else the next new
one, and `clrhash` starts over; so iteration order is SBCL's insertion-with-reuse order.

A value of unknown shape that reaches a hash-table operation takes the shape of an *open*
table (machine/shapes.py): one whose entries are unknown. Looking up a key it has no entry for
gives any value and a present-p nothing is known of, recorded so that the same key gives the
same answer on the rest of the path; storing and removing are as in any table. A key of
unknown value may be any stored key: its lookup gives any value too (a table with no entries
excepted). Iterating over an open table, or counting it, ends the path as incomplete.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import immutables

from cram_sfi.lisp.data import (
    NIL,
    Char,
    Cons,
    LispVector,
    SingleFloat,
    Symbol,
    T,
    cl_symbol,
    lisp_list,
)
from cram_sfi.machine.builtins.heap_arrays import HeapArray
from cram_sfi.machine.builtins.numbers import REAL_TYPES
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    DeferToLisp,
    Values,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.builtins.strings import char_equal_fold
from cram_sfi.machine.values import IncompletePath
from cram_sfi.solver.terms import Sym


@dataclass(frozen=True, slots=True)
class HashTable:
    """A Lisp hash table: where its contents are in the heap, and its test (CL:EQ ... EQUALP)."""

    location: int
    test: Symbol

    def lisp_print(self, escape: bool) -> str:
        return f"#<HASH-TABLE :TEST {self.test.name}>"


@dataclass(frozen=True, slots=True)
class HashContents:
    """entries: normalised key -> (slot, key, value); free_slots: freed slots, last freed first.
    guessed: for an open table (entries unknown), None otherwise: normalised key -> (value,
    present-p) as the path first looked it up (present-p NIL: known to be absent)."""

    entries: immutables.Map
    free_slots: tuple[int, ...]
    next_slot: int
    guessed: immutables.Map | None = None

    def with_entry(self, normal_key: object, key: object, value: object) -> HashContents:
        guessed = self._forget(normal_key)
        existing = self.entries.get(normal_key)
        if existing is not None:
            return HashContents(self.entries.set(normal_key, (existing[0], key, value)),
                                self.free_slots, self.next_slot, guessed)
        if self.free_slots:
            slot, free_slots, next_slot = self.free_slots[0], self.free_slots[1:], self.next_slot
        else:
            slot, free_slots, next_slot = self.next_slot, (), self.next_slot + 1
        return HashContents(self.entries.set(normal_key, (slot, key, value)), free_slots,
                            next_slot, guessed)

    def without_entry(self, normal_key: object) -> HashContents:
        guessed = self.guessed
        if guessed is not None:  # known to be absent now
            guessed = guessed.set(normal_key, (NIL, NIL))
        if normal_key not in self.entries:
            return HashContents(self.entries, self.free_slots, self.next_slot, guessed)
        slot = self.entries[normal_key][0]
        return HashContents(self.entries.delete(normal_key), (slot, *self.free_slots),
                            self.next_slot, guessed)

    @property
    def may_have_entries(self) -> bool:
        """Entries are stored, or may be (an open table's are unknown)."""
        return bool(self.entries) or self.guessed is not None

    def with_guess(self, normal_key: object, value: object, present: object) -> HashContents:
        return HashContents(self.entries, self.free_slots, self.next_slot,
                            self.guessed.set(normal_key, (value, present)))

    def _forget(self, normal_key: object) -> immutables.Map | None:
        guessed = self.guessed
        if guessed is None or normal_key not in guessed:
            return guessed
        return guessed.delete(normal_key)


EMPTY_CONTENTS = HashContents(immutables.Map(), (), 0)
OPEN_CONTENTS = HashContents(immutables.Map(), (), 0, immutables.Map())


# --- key normalisation: equal keys under the table's test give equal Python keys -------------

class _Identity:
    """A key compared by identity (strings in EQ/EQL tables, unhashable objects)."""

    __slots__ = ("value",)

    def __init__(self, value: object):
        self.value = value

    def __hash__(self) -> int:
        return id(self.value)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Identity) and other.value is self.value


def eql_key(key: object) -> object:
    kind = type(key)
    if kind is float or kind is SingleFloat:
        return (kind, key, math.copysign(1.0, key))
    if kind is int or kind is Fraction:
        return key
    if kind is str:
        return _Identity(key)
    try:
        hash(key)
    except TypeError:
        return _Identity(key)
    return key


def equal_key(key: object) -> object:
    if type(key) is HeapArray and key.is_string:
        raise type_error(key, "SIMPLE-STRING")  # looked up again with a simple copy
    if isinstance(key, Cons):
        items = []
        while isinstance(key, Cons):
            items.append(equal_key(key.car))
            key = key.cdr
        return ("list", tuple(items), equal_key(key))
    if type(key) is str:
        return ("string", key)
    return eql_key(key)


def equalp_key(key: object) -> object:
    if type(key) is HeapArray:
        raise type_error(key, "SIMPLE-ARRAY")  # looked up again with a simple copy
    if isinstance(key, Cons):
        items = []
        while isinstance(key, Cons):
            items.append(equalp_key(key.car))
            key = key.cdr
        return ("list", tuple(items), equalp_key(key))
    if isinstance(key, REAL_TYPES):
        return key    # Python compares and hashes int, Fraction and float exactly, like =
    if type(key) is Char:
        return ("char", char_equal_fold(key))
    if type(key) is str:
        return ("vector", tuple(("char", char_equal_fold(Char(ord(c)))) for c in key))
    if type(key) is LispVector:
        return ("vector", tuple(equalp_key(item) for item in key.items))
    return eql_key(key)


NORMALISERS = {cl_symbol("EQ"): eql_key, cl_symbol("EQL"): eql_key,
               cl_symbol("EQUAL"): equal_key, cl_symbol("EQUALP"): equalp_key}


# --- builtins -----------------------------------------------------------------------------------

def _test_symbol(designator: object) -> Symbol:
    test = getattr(designator, "lisp_function_name", designator)
    if test not in NORMALISERS:
        # a test of define-hash-table-test, or none: Lisp code looks it up
        raise DeferToLisp("SFI-IMPL:MAKE-CUSTOM-HASH-TABLE")
    return test


def _require_table(value: object) -> HashTable:
    if type(value) is not HashTable:
        raise type_error(value, "HASH-TABLE")
    return value


def _normaliser(table: HashTable, custom_operation: str):
    """How `table` normalises keys; a table whose test is written in Lisp (from
    define-hash-table-test) is looked up by Lisp code, `custom_operation`."""
    normaliser = NORMALISERS.get(table.test)
    if normaliser is None:
        raise DeferToLisp(custom_operation)
    return normaliser


def _contents(ctx: BuiltinContext, table: HashTable) -> HashContents:
    return ctx.heap_get(table.location)


@builtin("MAKE-HASH-TABLE", context=True)
def make_hash_table(ctx: BuiltinContext, *keywords: object) -> HashTable:
    """(make-hash-table &key test size rehash-size rehash-threshold weakness synchronized)."""
    options = parse_keywords(keywords, ("TEST", "SIZE", "REHASH-SIZE", "REHASH-THRESHOLD",
                                        "WEAKNESS", "SYNCHRONIZED"), "MAKE-HASH-TABLE")
    test = _test_symbol(options.get("TEST", cl_symbol("EQL")))
    return HashTable(ctx.allocate(EMPTY_CONTENTS), test)


@builtin("SFI-IMPL:%MAKE-CUSTOM-HASH-TABLE", context=True)
def make_custom_hash_table(ctx: BuiltinContext, test: object) -> HashTable:
    """A hash table whose test is the function named `test` (define-hash-table-test): its
    entries are found by Lisp code, by identity of the stored keys here."""
    return HashTable(ctx.allocate(EMPTY_CONTENTS), test)


@builtin("GETHASH", context=True)
def gethash(ctx: BuiltinContext, key: object, table: object, default: object = NIL) -> Values:
    """(gethash key table &optional default) => value, present-p."""
    _require_table(table)
    if _is_symbolic_key(key):
        return _symbolic_lookup(ctx, table, default)
    normal_key = _normaliser(table, "SFI-IMPL:CUSTOM-GETHASH")(key)
    return _lookup(ctx, table, normal_key, default)


def _lookup(ctx: BuiltinContext, table: HashTable, normal_key: object, default: object):
    contents = _contents(ctx, table)
    entry = contents.entries.get(normal_key)
    if entry is not None:
        return Values((entry[2], T))
    if contents.guessed is None:
        return Values((default, NIL))
    guess = contents.guessed.get(normal_key)
    if guess is None:
        guess = (ctx.fresh("object", "gethash"), ctx.fresh("bool", "present"))
        ctx.heap_set(table.location, contents.with_guess(normal_key, *guess))
    return Values((default, NIL)) if guess[1] is NIL else Values(guess)


def _symbolic_lookup(ctx: BuiltinContext, table: HashTable, default: object) -> Values:
    """A key of unknown value may be any of the table's keys, or none (any value)."""
    if not _contents(ctx, table).may_have_entries:
        return Values((default, NIL))
    return Values((ctx.fresh("object", "gethash"), ctx.fresh("bool", "present")))


def _is_symbolic_key(key: object) -> bool:
    """A value of unknown value, or a list holding one (an EQUAL key)."""
    pending = [key]
    while pending:
        item = pending.pop()
        if type(item) is Sym:
            return True
        if type(item) is Cons:
            pending += (item.car, item.cdr)
    return False


@builtin("SFI-IMPL:PUTHASH", context=True)
def puthash(ctx: BuiltinContext, key: object, table: object, value: object) -> object:
    """(setf (gethash key table) value) => value."""
    _require_table(table)
    if _is_symbolic_key(key) and _contents(ctx, table).may_have_entries:
        raise IncompletePath("a key of unknown value stored in a hash table that has entries "
                             "(it may replace any of them)")
    return _store(ctx, table, _normaliser(table, "SFI-IMPL:CUSTOM-PUTHASH")(key), key, value)


def _store(ctx: BuiltinContext, table: HashTable, normal_key: object, key: object,
           value: object) -> object:
    ctx.heap_set(table.location, _contents(ctx, table).with_entry(normal_key, key, value))
    return value


@builtin("REMHASH", context=True)
def remhash(ctx: BuiltinContext, key: object, table: object) -> object:
    _require_table(table)
    if _is_symbolic_key(key):
        if _contents(ctx, table).may_have_entries:
            raise IncompletePath("a key of unknown value removed from a hash table that has "
                                 "entries (it may remove any of them)")
        return NIL
    return _remove(ctx, table, _normaliser(table, "SFI-IMPL:CUSTOM-REMHASH")(key))


def _remove(ctx: BuiltinContext, table: HashTable, normal_key: object) -> object:
    contents = _contents(ctx, table)
    if normal_key in contents.entries:
        ctx.heap_set(table.location, contents.without_entry(normal_key))
        return T
    if contents.guessed is None:
        return NIL
    present = _lookup(ctx, table, normal_key, NIL).items[1]
    ctx.heap_set(table.location, _contents(ctx, table).without_entry(normal_key))
    return present


# The entries of a table with a Lisp test, by the identity of the key stored (the Lisp code
# finds that key with the test).

@builtin("SFI-IMPL:%STORED-GETHASH", context=True)
def stored_gethash(ctx: BuiltinContext, key: object, table: object) -> Values:
    return _lookup(ctx, _require_table(table), _Identity(key), NIL)


@builtin("SFI-IMPL:%STORED-PUTHASH", context=True)
def stored_puthash(ctx: BuiltinContext, key: object, table: object, value: object) -> object:
    return _store(ctx, _require_table(table), _Identity(key), key, value)


@builtin("SFI-IMPL:%STORED-REMHASH", context=True)
def stored_remhash(ctx: BuiltinContext, key: object, table: object) -> object:
    return _remove(ctx, _require_table(table), _Identity(key))


@builtin("CLRHASH", context=True)
def clrhash(ctx: BuiltinContext, table: object) -> HashTable:
    ctx.heap_set(_require_table(table).location, EMPTY_CONTENTS)
    return table


@builtin("HASH-TABLE-COUNT", context=True)
def hash_table_count(ctx: BuiltinContext, table: object) -> int:
    return len(_known_contents(ctx, _require_table(table), "HASH-TABLE-COUNT").entries)


def _known_contents(ctx: BuiltinContext, table: HashTable, operation: str) -> HashContents:
    """The contents of a table whose every entry is known (an open table's are not)."""
    contents = _contents(ctx, table)
    if contents.guessed is not None:
        raise IncompletePath(f"{operation} of a hash table whose entries are unknown")
    return contents


@builtin("HASH-TABLE-P")
def hash_table_p(value: object) -> object:
    return T if type(value) is HashTable else NIL


@builtin("HASH-TABLE-TEST")
def hash_table_test(table: object) -> Symbol:
    return _require_table(table).test


@builtin("SFI-IMPL:HASH-TABLE-PAIRS", context=True)
def hash_table_pairs(ctx: BuiltinContext, table: object) -> object:
    """A fresh list of (key . value), in iteration order (for MAPHASH, LOOP, ...)."""
    contents = _known_contents(ctx, _require_table(table), "iterating")
    entries = sorted(contents.entries.values(), key=lambda entry: entry[0])
    return lisp_list(Cons(key, value) for _, key, value in entries)


# SBCL's figures for a table made without :size, :rehash-size or :rehash-threshold (the machine's
# tables have no capacity: the size is SBCL's default, never less than the count).
_DEFAULT_SIZE = 7


@builtin("HASH-TABLE-SIZE", context=True)
def hash_table_size(ctx: BuiltinContext, table: object) -> int:
    contents = _known_contents(ctx, _require_table(table), "HASH-TABLE-SIZE")
    return max(_DEFAULT_SIZE, len(contents.entries))


@builtin("HASH-TABLE-REHASH-SIZE")
def hash_table_rehash_size(table: object) -> float:
    _require_table(table)
    return SingleFloat(1.5)


@builtin("HASH-TABLE-REHASH-THRESHOLD")
def hash_table_rehash_threshold(table: object) -> float:
    _require_table(table)
    return SingleFloat(1.0)
