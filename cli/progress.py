"""The progress line of a run on a terminal: ``done/total``, elapsed, ETA and the record running longest.

:class:`Progress` is a :class:`~hapticsym.checks.runner.RunObserver`: the runner tells it when a
record starts and finishes, and calls it about four times a second while it waits.  It draws on
standard error only when that stream is a terminal, redrawing one line in place (carriage return,
then *erase to end of line*), and :meth:`Progress.clear` removes it.  A line of output printed with
:meth:`Progress.print` clears the progress line first and draws it again after, so the two never mix
on a terminal where both streams go.
"""

from __future__ import annotations

import contextlib
import shutil
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import TextIO

__all__ = ["Progress", "duration"]

#: carriage return and ANSI "erase in line" (to its end): the progress line is redrawn in place
CLEAR = "\r\x1b[K"


def duration(seconds: float) -> str:
    """Format a duration as ``m:ss`` (or ``h:mm:ss``).

    Parameters
    ----------
    seconds : float
        Non-negative seconds.

    Returns
    -------
    str
        For example ``"0:07"``, ``"2:05"``, ``"1:00:00"``.
    """
    s = int(max(0.0, seconds) + 0.5)
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class Progress:
    """A progress line, redrawn in place on a terminal (nothing at all on any other stream).

    Parameters
    ----------
    total : int
        Items in the run.
    stream : text stream, optional
        Where to draw (default ``sys.stderr``); drawn only if ``stream.isatty()``.
    what : str
        The word after ``done/total`` (``"checked"``, ``"audited"``).
    enabled : bool, optional
        Force the display on or off (default: whether ``stream`` is a terminal).
    clock : callable
        Seconds, monotonic (a fake one in tests).
    min_interval : float
        Seconds between two redraws (events in between only update the counts).
    width : int, optional
        Columns of the line (default: the terminal's, less one); a longer line is cut.
    """

    def __init__(self, total: int, stream: TextIO | None = None, *, what: str = "checked",
                 enabled: bool | None = None, clock: Callable[[], float] = time.monotonic,
                 min_interval: float = 0.1, width: int | None = None) -> None:
        self.total = total
        self.stream = stream if stream is not None else sys.stderr
        self.what = what
        isatty = getattr(self.stream, "isatty", None)
        self.enabled = bool(isatty and isatty()) if enabled is None else enabled
        self.clock = clock
        self.min_interval = min_interval
        self.width = width
        self.t0 = clock()
        self.done = 0
        self.running: dict[str, float] = {}
        self.shown = False
        self.last_draw: float | None = None
        self.lock = threading.Lock()

    def started(self, name: str) -> None:
        """Note that ``name`` started now, and redraw.

        Parameters
        ----------
        name : str
            The record's key.
        """
        self.running[name] = self.clock()
        self.draw()

    def finished(self, name: str) -> None:
        """Count ``name`` as done, and redraw.

        Parameters
        ----------
        name : str
            The record's key.
        """
        self.running.pop(name, None)
        self.done += 1
        self.draw()

    def waiting(self) -> None:
        """Redraw (the elapsed time and the running time move on)."""
        self.draw()

    def line(self) -> str:
        """The progress line's text.

        Returns
        -------
        str
            ``done/total what  elapsed  ETA m:ss  running KEY (m:ss)``: the ETA once something is done
            and something is left (elapsed time per item done, times the items left), the record that
            has been running longest when any is.
        """
        now = self.clock()
        elapsed = now - self.t0
        parts = [f"{self.done}/{self.total} {self.what}", duration(elapsed)]
        if 0 < self.done < self.total:
            parts.append(f"ETA {duration(elapsed / self.done * (self.total - self.done))}")
        if self.running:
            name, since = min(self.running.items(), key=lambda kv: kv[1])
            parts.append(f"running {name} ({duration(now - since)})")
        return "  ".join(parts)

    def _columns(self) -> int:
        return self.width if self.width is not None else shutil.get_terminal_size((80, 24)).columns - 1

    def draw(self, force: bool = False) -> None:
        """Redraw the line in place (at most once per ``min_interval``, unless forced).

        Parameters
        ----------
        force : bool
            Redraw even if the last redraw was less than ``min_interval`` ago.
        """
        if not self.enabled:
            return
        now = self.clock()
        if not force and self.last_draw is not None and now - self.last_draw < self.min_interval:
            return
        with self.lock:
            self.stream.write(CLEAR + self.line()[: max(1, self._columns())])
            self.stream.flush()
            self.shown = True
            self.last_draw = now

    def clear(self) -> None:
        """Erase the line (if drawn); the next draw puts it back."""
        if not self.shown:
            return
        with self.lock:
            self.stream.write(CLEAR)
            self.stream.flush()
            self.shown = False

    def print(self, text: str, file: TextIO) -> None:
        """Print ``text`` and a newline to ``file``, flushed, with the progress line out of its way.

        Parameters
        ----------
        text : str
            One or more lines (without the last newline).
        file : text stream
            Where the text goes (standard output, or standard error with ``--json -``).
        """
        was_shown = self.shown
        self.clear()
        print(text, file=file, flush=True)
        if was_shown:
            self.draw(force=True)

    @contextlib.contextmanager
    def ticking(self, interval: float = 0.5) -> Iterator[Progress]:
        """Redraw from a background thread every ``interval`` seconds (for work that reports nothing).

        Only for work in this process: never around code that forks.  Nothing starts when disabled.

        Parameters
        ----------
        interval : float
            Seconds between redraws.

        Returns
        -------
        context manager
            Yields this display; the thread stops and the line is cleared on exit.
        """
        stop = threading.Event()

        def tick() -> None:
            while not stop.wait(interval):
                self.draw(force=True)

        thread = threading.Thread(target=tick, daemon=True) if self.enabled else None
        if thread is not None:
            self.draw(force=True)
            thread.start()
        try:
            yield self
        finally:
            stop.set()
            if thread is not None:
                thread.join()
            self.clear()
