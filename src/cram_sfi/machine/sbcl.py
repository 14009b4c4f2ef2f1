"""SBCL's operations on foreign memory, file descriptors and the host's system calls, which the
machine does not model: calling one ends the path as incomplete, naming it and where it was
called (never a silent success). And the end of a wait no thread can end (prelude/06-sbcl.lisp).
"""

from __future__ import annotations

from cram_sfi.machine.primitives import primitive
from cram_sfi.machine.values import IncompletePath

# What needs foreign memory, file descriptors or the host's system calls.
NOT_MODELLED = (
    "SB-ALIEN:ALIEN-SAP", "SB-ALIEN:MAKE-ALIEN", "SB-ALIEN:FREE-ALIEN", "SB-ALIEN:DEREF",
    "SB-ALIEN:SLOT", "SB-ALIEN:EXTERN-ALIEN", "SB-ALIEN:ALIEN-FUNCALL",
    "SB-ALIEN:LOAD-SHARED-OBJECT", "SB-SYS:SAP-REF-8", "SB-SYS:SAP-REF-16",
    "SB-SYS:SAP-REF-32", "SB-SYS:SAP-REF-64", "SB-SYS:SAP-INT", "SB-SYS:INT-SAP",
    "SB-SYS:VECTOR-SAP", "SB-SYS:ADD-FD-HANDLER", "SB-SYS:REMOVE-FD-HANDLER",
    "SB-SYS:FD-STREAM-FD", "SB-SYS:MAKE-FD-STREAM", "SB-UNIX:UNIX-CLOSE",
    "SB-UNIX:UNIX-OPEN", "SB-UNIX:UNIX-READ", "SB-UNIX:UNIX-WRITE", "SB-UNIX:UNIX-GETPID",
    "SB-POSIX:MKTEMP", "SB-POSIX:MKSTEMP", "SB-POSIX:GETPID", "SB-POSIX:GETENV",
    "SB-POSIX:OPEN", "SB-POSIX:CLOSE", "SB-POSIX:UNLINK", "SB-POSIX:GETCWD",
    "SB-EXT:RUN-PROGRAM",
)


def not_modelled(name: str, m, args, node) -> None:
    raise IncompletePath(f"unsupported construct {name}{_where(node)}: "
                         "foreign memory and the host's system calls are not modelled")


def _where(node) -> str:
    pos = getattr(getattr(node, "form", None), "pos", None)
    return f" at {pos}" if pos is not None else ""


for _name in NOT_MODELLED:
    primitive(_name, 0, None)(lambda m, args, node, _name=_name: not_modelled(_name, m, args,
                                                                              node))


@primitive("SFI-IMPL:%NOT-MODELLED", 1, 1)
def not_modelled_form(m, args, node) -> None:
    """(%not-modelled 'name): the expansion of a macro the machine does not model."""
    not_modelled(args[0].qualified_name(), m, args, node)


@primitive("SFI-IMPL:%INCOMPLETE", 1, 1)
def incomplete(m, args, node) -> None:
    """(%incomplete reason): the path cannot go on faithfully (a wait no thread can end)."""
    raise IncompletePath(f"{args[0]}{_where(node)}")
