"""The compiled core language (nodes) and the continuation (frames).

A node is evaluated by `node.eval(m)`: it either leaves its value in `m.value` (and `m.mv`), or
pushes a frame on `m.kont` and sets `m.node` to a sub-node. A frame is resumed by
`frame.resume(m)` with the value of the sub-node in `m.value`; it pops itself first. Nodes and
frames are immutable once built, so a continuation can be shared by any number of states.

"Simple" nodes (constants, variable references, lambdas) have `value_in(m)`, which computes the
value without a step; compound nodes evaluate their simple children inline.
"""

from __future__ import annotations

from cram_sfi.lisp.data import NIL, Symbol
from cram_sfi.machine.builtins.registry import LispError
from cram_sfi.machine.values import Closure
from cram_sfi.solver.terms import Sym


class Node:
    __slots__ = ("form",)
    simple = False

    def eval(self, m) -> None:  # pragma: no cover - abstract
        raise NotImplementedError


class Frame:
    __slots__ = ("next",)

    def resume(self, m) -> None:  # pragma: no cover - abstract
        raise NotImplementedError


# ---------------------------------------------------------------------------------------------
# The bottom of every continuation

class Halt(Frame):
    __slots__ = ()

    def __init__(self) -> None:
        self.next = None

    def resume(self, m) -> None:
        m.halt()


HALT = Halt()


# ---------------------------------------------------------------------------------------------
# Simple nodes

class Const(Node):
    """(quote x), self-evaluating atoms."""

    __slots__ = ("value",)
    simple = True

    def __init__(self, value: object, form: object = None):
        self.value = value
        self.form = form

    def value_in(self, m) -> object:
        return self.value

    def eval(self, m) -> None:
        m.value = self.value
        m.mv = None


class LexVar(Node):
    """A lexical variable at (depth, index) of the environment; `binding.boxed`: in the heap."""

    __slots__ = ("depth", "index", "binding")
    simple = True

    def __init__(self, depth: int, index: int, binding, form: object = None):
        self.depth = depth
        self.index = index
        self.binding = binding
        self.form = form

    def value_in(self, m) -> object:
        env = m.env
        for _ in range(self.depth):
            env = env[0]
        value = env[self.index]
        if self.binding.boxed:
            return m.heap[value]
        return value

    def eval(self, m) -> None:
        m.value = self.value_in(m)
        m.mv = None


class SpecialVar(Node):
    """A dynamic (special) or global variable."""

    __slots__ = ("symbol",)
    simple = True

    def __init__(self, symbol: Symbol, form: object = None):
        self.symbol = symbol
        self.form = form

    def value_in(self, m) -> object:
        return m.special_value(self.symbol)

    def eval(self, m) -> None:
        m.value = m.special_value(self.symbol)
        m.mv = None


class Lambda(Node):
    """(function (lambda lambda-list body...)): makes a closure."""

    __slots__ = ("info",)
    simple = True

    def __init__(self, info, form: object = None):
        self.info = info
        self.form = form

    def value_in(self, m) -> object:
        return Closure(self.info, m.env)

    def eval(self, m) -> None:
        m.value = Closure(self.info, m.env)
        m.mv = None


class GlobalFunction(Node):
    """(function name) for a global function name."""

    __slots__ = ("name",)
    simple = True

    def __init__(self, name: object, form: object = None):
        self.name = name
        self.form = form

    def value_in(self, m) -> object:
        return m.image.function_object(self.name)

    def eval(self, m) -> None:
        m.value = m.image.function_object(self.name)
        m.mv = None


# ---------------------------------------------------------------------------------------------
# Sequencing

class Progn(Node):
    """(progn form...)"""

    __slots__ = ("body",)

    def __init__(self, body: tuple[Node, ...], form: object = None):
        self.body = body
        self.form = form

    def eval(self, m) -> None:
        run_sequence(m, self.body, 0)


