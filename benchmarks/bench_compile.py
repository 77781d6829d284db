"""What compiling the kernels costs a user: a command's wall time in the first process on a
machine (empty kernel cache) and once the cache is filled.

Run: ``python -m benchmarks.bench_compile [--repeats N]``

Each command runs as a fresh subprocess with ``NUMBA_CACHE_DIR`` pointing at a new temporary
directory: the first run compiles every kernel it reaches and writes the cache, the later runs
load it. The commands: importing the package and evaluating one plan; one heuristic plan and a
node-limited branch and bound; ``minlp-track gap --horizon 1``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence

from .harness import machine

EVALUATE = ("import numpy as np; from minlp_track import default_scenario; "
            "from minlp_track.examples import synthetic_window; "
            "from minlp_track.problem.objective import evaluate; "
            "w = synthetic_window(default_scenario(), 1, 10); lo, hi = w.control_bounds(); "
            "evaluate(w, (lo + hi) / 2)")
PLAN_AND_BOUND = ("import numpy as np; from minlp_track import default_scenario; "
                  "from minlp_track.examples import synthetic_window; "
                  "from minlp_track.planning.nelder_mead import NelderMeadPlanner; "
                  "from minlp_track.exact.branch_bound import branch_and_bound; "
                  "w = synthetic_window(default_scenario(), 1, 10); "
                  "p = NelderMeadPlanner().plan(w, np.random.default_rng(0)); "
                  "branch_and_bound(w, 60, 0.0, p.controls, max_nodes=200)")
COMMANDS = {
    "import, evaluate one plan": [sys.executable, "-c", EVALUATE],
    "one heuristic plan, 200-box branch and bound": [sys.executable, "-c", PLAN_AND_BOUND],
    "minlp-track gap --horizon 1": [sys.executable, "-m", "minlp_track.cli", "gap", "--horizon", "1"],
}


def timed(cmd: list[str], cache: str) -> tuple[float, str]:
    env = {**os.environ, "NUMBA_CACHE_DIR": cache}
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    wall = time.perf_counter() - t0
    if done.returncode:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{done.stderr[-2000:]}")
    return wall, done.stderr


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_compile")
    ap.add_argument("--repeats", type=int, default=3, help="runs with the cache filled")
    args = ap.parse_args(argv)
    print(f"## Compilation cost: first process on a machine against cached\n\nmachine: {machine()}\n")
    print("| command | first process (compiles) | cached: median | compiling | notice on stderr |")
    print("|---|---|---|---|---|")
    for label, cmd in COMMANDS.items():
        with tempfile.TemporaryDirectory(prefix="numba-cache-") as cache:
            first, err = timed(cmd, cache)
            cached = statistics.median(timed(cmd, cache)[0] for _ in range(args.repeats))
        notice = "yes" if "compiling the numeric kernels" in err else "no"
        print(f"| `{label}` | {first:.1f} s | {cached:.2f} s | {first - cached:.1f} s | {notice} |",
              flush=True)


if __name__ == "__main__":
    main()
