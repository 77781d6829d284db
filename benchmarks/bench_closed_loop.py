"""Planners in the closed loop: the paper's metric and the time per plan, the same runs flown by
each planner.

Run: ``python -m benchmarks.bench_closed_loop [--planners heuristic,aimed] [--uavs 1-5] [--runs 10]
[--steps 60] [--seed 0] [--processes 2]``

The runs are the experiment's (``minlp-track experiment`` with the same ``--seed``, UAV counts and
runs: :func:`~minlp_track.studies.experiment.spawn_run_seeds`, random starts), so each planner flies from
the same starts with the same measurement noise. Per number of UAVs and planner: the paper's metric
at the last step averaged over the targets (a lost track counts ``large_det_m4``, as in
``experiment``) — median over the runs and the run-to-run spread (25th–75th percentile) — the
share of lost tracks at the last step, the median over runs of the mean over steps of log10 of the
metric, and the median time per plan with its ratio to the first planner's, measured in the same
run (the processes share the machine).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from .harness import machine


def fly(planner: str, n_uavs: int, seed: int, steps: int) -> dict[str, Any]:
    """One run: the paper's metric ``(J, K+1)`` and the planning wall times."""
    from minlp_track import default_scenario
    from minlp_track.loop.planners import make_planner
    from minlp_track.loop.simulation import simulate
    from minlp_track.studies.experiment import LARGE_DET_M4, paper_metric

    run = simulate(default_scenario(), n_uavs, steps, seed, make_planner(planner), random_starts=True)
    return {"metric": paper_metric(run.det_uav, LARGE_DET_M4), "wall_s": np.asarray(run.plan_wall_s).ravel()}


def _uav_range(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi) + 1)) if hi else [int(v) for v in text.split(",")]


def main(argv: Sequence[str] | None = None) -> dict[tuple[str, int], list[dict[str, Any]]]:
    from minlp_track.studies.experiment import LARGE_DET_M4, spawn_run_seeds

    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_closed_loop")
    ap.add_argument("--planners", default="heuristic,aimed")
    ap.add_argument("--uavs", default="1-5")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--processes", type=int, default=2)
    args = ap.parse_args(argv)
    planners, counts = args.planners.split(","), _uav_range(args.uavs)
    seeds = spawn_run_seeds(args.seed, len(counts), args.runs)
    jobs = [(p, n, int(seeds[c, r])) for c, n in enumerate(counts) for r in range(args.runs)
            for p in planners]
    if args.processes > 1:
        with ProcessPoolExecutor(args.processes) as pool:
            done = list(pool.map(fly, *zip(*jobs, strict=True), [args.steps] * len(jobs)))
    else:
        done = [fly(p, n, s, args.steps) for p, n, s in jobs]
    out: dict[tuple[str, int], list[dict[str, Any]]] = {}
    for (p, n, _), res in zip(jobs, done, strict=True):
        out.setdefault((p, n), []).append(res)
    print(f"## Planners in the closed loop ({args.runs} runs of {args.steps} steps, seed {args.seed}, "
          f"the experiment's runs)\n\nmachine: {machine()}\n")
    print("| UAVs | planner | paper's metric at the end, median [25–75 %] (m⁴) | lost tracks at the end | "
          "mean log10 metric over the run | median time per plan | against "
          f"{planners[0]} |")
    print("|---|---|---|---|---|---|---|")
    for n in counts:
        base = float(np.median(np.concatenate([r["wall_s"] for r in out[(planners[0], n)]])))
        for p in planners:
            runs = out[(p, n)]
            final = np.array([np.nanmean(r["metric"][:, -1]) for r in runs])
            lost = np.mean([np.mean(r["metric"][:, -1] == LARGE_DET_M4) for r in runs])
            logs = np.array([np.nanmean(np.log10(r["metric"][:, 1:])) for r in runs])
            wall = float(np.median(np.concatenate([r["wall_s"] for r in runs])))
            q1, q2, q3 = np.percentile(final, [25, 50, 75])
            ratio = wall / base if base > 0 and math.isfinite(base) else math.nan
            print(f"| {n} | {p} | {q2:.3g} [{q1:.3g}–{q3:.3g}] | {100 * lost:.0f} % | "
                  f"{np.median(logs):.2f} | {1e3 * wall:.1f} ms | {ratio:.2f}× |")
    return out


if __name__ == "__main__":
    main()