def run_sequence(m, body: tuple[Node, ...], start: int) -> None:
    """Evaluate body[start:], the last form in tail position."""
    last = len(body) - 1
    if last < start:
        m.value = NIL
        m.mv = None
        return
    index = start
    while index < last:
        node = body[index]
        if not node.simple:
            m.kont = SequenceFrame(body, index + 1, m.env, m.kont)
            m.node = node
            return
        node.value_in(m)  # for its errors (an unbound variable); the value is discarded
        index += 1
    m.node = body[last]


class SequenceFrame(Frame):
    __slots__ = ("body", "index", "env")

    def __init__(self, body, index, env, next_frame):
        self.body = body
        self.index = index
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.env
        run_sequence(m, self.body, self.index)


# ---------------------------------------------------------------------------------------------
# Conditionals

class ResumeNode(Frame):
    """Resume a node with the value of its sub-node, in the node's environment."""

    __slots__ = ("node", "env")

    def __init__(self, node, env, next_frame):
        self.node = node
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.env
        self.node.resume_with(m, m.value)


class If(Node):
    """(if test then [else])"""

    __slots__ = ("test", "then", "otherwise")

    def __init__(self, test: Node, then: Node, otherwise: Node, form: object = None):
        self.test = test
        self.then = then
        self.otherwise = otherwise
        self.form = form

    def eval(self, m) -> None:
        if self.test.simple:
            self.resume_with(m, self.test.value_in(m))
        else:
            m.kont = ResumeNode(self, m.env, m.kont)
            m.node = self.test

    def resume_with(self, m, value: object) -> None:
        if value is NIL:
            m.node = self.otherwise
        elif type(value) is Sym:
            m.fork_on(value, self.then, self.otherwise, self)
        else:
            m.node = self.then


# ---------------------------------------------------------------------------------------------
# Calls

class Apply(Node):
    """Applies a function value to argument values: to run a macro expander, or to call a
    function again once a value of unknown shape it was given has taken one (so the state
    cache describes it by its function and arguments, not by identity)."""

    __slots__ = ("function", "args")

    def __init__(self, function: object, args: tuple):
        self.function = function
        self.args = args
        self.form = None

    def eval(self, m) -> None:
        m.apply(self.function, self.args)


class Call(Node):
    """(name arg...) for a global function `name`."""

    __slots__ = ("name", "args")

    def __init__(self, name: object, args: tuple[Node, ...], form: object = None):
        self.name = name
        self.args = args
        self.form = form

    def eval(self, m) -> None:
        evaluate_arguments(m, self, (), 0)

    def call(self, m, args: tuple) -> None:
        m.call_global(self.name, args, self)


class UserCall(Call):
    """A call written in the analysed sources: it becomes the path's current call site,
    which is where a failure signalled below it is reported (the origin of a finding)."""

    __slots__ = ()

    def call(self, m, args: tuple) -> None:
        m.site = self
        m.call_global(self.name, args, self)


class LocalCall(Node):
    """(name arg...) for a function bound by flet/labels, and ((lambda (params) body...) arg...):
    a call of the function a simple node (a LexVar or a Lambda) evaluates to."""

    __slots__ = ("function", "args")

    def __init__(self, function: Node, args: tuple[Node, ...], form: object = None):
        self.function = function
        self.args = args
        self.form = form

    def eval(self, m) -> None:
        evaluate_arguments(m, self, (), 0)

    def call(self, m, args: tuple) -> None:
        m.apply(self.function.value_in(m), args, self)


class UserLocalCall(LocalCall):
    """A call of a local function written in the analysed sources: the path's current call
    site, as a UserCall is (`(cpl:retry)` calls the local function RETRY: a retry is
    reported there)."""

    __slots__ = ()

    def call(self, m, args: tuple) -> None:
        m.site = self
        m.apply(self.function.value_in(m), args, self)


def evaluate_arguments(m, node, done: tuple, start: int) -> None:
    """Evaluate node.args[start:] left to right after `done`, then call node.call(m, args)."""
    args = node.args
    count = len(args)
    if start == 0 and count and _all_simple(args):
        node.call(m, tuple([arg.value_in(m) for arg in args]))
        return
    index = start
    while index < count:
        arg = args[index]
        if not arg.simple:
            m.kont = ArgumentFrame(node, index + 1, done, m.env, m.kont)
            m.node = arg
            return
        done = (*done, arg.value_in(m))
        index += 1
    node.call(m, done)


