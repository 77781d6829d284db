"""Certified gap and time against the horizon and the number of UAVs in the window.

Run: ``python -m benchmarks.bench_gap [--time-limit S] [--horizons 1,2,3,5] [--uavs 1,2,3]
[--scip] [--long-horizon 5 --long-time-limit 300]``

Windows: with one UAV, UAV 1's window at step 5 of a closed-loop run of the default scenario
(seed 0); with N > 1, the window of all first N UAVs at their file starts
(:func:`minlp_track.simulation.synthetic_window`: UAV 1's picture holds all six targets, so much of
its objective is out of every plan's reach — the "reducible" column is the gap relative to the part
a plan can change, ``(heuristic - bound) / (no-information objective - bound)``).

With ``--sample SEEDS``, the windows are UAV 1's at ``--steps`` of closed-loop runs from random
starts instead (one run per seed and UAV count): real multi-UAV windows, neighbours included
when in contact.

For each window: the heuristic (default settings), the information bound, the branch and bound on
the controls twice — to a 1 % certified gap (its wall time is the time to certify 1 %) and to
0.1 % or the time limit — and, with ``--scip``, SCIP on the literal and on the tightened model,
each warm-started with the heuristic's plan and given the same time limit. The heuristic's gap is
to the best certified bound of the row. ``--long-horizon H`` adds one row for that horizon with
``--long-time-limit`` for one branch and bound run to 1 % (both B&B columns show that run: "what
H = 5 reaches in 300 s").
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from minlp_track import default_scenario
from minlp_track.exact.information_bound import information_bound
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact import MethodResult, relative_gap, solve_scip
from minlp_track.gap import reducible_gap
from minlp_track.objective import no_information_objective
from minlp_track.planning import NelderMeadPlanner
from minlp_track.simulation import LoopOptions, synthetic_window, window_at
from minlp_track.window import Window

from .harness import machine


def _window(n: int, h: int, step: int, seed: int | None = None) -> Window:
    sc = default_scenario()
    opts = LoopOptions(horizon_steps=h)
    if seed is not None:  # UAV 1's window in a run of n UAVs from random starts
        return window_at(sc, n, step, seed, options=opts, random_starts=True)
    return synthetic_window(sc, n, step, opts) if n > 1 else window_at(sc, 1, step, 0, options=opts)


def _bb_cell(r: MethodResult) -> str:
    gap = relative_gap(r.objective, r.bound)
    return (f"{r.termination}, {r.wall_s:.2f} s, {r.nodes} boxes, gap "
            f"{'-' if gap is None else f'{100 * gap:.3g} %'}")


def row(n: int, h: int, step: int, time_limit: float, scip: bool, out: list[str],
        pad: bool = False, fine: bool = True, seed: int | None = None) -> None:
    w = _window(n, h, step, seed)
    heur = NelderMeadPlanner().plan(w, np.random.default_rng(0))
    start = heur.controls if heur.feasible else None
    ib = information_bound(w).bound
    bb1, _ = branch_and_bound(w, time_limit, 1e-2, start)
    bb2, _ = branch_and_bound(w, time_limit, 1e-3, start) if fine else (bb1, None)
    bounds = [ib, bb1.bound or 0.0, bb2.bound or 0.0]
    incumbents = [heur.objective, bb1.objective or np.inf, bb2.objective or np.inf]
    cells = []
    for tight in (False, True) if scip else ():
        t0 = time.perf_counter()
        r = solve_scip(w, time_limit, warm_start=start, tight=tight)
        wall = time.perf_counter() - t0
        if r.bound_certified and r.bound is not None:
            bounds.append(r.bound)
        if r.objective is not None and r.solution != "infeasible":
            incumbents.append(r.objective)
        cells.append(f"{'-' if r.bound is None else f'{r.bound:.5g}'} ({r.termination}, {wall:.0f} s, "
                     f"{r.nodes} nodes)")
    best = max(bounds)
    gap = relative_gap(heur.objective, best)
    reducible = reducible_gap(heur.objective, best, no_information_objective(w))
    better = min(incumbents) < heur.objective * (1 - 1e-9)
    where = "" if seed is None else f"run of {n}, seed {seed}, step {step}: "
    line = (f"| {where}{w.n_uavs} | {h} | {w.n_controls} | {heur.objective:.6g} | {ib:.5g} | {_bb_cell(bb1)} "
            f"| {_bb_cell(bb2)} | " + (" | ".join(cells) + " | " if cells else "")
            + ("- | - | " if pad and not cells else "")
            + f"{best:.6g} | {100 * gap:.3g} % | {100 * reducible:.3g} % | {'yes' if better else 'no'} |")
    out.append(line)
    print(line, flush=True)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--horizons", default="1,2,3,5")
    ap.add_argument("--uavs", default="1,2,3")
    ap.add_argument("--step", type=int, default=5)
    ap.add_argument("--scip", action="store_true", help="also SCIP on the literal and tightened models")
    ap.add_argument("--sample", default=None, metavar="SEEDS",
                    help="instead: UAV 1's windows at steps --steps of runs of each --uavs count from "
                         "random starts, one per seed in SEEDS (e.g. 0,1)")
    ap.add_argument("--steps", default="10,20,30")
    ap.add_argument("--long-horizon", type=int, default=None)
    ap.add_argument("--long-time-limit", type=float, default=300.0)
    args = ap.parse_args()
    print(f"## Certified gap against horizon and UAVs (time limit {args.time_limit:g} s per method)\n")
    print(f"machine: {machine()}\n")
    scip_head = "SCIP literal: bound (status) | SCIP tightened: bound (status) | " if args.scip else ""
    print("| UAVs in window | H | controls | heuristic | info bound | B&B to 1 % | B&B to 0.1 % | "
          + scip_head + "best bound | heuristic gap | of reducible | better plan found |")
    print("|---|---|---|---|---|---|---|" + ("---|---|" if args.scip else "") + "---|---|---|---|")
    out: list[str] = []
    for n in (int(v) for v in args.uavs.split(",")):
        for h in (int(v) for v in args.horizons.split(",")):
            if args.sample is None:
                row(n, h, args.step, args.time_limit, args.scip, out)
                continue
            for seed in (int(v) for v in args.sample.split(",")):
                for step in (int(v) for v in args.steps.split(",")):
                    row(n, h, step, args.time_limit, args.scip, out, seed=seed)
    if args.long_horizon is not None:
        row(1, args.long_horizon, args.step, args.long_time_limit, False, out, pad=args.scip, fine=False)


if __name__ == "__main__":
    main()
