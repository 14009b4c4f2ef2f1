"""The progress display: a live line on stderr, only for runs longer than the delay."""

import io
import time
from dataclasses import dataclass, field

from rich.console import Console

from cram_sfi.report.progress import Progress


@dataclass
class Condition:
    cls: str


@dataclass
class Result:
    kind: str
    condition: object = None


@dataclass
class Exploration:
    states: int = 0
    paths: int = 0
    results: list = field(default_factory=list)


def terminal() -> tuple[Console, io.StringIO]:
    buffer = io.StringIO()
    return Console(file=buffer, force_terminal=True, width=120), buffer


def exploration_with_escapes(*failures: str) -> Exploration:
    results = [Result("escaped", Condition(f)) for f in failures] + [Result("value")]
    return Exploration(states=1500, paths=len(results), results=results)


def test_line_names_plan_counts_and_elapsed_time():
    progress = Progress(enabled=False, clock=iter([10.0, 12.5]).__next__)
    progress.begin_plan("P:FETCH", 2, 3)
    progress.on_progress(exploration_with_escapes("A", "B", "A"))
    assert progress.line().plain == \
        "plan 2/3 P:FETCH  1,500 states  4 paths  2 failure types escaping  2.5 s"


def test_counts_start_again_for_the_next_plan():
    progress = Progress(enabled=False)
    progress.on_progress(exploration_with_escapes("A"))
    progress.begin_plan("P:NEXT", 2, 2)
    assert "0 states  0 paths  0 failure types escaping" in progress.line().plain


def test_results_seen_before_are_not_counted_again():
    progress = Progress(enabled=False)
    exploration = exploration_with_escapes("A")
    progress.on_progress(exploration)
    exploration.results.append(Result("escaped", Condition("B")))
    progress.on_progress(exploration)
    assert "2 failure types escaping" in progress.line().plain


def test_nothing_is_shown_when_the_run_ends_before_the_delay():
    console, buffer = terminal()
    progress = Progress(enabled=True, console=console, delay=60)
    progress.begin_plan("P:FETCH", 1, 1)
    progress.close()
    assert buffer.getvalue() == ""


def test_line_is_shown_once_the_delay_has_passed():
    console, buffer = terminal()
    progress = Progress(enabled=True, console=console, delay=0)
    progress.begin_plan("P:FETCH", 1, 1)
    time.sleep(0.3)
    progress.close()
    assert "P:FETCH" in buffer.getvalue()


def test_disabled_progress_shows_nothing():
    console, buffer = terminal()
    progress = Progress(enabled=False, console=console, delay=0)
    progress.begin_plan("P:FETCH", 1, 1)
    time.sleep(0.1)
    progress.close()
    assert buffer.getvalue() == ""