def _all_simple(args: tuple[Node, ...]) -> bool:
    for arg in args:
        if not arg.simple:
            return False
    return True


class ArgumentFrame(Frame):
    __slots__ = ("node", "index", "done", "env")

    def __init__(self, node, index, done, env, next_frame):
        self.node = node
        self.index = index
        self.done = done
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.env
        evaluate_arguments(m, self.node, (*self.done, m.value), self.index)


class ContinueWith(Frame):
    """Resume Python code (a machine primitive) with the value: `function(m, value)`.

    The function must be a pure function of its arguments (a module-level function or a
    functools.partial over immutable data), because the frame may be shared by forked states.
    """

    __slots__ = ("function",)

    def __init__(self, function, next_frame):
        self.function = function
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        self.function(m, m.value)


# ---------------------------------------------------------------------------------------------
# Assignment and binding

class SetLexical(Node):
    """(setq var value) for a lexical (boxed) variable."""

    __slots__ = ("target", "value")

    def __init__(self, target: LexVar, value: Node, form: object = None):
        self.target = target
        self.value = value
        self.form = form

    def eval(self, m) -> None:
        if self.value.simple:
            self.resume_with(m, self.value.value_in(m))
        else:
            m.kont = ResumeNode(self, m.env, m.kont)
            m.node = self.value

    def resume_with(self, m, value: object) -> None:
        env = m.env
        for _ in range(self.target.depth):
            env = env[0]
        m.heap = m.heap.set(env[self.target.index], value)
        m.value = value
        m.mv = None


class SetSpecial(Node):
    """(setq var value) for a special or global variable."""

    __slots__ = ("symbol", "value")

    def __init__(self, symbol: Symbol, value: Node, form: object = None):
        self.symbol = symbol
        self.value = value
        self.form = form

    def eval(self, m) -> None:
        if self.value.simple:
            self.resume_with(m, self.value.value_in(m))
        else:
            m.kont = ResumeNode(self, m.env, m.kont)
            m.node = self.value

    def resume_with(self, m, value: object) -> None:
        m.set_special(self.symbol, value)
        m.value = value
        m.mv = None


class Let(Node):
    """(let ((var init)...) body...) and let*: `sequential` evaluates inits in the new rib."""

    __slots__ = ("bindings", "inits", "body", "sequential")

    def __init__(self, bindings, inits, body: Node, sequential: bool, form: object = None):
        self.bindings = bindings    # tuple of VariableBinding, one rib slot each
        self.inits = inits          # tuple of Node
        self.body = body
        self.sequential = sequential
        self.form = form

    def eval(self, m) -> None:
        if self.sequential:
            bind_sequentially(m, self, (m.env,), 0)
            return
        evaluate_arguments_for_let(m, self, (), 0)

    def enter(self, m, values: tuple) -> None:
        """Bind all values at once (let)."""
        rib: list[object] = [m.env]
        saved_dyn = m.dyn
        for binding, value in zip(self.bindings, values, strict=True):
            rib.append(m.bind_slot(binding, value))
        m.env = tuple(rib)
        if m.dyn is not saved_dyn:
            m.kont = RestoreDynamic(saved_dyn, m.kont)
        m.node = self.body


def evaluate_arguments_for_let(m, node: Let, done: tuple, start: int) -> None:
    inits = node.inits
    index = start
    while index < len(inits):
        init = inits[index]
        if not init.simple:
            m.kont = LetInitFrame(node, index + 1, done, m.env, m.kont)
            m.node = init
            return
        done = (*done, init.value_in(m))
        index += 1
    node.enter(m, done)


class LetInitFrame(Frame):
    __slots__ = ("node", "index", "done", "env")

    def __init__(self, node, index, done, env, next_frame):
        self.node = node
        self.index = index
        self.done = done
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.env
        evaluate_arguments_for_let(m, self.node, (*self.done, m.value), self.index)


