"""The progress line: drawn in place on a terminal only, with counts, elapsed time, ETA and the longest runner."""

from __future__ import annotations

import io
import time

import pytest

from hapticsym.cli.progress import CLEAR, Progress, duration


class Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


@pytest.mark.parametrize(("seconds", "text"), [(0, "0:00"), (7.4, "0:07"), (125, "2:05"), (3600, "1:00:00")])
def test_duration(seconds, text):
    assert duration(seconds) == text


def test_nothing_is_drawn_on_a_stream_that_is_not_a_terminal():
    out = io.StringIO()
    p = Progress(3, out, clock=Clock())
    p.started("a")
    p.finished("a")
    p.waiting()
    p.print("a line", io.StringIO())
    p.clear()
    assert out.getvalue() == ""


def test_the_line_shows_counts_elapsed_eta_and_the_record_running_longest():
    clock = Clock()
    out = Tty()
    p = Progress(4, out, clock=clock, min_interval=0.0, width=200)
    p.started("haptic.a")
    clock.now += 2
    p.started("haptic.b")
    clock.now += 3
    p.finished("haptic.b")
    assert p.line() == "1/4 checked  0:05  ETA 0:15  running haptic.a (0:05)"
    assert out.getvalue().endswith(CLEAR + p.line())
    assert out.getvalue().count("\n") == 0  # redrawn in place, never a new line
    p.finished("haptic.a")
    p.finished("cached")  # finished without having started (a verdict from a cache)
    p.finished("x")
    assert p.line() == "4/4 checked  0:05"


def test_redraws_are_throttled_and_the_line_is_cut_to_the_width():
    clock = Clock()
    out = Tty()
    p = Progress(10, out, clock=clock, min_interval=1.0, width=12)
    p.started("a.very.long.record.key")
    p.started("b")
    assert out.getvalue() == CLEAR + "0/10 checked"  # one draw, cut at 12 columns
    clock.now += 1.5
    p.waiting()
    assert out.getvalue().count(CLEAR) == 2


def test_print_moves_the_progress_line_out_of_the_way_and_clear_removes_it():
    clock = Clock()
    err = Tty()
    p = Progress(2, err, clock=clock, min_interval=0.0, width=200)
    p.started("a")
    shared = err  # stdout and stderr on the same terminal
    p.print("(3.1)  haptic.s_plus_t  verified", shared)
    text = err.getvalue()
    first = CLEAR + "0/2 checked  0:00  running a (0:00)"
    assert text == first + CLEAR + "(3.1)  haptic.s_plus_t  verified\n" + first
    p.clear()
    assert err.getvalue().endswith(CLEAR) and not p.shown
    p.clear()  # nothing drawn: nothing written
    assert err.getvalue().count(CLEAR) == 4


def test_disabled_progress_draws_nothing_even_on_a_terminal():
    out = Tty()
    p = Progress(2, out, enabled=False)
    p.started("a")
    with p.ticking(0.01):
        pass
    assert out.getvalue() == ""


def test_ticking_redraws_from_a_thread_and_clears_at_the_end():
    out = Tty()
    p = Progress(1, out, what="chapter 4 examples", width=200)
    with p.ticking(0.01):
        deadline = time.monotonic() + 30
        while out.getvalue().count(CLEAR) < 3 and time.monotonic() < deadline:
            time.sleep(0.01)
    text = out.getvalue()
    assert text.count(CLEAR + "0/1 chapter 4 examples") >= 3
    assert text.endswith(CLEAR) and not p.shown
