"""The decomposition (hull) bound on saved windows: the branch and bound alone, the hull bound, and
the branch and bound with the hull bound at its root (issue 25).

Run: ``python -m benchmarks.bench_hull --census census.nc [--node-limit 20000]
[--hull-nodes 2000] [--iterations 6] [--main]``

For every certified window of a census file (``minlp-track census ... --out census.nc``): the
heuristic's plan the census flew (the warm start, as the census gives it), the branch and bound at
the node limit without the hull bound, the hull bound alone (started from the heuristic's plan),
and the branch and bound with it (``hull=True``: its bound is the larger of the two, the per-UAV
maximisers' combined plan is offered as incumbent). ``--main`` adds the main job's window (UAV 1 at
step 5 of the default run, seed 0, H = 5: what ``minlp-track gap --horizon 5`` solves).

Columns: the window (UAVs in it), the heuristic's objective, the best plan known (any of the
runs'), the bounds, the heuristic's certified gap (objective − bound) / objective before (the
branch and bound alone) and after (with the hull bound), the branch and bound's boxes and the wall
times. Node-limited, so the numbers other than the times are the same on every machine.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Sequence

import numpy as np

from minlp_track import default_scenario
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.hull_bound import hull_bound
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import Window, window_from_dict

from .harness import machine


def _census_windows(path: str) -> list[tuple[str, Window, np.ndarray]]:
    """The census's certified windows, each with the heuristic's plan it flew."""
    import xarray as xr

    out = []
    with xr.open_dataset(path) as ds:
        for h in ds.horizon.values:
            for u in ds.uavs.values:
                for r in ds.run.values:
                    for st in ds.step.values:
                        for o in ds.owner.values:
                            sel = {"horizon": h, "uavs": u, "run": r, "step": st, "owner": o}
                            text = ds.window_json.sel(**sel).values.item()
                            certified = not math.isnan(float(ds.bound.sel(**sel)))
                            if not isinstance(text, str) or not text or not certified:
                                continue
                            w = window_from_dict(json.loads(text), path)
                            flown = ds.plan_controls.sel(**sel, planner="heuristic").values
                            plan = np.asarray(flown)[:w.n_uavs]
                            out.append((f"H{h} {u} UAVs run {r} step {st} owner {o + 1}", w, plan))
    return out


def _gap(objective: float, bound: float) -> float:
    return (objective - bound) / abs(objective) if math.isfinite(objective) else math.nan


def _row(name: str, w: Window, plan: np.ndarray, args: argparse.Namespace) -> dict[str, float | str]:
    ev = evaluate(w, plan)
    heuristic = float(ev.objective[0]) if ev.feasible[0] else math.inf
    warm = plan if ev.feasible[0] else None
    t = time.perf_counter()
    alone, _ = branch_and_bound(w, math.inf, 0.01, warm, max_nodes=args.node_limit, hull=False)
    t_alone = time.perf_counter() - t
    t = time.perf_counter()
    hull = hull_bound(w, start=plan, node_limit_per_uav=args.hull_nodes, iterations=args.iterations)
    t_hull = time.perf_counter() - t
    t = time.perf_counter()
    both, _ = branch_and_bound(w, math.inf, 0.01, warm, max_nodes=args.node_limit, hull=True,
                               hull_nodes=args.hull_nodes, hull_iterations=args.iterations)
    t_both = time.perf_counter() - t
    known = [heuristic, alone.objective or math.inf, both.objective or math.inf,
             hull.plan_objective if hull.plan_feasible else math.inf]
    return {"window": name, "uavs": w.n_uavs, "heuristic": heuristic, "best": min(known),
            "bb": float(alone.bound or -math.inf), "hull": hull.bound, "both": float(both.bound or -math.inf),
            "before": _gap(heuristic, float(alone.bound or -math.inf)),
            "after": _gap(heuristic, float(both.bound or -math.inf)),
            "best_after": _gap(min(known), float(both.bound or -math.inf)),
            "nodes_alone": alone.nodes or 0, "nodes_both": both.nodes or 0, "hull_nodes": hull.nodes,
            "wall_alone": t_alone, "wall_hull": t_hull, "wall_both": t_both}


def _summary(rows: list[dict[str, float | str]], key: str) -> str:
    g = np.array([float(r[key]) for r in rows])
    g = g[np.isfinite(g)]
    if not len(g):
        return "none"
    return f"{100 * np.mean(g <= 0.01):.1f} % within 1 %, median {100 * np.median(g):.2f} %"


def main(argv: Sequence[str] | None = None) -> list[dict[str, float | str]]:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_hull")
    ap.add_argument("--census", help="a census file whose certified windows to measure")
    ap.add_argument("--main", action="store_true", help="also the main job's window (gap --horizon 5)")
    ap.add_argument("--node-limit", type=int, default=20_000, help="boxes per branch and bound run")
    ap.add_argument("--hull-nodes", type=int, default=2000,
                    help="boxes per UAV and iterate of the hull bound")
    ap.add_argument("--iterations", type=int, default=6, help="iterates of the hull bound's reference")
    args = ap.parse_args(argv)
    windows = [] if args.census is None else _census_windows(args.census)
    if args.main:
        w = window_at(default_scenario(), 1, 5, 0, options=LoopOptions(horizon_steps=5))
        from minlp_track.planning.nelder_mead import NelderMeadPlanner

        plan = NelderMeadPlanner().plan(w, np.random.default_rng(0)).controls
        windows.append(("main job (1 UAV, step 5, H5)", w, plan))
    print(f"## Hull bound (node limit {args.node_limit:,}, hull {args.hull_nodes:,} boxes per UAV and "
          f"iterate, {args.iterations} iterates)\n\nmachine: {machine()}\n")
    print("| window | UAVs | heuristic | best plan | B&B bound | hull bound | B&B + hull | gap before | "
          "gap after | best's gap after | boxes B&B / +hull / hull | wall B&B / hull / B&B+hull (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for name, w, plan in windows:
        r = _row(name, w, plan, args)
        rows.append(r)
        print(f"| {name} | {r['uavs']} | {r['heuristic']:.6g} | {r['best']:.6g} | {r['bb']:.6g} | "
              f"{r['hull']:.6g} | {r['both']:.6g} | {100 * float(r['before']):.2f} % | "
              f"{100 * float(r['after']):.2f} % | {100 * float(r['best_after']):.2f} % | "
              f"{r['nodes_alone']:,} / {r['nodes_both']:,} / {r['hull_nodes']:,} | "
              f"{float(r['wall_alone']):.1f} / {float(r['wall_hull']):.1f} / {float(r['wall_both']):.1f} |",
              flush=True)
    print(f"\nheuristic's certified gap, B&B alone: {_summary(rows, 'before')}; with the hull bound: "
          f"{_summary(rows, 'after')}; the best plan's, with it: {_summary(rows, 'best_after')}")
    return rows


if __name__ == "__main__":
    main()