def bind_sequentially(m, node: Let, rib: tuple, start: int, saved_dyn=None) -> None:
    """let*: each init sees the variables bound before it (the rib grows)."""
    if saved_dyn is None:
        saved_dyn = m.dyn
    bindings, inits = node.bindings, node.inits
    index = start
    while index < len(inits):
        init = inits[index]
        if not init.simple:
            m.kont = LetStarFrame(node, index, rib, saved_dyn, m.kont)
            m.env = rib
            m.node = init
            return
        m.env = rib
        rib = (*rib, m.bind_slot(bindings[index], init.value_in(m)))
        index += 1
    m.env = rib
    if m.dyn is not saved_dyn:
        m.kont = RestoreDynamic(saved_dyn, m.kont)
    m.node = node.body


class LetStarFrame(Frame):
    __slots__ = ("node", "index", "rib", "saved_dyn")

    def __init__(self, node, index, rib, saved_dyn, next_frame):
        self.node = node
        self.index = index
        self.rib = rib
        self.saved_dyn = saved_dyn
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        rib = (*self.rib, m.bind_slot(self.node.bindings[self.index], m.value))
        bind_sequentially(m, self.node, rib, self.index + 1, self.saved_dyn)


class RestoreDynamic(Frame):
    """Undo dynamic bindings when the binding form returns normally."""

    __slots__ = ("dyn",)

    def __init__(self, dyn, next_frame):
        self.dyn = dyn
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.dyn = self.dyn


class Checkpoint(Frame):
    """Passes the value on, then offers the state to the cache (a task's return)."""

    __slots__ = ()

    def __init__(self, next_frame):
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.checkpoint()


class SummaryFrame(Frame):
    """Ends a call being summarised (see Machine.summaries): on its normal return, the
    summaries look at what the call did and keep it, when it can be replayed."""

    __slots__ = ("recording",)

    def __init__(self, recording, next_frame):
        self.recording = recording  # the summaries' own record of the call's entry
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        if m.summaries is not None:
            m.summaries.leave(m, self.recording)


class RestoreHandlers(Frame):
    """Disestablish a handler cluster when handler-bind returns normally."""

    __slots__ = ("handlers",)

    def __init__(self, handlers, next_frame):
        self.handlers = handlers
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.handlers = self.handlers


class Labels(Node):
    """(flet ((name lambda-list body...)...) body...) and labels (closures see their own rib)."""

    __slots__ = ("functions", "body", "recursive")

    def __init__(self, functions, body: Node, recursive: bool, form: object = None):
        self.functions = functions  # tuple of LambdaInfo
        self.body = body
        self.recursive = recursive
        self.form = form

    def eval(self, m) -> None:
        outer = m.env
        closures = [Closure(info, outer) for info in self.functions]
        rib = (outer, *closures)
        if self.recursive:
            for closure in closures:
                closure.env = rib  # set once, before anyone can see the closure
        m.env = rib
        m.node = self.body


# ---------------------------------------------------------------------------------------------
# Non-local exits

class ExitPoint(Frame):
    """A frame that a non-local exit can target; saves the dynamic context to restore there."""

    __slots__ = ("env", "dyn", "handlers")


class BlockFrame(ExitPoint):
    __slots__ = ("name",)

    def __init__(self, name, env, dyn, handlers, next_frame):
        self.name = name
        self.env = env
        self.dyn = dyn
        self.handlers = handlers
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next  # normal completion: the body's values pass through


class Block(Node):
    """(block name body...): the frame itself is stored in a new rib as the block's identity."""

    __slots__ = ("name", "body")

    def __init__(self, name: Symbol, body: Node, form: object = None):
        self.name = name
        self.body = body
        self.form = form

    def eval(self, m) -> None:
        frame = BlockFrame(self.name, m.env, m.dyn, m.handlers, m.kont)
        m.kont = frame
        m.env = (m.env, frame)
        m.node = self.body


class ReturnFrom(Node):
    """(return-from name [value])"""

    __slots__ = ("block", "value")

    def __init__(self, block: LexVar, value: Node, form: object = None):
        self.block = block
        self.value = value
        self.form = form

    def eval(self, m) -> None:
        if self.value.simple:
            m.value = self.value.value_in(m)
            m.mv = None
            self.exit(m)
        else:
            m.kont = ResumeNode(self, m.env, m.kont)
            m.node = self.value

    def resume_with(self, m, value: object) -> None:
        self.exit(m)

    def exit(self, m) -> None:
        target = self.block.value_in(m)
        m.exit_to(target, ReturnTo(target, m.value, m.mv))


