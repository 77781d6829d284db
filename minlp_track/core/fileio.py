"""Writing files so that nothing half-written is ever left on disk, and so that a fault says
which file it hit.

Every output of the toolkit goes through :func:`atomic_path` (one file) or :func:`move_into` (a
file staged in a folder inside the output's folder, e.g. an exported instance's companion files).
Their rules:

- an ``OSError`` of the disk (full: ``ENOSPC``, read-only: ``EROFS``, refused: ``EACCES``, ...)
  while the temporary file is made, written or moved into place is raised as an
  :class:`OutputError` whose one-line message names the output and the reason; the old file, if
  any, is left as it was;
- an output that is a symbolic link is written *through* the link: the file it points to is
  replaced (atomically, by a temporary file beside it), the link stays a link;
- an existing output that is not a regular file (a FIFO, a socket, a device) is refused: a FIFO
  would block a reader forever, and replacing a device is never what was meant.

:func:`output_lock` keeps two processes from writing one output at once.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import stat
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import ParamSpec, TypeVar

P = ParamSpec("P")
R = TypeVar("R")


class OutputError(OSError):
    """An output could not be written (or is refused): the message, one line, names the file.

    Attributes
    ----------
    path:
        The output as it was given.
    """

    def __init__(self, path: str | Path, reason: str, cause: OSError | None = None) -> None:
        super().__init__(f"{path}: {reason}")
        self.message = f"{path}: {reason}"
        self.path = Path(path)
        self.filename = str(path)
        if cause is not None:  # the disk's own errno and words, for callers that word it their way
            self.errno, self.strerror = cause.errno, cause.strerror or str(cause)

    def __str__(self) -> str:
        return self.message


class OutputBusyError(OutputError):
    """Another process holds the output's lock (:func:`output_lock`)."""


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc) or type(exc).__name__


def _write_error(path: str | Path, exc: OSError) -> OutputError:
    if isinstance(exc, OutputError):
        return exc
    return OutputError(path, f"cannot write it ({_reason(exc)})", exc)


