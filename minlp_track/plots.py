"""Pictures: the scenario map (the paper's Fig. 2), closed-loop runs, and the experiment's figures.

- :func:`save_scenario_plot` (drawn by :func:`draw_scenario`): buildings, importance contours,
  target routes, optionally UAVs;
- :func:`save_run_plot` and :func:`save_run_animation`: one closed-loop run
  (:class:`~minlp_track.simulation.RunResult`) as a map with, per target, the smallest
  determinant of a fused covariance, and as a GIF;
- :func:`save_experiment_figures` and :func:`save_experiment_animation`: the paper's Figs. 3–9
  from an experiment's NetCDF results, and one of its runs as a GIF.

Every file is written atomically; the format follows the file's suffix.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .fileio import atomic_path
from .importance import gamma

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .dynamics import UavState
    from .scenario import Scenario
    from .simulation import RunResult


def draw_scenario(
    scenario: Scenario, ax: Axes, uav_states: Sequence[UavState] | None = None,
    contours: int = 12,
) -> None:
    """Buildings (grey), γ contours, target routes labelled T1…T6 at their starts, optional UAVs."""
    from matplotlib.patches import Polygon

    (x0, y0), (x1, y1) = scenario.world.extent_m
    gx, gy = np.meshgrid(np.linspace(x0, x1, 181), np.linspace(y0, y1, 171))
    g = gamma(scenario.importance, np.stack([gx, gy], axis=-1))
    cs = ax.contour(gx, gy, g, levels=contours, cmap="viridis", linewidths=0.8)
    ax.clabel(cs, fontsize=6, fmt="%.1e")
    for b in scenario.buildings:
        ax.add_patch(Polygon(b.footprint_m, closed=True, facecolor="0.6", edgecolor="0.3", zorder=2))
        cx, cy = np.mean(b.footprint_m, axis=0)
        ax.text(cx, cy, b.name, ha="center", va="center", fontsize=7, color="white", zorder=3)
    colours = [f"C{k}" for k in range(10)]
    for k, t in enumerate(scenario.targets):
        pts = np.asarray(t.waypoints_m + ((t.waypoints_m[0],) if t.loop else ()))
        c = colours[k % len(colours)]
        ax.plot(pts[:, 0], pts[:, 1], "-", color=c, lw=1.8, zorder=4)
        ax.annotate("", xy=pts[-1], xytext=pts[-2],
                    arrowprops={"arrowstyle": "->", "color": c, "lw": 1.5}, zorder=4)
        ax.plot(*pts[0], "o", color=c, ms=5, zorder=5)
        ax.text(pts[0, 0] + 8, pts[0, 1] + 8, t.name, color=c, fontsize=9, weight="bold", zorder=5)
    if uav_states:
        for s, u in zip(uav_states, scenario.uavs, strict=False):
            ax.plot(*s.xy_m, "k^", ms=7, zorder=6)
            ax.arrow(s.xy_m[0], s.xy_m[1], 30 * np.cos(s.heading_rad), 30 * np.sin(s.heading_rad),
                     head_width=10, color="k", zorder=6)
            ax.text(s.xy_m[0] + 8, s.xy_m[1] - 18, u.name, fontsize=8, zorder=6)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def save_scenario_plot(
    scenario: Scenario, path: str | Path, uav_states: Sequence[UavState] | None = None
) -> Path:
    """Render :func:`draw_scenario` to an image file (format from the suffix), atomically."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 7.0), dpi=120)
    try:
        draw_scenario(scenario, ax, uav_states)
        ax.set_title(f"{scenario.name}: buildings, γ contours, target routes")
        return _save(fig, path)
    finally:
        plt.close(fig)


def _save(fig: Figure, path: str | Path) -> Path:
    """Lay out and write a figure atomically (format from the suffix)."""
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp)
    return Path(path)


