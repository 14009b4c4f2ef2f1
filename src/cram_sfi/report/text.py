"""The text view of the canonical report: GNU-style diagnostics with indented witnesses, then a
summary table per plan. Colour only on a terminal (rich decides)."""

from __future__ import annotations

import io

from rich.console import Console
from rich.table import Table
from rich.text import Text


def render_text(document: dict, colour: bool = False, width: int = 100) -> str:
    buffer = io.StringIO()
    console = Console(file=buffer, force_terminal=colour, color_system="standard" if colour
                      else None, width=width, highlight=False, soft_wrap=True,
                      emoji=False)  # a plan named P:PICK is not an emoji code
    for plan in document["plans"]:
        for finding in plan["findings"]:
            _print_finding(console, plan, finding)
    console.print(_summary(document))
    for plan in document["plans"]:
        for reason in plan["incomplete_reasons"]:
            console.print(Text(f"note: {plan['plan']}: incomplete: {reason}", style="yellow"))
        for unknown in plan["unknown_functions"]:
            console.print(f"note: {plan['plan']}: unknown function {unknown['name']} "
                          f"({_plural(unknown['calls'], 'call')}) was assumed to return "
                          f"any value")
        for name in plan.get("assumed_globals", ()):
            console.print(f"note: {plan['plan']}: unknown global variable {name} was assumed "
                          f"to have any value")
        for name in plan.get("assumed_predicates", ()):
            console.print(f"note: {plan['plan']}: Prolog predicate {name}, which no fact group "
                          f"or builtin defines, was assumed to fail or succeed with any values")
        for assumed in plan.get("assumed_designators", ()):
            what = "argument" if assumed["argument"] else "value"
            console.print(Text(f"note: {plan['plan']}: {what} {assumed['name']} was assumed "
                               f"to be a designator (first used as one at "
                               f"{_where(assumed['location'])})"))
    return buffer.getvalue()


def _where(location: dict | None) -> str:
    if location is None:
        return "<unknown>"
    return f"{location['file']}:{location['line']}:{location['column']}"


def _headline(plan: dict, finding: dict) -> str:
    if finding["kind"] == "unbounded-retry":
        return f"{finding['failure']} can be retried forever in {plan['plan']}"
    if finding["kind"] == "non-termination":
        return f"{plan['plan']} can run forever: this loop comes back to a state it was in"
    return f"{finding['failure']} escapes {plan['plan']}"


def _plural(count: int, noun: str) -> str:
    return f"{count} {noun}{'s' if count != 1 else ''}"


def _print_finding(console: Console, plan: dict, finding: dict) -> None:
    headline = Text(f"{_where(finding['origin'])}: ")
    headline.append("error", style="bold red")
    headline.append(f": {_headline(plan, finding)} [{finding['kind']}]")
    console.print(headline)
    if finding["handlers"]:
        through = ", ".join(_where(h) for h in finding["handlers"])
        console.print(f"  passed through the handlers at {through}")
    if finding["arguments"]:
        values = ", ".join(f"{name} = {value}" for name, value in finding["arguments"].items())
        console.print(f"  arguments: {values}")
    console.print(f"  witness (shortest of {_plural(finding['paths'], 'path')}):")
    for number, step in enumerate(finding["witness"]):
        if number == finding.get("repeats_from"):
            console.print("    then, over and over:")
        console.print(f"    {_where(step['location'])}: {step['text']}")
    if finding.get("repeats_from") == len(finding["witness"]):
        console.print("    then, over and over, the loop (with no step of a witness in it)")


def _summary(document: dict) -> Table:
    table = Table(title="cram-sfi check", title_justify="left", show_edge=False)
    for column in ("plan", "verdict", "findings", "paths", "states", "time"):
        table.add_column(column, justify="left" if column in ("plan", "verdict") else "right")
    styles = {"escapes": "red", "non-terminating": "red", "proven": "green",
              "incomplete": "yellow"}
    for plan in document["plans"]:
        stats = plan["stats"]
        table.add_row(plan["plan"], Text(plan["verdict"], style=styles[plan["verdict"]]),
                      str(len(plan["findings"])), str(stats["paths"]), str(stats["states"]),
                      f"{stats['seconds']:.2f} s")
    return table

