"""Lisp data as every stage sees it: symbols, packages, conses, characters, numbers.

Representation choices (shared by reader, expander, machine and printer):

- A symbol is a `Symbol`, unique per (package, name); compare symbols with `is`.
- `NIL` is the symbol CL:NIL and also the empty list; `T` is CL:T.
- A list is a chain of `Cons` cells ending in `NIL` (or in another atom: a dotted list).
  Conses are immutable Python objects (the machine keeps mutable Lisp objects in its heap).
  A cons read from source carries `pos`, the span of the list it starts, and `car_pos`, the span
  of its car element, so every form and sub-form has a source position.
- Integers are `int`, ratios `fractions.Fraction` (never with denominator 1), double-floats
  `float`, single-floats `SingleFloat` (a `float` subclass rounded to 32 bits).
- Strings are `str`; characters are `Char`; simple vectors are `LispVector`.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path


@dataclass(frozen=True, slots=True)
class Span:
    """A source range: 1-based lines, 0-based columns, end exclusive."""

    file: str
    line: int
    column: int
    end_line: int
    end_column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class Symbol:
    """An interned (or uninterned, `package is None`) Lisp symbol."""

    __slots__ = ("name", "package", "__weakref__")

    def __init__(self, name: str, package: Package | None = None):
        self.name = name
        self.package = package

    @property
    def is_keyword(self) -> bool:
        return self.package is not None and self.package.name == "KEYWORD"

    def qualified_name(self) -> str:
        """`PACKAGE:NAME` (always with the home package), for reports."""
        if self.package is None:
            return f"#:{self.name}"
        if self.is_keyword:
            return f":{self.name}"
        return f"{self.package.name}:{self.name}"

    def __repr__(self) -> str:
        return f"<Symbol {self.qualified_name()}>"


class Package:
    """A Common Lisp package: internal and external symbols, used packages, nicknames."""

    __slots__ = ("name", "nicknames", "use_list", "internal", "external", "shadowed",
                 "placeholder", "substitute")

    def __init__(self, name: str, nicknames: Iterable[str] = ()):
        self.name = name
        self.nicknames: list[str] = list(nicknames)
        self.use_list: list[Package] = []
        self.internal: dict[str, Symbol] = {}
        self.external: dict[str, Symbol] = {}
        self.shadowed: set[str] = set()
        # Made by the reader for a `pkg:sym` read before any defpackage of `pkg`: the first
        # defpackage that names it (by name or nickname) takes it over.
        self.placeholder = False
        # One of cram-sfi's own (a substitute for a package of code not loaded): its exports
        # may lack some of the real package's.
        self.substitute = False

    def find_symbol(self, name: str) -> Symbol | None:
        """The symbol accessible here under `name`: own, then inherited from used packages."""
        found = self.external.get(name) or self.internal.get(name)
        if found is not None:
            return found
        if name in self.shadowed:
            return None
        for used in self.use_list:
            inherited = used.external.get(name)
            if inherited is not None:
                return inherited
        return None

    def intern(self, name: str) -> Symbol:
        found = self.find_symbol(name)
        if found is not None:
            return found
        symbol = Symbol(name, self)
        if self.name == "KEYWORD":
            self.external[name] = symbol
        else:
            self.internal[name] = symbol
        return symbol

    def export(self, symbol: Symbol) -> None:
        self.internal.pop(symbol.name, None)
        self.external[symbol.name] = symbol

    def lisp_print(self, escape: bool) -> str:
        return "#<PACKAGE (deleted)>" if self.name is None else f'#<PACKAGE "{self.name}">'

    def __repr__(self) -> str:
        return f"<Package {self.name}>"


def _make_common_lisp() -> Package:
    package = Package("COMMON-LISP", nicknames=["CL"])
    for name in Path(__file__).with_name("cl_symbols.txt").read_text().split():
        package.external[name] = Symbol(name, package)
    return package


# COMMON-LISP and KEYWORD are the same in every registry: their symbols (NIL, T, keywords) are
# shared by all analyses in a process. Every other package belongs to one registry.
COMMON_LISP = _make_common_lisp()
KEYWORD = Package("KEYWORD")
# Internal symbols of cram-sfi itself (backquote markers, core operators the expander emits).
# Shared by every registry; user code never needs to name them.
SFI_IMPL = Package("SFI-IMPL")
NIL: Symbol = COMMON_LISP.external["NIL"]
T: Symbol = COMMON_LISP.external["T"]


class PackageRegistry:
    """The packages known to one analysis, found by name or nickname."""

    def __init__(self) -> None:
        self._by_name: dict[str, Package] = {}
        for standard in (COMMON_LISP, KEYWORD, SFI_IMPL):
            self._by_name[standard.name] = standard
            for nickname in standard.nicknames:
                self._by_name[nickname] = standard
        self.common_lisp = COMMON_LISP
        self.keyword = KEYWORD
        self.cl_user = self.define("COMMON-LISP-USER", nicknames=["CL-USER"])
        self.cl_user.use_list.append(COMMON_LISP)

    def find(self, name: str) -> Package | None:
        return self._by_name.get(name)

    def define(self, name: str, nicknames: Iterable[str] = ()) -> Package:
        """Find or create the package `name`, adding `nicknames` to it."""
        package = self._by_name.get(name)
        if package is None:
            package = Package(name)
            self._by_name[name] = package
        for nickname in nicknames:
            if nickname not in package.nicknames and nickname != package.name:
                package.nicknames.append(nickname)
            self._by_name.setdefault(nickname, package)
        return package

    def absorb(self, placeholder: Package, package: Package) -> None:
        """Merge a placeholder package into `package`, which a defpackage defines under one of
        the placeholder's names: its symbols move home, its names now find `package`."""
        for table in ("internal", "external"):
            for name, symbol in getattr(placeholder, table).items():
                if package.find_symbol(name) is None:
                    getattr(package, table)[name] = symbol
                    if symbol.package is placeholder:
                        symbol.package = package
        for name in (placeholder.name, *placeholder.nicknames):
            if self._by_name.get(name) is placeholder:
                self._by_name[name] = package
                if name != package.name and name not in package.nicknames:
                    package.nicknames.append(name)
        for other in self._by_name.values():
            if placeholder in other.use_list:
                other.use_list[other.use_list.index(placeholder)] = package

    def all(self) -> list[Package]:
        """Every package once, in definition order."""
        return list(dict.fromkeys(self._by_name.values()))

    def forget(self, package: Package) -> None:
        """Take `package`'s name and nicknames out of the registry (DELETE-PACKAGE, and
        RENAME-PACKAGE before it registers the new names with `register`)."""
        for name in (package.name, *package.nicknames):
            if self._by_name.get(name) is package:
                del self._by_name[name]

    def register(self, package: Package) -> None:
        for name in (package.name, *package.nicknames):
            self._by_name[name] = package


