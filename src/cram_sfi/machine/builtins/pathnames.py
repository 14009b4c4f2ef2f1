"""Pathnames: making, taking apart, parsing, merging, matching and translating them, as SBCL
does on Unix (the namestring rules are in lisp/pathnames.py).

A pathname designator is a pathname, a namestring or a file stream. Logical pathnames are
pathnames whose host is a logical host's name (a string): (setf logical-pathname-translations),
in the prelude, defines a host, and then "HOST:DIR;NAME.TYPE" parses as a logical pathname.
"""

from __future__ import annotations

from cram_sfi.lisp.data import (
    NIL,
    Cons,
    Pathname,
    as_bool,
    cl_symbol,
    impl_symbol,
    iter_list,
    keyword,
    lisp_list,
)
from cram_sfi.lisp.pathnames import (
    ABSOLUTE,
    BACK,
    EMPTY,
    HOME,
    NEWEST,
    RELATIVE,
    UP,
    WILD,
    WILD_INFERIORS,
    NamestringError,
    directory_namestring,
    file_namestring,
    is_wild,
    merge_pathnames,
    namestring,
    parse_namestring,
)
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.builtins.predicates import ATOMIC_TYPES
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    Values,
    builtin,
    parse_keywords,
    type_error,
)
from cram_sfi.machine.streams import FileStream, SynonymStream

DEFAULT_PATHNAME_DEFAULTS = cl_symbol("*DEFAULT-PATHNAME-DEFAULTS*")
LOGICAL_HOSTS = impl_symbol("*LOGICAL-HOSTS*")  # an alist: host name -> translations

_UNSPECIFIC = keyword("UNSPECIFIC")

ATOMIC_TYPES.update({
    "PATHNAME": lambda value: type(value) is Pathname,
    "LOGICAL-PATHNAME": lambda value: type(value) is Pathname and isinstance(value.host, str),
    # the types of the components, as SBCL defines them
    "PATHNAME-HOST": lambda value: value is NIL or type(value) is str,  # logical hosts
    "PATHNAME-DEVICE": lambda value: value in (NIL, _UNSPECIFIC) or type(value) is str,
    "PATHNAME-DIRECTORY": lambda value: value is NIL or type(value) is Cons,
    "PATHNAME-NAME": lambda value: value in (NIL, WILD, _UNSPECIFIC) or type(value) is str,
    "PATHNAME-TYPE": lambda value: value in (NIL, WILD, _UNSPECIFIC) or type(value) is str,
    "PATHNAME-VERSION": lambda value: (value in (NIL, WILD, NEWEST, _UNSPECIFIC)
                                       or type(value) is int),
})


def _special(ctx: BuiltinContext, symbol, default: object) -> object:
    """The variable's value; `default` while it is unbound (the prelude defines it) or when
    the context has no variables."""
    read = getattr(ctx, "special_value", None)
    try:
        return default if read is None else read(symbol)
    except LispError:
        return default


def default_pathname(ctx: BuiltinContext) -> Pathname:
    return to_pathname(ctx, _special(ctx, DEFAULT_PATHNAME_DEFAULTS, EMPTY))


def to_pathname(ctx: BuiltinContext, designator: object) -> Pathname:
    """The pathname a pathname designator stands for."""
    if type(designator) is Pathname:
        return designator
    if type(designator) is str:
        return parse(ctx, designator)
    if type(designator) is FileStream:
        return designator.pathname
    if type(designator) is SynonymStream:
        return to_pathname(ctx, designator.target(ctx))
    shown = prin1_to_string(designator, pretty=False)
    raise LispError("SIMPLE-TYPE-ERROR", f"{shown} is not a pathname designator",
                    DATUM=designator, EXPECTED_TYPE=cl_symbol("PATHNAME"))


def parse(ctx: BuiltinContext, text: str) -> Pathname:
    """A namestring: logical when it starts with a defined logical host and a colon."""
    host, colon, rest = text.partition(":")
    if colon and host.upper() in _logical_hosts(ctx):
        return parse_logical(host.upper(), rest)
    return parse_namestring(text)


def _logical_hosts(ctx: BuiltinContext) -> dict[str, object]:
    hosts = _special(ctx, LOGICAL_HOSTS, NIL)
    return {entry.car: entry.cdr for entry in iter_list(hosts)}


def parse_logical(host: str, text: str) -> Pathname:
    """HOST:DIR;DIR;NAME.TYPE.VERSION, in upper case; relative when it starts with ;."""
    *directories, file_part = text.upper().split(";")
    start = RELATIVE if directories and directories[0] == "" else ABSOLUTE
    directory = lisp_list([start, *(_logical_word(word, True) for word in directories
                                    if word)])
    name, kind, version = ([*file_part.split("."), "", ""])[:3]
    return Pathname(host, NIL, directory, _logical_word(name), _logical_word(kind),
                    _logical_version(version))


