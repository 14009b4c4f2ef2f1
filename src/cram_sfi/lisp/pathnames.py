"""Unix namestrings <-> Pathname components, as SBCL parses and prints them.

`/a/../b/c.d` has directory (:ABSOLUTE "a" :UP "b"), name "c", type "d" and version :NEWEST
(NIL when there is no name); `*` is :WILD, `**` as a directory :WILD-INFERIORS, a leading `~`
:HOME; the last dot not at the start of the name starts the type; `\\` escapes a character.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Pathname, keyword, lisp_list


class UnixHost:
    """The host of every Unix pathname (SBCL's SB-IMPL::UNIX-HOST)."""

    __slots__ = ()

    def lisp_print(self, escape: bool) -> str:
        return "#<SB-IMPL::UNIX-HOST>"


UNIX_HOST = UnixHost()
_ABSOLUTE, _RELATIVE = keyword("ABSOLUTE"), keyword("RELATIVE")
_UP, _HOME = keyword("UP"), keyword("HOME")
_WILD, _WILD_INFERIORS, _NEWEST = keyword("WILD"), keyword("WILD-INFERIORS"), keyword("NEWEST")


def parse_namestring(text: str) -> Pathname:
    """The pathname a Unix namestring denotes."""
    pieces = _split_unescaped(text, "/")
    *directories, file = pieces
    directory = _directory(directories) if directories else NIL
    name, type_ = _name_and_type(file)
    return Pathname(UNIX_HOST, NIL, directory, name, type_, NIL if name is NIL else _NEWEST)


def _split_unescaped(text: str, separator: str) -> list[tuple[str, bool]]:
    """`text` cut at unescaped `separator`s: (piece without escapes, whether anything was
    escaped) each; escaped separators stay in their piece."""
    pieces: list[tuple[str, bool]] = []
    chars: list[str] = []
    escaped = False
    index = 0
    while index < len(text):
        char = text[index]
        if char == "\\" and index + 1 < len(text):
            chars.append("\\" + text[index + 1])
            escaped = True
            index += 2
            continue
        if char == separator:
            pieces.append(("".join(chars), escaped))
            chars, escaped = [], False
        else:
            chars.append(char)
        index += 1
    pieces.append(("".join(chars), escaped))
    return pieces


def _directory(pieces: list[tuple[str, bool]]) -> object:
    first = pieces[0][0]
    if first == "":
        components, rest = [_ABSOLUTE], pieces[1:]
    elif first == "~":
        components, rest = [_ABSOLUTE, _HOME], pieces[1:]
    else:
        components, rest = [_RELATIVE], pieces
    for piece, escaped in rest:
        if piece == "":
            continue
        components.append(_directory_component(piece, escaped))
    return lisp_list(components)


def _directory_component(piece: str, escaped: bool) -> object:
    if not escaped:
        if piece == "..":
            return _UP
        if piece == "*":
            return _WILD
        if piece == "**":
            return _WILD_INFERIORS
    return _unescape(piece)


def _name_and_type(file: tuple[str, bool]) -> tuple[object, object]:
    text, _escaped = file
    if text == "":
        return NIL, NIL
    dot = _last_unescaped_dot(text)
    if dot <= 0:
        return _file_component(text), NIL
    return _file_component(text[:dot]), _file_component(text[dot + 1:])


def _last_unescaped_dot(text: str) -> int:
    index, found = 0, -1
    while index < len(text):
        if text[index] == "\\":
            index += 2
            continue
        if text[index] == ".":
            found = index
        index += 1
    return found


def _file_component(text: str) -> object:
    return _WILD if text == "*" else _unescape(text)


def _unescape(text: str) -> str:
    return text.replace("\\\\", "\0").replace("\\", "").replace("\0", "\\")


def namestring(pathname: Pathname) -> str:
    """The Unix namestring of `pathname` (SBCL's NAMESTRING)."""
    parts = [_directory_text(pathname.directory)]
    name, type_ = pathname.name, pathname.type
    if name is not NIL:
        parts.append(_component_text(name, dots_from=1 if type_ is NIL else None))
    if type_ is not NIL:
        parts.append("." + _component_text(type_, dots_from=0))
    return "".join(parts)


def _directory_text(directory: object) -> str:
    if directory is NIL:
        return ""
    components = list(_iter(directory))
    head, rest = components[0], components[1:]
    text = "/" if head is _ABSOLUTE else ""
    if rest and rest[0] is _HOME:
        text, rest = "~/", rest[1:]
    for component in rest:
        text += _directory_component_text(component) + "/"
    return text


def _directory_component_text(component: object) -> str:
    special = {_UP: "..", _WILD: "*", _WILD_INFERIORS: "**"}.get(component)
    return special if special is not None else _component_text(component, dots_from=None)


def _component_text(component: object, dots_from: int | None) -> str:
    """A component as the namestring writes it; dots from index `dots_from` on are escaped
    (a name's when there is no type, but for a leading one; every dot of a type)."""
    if component is _WILD:
        return "*"
    text = str(component).replace("\\", "\\\\").replace("/", "\\/").replace("*", "\\*")
    if dots_from is not None and "." in text[dots_from:]:
        text = text[:dots_from] + text[dots_from:].replace(".", "\\.")
    return text


def _iter(value: object):
    while value is not NIL:
        yield value.car
        value = value.cdr
