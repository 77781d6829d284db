"""Experiment throughput: runs per minute with 1 and 2 Dask workers (and serial), same spec.

Run: ``python -m benchmarks.bench_experiment [--runs N] [--steps K] [--workers 0,1,2]
[--starts 4 --evaluations 500]`` (0 workers: serial, in this process).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

from minlp_track import default_scenario
from minlp_track.studies.experiment import ExperimentSpec, run_experiment
from minlp_track.world.scenario import default_scenario_text

from .harness import machine


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_experiment")
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--workers", default="0,1,2", help="modes: Dask worker counts, 0 = serial")
    ap.add_argument("--starts", type=int, default=4)
    ap.add_argument("--evaluations", type=int, default=500)
    args = ap.parse_args(argv)
    sc = default_scenario()
    spec = ExperimentSpec(uav_counts=(1, 2), runs=args.runs, steps=args.steps, seed=1, starts=args.starts,
                          evaluations=args.evaluations)
    n = len(spec.uav_counts) * spec.runs
    print(f"## Experiment throughput: UAVs 1-2, {args.runs} runs each, {args.steps} steps, planner with "
          f"{args.starts} starts and {args.evaluations} evaluations\n")
    print(f"machine: {machine()}\n")
    print("| mode | wall | runs per minute | speed-up |")
    print("|---|---|---|---|")
    base = None
    for workers in (int(v) for v in args.workers.split(",")):
        label = "serial" if workers == 0 else f"Dask, {workers} worker{'s' if workers > 1 else ''}"
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            run_experiment(sc, default_scenario_text(), spec, Path(tmp) / "r.nc", workers=workers or None)
            wall = time.perf_counter() - t0
        base = base or wall
        print(f"| {label} | {wall:.1f} s | {60 * n / wall:.1f} | {base / wall:.2f}× |", flush=True)


if __name__ == "__main__":
    main()