def cl_symbol(name: str) -> Symbol:
    """The COMMON-LISP symbol `name` (it must be a standard symbol)."""
    return COMMON_LISP.external[name]


def keyword(name: str) -> Symbol:
    return KEYWORD.intern(name)


def impl_symbol(name: str) -> Symbol:
    """The SFI-IMPL symbol `name` (created on first use)."""
    return SFI_IMPL.intern(name)


# Backquote reads as (QUASIQUOTE x), `,x` as (UNQUOTE x), `,@x` as (UNQUOTE-SPLICING x).
QUASIQUOTE = impl_symbol("QUASIQUOTE")
UNQUOTE = impl_symbol("UNQUOTE")
UNQUOTE_SPLICING = impl_symbol("UNQUOTE-SPLICING")


class Cons:
    """A cons cell. Immutable once built (the reader fills positions while building, and
    patches `#n=` references), except while the sources load (`BuiltinContext.change_cons`)."""

    __slots__ = ("car", "cdr", "pos", "car_pos")

    def __init__(self, car: object, cdr: object, pos: Span | None = None,
                 car_pos: Span | None = None):
        self.car = car
        self.cdr = cdr
        self.pos = pos
        self.car_pos = car_pos

    def __iter__(self) -> Iterator[object]:
        """The elements of a proper list (a dotted tail is not yielded)."""
        cell: object = self
        while isinstance(cell, Cons):
            yield cell.car
            cell = cell.cdr

    def __repr__(self) -> str:
        return f"<Cons {self.car!r} . {self.cdr!r}>"


class Char:
    """A Lisp character."""

    __slots__ = ("code",)
    _cache: dict[int, Char] = {}

    def __new__(cls, code: int) -> Char:
        cached = cls._cache.get(code)
        if cached is None:
            cached = super().__new__(cls)
            cached.code = code
            cls._cache[code] = cached
        return cached

    @property
    def char(self) -> str:
        return chr(self.code)

    def __repr__(self) -> str:
        return f"<Char {self.char!r}>"


class SingleFloat(float):
    """A single-float: the value is rounded to IEEE 754 binary32 on construction."""

    __slots__ = ()

    def __new__(cls, value: float) -> SingleFloat:
        try:
            rounded = struct.unpack("f", struct.pack("f", value))[0]
        except OverflowError:
            rounded = float("inf") if value > 0 else float("-inf")
        return super().__new__(cls, rounded)