class ReturnTo:
    """Finish a non-local exit at a block or catch: deliver the values after the frame."""

    __slots__ = ("target", "value", "mv")
    description = "returns"

    def __init__(self, target: ExitPoint, value: object, mv):
        self.target = target
        self.value = value
        self.mv = mv

    def finish(self, m) -> None:
        target = self.target
        m.kont = target.next
        m.env = target.env
        m.dyn = target.dyn
        m.handlers = target.handlers
        m.value = self.value
        m.mv = self.mv


class TagbodyFrame(ExitPoint):
    """Marks a running tagbody (the target of `go`); completes with NIL."""

    __slots__ = ("node",)

    def __init__(self, node, env, dyn, handlers, next_frame):
        self.node = node
        self.env = env
        self.dyn = dyn
        self.handlers = handlers
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.value = NIL
        m.mv = None


class Tagbody(Node):
    """(tagbody {tag | statement}...)"""

    __slots__ = ("statements", "targets")

    def __init__(self, statements: tuple[Node, ...], targets: dict, form: object = None):
        self.statements = statements
        self.targets = targets   # tag -> index of the statement after it
        self.form = form

    def eval(self, m) -> None:
        frame = TagbodyFrame(self, None, m.dyn, m.handlers, m.kont)
        m.kont = frame
        m.env = (m.env, frame)
        frame.env = m.env  # the rib that holds the frame; set before anyone sees the frame
        self.run_from(m, frame, 0)

    def run_from(self, m, frame: TagbodyFrame, index: int) -> None:
        statements = self.statements
        while index < len(statements):
            statement = statements[index]
            if not statement.simple:
                m.kont = TagbodyStep(self, frame, index + 1, m.kont)
                m.node = statement
                return
            index += 1
        m.kont = frame.next
        m.value = NIL
        m.mv = None


class TagbodyStep(Frame):
    __slots__ = ("tagbody", "frame", "index")

    def __init__(self, tagbody, frame, index, next_frame):
        self.tagbody = tagbody
        self.frame = frame
        self.index = index
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.frame.env
        self.tagbody.run_from(m, self.frame, self.index)


class Go(Node):
    """(go tag)"""

    __slots__ = ("tagbody", "index")

    def __init__(self, tagbody: LexVar, index: int, form: object = None):
        self.tagbody = tagbody
        self.index = index
        self.form = form

    def eval(self, m) -> None:
        frame = self.tagbody.value_in(m)
        # where it was written: a `go` a macro made (`(cpl:retry)` calls a local function
        # that does it) stands at the call of the analysed code being run
        m.exit_to(frame, GoTo(frame, self.index, getattr(getattr(m.site, "form", None), "pos",
                                                         None)))


class GoTo:
    __slots__ = ("frame", "index", "place")
    description = "retries"  # in failure handling, a go back into a tagbody is a retry

    def __init__(self, frame: TagbodyFrame, index: int, place=None):
        self.frame = frame
        self.index = index
        self.place = place  # where the `go` was done (the `cpl:retry` call)

    def finish(self, m) -> None:
        frame = self.frame
        m.kont = frame
        m.env = frame.env
        m.dyn = frame.dyn
        m.handlers = frame.handlers
        frame.node.run_from(m, frame, self.index)
        m.jumped()


class CatchFrame(ExitPoint):
    __slots__ = ("tag",)

    def __init__(self, tag, env, dyn, handlers, next_frame):
        self.tag = tag
        self.env = env
        self.dyn = dyn
        self.handlers = handlers
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next


class Catch(Node):
    """(catch tag body...)"""

    __slots__ = ("tag", "body")

    def __init__(self, tag: Node, body: Node, form: object = None):
        self.tag = tag
        self.body = body
        self.form = form

    def eval(self, m) -> None:
        if self.tag.simple:
            self.resume_with(m, self.tag.value_in(m))
        else:
            m.kont = ResumeNode(self, m.env, m.kont)
            m.node = self.tag

    def resume_with(self, m, tag: object) -> None:
        m.kont = CatchFrame(tag, m.env, m.dyn, m.handlers, m.kont)
        m.node = self.body


