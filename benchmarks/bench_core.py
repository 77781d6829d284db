"""The compiled core's targets (issue 11), measured on this tree and, with ``--against DIR``, on
another checkout of the package in the same run (a subprocess importing it from DIR).

Run: ``python -m benchmarks.bench_core [--repeats N] [--nodes N] [--against DIR]``

Measured, medians over ``--repeats``:

- one-plan evaluation of the default window (1 UAV, H = 5, 6 targets, 8 buildings):
  ``objective.evaluate`` (objective and every violation) and ``objective.objective_values``;
- the planner with the default settings (8 starts, 1,200 evaluations), windows of 1 and 5 UAVs;
- the branch and bound's boxes per second on the default H = 5 window (UAV 1's window at step 5 of
  the default closed loop, warm-started with the heuristic's plan, ``gap_tol = 0``, ``--nodes``
  boxes), and the bound it reaches (equal on both trees when the box bound is unchanged).

To compare with the numpy implementation: ``git worktree add /tmp/numpy-core 4179522`` and
``python -m benchmarks.bench_core --against /tmp/numpy-core``.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any


def _median_us(fn: Callable[[], object], repeats: int, inner: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            fn()
        times.append((time.perf_counter() - t0) / inner)
    return 1e6 * statistics.median(times)


def measure(repeats: int, nodes: int) -> dict[str, Any]:
    """The numbers of the module docstring for the package importable here."""
    import numpy as np

    from minlp_track import default_scenario
    from minlp_track.exact.branch_bound import branch_and_bound
    from minlp_track.examples import synthetic_window
    from minlp_track.loop.simulation import LoopOptions, window_at
    from minlp_track.planning.nelder_mead import NelderMeadPlanner
    from minlp_track.problem.objective import evaluate, objective_values

    sc = default_scenario()
    w = synthetic_window(sc, 1, step=10)
    lo, hi = w.control_bounds()
    plan = np.random.default_rng(0).uniform(lo, hi)
    out: dict[str, Any] = {
        "evaluate, one plan (us)": _median_us(lambda: evaluate(w, plan), repeats, 200),
        "objective_values, one plan (us)": _median_us(lambda: objective_values(w, plan), repeats, 200),
    }
    planner = NelderMeadPlanner()
    for n in (1, 5):
        wn = synthetic_window(sc, n, step=10)
        planner.plan(wn, np.random.default_rng(99))
        times = []
        for seed in range(repeats):
            t0 = time.perf_counter()
            planner.plan(wn, np.random.default_rng(seed))
            times.append(time.perf_counter() - t0)
        out[f"planner, {n}-UAV window (ms)"] = 1e3 * statistics.median(times)
    w5 = window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=5))
    warm = planner.plan(w5, np.random.default_rng(0)).controls
    # the same search in both trees: the first bound alone, no local search (issue 12 added both
    # later; a tree without them takes no such options)
    same = {k: False for k in ("tangent", "local_search")
            if k in inspect.signature(branch_and_bound).parameters}
    branch_and_bound(w5, 1e9, 0.0, warm, max_nodes=200, **same)
    rates, bound = [], None
    for _ in range(max(1, repeats // 2)):
        t0 = time.perf_counter()
        res, _ = branch_and_bound(w5, 1e9, 0.0, warm, max_nodes=nodes, **same)
        rates.append(res.nodes / (time.perf_counter() - t0))
        bound = res.bound
    out[f"branch and bound, default H = 5 window (boxes/s, {nodes} boxes)"] = statistics.median(rates)
    out["branch and bound: bound reached"] = bound
    return out


def _measure_elsewhere(tree: Path, repeats: int, nodes: int) -> dict[str, Any]:
    # this file's measure(), run with the other tree first on the path (its own benchmarks
    # package may not have this module, so the file is loaded by path)
    code = ("import importlib.util, json, sys; sys.path.insert(0, sys.argv[1]); "
            "spec = importlib.util.spec_from_file_location('bench_core_probe', sys.argv[2]); "
            "mod = importlib.util.module_from_spec(spec); spec.loader.exec_module(mod); "
            "print(json.dumps(mod.measure(int(sys.argv[3]), int(sys.argv[4]))))")
    env = {**os.environ, "PYTHONPATH": ""}
    done = subprocess.run([sys.executable, "-c", code, str(tree), str(Path(__file__).resolve()),
                           str(repeats), str(nodes)], capture_output=True, text=True, check=False, env=env)
    if done.returncode:
        raise SystemExit(f"measuring {tree} failed:\n{done.stderr[-2000:]}")
    return dict(json.loads(done.stdout.strip().splitlines()[-1]))


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_core")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--nodes", type=int, default=20_000, help="boxes per branch and bound run")
    ap.add_argument("--against", type=Path, default=None, metavar="DIR",
                    help="another checkout of the package, measured in a subprocess")
    args = ap.parse_args(argv)
    from .harness import machine

    print(f"## The compiled core's targets\n\nmachine: {machine()}\n")
    ours = measure(args.repeats, args.nodes)
    other = None if args.against is None else _measure_elsewhere(args.against, args.repeats, args.nodes)
    if other is None:
        print("| measure | this tree |\n|---|---|")
        for k, v in ours.items():
            print(f"| {k} | {v:.4g} |")
        return ours
    print(f"| measure | this tree | {args.against} | ratio |\n|---|---|---|---|")
    for k, v in ours.items():
        o = other.get(k)
        if k.startswith("branch and bound: bound"):
            rel = abs(v - o) / abs(o) if o else float("nan")
            print(f"| {k} | {v:.12g} | {o:.12g} | differs by {rel:.1e} relative |")
        elif "boxes/s" in k:
            print(f"| {k} | {v:,.0f} | {o:,.0f} | {v / o:.1f}× |")
        else:
            print(f"| {k} | {v:.3g} | {o:.3g} | {o / v:.1f}× faster |")
    return ours


if __name__ == "__main__":
    main()
