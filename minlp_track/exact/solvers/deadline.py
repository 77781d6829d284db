"""Hard time limits for solver calls that do not honour their own, and solver failures as data.

A solver's own limit is checked where the solver chooses: Bonmin between nodes (one run took
601 s with a 5 s limit), SCIP only once Pyomo has translated the model (27 s for a 5 s limit on
a 3-UAV H = 5 window, 20 s of it in the translation). :func:`call_with_deadline` runs the whole
call in a forked child process and kills it once it outlives its limit by the stated slack, so
every method returns within ``hard_limit_s(time_limit_s)``.

A solver that fails in the child — raises (SCIP: "cannot create file!"), or dies of a signal
(SIGSEGV inside a C library) — comes back as one :class:`SolverFailure` that names the
exception or the signal and quotes the error lines the solver wrote to its stderr (the child's
stderr is captured; on success it is passed on to this process's stderr). The reports turn it
into an ``error`` row (:func:`minlp_track.exact.results.row_or_failure`).

The child never outlives this process: on Linux it asks the kernel for SIGKILL when its parent
dies (``prctl(PR_SET_PDEATHSIG)``; SIGKILL of the parent included), elsewhere a watcher thread
polls ``os.getppid()``. Ctrl-C reaches the child too (same process group); a signal that reaches
only this process (SIGTERM, SIGHUP turned into an interrupt by the command line) is passed on as
SIGINT. The parent then waits at most :data:`INTERRUPT_GRACE_S` for the child's own interrupted
answer (SCIP reports what it has), and otherwise kills it and re-raises the interrupt.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import multiprocessing
import os
import re
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from typing import IO, Any, TypeVar

#: A call is killed after ``time_limit_s * (1 + HARD_LIMIT_SLACK_REL) + HARD_LIMIT_SLACK_S``.
HARD_LIMIT_SLACK_S = 3.0
HARD_LIMIT_SLACK_REL = 0.1
#: After an interrupt of this process: how long the parent waits for an answer of a child that
#: the terminal's Ctrl-C reached too, before it passes the interrupt on as SIGINT itself ...
INTERRUPT_ECHO_S = 0.5
#: ... and how long it then waits for the child's interrupted answer before it kills the child.
INTERRUPT_GRACE_S = 3.0
#: Seconds between two calls of a heartbeat while the child works ...
HEARTBEAT_S = 10.0
#: ... and the longest single wait for its answer (an interrupt is raised between two waits).
POLL_S = 0.25
#: How much of the child's captured stderr is read back (its tail), and quoted in a failure.
STDERR_TAIL_BYTES = 65536
QUOTE_LINES, QUOTE_CHARS = 3, 400
#: ``prctl`` option: the signal the kernel sends a process when its parent dies (linux/prctl.h).
PR_SET_PDEATHSIG = 1


class SolverFailure(RuntimeError):
    """A solver call that failed where it ran: it raised, or its process died.

    Attributes
    ----------
    reason:
        One line: ``"OSError: SCIP: cannot create file!"``, or ``"the solver process was killed by
        signal SIGSEGV (Segmentation fault)"``.
    said:
        The error lines the solver wrote to stderr (up to :data:`QUOTE_LINES`, joined by
        ``" | "``), or ``""``.
    """

    def __init__(self, reason: str, said: str = "") -> None:
        self.reason = reason
        self.said = said
        super().__init__(reason + (f"; the solver wrote: {said}" if said else ""))


def hard_limit_s(time_limit_s: float) -> float:
    """The wall time after which a call with ``time_limit_s`` is killed."""
    return time_limit_s * (1.0 + HARD_LIMIT_SLACK_REL) + HARD_LIMIT_SLACK_S


def can_fork() -> bool:
    """Whether calls can run in a child (a daemonic process, e.g. a Dask worker, may not have
    children: there the call runs in-process, bounded by the solver's own limit only)."""
    return ("fork" in multiprocessing.get_all_start_methods()
            and not multiprocessing.current_process().daemon)


_in_child = False


def in_solver_child() -> bool:
    """Whether this process is a child of :func:`call_with_deadline` (its working directory and
    file descriptors are its own to change)."""
    return _in_child


def call_with_deadline(fn: Callable[..., Any], wall_limit_s: float, *args: Any,
                       heartbeat: Callable[[float], None] | None = None,
                       **kwargs: Any) -> tuple[str, Any]:
    """``fn(*args, **kwargs)`` in a forked child: ``("ok", value)``, ``("raised", exception)``,
    or ``("killed", None)`` when it outlived ``wall_limit_s``. In-process where
    :func:`can_fork` is false (then never ``"killed"``). ``heartbeat(elapsed_s)`` is called every
    :data:`HEARTBEAT_S` while the child works (progress for long solves).

    Every :class:`Exception` comes back as a :class:`SolverFailure` (its ``__cause__`` the
    original where it could be sent), a child that died as one naming the signal or exit code;
    an interrupt (:class:`KeyboardInterrupt`, ``SystemExit``) comes back as itself."""
    if not can_fork():
        try:
            return "ok", fn(*args, **kwargs)
        except Exception as exc:
            return "raised", _failure(exc, "")
    ctx = multiprocessing.get_context("fork")
    receive, send = ctx.Pipe(duplex=False)
    with _stderr_file() as err:
        proc = ctx.Process(target=_child, args=(fn, args, kwargs, send, os.getpid(), err), daemon=True)
        proc.start()
        send.close()
        try:
            kind, payload = _watch(receive, proc, wall_limit_s, heartbeat)
        finally:
            if proc.is_alive():
                proc.kill()
            proc.join()
            receive.close()
        return _with_stderr(kind, payload, _tail(err))


@contextlib.contextmanager
def _stderr_file() -> Iterator[IO[bytes] | None]:
    """A temporary file for the child's stderr; None where none can be made (a full disk: the
    child then writes to this process's stderr, and a failure quotes only the exception)."""
    try:
        err = tempfile.TemporaryFile()
    except OSError:
        yield None
        return
    with err:
        yield err


def _child(fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any], send: Any, parent: int,
           err: IO[bytes] | None) -> None:
    """The forked child of :func:`call_with_deadline`: dies with ``parent``, writes its stderr to
    ``err``, and sends ``fn``'s outcome back."""
    global _in_child
    _in_child = True
    _die_with_parent(parent)
    if err is not None:
        sys.stderr.flush()
        os.dup2(err.fileno(), 2)  # the solver's error lines, for the parent to quote
        sys.stderr = open(2, "w", encoding="utf-8", errors="replace", buffering=1, closefd=False)
    try:
        outcome: tuple[str, Any] = ("ok", fn(*args, **kwargs))
    except BaseException as exc:  # everything goes back to the parent
        outcome = ("raised", exc)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # an answer is on its way: keep it whole
    sys.stderr.flush()
    try:
        send.send(outcome)
    except Exception as exc:  # an unpicklable value or exception: its text at least
        send.send(("raised", RuntimeError(f"{type(outcome[1]).__name__}: {outcome[1]} ({exc})")))


