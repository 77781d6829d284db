"""The polish planner against the heuristic alone, and the native CasADi route against the .nl one.

Run: ``python -m benchmarks.bench_polish [--rules discrete,kalman-bucy] [--seeds 0] [--steps 10,20,30]
[--uavs 2,3] [--sets readme,files,runs] [--nl]``

Windows: the main job's (UAV 1 at step 5 of the default scenario's seed-0 run, H = 5: its optimum
0.0999152 is certified by the branch and bound); all first 2 and 3 UAVs at their file starts
(H = 3 and 5, :func:`minlp_track.examples.synthetic_window`); and the windows the loop really
flies, UAV 1's at ``--steps`` of runs of ``--uavs`` UAVs from random starts (one run per seed) —
each under every rule of ``--rules`` (the continuous one with 4 sub-intervals per step).

Per window: the heuristic (8 starts, 1,200 evaluations) and its time; the polish of its plan
(:func:`minlp_track.exact.solvers.casadi_native.polish`, 3 rounds, 200 Ipopt iterations each) and its
time; the improvement (heuristic − polished) / heuristic, every objective the evaluator's. A
summary line gives the medians. With ``--nl`` a second table puts the polish beside the .nl
route's Ipopt (continuous relaxation of the MINLP, its controls re-evaluated) and Bonmin
(:func:`minlp_track.exact.solvers.casadi_local.solve_casadi`, 30 s each) on one- and two-step windows.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from minlp_track import default_scenario
from minlp_track.exact.solvers.casadi_local import solve_casadi
from minlp_track.exact.solvers.casadi_native import polish
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.window import Window

from .harness import machine


def windows(uavs: Sequence[int], steps: Sequence[int], seeds: Sequence[int],
            sets: Sequence[str] = ("readme", "files", "runs")) -> list[tuple[str, Window]]:
    sc = default_scenario()
    out = []
    if "readme" in sets:
        w = window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=5))
        out.append(("main job: U1 step 5, 1 UAV, H 5", w))
    for n in (2, 3) if "files" in sets else ():
        for h in (3, 5):
            w = synthetic_window(sc, n, 5, LoopOptions(horizon_steps=h))
            out.append((f"file starts, {n} UAVs, H {h}", w))
    for n in uavs if "runs" in sets else ():
        for seed in seeds:
            for step in steps:
                w = window_at(sc, n, step, seed, options=LoopOptions(horizon_steps=5), random_starts=True)
                out.append((f"run of {n}, seed {seed}, step {step} ({w.n_uavs} in window)", w))
    return out


def polish_table(cases: list[tuple[str, Window]], rules: Sequence[str]) -> None:
    print("| window | rule | heuristic | time | polished | time | improvement | Ipopt iterations | "
          "plan from |")
    print("|---|---|---|---|---|---|---|---|---|")
    gains: list[float] = []
    ratios: list[float] = []
    for name, base in cases:
        for rule in rules:
            w = replace(base, integration=rule, integration_subintervals=4)
            t0 = time.perf_counter()
            first = NelderMeadPlanner().plan(w, np.random.default_rng(0))
            t_h = time.perf_counter() - t0
            if not first.feasible:
                print(f"| {name} | {rule} | infeasible | {t_h:.2f} s | - | - | - | - | - |")
                continue
            r = polish(w, first.controls)
            gain = (first.objective - r.objective) / first.objective
            gains.append(gain)
            ratios.append(r.wall_s / t_h)
            print(f"| {name} | {rule} | {first.objective:.6g} | {t_h:.2f} s | {r.objective:.6g} | "
                  f"{r.wall_s:.2f} s | {100 * gain:.3f} % | {r.iterations} | {r.accepted} |")
    if gains:
        print(f"\nmedian improvement {100 * statistics.median(gains):.3f} % "
              f"(largest {100 * max(gains):.2f} %); "
              f"improved by more than 0.1 % in {sum(g > 1e-3 for g in gains)} of {len(gains)} windows; "
              f"median time of the polish / the heuristic's {statistics.median(ratios):.1f}x")


def nl_table() -> None:
    sc = default_scenario()
    print("\n| window | method | objective (evaluator) | time | status |")
    print("|---|---|---|---|---|")
    for n, h in ((1, 1), (1, 2), (2, 1)):
        w = window_at(sc, n, 5, 0, options=LoopOptions(horizon_steps=h))
        name = f"run of {n}, step 5, H {h} ({w.n_uavs} in window)"
        t0 = time.perf_counter()
        first = NelderMeadPlanner().plan(w, np.random.default_rng(0))
        print(f"| {name} | heuristic | {first.objective:.6g} | {time.perf_counter() - t0:.2f} s | - |")
        r = polish(w, first.controls)
        print(f"| {name} | polish (native SX graph, Ipopt) | {r.objective:.6g} | {r.wall_s:.2f} s | "
              f"{r.ipopt_status} |")
        for method in ("ipopt", "bonmin"):
            row = solve_casadi(w, method, 30.0, warm_start=first.controls)
            obj = ("-" if row.objective is None
                   else f"{row.objective:.6g}" + ("" if row.has_plan else " (infeasible)"))
            print(f"| {name} | {method} (.nl import) | {obj} | {row.wall_s:.2f} s | {row.termination} |")


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_polish")
    ap.add_argument("--rules", default="discrete,kalman-bucy")
    ap.add_argument("--uavs", default="2,3")
    ap.add_argument("--steps", default="10,20,30")
    ap.add_argument("--seeds", default="0")
    ap.add_argument("--sets", default="readme,files,runs", help="which windows (module docstring)")
    ap.add_argument("--nl", action="store_true",
                    help="also the .nl route's Ipopt and Bonmin on small windows")
    args = ap.parse_args(argv)

    def ints(text: str) -> list[int]:
        return [int(v) for v in text.split(",") if v]

    print("## The polish planner against the heuristic alone\n")
    print(f"machine: {machine()}\n")
    polish_table(windows(ints(args.uavs), ints(args.steps), ints(args.seeds), args.sets.split(",")),
                 args.rules.split(","))
    if args.nl:
        nl_table()


if __name__ == "__main__":
    main()
