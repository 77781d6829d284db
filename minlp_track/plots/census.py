"""Figures of a census (:mod:`minlp_track.studies.census`): the distribution of certified gaps per number
of UAVs in the window (one panel per horizon), gap against the window's number of controls, and
the worst windows on the map with the plans of the flown planner and of the branch and bound and
the sight lines each plan gets."""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import check_outputs
from .loop import _agg, _draw_buildings, _plural, _save

#: Gaps are drawn on a log axis from here (a window proved optimal has gap 0, drawn here).
GAP_FLOOR = 1e-5
#: How many of the worst windows are drawn.
WORST_WINDOWS = 4


def _gaps(ds: Any, h: int, p: int, name: str = "gap") -> tuple[NDArray[np.float64], NDArray[np.int64],
                                                                  NDArray[np.int64]]:
    """Finished windows of horizon index ``h``: planner ``p``'s certified gap (or ``name``, e.g.
    its proved excess; inf without a plan), UAVs in the window, controls."""
    done = ds["done"].values[h].astype(bool)
    g = ds[name].values[h, ..., p][done]
    return (np.where(np.isfinite(g), g, np.inf), ds["window_uavs"].values[h][done].astype(np.int64),
            ds["controls"].values[h][done].astype(np.int64))


#: The distribution figure's rows: variable, axis label, what it bounds.
_ROWS = (("gap", "certified gap (objective − bound) / objective",
          "upper bound on the distance to the optimum"),
         ("excess", "proved excess (objective − best plan found) / objective",
          "lower bound on the distance to the optimum"))


def _ecdf_figure(ds: Any) -> Any:
    plt = _agg()
    horizons = ds["horizon"].values
    fig, axes = plt.subplots(2, len(horizons), figsize=(5.4 * len(horizons), 8.0), squeeze=False)
    for row, (name, label, meaning) in enumerate(_ROWS):
        for h, horizon in enumerate(horizons):
            ax = axes[row, h]
            for p, planner in enumerate(ds["planner"].values):
                gap, n_uav, _ = _gaps(ds, h, p, name)
                for n in sorted(set(n_uav.tolist())):
                    g = np.sort(np.maximum(gap[n_uav == n], GAP_FLOOR))
                    share = np.arange(1, len(g) + 1) / len(g)
                    ax.step(np.concatenate([[GAP_FLOOR], g]), np.concatenate([[0.0], share]), where="post",
                            color=f"C{n - 1}", ls="-" if p == 0 else "--",
                            label=f"{_plural(n)} in window ({len(g)}), {planner}")
            for level in (0.01, 0.05, 0.10):
                ax.axvline(level, color="0.7", lw=0.8, zorder=0)
            ax.set_xscale("log")
            ax.set_ylim(0, 1.02)
            ax.set_xlabel(f"{label}\n({meaning}; {GAP_FLOOR:g} or less drawn at {GAP_FLOOR:g})", fontsize=8)
            ax.set_ylabel("share of windows with at most this")
            ax.set_title(f"H = {int(horizon)}: {label.split(' (')[0]}, the loop's windows", fontsize=9)
            ax.legend(fontsize=6, loc="lower right")
    return fig


def _controls_figure(ds: Any) -> Any:
    plt = _agg()
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    markers = "os^Dv"
    for h, horizon in enumerate(ds["horizon"].values):
        gap, n_uav, controls = _gaps(ds, h, 0)
        for n in sorted(set(n_uav.tolist())):
            sel = (n_uav == n) & np.isfinite(gap)
            ax.scatter(controls[sel], np.maximum(gap[sel], GAP_FLOOR), s=14, color=f"C{n - 1}",
                       marker=markers[h % len(markers)], alpha=0.7,
                       label=f"H = {int(horizon)}, {_plural(n)} in window")
    ax.set_yscale("log")
    ax.axhline(0.01, color="0.7", lw=0.8, zorder=0)
    ax.set_xlabel("controls in the window (free speeds and heading changes)")
    ax.set_ylabel(f"certified gap of {ds['planner'].values[0]}")
    ax.set_title("Certified gap against the window's size")
    ax.legend(fontsize=7)
    return fig


def worst_windows(ds: Any, count: int = WORST_WINDOWS, by: str = "excess") -> list[tuple[int, ...]]:
    """Indices ``(h, uavs, run, step, owner)`` of the finished windows where the flown planner is
    worst by ``by`` — its proved excess (default: the plans proved poorest) or its certified gap
    (the windows whose bound stays most open) — worst first."""
    gap = np.where(ds["done"].values.astype(bool), ds[by].values[..., 0], -np.inf)
    gap = np.where(np.isnan(gap), -np.inf, gap)
    order = np.argsort(-gap, axis=None, kind="stable")[:count]
    return [tuple(int(i) for i in np.unravel_index(k, gap.shape)) for k in order
            if np.isfinite(gap.ravel()[k])]


