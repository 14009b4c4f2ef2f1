"""Files: to a plan no file exists, and none comes to exist (docs/semantics.md, "Files and the
host"). Reading a file is a FILE-ERROR, a file opened for output takes what is written and
drops it, and asking about a file is a FILE-ERROR or NIL as SBCL answers for a missing one.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Pathname, T, cl_symbol, keyword
from cram_sfi.lisp.pathnames import parse_namestring
from cram_sfi.lisp.printer import prin1_to_string
from cram_sfi.machine.builtins.pathnames import any_namestring, to_pathname
from cram_sfi.machine.builtins.registry import (
    BuiltinContext,
    LispError,
    Values,
    builtin,
    parse_keywords,
)
from cram_sfi.machine.streams import FileStream

_INPUT, _OUTPUT, _IO, _PROBE = (keyword(name) for name in ("INPUT", "OUTPUT", "IO", "PROBE"))
_ERROR, _CREATE = keyword("ERROR"), keyword("CREATE")
_CHARACTER_TYPES = (cl_symbol("CHARACTER"), cl_symbol("BASE-CHAR"), keyword("DEFAULT"))


def missing_file(ctx: BuiltinContext, designator: object, doing: str) -> LispError:
    path = to_pathname(ctx, designator)
    return LispError("FILE-ERROR", f"{doing}: the file {any_namestring(path)} does not "
                                   "exist", PATHNAME=path)


@builtin("OPEN", context=True)
def open_file(ctx: BuiltinContext, filespec: object, *keywords: object) -> object:
    """(open filespec &key direction element-type if-exists if-does-not-exist
    external-format): for input, the missing file is a FILE-ERROR (or NIL, or an empty
    stream with :if-does-not-exist :create); for output, a stream that drops its output."""
    options = parse_keywords(keywords, ("DIRECTION", "ELEMENT-TYPE", "IF-EXISTS",
                                        "IF-DOES-NOT-EXIST", "EXTERNAL-FORMAT"), "OPEN")
    path = to_pathname(ctx, filespec)
    direction = options.get("DIRECTION", _INPUT)
    if direction not in (_INPUT, _OUTPUT, _IO, _PROBE):
        shown = prin1_to_string(direction, pretty=False)
        raise LispError("TYPE-ERROR", f"OPEN: bad :direction {shown}", DATUM=direction,
                        EXPECTED_TYPE=NIL)
    missing = options.get("IF-DOES-NOT-EXIST", _default_if_missing(direction, options))
    if missing is NIL:
        return NIL
    if missing is not _CREATE:
        raise missing_file(ctx, path, "OPEN")
    element_type = options.get("ELEMENT-TYPE", cl_symbol("CHARACTER"))
    if element_type in _CHARACTER_TYPES:
        element_type = cl_symbol("CHARACTER")
    stream = FileStream(path, ctx.allocate(0), direction, element_type)
    if direction is _PROBE:
        stream.close(ctx)
    return stream


def _default_if_missing(direction: object, options: dict[str, object]) -> object:
    if direction is _PROBE:
        return NIL
    if direction is _INPUT or options.get("IF-EXISTS") in (keyword("OVERWRITE"),
                                                           keyword("APPEND")):
        return _ERROR
    return _CREATE


@builtin("PROBE-FILE", context=True)
def probe_file(ctx: BuiltinContext, designator: object) -> object:
    to_pathname(ctx, designator)
    return NIL


@builtin("DIRECTORY", context=True)
def directory(ctx: BuiltinContext, designator: object, *keywords: object) -> object:
    """(directory pathspec &key resolve-symlinks): no file matches."""
    parse_keywords(keywords, ("RESOLVE-SYMLINKS",), "DIRECTORY")
    to_pathname(ctx, designator)
    return NIL


@builtin("TRUENAME", context=True)
def truename(ctx: BuiltinContext, designator: object) -> Pathname:
    """A file stream's pathname; any other file does not exist."""
    if type(designator) is FileStream:
        return designator.pathname
    raise missing_file(ctx, designator, "TRUENAME")


@builtin("DELETE-FILE", context=True)
def delete_file(ctx: BuiltinContext, designator: object) -> object:
    raise missing_file(ctx, designator, "DELETE-FILE")


@builtin("RENAME-FILE", context=True)
def rename_file(ctx: BuiltinContext, designator: object, new_name: object) -> object:
    to_pathname(ctx, new_name)
    raise missing_file(ctx, designator, "RENAME-FILE")


@builtin("FILE-AUTHOR", context=True)
def file_author(ctx: BuiltinContext, designator: object) -> object:
    raise missing_file(ctx, designator, "FILE-AUTHOR")


@builtin("FILE-WRITE-DATE", context=True)
def file_write_date(ctx: BuiltinContext, designator: object) -> object:
    raise missing_file(ctx, designator, "FILE-WRITE-DATE")


@builtin("ENSURE-DIRECTORIES-EXIST", context=True)
def ensure_directories_exist(ctx: BuiltinContext, designator: object,
                             *keywords: object) -> Values:
    """(ensure-directories-exist pathspec &key verbose mode) => pathspec, T: the
    directories did not exist and were made (where nothing is kept)."""
    parse_keywords(keywords, ("VERBOSE", "MODE"), "ENSURE-DIRECTORIES-EXIST")
    to_pathname(ctx, designator)
    return Values((designator, T))


@builtin("LOAD", context=True)
def load(ctx: BuiltinContext, filespec: object, *keywords: object) -> object:
    """(load filespec &key verbose print if-does-not-exist external-format): the analysed
    systems are loaded before the plan runs; a file loaded at run time does not exist."""
    options = parse_keywords(keywords, ("VERBOSE", "PRINT", "IF-DOES-NOT-EXIST",
                                        "EXTERNAL-FORMAT"), "LOAD")
    if options.get("IF-DOES-NOT-EXIST", T) is NIL:
        to_pathname(ctx, filespec)
        return NIL
    raise missing_file(ctx, filespec, "LOAD")


@builtin("COMPILE-FILE", context=True)
def compile_file(ctx: BuiltinContext, input_file: object, *keywords: object) -> object:
    raise missing_file(ctx, input_file, "COMPILE-FILE")


@builtin("USER-HOMEDIR-PATHNAME")
def user_homedir_pathname(host: object = NIL) -> Pathname:
    """(user-homedir-pathname &optional host): a stand-in, #P"/home/robot/"."""
    return parse_namestring("/home/robot/")
