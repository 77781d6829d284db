"""What the bad windows of a census have in common: the table behind the findings in docs/results.md.

Run: ``python -m benchmarks.census_findings census.nc [--planner heuristic] [--bad 0.05]``

Each finished window is re-evaluated (its stored JSON, the stored plans) and put in one of three
classes by the planner's *proved* excess over the best plan any method found for it (a lower bound
on its distance to the optimum): ``bad`` (excess above ``--bad``), ``good`` (at most 1 %), and the
rest. Per class: windows, mean UAVs and targets in the window, the share of windows at step 0 (no
shared plans to warm-start from), and — comparing the planner's plan with the best known one —
the share where the best plan has more (UAV, step, target) sightings, where it sees a target the
planner's plan never sees, and the mean of the largest position variance (m²) among the targets
in the window's picture.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from typing import Any

import numpy as np

from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import window_from_dict
from minlp_track.studies.census import open_census


def _features(ds: Any, at: tuple[int, ...], p: int) -> dict[str, float]:
    w = window_from_dict(json.loads(str(ds["window_json"].values[at])))
    n_u, n_h = w.n_uavs, w.horizon_steps
    plans = ds["plan_controls"].values[at][:, :n_u, :n_h]  # (planner, U, H, 2)
    objs = ds["objective"].values[at].copy()
    objs[ds["feasible"].values[at] == 0] = np.inf
    candidates = [plans[q] for q in range(len(objs))] + [ds["bnb_controls"].values[at][:n_u, :n_h]]
    values = [*objs, ds["bnb_objective"].values[at]]
    best = candidates[int(np.nanargmin(values))]
    seen_p = evaluate(w, plans[p]).psi[0].sum(axis=(0, 1))  # (J,)
    seen_b = evaluate(w, best).psi[0].sum(axis=(0, 1))
    var = np.max(w.track_cov[:, [0, 1], [0, 1]], axis=1) if w.n_targets else np.zeros(1)
    return {"uavs": n_u, "targets": w.n_targets, "step0": float(w.step == 0),
            "more": float(seen_b.sum() > seen_p.sum()), "new": float(np.any((seen_p == 0) & (seen_b > 0))),
            "var": float(var.max())}


def main(argv: Sequence[str] | None = None) -> dict[str, list[dict[str, float]]]:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.census_findings")
    ap.add_argument("census")
    ap.add_argument("--planner", default=None, help="a planner of the census (default: the flown one)")
    ap.add_argument("--bad", type=float, default=0.05)
    args = ap.parse_args(argv)
    ds = open_census(args.census)
    names = [str(v) for v in ds["planner"].values]
    p = names.index(args.planner) if args.planner else 0
    excess = ds["excess"].values[..., p]
    classes: dict[str, list[dict[str, float]]] = {"bad": [], "middle": [], "good": []}
    for at in zip(*np.nonzero(ds["done"].values.astype(bool)), strict=True):
        e = excess[at]
        key = "bad" if not np.isfinite(e) or e > args.bad else ("good" if e <= 0.01 else "middle")
        classes[key].append(_features(ds, at, p))
    print(f"## What the windows where {names[p]} is proved poor have in common ({args.census})\n")
    print("| windows | count | mean UAVs | mean targets | at step 0 | best plan sees more | best plan sees a "
          "target the plan never sees | largest position variance in the picture, mean (m²) |")
    print("|---|---|---|---|---|---|---|---|")
    labels = {"bad": f"excess > {100 * args.bad:g} %", "middle": f"1–{100 * args.bad:g} %", "good": "≤ 1 %"}
    for key, rows in classes.items():
        if not rows:
            continue
        m = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
        print(f"| {labels[key]} | {len(rows)} | {m['uavs']:.2f} | {m['targets']:.2f} | "
              f"{100 * m['step0']:.0f} % | {100 * m['more']:.0f} % | {100 * m['new']:.0f} % | "
              f"{m['var']:.0f} |")
    return classes


if __name__ == "__main__":
    main()