def _logical_word(word: str, directory: bool = False) -> object:
    if word == "":
        return NIL
    if word == "*":
        return WILD
    if word == "**" and directory:
        return WILD_INFERIORS
    return word


def _logical_version(word: str) -> object:
    if word == "":
        return NIL
    if word == "*":
        return WILD
    if word == "NEWEST":
        return NEWEST
    return int(word) if word.isdigit() else word


def logical_namestring(pathname: Pathname) -> str:
    parts = list(iter_list(pathname.directory))
    text = pathname.host + ":" + (";" if parts and parts[0] is RELATIVE else "")
    for part in parts[1:]:
        text += {WILD: "*", WILD_INFERIORS: "**"}.get(part, part) + ";"
    for prefix, component in (("", pathname.name), (".", pathname.type)):
        if component is not NIL:
            text += prefix + ("*" if component is WILD else component)
    return text


def any_namestring(pathname: Pathname) -> str:
    try:
        if isinstance(pathname.host, str):
            return logical_namestring(pathname)
        return namestring(pathname)
    except NamestringError as error:
        raise LispError("SIMPLE-ERROR", str(error)) from None


# --- making and taking apart --------------------------------------------------------------------

@builtin("PATHNAME", context=True)
def pathname(ctx: BuiltinContext, designator: object) -> Pathname:
    return to_pathname(ctx, designator)


@builtin("PATHNAMEP")
def pathnamep(value: object) -> object:
    return as_bool(type(value) is Pathname)


_COMPONENTS = ("HOST", "DEVICE", "DIRECTORY", "NAME", "TYPE", "VERSION")


@builtin("MAKE-PATHNAME", context=True)
def make_pathname(ctx: BuiltinContext, *keywords: object) -> Pathname:
    """(make-pathname &key host device directory name type version defaults case): the
    components not given come from the defaults (no merging of directories)."""
    given = parse_keywords(keywords, (*_COMPONENTS, "DEFAULTS", "CASE"), "MAKE-PATHNAME")
    if "DEFAULTS" in given:
        defaults = to_pathname(ctx, given["DEFAULTS"])
    else:
        defaults = Pathname(default_pathname(ctx).host, NIL, NIL, NIL, NIL, NIL)
    if "DIRECTORY" in given:
        given["DIRECTORY"] = _directory_argument(given["DIRECTORY"])
    for name in ("NAME", "TYPE"):
        if name in given and not _is_word(given[name]):
            raise type_error(given[name], "STRING")
    values = [given.get(name, getattr(defaults, name.lower())) for name in _COMPONENTS]
    return Pathname(*values)


def _is_word(component: object) -> bool:
    """A name or type: a string, NIL or :WILD."""
    return type(component) is str or component is NIL or component is WILD


def _directory_argument(directory: object) -> object:
    """A directory as MAKE-PATHNAME takes it: a string is (:absolute string), :wild is
    (:absolute :wild-inferiors)."""
    if type(directory) is str:
        return lisp_list([ABSOLUTE, directory])
    if directory is WILD:
        return lisp_list([ABSOLUTE, WILD_INFERIORS])
    if directory is NIL:
        return directory
    parts = list(iter_list(directory)) if isinstance(directory, Cons) else None
    if not parts or parts[0] not in (ABSOLUTE, RELATIVE) \
            or not all(_is_directory_part(part) for part in parts[1:]):
        shown = prin1_to_string(directory, pretty=False)
        raise LispError("SIMPLE-ERROR", f"{shown} is not a valid directory component")
    return directory


def _is_directory_part(part: object) -> bool:
    return (type(part) is str or part in _DIRECTORY_KEYWORDS
            or isinstance(part, Cons) and part.car is HOME)


_DIRECTORY_KEYWORDS = (WILD, WILD_INFERIORS, UP, BACK, HOME)


def _component_reader(component: str):
    def read(ctx: BuiltinContext, designator: object, *keywords: object) -> object:
        parse_keywords(keywords, ("CASE",), f"PATHNAME-{component}")
        return getattr(to_pathname(ctx, designator), component.lower())

    read.__doc__ = f"(pathname-{component.lower()} pathname &key case)"
    return read


for _component in _COMPONENTS:
    builtin(f"PATHNAME-{_component}", context=True)(_component_reader(_component))


# --- namestrings --------------------------------------------------------------------------------

@builtin("NAMESTRING", context=True)
def namestring_builtin(ctx: BuiltinContext, designator: object) -> str:
    return any_namestring(to_pathname(ctx, designator))


@builtin("FILE-NAMESTRING", context=True)
def file_namestring_builtin(ctx: BuiltinContext, designator: object) -> str:
    return file_namestring(to_pathname(ctx, designator))


