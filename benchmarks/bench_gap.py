"""Certified gap and time against the horizon and the number of UAVs in the window.

Run: ``python -m benchmarks.bench_gap [--time-limit S] [--node-limit N] [--horizons 1,2,3,5]
[--uavs 1,2,3] [--scip [--scip-nodes N]] [--long-horizon 5 --long-time-limit 300]
[--scenario FILE.toml] [--sample SEEDS [--steps 10,20,30]] [--no-fine]``

Windows: with one UAV, UAV 1's window at step 5 of a closed-loop run of the default scenario
(or ``--scenario``; seed 0); with N > 1, the window of all first N UAVs at their file starts
(:func:`minlp_track.examples.synthetic_window`: UAV 1's picture holds all six targets, so much of
its objective is out of every plan's reach — the "reducible" column is the gap relative to the part
a plan can change, ``(heuristic - bound) / (no-information objective - bound)``).

With ``--sample SEEDS``, the windows are UAV 1's at ``--steps`` of closed-loop runs from random
starts instead (one run per seed and UAV count): real multi-UAV windows, neighbours included
when in contact.

Each row is one :func:`minlp_track.studies.gap.run_gap` report — the heuristic (default settings), the
information bound, the branch and bound on the controls to a 1 % certified gap (its wall time is
the time to certify 1 %) and, with ``--scip``, SCIP on the tightened model — plus two more methods
added to the same :class:`~minlp_track.studies.gap.GapReport`: the branch and bound to 0.1 % (or its
limit) and, with ``--scip``, SCIP on the literal model. Every exact method is warm-started with the
heuristic's plan and given the same time limit (and node limit: ``--node-limit`` boxes for the
branch and bound, ``--scip-nodes`` for SCIP). The heuristic's gap is the report's: to the best
certified bound of the row. ``--long-horizon H`` adds one row for that horizon with
``--long-time-limit`` for one branch and bound run to 1 % (both B&B columns show that run: "what
H = 5 reaches in 300 s").
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from typing import Any

from minlp_track import Scenario, default_scenario, load_scenario
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.results import MethodResult, relative_gap
from minlp_track.exact.solvers.options import read_scip_settings
from minlp_track.exact.solvers.scip import solve_scip
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.problem.window import Window
from minlp_track.studies.gap import GapReport, run_gap

from .harness import machine


def _window(sc: Scenario, n: int, h: int, step: int, seed: int | None = None) -> Window:
    opts = LoopOptions(horizon_steps=h)
    if seed is not None:  # UAV 1's window in a run of n UAVs from random starts
        return window_at(sc, n, step, seed, options=opts, random_starts=True)
    return synthetic_window(sc, n, step, opts) if n > 1 else window_at(sc, 1, step, 0, options=opts)


def _bb_cell(r: MethodResult) -> str:
    gap = relative_gap(r.objective, r.bound)
    return f"{r.termination}, {r.wall_s:.2f} s, {r.nodes} boxes, gap {_pct(gap)}"


def _scip_cell(r: MethodResult) -> str:
    return f"{_num(r.bound, 5)} ({r.termination}, {r.wall_s:.0f} s, {r.nodes} nodes)"


def _num(v: float | None, digits: int) -> str:
    return "-" if v is None else f"{v:.{digits}g}"


def _pct(v: float | None) -> str:
    return "-" if v is None else f"{100 * v:.3g} %"


def _one(report: GapReport, prefix: str) -> MethodResult:
    return next(m for m in report.methods if m.name.startswith(prefix))


def row(sc: Scenario, n: int, h: int, step: int, time_limit: float, scip: bool, out: list[str],
        pad: bool = False, fine: bool = True, seed: int | None = None, node_limit: int | None = None,
        scip_settings: dict[str, Any] | None = None) -> GapReport:
    """One table row: the window's gap report (run_gap, plus the B&B to 0.1 % and SCIP on the
    literal model when asked), printed and appended to ``out``."""
    w = _window(sc, n, h, step, seed)
    settings = {"scip": scip_settings} if scip and scip_settings else None
    base = run_gap(w, ("bnb", "scip") if scip else ("bnb",), time_limit_s=time_limit, gap_tol=1e-2,
                   node_limit=node_limit, settings=settings)
    heur = base.heuristic
    start = heur.controls if heur.has_plan else None
    bb1 = _one(base, "branch and bound")
    extra: list[MethodResult] = []
    bb2 = bb1
    if fine:
        bb2 = branch_and_bound(w, time_limit, 1e-3, start, max_nodes=node_limit)[0]
        extra.append(bb2)
    cells = []
    if scip:
        literal = solve_scip(w, time_limit, scip_settings, warm_start=start, tight=False)
        extra.append(literal)
        cells = [_scip_cell(literal), _scip_cell(_one(base, "SCIP"))]
    report = GapReport(w, (*base.methods, *extra))
    f0 = heur.objective
    better = f0 is not None and any(m.has_plan and m.objective is not None and m.objective < f0 * (1 - 1e-9)
                                    for m in report.methods[1:])
    where = "" if seed is None else f"run of {n}, seed {seed}, step {step}: "
    line = (f"| {where}{w.n_uavs} | {h} | {w.n_controls} | {_num(f0, 6)} "
            f"| {_num(_one(base, 'information bound').bound, 5)} | {_bb_cell(bb1)} | {_bb_cell(bb2)} | "
            + (" | ".join(cells) + " | " if cells else "") + ("- | - | " if pad and not cells else "")
            + f"{_num(report.best_bound, 6)} | {_pct(report.gap)} | {_pct(report.reducible_gap)} "
            + f"| {'yes' if better else 'no'} |")
    out.append(line)
    print(line, flush=True)
    return report


def _ints(text: str) -> list[int]:
    return [int(v) for v in text.split(",")]


def main(argv: Sequence[str] | None = None) -> list[GapReport]:
    """Print the table; returns the rows' reports."""
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_gap")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--node-limit", type=int, default=None, help="boxes per branch and bound run")
    ap.add_argument("--horizons", default="1,2,3,5")
    ap.add_argument("--uavs", default="1,2,3")
    ap.add_argument("--step", type=int, default=5)
    ap.add_argument("--scip", action="store_true", help="also SCIP on the literal and tightened models")
    ap.add_argument("--scip-nodes", type=int, default=None, help="SCIP node limit (limits/nodes)")
    ap.add_argument("--sample", default=None, metavar="SEEDS",
                    help="instead: UAV 1's windows at steps --steps of runs of each --uavs count from "
                         "random starts, one per seed in SEEDS (e.g. 0,1)")
    ap.add_argument("--steps", default="10,20,30")
    ap.add_argument("--long-horizon", type=int, default=None)
    ap.add_argument("--long-time-limit", type=float, default=300.0)
    ap.add_argument("--scenario", default=None, metavar="FILE.toml", help="default: the paper's world")
    ap.add_argument("--no-fine", action="store_true",
                    help="skip the run to 0.1 %% (its column repeats the run to 1 %%)")
    args = ap.parse_args(argv)
    sc = default_scenario() if args.scenario is None else load_scenario(args.scenario)
    settings = (None if args.scip_nodes is None or not args.scip
                else {**read_scip_settings(), "limits/nodes": args.scip_nodes})
    limits = [f"time limit {args.time_limit:g} s per method"]
    limits += [] if args.node_limit is None else [f"branch and bound {args.node_limit} boxes"]
    limits += [] if args.scip_nodes is None or not args.scip else [f"SCIP {args.scip_nodes} nodes"]
    print(f"## Certified gap against horizon and UAVs ({', '.join(limits)}; {sc.name})\n")
    print(f"machine: {machine()}\n")
    scip_head = "SCIP literal: bound (status) | SCIP tightened: bound (status) | " if args.scip else ""
    print("| UAVs in window | H | controls | heuristic | info bound | B&B to 1 % | B&B to 0.1 % | "
          + scip_head + "best bound | heuristic gap | of reducible | better plan found |")
    print("|---|---|---|---|---|---|---|" + ("---|---|" if args.scip else "") + "---|---|---|---|")
    out: list[str] = []
    reports = []
    for n in _ints(args.uavs):
        for h in _ints(args.horizons):
            if args.sample is None:
                reports.append(row(sc, n, h, args.step, args.time_limit, args.scip, out,
                                   fine=not args.no_fine, node_limit=args.node_limit,
                                   scip_settings=settings))
                continue
            for seed in _ints(args.sample):
                for step in _ints(args.steps):
                    reports.append(row(sc, n, h, step, args.time_limit, args.scip, out, seed=seed,
                                       fine=not args.no_fine, node_limit=args.node_limit,
                                       scip_settings=settings))
    if args.long_horizon is not None:
        reports.append(row(sc, 1, args.long_horizon, args.step, args.long_time_limit, False, out,
                           pad=args.scip, fine=False, node_limit=args.node_limit))
    return reports


if __name__ == "__main__":
    main()
