"""How the branch and bound's effort grows with the number of controls, before and after the
tangent bound.

Run: ``python -m benchmarks.bench_scaling [--controls 2,4,6,8,10,12,16] [--time-limit S]
[--gap 0.01] [--step 5]``

Windows: UAV 1's window at ``--step`` of the default scenario's closed loop (seed 0), horizon
H = controls / 2 (one UAV: two controls a step), warm-started with the heuristic's plan. Each is
solved to the ``--gap`` certified gap twice, in the same process: *before* — the
dominating-information bound alone, pseudo-cost branching, no local search
(``tangent=False, local_search=False``: the search as it was before issue 12) — and *after*,
the default search. The table gives the wall time and boxes to the certificate (or what was
reached at the time limit), and the growth factor of boxes per added control between
successive rows that both certified.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

import numpy as np

from minlp_track import default_scenario
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.results import MethodResult, relative_gap
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.planning.nelder_mead import NelderMeadPlanner

from .harness import machine


def _cell(r: MethodResult) -> str:
    gap = relative_gap(r.objective, r.bound)
    return f"{r.termination}: {r.wall_s:.2f} s, {r.nodes:,} boxes, gap {100 * (gap or 0.0):.3g} %"


def _growth(prev: tuple[int, MethodResult] | None, n: int, r: MethodResult) -> str:
    if prev is None or str(prev[1].termination) not in ("gap limit", "optimal") \
            or str(r.termination) not in ("gap limit", "optimal") or prev[1].nodes <= 0:
        return "-"
    return f"{(max(r.nodes, 1) / prev[1].nodes) ** (1.0 / (n - prev[0])):.2f}"


def main(argv: Sequence[str] | None = None) -> list[tuple[int, MethodResult, MethodResult]]:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_scaling")
    ap.add_argument("--controls", default="2,4,6,8,10,12,16")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--gap", type=float, default=0.01)
    ap.add_argument("--step", type=int, default=5)
    args = ap.parse_args(argv)
    counts = [int(c) for c in args.controls.split(",")]
    if any(c < 2 or c % 2 for c in counts):
        ap.error(f"--controls {args.controls!r}: even numbers >= 2 (one UAV: two controls a step)")
    sc = default_scenario()
    print(f"## Boxes to a {100 * args.gap:g} % certificate against the number of controls "
          f"(time limit {args.time_limit:g} s)\n\nmachine: {machine()}\n")
    print("| controls | H | before: first bound, pseudo-costs | growth/control | after: with the tangent "
          "bound | growth/control |")
    print("|---|---|---|---|---|---|")
    rows = []
    prev_b = prev_a = None
    for n in counts:
        h = n // 2
        w = window_at(sc, 1, args.step, 0, options=LoopOptions(horizon_steps=h))
        warm = NelderMeadPlanner().plan(w, np.random.default_rng(0)).controls
        before, _ = branch_and_bound(w, args.time_limit, args.gap, warm, tangent=False, local_search=False)
        after, _ = branch_and_bound(w, args.time_limit, args.gap, warm)
        print(f"| {n} | {h} | {_cell(before)} | {_growth(prev_b, n, before)} | {_cell(after)} | "
              f"{_growth(prev_a, n, after)} |", flush=True)
        prev_b, prev_a = (n, before), (n, after)
        rows.append((n, before, after))
    return rows


if __name__ == "__main__":
    main()
