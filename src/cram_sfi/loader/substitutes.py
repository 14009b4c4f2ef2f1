"""The systems cram-sfi does not load from source, and why: one table, listed in docs/model.md
("Built-in substitutes").

`always`: the real source is never loaded, even when found: its own code needs threads
(sb-thread), foreign code (CFFI), ROS (a node, topics, services, actionlib, tf, message types)
or the host Lisp, or cram-sfi's model owns its entry points. The prelude defines what cram-sfi
has of it, possibly nothing: then what the system defines is unknown to the analysis.
`fallback`: the real source is loaded when found, else cram-sfi's version stands in silently.
A system that only logs through roslisp (ros-info & co.) needs no substitute of its own.
"""

from __future__ import annotations

from enum import Enum


class Substitution(Enum):
    ALWAYS = "always"
    FALLBACK = "fallback"


ALWAYS, FALLBACK = Substitution.ALWAYS, Substitution.FALLBACK

SUBSTITUTES: dict[str, Substitution] = {
    # CRAM's core, where the model stands in (machine/prelude, model/prelude).
    "cram-language": ALWAYS,         # tasks and fluents are sb-thread threads; prelude 10-cpl
    "cram-utilities": FALLBACK,      # pure Lisp but its threads (sb-thread substitute)
    "cram-designators": ALWAYS,      # the model's native designators; resolving one is a
                                     # reasoning subroutine of the worst case
    "cram-executive": ALWAYS,        # exe:perform is the model's atomic-action boundary
    "cram-prolog": ALWAYS,           # the model's Prolog engine (worst case for unknown goals)
    "cram-common-failures": FALLBACK,           # plain define-conditions; prelude 20-failures
    "cram-designator-specification": FALLBACK,  # spec:property; prelude 40-prolog
    # CRAM systems whose own code needs threads, ROS or foreign code (no substitute yet).
    "cram-process-modules": ALWAYS,  # process modules run in sb-thread threads, sb-ext timers
    "cram-projection": ALWAYS,       # projection clocks: sb-thread mutexes and wait queues
    "cram-execution-trace": ALWAYS,  # sb-thread mutexes; episodes stored with cl-store
    "cram-tf": ALWAYS,               # a tf listener and broadcaster (cl-tf, tf2_msgs, roslisp)
    "cram-json-prolog": ALWAYS,      # KnowRob queries over a ROS service (json_prolog_msgs)
    "cram-simple-actionlib-client": ALWAYS,     # actionlib clients
    "cram-pr2-low-level": ALWAYS,    # the PR2's actionlib and topic interfaces
    "cram-boxy-low-level": ALWAYS,   # Boxy's actionlib and topic interfaces
    "cram-physics-utils": ALWAYS,    # CFFI bindings to a C++ library (qhull, ...)
    "cffi-ros-utils": ALWAYS,        # CFFI
    "cl-bullet": ALWAYS,             # CFFI bindings to the Bullet physics engine
    "cl-bullet-vis": ALWAYS,         # OpenGL windows over cl-bullet
    "cl-glx": ALWAYS,                # CFFI bindings to GLX
    "synchronization-tools": ALWAYS,  # wrappers of sb-thread
    "trivial-garbage": ALWAYS,       # weak pointers and finalizers of the host (sb-ext)
    "trivial-features": ALWAYS,      # probes the host (sb-alien); *features* are --feature's
    # ROS, outside the corpus (message systems are matched by suffix: substitution_of).
    "roslisp": ALWAYS,               # the ROS client; prelude 05-roslisp has its logging
    "roslisp-utilities": ALWAYS, "roslisp-msg-protocol": ALWAYS, "actionlib": ALWAYS,
    "cl-tf": ALWAYS, "cl-tf2": ALWAYS, "ros-load-manifest": ALWAYS,
    # Foreign code, outside the corpus.
    "cffi": ALWAYS, "cffi-grovel": ALWAYS, "cl-opengl": ALWAYS, "cl-glu": ALWAYS,
    "cl-glut": ALWAYS, "gsll": ALWAYS,
    # The host Lisp: ASDF itself and SBCL's contrib modules. Prelude 06-sbcl provides the
    # packages of those marked so (SBCL's own SB-EXT, SB-THREAD, ... need no system).
    "asdf": ALWAYS, "uiop": ALWAYS,  # the build tool: cram-sfi's loader does its work
    "sb-concurrency": ALWAYS,        # prelude 06-sbcl: queues and mailboxes of one thread
    "sb-queue": ALWAYS,              # prelude 06-sbcl: SB-CONCURRENCY's queues, as SBCL has
    "sb-introspect": ALWAYS,         # prelude 06-sbcl: function-lambda-list
    "sb-rotate-byte": ALWAYS,        # prelude 06-sbcl: rotate-byte
    "sb-posix": ALWAYS,              # prelude 06-sbcl: the package; its calls are refused
                                     # (the host's system calls are not modelled)
    "sb-cltl2": ALWAYS,              # not provided: environments of SBCL's compiler
    "sb-rt": ALWAYS,                 # not provided: the regression tester of test systems
}

# roslisp generates a system per ROS package's messages (geometry_msgs-msg) and services
# (std_srvs-srv).
_ROS_MESSAGE_SUFFIXES = ("-msg", "-srv")


def substitution_of(name: str) -> Substitution | None:
    """How system `name` is substituted, or None: it is loaded from source."""
    if name.endswith(_ROS_MESSAGE_SUFFIXES):
        return ALWAYS
    return SUBSTITUTES.get(name)
