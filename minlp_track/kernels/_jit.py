"""The one way this package compiles a kernel: numba's ``njit``, cached on disk.

``cache=True`` writes the machine code beside the module (or, where that directory is not
writable, in numba's per-user cache), so only the first process on a machine pays for
compilation; ``error_model="numpy"`` makes a division by zero give inf/nan as numpy does instead of
raising; ``nogil`` lets threaded callers (Dask's threaded scheduler) run kernels in parallel.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, cast

import numba
import numpy as np

F = TypeVar("F", bound=Callable[..., Any])


def jit(fn: F) -> F:
    """Compile ``fn`` with numba (lazily, at its first call; cached on disk)."""
    return cast(F, numba.njit(cache=True, nogil=True, error_model="numpy")(fn))


def inline(fn: F) -> F:
    """A helper of the kernels: compiled once as its own function, which LLVM inlines into its
    callers where that pays. (Numba's own ``inline="always"`` copies the helper's IR into every
    caller before compiling: with helpers nested four deep that multiplied the first
    compilation's time several times over, for no measurable speed.)"""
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