def save_run_plot(scenario: Scenario, run: RunResult, path: str | Path) -> Path:
    """Map (buildings, target paths, UAV paths) and, per target, min ``|Σ|`` of fused covariance."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 6), dpi=110)
    try:
        for b in scenario.buildings:
            ax.add_patch(Polygon(b.footprint_m, closed=True, facecolor="0.6", edgecolor="0.3"))
        for j, name in enumerate(run.target_names):
            p = run.target_xy_m[j]
            ax.plot(p[:, 0], p[:, 1], "--", color=f"C{j % 10}", lw=1.2)
            ax.text(p[0, 0] + 6, p[0, 1] + 6, name, color=f"C{j % 10}", fontsize=8, weight="bold")
        for u, name in enumerate(run.uav_names):
            p = run.uav_xy_m[u]
            ax.plot(p[:, 0], p[:, 1], "-", color="k", lw=1.0, alpha=0.4 + 0.6 * (u + 1) / len(run.uav_names))
            ax.plot(*p[0], "k^", ms=6)
            ax.text(p[-1, 0] + 6, p[-1, 1] - 14, name, fontsize=8)
        (x0, y0), (x1, y1) = scenario.world.extent_m
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_title(f"{len(run.uav_names)} UAV(s), seed {run.seed}: paths")
        steps = np.arange(run.min_det.shape[1])
        for j, name in enumerate(run.target_names):
            bx.semilogy(steps, run.min_det[j], color=f"C{j % 10}", label=name)
        bx.set_xlabel("time step")
        bx.set_ylabel("min over UAVs of |Σ| of fused covariance [m⁴]")
        bx.set_title("gaps: no UAV holds a track")
        bx.legend(fontsize=8)
        bx.grid(True, which="both", alpha=0.3)
        return _save(fig, path)
    finally:
        plt.close(fig)


def save_run_animation(scenario: Scenario, run: RunResult, path: str | Path, fps: int = 5) -> Path:
    """A GIF of the run: UAVs, targets, and the sight lines of this step's measurements."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    fig, ax = plt.subplots(figsize=(6.5, 6), dpi=80)
    try:
        draw_scenario(scenario, ax, contours=8)
        uav_dots, = ax.plot([], [], "k^", ms=7, zorder=7)
        tgt_dots, = ax.plot([], [], "ro", ms=5, zorder=7)
        rays = [ax.plot([], [], "-", color="orange", lw=0.8, zorder=6)[0]
                for _ in range(len(run.uav_names) * len(run.target_names))]
        title = ax.set_title("")

        def frame(k: int) -> list[Any]:
            uav_dots.set_data(run.uav_xy_m[:, k, 0], run.uav_xy_m[:, k, 1])
            tgt_dots.set_data(run.target_xy_m[:, k, 0], run.target_xy_m[:, k, 1])
            n = 0
            for u in range(len(run.uav_names)):
                for j in range(len(run.target_names)):
                    line = rays[n]
                    n += 1
                    if run.measured[u, j, k]:
                        line.set_data([run.uav_xy_m[u, k, 0], run.target_xy_m[j, k, 0]],
                                      [run.uav_xy_m[u, k, 1], run.target_xy_m[j, k, 1]])
                    else:
                        line.set_data([], [])
            title.set_text(f"step {k}")
            return [uav_dots, tgt_dots, *rays, title]

        anim = FuncAnimation(fig, frame, frames=run.uav_xy_m.shape[1], blit=False)
        with atomic_path(path) as tmp:
            anim.save(tmp, writer=PillowWriter(fps=fps))
    finally:
        plt.close(fig)
    return Path(path)


