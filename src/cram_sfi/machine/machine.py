"""The machine: registers loaded from a State, a step loop, calls, signals and exits.

The registers are plain attributes that change step by step; what they point to never changes
(persistent structures), so `snapshot()` is O(1) and a fork is two snapshots.
"""

from __future__ import annotations

import operator
import re
from dataclasses import dataclass
from functools import partial

from cram_sfi.lisp.data import NIL, Cons, Symbol, cl_symbol
from cram_sfi.machine.builtins.arrays import call_with_copies
from cram_sfi.machine.builtins.registry import (
    Builtin,
    DeferToLisp,
    HeapArgument,
    LispError,
    Values,
)
from cram_sfi.machine.nodes import (
    HALT,
    Apply,
    CatchFrame,
    Frame,
    Node,
    RestoreDynamic,
    ReturnTo,
    SignalResume,
    SummaryFrame,
    UnwindProtectFrame,
    UnwindResume,
)
from cram_sfi.machine.shapes import (
    CallAgain,
    NeedsShape,
    needed_shape,
    shaped,
    shaped_arguments,
    shaped_deeply,
    take_shape,
)
from cram_sfi.machine.state import State, TraceEvent
from cram_sfi.machine.symbolic import call_symbolic, negate, truth_of
from cram_sfi.machine.values import (
    Closure,
    ConditionObject,
    IncompletePath,
    Location,
    NativeFunction,
)
from cram_sfi.solver.terms import Sym, fresh_symbol, is_opaque

_POSITION = re.compile(r":[0-9]+:[0-9]+")  # a file:line:col in a reason



def _is_standard(name: object) -> bool:
    """Is `name` a symbol of COMMON-LISP (a standard function the prelude writes in Lisp)?"""
    return type(name) is Symbol and name.package is not None \
        and name.package.name == "COMMON-LISP"


# ---------------------------------------------------------------------------------------------
# How a run ends. These are Python control flow of the interpreter itself, never Lisp conditions:
# they derive from BaseException so nothing can swallow them by accident.


class _Stop(BaseException):
    def __init__(self, result: RunResult):
        self.result = result


@dataclass(frozen=True, slots=True)
class RunResult:
    """`kind`: "value" (halted), "escaped" (an unhandled error), "fork" (successors),
    "incomplete" (a construct or limit stopped this path), or "budget" (steps ran out)."""

    kind: str
    state: State | None = None
    value: object = None
    condition: object = None
    successors: tuple[State, ...] = ()
    reason: str = ""


class Primitive:
    """A machine-level function written in Python that may drive the machine (funcall, error...).

    `function(m, args, node)` must leave the call's value in the registers, or set m.node/m.kont
    to continue (a tail call), exactly like a node's eval.
    """

    __slots__ = ("name", "function", "min_args", "max_args")

    def __init__(self, name: str, function, min_args: int, max_args: int | None):
        self.name = name
        self.function = function
        self.min_args = min_args
        self.max_args = max_args


