"""The one way this package compiles a kernel: numba's ``njit``, cached on disk.

``cache=True`` writes the machine code beside the module (or, where that directory is not
writable, in numba's per-user cache), so only the first process on a machine pays for
compilation; ``error_model="numpy"`` makes a division by zero give inf/nan as numpy does instead of
raising; ``nogil`` lets threaded callers (Dask's threaded scheduler) run kernels in parallel.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

import numba

F = TypeVar("F", bound=Callable[..., Any])


def jit(fn: F) -> F:
    """Compile ``fn`` with numba (lazily, at its first call; cached on disk)."""
    return numba.njit(cache=True, nogil=True, error_model="numpy")(fn)  # type: ignore[no-any-return]


def inline(fn: F) -> F:
    """Like :func:`jit`, for small helpers that are inlined into the kernels calling them."""
    return numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")(fn)  # type: ignore[no-any-return]
