"""Character names as `#\\name` and NAME-CHAR accept them (SBCL 2.2.9's rules, asked of SBCL).

A name is looked up without regard to case: the names SBCL prints (`Nul`, `Esc`, `Rubout`,
`LATIN_SMALL_LETTER_A`, ...), their alternatives (`Null`, `Escape`, `Altmode`, `Del`, `Sp`,
`Lf`, ...), `U+41` or `U41` (a code in hexadecimal), and `^A` (a control character).
"""

from __future__ import annotations

import re
import unicodedata

from cram_sfi.lisp.printer import char_name

CHAR_CODE_LIMIT = 0x110000

_ALTERNATIVE_NAMES = {
    "null": 0, "escape": 27, "altmode": 27, "del": 127, "delete": 127, "sp": 32, "nl": 10,
    "linefeed": 10, "lf": 10, "bs": 8, "ht": 9, "ff": 12, "cr": 13,
}
_HEX_CODE = re.compile(r"[uU]\+?([0-9a-fA-F]+)")
# Names Python derives from the code point, which SBCL's tables do not have.
_UNNAMED_IN_SBCL = ("CJK_UNIFIED_IDEOGRAPH-", "CJK_COMPATIBILITY_IDEOGRAPH-", "TANGUT_IDEOGRAPH-")
_CONTROL = re.compile(r"\^([@-_a-z])")


def name_char(name: str) -> int | None:
    """The code of the character called `name`, None when no character is."""
    folded = name.lower()
    code = _LOW_NAMES.get(folded)
    if code is None:
        code = _ALTERNATIVE_NAMES.get(folded)
    if code is not None:
        return code
    hexadecimal = _HEX_CODE.fullmatch(name)
    if hexadecimal is not None:
        code = int(hexadecimal[1], 16)
        return code if code < CHAR_CODE_LIMIT else None
    control = _CONTROL.fullmatch(name)
    if control is not None:
        return ord(control[1].upper()) - 64
    return _unicode_name_char(name)


def _unicode_name_char(name: str) -> int | None:
    """The character whose name, as SBCL prints it, is `name` (any case)."""
    if " " in name:
        return None
    try:
        found = unicodedata.lookup(name.upper().replace("_", " "))
    except KeyError:
        return None
    if len(found) != 1 or unicodedata.name(found).replace(" ", "_") != name.upper():
        return None  # an alias, or a named sequence
    if name.upper().startswith(_UNNAMED_IN_SBCL):
        return None
    return ord(found)


_LOW_NAMES = {char_name(code).lower(): code for code in range(256)}
_LOW_NAMES["unicode_page"] = 0x1F5CF