class LispVector:
    """A simple vector (`#(...)`); its items are an immutable tuple."""

    __slots__ = ("items",)

    def __init__(self, items: Iterable[object]):
        self.items = tuple(items)

    def __repr__(self) -> str:
        return f"<LispVector {self.items!r}>"


@dataclass(frozen=True, slots=True)
class Complex:
    """A complex number (`#C(real imag)`): both parts rationals or both floats of one format.
    Build one with the arithmetic's canonicalising constructor, not directly: a rational
    complex with a zero imaginary part is that rational."""

    real: object
    imag: object


class LispArray:
    """An array of rank other than 1 (`#2A((1 2) (3 4))`, `#0A x`): the dimensions and the
    items in row-major order, both immutable tuples. Rank-1 arrays are LispVector, BitVector
    or strings."""

    __slots__ = ("dimensions", "items", "element_type")

    def __init__(self, dimensions: Iterable[int], items: Iterable[object],
                 element_type: object = None):
        self.dimensions = tuple(dimensions)
        self.items = tuple(items)
        self.element_type = element_type if element_type is not None else T

    def __repr__(self) -> str:
        return f"<LispArray {self.dimensions!r} {self.items!r}>"


class BitVector:
    """A simple bit vector (`#*1011`); its bits are an immutable tuple of 0 and 1."""

    __slots__ = ("items",)

    def __init__(self, items: Iterable[int]):
        self.items = tuple(items)

    def __repr__(self) -> str:
        return f"<BitVector {''.join(map(str, self.items))}>"


@dataclass(frozen=True, slots=True)
class Pathname:
    """A pathname (`#P"/a/b/c.lisp"`), its components as Common Lisp has them: NIL for a
    missing one, `directory` a list such as (:ABSOLUTE "a" "b") or NIL, `version` NIL or
    :NEWEST / an integer (components are Lisp values)."""

    host: object
    device: object
    directory: object
    name: object
    type: object
    version: object


def make_ratio(numerator: int, denominator: int) -> int | Fraction:
    """A rational in canonical form: an int when the denominator divides the numerator."""
    value = Fraction(numerator, denominator)
    return value.numerator if value.denominator == 1 else value


def complex_literal(real: object, imag: object) -> object:
    """The number `#C(real imag)` reads as: the rational `real` when both parts are rational
    and `imag` is 0; otherwise a Complex with both parts rational, or both floats of the wider
    format of the two (a rational part rounded to it). The machine's arithmetic builds its
    results with `machine.builtins.numbers.make_complex`, which converts as SBCL does."""
    kinds = {type(real), type(imag)}
    if float in kinds:
        return Complex(float(real), float(imag))
    if SingleFloat in kinds:
        return Complex(SingleFloat(real), SingleFloat(imag))
    return real if imag == 0 else Complex(real, imag)


def lisp_list(items: Iterable[object], tail: object = NIL) -> object:
    """A Lisp list of `items` (ending in `tail`)."""
    result = tail
    for item in reversed(list(items)):
        result = Cons(item, result)
    return result


def is_list(value: object) -> bool:
    return value is NIL or isinstance(value, Cons)


def iter_list(value: object) -> Iterator[object]:
    """The elements of a proper list; NIL gives nothing."""
    while isinstance(value, Cons):
        yield value.car
        value = value.cdr


def list_items(value: object) -> list[object]:
    return list(iter_list(value))


def substituted(tree: object, replace) -> object:
    """`tree` with `replace` applied to it and, inside it, to every car and every cdr before
    it is looked into (what replaces a part may be a cons, which is then walked too). A cons
    whose parts are unchanged is kept, so is the identity of a tree nothing changes in.
    Along a list without recursion: only its elements recurse."""
    tree = replace(tree)
    if type(tree) is not Cons:
        return tree
    cells, tail = [], tree
    while type(tail) is Cons:
        cells.append(tail)
        tail = replace(tail.cdr)
    result = tail
    for cell in reversed(cells):
        first = substituted(cell.car, replace)
        result = cell if first is cell.car and result is cell.cdr else Cons(first, result)
    return result


def truthy(value: object) -> bool:
    """Lisp truth: everything but NIL is true."""
    return value is not NIL


def as_bool(flag: bool) -> Symbol:
    return T if flag else NIL


def span_of(form: object) -> Span | None:
    """The source span of a read list form, if it has one."""
    return form.pos if isinstance(form, Cons) else None
