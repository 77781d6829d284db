"""Census throughput: windows certified per minute in this process, and on local Dask clusters of
1 and 2 worker processes, in one run.

Run: ``python -m benchmarks.bench_census [--uavs 2,3] [--runs 2] [--steps 40] [--every 10]
[--horizon 5] [--node-limit 5000] [--workers 1,2]``

The same node-limited census (reproducible: every configuration computes the same numbers, which
the benchmark checks) is run from scratch once per configuration; each time covers the whole
command: flying the runs, certifying the windows, writing the file, and for Dask starting the
cluster (whose worker processes load the compiled kernels from numba's disk cache). The ratio is
against one Dask worker, the issue's measure of scaling.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from minlp_track import default_scenario
from minlp_track.studies.census import CensusSpec, run_census
from minlp_track.world.scenario import default_scenario_text

from .harness import machine

CLOCKS = ("plan_wall_s", "bnb_wall_s")


def _numbers(ds: object) -> dict[str, np.ndarray]:
    return {n: np.asarray(ds[n].values) for n in ds.data_vars  # type: ignore[attr-defined]
            if n not in CLOCKS}


def main(argv: Sequence[str] | None = None) -> list[tuple[str, float, int]]:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_census")
    ap.add_argument("--uavs", default="2,3")
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--horizon", type=int, default=5)
    ap.add_argument("--node-limit", type=int, default=5000)
    ap.add_argument("--workers", default="1,2")
    args = ap.parse_args(argv)
    spec = CensusSpec(tuple(int(u) for u in args.uavs.split(",")), args.runs, args.steps, args.every,
                      (args.horizon,), node_limit=args.node_limit)
    sc, text = default_scenario(), default_scenario_text()
    configs: list[tuple[str, int | None]] = [("in this process", None)]
    counts = [int(w) for w in args.workers.split(",")]
    configs += [(f"Dask, {w} worker{'s' if w > 1 else ''}", w) for w in counts]
    print(f"## Census throughput (UAVs {args.uavs}, {args.runs} runs, {args.steps} steps, every "
          f"{args.every}, H = {args.horizon}, node limit {args.node_limit:,})\n\nmachine: {machine()}\n")
    print("| where | windows | wall | windows per minute | against 1 worker |")
    print("|---|---|---|---|---|")
    rows: list[tuple[str, float, int]] = []
    reference = None
    with tempfile.TemporaryDirectory() as tmp:
        # compile (or load) every kernel first, on a one-step census of the same windows' kind
        run_census(sc, text, replace(spec, runs=1, steps=1, every=1), Path(tmp) / "warm.nc")
        for k, (label, workers) in enumerate(configs):
            t0 = time.perf_counter()
            ds = run_census(sc, text, spec, Path(tmp) / f"c{k}.nc", workers=workers)
            wall = time.perf_counter() - t0
            n = int(ds["done"].values.sum())
            got = _numbers(ds)
            if reference is None:
                reference = got
            else:
                for name, v in got.items():
                    ref = reference[name]
                    same = (v == ref) | ((np.isnan(v) & np.isnan(ref)) if v.dtype.kind == "f" else False)
                    assert np.all(same), f"{label}: {name} differs from the serial run's"
            rows.append((label, wall, n))
    one = next((w for label, w, _ in rows if label == "Dask, 1 worker"), None)
    for label, wall, n in rows:
        ratio = "-" if one is None else f"{one / wall:.2f}×"
        print(f"| {label} | {n} | {wall:.1f} s | {60 * n / wall:.1f} | {ratio} |")
    return rows


if __name__ == "__main__":
    main()
