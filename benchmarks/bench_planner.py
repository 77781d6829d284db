"""Evaluator throughput, planner latency, and planner quality against SciPy's Nelder–Mead.

Run: ``python -m benchmarks.bench_planner [--repeats N]``

1. Evaluator: plans per second, one batched call vs a loop of one-plan calls, same plans.
2. Planner latency, H = 5, default scenario, windows of 1–5 UAVs (6 targets, 8 buildings):
   median and spread over seeds, with the default settings (8 starts, 1,200 evaluations).
3. Quality: the batched multi-start planner against ``scipy.optimize.minimize(method=
   "Nelder-Mead")`` run from the same start points on the same penalised objective, with the
   same total evaluation budget split over the starts; objective and time ratios.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import scipy.optimize

from minlp_track import default_scenario
from minlp_track.objective import evaluate, no_information_objective
from minlp_track.planning import NelderMeadPlanner, _Counter, _Encoding
from minlp_track.simulation import synthetic_window

from .harness import Spec, machine, print_table, run


def evaluator_specs() -> list[Spec]:
    sc = default_scenario()
    w = synthetic_window(sc, 1, step=10)
    lo, hi = w.control_bounds()
    plans = np.random.default_rng(0).uniform(lo, hi, (256, *lo.shape))
    return [
        Spec("evaluator, 256 plans", "loop of one-plan calls", lambda: [evaluate(w, p) for p in plans], 256,
             baseline=True),
        Spec("evaluator, 256 plans", "16 calls of 16", lambda: [evaluate(w, plans[i:i + 16])
                                                               for i in range(0, 256, 16)], 256),
        Spec("evaluator, 256 plans", "one batched call", lambda: evaluate(w, plans), 256),
    ]


def latency(repeats: int) -> None:
    sc = default_scenario()
    settings = {"default (8 starts, 1200 evaluations)": NelderMeadPlanner(),
                "fast (4 starts, 500 evaluations)": NelderMeadPlanner(starts=4, max_evaluations=500)}
    print("\n## Planner latency, H = 5, default scenario (6 targets, 8 buildings)\n")
    print(f"machine: {machine()}; {repeats} seeds per row; objective relative to the default setting's "
          "median on the same window\n")
    print("| setting | UAVs in window | variables | median | min | max | evaluations | feasible "
          "| objective |")
    print("|---|---|---|---|---|---|---|---|---|")
    reference: dict[int, float] = {}
    for label, planner in settings.items():
        for n in range(1, 6):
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


def scipy_multistart(w, starts_z: np.ndarray, budget: int) -> tuple[float, float, int]:
    enc = _Encoding(w)
    cap = no_information_objective(w) * (1 + 1e-9) + 1e-300
    fun = _Counter(w, enc, cap)
    per = budget // len(starts_z)
    t0 = time.perf_counter()
    for z0 in starts_z:
        init = z0 + 0.6 * np.vstack([np.zeros(enc.n), np.eye(enc.n)])
        scipy.optimize.minimize(lambda z: float(fun(z[None])[0]), z0, method="Nelder-Mead",
                                options={"maxfev": per, "initial_simplex": init, "adaptive": True,
                                         "xatol": 1e-3, "fatol": 1e-6})
    wall = time.perf_counter() - t0
    best = evaluate(w, enc.decode(fun.best_z))
    return float(best.objective[0]), wall, fun.evaluations


def quality(repeats: int) -> None:
    sc = default_scenario()
    print("\n## Planner quality against scipy.optimize.minimize(Nelder-Mead), same budget\n")
    print(f"machine: {machine()}; {repeats} seeds per row; 8 starts, 1,200 evaluations in all\n")
    print("| UAVs | window step | ours: median objective | SciPy: median objective | objective ratio "
          "(ours/SciPy) | ours: median time | SciPy: median time | time ratio |")
    print("|---|---|---|---|---|---|---|---|")
    planner = NelderMeadPlanner()
    for n, step in ((1, 10), (1, 20), (2, 10), (3, 15)):
        w = synthetic_window(sc, n, step=step)
        enc = _Encoding(w)
        ours_f, ours_t, sp_f, sp_t = [], [], [], []
        for seed in range(repeats):
            t0 = time.perf_counter()
            res = planner.plan(w, np.random.default_rng(seed))
            ours_t.append(time.perf_counter() - t0)
            ours_f.append(res.objective)
            z = planner._start_points(w, enc, np.random.default_rng(seed))
            f, t, _ = scipy_multistart(w, z, planner.max_evaluations)
            sp_f.append(f)
            sp_t.append(t)
        mo, ms = statistics.median(ours_f), statistics.median(sp_f)
        to, ts = statistics.median(ours_t), statistics.median(sp_t)
        print(f"| {n} | {step} | {mo:.4g} | {ms:.4g} | {mo / ms:.3f} | {to * 1e3:.0f} ms "
              f"| {ts * 1e3:.0f} ms | {to / ts:.2f} |")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    print_table(run(evaluator_specs()), "Evaluator throughput, 1-UAV window, H = 5, 6 targets, 8 buildings")
    latency(args.repeats)
    quality(args.repeats)
