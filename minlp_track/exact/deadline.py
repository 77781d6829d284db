"""Hard time limits for solver calls that do not honour their own.

A solver's own limit is checked where the solver chooses: Bonmin between nodes (one run took
601 s with a 5 s limit), SCIP only once Pyomo has translated the model (27 s for a 5 s limit on
a 3-UAV H = 5 window, 20 s of it in the translation). :func:`call_with_deadline` runs the whole
call in a forked child process and kills it once it outlives its limit by the stated slack, so
every method returns within ``hard_limit_s(time_limit_s)``.

Ctrl-C reaches the child too (same process group): the parent then waits briefly for the child's
own interrupted answer (SCIP reports what it has), and otherwise ends it and re-raises.
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

#: A call is killed after ``time_limit_s * (1 + HARD_LIMIT_SLACK_REL) + HARD_LIMIT_SLACK_S``.
HARD_LIMIT_SLACK_S = 3.0
HARD_LIMIT_SLACK_REL = 0.1
#: How long the parent waits, after Ctrl-C, for the child's interrupted answer.
INTERRUPT_GRACE_S = 10.0


def hard_limit_s(time_limit_s: float) -> float:
    """The wall time after which a call with ``time_limit_s`` is killed."""
    return time_limit_s * (1.0 + HARD_LIMIT_SLACK_REL) + HARD_LIMIT_SLACK_S


def can_fork() -> bool:
    """Whether calls can run in a child (a daemonic process, e.g. a Dask worker, may not have
    children: there the call runs in-process, bounded by the solver's own limit only)."""
    return ("fork" in multiprocessing.get_all_start_methods()
            and not multiprocessing.current_process().daemon)


#: Seconds between two calls of a heartbeat while the child works.
HEARTBEAT_S = 10.0


def call_with_deadline(fn: Callable[..., Any], wall_limit_s: float, *args: Any,
                       heartbeat: Callable[[float], None] | None = None,
                       **kwargs: Any) -> tuple[str, Any]:
    """``fn(*args, **kwargs)`` in a forked child: ``("ok", value)``, ``("raised", exception)``,
    or ``("killed", None)`` when it outlived ``wall_limit_s``. In-process where
    :func:`can_fork` is false (then never ``"killed"``). ``heartbeat(elapsed_s)`` is called every
    :data:`HEARTBEAT_S` while the child works (progress for long solves)."""
    if not can_fork():
        try:
            return "ok", fn(*args, **kwargs)
        except Exception as exc:
            return "raised", exc
    ctx = multiprocessing.get_context("fork")
    receive, send = ctx.Pipe(duplex=False)

    def child() -> None:
        try:
            outcome: tuple[str, Any] = ("ok", fn(*args, **kwargs))
        except BaseException as exc:  # everything goes back to the parent, which re-raises
            outcome = ("raised", exc)
        try:
            send.send(outcome)
        except Exception as exc:  # an unpicklable exception: its text at least
            send.send(("raised", RuntimeError(f"{type(outcome[1]).__name__}: {outcome[1]} ({exc})")))

    proc = ctx.Process(target=child, daemon=True)
    proc.start()
    send.close()
    try:
        return _wait(receive, proc, wall_limit_s, heartbeat)
    except KeyboardInterrupt:
        if receive.poll(INTERRUPT_GRACE_S):  # the child was interrupted too and answers
            return _recv(receive, proc)
        raise
    finally:
        if proc.is_alive():
            proc.kill()
        proc.join()
        receive.close()


R = TypeVar("R")


def run_bounded(fn: Callable[..., R], time_limit_s: float, killed: Callable[[float, float], R], *args: Any,
                heartbeat: Callable[[float], None] | None = None) -> R:
    """A driver's whole call ``fn(*args)`` under the hard limit of ``time_limit_s``: its answer,
    its exception re-raised, or ``killed(wall_s, hard_limit)`` — the driver's "time limit, no plan"
    row — when the call outlived :func:`hard_limit_s`."""
    if not (math.isfinite(time_limit_s) and time_limit_s > 0):
        raise ValueError(f"time_limit_s = {time_limit_s!r}: must be finite and > 0")
    t0 = time.perf_counter()
    limit = hard_limit_s(time_limit_s)
    kind, payload = call_with_deadline(fn, limit, *args, heartbeat=heartbeat)
    if kind == "raised":
        raise payload
    if kind == "killed":
        return killed(time.perf_counter() - t0, limit)
    return payload  # type: ignore[no-any-return]


def _wait(receive: Any, proc: Any, wall_limit_s: float,
          heartbeat: Callable[[float], None] | None) -> tuple[str, Any]:
    t0 = time.perf_counter()
    while True:
        left = wall_limit_s - (time.perf_counter() - t0)
        if left <= 0:
            return "killed", None
        if receive.poll(min(left, HEARTBEAT_S)):
            return _recv(receive, proc)
        if heartbeat is not None and time.perf_counter() - t0 < wall_limit_s:
            heartbeat(time.perf_counter() - t0)


def _recv(receive: Any, proc: Any) -> tuple[str, Any]:
    try:
        outcome: tuple[str, Any] = receive.recv()
    except EOFError:  # the child died without a word (a crash inside the solver)
        proc.join(1.0)
        return "raised", RuntimeError(f"the solver process ended with exit code {proc.exitcode}")
    return outcome


@contextlib.contextmanager
def silenced(fd: int) -> Iterator[None]:
    """Send file descriptor ``fd`` of the process (1: stdout, 2: stderr) to /dev/null for a
    while: the C and C++ solvers print there whatever their log levels say."""
    (sys.stdout if fd == 1 else sys.stderr).flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
