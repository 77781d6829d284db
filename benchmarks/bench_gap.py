"""Gap and time against the horizon and the number of UAVs, literal vs tightened formulation.

Run: ``python -m benchmarks.bench_gap [--time-limit S] [--horizons 1,2,3,5] [--uavs 1,2,3]``

Windows: UAV 1's window at step 5 of a closed-loop run of the default scenario (seed 0), or with
``--synthetic`` the window of all first N UAVs at their file starts. For each
window: the heuristic (default settings), the information bound, and SCIP on the literal and on
the tightened model, each warm-started with the heuristic's plan and given the same time limit.
The gap is the heuristic's, to the best certified bound of the row.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from minlp_track import default_scenario
from minlp_track.bounds import information_bound
from minlp_track.exact import relative_gap, solve_scip
from minlp_track.planning import NelderMeadPlanner
from minlp_track.simulation import LoopOptions, synthetic_window, window_at

from .harness import machine


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--horizons", default="1,2,3,5")
    ap.add_argument("--uavs", default="1")
    ap.add_argument("--step", type=int, default=5)
    ap.add_argument("--synthetic", action="store_true",
                    help="windows of all first N UAVs from the file starts (simulation.synthetic_window)")
    args = ap.parse_args()
    sc = default_scenario()
    print(f"## Gap against horizon and UAVs (SCIP time limit {args.time_limit:g} s)\n")
    print(f"machine: {machine()}\n")
    print("| UAVs in run | UAVs in window | H | targets | heuristic | info bound "
          "| SCIP literal: bound (status) | SCIP tightened: bound (status) | best bound "
          "| heuristic gap | SCIP found better |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for n in (int(v) for v in args.uavs.split(",")):
        for h in (int(v) for v in args.horizons.split(",")):
            opts = LoopOptions(horizon_steps=h)
            w = (synthetic_window(sc, n, args.step, opts) if args.synthetic
                 else window_at(sc, n, args.step, 0, options=opts))
            heur = NelderMeadPlanner().plan(w, np.random.default_rng(0))
            ib = information_bound(w).bound
            rows = []
            for tight in (False, True):
                t0 = time.perf_counter()
                r = solve_scip(w, args.time_limit, warm_start=heur.controls if heur.feasible else None,
                               tight=tight)
                rows.append((r, time.perf_counter() - t0))
            best = max([ib] + [r.bound for r, _ in rows if r.bound_certified and r.bound is not None])
            better = any(r.objective is not None and r.objective < heur.objective * (1 - 1e-6)
                         for r, _ in rows)
            cells = [f"{'-' if r.bound is None else f'{r.bound:.4g}'} ({r.termination}, {wall:.0f} s, "
                     f"{r.nodes} nodes)" for r, wall in rows]
            gap = relative_gap(heur.objective, best)
            print(f"| {n} | {w.n_uavs} | {h} | {w.n_targets} | {heur.objective:.4g} | {ib:.4g} "
                  f"| {cells[0]} | {cells[1]} | {best:.4g} | {100 * gap:.1f} % "
                  f"| {'yes' if better else 'no'} |", flush=True)


if __name__ == "__main__":
    main()
