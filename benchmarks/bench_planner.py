"""Evaluator throughput, planner latency, and planner quality against SciPy's Nelder–Mead.

Run: ``python -m benchmarks.bench_planner [--repeats N] [--plans 256] [--max-uavs 5]
[--quality 1:10,1:20,2:10,3:15] [--starts 8 --evaluations 1200] [--min-time 0.05]``

1. Evaluator: plans per second, one batched call vs a loop of one-plan calls, same plans.
2. Planner latency, H = 5, default scenario, windows of 1–5 UAVs (6 targets, 8 buildings):
   median and spread over seeds, with the default settings (8 starts, 1,200 evaluations).
3. Quality: the batched multi-start planner against ``scipy.optimize.minimize(method=
   "Nelder-Mead")`` on the planner's own penalised objective in the planner's variables
   (:class:`~minlp_track.planning.nelder_mead.SearchObjective` over
   :class:`~minlp_track.planning.base.ControlEncoding`, see :mod:`minlp_track.planning`),
   with the same total evaluation budget split over as many starts, from the planner's own start
   points (:meth:`~minlp_track.planning.nelder_mead.NelderMeadPlanner.start_points`, same seed). Objective and
   time ratios.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import scipy.optimize
from numpy.typing import NDArray

from minlp_track import default_scenario
from minlp_track.examples import synthetic_window
from minlp_track.planning.base import ControlEncoding
from minlp_track.planning.nelder_mead import NelderMeadPlanner, SearchObjective
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import Window

from .harness import Spec, machine, print_table, run


def evaluator_specs(n_plans: int = 256) -> list[Spec]:
    sc = default_scenario()
    w = synthetic_window(sc, 1, step=10)
    kb = replace(w, integration="kalman-bucy", integration_subintervals=4)
    lo, hi = w.control_bounds()
    plans = np.random.default_rng(0).uniform(lo, hi, (n_plans, *lo.shape))
    group = f"evaluator, {n_plans} plans"
    chunk = max(1, n_plans // 16)
    return [
        Spec(group, "loop of one-plan calls", lambda: [evaluate(w, p) for p in plans], n_plans,
             baseline=True),
        Spec(group, f"{-(-n_plans // chunk)} calls of {chunk}",
             lambda: [evaluate(w, plans[i:i + chunk]) for i in range(0, n_plans, chunk)], n_plans),
        Spec(group, "one batched call", lambda: evaluate(w, plans), n_plans),
        Spec(group, "one batched call, Kalman-Bucy rule (4 sub-intervals)", lambda: evaluate(kb, plans),
             n_plans),
    ]


def latency(repeats: int, max_uavs: int = 5, default: NelderMeadPlanner | None = None) -> None:
    sc = default_scenario()
    default = default or NelderMeadPlanner()
    fast = NelderMeadPlanner(starts=min(4, default.starts), max_evaluations=min(500, default.max_evaluations))
    name = "default" if default == NelderMeadPlanner() else "chosen"
    settings = {f"{name} ({default.starts} starts, {default.max_evaluations} evaluations)": default,
                f"fast ({fast.starts} starts, {fast.max_evaluations} evaluations)": fast}
    print("\n## Planner latency, H = 5, default scenario (6 targets, 8 buildings)\n")
    print(f"machine: {machine()}; {repeats} seeds per row; objective relative to the default setting's "
          "median on the same window\n")
    print("| setting | UAVs in window | variables | median | min | max | evaluations | feasible "
          "| objective |")
    print("|---|---|---|---|---|---|---|---|---|")
    reference: dict[int, float] = {}
    for label, planner in settings.items():
        for n in range(1, max_uavs + 1):
            w = synthetic_window(sc, n, step=10)
            times, evals, objs, feas = [], [], [], 0
            for seed in range(repeats):
                t0 = time.perf_counter()
                res = planner.plan(w, np.random.default_rng(seed))
                times.append(time.perf_counter() - t0)
                evals.append(res.evaluations)
                objs.append(res.objective)
                feas += res.feasible
            med = statistics.median(objs)
            reference.setdefault(n, med)
            print(f"| {label} | {n} | {w.n_controls} | {statistics.median(times) * 1e3:.0f} ms "
                  f"| {min(times) * 1e3:.0f} ms | {max(times) * 1e3:.0f} ms "
                  f"| {int(statistics.median(evals))} | {feas}/{repeats} | {med / reference[n]:.4f} |")


def scipy_multistart(w: Window, starts: NDArray[np.float64], budget: int,
                     initial_step: float = 0.6) -> tuple[float, float, int]:
    """SciPy's Nelder–Mead on the planner's own search objective
    (:class:`~minlp_track.planning.nelder_mead.SearchObjective`) from each start ``(S, n)`` in the planner's
    variables, with ``budget // S`` evaluations: (best objective by the evaluator, wall time,
    evaluations)."""
    enc = ControlEncoding(w)
    fun = SearchObjective(w, enc)
    per = budget // len(starts)
    t0 = time.perf_counter()
    for z0 in starts:
        init = z0 + initial_step * np.vstack([np.zeros(enc.n), np.eye(enc.n)])
        scipy.optimize.minimize(lambda z: float(fun(z[None])[0]), z0, method="Nelder-Mead",
                                options={"maxfev": per, "initial_simplex": init, "adaptive": True,
                                         "xatol": 1e-3, "fatol": 1e-6})
    wall = time.perf_counter() - t0
    best = evaluate(w, enc.decode(fun.best_z))
    return float(best.objective[0]), wall, fun.evaluations


QUALITY_WINDOWS = ((1, 10), (1, 20), (2, 10), (3, 15))  # (UAVs, window step)


def quality(repeats: int, windows: Sequence[tuple[int, int]] = QUALITY_WINDOWS,
            planner: NelderMeadPlanner | None = None) -> None:
    sc = default_scenario()
    planner = planner or NelderMeadPlanner()
    print("\n## Planner quality against scipy.optimize.minimize(Nelder-Mead), same budget\n")
    print(f"machine: {machine()}; {repeats} seeds per row; {planner.starts} starts, "
          f"{planner.max_evaluations:,} evaluations in all\n")
    print("| UAVs | window step | ours: median objective | SciPy: median objective | objective ratio "
          "(ours/SciPy) | ours: median time | SciPy: median time | speed-up (SciPy/ours) |")
    print("|---|---|---|---|---|---|---|---|")
    for n, step in windows:
        w = synthetic_window(sc, n, step=step)
        ours_f, ours_t, sp_f, sp_t = [], [], [], []
        for seed in range(repeats):
            t0 = time.perf_counter()
            res = planner.plan(w, np.random.default_rng(seed))
            ours_t.append(time.perf_counter() - t0)
            ours_f.append(res.objective)
            starts = planner.start_points(w, ControlEncoding(w), np.random.default_rng(seed))
            f, t, _ = scipy_multistart(w, starts, planner.max_evaluations, planner.initial_step)
            sp_f.append(f)
            sp_t.append(t)
        mo, ms = statistics.median(ours_f), statistics.median(sp_f)
        to, ts = statistics.median(ours_t), statistics.median(sp_t)
        print(f"| {n} | {step} | {mo:.4g} | {ms:.4g} | {mo / ms:.3f} | {to * 1e3:.0f} ms "
              f"| {ts * 1e3:.0f} ms | {ts / to:.1f}× |")


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_planner")
    ap.add_argument("--repeats", type=int, default=7, help="seeds per latency and quality row")
    ap.add_argument("--plans", type=int, default=256, help="plans per evaluator call")
    ap.add_argument("--min-time", type=float, default=0.05, help="s per evaluator repeat")
    ap.add_argument("--max-uavs", type=int, default=5, help="latency rows for windows of 1..N UAVs")
    ap.add_argument("--quality", default=",".join(f"{n}:{k}" for n, k in QUALITY_WINDOWS),
                    metavar="UAVS:STEP,...", help="quality rows")
    ap.add_argument("--starts", type=int, default=8)
    ap.add_argument("--evaluations", type=int, default=1200, help="the planner's budget over all starts")
    args = ap.parse_args(argv)
    planner = NelderMeadPlanner(starts=args.starts, max_evaluations=args.evaluations)
    print_table(run(evaluator_specs(args.plans), min_time_s=args.min_time),
                "Evaluator throughput, 1-UAV window, H = 5, 6 targets, 8 buildings")
    latency(args.repeats, args.max_uavs, planner)
    windows = [(int(a), int(b)) for a, b in (item.split(":") for item in args.quality.split(","))]
    quality(args.repeats, windows, planner)


if __name__ == "__main__":
    main()