@builtin("DIRECTORY-NAMESTRING", context=True)
def directory_namestring_builtin(ctx: BuiltinContext, designator: object) -> str:
    return directory_namestring(to_pathname(ctx, designator))


@builtin("HOST-NAMESTRING", context=True)
def host_namestring(ctx: BuiltinContext, designator: object) -> str:
    """"" for a Unix pathname; a logical pathname's host name."""
    host = to_pathname(ctx, designator).host
    return host if isinstance(host, str) else ""


@builtin("ENOUGH-NAMESTRING", context=True)
def enough_namestring(ctx: BuiltinContext, designator: object,
                      defaults: object = None) -> str:
    """(enough-namestring pathname &optional defaults): the namestring without the
    directory prefix it shares with the defaults."""
    path = to_pathname(ctx, designator)
    base = default_pathname(ctx) if defaults is None else to_pathname(ctx, defaults)
    parts, prefix = list(iter_list(path.directory)), list(iter_list(base.directory))
    directory = path.directory
    if prefix and prefix[0] is ABSOLUTE and parts[:len(prefix)] == prefix:
        rest = parts[len(prefix):]
        directory = lisp_list([RELATIVE, *rest]) if rest else NIL
    shortened = Pathname(NIL, NIL, directory, path.name, path.type, path.version)
    return directory_namestring(shortened) + file_namestring(path)


@builtin("PARSE-NAMESTRING", context=True)
def parse_namestring_builtin(ctx: BuiltinContext, thing: object, host: object = NIL,
                             defaults: object = None, *keywords: object) -> Values:
    """(parse-namestring thing &optional host defaults &key start end junk-allowed) =>
    pathname, the position where parsing stopped."""
    bounds = parse_keywords(keywords, ("START", "END", "JUNK-ALLOWED"), "PARSE-NAMESTRING")
    if type(thing) is not str:
        path = to_pathname(ctx, thing)
        return Values((path, bounds.get("START", 0)))
    start, end = bounds.get("START", 0), bounds.get("END", NIL)
    end = len(thing) if end is NIL else end
    # SBCL 2.2.9 answers the length parsed, not the position, when :start is given
    return Values((parse(ctx, thing[start:end]), end - start))


@builtin("MERGE-PATHNAMES", context=True)
def merge_pathnames_builtin(ctx: BuiltinContext, designator: object, defaults: object = None,
                            default_version: object = NEWEST) -> Pathname:
    """(merge-pathnames pathname &optional defaults default-version)"""
    base = default_pathname(ctx) if defaults is None else to_pathname(ctx, defaults)
    return merge_pathnames(to_pathname(ctx, designator), base, default_version)


@builtin("COMPILE-FILE-PATHNAME", context=True)
def compile_file_pathname(ctx: BuiltinContext, input_file: object,
                          *keywords: object) -> Pathname:
    """(compile-file-pathname input-file &key output-file): the fasl SBCL would write."""
    options = parse_keywords(keywords, ("OUTPUT-FILE", "EXTERNAL-FORMAT", "TRACE-FILE",
                                        "BLOCK-COMPILE", "EMIT-CFASL"),
                             "COMPILE-FILE-PATHNAME")
    source = merge_pathnames(to_pathname(ctx, input_file), default_pathname(ctx))
    fasl = Pathname(NIL, NIL, NIL, NIL, "fasl", NIL)
    result = merge_pathnames(fasl, source)
    if "OUTPUT-FILE" in options:
        result = merge_pathnames(to_pathname(ctx, options["OUTPUT-FILE"]), result)
    return result


# --- wildcards ----------------------------------------------------------------------------------

_FIELD_KEYS = {"HOST": "host", "DEVICE": "device", "DIRECTORY": "directory", "NAME": "name",
               "TYPE": "type", "VERSION": "version"}


@builtin("WILD-PATHNAME-P", context=True)
def wild_pathname_p(ctx: BuiltinContext, designator: object, field: object = NIL) -> object:
    """(wild-pathname-p pathname &optional field-key): true when (that field of) the
    pathname has a wildcard; the version's :NEWEST is no wildcard."""
    path = to_pathname(ctx, designator)
    if field is NIL:
        fields = ("directory", "name", "type")
    elif getattr(field, "name", None) in _FIELD_KEYS:
        fields = (_FIELD_KEYS[field.name],)
    else:
        raise type_error(field, "SYMBOL")
    return as_bool(any(is_wild(getattr(path, name)) for name in fields))


@builtin("PATHNAME-MATCH-P", context=True)
def pathname_match_p(ctx: BuiltinContext, designator: object, wildcard: object) -> object:
    """Whether the pathname matches the wildcard (whose missing components match all)."""
    return as_bool(_captures(to_pathname(ctx, designator), to_pathname(ctx, wildcard))
                   is not None)