class Throw(Node):
    """(throw tag result)"""

    __slots__ = ("tag", "result")

    def __init__(self, tag: Node, result: Node, form: object = None):
        self.tag = tag
        self.result = result
        self.form = form

    def eval(self, m) -> None:
        evaluate_arguments(m, self, (), 0)

    @property
    def args(self) -> tuple[Node, Node]:
        return (self.tag, self.result)

    def call(self, m, args: tuple) -> None:
        tag, value = args
        mv = m.mv if not self.result.simple else None
        m.throw(tag, value, mv)


class UnwindProtect(Node):
    """(unwind-protect protected cleanup...)"""

    __slots__ = ("protected", "cleanup")

    def __init__(self, protected: Node, cleanup: Node, form: object = None):
        self.protected = protected
        self.cleanup = cleanup
        self.form = form

    def eval(self, m) -> None:
        m.kont = UnwindProtectFrame(self.cleanup, m.env, m.dyn, m.handlers, m.kont)
        m.node = self.protected


class RunThenRestore(Frame):
    """Evaluate `after` (in `env`), then deliver the values that were being returned."""

    __slots__ = ("after", "env")

    def __init__(self, after, env, next_frame):
        self.after = after
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = RestoreValues(m.value, m.mv, self.next)
        m.env = self.env
        m.node = self.after


class UnwindProtectFrame(RunThenRestore):
    """Normal exit: run the cleanup, then deliver the protected form's values. A non-local
    exit runs the cleanup too (Machine.unwind), in the dynamic context saved here."""

    __slots__ = ("dyn", "handlers")

    def __init__(self, cleanup, env, dyn, handlers, next_frame):
        super().__init__(cleanup, env, next_frame)
        self.dyn = dyn
        self.handlers = handlers


class RestoreValues(Frame):
    __slots__ = ("value", "mv")

    def __init__(self, value, mv, next_frame):
        self.value = value
        self.mv = mv
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.value = self.value
        m.mv = self.mv


class UnwindResume(Frame):
    """After a cleanup run by a non-local exit: continue the exit."""

    __slots__ = ("target", "action")

    def __init__(self, target, action, next_frame):
        self.target = target
        self.action = action
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.unwind(self.target, self.action)


# ---------------------------------------------------------------------------------------------
# Multiple values

class MultipleValueCall(Node):
    """(multiple-value-call function form...)"""

    __slots__ = ("function", "forms")

    def __init__(self, function: Node, forms: tuple[Node, ...], form: object = None):
        self.function = function
        self.forms = forms
        self.form = form

    def eval(self, m) -> None:
        m.kont = MultipleValueFrame(self, -1, None, (), m.env, m.kont)
        m.node = self.function

    def collect(self, m, function, done: tuple, index: int) -> None:
        if index == len(self.forms):
            m.apply(function, done, self)
            return
        m.kont = MultipleValueFrame(self, index, function, done, m.env, m.kont)
        m.node = self.forms[index]


class MultipleValueFrame(Frame):
    __slots__ = ("node", "index", "function", "done", "env")

    def __init__(self, node, index, function, done, env, next_frame):
        self.node = node
        self.index = index
        self.function = function
        self.done = done
        self.env = env
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.env = self.env
        if self.index < 0:
            self.node.collect(m, m.value, (), 0)
            return
        values = m.mv if m.mv is not None else (m.value,)
        self.node.collect(m, self.function, self.done + values, self.index + 1)


class MultipleValueProg1(Node):
    """(multiple-value-prog1 first form...)"""

    __slots__ = ("first", "rest")

    def __init__(self, first: Node, rest: Node, form: object = None):
        self.first = first
        self.rest = rest
        self.form = form

    def eval(self, m) -> None:
        m.kont = RunThenRestore(self.rest, m.env, m.kont)
        m.node = self.first


# ---------------------------------------------------------------------------------------------
# Conditions

