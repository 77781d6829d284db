"""Compiled kernels (numba) of the two hot paths: the window evaluator and the branch and bound's
box bound.

The kernels are the implementation; the modules that define the maths (:mod:`minlp_track.world.geometry`,
:mod:`~minlp_track.world.dynamics`, :mod:`~minlp_track.problem.objective`,
:mod:`~minlp_track.exact.branch_bound`) call them through their public numpy-array functions, and
no numpy path of the same computation is kept beside them.

Compilation happens at a kernel's first call and is cached on disk, in a folder named by a digest
of the kernels' sources (:mod:`minlp_track.kernels._jit`: under ``$NUMBA_CACHE_DIR/minlp-track/``,
or ``~/.cache/minlp-track/`` without it), so only the first process on a machine pays it, and an
edit of any kernel module — or of a helper compiled into another kernel, which numba's own check
misses — starts a fresh cache instead of leaving stale machine code in use. A compilation that
takes more than a second is announced once on stderr, so that a command never seems to hang.
``NUMBA_DISABLE_JIT=1`` runs the kernels as plain Python (slow; for debugging).
"""

from __future__ import annotations

import sys
import threading
import time
from typing import Any

from numba.core import event

NOTICE_AFTER_S = 1.0


class CompileNotice(event.Listener):  # type: ignore[misc]
    """Says on stderr, once per process, that kernels are being compiled when a compilation
    (nested compilations counted as one) has taken longer than :data:`NOTICE_AFTER_S`."""

    def __init__(self, stream: Any = None, after_s: float = NOTICE_AFTER_S) -> None:
        self.stream = stream
        self.after_s = after_s
        self.depth = 0
        self.started = 0.0
        self.announced = False
        self.timer: threading.Timer | None = None
        self.lock = threading.Lock()

    def _announce(self) -> None:
        with self.lock:
            if self.announced or self.depth == 0:
                return
            self.announced = True
        print("minlp-track: compiling the numeric kernels (the first run on this machine only; "
              "they are cached on disk afterwards) ...", file=self.stream or sys.stderr, flush=True)

    def on_start(self, event_: Any) -> None:
        with self.lock:
            self.depth += 1
            if self.depth > 1 or self.announced:
                return
            self.started = time.perf_counter()
            self.timer = threading.Timer(self.after_s, self._announce)
            self.timer.daemon = True
            self.timer.start()

    def on_end(self, event_: Any) -> None:
        with self.lock:
            self.depth = max(0, self.depth - 1)
            if self.depth == 0 and self.timer is not None:
                self.timer.cancel()
                self.timer = None


NOTICE = CompileNotice()
event.register("numba:compile", NOTICE)