def save_experiment_figures(results: str | Path, out_dir: str | Path) -> list[Path]:
    """The paper's Figs. 3–8 (per target) and 9 (all targets): the average over runs of the
    minimum determinant of the fused covariance, one line per number of UAVs, with a band from
    the runs' 25th to 75th percentile; and the scenario map (Fig. 2)."""
    import tomllib

    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    import xarray as xr

    from .scenario import scenario_from_dict

    with xr.open_dataset(results, engine="scipy") as src:
        ds = src.load()
    out = Path(out_dir)
    written = [save_scenario_plot(scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"])),
                                  out / "fig2_scenario.png")]
    done = ds["done"].values.astype(bool)
    md = ds["min_det"].where(xr.DataArray(done, dims=("uavs", "run")))
    steps = ds["step"].values
    panels = [(f"fig{3 + j}_{name}.png", f"target {name}", md.sel(target=name))
              for j, name in enumerate(ds["target"].values)]
    panels.append(("fig9_all_targets.png", "all targets", md.mean(dim="target", skipna=True)))
    for fname, label, arr in panels:
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
        try:
            for c, n in enumerate(ds["uavs"].values):
                runs = arr.isel(uavs=c).values  # (run, step)
                if not np.isfinite(runs).any():
                    continue
                with warnings.catch_warnings():  # steps before any detection are all-NaN
                    warnings.simplefilter("ignore", RuntimeWarning)
                    mean = np.nanmean(runs, axis=0)
                    lo, hi = np.nanpercentile(runs, [25, 75], axis=0)
                ax.semilogy(steps, mean, color=f"C{c}", label=f"{n} UAV(s)")
                ax.fill_between(steps, lo, hi, color=f"C{c}", alpha=0.15)
            ax.set_xlabel("time step")
            ax.set_ylabel("average minimum |Σ| of fused covariance [m⁴]")
            ax.set_title(f"{label}: mean over {int(done.sum(axis=1).max())} runs (band: 25–75 %)")
            if ax.lines:
                ax.legend(fontsize=8)
            else:
                ax.text(0.5, 0.5, "never detected", transform=ax.transAxes, ha="center")
            ax.grid(True, which="both", alpha=0.3)
            written.append(_save(fig, out / fname))
        finally:
            plt.close(fig)
    written.append(save_experiment_animation(ds, out / "run_animation.gif"))
    return written


def save_experiment_animation(ds: Any, path: str | Path, case: int = -1, run: int = 0, fps: int = 4) -> Path:
    """One run of an experiment as a GIF: UAVs, targets, the sight lines of each step's
    measurements, and 2-σ ellipses of the best fused track of each target."""
    import tomllib

    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Ellipse

    from .scenario import scenario_from_dict

    sc = scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"]))
    n_uav = int(ds["uavs"].values[case])
    uav = ds["uav_xy_m"].values[case, run, :n_uav]  # (U, K, 2)
    tgt = ds["target_xy_m"].values  # (J, K, 2)
    meas = ds["measured"].values[case, run, :n_uav]  # (U, J, K)
    mean = ds["best_track_xy_m"].values[case, run]  # (J, K, 2)
    cov = ds["best_track_cov_m2"].values[case, run]  # (J, K, 2, 2)
    fig, ax = plt.subplots(figsize=(6.5, 6), dpi=80)
    try:
        draw_scenario(sc, ax, contours=8)
        uav_dots, = ax.plot([], [], "k^", ms=7, zorder=7)
        tgt_dots, = ax.plot([], [], "ro", ms=5, zorder=7)
        rays = [ax.plot([], [], "-", color="orange", lw=0.8, zorder=6)[0] for _ in range(meas[:, :, 0].size)]
        ellipses = [Ellipse((0, 0), 0, 0, fill=False, color=f"C{j % 10}", lw=1.2, zorder=8)
                    for j in range(tgt.shape[0])]
        for e in ellipses:
            ax.add_patch(e)
        title = ax.set_title("")

        def frame(k: int) -> list[Any]:
            uav_dots.set_data(uav[:, k, 0], uav[:, k, 1])
            tgt_dots.set_data(tgt[:, k, 0], tgt[:, k, 1])
            for n, (u, j) in enumerate(np.ndindex(meas.shape[0], meas.shape[1])):
                if meas[u, j, k]:
                    rays[n].set_data([uav[u, k, 0], tgt[j, k, 0]], [uav[u, k, 1], tgt[j, k, 1]])
                else:
                    rays[n].set_data([], [])
            for j, e in enumerate(ellipses):
                c = cov[j, k]
                if not np.all(np.isfinite(c)):
                    e.set_visible(False)
                    continue
                vals, vecs = np.linalg.eigh(c)
                e.set_visible(True)
                e.set_center(mean[j, k])
                e.set_width(4 * np.sqrt(max(vals[1], 0.0)))
                e.set_height(4 * np.sqrt(max(vals[0], 0.0)))
                e.set_angle(float(np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1]))))
            title.set_text(f"{n_uav} UAV(s), run {run}, step {k}")
            return [uav_dots, tgt_dots, *rays, *ellipses, title]

        anim = FuncAnimation(fig, frame, frames=tgt.shape[1], blit=False)
        with atomic_path(path) as tmp:
            anim.save(tmp, writer=PillowWriter(fps=fps))
    finally:
        plt.close(fig)
    return Path(path)
