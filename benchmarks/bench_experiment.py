"""Experiment throughput: runs per minute with 1 and 2 Dask workers (and serial), same spec.

Run: ``python -m benchmarks.bench_experiment [--runs N] [--steps K]``
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from minlp_track import default_scenario
from minlp_track.experiment import ExperimentSpec, run_experiment
from minlp_track.scenario import default_scenario_text

from .harness import machine


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--steps", type=int, default=20)
    args = ap.parse_args()
    sc = default_scenario()
    spec = ExperimentSpec(uav_counts=(1, 2), runs=args.runs, steps=args.steps, seed=1, starts=4,
                          evaluations=500)
    n = len(spec.uav_counts) * spec.runs
    print(f"## Experiment throughput: UAVs 1-2, {args.runs} runs each, {args.steps} steps, fast planner\n")
    print(f"machine: {machine()}\n")
    print("| mode | wall | runs per minute | speed-up |")
    print("|---|---|---|---|")
    base = None
    for label, workers in (("serial", None), ("Dask, 1 worker", 1), ("Dask, 2 workers", 2)):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            run_experiment(sc, default_scenario_text(), spec, Path(tmp) / "r.nc", workers=workers)
            wall = time.perf_counter() - t0
        base = base or wall
        print(f"| {label} | {wall:.1f} s | {60 * n / wall:.1f} | {base / wall:.2f}× |", flush=True)


if __name__ == "__main__":
    main()
