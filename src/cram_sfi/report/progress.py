"""The progress display of `cram-sfi check`: one live line on stderr (plan, states explored,
paths ended, failure types escaping so far, elapsed time).

It appears only once the run has taken longer than `delay` seconds, is erased when the run
ends, and stays off entirely when disabled (`--quiet`, or stderr is not a terminal). The
explorer reports through `on_progress(exploration)`, every few hundred states.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from rich.console import Console
from rich.live import Live
from rich.text import Text


class Progress:
    def __init__(self, enabled: bool, console: Console | None = None, delay: float = 1.0,
                 clock: Callable[[], float] = time.monotonic):
        self.enabled = enabled
        self.console = console if console is not None else Console(stderr=True)
        self.clock = clock
        self.started = clock()
        self.plan, self.number, self.total = "", 0, 0
        self.states = self.paths = 0
        self._escaping: set = set()
        self._results_seen = 0
        self._live: Live | None = None
        self._lock = threading.Lock()
        self._timer = threading.Timer(delay, self._show)
        self._timer.daemon = True
        if enabled:
            self._timer.start()

    def begin_plan(self, plan: str, number: int, total: int) -> None:
        self.plan, self.number, self.total = plan, number, total
        self.states = self.paths = 0
        self._escaping = set()
        self._results_seen = 0

    def on_progress(self, exploration) -> None:
        """The explorer's hook: take the counts of the exploration so far."""
        self.states, self.paths = exploration.states, exploration.paths
        for result in exploration.results[self._results_seen:]:
            if result.kind == "escaped":
                self._escaping.add(getattr(result.condition, "cls", None))
        self._results_seen = len(exploration.results)

    def line(self) -> Text:
        escaping = len(self._escaping)
        text = Text()
        text.append(f"plan {self.number}/{self.total} ", style="dim")
        text.append(self.plan, style="bold")
        text.append(f"  {self.states:,} states  {self.paths:,} paths  ")
        text.append(f"{escaping} failure type{'s' if escaping != 1 else ''} escaping",
                    style="red" if escaping else "green")
        text.append(f"  {self.clock() - self.started:.1f} s", style="dim")
        return text

    def close(self) -> None:
        """Stop the display and erase the line."""
        with self._lock:
            self._timer.cancel()
            if self._live is not None:
                self._live.stop()
                self._live = None
            self.enabled = False

    def _show(self) -> None:
        with self._lock:
            if not self.enabled:
                return
            self._live = Live(console=self.console, get_renderable=self.line, transient=True,
                              refresh_per_second=4, redirect_stdout=False,
                              redirect_stderr=False)
            self._live.start()