def _watch(receive: Any, proc: Any, wall_limit_s: float,
           heartbeat: Callable[[float], None] | None) -> tuple[str, Any]:
    """The child's outcome; after an interrupt of this process, its interrupted answer if it
    gives one in time (else the interrupt is re-raised and the caller kills the child)."""
    try:
        return _wait(receive, proc, wall_limit_s, heartbeat)
    except KeyboardInterrupt:
        answer = _interrupted_answer(receive, proc)
        if answer is None:
            raise
        return answer


def _answered(receive: Any, wait_s: float) -> bool:
    """Whether the child answers within ``wait_s`` (waited in slices, as :func:`_wait`)."""
    end = time.perf_counter() + wait_s
    while not receive.poll(max(0.0, min(POLL_S, end - time.perf_counter()))):
        if time.perf_counter() >= end:
            return False
    return True


def _interrupted_answer(receive: Any, proc: Any) -> tuple[str, Any] | None:
    if not _answered(receive, INTERRUPT_ECHO_S):  # the terminal's Ctrl-C did not reach the child
        with contextlib.suppress(ProcessLookupError):
            os.kill(proc.pid, signal.SIGINT)
        if not _answered(receive, INTERRUPT_GRACE_S):
            return None
    kind, payload = _recv(receive, proc)
    return None if isinstance(payload, _Died) else (kind, payload)


def _die_with_parent(parent: int) -> None:
    """In the child: die when ``parent`` does (the kernel's parent-death signal on Linux, else a
    watcher thread), and at once if it already has."""
    armed = False
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            armed = libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):
            armed = False
    if os.getppid() != parent:  # it died before the signal was armed
        os._exit(1)
    if not armed:
        def watch() -> None:
            while os.getppid() == parent:
                time.sleep(1.0)
            os._exit(1)

        threading.Thread(target=watch, daemon=True).start()


R = TypeVar("R")


