"""Pathnames as SBCL has them on Unix: parsing namestrings, writing them, merging.

Shared by the reader (`#P"..."`), the printer and the machine's pathname functions. A
pathname's components are Lisp values (see `Pathname` in data.py): the directory a list such
as (:ABSOLUTE "a" "b"), with :UP for "..", :WILD for "*", :WILD-INFERIORS for "**", :HOME for
a leading "~/" and (:HOME "user") for "~user/"; a name or type "*" is :WILD; the version is
:NEWEST when there is a name, else NIL. The host is NIL (SBCL's Unix host object is not
readable anyway). Wildcards inside a name ("a*b") stay part of the name: SBCL's patterns are
not modelled.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Cons, Pathname, iter_list, keyword, lisp_list

ABSOLUTE, RELATIVE = keyword("ABSOLUTE"), keyword("RELATIVE")
WILD, WILD_INFERIORS = keyword("WILD"), keyword("WILD-INFERIORS")
UP, BACK, HOME, NEWEST = keyword("UP"), keyword("BACK"), keyword("HOME"), keyword("NEWEST")
EMPTY = Pathname(NIL, NIL, NIL, NIL, NIL, NIL)
_SPECIAL = "*?[\\"  # characters a namestring escapes in names


class NamestringError(Exception):
    """A pathname that no namestring can stand for."""


def parse_namestring(text: str) -> Pathname:
    """The pathname a Unix namestring stands for."""
    *directory_pieces, file_piece = _split(text)
    name, kind = _file_part(file_piece)
    version = NEWEST if name is not NIL else NIL
    return Pathname(NIL, NIL, _directory(directory_pieces), name, kind, version)


def _directory(pieces: list[list[tuple[str, bool]]]) -> object:
    if not pieces:
        return NIL
    first, rest = pieces[0], pieces[1:]
    if not first:  # the namestring starts with a slash
        parts: list[object] = [ABSOLUTE]
    elif first[0] == ("~", False):
        user = _plain(first[1:])
        parts = [ABSOLUTE, lisp_list([HOME, user]) if user else HOME]
    else:
        parts, rest = [RELATIVE], pieces
    parts.extend(_directory_piece(piece) for piece in rest if piece)
    return lisp_list(parts)


def _split(text: str) -> list[list[tuple[str, bool]]]:
    """The text cut at unescaped slashes, each character with whether it was escaped."""
    pieces: list[list[tuple[str, bool]]] = [[]]
    escaped = False
    for ch in text:
        if escaped:
            pieces[-1].append((ch, True))
            escaped = False
        elif ch == "\\":
            escaped = True
        elif ch == "/":
            pieces.append([])
        else:
            pieces[-1].append((ch, False))
    return pieces


def _plain(piece: list[tuple[str, bool]]) -> str:
    return "".join(ch for ch, _ in piece)


def _is(piece: list[tuple[str, bool]], text: str) -> bool:
    return len(piece) == len(text) and all(ch == want and not escaped
                                           for (ch, escaped), want in zip(piece, text,
                                                                          strict=True))


def _directory_piece(piece: list[tuple[str, bool]]) -> object:
    if _is(piece, ".."):
        return UP
    if _is(piece, "**"):
        return WILD_INFERIORS
    if _is(piece, "*"):
        return WILD
    return _plain(piece)


def _file_part(piece: list[tuple[str, bool]]) -> tuple[object, object]:
    """Name and type: the type follows the last unescaped dot that is not the first
    character."""
    if not piece:
        return NIL, NIL
    dots = [index for index, (ch, escaped) in enumerate(piece)
            if ch == "." and not escaped and index > 0]
    if not dots:
        return _wild_or(piece), NIL
    return _wild_or(piece[:dots[-1]]), _wild_or(piece[dots[-1] + 1:])


def _wild_or(piece: list[tuple[str, bool]]) -> object:
    return WILD if _is(piece, "*") else _plain(piece)


# --- namestrings --------------------------------------------------------------------------------

def namestring(pathname: Pathname) -> str:
    return directory_namestring(pathname) + file_namestring(pathname)


def directory_namestring(pathname: Pathname) -> str:
    directory = pathname.directory
    if directory is NIL:
        return ""
    parts = list(iter_list(directory))
    home_first = len(parts) > 1 and _is_home(parts[1])
    text = "/" if parts[0] is ABSOLUTE and not home_first else ""
    for part in parts[1:]:
        text += _directory_text(part) + "/"
    return text


def _is_home(part: object) -> bool:
    return part is HOME or isinstance(part, Cons) and part.car is HOME


def _directory_text(part: object) -> str:
    if _is_home(part):
        return "~" if part is HOME else "~" + part.cdr.car
    if part is UP:
        return ".."
    if part is WILD:
        return "*"
    if part is WILD_INFERIORS:
        return "**"
    if part is BACK:
        raise NamestringError(":BACK cannot be represented in namestrings.")
    return _escaped(part)


def file_namestring(pathname: Pathname) -> str:
    text = "" if pathname.name is NIL else _component_text(pathname.name)
    if pathname.type is NIL and "." in text[1:]:  # it would read back as a type
        text = text[0] + text[1:].replace(".", "\\.")
    if pathname.type is not NIL:  # every dot of a type is escaped: it reads back as one type
        text += "." + _component_text(pathname.type).replace(".", "\\.")
    return text


def _component_text(component: object) -> str:
    return "*" if component is WILD else _escaped(component)


def _escaped(text: str) -> str:
    return "".join("\\" + ch if ch in _SPECIAL else ch for ch in text)


# --- merging ------------------------------------------------------------------------------------

def merge_pathnames(pathname: Pathname, defaults: Pathname,
                    default_version: object = NEWEST) -> Pathname:
    """MERGE-PATHNAMES: missing components come from `defaults`; a relative directory is
    appended to the defaults' directory."""
    version = pathname.version
    if version is NIL and pathname.name is NIL:
        version = defaults.version
    if version is NIL:
        version = default_version
    return Pathname(_either(pathname.host, defaults.host), _either(pathname.device,
                                                                     defaults.device),
                    _merge_directories(pathname.directory, defaults.directory),
                    _either(pathname.name, defaults.name), _either(pathname.type,
                                                                   defaults.type),
                    version)


def _either(component: object, default: object) -> object:
    return default if component is NIL else component


def _merge_directories(directory: object, defaults: object) -> object:
    if directory is NIL:
        return defaults
    if not (isinstance(directory, Cons) and directory.car is RELATIVE
            and isinstance(defaults, Cons)):
        return directory
    merged: list[object] = list(iter_list(defaults))
    for part in iter_list(directory.cdr):
        if part is BACK and len(merged) > 1 and isinstance(merged[-1], str):
            merged.pop()
        else:
            merged.append(part)
    return lisp_list(merged)


def is_wild(component: object) -> bool:
    if component is WILD or component is WILD_INFERIORS:
        return True
    return isinstance(component, Cons) and any(part is WILD or part is WILD_INFERIORS
                                               for part in iter_list(component))
