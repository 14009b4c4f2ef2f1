"""The `cram-sfi` command line.

Each subcommand is one `add_<name>_command(subcommands)` function that registers its parser and
sets `run` to its handler, `run_<name>(options) -> exit code`; list it in `COMMANDS`.
Exit codes: 0 success (check: all proven), 1 check: a failure escapes or a plan can run
forever, 2 bad input (diagnostics on stderr) or bad usage (argparse), 3 check: nothing escapes
but the analysis is incomplete, 4 an internal error (a bug in cram-sfi: one line, the traceback
with --debug).
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
import traceback
from collections.abc import Callable, Iterable

from cram_sfi import __version__
from cram_sfi.diagnostics import Diagnostic, InputError
from cram_sfi.loader.inventory import inventory_report, render_json, render_text
from cram_sfi.loader.systems import SystemSearch, system_search
from cram_sfi.reader import DEFAULT_FEATURES, feature_name

EXIT_OK = 0
EXIT_INPUT_ERROR = 2
EXIT_INCOMPLETE = 3
EXIT_INTERNAL_ERROR = 4


def add_input_arguments(parser: argparse.ArgumentParser) -> None:
    """PATH..., --system, --systems and --feature: what every command that reads plans
    accepts."""
    parser.add_argument("paths", nargs="*", metavar="PATH",
                        help="a .lisp file, a directory (its systems, or every *.lisp below "
                             "it) or an .asd file (its systems)")
    add_system_arguments(parser)


def add_system_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--system", action="append", default=[], metavar="NAME",
                        help="an ASDF system to load (before the paths), with its "
                             "dependencies; repeatable")
    parser.add_argument("--systems", action="append", default=[], metavar="DIR",
                        help="look for systems in every .asd below DIR (before those of "
                             "CL_SOURCE_REGISTRY); repeatable")
    default = " ".join(":" + name.lower() for name in sorted(DEFAULT_FEATURES))
    parser.add_argument("--feature", action="append", metavar="NAME",
                        help=f"a feature that #+/#- test for; repeat it for several. Replaces "
                             f"the default feature set ({default})")


def features_of(options: argparse.Namespace) -> frozenset[str]:
    if not options.feature:
        return DEFAULT_FEATURES
    return frozenset(feature_name(name) for name in options.feature)


def systems_of(options: argparse.Namespace) -> SystemSearch:
    """Where systems are looked for: --systems, then the CL_SOURCE_REGISTRY variable."""
    return system_search(options.systems, options.system,
                         os.environ.get("CL_SOURCE_REGISTRY"))


def no_inputs(options: argparse.Namespace, command: str) -> bool:
    """Whether neither a path nor a --system was given (said on stderr)."""
    if options.paths or options.system:
        return False
    print(f"cram-sfi {command}: error: give the plans to read: PATH... or --system NAME",
          file=sys.stderr)
    return True


def print_diagnostics(diagnostics: Iterable[Diagnostic]) -> None:
    for diagnostic in diagnostics:
        print(diagnostic, file=sys.stderr)


# cram-sfi inventory PATH... [--format text|json]
def add_inventory_command(subcommands: argparse._SubParsersAction) -> None:
    parser = subcommands.add_parser(
        "inventory", help="list the packages, plans, functions, macros, conditions and fact "
                          "groups found in the given files",
        description="Read the plan files without running anything and list what they define.")
    add_input_arguments(parser)
    parser.add_argument("--format", choices=("text", "json"), default="text",
                        help="text (default) or JSON (deterministic)")
    parser.add_argument("--load", action="store_true",
                        help="load everything exactly as check does (same order, same image) "
                             "and exit 2 on any load error; without it, only what compiling "
                             "the files runs is run (packages, macros, #., eval-when)")
    parser.set_defaults(run=run_inventory)


def run_inventory(options: argparse.Namespace) -> int:
    from cram_sfi.explorer import Session

    if no_inputs(options, "inventory"):
        return EXIT_INPUT_ERROR
    result = Session().load(options.paths, features_of(options), systems_of(options),
                            compile_only=not options.load)
    report = inventory_report(result)
    print(render_json(report) if options.format == "json" else render_text(report))
    print_diagnostics(result.diagnostics)
    return EXIT_INPUT_ERROR if result.has_errors else EXIT_OK


# cram-sfi eval [PATH...] --expr FORM [--format text|json] [options]
def add_eval_command(subcommands: argparse._SubParsersAction) -> None:
    parser = subcommands.add_parser(
        "eval", help="print every possible outcome of evaluating a form",
        description="Load the plan files and the model (as check does), then evaluate FORM "
                    "under the worst case and print each possible outcome once: 'value: ...', "
                    "'condition: PACKAGE:TYPE' or 'incomplete: reason' (a limit, or a retry "
                    "or loop that can run forever). Exit 0: every outcome found; 3: the "
                    "evaluation is incomplete; 2: bad input; 4: an internal error.")
    parser.add_argument("paths", nargs="*", metavar="PATH",
                        help="files, directories or .asd files to load first")
    add_system_arguments(parser)
    parser.add_argument("--expr", required=True, metavar="FORM",
                        help="the Lisp form(s) to evaluate, read in COMMON-LISP-USER")
    parser.add_argument("--format", choices=("text", "json"), default="text")
    add_model_argument(parser)
    add_limit_arguments(parser)
    add_exploration_arguments(parser)
    parser.set_defaults(run=run_eval)


def add_model_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--model", metavar="FILE",
                        help="the model file (default: cram-sfi.toml beside the sources)")


def add_limit_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--time-limit", type=positive_seconds, metavar="SECONDS",
                        help="for the whole run, loading included (shared among the "
                             "plans); past it the verdict is incomplete")
    parser.add_argument("--max-states", type=positive_int, default=1_000_000, metavar="N",
                        help="states explored per plan before the verdict is incomplete")
    parser.add_argument("--no-cache", action="store_true",
                        help="explore every path, without the state cache (much slower)")
    parser.add_argument("--no-summaries", action="store_true",
                        help="run every call of the Prolog engine, without replaying equal "
                             "earlier ones (slower)")


def add_exploration_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--search", choices=("dfs", "bfs"), default="dfs",
                        help="the order states are explored in (default: depth first)")
    parser.add_argument("--max-steps", type=positive_int, default=50_000_000, metavar="N",
                        help="machine steps over all paths before giving up (incomplete)")
    parser.add_argument("--assume-unknown", action="store_true",
                        help="accept calls of functions nobody defines (they return any "
                             "value) without marking the result incomplete")


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive whole number, got {text}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text}")
    return value


def positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text}") from None
    if not value > 0 or value == float("inf"):  # also refuses nan
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text}")
    return value


def run_eval(options: argparse.Namespace) -> int:
    from cram_sfi.explorer import evaluate_in_session
    from cram_sfi.explorer.check import load_session
    from cram_sfi.reader import ReaderError
    from cram_sfi.report.eval_report import render_eval_json, render_eval_text

    session = load_session(analysis_options(options, paths=options.paths))
    print_diagnostics(session.warnings)
    try:
        result = evaluate_in_session(session, options.expr, options.assume_unknown)
    except ReaderError as error:
        print_diagnostics(error.diagnostics)
        return EXIT_INPUT_ERROR
    print(render_eval_json(result) if options.format == "json" else render_eval_text(result))
    return EXIT_OK if result.complete else EXIT_INCOMPLETE


def analysis_options(options: argparse.Namespace, **targets):
    """What check and eval share: the inputs, the model and the limits."""
    from cram_sfi.explorer.check import CheckOptions

    return CheckOptions(
        features=features_of(options), systems=systems_of(options), model=options.model,
        time_limit=options.time_limit, max_states=options.max_states,
        max_steps=options.max_steps, search=options.search,
        assume_unknown=options.assume_unknown, cache=not options.no_cache,
        summaries=not options.no_summaries, **targets)


# cram-sfi check PATH... (--plan NAME | --action TYPE | --all-plans)... [options]
def add_check_command(subcommands: argparse._SubParsersAction) -> None:
    parser = subcommands.add_parser(
        "check", help="report every failure that can escape the plans, or prove none can",
        description="Analyse plans under the worst case (every atomic action may fail with any "
                    "of its failures, every reasoning subroutine may return anything of its "
                    "type) and report each failure that can leave the plan, with a witness. "
                    "Exit 0: all proven; 1: a failure escapes or a plan can run forever; 3: "
                    "nothing escapes but the analysis is incomplete; 2: bad input; 4: an "
                    "internal error.")
    add_input_arguments(parser)
    targets = parser.add_argument_group("what to analyse (at least one)")
    targets.add_argument("--plan", action="append", default=[], metavar="NAME",
                         help="a plan or function: pkg::name or a bare name only one "
                              "package defines (repeatable)")
    targets.add_argument("--action", action="append", default=[], metavar="TYPE",
                         help="perform an action designator of this type with symbolic "
                              "properties (repeatable)")
    targets.add_argument("--all-plans", action="store_true",
                         help="every def-cram-function of the loaded sources")
    add_model_argument(parser)
    parser.add_argument("--first", action="store_true",
                        help="stop each plan at its first top-level failure")
    parser.add_argument("--format", choices=("text", "json", "sarif"), default="text")
    parser.add_argument("--output", metavar="FILE", help="write the report there, not stdout")
    add_limit_arguments(parser)
    parser.add_argument("--quiet", action="store_true", help="no progress display")
    add_exploration_arguments(parser)
    parser.set_defaults(run=run_check)


def run_check(options: argparse.Namespace) -> int:
    from cram_sfi.explorer.check import check

    if no_inputs(options, "check"):
        return EXIT_INPUT_ERROR
    if not (options.plan or options.action or options.all_plans):
        print("cram-sfi check: error: say what to analyse: --plan NAME, --action TYPE or "
              "--all-plans", file=sys.stderr)
        return EXIT_INPUT_ERROR
    unwritable = output_problem(options.output)
    if unwritable:
        print(f"cram-sfi check: error: --output {options.output}: {unwritable}", file=sys.stderr)
        return EXIT_INPUT_ERROR
    check_options = analysis_options(
        options, paths=options.paths, plans=options.plan, actions=options.action,
        all_plans=options.all_plans, first=options.first,
        progress=not options.quiet and sys.stderr.isatty())
    document, warnings = check(check_options)
    print_diagnostics(warnings)
    write_report(document, options)
    from cram_sfi.report.canonical import exit_code

    return exit_code(document)


def output_problem(path: str | None) -> str | None:
    """Why the report cannot be written to `path` (checked before the analysis), or None."""
    if path is None:
        return None
    directory = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        return "is a directory"
    if not os.path.isdir(directory):
        return f"the directory {directory} does not exist"
    if not os.access(directory, os.W_OK) or (os.path.exists(path)
                                             and not os.access(path, os.W_OK)):
        return "permission denied"
    return None


def write_report(document: dict, options: argparse.Namespace) -> None:
    from cram_sfi.report.canonical import render_json
    from cram_sfi.report.text import render_text

    if options.format == "json":
        text = render_json(document)
    elif options.format == "sarif":
        from cram_sfi.report.sarif import render_sarif

        text = render_sarif(document)
    else:
        to_terminal = options.output is None and sys.stdout.isatty()
        text = render_text(document, colour=to_terminal and "NO_COLOR" not in os.environ)
    if options.output:
        with open(options.output, "w", encoding="utf-8") as output:
            output.write(text)
    else:
        sys.stdout.write(text)


COMMANDS: list[Callable[[argparse._SubParsersAction], None]] = [add_inventory_command,
                                                                  add_eval_command,
                                                                  add_check_command]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cram-sfi",
        description="Symbolic fault injection for CRAM plans: finds every failure that can "
                    "escape a CPL plan, or proves that none can.")
    parser.add_argument("--version", action="version", version=f"cram-sfi {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="on an internal error (exit 4), print Python's traceback")
    subcommands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for add_command in COMMANDS:
        add_command(subcommands)
    return parser


# Sources nest deeper than Python's recursion limit allows (SBCL reads, expands and compiles
# forms nested 10,000 deep and more). Commands run on a thread with a deep stack and a raised
# recursion limit: measured, forms nested 100,000 deep load in 6 s; at 300,000 the machine
# stops with "nesting too deep" at 1 GB of stack. The limit allows 2 KB of C stack per Python
# frame, so a RecursionError (reported) always comes before the stack overflows (a crash).
DEEP_STACK_BYTES = 2 << 30  # address space; only the pages used take memory
DEEP_RECURSION_LIMIT = 1_000_000


def call_with_deep_stack(function: Callable[[], int]) -> int:
    """`function()` on a thread with a deep stack; its exception, if any, re-raised here."""
    outcome: dict[str, object] = {}

    def run() -> None:
        try:
            outcome["value"] = function()
        except BaseException as problem:  # noqa: BLE001 - handed to the calling thread
            outcome["error"] = problem

    previous_stack = threading.stack_size(DEEP_STACK_BYTES)
    previous_limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(previous_limit, DEEP_RECURSION_LIMIT))
    try:
        worker = threading.Thread(target=run, name="cram-sfi", daemon=True)
        worker.start()
    finally:
        threading.stack_size(previous_stack)
    try:
        worker.join()
    finally:
        sys.setrecursionlimit(previous_limit)
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def main(argv: list[str] | None = None) -> int:
    options = build_parser().parse_args(argv)
    try:
        return call_with_deep_stack(lambda: options.run(options))
    except InputError as problem:
        print_diagnostics(problem.diagnostics)
        return EXIT_INPUT_ERROR
    except BrokenPipeError:
        # The reader of our output went away (`cram-sfi ... | head`): stop quietly.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except Exception as problem:  # noqa: BLE001 - the one place a bug of ours is reported
        return report_internal_error(problem, options.debug)


def report_internal_error(problem: BaseException, debug: bool) -> int:
    """One line that says cram-sfi itself failed (not the input); the traceback with --debug."""
    if debug:
        traceback.print_exception(problem, file=sys.stderr)
    where = traceback.extract_tb(problem.__traceback__)[-1:] if problem.__traceback__ else []
    at = f" at {os.path.basename(where[0].filename)}:{where[0].lineno}" if where else ""
    message = " ".join(str(problem).split())[:500]
    print(f"cram-sfi: internal error (a bug in cram-sfi, not in your input): "
          f"{type(problem).__name__}{at}: {message}"
          f"{'' if debug else ' (run with --debug for the traceback)'}", file=sys.stderr)
    return EXIT_INTERNAL_ERROR