def _captures(path: Pathname, wildcard: Pathname) -> tuple[list, object, object] | None:
    """What the wildcard's wild parts matched in `path`: a list per wild directory part, the
    name and the type; None when it does not match."""
    directory: list = []
    if wildcard.directory is not NIL:
        matched = _match(list(iter_list(path.directory)), list(iter_list(wildcard.directory)))
        if matched is None:
            return None
        directory = matched
    for name in ("name", "type"):
        wanted = getattr(wildcard, name)
        if wanted is not NIL and wanted is not WILD and wanted != getattr(path, name):
            return None
    return directory, path.name, path.type


def _match(parts: list, pattern: list) -> list | None:
    if not pattern:
        return [] if not parts else None
    head, rest = pattern[0], pattern[1:]
    if head is WILD_INFERIORS:
        for split in range(len(parts) + 1):
            tail = _match(parts[split:], rest)
            if tail is not None:
                return [parts[:split], *tail]
        return None
    if not parts:
        return None
    if head is WILD or head == parts[0]:
        tail = _match(parts[1:], rest)
        if tail is None:
            return None
        return [[parts[0]], *tail] if head is WILD else tail
    return None


@builtin("TRANSLATE-PATHNAME", context=True)
def translate_pathname(ctx: BuiltinContext, source: object, from_wildcard: object,
                       to_wildcard: object, *keywords: object) -> Pathname:
    """The `to` pathname with its wild parts filled by what `from`'s matched in `source`."""
    path = to_pathname(ctx, source)
    captures = _captures(path, to_pathname(ctx, from_wildcard))
    if captures is None:
        raise LispError("SIMPLE-ERROR", f"{any_namestring(path)} does not match the "
                                        "from-wildcard")
    return _translated(path, to_pathname(ctx, to_wildcard), captures)


def _translated(path: Pathname, to: Pathname,
                captures: tuple[list, object, object]) -> Pathname:
    directory_captures, name_capture, type_capture = captures
    directory_captures = list(directory_captures)
    if to.directory is NIL:
        directory = path.directory
    else:
        parts: list = []
        for part in iter_list(to.directory):
            if (part is WILD or part is WILD_INFERIORS) and directory_captures:
                parts.extend(directory_captures.pop(0))
            else:
                parts.append(part)
        directory = lisp_list(parts)
    return Pathname(to.host, to.device, directory, _filled(to.name, name_capture),
                    _filled(to.type, type_capture), path.version if to.version is WILD
                    else to.version)


def _filled(component: object, capture: object) -> object:
    if component is NIL or component is WILD:
        return capture
    if type(component) is str and "*" in component and type(capture) is str:
        return component.replace("*", capture, 1)
    return component


# --- logical pathnames --------------------------------------------------------------------------

@builtin("LOGICAL-PATHNAME", context=True)
def logical_pathname(ctx: BuiltinContext, designator: object) -> Pathname:
    path = to_pathname(ctx, designator)
    if not isinstance(path.host, str):
        raise LispError("SIMPLE-TYPE-ERROR", f"{any_namestring(path)} is not a logical "
                        "pathname: its host is not a defined logical host", DATUM=designator,
                        EXPECTED_TYPE=cl_symbol("LOGICAL-PATHNAME"))
    return path


@builtin("TRANSLATE-LOGICAL-PATHNAME", context=True)
def translate_logical_pathname(ctx: BuiltinContext, designator: object,
                               *keywords: object) -> Pathname:
    """A physical pathname itself; a logical one through its host's first matching
    translation (lower-cased, as SBCL does), until it is physical."""
    path = to_pathname(ctx, designator)
    for _ in range(100):
        if not isinstance(path.host, str):
            return path
        path = _translate_once(ctx, path)
    raise LispError("FILE-ERROR", "logical pathname translations loop", PATHNAME=designator)


def _translate_once(ctx: BuiltinContext, path: Pathname) -> Pathname:
    for translation in iter_list(_logical_hosts(ctx)[path.host]):
        source, target = list(iter_list(translation))[:2]
        from_wildcard = parse_logical(path.host, source) if type(source) is str \
            else to_pathname(ctx, source)
        captures = _captures(path, from_wildcard)
        if captures is not None:
            directory, name, kind = captures
            lowered = ([[_lower(part) for part in capture] for capture in directory],
                       _lower(name), _lower(kind))
            return _translated(path, to_pathname(ctx, target), lowered)
    raise LispError("FILE-ERROR", f"No translation for {logical_namestring(path)}",
                    PATHNAME=path)


def _lower(part: object) -> object:
    return part.lower() if type(part) is str else part

