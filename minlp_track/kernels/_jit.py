"""The one way this package compiles a kernel: numba's ``njit``, cached on disk.

``cache=True`` writes the machine code to disk, so only the first process on a machine pays for
compilation; ``error_model="numpy"`` makes a division by zero give inf/nan as numpy does instead of
raising; ``nogil`` lets threaded callers (Dask's threaded scheduler) run kernels in parallel.

Where the cache lives: numba checks a cached kernel only against its own source file, not against
the files of the helpers compiled into it (``box`` builds on ``tangent``, ``kalman``,
``geometry``; the constants of :mod:`minlp_track.core.constants` are frozen into the code), so an
edit of a helper's module left kernels compiled from the old helper in use. The kernels are
therefore cached in a folder named by a digest of every source they are compiled from
(:data:`KERNEL_SOURCES`): ``$NUMBA_CACHE_DIR/minlp-track/<digest>``, or under
``$XDG_CACHE_HOME`` (default ``~/.cache``) without ``NUMBA_CACHE_DIR``. Any edit of those files
starts a fresh cache, and a cache is never shared by two versions of the code. (Where that folder
cannot be written, numba falls back to its own locations, beside the package or its per-user
cache.)
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, TypeVar, cast

import numba
import numpy as np

F = TypeVar("F", bound=Callable[..., Any])

_PACKAGE = Path(__file__).resolve().parent.parent
#: The sources compiled into the kernels: every module of this folder and the constants they read.
KERNEL_SOURCES = (*sorted(Path(__file__).resolve().parent.glob("*.py")), _PACKAGE / "core" / "constants.py")


def sources_digest(paths: tuple[Path, ...] = KERNEL_SOURCES) -> str:
    """A digest of the kernels' sources (their names and bytes) and of numba's and numpy's versions."""
    h = hashlib.sha256(f"numba {numba.__version__} numpy {np.__version__}".encode())
    for path in paths:
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def cache_dir() -> Path:
    """The folder the kernels are cached in (module docstring)."""
    base = os.environ.get("NUMBA_CACHE_DIR") or os.environ.get("XDG_CACHE_HOME") \
        or str(Path.home() / ".cache")
    return Path(base) / "minlp-track" / sources_digest()


_CACHE_DIR = str(cache_dir())


@contextmanager
def _our_cache() -> Iterator[None]:
    """numba's cache folder set to :func:`cache_dir` while a kernel is declared (numba picks a
    function's cache location when it is decorated), and restored after: other numba users in the
    process keep theirs."""
    config: Any = numba.config  # (numba's config module sets its attributes at run time)
    before = config.CACHE_DIR
    config.CACHE_DIR = _CACHE_DIR
    try:
        yield
    finally:
        config.CACHE_DIR = before


def jit(fn: F) -> F:
    """Compile ``fn`` with numba (lazily, at its first call; cached on disk)."""
    with _our_cache():
        return cast(F, numba.njit(cache=True, nogil=True, error_model="numpy")(fn))


def inline(fn: F) -> F:
    """A helper of the kernels: compiled once as its own function, which LLVM inlines into its
    callers where that pays. (Numba's own ``inline="always"`` copies the helper's IR into every
    caller before compiling: with helpers nested four deep that multiplied the first
    compilation's time several times over, for no measurable speed.)"""
    with _our_cache():
        return cast(F, numba.njit(cache=True, nogil=True, error_model="numpy")(fn))


def entry_point(kernel: Callable[..., Any], *args: Any) -> Callable[..., Any]:
    """The compiled entry of ``kernel`` for the types of ``args`` (compiled, or loaded from the
    cache, now). Calling it skips numba's per-call type dispatch, which costs several µs for a
    named tuple of arrays — as much as evaluating a plan. Only for arguments of exactly these
    types (same dtypes, dimensions, layout and writeability). Remembered per kernel and
    :func:`_fingerprint` of the arguments, so that a new window of the same kind costs a lookup.
    Under ``NUMBA_DISABLE_JIT`` the kernel itself."""
    compile_ = getattr(kernel, "compile", None)
    if compile_ is None:
        return kernel
    key = (kernel, _fingerprint(args))
    found = _ENTRIES.get(key)
    if found is None:
        found = _ENTRIES[key] = cast(Callable[..., Any], compile_(tuple(numba.typeof(a) for a in args)))
    return found


_ENTRIES: dict[tuple[Any, Any], Callable[..., Any]] = {}


def _fingerprint(value: Any) -> Any:
    """What numba's type of ``value`` depends on, cheaply: for an array its dtype, dimensions,
    layout and writeability; for a tuple its class and its items'; for a scalar its class."""
    if isinstance(value, np.ndarray):
        f = value.flags
        return (value.dtype.str, value.ndim, f.c_contiguous, f.f_contiguous, f.writeable, f.aligned)
    if isinstance(value, tuple):
        return (type(value), tuple(_fingerprint(v) for v in value))
    return type(value)
