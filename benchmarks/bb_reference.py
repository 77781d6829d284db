"""Node-limited branch-and-bound bounds on the windows of :mod:`benchmarks.bench_gap`, recorded once.

Run: ``python -m benchmarks.bb_reference --record`` (writes ``tests/data/bb_reference.json``) or
``python -m benchmarks.bb_reference`` (recomputes every entry and prints the relative differences).

Why: the branch and bound's box bound and the evaluator were rewritten as compiled kernels; a
rewrite of a bound must not change it. The file holds, for each window of the gap benchmark
(UAVs 1, 2, 3 × H = 1, 2, 3, 5 at step 5 of the default scenario), the window itself (JSON, so
the check does not depend on the closed loop that produced it), a warm start (the heuristic's plan
when it was recorded) and the bound and incumbent the branch and bound reached at a node limit
with ``gap_tol = 0``: bounds that depend on the code, not on the machine's speed. The values in
the committed file were computed by the numpy code before the compiled kernels replaced it;
``tests/methods/test_bb_reference.py`` requires today's code to reproduce them to 1e-9 relative.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from minlp_track import default_scenario
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.window import Window, window_from_dict

from .bench_gap import _window

REFERENCE = Path(__file__).resolve().parent.parent / "tests" / "data" / "bb_reference.json"
NODE_LIMIT = 2000
WINDOWS = (*((n, h, NODE_LIMIT) for n in (1, 2, 3) for h in (1, 2, 3, 5)), (1, 5, 20_000))


def solve(window: Window, warm_start: np.ndarray, node_limit: int, local_search: bool = False
          ) -> tuple[float, float, int]:
    """(bound, incumbent objective, boxes branched) of the node-limited run (without the local
    search and the tangent bound, which the recorded runs predate, unless asked)."""
    res, _ = branch_and_bound(window, time_limit_s=1e9, gap_tol=0.0, warm_start=warm_start,
                              max_nodes=node_limit, local_search=local_search, tangent=local_search)
    return float(res.bound), float(res.objective), int(res.nodes)


def record(path: Path = REFERENCE) -> list[dict[str, Any]]:
    sc = default_scenario()
    entries = []
    for n, h, limit in WINDOWS:
        w = _window(sc, n, h, step=5)
        warm = NelderMeadPlanner().plan(w, np.random.default_rng(0)).controls
        bound, obj, nodes = solve(w, warm, limit)
        entries.append({"uavs": n, "horizon": h, "node_limit": limit, "bound": bound,
                        "objective": obj, "nodes": nodes, "warm_start": warm.tolist(),
                        "window": w.to_dict()})
        print(f"UAVs {n}, H {h}, {limit} boxes: bound {bound:.12g}, incumbent {obj:.12g}, "
              f"{nodes} boxes", flush=True)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"entries": entries}, indent=1), encoding="utf-8")
    return entries


def load(path: Path = REFERENCE) -> list[dict[str, Any]]:
    return list(json.loads(path.read_text(encoding="utf-8"))["entries"])


def check_entry(entry: dict[str, Any]) -> tuple[float, float]:
    """Relative differences (bound, incumbent) of today's code from the recorded entry."""
    w = window_from_dict(entry["window"], "bb_reference.json")
    bound, obj, _ = solve(w, np.asarray(entry["warm_start"]), int(entry["node_limit"]))
    rel = abs(bound - entry["bound"]) / max(abs(entry["bound"]), 1e-300)
    rel_obj = abs(obj - entry["objective"]) / max(abs(entry["objective"]), 1e-300)
    return rel, rel_obj


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bb_reference")
    ap.add_argument("--record", action="store_true", help="recompute and overwrite the reference file")
    args = ap.parse_args(argv)
    if args.record:
        record()
        return
    worst = 0.0
    for e in load():
        rel, rel_obj = check_entry(e)
        worst = max(worst, rel)
        print(f"UAVs {e['uavs']}, H {e['horizon']}: bound differs by {rel:.2e} relative, "
              f"incumbent by {rel_obj:.2e}", flush=True)
    print(f"worst relative bound difference: {worst:.2e} (required <= 1e-9)")


if __name__ == "__main__":
    main()