def run_bounded(fn: Callable[..., R], time_limit_s: float, killed: Callable[[float, float], R], *args: Any,
                heartbeat: Callable[[float], None] | None = None) -> R:
    """A driver's whole call ``fn(*args)`` under the hard limit of ``time_limit_s``: its answer,
    a :class:`SolverFailure` (or an interrupt) raised, or ``killed(wall_s, hard_limit)`` — the
    driver's "time limit, no plan" row — when the call outlived :func:`hard_limit_s`."""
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
    """Wait in slices of :data:`POLL_S`: a stop signal whose handler raises at the next Python
    call (:mod:`minlp_track.core.signals`) is then raised within a slice, not after a whole wait."""
    t0 = time.perf_counter()
    beat = t0
    while True:
        now = time.perf_counter()
        left = wall_limit_s - (now - t0)
        if left <= 0:
            return "killed", None
        if receive.poll(min(left, POLL_S, max(0.0, beat + HEARTBEAT_S - now))):
            return _recv(receive, proc)
        now = time.perf_counter()
        if now - beat >= HEARTBEAT_S:
            beat = now
            if heartbeat is not None and now - t0 < wall_limit_s:
                heartbeat(now - t0)


class _Died(SolverFailure):
    """The child ended without an answer (a crash inside the solver, or a kill)."""


def _recv(receive: Any, proc: Any) -> tuple[str, Any]:
    try:
        outcome: tuple[str, Any] = receive.recv()
    except EOFError:
        proc.join(1.0)
        return "raised", _Died(_death(proc.exitcode))
    return outcome


def _death(exitcode: int | None) -> str:
    """``"the solver process was killed by signal SIGSEGV (Segmentation fault)"``."""
    if exitcode is not None and exitcode < 0:
        try:
            sig = signal.Signals(-exitcode)
        except ValueError:
            return f"the solver process was killed by signal {-exitcode}"
        return f"the solver process was killed by signal {sig.name} ({signal.strsignal(sig) or sig.name})"
    return f"the solver process ended with exit code {exitcode} and no answer"


def _failure(exc: BaseException, said: str) -> BaseException:
    """What the parent raises for the child's exception ``exc``."""
    if isinstance(exc, SolverFailure):
        return SolverFailure(exc.reason, exc.said or said) if said else exc
    if not isinstance(exc, Exception):  # KeyboardInterrupt, SystemExit: the interrupt itself
        return exc
    text = " ".join(str(exc).split()) or "(no message)"
    failure = SolverFailure(f"{type(exc).__name__}: {text}", said)
    failure.__cause__ = exc
    return failure


def _with_stderr(kind: str, payload: Any, captured: str) -> tuple[str, Any]:
    """The outcome with the child's stderr: quoted in a failure, passed on otherwise."""
    if kind == "raised":
        return kind, _failure(payload, quoted_errors(captured))
    if captured:
        sys.stderr.write(captured)
        sys.stderr.flush()
    return kind, payload


def _tail(err: IO[bytes] | None) -> str:
    if err is None:
        return ""
    err.seek(0, os.SEEK_END)
    err.seek(max(0, err.tell() - STDERR_TAIL_BYTES))
    return err.read().decode("utf-8", "replace")


#: Lines of SCIP's error trail that only pass an error code up the call stack.
_TRAIL = re.compile(r"Error <-?\d+> in function call|cannot call method <SCIPfree>")
#: A source location with its build's folders: ``[/__w/.../src/scip/visual.c:148]``.
_WHERE = re.compile(r"\[(?:[^\]]*/)?([^/\]]+:\d+)\]")


def quoted_errors(text: str, fallback: bool = True) -> str:
    """The first :data:`QUOTE_LINES` error lines of a solver's stderr ``text`` (lines saying
    "error", and a line an error line ends by announcing with ``:``, but not SCIP's bare
    call-stack trail; else, with ``fallback``, its last lines), joined by ``" | "``."""
    lines = [_WHERE.sub(r"[\1]", " ".join(line.split())) for line in text.splitlines() if line.strip()]
    errors = [line for i, line in enumerate(lines)
              if ("error" in line.lower() or (i > 0 and lines[i - 1].endswith(":")
                                              and "error" in lines[i - 1].lower()))
              and not _TRAIL.search(line)]
    errors = list(dict.fromkeys(errors))  # a line repeated once per attempt, quoted once
    chosen = errors[:QUOTE_LINES] if errors else lines[-QUOTE_LINES:] if fallback else []
    quote = " | ".join(chosen)
    return quote if len(quote) <= QUOTE_CHARS else quote[: QUOTE_CHARS - 3] + "..."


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