def _draw_plan(ax: Any, window: Any, controls: NDArray[np.float64], colour: str, label: str) -> None:
    from ..problem.objective import evaluate

    ev = evaluate(window, controls)
    xy, psi = ev.xy[0], ev.psi[0]  # (U, H+1, 2), (U, H, J)
    targets = window.predicted_xyz  # (J, H+1, 3): where the window expects the targets
    for a in range(window.n_uavs):
        ax.plot(xy[a, :, 0], xy[a, :, 1], "-o", color=colour, ms=2.5, lw=1.6, zorder=6,
                label=label if a == 0 else None)
        for k, j in zip(*np.nonzero(psi[a]), strict=True):  # measurement k is taken at sample k + 1
            ax.plot([xy[a, k + 1, 0], targets[j, k + 1, 0]], [xy[a, k + 1, 1], targets[j, k + 1, 1]], ":",
                    color=colour, lw=0.8, zorder=5)


def _window_panel(ax: Any, scenario: Any, ds: Any, at: tuple[int, ...]) -> None:
    from ..problem.window import window_from_dict

    window = window_from_dict(json.loads(str(ds["window_json"].values[at])), "<census window>")
    _draw_buildings(scenario, ax, None)
    n_u, n_h = window.n_uavs, window.horizon_steps
    plan = ds["plan_controls"].values[(*at, 0)][:n_u, :n_h]
    names = [*(str(v) for v in ds["planner"].values), "branch and bound"]
    values = np.where(ds["feasible"].values[at] == 1, ds["objective"].values[at], np.inf)
    values = np.append(values, ds["bnb_objective"].values[at])
    k = int(np.nanargmin(values))
    best = (ds["plan_controls"].values[(*at, k)] if k < len(names) - 1 else ds["bnb_controls"].values[at])
    targets = window.predicted_xyz
    for j, name in enumerate(window.target_names):
        ax.plot(targets[j, :, 0], targets[j, :, 1], "-", color="0.2", lw=1.0, zorder=4)
        ax.text(targets[j, -1, 0] + 6, targets[j, -1, 1] + 6, name, fontsize=7, zorder=4)
    _draw_plan(ax, window, plan, "C3", f"{names[0]} plan")
    if k > 0 and np.all(np.isfinite(best[:n_u, :n_h])):
        _draw_plan(ax, window, best[:n_u, :n_h], "C2", f"best plan found ({names[k]})")
    xy = np.array([u.xy_m for u in window.uavs])
    ax.plot(xy[:, 0], xy[:, 1], "k^", ms=6, zorder=7)
    span = np.concatenate([xy, targets.reshape(-1, 3)[:, :2]])
    lo, hi = span.min(axis=0) - 80.0, span.max(axis=0) + 80.0
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    h, c, r, s, o = at
    gap, excess = float(ds["gap"].values[(*at, 0)]), float(ds["excess"].values[(*at, 0)])
    ax.set_title(f"H = {int(ds['horizon'].values[h])}, run {r} of {int(ds['uavs'].values[c])} UAV(s), "
                 f"step {int(ds['step'].values[s])}, UAV {o + 1}: {n_u} in window;\n{names[0]} proved "
                 f"{100 * excess:.1f} % above the best plan, certified gap {100 * gap:.1f} %", fontsize=8)
    ax.legend(fontsize=6, loc="best")


def _worst_figure(ds: Any) -> Any | None:
    from ..world.scenario import scenario_from_dict

    worst = worst_windows(ds)
    if not worst:
        return None
    plt = _agg()
    scenario = scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"]), "<census scenario>")
    cols = min(2, len(worst))
    rows = math.ceil(len(worst) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.5 * cols, 5.0 * rows), squeeze=False)
    for ax, at in zip(axes.ravel(), worst, strict=False):
        _window_panel(ax, scenario, ds, at)
    for ax in axes.ravel()[len(worst):]:
        ax.set_visible(False)
    fig.suptitle(f"Where {ds['planner'].values[0]} is proved poorest: plans (lines), the sight lines they "
                 "get (dotted), predicted targets")
    return fig


#: The files :func:`save_census_figures` may write (a figure with nothing to show is left out).
CENSUS_FIGURES = ("census_gap_distribution.png", "census_gap_vs_controls.png", "census_worst_windows.png")


def save_census_figures(path: str | Path, out_dir: str | Path) -> list[Path]:
    """Write the census's figures (:data:`CENSUS_FIGURES`) into ``out_dir``; returns their paths."""
    from ..studies.census import open_census

    plt = _agg()
    ds = open_census(path)
    out = Path(out_dir)
    check_outputs(out, CENSUS_FIGURES)
    written = []
    for name, make in zip(CENSUS_FIGURES, (_ecdf_figure, _controls_figure, _worst_figure), strict=True):
        fig = make(ds)
        if fig is None:
            continue
        try:
            written.append(_save(fig, out / name))
        finally:
            plt.close(fig)
    return written
