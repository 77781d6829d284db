"""Line-of-sight throughput on the default scenario: vectorised vs one pair at a time.

Run: ``python -m benchmarks.bench_line_of_sight [--pairs 100,10000] [--repeats 5] [--min-time 0.05]``
(the one-pair-at-a-time loop is timed for sizes up to 100 pairs only, as the baseline of its group).
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

import numpy as np

from minlp_track import default_scenario, line_of_sight
from minlp_track.world.geometry import blocked, building_faces

from .harness import Spec, print_table, run


def _pairs(n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(0)
    uav = np.column_stack([rng.uniform(0, 900, n), rng.uniform(0, 850, n), np.full(n, 100.0)])
    tgt = np.column_stack([rng.uniform(0, 900, n), rng.uniform(0, 850, n), np.zeros(n)])
    return uav, tgt


def specs(sizes: Sequence[int] = (100, 10_000)) -> list[Spec]:
    sc = default_scenario()
    out = []
    for n in sizes:
        uav, tgt = _pairs(n)
        faces = building_faces(sc.buildings)
        if n <= 100:
            out.append(Spec(f"{n} pairs", "loop, one pair per call", lambda u=uav, t=tgt, f=faces: [
                blocked(a, b, f) for a, b in zip(u, t, strict=True)], n, baseline=True))
        out.append(Spec(f"{n} pairs", "vectorised segment", lambda u=uav, t=tgt: line_of_sight(sc, u, t), n,
                        baseline=n > 100))
        out.append(Spec(f"{n} pairs", "vectorised line (literal)",
                        lambda u=uav, t=tgt: line_of_sight(sc, u, t, mode="line"), n))
    return out


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_line_of_sight")
    ap.add_argument("--pairs", default="100,10000", help="problem sizes (UAV-target pairs per call)")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--min-time", type=float, default=0.05, help="s per repeat (calls are looped)")
    args = ap.parse_args(argv)
    rows = run(specs([int(v) for v in args.pairs.split(",")]), args.repeats, args.min_time)
    print_table(rows, "Line of sight, default scenario (8 buildings, 40 faces)")


if __name__ == "__main__":
    main()
