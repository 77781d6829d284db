"""What a command says besides its results: the one-line error and progress lines on stderr."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import Any


class CliError(Exception):
    """A user-facing error: printed as one line, exit status 2."""


class Progress:
    """Progress lines on stderr that never cost the results: if stderr goes away (a closed
    pipe), progress stops and the work goes on."""

    def __init__(self) -> None:
        self.alive = True

    def __call__(self, text: str) -> None:
        if not self.alive:
            return
        try:
            print(text, file=sys.stderr, flush=True)
        except (BrokenPipeError, OSError):
            self.alive = False


def step_progress(say: Callable[[str], None], last: int, every_s: float = 10.0) -> Callable[[int], None]:
    """A ``progress(k)`` for the closed loop that says how far it is every ``every_s`` seconds."""
    t0 = [time.perf_counter(), time.perf_counter()]

    def progress(k: int) -> None:
        now = time.perf_counter()
        if now - t0[1] >= every_s:
            t0[1] = now
            say(f"  step {k} of {last} ({now - t0[0]:.0f} s)")

    return progress


def sweep_bar(total: int, desc: str, unit: str) -> tuple[Any, Callable[[int, int], None]]:
    """A progress bar of a sweep (``experiment``, ``census``) and the ``progress(done, total)``
    that moves it; the caller closes the bar."""
    from tqdm import tqdm

    bar = tqdm(total=total, desc=desc, unit=unit)

    def progress(done: int, total: int) -> None:
        bar.n = done
        bar.refresh()

    return bar, progress


def failure_line(error: str) -> str:
    """The first line of a failed run's or window's recorded error (``unknown error`` if empty)."""
    return error.strip().splitlines()[0] if error.strip() else "unknown error"