class Machine:
    def __init__(self, image, solver, state: State):
        self.image = image
        self.solver = solver
        self.steps = 0
        self.checkpoints = False  # stop at checkpoints, so the explorer can look them up
        self.jumps = 0  # `go`s done by this run
        # The summaries of calls of summarised functions (LambdaInfo.summarised), set by the
        # explorer: `enter(m, closure, args)` replays a call (True) or may push a SummaryFrame
        # to record it (False), whose `leave(m, recording)` runs at the call's normal return;
        # `recorded` counts the frames pushed. None: every call runs.
        self.summaries = None
        self.load(state)

    # -- registers ------------------------------------------------------------------------------

    def load(self, state: State) -> None:
        self.node = state.node
        self.value = state.value
        self.mv = state.mv
        self.env = state.env
        self.kont = state.kont
        self.dyn = state.dyn
        self.handlers = state.handlers
        self.heap = state.heap
        self.globals = state.globals
        self.next_location = state.next_location
        self.next_symbol = state.next_symbol
        self.path = state.path
        self.trace = state.trace
        self.output = state.output
        self.unknown_functions = state.unknown_functions
        self.site = state.site
        self.histories = state.histories

    def snapshot(self, **changes: object) -> State:
        """The registers as a State, with `changes` for some of its fields."""
        registers = _STATE_REGISTERS(self)
        if not changes:
            return State(*registers)
        registers = list(registers)
        for name, value in changes.items():
            registers[_STATE_INDEX[name]] = value
        return State(*registers)

    # -- the step loop --------------------------------------------------------------------------

    def run(self, budget: int) -> RunResult:
        """Step until the path ends, forks, or `budget` steps are done."""
        steps = 0
        try:
            while steps < budget:
                steps += 1
                try:
                    node = self.node
                    if node is not None:
                        self.node = None
                        node.eval(self)
                    else:
                        self.kont.resume(self)
                except LispError as error:
                    self.node = None
                    self.signal_lisp_error(error)
                except IncompletePath as incomplete:
                    self.stop_incomplete(self.located(incomplete.reason, node))
                except NeedsShape as need:  # met outside a builtin's call
                    self.stop_incomplete(self.located(
                        f"{need.operation or 'an operation'} needs the shape of a value of "
                        f"unknown shape ({need.shape_class})", node))
                except RecursionError:
                    self.stop_incomplete("nesting too deep for the machine (Python recursion)")
            return RunResult("budget", self.snapshot())
        except _Stop as stop:
            return stop.result
        finally:
            self.steps += steps

    def located(self, reason: str, node: Node | None) -> str:
        """An incomplete reason with where it happened: the analysed code's call being run,
        else the form being evaluated (unless the reason says where already)."""
        if _POSITION.search(reason):
            return reason
        for holder in (self.site, node):
            pos = getattr(getattr(holder, "form", None), "pos", None)
            if pos is not None:
                return f"{reason} (at {pos})"
        return reason

    def halt(self) -> None:
        raise _Stop(RunResult("value", self.snapshot(), value=self.value))

    def stop_incomplete(self, reason: str) -> None:
        raise _Stop(RunResult("incomplete", self.snapshot(), reason=reason))

    def stop_escaped(self, condition: object) -> None:
        raise _Stop(RunResult("escaped", self.snapshot(), condition=condition))

    def checkpoint(self) -> None:
        """A point where states often meet again (after a handler exits, a task returns)."""
        if self.checkpoints:
            raise _Stop(RunResult("checkpoint", self.snapshot()))

    def jumped(self) -> None:
        """A `go` was done: a loop may be running. Every so many in one run, a checkpoint, so
        that a loop back at a state it was in before is found (a cycle: it can run forever)
        and a loop that runs long without forking does not go unnoticed by the explorer."""
        self.jumps += 1
        if self.jumps % _JUMPS_BETWEEN_CHECKPOINTS == 0:
            self.checkpoint()

    def stop_infeasible(self) -> None:
        """This path contradicts an assumption: it is no execution at all."""
        raise _Stop(RunResult("infeasible"))

    def stop_forked(self, successors: list[State]) -> None:
        self.spoil_summaries()
        raise _Stop(RunResult("fork", successors=tuple(successors)))

    # -- summaries of calls ------------------------------------------------------------------

    def spoil_summaries(self) -> None:
        """The calls being summarised (their SummaryFrames on the continuation) fork or
        signal here: their outcome is not one value, or outer handlers see their conditions,
        so they are not summarised."""
        if self.summaries is None or not self.summaries.recorded:
            return
        frame = self.kont
        while frame is not None and frame is not HALT:
            if type(frame) is SummaryFrame:
                frame.recording.spoiled = True
            frame = frame.next

    # -- symbolic branching ---------------------------------------------------------------------

    def fork_on(self, value: Sym, then: Node, otherwise: Node, node: Node) -> None:
        """Branch on a symbolic value: continue alone where one side is feasible, else fork."""
        truth = value.truth_term()
        if truth is True:
            self.node = then
            return
        condition = truth_of(value)
        negation = negate(condition)
        can_be_true = self.solver.feasible(self.path, condition)
        can_be_false = self.solver.feasible(self.path, negation)
        if can_be_true and not can_be_false:
            self.node = then
        elif can_be_false and not can_be_true:
            self.node = otherwise
        elif not (can_be_true or can_be_false):
            self.stop_incomplete("path condition became unsatisfiable")
        else:
            self.stop_forked([
                self.snapshot(node=then, path=self.path.add(condition)),
                self.snapshot(node=otherwise, path=self.path.add(negation)),
            ])

    def fork_outcomes(self, outcomes: list[State]) -> None:
        """Continue with several explicit successor states (injected outcomes)."""
        if len(outcomes) == 1:
            self.load(outcomes[0])
            return
        self.stop_forked(outcomes)

    def fresh(self, sort: str, base: str) -> Sym:
        """A fresh symbolic value; names are numbered per path, so runs are reproducible."""
        self.next_symbol += 1
        return fresh_symbol(sort, f"{base}!{self.next_symbol}")

    # -- variables ------------------------------------------------------------------------------

    def special_value(self, symbol: Symbol) -> object:
        location = self.dyn.get(symbol)
        try:
            return self.heap[location] if location is not None else self.globals[symbol]
        except KeyError:
            constant = self.image.constant_value(symbol)
            if constant is not None:
                return constant
            if (symbol not in self.image.specials or symbol in self.image.unknown_globals) \
                    and self.image.assumable_global(symbol):
                return self.assume_global(symbol)
            raise LispError("UNBOUND-VARIABLE", f"The variable {symbol.name} is unbound.",
                            NAME=symbol) from None

    def assume_global(self, symbol: Symbol) -> Sym:
        """A global variable of code that is not loaded: the worst case is any value, the same
        at every read of the path until it is assigned (listed in the result, like unknown
        functions)."""
        assumed = self.image.assumed_globals
        assumed[symbol] = assumed.get(symbol, 0) + 1
        value = self.fresh("object", symbol.name)
        self.globals = self.globals.set(symbol, value)
        return value

    def set_special(self, symbol: Symbol, value: object) -> None:
        location = self.dyn.get(symbol)
        if location is not None:
            self.heap = self.heap.set(location, value)
        else:
            self.globals = self.globals.set(symbol, value)

    def special_is_bound(self, symbol: Symbol) -> bool:
        location = self.dyn.get(symbol)
        return location in self.heap if location is not None else symbol in self.globals

    def make_special_unbound(self, symbol: Symbol) -> None:
        location = self.dyn.get(symbol)
        if location is not None:
            self.heap = self.heap.delete(location) if location in self.heap else self.heap
        else:
            self.globals = self.globals.delete(symbol) if symbol in self.globals \
                else self.globals

    def bind_special(self, symbol: Symbol, value: object) -> None:
        location = self.allocate(value)
        self.dyn = self.dyn.set(symbol, location)

    def unbind_special(self, symbol: Symbol) -> None:
        """Bind `symbol` dynamically to a cell with no value (PROGV with too few values)."""
        self.next_location += 1
        self.dyn = self.dyn.set(symbol, Location(self.next_location))

    def bind_slot(self, binding, value: object) -> object:
        """What a new rib slot holds for `binding` (binding specials dynamically)."""
        if binding.special:
            self.bind_special(binding.symbol, value)
            return None
        if binding.boxed:
            return self.allocate(value)
        return value

    # -- the heap (also the BuiltinContext of context builtins) ---------------------------------

    def allocate(self, value: object) -> Location:
        self.next_location += 1
        location = Location(self.next_location)
        self.heap = self.heap.set(location, value)
        return location

    def heap_get(self, location: int) -> object:
        return self.heap[location]

    def heap_set(self, location: int, value: object) -> None:
        self.heap = self.heap.set(location, value)

    def write_output(self, text: str) -> None:
        self.output = (text, self.output)

    def change_cons(self, cons: Cons, car: object, cdr: object) -> bool:
        """Change `cons` in place, as loading does (one path, nothing forked: docs/semantics.md,
        "Deliberate differences"); False, changing nothing, where conses are immutable."""
        changes = self.image.cons_changes
        if changes is None:
            return False
        changes.append((cons, cons.car, cons.cdr))
        cons.car, cons.cdr = car, cdr
        return True

    def output_column(self) -> int:
        """Where the output cursor is on its line (for FRESH-LINE, ~& and line breaking)."""
        chain, column = self.output, 0
        while chain is not None:
            text, chain = chain
            newline = text.rfind("\n")
            if newline >= 0:
                return column + len(text) - newline - 1
            column += len(text)
        return column

    def print_pretty(self) -> bool:
        """*print-pretty*: NIL unless the program sets or binds it (standard I/O syntax, one
        line)."""
        return self.special_is_bound(_PRINT_PRETTY) and self.special_value(_PRINT_PRETTY) is not NIL

    def output_text(self) -> str:
        from cram_sfi.machine.state import linked_items

        return "".join(linked_items(self.output))

    def current_package(self):
        return self.image.current_package(self)

    def registry(self):
        return self.image.registry

    def gensym_counter_next(self) -> int:
        return self.image.next_gensym()

    # -- calls ----------------------------------------------------------------------------------

    def call_global(self, name: object, args: tuple, node: Node | None) -> None:
        function = self.image.functions.get(name)
        if function is None:
            self.call_unknown(name, args)
            return
        self.apply(function, args, node)

    def call_unknown(self, name: object, args: tuple) -> None:
        """A function nobody defined: the worst case is any value (listed in the result)."""
        self.unknown_functions = self.unknown_functions | {name}
        calls = self.image.unknown_calls
        calls[name] = calls.get(name, 0) + 1
        symbol = name[1] if isinstance(name, tuple) else name
        label = symbol.name if isinstance(symbol, Symbol) else "UNKNOWN"
        self.value = self.fresh("object", label)
        self.mv = None

    def apply(self, function: object, args: tuple, node: Node | None = None) -> None:
        kind = type(function)
        if kind is Closure:
            if _is_standard(function.info.name) and self.shape_arguments(function, args):
                return
            if function.info.summarised and self.summaries is not None \
                    and self.summaries.enter(self, function, args):
                return
            self.enter_closure(function, args)
        elif kind is NativeFunction:
            implementation = function.implementation
            if type(implementation) is Builtin:
                self.call_builtin(implementation, args)
            else:
                self.call_primitive(implementation, args, node)
        elif kind is Symbol:
            self.call_global(function, args, node)
        elif kind is Sym and is_opaque(function):
            known = shaped(self.heap, function)
            if known is not function:
                self.apply(known, args, node)
                return
            take_shape(self, NeedsShape(function, "FUNCTION", "FUNCALL"),
                       Apply(function, args), self.heap)
        else:
            raise LispError("TYPE-ERROR", "not a function designator", DATUM=function,
                            EXPECTED_TYPE=self.image.cl("FUNCTION"))

    def call_builtin(self, builtin: Builtin, args: tuple) -> None:
        """Call a native builtin (always in tail position of a step: a value of unknown shape
        it meets makes the path fork, each successor calling it again)."""
        count = len(args)
        if count < builtin.min_args or (builtin.max_args is not None and count > builtin.max_args):
            raise _arity_error(builtin.symbol_name, count)
        heap = self.heap
        args = shaped_arguments(heap, args)
        try:
            for arg in args:
                if type(arg) is Sym:
                    call_symbolic(self, builtin, args)
                    return
            try:
                result = builtin.function(self, *args) if builtin.context \
                    else builtin.function(*args)
            except HeapArgument as error:
                function = partial(builtin.function, self) if builtin.context \
                    else builtin.function
                result = call_with_copies(self.heap_get, function, args, error)
        except NeedsShape as need:
            self.heap = heap
            self.give_shape(need, builtin, args)
            return
        except DeferToLisp as deferral:
            self.heap = heap
            self.apply(self.image.functions[self.image.symbol_for(deferral.function_name)],
                       args)
            return
        if type(result) is Values:
            items = result.items
            self.value = items[0] if items else NIL
            self.mv = items
        else:
            self.value = result
            self.mv = None

    def give_shape(self, need: NeedsShape, builtin: Builtin, args: tuple) -> None:
        """`builtin` met a value of unknown shape: fork over its shapes, or, if it already has
        one (it was inside a structure), call again with the shapes in place."""
        if not need.operation:
            need.operation = builtin.symbol_name
        if shaped(self.heap, need.value) is need.value:
            take_shape(self, need, CallAgain(builtin, args), self.heap)
            return
        resolved = tuple(shaped_deeply(self.heap, arg) for arg in args)
        if all(new is old for new, old in zip(resolved, args, strict=True)):
            raise IncompletePath(f"{builtin.symbol_name} met a value of known shape it cannot "
                                 "see (inside a structure other than a list)")
        self.call_builtin(builtin, resolved)

    def shape_arguments(self, function: Closure, args: tuple) -> bool:
        """A standard function written in Lisp (mapcar, find, ...) given a value of unknown
        shape where it needs a list, a sequence or a number takes it as one, as a builtin does
        (a sequence is taken to be a list). True: the path forks to call it again."""
        name = function.info.name.name
        for position, arg in enumerate(args):
            if is_opaque(arg) and shaped(self.heap, arg) is arg:
                shape_class = needed_shape(name, position)
                if shape_class is not None:
                    take_shape(self, NeedsShape(arg, shape_class, name),
                               Apply(function, args), self.heap)
                    return True
        return False

    def call_primitive(self, primitive: Primitive, args: tuple, node: Node | None) -> None:
        count = len(args)
        if count < primitive.min_args or (primitive.max_args is not None
                                          and count > primitive.max_args):
            raise _arity_error(primitive.name, count)
        primitive.function(self, args, node)

    def enter_closure(self, closure: Closure, args: tuple) -> None:
        info = closure.info
        if info.fast:
            if len(args) != info.min_args:
                raise _arity_error(info.display_name(), len(args))
            self.env = (closure.env, *args)
            self.node = info.body
            return
        from cram_sfi.machine.lambda_lists import bind_arguments

        bind_arguments(self, closure, args)

    def call_function(self, function: object, args: tuple, then) -> None:
        """Call a Lisp function from Python, continuing with `then(m, value)` on return."""
        from cram_sfi.machine.nodes import ContinueWith

        self.kont = ContinueWith(then, self.kont)
        self.apply(function, args)

    def record(self, event) -> None:
        """Add an event to this path's trace (the witness)."""
        self.trace = (event, self.trace)

    def deliver(self, value: object, mv: tuple | None = None) -> None:
        self.value = value
        self.mv = mv

    # -- non-local exits ------------------------------------------------------------------------

    def exit_to(self, target: Frame, action) -> None:
        """Exit to `target` (a frame on the continuation), running cleanups on the way."""
        frame = self.kont
        while frame is not target:
            if frame is HALT or frame is None:
                raise LispError("CONTROL-ERROR",
                                "attempt to exit to a block or tag that is no longer active")
            frame = frame.next
        self.unwind(target, action)

    def unwind(self, target: Frame, action) -> None:
        frame = self.kont
        left_handler = False
        while frame is not target:
            if type(frame) is SignalResume:
                left_handler = self.note_handler_exit(
                    frame, action.description, getattr(action, "place", None)) or left_handler
            if type(frame) is UnwindProtectFrame:
                self.kont = UnwindResume(target, action, frame.next)
                self.env = frame.env
                self.dyn = frame.dyn
                self.handlers = frame.handlers
                self.node = frame.after
                return
            frame = frame.next
        self.kont = frame
        action.finish(self)
        if left_handler:
            self.checkpoint()

    def throw(self, tag: object, value: object, mv: tuple | None) -> None:
        frame = self.kont
        while frame is not None and frame is not HALT:
            if type(frame) is CatchFrame and frame.tag is tag:
                self.unwind(frame, ReturnTo(frame, value, mv))
                return
            frame = frame.next
        raise LispError("CONTROL-ERROR", "attempt to throw to a tag that does not exist",
                        TAG=tag)

    # -- conditions -----------------------------------------------------------------------------

    def signal(self, condition: ConditionObject, is_error: bool) -> None:
        """Run the applicable handlers, innermost first (R2, R3); see search_handlers."""
        self.spoil_summaries()
        self.note_signal(condition)
        self.search_handlers(condition, self.handlers, 0, is_error, self.handlers)

    # -- the witness: what happened to failures -------------------------------------------------

    def note_signal(self, condition: object) -> None:
        """The first signal of a condition on this path is its origin: the current site. A
        handler of the analysed code that signals the condition it took again (`(cpl:fail
        e)`) re-signals it: a step of the witness too."""
        if condition in self.histories:
            if self._in_user_handler_for(condition):
                self.record(TraceEvent("signal", (_resignalled_text, condition),
                                       _site_span(self.site), condition))
            return
        span = _site_span(self.site)
        self.histories = self.histories.set(condition, (span, ()))
        self.record(TraceEvent("signal", (_signalled_text, condition), span, condition))

    def _in_user_handler_for(self, condition: object) -> bool:
        frame = self.kont
        while frame is not None and frame is not HALT:
            if type(frame) is SignalResume and frame.condition is condition:
                return user_function_span(frame.handler()) is not None
            frame = frame.next
        return False

    def note_handler(self, condition: object, type_spec: object, handler: object) -> None:
        span = user_function_span(handler)
        if span is None:
            return
        self.record(TraceEvent("handler", (_handler_text, type_spec, condition), span,
                               condition))

    def note_handler_exit(self, frame: SignalResume, how: str, place=None) -> bool:
        """Record how a handler of the analysed code ended; False for other handlers. One
        that declines is one more handler the condition passed through (its history)."""
        span = user_function_span(frame.handler())
        if span is None:
            return False
        condition = frame.condition
        raised = self._raised_in_handler(condition)
        if raised is condition:
            how = f"re-signals {_condition_label(raised)}"
        elif raised is not None:
            how = f"raises {_condition_label(raised)}"
        elif how == "declines":
            origin, handlers = self.histories.get(condition, (None, ()))
            if not handlers or handlers[-1] != span:
                self.histories = self.histories.set(condition, (origin, (*handlers, span)))
        self.record(TraceEvent("handler-exit", f"the handler {how}", span, condition, place))
        return True

    def _raised_in_handler(self, condition: object) -> object | None:
        """The condition first signalled since a handler took `condition`, if any (itself,
        when the handler re-signalled it)."""
        raised = None
        chain = self.trace
        while chain is not None:
            event, chain = chain
            if event.kind == "handler" and event.subject is condition:
                return raised
            if event.kind == "signal" and (event.subject is not condition
                                           or event.message[0] is _resignalled_text):
                # (signal events are worded by a function: their message is a tuple)
                raised = event.subject
        return None

    def search_handlers(self, condition, cluster, index: int, is_error: bool, saved) -> None:
        typep = self.image.typep
        while cluster is not None:
            bindings = cluster.bindings
            while index < len(bindings):
                type_spec, handler = bindings[index]
                index += 1
                if self._handler_applies(typep, condition, type_spec):
                    self.note_handler(condition, type_spec, handler)
                    self.kont = SignalResume(condition, cluster, index, is_error, saved,
                                             self.kont)
                    self.handlers = cluster.parent  # R4: only outer clusters while it runs
                    self.apply(handler, (condition,))
                    return
            cluster = cluster.parent
            index = 0
        self.handlers = saved
        if is_error:
            self.image.on_unhandled_error(self, condition)
            return
        self.value = NIL
        self.mv = None

    def _handler_applies(self, typep, condition, type_spec) -> bool:
        """Whether a handler for `type_spec` takes `condition`; a type nobody defines (its
        system is not loaded) ends the path incomplete: which handlers run is unknown."""
        try:
            return typep(self, condition, type_spec)
        except LispError as error:
            self.stop_incomplete(f"a handler's type cannot be tested ({error.message})")
            return False

    def signal_lisp_error(self, error: LispError) -> None:
        condition = self.image.condition_from_error(error)
        self.signal(condition, True)

    def rebind(self, dyn) -> None:
        """Push a frame that restores `dyn` when the current form returns normally."""
        if dyn is not self.dyn:
            self.kont = RestoreDynamic(dyn, self.kont)


