"""LOOP: the simple loop and the extended loop's common clauses.

An extended loop becomes
    (block name
      (let (clause bindings) ...              ; one LET per clause, in clause order
        (tagbody
          initially-forms...
          first-iteration steps and tests...  ; FOR/AS/REPEAT/WHILE before the body
         next
          body...                             ; DO, accumulations, conditionals, tests
          later-iteration steps and tests...
          (go next)
         end                                  ; a FOR test or WHILE/UNTIL ends the loop here
          finally-forms...
          (return-from name accumulated-result))))
When the first and later iteration steps are the same (IN, ON, ACROSS, REPEAT, `=` without
THEN), they are emitted once, after `next`. Loop variables are bound once and assigned (SETQ), as
in SBCL. Accumulation is functional: COLLECT, APPEND and NCONC all rebuild the list with APPEND
(the machine's conses are immutable), so an INTO variable always holds the list so far.
FOR ... BEING THE HASH-KEYS/HASH-VALUES iterates `(sfi-impl::hash-table-pairs table)`, which the
machine implements: a fresh list of the table's entries as (key . value) conses, in its iteration
order, taken when the loop starts.

(LOOP-FINISH) in the body goes to the epilogue (a local macro around the loop's TAGBODY). Not
supported: iteration clauses after main clauses (reported as errors).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cram_sfi.lisp.data import NIL, Cons, SingleFloat, Symbol, T, cl_symbol, lisp_list
from cram_sfi.lisp.data import keyword as keyword_symbol

from .forms import IMPL, call, form, is_constant, let, progn
from .syntax import (
    MacroEnvironment,
    Malformed,
    arguments,
    expect,
    is_variable,
    macro,
    symbol_named,
)

VariableBindings = list[tuple[Symbol, object]]


@macro("LOOP")
def loop(whole: Cons, env: MacroEnvironment) -> object:
    """(loop compound-form...) | (loop [named name] clause...)

    The simple form repeats its forms forever inside (block nil ...); the extended form is
    driven by its clauses (FOR/AS, WITH, REPEAT, accumulations, conditionals, DO, RETURN,
    WHILE/UNTIL/ALWAYS/NEVER/THEREIS, INITIALLY, FINALLY).
    """
    tokens = arguments(whole)
    if all(isinstance(token, Cons) for token in tokens):
        top = env.gensym("LOOP")
        return call(whole, "BLOCK", NIL,
                    call(whole, "TAGBODY", top, *tokens, call(whole, "GO", top)))
    return _LoopParser(whole, env, tokens).parse()


@dataclass
class _Accumulator:
    """Where COLLECT, SUM, MAXIMIZE, ... accumulate: a variable and its kind of value."""

    variable: Symbol
    category: str


# accumulation keyword -> (verb, category: what may share its variable)
_ACCUMULATIONS = {
    "COLLECT": ("COLLECT", "list"), "COLLECTING": ("COLLECT", "list"),
    "APPEND": ("APPEND", "list"), "APPENDING": ("APPEND", "list"),
    "NCONC": ("APPEND", "list"), "NCONCING": ("APPEND", "list"),
    "SUM": ("SUM", "number"), "SUMMING": ("SUM", "number"),
    "COUNT": ("COUNT", "number"), "COUNTING": ("COUNT", "number"),
    "MAXIMIZE": ("MAX", "extreme"), "MAXIMIZING": ("MAX", "extreme"),
    "MINIMIZE": ("MIN", "extreme"), "MINIMIZING": ("MIN", "extreme"),
}

_ARITHMETIC = ("FROM", "DOWNFROM", "UPFROM", "TO", "UPTO", "BELOW", "DOWNTO", "ABOVE", "BY")
_SIMPLE_TYPES = ("FIXNUM", "FLOAT", "T", "NIL")
_NUMERIC_TYPES = ("FIXNUM", "INTEGER", "NUMBER", "REAL")


class _LoopParser:
    """Reads the clauses of one extended LOOP left to right and assembles its expansion."""

    def __init__(self, whole: Cons, env: MacroEnvironment, tokens: list[object]):
        self.whole, self.env, self.tokens, self.position = whole, env, tokens, 0
        self.name: object = NIL
        self.groups: list[VariableBindings] = []
        self.prologue: list[object] = []
        self.first: list[object] = []
        self.later: list[object] = []
        self.uniform = True
        self.body: list[object] = []
        self.epilogue: list[object] = []
        self.accumulators: dict[Symbol | None, _Accumulator] = {}
        self.final_value: object = None
        self.quantified = False
        self.its: list[list[Symbol]] = []
        self.where = ""  # the FOR clause being read, for error messages
        self.end_tag = env.gensym("END")

    # --- tokens

    def at_end(self) -> bool:
        return self.position >= len(self.tokens)

    def peek_is(self, *names: str) -> bool:
        return not self.at_end() and symbol_named(self.tokens[self.position], *names)

    def take(self, *names: str) -> bool:
        """Consume the next token if it is one of the loop keywords `names`."""
        if self.peek_is(*names):
            self.position += 1
            return True
        return False

    def next_token(self, what: str) -> object:
        """The next token; `what` describes it in the error when there is none."""
        if self.at_end():
            raise Malformed(self.whole, f"expected {what}")
        token = self.tokens[self.position]
        self.position += 1
        return token

    def form_after(self, keyword: str) -> object:
        return self.next_token(f"a form after {keyword}")

    def form_or_it(self, keyword: str) -> object:
        """A clause's form; IT inside a conditional stands for the value of its test."""
        value = self.form_after(keyword)
        if self.its and symbol_named(value, "IT"):
            holder = self.its[-1]
            if not holder:
                holder.append(self.env.gensym("IT"))
            return holder[0]
        return value

    def compound_forms(self, keyword: str) -> list[object]:
        """The compound forms following DO, INITIALLY or FINALLY (at least one)."""
        forms = []
        while not self.at_end() and isinstance(self.tokens[self.position], Cons):
            forms.append(self.next_token(""))
        expect(bool(forms), self.whole, f"expected a compound form after {keyword}")
        return forms

    def skip_type(self) -> object:
        """An optional type after a variable: `of-type type` or a simple type; None if absent."""
        if self.take("OF-TYPE"):
            return self.next_token("a type after OF-TYPE")
        if self.peek_is(*_SIMPLE_TYPES):
            return self.next_token("")
        return None

    # --- the parts of the expansion

    def gensym(self, prefix: str) -> Symbol:
        return self.env.gensym(prefix)

    def finish(self) -> object:
        return call(self.whole, "GO", self.end_tag)

    def end_if(self, test: object) -> object:
        return call(self.whole, "IF", test, self.finish(), NIL)

    def add_iteration(self, keyword: Symbol, bindings: VariableBindings, first: list[object],
                      later: list[object] | None = None) -> None:
        """An iteration driver: its bindings, and its steps and tests for the first and the later
        iterations (`later` None: the same as the first)."""
        expect(not self.body, self.whole,
               f"{keyword.name} after a main clause is not supported: put FOR, AS, WITH "
               "and REPEAT clauses before the body clauses")
        self.groups.append(bindings)
        self.first += first
        self.later += first if later is None else later
        self.uniform = self.uniform and later is None

    def accumulator(self, variable: Symbol | None, category: str, keyword: str) -> Symbol:
        existing = self.accumulators.get(variable)
        if existing is not None:
            expect(existing.category == category, self.whole,
                   f"{keyword} cannot accumulate into the same result as a different kind of "
                   "accumulation")
            return existing.variable
        expect(not self.quantified or variable is not None, self.whole,
               f"{keyword} cannot be combined with ALWAYS, NEVER or THEREIS")
        target = variable or self.gensym("RESULT")
        self.accumulators[variable] = _Accumulator(target, category)
        if variable is None:
            self.final_value = target
        return target

    # --- the whole loop

    def parse(self) -> object:
        if self.take("NAMED"):
            self.name = self.next_token("a block name after NAMED")
            expect(isinstance(self.name, Symbol), self.whole, "expected a block name after NAMED")
        while not self.at_end():
            token = self.next_token("")
            clause = _CLAUSES.get(token.name) if isinstance(token, Symbol) else None
            if clause is None:
                raise Malformed(token, f"expected a loop keyword, got {_describe(token)}")
            clause(self, token)
        return self.assemble()

    def assemble(self) -> object:
        next_tag = self.gensym("NEXT")
        again = call(self.whole, "GO", next_tag)
        if self.uniform:
            iteration = [next_tag, *self.first, *self.body, again]
        else:
            iteration = [*self.first, next_tag, *self.body, *self.later, again]
        result = [] if self.final_value is None else [
            call(self.whole, "RETURN-FROM", self.name, self.final_value)]
        tagbody = call(self.whole, "TAGBODY", *self.prologue, *iteration, self.end_tag,
                       *self.epilogue, *result)
        if _mentions(self.whole, _LOOP_FINISH):
            # (loop-finish) in the body ends the iteration: the epilogue and result still run.
            finish = lisp_list([_LOOP_FINISH, NIL, lisp_list([
                cl_symbol("QUOTE"), call(self.whole, "GO", self.end_tag)])])
            tagbody = call(self.whole, "MACROLET", lisp_list([finish]), tagbody)
        accumulators = [(accumulator.variable, NIL if accumulator.category != "number" else 0)
                        for accumulator in self.accumulators.values()]
        return call(self.whole, "BLOCK", self.name,
                    _bind_groups(self.whole, [*self.groups, accumulators], tagbody))

    # --- clauses

    def main(self, forms: list[object]) -> None:
        self.body += forms

    def with_clause(self, keyword: Symbol) -> None:
        """with var [type] [= form] {and var [type] [= form]}*"""
        group: VariableBindings = []
        destructured: VariableBindings = []
        while True:
            pattern = self.next_token("a variable after WITH")
            type_spec = self.skip_type()
            value = self.form_after("=") if self.take("=") else _default_value(type_spec)
            if isinstance(pattern, Cons):
                whole_value = self.gensym("VALUE")
                group.append((whole_value, value))
                destructured += _pattern_pairs(self.whole, pattern, whole_value)
            else:
                expect(is_variable(pattern), self.whole, "expected a variable after WITH")
                group.append((pattern, value))
            if not self.take("AND"):
                break
        self.add_iteration(keyword, group, [])
        if destructured:
            self.groups.append(destructured)

    def for_clause(self, keyword: Symbol) -> None:
        """for var [type] {in | on | = | across | being | from ...} ... {and var ...}*

        Each driver steps stand-ins for its variables. Drivers joined by AND step in parallel:
        the variables get their stand-ins' values once all have stepped (and are bound after all
        of them). A lone driver's stand-ins are replaced by its variables.
        """
        marks = (len(self.groups), len(self.first), len(self.later))
        stand_ins: VariableBindings = []
        joined = False
        while True:
            pattern = self.next_token(
                f"a variable or a destructuring pattern after {keyword.name}")
            expect(is_variable(pattern) or isinstance(pattern, Cons), self.whole,
                   f"expected a variable or a destructuring pattern after {keyword.name}")
            self.skip_type()
            self.where = (f"{keyword.name} {pattern.name}" if isinstance(pattern, Symbol)
                          else keyword.name)
            what = f"IN, ON, =, ACROSS, BEING or FROM/TO/BELOW/... after {self.where}"
            preposition = self.next_token(what)
            driver = (_FOR_DRIVERS.get(preposition.name) if isinstance(preposition, Symbol)
                      else None)
            if driver is None:
                raise Malformed(self.whole, f"expected {what}")
            renaming = {variable: self.gensym(variable.name)
                        for variable in _pattern_variables(self.whole, pattern)}
            driver(self, keyword, _substituted(pattern, renaming), preposition)
            stand_ins += renaming.items()
            if not self.take("AND"):
                break
            joined = True
        if joined:
            self.assign_in_parallel(stand_ins)
        else:
            self.rename_since(marks, {stand_in: variable for variable, stand_in in stand_ins})

    def assign_in_parallel(self, stand_ins: VariableBindings) -> None:
        """The variables of AND-joined drivers take their stand-ins' values together."""
        if not stand_ins:
            return
        assign = call(self.whole, "SETQ", *(item for pair in stand_ins for item in pair))
        self.first.append(assign)
        self.later.append(assign)
        self.groups.append(list(stand_ins))

    def rename_since(self, marks: tuple[int, int, int], renaming: dict[Symbol, Symbol]) -> None:
        """Replace symbols in what was added since `marks` (bindings, first and later steps)."""
        groups, first, later = marks
        self.groups[groups:] = [[(_substituted(variable, renaming), _substituted(value, renaming))
                                 for variable, value in group] for group in self.groups[groups:]]
        self.first[first:] = [_substituted(step, renaming) for step in self.first[first:]]
        self.later[later:] = [_substituted(step, renaming) for step in self.later[later:]]

    def for_in(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var in list [by step-function]"""
        self.for_list(keyword, pattern, preposition, "ENDP",
                      lambda tail: call(self.whole, "CAR", tail))

    def for_on(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var on list [by step-function]"""
        self.for_list(keyword, pattern, preposition, "ATOM", lambda tail: tail)

    def for_list(self, keyword: Symbol, pattern: object, preposition: Symbol, end_test: str,
                 element: Callable[[Symbol], object]) -> None:
        tail = self.gensym("TAIL")
        bindings = [(tail, self.form_after(preposition.name))]
        step = self.step_function(bindings, self.form_after("BY") if self.take("BY") else None)
        steps = [self.end_if(call(self.whole, end_test, tail)),
                 *_assign_pattern(self, pattern, element(tail)),
                 call(self.whole, "SETQ", tail, step(tail))]
        self.add_iteration(keyword, bindings + _pattern_bindings(self.whole, pattern), steps)

    def step_function(self, bindings: VariableBindings,
                      function: object) -> Callable[[object], object]:
        """How a tail is stepped: CDR without BY; BY's function by name if it is #'name or
        'name, else its value is bound once and FUNCALLed."""
        if function is None:
            return lambda rest: call(self.whole, "CDR", rest)
        if (isinstance(function, Cons) and function.car in (cl_symbol("FUNCTION"),
                                                            cl_symbol("QUOTE"))
                and isinstance(function.cdr, Cons) and isinstance(function.cdr.car, Symbol)):
            name = function.cdr.car
            return lambda rest: form(self.whole, name, rest)
        stepper = self.gensym("STEP")
        bindings.append((stepper, function))
        return lambda rest: call(self.whole, "FUNCALL", stepper, rest)

    def for_equals(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var = form [then form]"""
        init = self.form_after("=")
        bindings = _pattern_bindings(self.whole, pattern)
        first = _assign_pattern(self, pattern, init)
        if self.take("THEN"):
            later = _assign_pattern(self, pattern, self.form_after("THEN"))
            self.add_iteration(keyword, bindings, first, later)
        else:
            self.add_iteration(keyword, bindings, first)

    def for_across(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var across vector"""
        vector, index = self.gensym("VECTOR"), self.gensym("INDEX")
        bindings = [(vector, self.form_after("ACROSS")), (index, 0)]
        steps = [self.end_if(call(self.whole, ">=", index, call(self.whole, "LENGTH", vector))),
                 *_assign_pattern(self, pattern, call(self.whole, "AREF", vector, index)),
                 call(self.whole, "SETQ", index, call(self.whole, "1+", index))]
        self.add_iteration(keyword, bindings + _pattern_bindings(self.whole, pattern), steps)

    def for_being(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var being {the | each} {hash-key | hash-value}[s] {of | in} table
        [using ({hash-value | hash-key} other-var)]
        for var being {the | each} {symbol | present-symbol | external-symbol}[s]
        [{of | in} package]"""
        expect(self.take("THE", "EACH"), self.whole, "expected THE or EACH after BEING")
        kind = self.next_token("HASH-KEYS, HASH-VALUES or SYMBOLS after BEING THE")
        statuses = _PACKAGE_SYMBOL_KINDS.get(kind.name.removesuffix("S")) \
            if isinstance(kind, Symbol) else None
        if statuses is not None:
            self.for_package_symbols(keyword, pattern, statuses)
            return
        expect(symbol_named(kind, "HASH-KEY", "HASH-KEYS", "HASH-VALUE", "HASH-VALUES"), self.whole,
               "expected HASH-KEYS, HASH-VALUES, SYMBOLS, PRESENT-SYMBOLS or EXTERNAL-SYMBOLS "
               "after BEING THE")
        expect(self.take("OF", "IN"), self.whole, "expected OF or IN after BEING THE HASH-...")
        table = self.form_after("OF")
        keys_first = kind.name.startswith("HASH-KEY")
        variables = {keys_first: pattern}
        if self.take("USING"):
            other = self.next_token("(HASH-VALUE var) or (HASH-KEY var) after USING")
            expect(isinstance(other, Cons) and isinstance(other.cdr, Cons), self.whole,
                   "expected (HASH-VALUE var) or (HASH-KEY var) after USING")
            variables[not keys_first] = other.cdr.car
        entries = self.gensym("ENTRIES")
        entry = call(self.whole, "CAR", entries)
        steps = [self.end_if(call(self.whole, "ENDP", entries))]
        bindings: VariableBindings = [(entries, form(self.whole, IMPL["HASH-TABLE-PAIRS"],
                                                     table))]
        for is_key, variable in variables.items():
            access = call(self.whole, "CAR" if is_key else "CDR", entry)
            steps += _assign_pattern(self, variable, access)
            bindings += _pattern_bindings(self.whole, variable)
        steps.append(call(self.whole, "SETQ", entries, call(self.whole, "CDR", entries)))
        self.add_iteration(keyword, bindings, steps)

    def for_package_symbols(self, keyword: Symbol, pattern: object, statuses: tuple) -> None:
        """The symbols of a package (*package* when no OF is given) with the given statuses,
        walked as a list, as DO-SYMBOLS does."""
        package = self.form_after("OF") if self.take("OF", "IN") else cl_symbol("*PACKAGE*")
        symbols = self.gensym("SYMBOLS")
        kinds = form(self.whole, cl_symbol("QUOTE"),
                     lisp_list([keyword_symbol(name) for name in statuses]))
        bindings: VariableBindings = [(symbols, form(self.whole, IMPL["%PACKAGE-SYMBOLS"],
                                                     package, kinds))]
        steps = [self.end_if(call(self.whole, "ENDP", symbols)),
                 *_assign_pattern(self, pattern, call(self.whole, "CAR", symbols)),
                 call(self.whole, "SETQ", symbols, call(self.whole, "CDR", symbols))]
        self.add_iteration(keyword, bindings + _pattern_bindings(self.whole, pattern), steps)

    def for_arithmetic(self, keyword: Symbol, pattern: object, preposition: Symbol) -> None:
        """for var [from | downfrom | upfrom x] [to | upto | below | downto | above y] [by n]"""
        expect(is_variable(pattern), self.whole,
               f"expected a variable before {preposition.name}, not a destructuring pattern")
        phrases: dict[str, tuple[str, object]] = {}
        word = preposition.name
        while True:
            role = "by" if word == "BY" else "start" if word.endswith("FROM") else "limit"
            expect(role not in phrases, self.whole, f"{word} given twice in {self.where}")
            phrases[role] = (word, self.form_after(word))
            if not self.peek_is(*_ARITHMETIC):
                break
            word = self.next_token("").name
        words = {word for word, _form in phrases.values()}
        down = bool(words & {"DOWNFROM", "DOWNTO", "ABOVE"})
        expect(not (down and words & {"UPFROM", "UPTO", "BELOW"}), self.whole,
               f"{self.where} cannot count both up and down")
        expect(not down or "start" in phrases, self.whole,
               f"counting down in {self.where} needs FROM or DOWNFROM")
        self.add_counter(keyword, pattern, phrases, down)

    def add_counter(self, keyword: Symbol, var: Symbol, phrases: dict[str, tuple[str, object]],
                    down: bool) -> None:
        bindings: VariableBindings = []
        values = {}
        for role, (_word, value) in phrases.items():
            if role == "start":
                bindings.append((var, value))
            elif is_constant(value):
                values[role] = value
            else:
                values[role] = self.gensym(role.upper())
                bindings.append((values[role], value))
        if "start" not in phrases:
            bindings.insert(0, (var, 0))
        tests = []
        if "limit" in values:
            inclusive = phrases["limit"][0] not in ("BELOW", "ABOVE")
            past = {(False, True): ">", (False, False): ">=", (True, True): "<",
                    (True, False): "<="}[(down, inclusive)]
            tests.append(self.end_if(call(self.whole, past, var, values["limit"])))
        step = call(self.whole, "-" if down else "+", var, values.get("by", 1))
        self.add_iteration(keyword, bindings, tests,
                           [call(self.whole, "SETQ", var, step), *tests])

    def repeat_clause(self, keyword: Symbol) -> None:
        """repeat count"""
        count = self.gensym("COUNT")
        steps = [self.end_if(call(self.whole, "<=", count, 0)),
                 call(self.whole, "SETQ", count, call(self.whole, "1-", count))]
        self.add_iteration(keyword, [(count, self.form_after("REPEAT"))], steps)

    def termination(self, keyword: Symbol) -> None:
        """{while | until} form: ends the loop (running FINALLY) when form is false | true"""
        test = self.form_after(keyword.name)
        stop = (call(self.whole, "IF", test, NIL, self.finish()) if keyword.name == "WHILE"
                else self.end_if(test))
        if self.body:
            self.main([stop])
        else:
            self.add_iteration(keyword, [], [stop])

    def quantifier(self, keyword: Symbol) -> None:
        """{always | never | thereis} form: returns at once (skipping FINALLY) when form is
        false | true | true; else the loop returns T | T | NIL"""
        test = self.form_after(keyword.name)
        expect(None not in self.accumulators, self.whole,
               f"{keyword.name} cannot be combined with an unnamed accumulation")
        self.quantified = True
        give_up = call(self.whole, "RETURN-FROM", self.name, NIL)
        if keyword.name == "ALWAYS":
            self.main([call(self.whole, "IF", test, NIL, give_up)])
            self.final_value = T
        elif keyword.name == "NEVER":
            self.main([call(self.whole, "IF", test, give_up, NIL)])
            self.final_value = T
        else:
            value = self.gensym("VALUE")
            found = call(self.whole, "IF", value, call(self.whole, "RETURN-FROM", self.name,
                                                       value), NIL)
            self.main([let(self.whole, "LET", [(value, test)], [found])])

    def initially(self, keyword: Symbol) -> None:
        """initially compound-form..."""
        self.prologue += self.compound_forms(keyword.name)

    def finally_(self, keyword: Symbol) -> None:
        """finally compound-form..."""
        self.epilogue += self.compound_forms(keyword.name)

    def selectable(self, keyword: Symbol) -> None:
        """An accumulation, DO, RETURN or conditional clause in the body."""
        self.main(self.selectable_clause(keyword))

    def selectable_clause(self, keyword: object) -> list[object]:
        name = keyword.name if isinstance(keyword, Symbol) else ""
        if name in _ACCUMULATIONS:
            return self.accumulation(name)
        if name in ("DO", "DOING"):
            return self.compound_forms(name)
        if name == "RETURN":
            value = self.form_or_it(name)
            return [call(self.whole, "RETURN-FROM", self.name, value)]
        if name in ("WHEN", "IF", "UNLESS"):
            return [self.conditional(name)]
        raise Malformed(self.whole, f"expected an accumulation, DO, RETURN or WHEN clause, got "
                                    f"{_describe(keyword)}")

    def accumulation(self, name: str) -> list[object]:
        """{collect | append | nconc | sum | count | maximize | minimize} form [into var]"""
        value = self.form_or_it(name)
        into = None
        if self.take("INTO"):
            into = self.next_token(f"a variable after {name} ... INTO")
            expect(is_variable(into), self.whole, f"expected a variable after {name} ... INTO")
        self.skip_type()
        verb, category = _ACCUMULATIONS[name]
        return [_accumulate(self, verb, self.accumulator(into, category, name), value)]

    def conditional(self, name: str) -> object:
        """{when | if | unless} form clause {and clause}* [else clause {and clause}*] [end]"""
        test = self.form_after(name)
        holder: list[Symbol] = []
        self.its.append(holder)
        then = self.clause_chain(name)
        otherwise = self.clause_chain("ELSE") if self.take("ELSE") else []
        self.take("END")
        self.its.pop()
        if name == "UNLESS":
            then, otherwise = otherwise, then
        if not holder:
            return call(self.whole, "IF", test, progn(self.whole, then),
                        progn(self.whole, otherwise))
        choice = call(self.whole, "IF", holder[0], progn(self.whole, then),
                      progn(self.whole, otherwise))
        return let(self.whole, "LET", [(holder[0], test)], [choice])

    def clause_chain(self, after: str) -> list[object]:
        forms = self.selectable_clause(self.next_token(f"a clause after {after}"))
        while self.take("AND"):
            forms += self.selectable_clause(self.next_token("a clause after AND"))
        return forms


def _accumulate(parser: _LoopParser, verb: str, target: Symbol, value: object) -> object:
    """The body form adding `value` to the accumulation variable `target`."""
    whole = parser.whole

    def assign(new_value: object) -> object:
        return call(whole, "SETQ", target, new_value)

    if verb == "COLLECT":
        return assign(call(whole, "APPEND", target, call(whole, "LIST", value)))
    if verb == "APPEND":
        return assign(call(whole, "APPEND", target, value))
    if verb == "SUM":
        return assign(call(whole, "+", target, value))
    if verb == "COUNT":
        return call(whole, "IF", value, assign(call(whole, "1+", target)), NIL)
    extreme = parser.gensym("VALUE")
    better = call(whole, verb, target, extreme)
    return let(whole, "LET", [(extreme, value)],
               [assign(call(whole, "IF", target, better, extreme))])


def _describe(token: object) -> str:
    if isinstance(token, Symbol):
        return token.name
    return "a compound form (is a DO missing?)" if isinstance(token, Cons) else repr(token)


def _default_value(type_spec: object) -> object:
    """WITH's initial value when no form is given: 0 for numeric types, NIL otherwise."""
    if symbol_named(type_spec, *_NUMERIC_TYPES):
        return 0
    return SingleFloat(0.0) if symbol_named(type_spec, "FLOAT") else NIL


def _pattern_variables(whole: Cons, pattern: object) -> list[Symbol]:
    """The variables of a destructuring pattern, a tree of variables (NIL: ignored)."""
    if pattern is NIL:
        return []
    if isinstance(pattern, Cons):
        return _pattern_variables(whole, pattern.car) + _pattern_variables(whole, pattern.cdr)
    expect(is_variable(pattern), whole, f"expected a variable in a pattern, got "
                                        f"{_describe(pattern)}")
    return [pattern]


def _pattern_bindings(whole: Cons, pattern: object) -> VariableBindings:
    return [(variable, NIL) for variable in _pattern_variables(whole, pattern)]


def _pattern_pairs(whole: Cons, pattern: object, access: object) -> VariableBindings:
    """(variable, form reading its part of the value `access`) for each pattern variable."""
    if pattern is NIL:
        return []
    if isinstance(pattern, Cons):
        return (_pattern_pairs(whole, pattern.car, call(whole, "CAR", access))
                + _pattern_pairs(whole, pattern.cdr, call(whole, "CDR", access)))
    expect(is_variable(pattern), whole, f"expected a variable in a pattern, got "
                                        f"{_describe(pattern)}")
    return [(pattern, access)]


def _assign_pattern(parser: _LoopParser, pattern: object, value: object) -> list[object]:
    """Forms assigning `value` to the pattern's variables."""
    whole = parser.whole
    if not isinstance(pattern, Cons):
        return [value] if pattern is NIL else [call(whole, "SETQ", pattern, value)]
    whole_value = parser.gensym("VALUE")
    assignments = [item for pair in _pattern_pairs(whole, pattern, whole_value) for item in pair]
    return [let(whole, "LET", [(whole_value, value)], [call(whole, "SETQ", *assignments)])]


def _substituted(value: object, renaming: dict[Symbol, Symbol]) -> object:
    """`value` with the symbols in `renaming` replaced (unchanged parts are shared)."""
    if isinstance(value, Symbol):
        return renaming.get(value, value)
    if not isinstance(value, Cons):
        return value
    car, cdr = _substituted(value.car, renaming), _substituted(value.cdr, renaming)
    if car is value.car and cdr is value.cdr:
        return value
    return Cons(car, cdr, value.pos, value.car_pos)


def _bind_groups(origin: Cons, groups: list[VariableBindings], body: object) -> object:
    """Nested bindings, one group after the other; runs of one-variable groups share a LET*."""
    result = body
    run: VariableBindings = []
    for group in reversed([group for group in groups if group]):
        if len(group) == 1:
            run.insert(0, group[0])
            continue
        if run:
            result = let(origin, "LET*", run, [result])
            run = []
        result = let(origin, "LET", group, [result])
    return let(origin, "LET*", run, [result]) if run else result


_CLAUSES: dict[str, Callable[[_LoopParser, Symbol], None]] = {
    "FOR": _LoopParser.for_clause, "AS": _LoopParser.for_clause,
    "WITH": _LoopParser.with_clause, "REPEAT": _LoopParser.repeat_clause,
    "WHILE": _LoopParser.termination, "UNTIL": _LoopParser.termination,
    "ALWAYS": _LoopParser.quantifier, "NEVER": _LoopParser.quantifier,
    "THEREIS": _LoopParser.quantifier,
    "INITIALLY": _LoopParser.initially, "FINALLY": _LoopParser.finally_,
    **{name: _LoopParser.selectable for name in (*_ACCUMULATIONS, "DO", "DOING", "RETURN",
                                                  "WHEN", "IF", "UNLESS")},
}

_FOR_DRIVERS: dict[str, Callable[[_LoopParser, Symbol, object, Symbol], None]] = {
    "IN": _LoopParser.for_in, "ON": _LoopParser.for_on, "=": _LoopParser.for_equals,
    "ACROSS": _LoopParser.for_across, "BEING": _LoopParser.for_being,
    **{name: _LoopParser.for_arithmetic for name in _ARITHMETIC if name != "BY"},
}


# LOOP's package iteration: the statuses each kind of symbol has (as DO-SYMBOLS and
# DO-EXTERNAL-SYMBOLS walk them).
_PACKAGE_SYMBOL_KINDS = {"SYMBOL": ("INTERNAL", "EXTERNAL", "INHERITED"),
                         "PRESENT-SYMBOL": ("INTERNAL", "EXTERNAL"),
                         "EXTERNAL-SYMBOL": ("EXTERNAL",)}

_LOOP_FINISH = cl_symbol("LOOP-FINISH")


def _mentions(tree: object, symbol: object) -> bool:
    """Whether `symbol` occurs anywhere in `tree` (conses only)."""
    pending = [tree]
    while pending:
        item = pending.pop()
        if item is symbol:
            return True
        if isinstance(item, Cons):
            pending.extend((item.car, item.cdr))
    return False
