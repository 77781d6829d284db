"""Four certifiers on the smallest windows: the branch and bound on the controls, SCIP, MAiNGO and
Gurobi (where the window fits its pip licence), each warm-started with the heuristic's plan.

Run: ``python -m benchmarks.bench_certifiers [--time-limit S] [--library DIR] [--windows NAMES]``

Windows (one UAV, H = 1): ``hidden`` — the UAV behind the one-building world's building at every
reachable point, so the optimum is the no-information objective (known analytically); ``tiny`` —
the same world's step-3 window with one target; ``later`` — its step-6 window; and, with
``--library``, each H = 1 instance of the library (``models/instances``; the exported relaxation).
MAiNGO runs on the tightened model with the explicit covariance update and on the tightened model
with the inverse update (``FormulationOptions.covariance``); SCIP on the tightened model.

Per window and method: the certified bound, its gap to the best plan any method found, the
termination, wall time and nodes. The table is what docs/results.md quotes.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from minlp_track import load_scenario
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.results import MethodResult, relative_gap
from minlp_track.exact.solvers.scip import solve_scip
from minlp_track.examples import hidden_window, synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.window import Window, load_window

from .harness import machine

ROOT = Path(__file__).resolve().parents[1]


def _one_target(w: Window) -> Window:
    return replace(w, target_names=w.target_names[:1], track_mean=w.track_mean[:1], track_cov=w.track_cov[:1])


def windows(library: Path | None) -> dict[str, Window]:
    world = load_scenario(ROOT / "models" / "scenarios" / "one_building.toml")
    tiny = _one_target(synthetic_window(world, 1, 3, LoopOptions(horizon_steps=1)))
    out = {"hidden": hidden_window(tiny), "tiny": tiny,
           "later": _one_target(synthetic_window(world, 1, 6, LoopOptions(horizon_steps=1)))}
    if library is not None:
        from minlp_track.studies.export import exported_relaxation

        for f in sorted(library.glob("*_h1_*.window.json")):
            out[f.name.removesuffix(".window.json")] = exported_relaxation(load_window(f))
    return out


def certify(w: Window, time_limit_s: float) -> list[MethodResult]:
    from minlp_track.exact.results import from_plan
    from minlp_track.exact.solvers.gurobi import gurobi_available, solve_gurobi
    from minlp_track.exact.solvers.maingo import solve_maingo

    plan = NelderMeadPlanner().plan(w, np.random.default_rng(0))
    start = plan.controls if plan.feasible else None
    rows = [from_plan(plan), branch_and_bound(w, time_limit_s, 1e-4, start)[0],
            solve_scip(w, time_limit_s, warm_start=start),
            solve_maingo(w, time_limit_s, warm_start=start, covariance="explicit"),
            solve_maingo(w, time_limit_s, warm_start=start, covariance="inverse")]
    if gurobi_available():
        rows.append(solve_gurobi(w, time_limit_s, warm_start=start))
    return rows


def table(results: dict[str, list[MethodResult]]) -> list[tuple[str, ...]]:
    out = [("window", "method", "certified bound", "gap to best plan", "termination", "wall", "nodes")]
    for name, rows in results.items():
        best = min((r.objective for r in rows if r.has_plan and r.objective is not None), default=None)
        for r in rows[1:]:
            bound = r.bound if r.bound_certified else None
            gap = relative_gap(best, bound)
            out.append((name, r.name, "-" if bound is None else f"{bound:.6g}",
                        "-" if gap is None else f"{100 * gap:.3g} %",
                        str(r.termination),
                        f"{r.wall_s:.1f} s", "-" if r.nodes is None else str(r.nodes)))
    return out


def main(argv: Sequence[str] | None = None) -> list[tuple[str, ...]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--time-limit", type=float, default=60.0, help="per method, s (default 60)")
    ap.add_argument("--library", type=Path, default=None, help="also the H = 1 instances of DIR")
    ap.add_argument("--windows", default=None, help="only these windows, comma separated")
    args = ap.parse_args(argv)
    chosen = windows(args.library)
    if args.windows is not None:
        names = args.windows.split(",")
        unknown = [n for n in names if n not in chosen]
        if unknown:
            ap.error(f"--windows: {', '.join(unknown)} unknown (have {', '.join(chosen)})")
        chosen = {n: chosen[n] for n in names}
    results: dict[str, Any] = {}
    for name, w in chosen.items():
        results[name] = certify(w, args.time_limit)
    rows = table(results)
    print(f"## Certifiers on the smallest windows\n\nmachine: {machine()}; time limit "
          f"{args.time_limit:g} s per method\n")
    print("| " + " | ".join(rows[0]) + " |")
    print("|" + "---|" * len(rows[0]))
    for r in rows[1:]:
        print("| " + " | ".join(r) + " |")
    return rows


if __name__ == "__main__":
    main()