# Loops in plans and in the code they call run a few times between forks; one that has not
# forked after this many `go`s in a run may be one that never ends.
_JUMPS_BETWEEN_CHECKPOINTS = 1000
_PRINT_PRETTY = cl_symbol("*PRINT-PRETTY*")
_STATE_FIELDS = State._fields  # each is also a register of the machine
_STATE_REGISTERS = operator.attrgetter(*_STATE_FIELDS)
_STATE_INDEX = {name: index for index, name in enumerate(_STATE_FIELDS)}


def user_function_span(function: object):
    """Where a function written in the analysed sources is, or None (prelude, native)."""
    if type(function) is not Closure or not function.info.user:
        return None
    return function.info.span()


def _site_span(site: object):
    form = getattr(site, "form", None)
    return getattr(form, "pos", None)


def _condition_label(condition: object) -> str:
    if isinstance(condition, ConditionObject):
        return display_name(condition.cls.name)
    return "a condition"


def _signalled_text(condition: object) -> str:
    message = condition_message(condition)
    shown = f" ({_quoted(message)})" if message else ""
    return f"{_condition_label(condition)} is signalled{shown}"


def condition_message(condition: object) -> str | None:
    """What a condition made with a format control says (`(cpl:fail "no ~a" x)`), as
    `princ` of it would say it; None for others."""
    from cram_sfi.lisp.data import iter_list
    from cram_sfi.machine.builtins.format import format_to_string
    from cram_sfi.machine.conditions import FORMAT_ARGUMENTS, FORMAT_CONTROL

    if not isinstance(condition, ConditionObject):
        return None
    control = condition.slots.get(FORMAT_CONTROL)
    if type(control) is not str:
        return None
    try:
        return format_to_string(control, list(iter_list(condition.slots.get(FORMAT_ARGUMENTS,
                                                                             NIL))),
                                pretty=False)
    except (LispError, TypeError, ValueError):  # arguments that do not fit the control
        return None


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _resignalled_text(condition: object) -> str:
    return f"{_condition_label(condition)} is signalled again"


def _handler_text(type_spec: object, condition: object) -> str:
    return f"a handler for {_type_label(type_spec)} takes {_condition_label(condition)}"


def _type_label(type_spec: object) -> str:
    from cram_sfi.lisp.printer import prin1_to_string

    return display_name(type_spec) if isinstance(type_spec, Symbol) \
        else prin1_to_string(type_spec, pretty=False)


def display_name(symbol: Symbol) -> str:
    """PACKAGE:NAME with the package's shortest name (nicknames are what plans write)."""
    package = symbol.package
    if package is None or symbol.is_keyword:
        return symbol.qualified_name()
    names = [package.name, *package.nicknames]
    shortest = min(names, key=lambda name: (len(name), name))
    return f"{shortest}:{symbol.name}"


def _arity_error(name: object, count: int) -> LispError:
    label = name.name if isinstance(name, Symbol) else str(name)
    return LispError("PROGRAM-ERROR", f"invalid number of arguments to {label}: {count}")