class HandlerBind(Node):
    """(handler-bind ((type handler)...) body...): establishes one cluster."""

    __slots__ = ("types", "handlers", "body")

    def __init__(self, types: tuple, handlers: tuple[Node, ...], body: Node,
                 form: object = None):
        self.types = types
        self.handlers = handlers
        self.body = body
        self.form = form

    @property
    def args(self) -> tuple[Node, ...]:
        return self.handlers

    def eval(self, m) -> None:
        evaluate_arguments(m, self, (), 0)

    def call(self, m, functions: tuple) -> None:
        m.kont = RestoreHandlers(m.handlers, m.kont)
        m.handlers = HandlerCluster(tuple(zip(self.types, functions, strict=True)), m.handlers)
        m.node = self.body


class HandlerCluster:
    """One handler-bind's bindings (type, function), innermost cluster first in the chain."""

    __slots__ = ("bindings", "parent")

    def __init__(self, bindings: tuple, parent: HandlerCluster | None):
        self.bindings = bindings
        self.parent = parent


class SignalResume(Frame):
    """A handler returned (declined): go on searching the later bindings, then outer clusters."""

    __slots__ = ("condition", "cluster", "index", "is_error", "saved")

    def __init__(self, condition, cluster, index, is_error, saved, next_frame):
        self.condition = condition
        self.cluster = cluster
        self.index = index
        self.is_error = is_error
        self.saved = saved
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        m.note_handler_exit(self, "declines")
        m.search_handlers(self.condition, self.cluster, self.index, self.is_error, self.saved)

    def handler(self) -> object:
        """The handler function that this frame waits for."""
        return self.cluster.bindings[self.index - 1][1]


# ---------------------------------------------------------------------------------------------
# Dynamic binding of runtime-chosen symbols

class Progv(Node):
    """(progv symbols values body...)"""

    __slots__ = ("symbols", "values", "body")

    def __init__(self, symbols: Node, values: Node, body: Node, form: object = None):
        self.symbols = symbols
        self.values = values
        self.body = body
        self.form = form

    @property
    def args(self) -> tuple[Node, Node]:
        return (self.symbols, self.values)

    def eval(self, m) -> None:
        evaluate_arguments(m, self, (), 0)

    def call(self, m, args: tuple) -> None:
        from cram_sfi.lisp.data import iter_list

        symbols, values = (list(iter_list(a)) for a in args)
        saved = m.dyn
        for index, symbol in enumerate(symbols):
            if not isinstance(symbol, Symbol):
                raise LispError("TYPE-ERROR", "PROGV: not a symbol", DATUM=symbol)
            if index < len(values):
                m.bind_special(symbol, values[index])
            else:
                m.unbind_special(symbol)
        m.kont = RestoreDynamic(saved, m.kont)
        m.node = self.body


# ---------------------------------------------------------------------------------------------
# Top-level forms: compiled just before they run, so earlier definitions (macros) are visible

class TopLevelForms(Node):
    """Evaluate source forms in order, compiling each one when it is reached."""

    __slots__ = ("forms", "compiled")

    def __init__(self, forms: tuple, form: object = None):
        self.forms = forms           # tuple of (form, package)
        self.compiled: dict[int, Node] = {}
        self.form = form

    def eval(self, m) -> None:
        self.run_from(m, 0)

    def run_from(self, m, index: int) -> None:
        if index >= len(self.forms):
            m.value = NIL
            m.mv = None
            return
        if index + 1 < len(self.forms):
            m.kont = TopLevelStep(self, index + 1, m.kont)
        m.env = ()
        m.node = self.compile(m, index)

    def compile(self, m, index: int) -> Node:
        node = self.compiled.get(index)
        if node is None:
            form, package = self.forms[index]
            node = self.compiled[index] = m.image.compile_toplevel(form, package, m)
        return node


class TopLevelStep(Frame):
    __slots__ = ("forms", "index")

    def __init__(self, forms: TopLevelForms, index: int, next_frame):
        self.forms = forms
        self.index = index
        self.next = next_frame

    def resume(self, m) -> None:
        m.kont = self.next
        self.forms.run_from(m, self.index)
