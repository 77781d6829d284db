"""Every signal that asks the toolkit to stop is Ctrl-C, raised only where it is safe.

SIGINT, SIGTERM and SIGHUP all raise :class:`StopSignal` (a :class:`KeyboardInterrupt`), so that
every command's Ctrl-C path runs for each of them: tables printed, JSON written, finished windows
and runs saved; :func:`exit_status` is then the shell's convention, 128 + the signal's number
(130 for Ctrl-C, 143 for SIGTERM, 129 for SIGHUP). A signal the process was started ignoring
(``nohup``'s SIGHUP, SIGINT of a background job of a script) stays ignored.

Where it is raised
------------------
Python runs a signal's handler between two bytecodes of whatever Python code runs at the time,
including Python code called back by C code that drops an exception raised in it:

- compiled (numba) code: boxing an array that a kernel returns calls
  ``numba.core.serialize._numba_unpickle``; an exception raised there is lost by the compiled
  caller, which returns its result with the exception still set: ``SystemError:
  CPUDispatcher(box_bounds) returned a result with an exception set`` instead of the interrupt
  (9 of 10 Ctrl-C of ``gap --horizon 5 --gap-tol 0`` before this module);
- finalizers (``__del__``, run whenever an object dies): Python prints "Exception ignored" and
  goes on as if there had been no signal.

And it is nearly always there: a signal that arrives while a kernel runs is handled at the first
bytecode after it, which is the call-back boxing the kernel's result (so sending the signal again
a moment later meets the next kernel's call-back). So in a call-back the handler only sets a
profile function (:func:`sys.setprofile`), called at the next function call or return, which
raises the interrupt at the first of them outside the call-back (microseconds later, in the
caller's own code) and removes itself. (Under a profiler, whose profile function it would
replace, it raises at once.) A block under :func:`deferred` (recording a window, writing a file)
is not cut short either: the interrupt is raised when the block ends.

:func:`interrupt_in_chain` recognises the ``SystemError`` of a KeyboardInterrupt raised inside
such a call-back where this module's handler was not installed (the library used from a script
with Python's own SIGINT handler), so that the loops that record failures stop instead.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any

#: The signals that stop a command as Ctrl-C does (SIGHUP where the system has it).
STOP_SIGNALS: tuple[signal.Signals, ...] = tuple(
    s for s in (signal.SIGINT, getattr(signal, "SIGTERM", None), getattr(signal, "SIGHUP", None))
    if s is not None)
#: Modules whose Python functions compiled code calls back (an exception raised in them is lost).
CALLBACK_MODULES = ("numba.core.serialize",)
#: Functions that Python calls where an exception raised in them is printed and dropped.
FINALIZERS = frozenset({"__del__"})


class StopSignal(KeyboardInterrupt):
    """A stop signal (SIGINT, SIGTERM or SIGHUP), raised as Ctrl-C is; ``signum`` says which."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = int(signum)

    def __str__(self) -> str:
        return signal_name(self.signum)


def signal_name(signum: int) -> str:
    """``SIGTERM`` for 15, and so on."""
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"


class _State:
    """The handler's state (one per process; forked children inherit a copy)."""

    def __init__(self) -> None:
        self.received: int | None = None  # the first stop signal received
        self.shield = 0  # depth of deferred() blocks
        self.pending: int | None = None  # a signal that arrived under deferred()
        self.waiting: int | None = None  # a signal that met a call-back, raised once out of it


_STATE = _State()


def received() -> int | None:
    """The number of the first stop signal this process received under :func:`stop_signals`."""
    return _STATE.received


def exit_status(default: int = 130) -> int:
    """The exit status of a command that stopped on a signal: 128 + its number; ``default``
    when it stopped on a KeyboardInterrupt that no signal raised (a test, a library call)."""
    return default if _STATE.received is None else 128 + _STATE.received


def _in_callback(frame: FrameType | None) -> bool:
    """Whether ``frame`` (or a frame that called it) is Python code called back by C code that
    drops an exception raised in it: compiled code's call-backs, and finalizers (``__del__``:
    Python prints "Exception ignored in ..." and goes on as if there had been no signal)."""
    files = {getattr(sys.modules.get(m), "__file__", None) for m in CALLBACK_MODULES} - {None}
    while frame is not None:
        if frame.f_code.co_filename in files or frame.f_code.co_name in FINALIZERS:
            return True
        frame = frame.f_back
    return False


def _handler(signum: int, frame: FrameType | None) -> None:
    if _STATE.received is None:
        _STATE.received = signum
    if _STATE.shield:
        _STATE.pending = _STATE.pending or signum
        return
    if _in_callback(frame) and sys.getprofile() in (None, _raise_out_of_callback):
        _STATE.waiting = signum  # raised at the next call or return outside it (module docstring)
        sys.setprofile(_raise_out_of_callback)
        return
    raise StopSignal(signum)


def _raise_out_of_callback(frame: FrameType, event: str, arg: Any) -> None:
    """The profile function set by the handler: raises the waiting interrupt at the first
    function call or return outside compiled code's call-backs (or leaves it to :func:`deferred`)."""
    if _in_callback(frame):
        return
    sys.setprofile(None)
    signum, _STATE.waiting = _STATE.waiting, None
    if signum is None:
        return
    if _STATE.shield:
        _STATE.pending = _STATE.pending or signum
        return
    raise StopSignal(signum)


@contextlib.contextmanager
def stop_signals() -> Iterator[None]:
    """Within the block, SIGINT, SIGTERM and SIGHUP raise :class:`StopSignal` at a safe point
    (module docstring); the handlers before it are restored afterwards. Signals the process
    ignores stay ignored; outside the main thread (where Python runs no handler) it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    saved: dict[int, Any] = {}
    _STATE.received = _STATE.pending = None  # a new command (tests call the command line in turn)
    try:
        for stop in STOP_SIGNALS:
            before = signal.getsignal(stop)
            if before is not signal.SIG_IGN:
                saved[stop] = before
                signal.signal(stop, _handler)
        yield
    finally:
        if sys.getprofile() is _raise_out_of_callback:
            sys.setprofile(None)
        for signum, before in saved.items():
            signal.signal(signum, before if before is not None else signal.SIG_DFL)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """A block that a stop signal does not cut short (writing a file whose loss would lose
    finished work): a signal that arrives within it is raised when it ends."""
    _STATE.shield += 1
    try:
        yield
    finally:
        _STATE.shield -= 1
    if not _STATE.shield and _STATE.pending is not None:
        signum, _STATE.pending = _STATE.pending, None
        raise StopSignal(signum)


def interrupt_in_chain(exc: BaseException) -> bool:
    """Whether ``exc`` is, or was raised while handling or because of, a KeyboardInterrupt (the
    ``SystemError`` compiled code turns an interrupt into when Python's own handler raised it in a
    call-back: module docstring)."""
    seen: set[int] = set()
    at: BaseException | None = exc
    while at is not None and id(at) not in seen:
        if isinstance(at, KeyboardInterrupt):
            return True
        seen.add(id(at))
        at = at.__cause__ or at.__context__
    return False