def file_kind(path: str | Path) -> str | None:
    """What ``path`` is, following links: ``None`` if nothing, else ``"a regular file"``,
    ``"a directory"``, ``"a FIFO"``, ``"a socket"``, ``"a character device"``,
    ``"a block device"``, ``"a loop of symbolic links"`` (or ``"a special file"``). Other
    errors of ``stat`` (a name too long, a folder that cannot be searched) are raised."""
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            return "a loop of symbolic links"
        raise
    for test, kind in ((stat.S_ISREG, "a regular file"), (stat.S_ISDIR, "a directory"),
                       (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device")):
        if test(mode):
            return kind
    return "a special file"


def output_target(path: str | Path) -> Path:
    """The file an output at ``path`` really replaces: ``path`` with every symbolic link resolved
    (written through, not replaced). Raises an :class:`OutputError` if it exists and is not a
    regular file."""
    target = Path(os.path.realpath(path))
    kind = file_kind(target)
    if kind not in (None, "a regular file"):
        raise OutputError(path, f"is {kind}, not a regular file: refusing to write it")
    return target


def check_outputs(folder: str | Path, names: Iterable[str]) -> None:
    """Raise an :class:`OutputError` if some ``folder/NAME`` of ``names`` exists and is not a
    regular file (a folder named like a figure, a FIFO named like a table): a writer about to
    produce them calls this before its work, not at its end."""
    for name in names:
        path = Path(folder) / name
        kind = file_kind(path)
        if kind not in (None, "a regular file"):
            raise OutputError(path, f"is {kind}, where an output of that name is to be written "
                                    "(move it away or choose another folder)")


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it replaces ``path``, on error it is removed.

    The temporary name keeps the final suffix, so writers that choose a format by suffix
    (matplotlib's ``savefig``) behave as for the real name. A symbolic link is written through
    (the file it names is replaced; an existing file keeps its permissions); a disk fault is an
    :class:`OutputError` naming ``path`` (module docstring).
    """
    target = output_target(path)
    if not target.parent.is_dir():
        raise OutputError(path, f"cannot write it (directory {target.parent} does not exist)")
    try:
        fd, tmp = tempfile.mkstemp(prefix=_temporary_prefix(target), suffix=target.suffix, dir=target.parent)
        os.close(fd)
        os.chmod(tmp, _mode_for(target))  # mkstemp makes 0600; the result should look like open()'s
    except OSError as exc:
        raise _write_error(path, exc) from None
    tmp_path = Path(tmp)
    try:
        try:
            yield tmp_path
        except OSError as exc:  # the writer's: a full disk, a quota, an I/O error
            raise _write_error(path, exc) from None
        try:
            os.replace(tmp_path, target)
        except OSError as exc:
            raise _write_error(path, exc) from None
    finally:
        with contextlib.suppress(OSError):
            tmp_path.unlink()


def _mode_for(target: Path) -> int:
    """The permissions of a new ``target``: an existing file's own, else open()'s (0666 & ~umask)."""
    with contextlib.suppress(OSError):
        return stat.S_IMODE(os.stat(target).st_mode)
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def move_into(f: Path, dest: Path) -> None:
    """Move ``f`` onto ``dest`` atomically; through a link that leaves the folder, by a copy
    beside the file it names (a rename cannot cross file systems), after which ``f`` is removed."""
    import shutil

    real = output_target(dest)
    if real.parent == Path(os.path.realpath(f.parent.parent)):
        try:
            os.replace(f, real)
        except OSError as exc:
            raise _write_error(dest, exc) from None
        return
    with atomic_path(real) as tmp:
        shutil.copyfile(f, tmp)
    f.unlink()  # moved: the staged copy goes


LOCK_ATTEMPTS = 20


def lock_file(path: str | Path) -> Path:
    """The lock file of an output (file or folder): ``.NAME.lock`` beside it, links resolved,
    so that two names of one file share one lock."""
    target = Path(os.path.realpath(path))
    return target.parent / f".{target.name}.lock"


#: The output locks this process holds: lock file -> how many ``with output_lock`` hold it.
_HELD: dict[Path, int] = {}


@contextlib.contextmanager
def output_lock(path: str | Path) -> Iterator[Path]:
    """Hold the lock of the output ``path`` (an exclusive ``flock`` on :func:`lock_file`) for the
    ``with`` block; an :class:`OutputBusyError` naming ``path`` and the holder's process id if
    another process holds it (never waits). The lock file is removed on release. Within one
    process the lock nests (the command line takes it, then the sweep it runs).

    Removing it is safe: a process that opened the old file before the removal finds, once it
    holds the lock, that the name no longer leads to the file it locked, and starts again.
    """
    lock = lock_file(path)
    if lock in _HELD:
        _HELD[lock] += 1
        try:
            yield lock
        finally:
            _HELD[lock] -= 1
        return
    fd = _acquire(lock, path)
    _HELD[lock] = 1
    try:
        yield lock
    finally:
        del _HELD[lock]
        with contextlib.suppress(OSError):
            os.unlink(lock)
        os.close(fd)


def holding_output_lock(argument: str) -> Callable[[Callable[P, R]], Callable[P, R]]:
    """Decorate a function writing the output named by its parameter ``argument`` so that it
    holds :func:`output_lock` on it while it runs (a second process is refused, in one line)."""
    import functools
    import inspect

    def decorate(func: Callable[P, R]) -> Callable[P, R]:
        signature = inspect.signature(func)

        @functools.wraps(func)
        def run(*args: P.args, **kwargs: P.kwargs) -> R:
            with output_lock(signature.bind(*args, **kwargs).arguments[argument]):
                return func(*args, **kwargs)

        return run

    return decorate


def _acquire(lock: Path, path: str | Path) -> int:
    import fcntl

    for _ in range(LOCK_ATTEMPTS):
        try:
            fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise OutputError(path, f"cannot make its lock file {lock} ({_reason(exc)})", exc) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _holder(fd)
            os.close(fd)
            if isinstance(exc, BlockingIOError):
                raise OutputBusyError(path, f"another process{holder} is writing it (it holds {lock}); "
                                            "wait for it to finish or choose another output") from None
            raise OutputError(path, f"cannot lock {lock} ({_reason(exc)})", exc) from None
        if _same_file(fd, lock):
            os.ftruncate(fd, 0)
            os.write(fd, f"{os.getpid()}\n".encode())
            return fd
        os.close(fd)  # the holder removed it between our open and our lock: the name is free again
    raise OutputBusyError(path, f"its lock file {lock} keeps changing: another process is writing it")


def _holder(fd: int) -> str:
    """`` (pid N)`` from a lock file's text, else nothing."""
    with contextlib.suppress(OSError, ValueError):
        pid = int(os.pread(fd, 32, 0).decode().strip())
        return f" (pid {pid})"
    return ""


def _same_file(fd: int, lock: Path) -> bool:
    try:
        a, b = os.fstat(fd), os.stat(lock)
    except OSError:
        return False
    return (a.st_dev, a.st_ino) == (b.st_dev, b.st_ino)


def _temporary_prefix(target: Path) -> str:
    """How :func:`atomic_path`'s temporary files beside ``target`` begin (``mkstemp`` adds 8
    random characters and the suffix)."""
    return f".{target.name}."


def stale_temporaries(path: str | Path) -> list[Path]:
    """The temporary files :func:`atomic_path` leaves beside ``path`` when its process is killed
    mid-write (``.<name>.<8 random characters><suffix>``, beside the file a link names)."""
    target = Path(os.path.realpath(path))
    folder = target.parent
    if not folder.is_dir():
        return []
    pattern = re.compile(re.escape(_temporary_prefix(target)) + r"[A-Za-z0-9_]{8}" + re.escape(target.suffix)
                         + "$")
    return sorted(p for p in folder.iterdir() if p.is_file() and pattern.match(p.name))


def remove_stale_temporaries(path: str | Path) -> list[Path]:
    """Remove :func:`stale_temporaries` of ``path`` (call it before a job that owns ``path``
    starts writing it); returns what was removed."""
    removed = []
    for p in stale_temporaries(path):
        with contextlib.suppress(FileNotFoundError):
            p.unlink()
            removed.append(p)
    return removed
