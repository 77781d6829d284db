"""Pictures: the scenario map (the paper's Fig. 2), closed-loop runs, and the experiment's figures.

- :func:`save_scenario_plot` (drawn by :func:`draw_scenario`): buildings, importance contours
  (labels placed off the buildings), importance means, target routes, optionally UAVs, and a
  legend;
- :func:`save_run_plot` and :func:`save_run_animation`: one closed-loop run
  (:class:`~minlp_track.loop.simulation.RunResult`) as a map (paths with start and end markers and a
  legend) with, per target, the smallest determinant of a fused covariance, and as a GIF (each
  UAV labelled with its name);
- :func:`save_experiment_figures` and :func:`save_experiment_animation`: the paper's Figs. 3–9
  from an experiment's NetCDF results, and one of its runs as a GIF.

The experiment's figures split the paper's metric in its two parts, which an average over runs
mixes: the median (band: 25th–75th percentile) of the determinant over the runs that hold a track
at the step, and below it the share of lost tracks (the metric's ``large_det_m4``). Each legend
entry states ``n``, how many runs (Fig. 9: run × target tracks) contribute at a step; UAV counts
with nothing to draw are named in the legend ("4 UAVs: never detected").

Every file is written atomically; the format follows the file's suffix.
"""

from __future__ import annotations

import json
import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import atomic_path, check_outputs
from ..world.geometry import footprint_distances
from ..world.importance import gamma

if TYPE_CHECKING:
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.contour import ContourSet
    from matplotlib.figure import Figure
    from matplotlib.text import Text

    from ..loop.simulation import RunResult
    from ..world.dynamics import UavState
    from ..world.entities import Building, Scenario, Target

#: Base font size (points) of the GIFs: readable at their saved size of about 650 pixels.
GIF_FONT_PT = 12.0
#: gid of the γ contour labels (so that tests and callers can find them).
GAMMA_LABEL_GID = "gamma-label"


def _agg() -> Any:
    """pyplot on the Agg backend (unless one is already chosen)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def _plural(n: int) -> str:
    return f"{n} UAV" if n == 1 else f"{n} UAVs"


# ----------------------------------------------------------------------------------------------
# The scenario map
# ----------------------------------------------------------------------------------------------


def _draw_buildings(scenario: Scenario, ax: Axes, names_pt: float | None) -> None:
    from matplotlib.patches import Polygon

    for b in scenario.buildings:
        ax.add_patch(Polygon(b.footprint_m, closed=True, facecolor="0.6", edgecolor="0.3", zorder=2))
        if names_pt:
            cx, cy = np.mean(b.footprint_m, axis=0)
            ax.text(cx, cy, b.name, ha="center", va="center", fontsize=names_pt, color="white", zorder=3)


def _route(t: Target) -> NDArray[np.float64]:
    return np.asarray(t.waypoints_m + ((t.waypoints_m[0],) if t.loop else ()), dtype=float)


def _draw_map(
    scenario: Scenario, ax: Axes, uav_states: Sequence[UavState] | None, contours: int, font: float,
) -> tuple[ContourSet, list[Artist]]:
    """Everything of :func:`draw_scenario` but the contour labels; returns the contours and the
    legend's handles."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    (x0, y0), (x1, y1) = scenario.world.extent_m
    gx, gy = np.meshgrid(np.linspace(x0, x1, 181), np.linspace(y0, y1, 171))
    g = gamma(scenario.importance, np.stack([gx, gy], axis=-1))
    cs = ax.contour(gx, gy, g, levels=contours, cmap="viridis", linewidths=0.8, zorder=1.5)
    _draw_buildings(scenario, ax, 0.8 * font)
    mu = np.asarray(scenario.importance.means_m, dtype=float)
    star = min(1.3 * font, 11.0)
    ax.plot(mu[:, 0], mu[:, 1], "*", color="gold", mec="k", mew=0.8, ms=star, zorder=4.5)
    handles: list[Artist] = [
        Patch(facecolor="0.6", edgecolor="0.3", label="building"),
        Line2D([], [], color=tuple(_rgba(cs)[len(_rgba(cs)) // 2]), lw=0.8, label="γ contour [1/m²]"),
        Line2D([], [], ls="none", marker="*", color="gold", mec="k", ms=star,
               label="importance mean μ"),
    ]
    for k, t in enumerate(scenario.targets):
        pts = _route(t)
        c = f"C{k % 10}"
        ax.plot(pts[:, 0], pts[:, 1], "-", color=c, lw=1.8, zorder=4)
        ax.annotate("", xy=pts[-1], xytext=pts[-2],
                    arrowprops={"arrowstyle": "->", "color": c, "lw": 1.5}, zorder=4)
        ax.plot(*pts[0], "o", color=c, ms=0.6 * font, zorder=5)
        ax.text(pts[0, 0] + 8, pts[0, 1] + 8, t.name, color=c, fontsize=font, weight="bold", zorder=5)
        handles.append(Line2D([], [], color=c, lw=1.8, label=f"{t.name} route"))
    handles.append(Line2D([], [], ls="none", marker="o", color="0.3", ms=0.6 * font,
                          label="target start (arrow: direction)"))
    if uav_states:
        for s, u in zip(uav_states, scenario.uavs, strict=False):
            ax.plot(*s.xy_m, "k^", ms=0.8 * font, zorder=6)
            ax.arrow(s.xy_m[0], s.xy_m[1], 30 * np.cos(s.heading_rad), 30 * np.sin(s.heading_rad),
                     head_width=10, color="k", zorder=6)
            ax.text(s.xy_m[0] + 8, s.xy_m[1] - 18, u.name, fontsize=0.9 * font, zorder=6)
        handles.append(Line2D([], [], ls="none", marker="^", color="k", ms=0.8 * font,
                              label="UAV start (arrow: heading)"))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]", fontsize=font)
    ax.set_ylabel("y [m]", fontsize=font)
    ax.tick_params(labelsize=0.9 * font)
    return cs, handles


def _rgba(cs: ContourSet) -> NDArray[np.float64]:
    """``(levels, 4)``: the contour lines' colours."""
    return np.atleast_2d(np.asarray(cs.get_edgecolor(), dtype=float))


def _label_boxes(centres: NDArray[np.float64], angles: NDArray[np.float64], w: float,
                 h: float) -> NDArray[np.float64]:
    """``(N, 4, 2)``: the corners (counter-clockwise) of ``w × h`` boxes centred at ``centres
    (N, 2)``, turned by ``angles (N,)`` (radians)."""
    u = np.stack([np.cos(angles), np.sin(angles)], axis=-1)[:, None, :] * (w / 2)
    v = np.stack([-np.sin(angles), np.cos(angles)], axis=-1)[:, None, :] * (h / 2)
    signs = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])[None, :, :, None]
    return np.asarray(centres[:, None, :] + signs[:, :, 0] * u + signs[:, :, 1] * v)


def _boxes_hit(boxes: NDArray[np.float64], polygon: NDArray[np.float64],
               tol: float = 1e-9) -> NDArray[np.bool_]:
    """``(N,)``: whether each box ``(N, 4, 2)`` and a convex polygon (or a segment, two points)
    share interior points (separating-axis test; touching is not a hit)."""
    e = np.roll(polygon, -1, axis=0) - polygon
    normals = np.stack([e[:, 1], -e[:, 0]], axis=1)
    normals = normals[np.hypot(normals[:, 0], normals[:, 1]) > 0]
    axes = np.concatenate([np.broadcast_to(normals, (len(boxes), *normals.shape)),
                           boxes[:, [1, 3]] - boxes[:, [0, 0]]], axis=1)  # (N, A, 2)
    pb = np.einsum("nvi,nai->nav", boxes, axes)
    pp = np.einsum("vi,nai->nav", polygon, axes)
    apart = (pb.max(-1) <= pp.min(-1) + tol) | (pp.max(-1) <= pb.min(-1) + tol)
    return np.asarray(~apart.any(axis=-1))


def _boxes_cover(boxes: NDArray[np.float64], points: NDArray[np.float64]) -> NDArray[np.int64]:
    """``(N,)``: how many of ``points (P, 2)`` lie inside each box ``(N, 4, 2)``."""
    if not len(points):
        return np.zeros(len(boxes), dtype=np.int64)
    u, v = boxes[:, 1] - boxes[:, 0], boxes[:, 3] - boxes[:, 0]
    rel = points[None, :, :] - boxes[:, None, 0]
    a = np.einsum("npi,ni->np", rel, u) / np.einsum("ni,ni->n", u, u)[:, None]
    b = np.einsum("npi,ni->np", rel, v) / np.einsum("ni,ni->n", v, v)[:, None]
    return np.asarray(((a > 0) & (a < 1) & (b > 0) & (b < 1)).sum(axis=1))


def _spots_along(line: NDArray[np.float64], w: float, step: float) -> tuple[NDArray[np.float64],
                                                                           NDArray[np.float64]]:
    """Candidate label centres ``(N, 2)`` along a polyline and the angle ``(N,)`` (radians, kept
    upright) of the chord of length ``w`` around each."""
    seg = np.hypot(*np.diff(line, axis=0).T)
    keep = np.concatenate([[True], seg > 0])
    line = line[keep]
    s = np.concatenate([[0.0], np.cumsum(seg[seg > 0])])
    if len(line) < 2 or s[-1] < 1.5 * w:
        return np.zeros((0, 2)), np.zeros(0)
    t = np.arange(w / 2, s[-1] - w / 2 + 1e-9, step)

    def at(q: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.stack([np.interp(q, s, line[:, 0]), np.interp(q, s, line[:, 1])], axis=-1)

    d = at(t + w / 2) - at(t - w / 2)
    angle = (np.arctan2(d[:, 1], d[:, 0]) + np.pi / 2) % np.pi - np.pi / 2
    return at(t), angle


@dataclass
class _LabelObstacles:
    """What a contour label must not cover (buildings, other labels, the axes' edge, markers and
    text anchors already drawn, with a margin) and what it should avoid (target routes)."""

    buildings: Sequence[Building]
    limits: tuple[float, float, float, float]
    segments: list[NDArray[np.float64]]
    points: NDArray[np.float64]
    boxes: list[NDArray[np.float64]]

    def choose(self, centres: NDArray[np.float64], angles: NDArray[np.float64], w: float,
               h: float) -> int | None:
        """The best admissible candidate, or None: clear of buildings, away from other labels,
        off the routes."""
        boxes = _label_boxes(centres, angles, w, h)
        x0, x1, y0, y1 = self.limits
        ok = ((boxes[..., 0].min(-1) >= x0) & (boxes[..., 0].max(-1) <= x1)
              & (boxes[..., 1].min(-1) >= y0) & (boxes[..., 1].max(-1) <= y1))
        for poly in [np.asarray(b.footprint_m, dtype=float) for b in self.buildings] + self.boxes:
            ok &= ~_boxes_hit(boxes, poly)
        ok &= _boxes_cover(_label_boxes(centres, angles, w + h, 2 * h), self.points) == 0
        if not ok.any():
            return None
        radius = math.hypot(w, h) / 2
        clearance = np.full(len(centres), 2 * h)
        if self.buildings:
            clearance = np.minimum(footprint_distances(centres, self.buildings).min(axis=1) - radius, 2 * h)
        spread = np.full(len(centres), 6 * radius)
        for b in self.boxes:
            spread = np.minimum(spread, np.hypot(*(centres - b.mean(axis=0)).T))
        crosses = np.zeros(len(centres), dtype=bool)
        for seg in self.segments:
            crosses |= _boxes_hit(boxes, seg)
        score = clearance + 0.5 * spread - 4 * h * crosses
        return int(np.argmax(np.where(ok, score, -np.inf)))


def _measure(ax: Axes, text: str, fontsize: float, weight: str = "normal") -> tuple[float, float]:
    """Width and height in data units of ``text`` at ``fontsize`` (unrotated), with the axes'
    current layout (equal aspect assumed)."""
    probe = ax.text(0.0, 0.0, text, fontsize=fontsize, weight=weight)
    ext = probe.get_window_extent()
    probe.remove()
    per_px = ax.transData.inverted().transform([(0.0, 0.0), (1.0, 1.0)])
    sx, sy = abs(per_px[1, 0] - per_px[0, 0]), abs(per_px[1, 1] - per_px[0, 1])
    return ext.width * sx, ext.height * sy


def _drawn_points(ax: Axes) -> NDArray[np.float64]:
    """Markers, text anchors and arrows already in the axes (contour labels should not cover them)."""
    from matplotlib.patches import FancyArrow

    pts = [np.asarray(line.get_xydata(), dtype=float).reshape(-1, 2) for line in ax.get_lines()
           if line.get_marker() not in (None, "None", "", " ")]
    pts += [np.asarray([t.get_position()], dtype=float) for t in ax.texts if t.get_gid() != GAMMA_LABEL_GID]
    pts += [np.asarray(p.get_xy(), dtype=float) for p in ax.patches if isinstance(p, FancyArrow)]
    out = np.concatenate(pts) if pts else np.zeros((0, 2))
    return out[np.all(np.isfinite(out), axis=1)]


def place_contour_labels(scenario: Scenario, ax: Axes, cs: ContourSet, fontsize: float = 6.5) -> list[Text]:
    """Label each γ contour once per line piece where the label's box covers no building, no
    other label and stays in the axes (preferring spots clear of buildings and off the target
    routes and markers). Uses the axes' current layout: call it after the figure's layout is final."""
    ax.apply_aspect()
    x0, x1 = sorted(ax.get_xlim())
    y0, y1 = sorted(ax.get_ylim())
    segments = [r[i:i + 2] for r in (_route(t) for t in scenario.targets) for i in range(len(r) - 1)]
    obstacles = _LabelObstacles(scenario.buildings, (x0, x1, y0, y1), segments, _drawn_points(ax), [])
    colours = _rgba(cs)
    texts: list[Text] = []
    for i, (level, path) in enumerate(zip(cs.levels, cs.get_paths(), strict=False)):
        label = f"{level:.1e}"
        tw, th = _measure(ax, label, fontsize)
        w, h = 1.25 * tw, 1.4 * th
        for line in path.to_polygons(closed_only=False):
            centres, angles = _spots_along(np.asarray(line, dtype=float), w, h / 2)
            k = obstacles.choose(centres, angles, w, h) if len(centres) else None
            if k is None:
                continue  # no room on this piece: better no label than one on a building
            obstacles.boxes.append(_label_boxes(centres[k:k + 1], angles[k:k + 1], w, h)[0])
            colour = tuple(0.6 * np.asarray(colours[i % len(colours)][:3]))
            texts.append(ax.text(
                centres[k, 0], centres[k, 1], label, rotation=math.degrees(angles[k]), rotation_mode="anchor",
                ha="center", va="center", fontsize=fontsize, color=colour, zorder=3.5, gid=GAMMA_LABEL_GID,
                bbox={"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.75}))
    return texts


def draw_scenario(
    scenario: Scenario, ax: Axes, uav_states: Sequence[UavState] | None = None,
    contours: int = 12,
) -> list[Artist]:
    """Buildings (grey), γ contours (labels off the buildings), importance means (stars), target
    routes labelled T1…T6 at their starts, optional UAVs. Returns the legend's handles (the
    caller decides where the legend goes). Labels are placed for the axes' current layout."""
    cs, handles = _draw_map(scenario, ax, uav_states, contours, font=9.0)
    place_contour_labels(scenario, ax, cs)
    return handles


def _scenario_figure(scenario: Scenario, uav_states: Sequence[UavState] | None = None) -> Figure:
    """The scenario map with its legend right of the map; contour labels placed after the layout."""
    plt = _agg()
    fig, ax = plt.subplots(figsize=(10.0, 7.0), dpi=120)
    cs, handles = _draw_map(scenario, ax, uav_states, 12, font=9.0)
    ax.set_title(f"{scenario.name}: buildings, γ contours, target routes")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
              fontsize=8.5, title="legend", title_fontsize=9)
    fig.tight_layout()
    place_contour_labels(scenario, ax, cs)
    return fig


def save_scenario_plot(
    scenario: Scenario, path: str | Path, uav_states: Sequence[UavState] | None = None
) -> Path:
    """Render the scenario map (:func:`draw_scenario` and a legend) to an image file (format from
    the suffix), atomically."""
    plt = _agg()
    fig = _scenario_figure(scenario, uav_states)
    try:
        return _save(fig, path)
    finally:
        plt.close(fig)


def _save(fig: Figure, path: str | Path) -> Path:
    """Lay out and write a figure atomically (format from the suffix)."""
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp)
    return Path(path)


# ----------------------------------------------------------------------------------------------
# One run: map and GIF
# ----------------------------------------------------------------------------------------------


def _run_map(scenario: Scenario, run: RunResult, ax: Axes) -> None:
    """Buildings, target and UAV paths with start and end markers, names, and a legend below."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    _draw_buildings(scenario, ax, 7.0)
    for j, name in enumerate(run.target_names):
        p, c = run.target_xy_m[j], f"C{j % 10}"
        ax.plot(p[:, 0], p[:, 1], "--", color=c, lw=1.2, zorder=3)
        ax.plot(*p[0], "o", color=c, ms=5, zorder=4, gid=f"target-start:{name}")
        ax.plot(*p[-1], "X", color=c, mec="k", mew=0.5, ms=8, zorder=4, gid=f"target-end:{name}")
        ax.text(p[0, 0] + 6, p[0, 1] + 6, name, color=c, fontsize=8, weight="bold", zorder=5)
    n_uav = len(run.uav_names)
    for u, name in enumerate(run.uav_names):
        p = run.uav_xy_m[u]
        ax.plot(p[:, 0], p[:, 1], "-", color="k", lw=1.0, alpha=0.4 + 0.6 * (u + 1) / n_uav, zorder=5)
        ax.plot(*p[0], "k^", ms=6, zorder=6, gid=f"uav-start:{name}")
        ax.plot(*p[-1], "s", color="k", mfc="white", mew=1.2, ms=6, zorder=6, gid=f"uav-end:{name}")
        ax.text(p[-1, 0] + 8, p[-1, 1] - 16, name, fontsize=8, weight="bold", zorder=6)
    handles = [
        Line2D([], [], color="k", lw=1.0, label="UAV path"),
        Line2D([], [], ls="none", marker="^", color="k", ms=6, label="UAV start"),
        Line2D([], [], ls="none", marker="s", color="k", mfc="white", mew=1.2, ms=6, label="UAV end (name)"),
        Line2D([], [], ls="--", color="0.35", lw=1.2, label="target path (colour per target)"),
        Line2D([], [], ls="none", marker="o", color="0.35", ms=5, label="target start (name)"),
        Line2D([], [], ls="none", marker="X", color="0.35", mec="k", mew=0.5, ms=8, label="target end"),
        Patch(facecolor="0.6", edgecolor="0.3", label="building"),
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=4, fontsize=8)
    (x0, y0), (x1, y1) = scenario.world.extent_m
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{_plural(n_uav)}, seed {run.seed}: paths over {run.uav_xy_m.shape[1] - 1} steps")


def _run_figure(scenario: Scenario, run: RunResult) -> Figure:
    """The map of :func:`_run_map` and, per target, min ``|Σ|`` of the fused covariance."""
    from matplotlib.ticker import MaxNLocator

    plt = _agg()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 6.8), dpi=110)
    _run_map(scenario, run, ax)
    steps = np.arange(run.min_det.shape[1])
    for j, name in enumerate(run.target_names):
        bx.semilogy(steps, run.min_det[j], color=f"C{j % 10}", label=name)
    bx.set_xlabel("time step")
    bx.xaxis.set_major_locator(MaxNLocator(integer=True))
    bx.set_ylabel("min over UAVs of |Σ| of fused covariance [m⁴]")
    bx.set_title("gaps: no UAV holds a track")
    bx.legend(fontsize=8)
    bx.grid(True, which="both", alpha=0.3)
    return fig


def save_run_plot(scenario: Scenario, run: RunResult, path: str | Path) -> Path:
    """Map (buildings, target paths, UAV paths, their starts and ends, a legend) and, per
    target, min ``|Σ|`` of the fused covariance."""
    plt = _agg()
    fig = _run_figure(scenario, run)
    try:
        return _save(fig, path)
    finally:
        plt.close(fig)


@dataclass
class _Movie:
    """A figure and the function that draws frame ``k`` of ``frames`` (returns the artists it set)."""

    fig: Figure
    frame: Callable[[int], list[Any]]
    frames: int


@dataclass
class _Tracks:
    """Best fused track per target and step: means ``(J, K, 2)``, covariances ``(J, K, 2, 2)``."""

    mean: NDArray[np.float64]
    cov: NDArray[np.float64]


def _ellipse_update(e: Any, mean: NDArray[np.float64], cov: NDArray[np.float64]) -> None:
    """Move a 2-σ ellipse patch to a track (hidden without one)."""
    if not (np.all(np.isfinite(cov)) and np.all(np.isfinite(mean))):
        e.set_visible(False)
        return
    vals, vecs = np.linalg.eigh(cov)
    e.set_visible(True)
    e.set_center(mean)
    e.set_width(4 * np.sqrt(max(vals[1], 0.0)))
    e.set_height(4 * np.sqrt(max(vals[0], 0.0)))
    e.set_angle(float(np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1]))))


def _place_names(texts: Sequence[Text], xy: NDArray[np.float64], sizes: Sequence[tuple[float, float]],
                 limits: tuple[float, float, float, float], gap: float = 12.0) -> None:
    """Put each UAV's name beside its marker at ``xy (U, 2)``: above right if there is room, else
    in the first of the other three corners whose box (``sizes``: width, height in data units)
    stays in the map ``(x0, y0, x1, y1)`` and clear of the names placed before it."""
    x0, y0, x1, y1 = limits
    placed: list[tuple[float, float, float, float]] = []
    for text, p, (w, h) in zip(texts, xy, sizes, strict=True):
        best: tuple[int, int, int, tuple[float, float, float, float]] | None = None
        for dx, dy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
            bx = p[0] + gap if dx > 0 else p[0] - gap - w
            by = p[1] + gap if dy > 0 else p[1] - gap - h
            box = (bx, by, bx + w, by + h)
            inside = box[0] >= x0 and box[2] <= x1 and box[1] >= y0 and box[3] <= y1
            free = all(box[2] <= q[0] or q[2] <= box[0] or box[3] <= q[1] or q[3] <= box[1] for q in placed)
            rank = 2 * (not inside) + (not free)
            if best is None or rank < best[0]:
                best = (rank, dx, dy, box)
            if rank == 0:
                break
        assert best is not None
        _, dx, dy, box = best
        placed.append(box)
        text.set_position((p[0] + gap * dx, p[1] + gap * dy))
        text.set_horizontalalignment("left" if dx > 0 else "right")
        text.set_verticalalignment("bottom" if dy > 0 else "top")


def _tracking_movie(
    scenario: Scenario, uav_names: Sequence[str], uav_xy: NDArray[np.float64], target_xy: NDArray[np.float64],
    measured: NDArray[Any], title: Callable[[int], str], tracks: _Tracks | None = None,
) -> _Movie:
    """UAVs (labelled with their names), targets, this step's sight lines and optional 2-σ
    ellipses over the scenario map, with fonts readable at the GIF's size."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Ellipse

    plt = _agg()
    font = GIF_FONT_PT
    fig, ax = plt.subplots(figsize=(7.2, 7.6), dpi=90)
    cs, _ = _draw_map(scenario, ax, None, 8, font=font)
    uav_dots, = ax.plot([], [], "k^", ms=10, zorder=7)
    tgt_dots = [ax.plot([], [], "o", color=f"C{j % 10}", mec="k", ms=8, zorder=7)[0]
                for j in range(target_xy.shape[0])]
    limits = (*scenario.world.extent_m[0], *scenario.world.extent_m[1])
    names = [ax.text(0.0, 0.0, name, fontsize=font, weight="bold", zorder=9, gid=f"uav-label:{name}",
                     clip_on=True,
                     bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7})
             for name in uav_names]

    n_u, n_j = measured.shape[0], measured.shape[1]
    rays = [ax.plot([], [], "-", color="orange", lw=1.2, zorder=6)[0] for _ in range(n_u * n_j)]
    handles = [Line2D([], [], ls="none", marker="^", color="k", ms=10, label="UAV"),
               Line2D([], [], ls="none", marker="o", color="0.5", mec="k", ms=8, label="target"),
               Line2D([], [], color="orange", lw=1.2, label="measurement")]
    ellipses = []
    if tracks is not None:
        ellipses = [Ellipse((0, 0), 0, 0, fill=False, color=f"C{j % 10}", lw=1.5, zorder=8)
                    for j in range(target_xy.shape[0])]
        for e in ellipses:
            ax.add_patch(e)
        handles.append(Line2D([], [], color="0.3", lw=1.5, label="2-σ of best track"))
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=len(handles),
              fontsize=0.85 * font, frameon=False, handletextpad=0.3, columnspacing=1.0)
    head = ax.set_title(title(0), fontsize=1.15 * font)
    fig.tight_layout()
    place_contour_labels(scenario, ax, cs, fontsize=0.7 * font)
    sizes = [_measure(ax, name, font, weight="bold") for name in uav_names]
    sizes = [(w * 1.1, h * 1.1) for w, h in sizes]  # the white box around the name
    _place_names(names, uav_xy[:, 0], sizes, limits)

    def frame(k: int) -> list[Any]:
        uav_dots.set_data(uav_xy[:, k, 0], uav_xy[:, k, 1])
        for j, dot in enumerate(tgt_dots):
            dot.set_data(target_xy[j, k, :1], target_xy[j, k, 1:])
        _place_names(names, uav_xy[:, k], sizes, limits)
        for n, (u, j) in enumerate(np.ndindex(n_u, n_j)):
            if measured[u, j, k]:
                rays[n].set_data([uav_xy[u, k, 0], target_xy[j, k, 0]], [uav_xy[u, k, 1], target_xy[j, k, 1]])
            else:
                rays[n].set_data([], [])
        if tracks is not None:
            for j, e in enumerate(ellipses):
                _ellipse_update(e, tracks.mean[j, k], tracks.cov[j, k])
        head.set_text(title(k))
        return [uav_dots, *tgt_dots, *names, *rays, *ellipses, head]

    return _Movie(fig, frame, int(target_xy.shape[1]))


def _write_gif(movie: _Movie, path: str | Path, fps: int) -> Path:
    from matplotlib.animation import FuncAnimation, PillowWriter

    plt = _agg()
    try:
        anim = FuncAnimation(movie.fig, movie.frame, frames=movie.frames, blit=False)
        with atomic_path(path) as tmp:
            anim.save(tmp, writer=PillowWriter(fps=fps))
    finally:
        plt.close(movie.fig)
    return Path(path)


def _run_movie(scenario: Scenario, run: RunResult) -> _Movie:
    return _tracking_movie(scenario, run.uav_names, run.uav_xy_m, run.target_xy_m, run.measured,
                           lambda k: f"{_plural(len(run.uav_names))}, seed {run.seed}, step {k}")


def save_run_animation(scenario: Scenario, run: RunResult, path: str | Path, fps: int = 5) -> Path:
    """A GIF of the run: UAVs (named), targets, and the sight lines of this step's measurements."""
    return _write_gif(_run_movie(scenario, run), path, fps)


# ----------------------------------------------------------------------------------------------
# The experiment
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _CaseSummary:
    """One UAV count of one figure: per step, over the finished runs' samples (runs, or runs ×
    targets), how many hold a track, their median and quartiles, and the share of lost tracks."""

    uavs: int
    samples: int  # finished runs (× targets): the denominator of the lost share
    runs: int  # finished runs
    held: NDArray[np.int64]  # (K,) samples with a held track
    lost_share: NDArray[np.float64]  # (K,) NaN without finished runs
    median: NDArray[np.float64]
    q25: NDArray[np.float64]
    q75: NDArray[np.float64]
    detected: bool  # any finite value (held or lost) at any step

    @property
    def n_text(self) -> str:
        """``n = lo–hi``: the range over the steps with a held track of how many samples hold one."""
        n = self.held[self.held > 0]
        lo, hi = (int(n.min()), int(n.max())) if n.size else (0, 0)
        return f"n = {lo}" if lo == hi else f"n = {lo}–{hi}"

    @property
    def missing(self) -> str | None:
        """Why the case draws no median, or None when it draws one."""
        if self.runs == 0:
            return "no finished run"
        if not self.detected:
            return "never detected"
        if not self.held.any():
            return "no track held (all lost)"
        return None


def _summaries(values: NDArray[np.float64], done: NDArray[np.bool_], uav_counts: Sequence[int],
               large_det: float) -> list[_CaseSummary]:
    """``values (C, R, M, K)``: the paper's metric of M targets; ``done (C, R)``: finished runs."""
    out = []
    n_k = values.shape[-1]
    for c, n in enumerate(uav_counts):
        v = values[c][done[c]].reshape(-1, n_k)  # (finished runs × M, K)
        finite = np.isfinite(v)
        lost = finite & (v >= large_det * (1 - 1e-9))
        held = finite & ~lost
        stats = np.full((3, n_k), np.nan)
        if held.any():
            with warnings.catch_warnings():  # steps where nobody holds the track are all-NaN
                warnings.simplefilter("ignore", RuntimeWarning)
                stats = np.nanpercentile(np.where(held, v, np.nan), [50, 25, 75], axis=0)
        share = lost.sum(axis=0) / v.shape[0] if v.shape[0] else np.full(n_k, np.nan)
        out.append(_CaseSummary(int(n), int(v.shape[0]), int(done[c].sum()), held.sum(axis=0),
                                share, stats[0], stats[1], stats[2], bool(finite.any())))
    return out


def _large_det(ds: Any) -> float:
    from ..studies.experiment import LARGE_DET_M4

    try:
        return float(json.loads(ds.attrs["spec"]).get("large_det_m4", LARGE_DET_M4))
    except (KeyError, ValueError, TypeError):
        return LARGE_DET_M4


def _experiment_titles(target: str | None, n_targets: int, large: float) -> tuple[str, str, str]:
    """Titles of the median panel and the lost panel, and the legend's title."""
    if target is not None:
        return (f"target {target}: median min |Σ| over the runs holding a track (band: 25–75 %)\n"
                "n = runs holding a track at the step, of the finished runs (legend)",
                f"share of finished runs whose track is lost (each counts {large:.3g} m⁴ in the paper's "
                "metric)",
                "UAVs (n of finished runs)")
    return ("all targets: median min |Σ| over the tracks held in all runs (band: 25–75 %)\n"
            f"n = (run, target) pairs holding a track at the step, of finished runs × {n_targets} targets",
            f"share of (run, target) pairs whose track is lost (each counts {large:.3g} m⁴ in the paper's "
            "metric)",
            "UAVs (n of runs × targets)")


def _experiment_figure(ds: Any, target: str | None = None) -> Figure:
    """Fig. 3–8 (``target``) or 9 (``None``: all targets pooled): above, per UAV count, the
    median (band: 25–75 %) of min ``|Σ|`` over the runs holding a track at the step, with the
    range of their number n in the legend; below, the share of lost tracks. A UAV count with
    nothing to draw is named in the legend with the reason."""
    from matplotlib.ticker import PercentFormatter

    plt = _agg()
    md = np.asarray(ds["min_det"].values, dtype=float)  # (C, R, J, K)
    names = [str(t) for t in ds["target"].values]
    values = md[:, :, [names.index(target)], :] if target is not None else md
    large = _large_det(ds)
    cases = _summaries(values, np.asarray(ds["done"].values).astype(bool),
                       [int(n) for n in ds["uavs"].values], large)
    steps = np.asarray(ds["step"].values)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(9.0, 6.6), dpi=110, sharex=True,
                                 gridspec_kw={"height_ratios": [3, 1.3]})
    for c, s in enumerate(cases):
        colour = f"C{c % 10}"
        if s.detected:
            bx.plot(steps, 100 * s.lost_share, color=colour, lw=1.5)
        if s.missing is not None:
            ax.plot([], [], ls=":", color=colour, label=f"{_plural(s.uavs)}: {s.missing}")
            continue
        label = f"{_plural(s.uavs)} ({s.n_text} of {s.samples})"
        ax.semilogy(steps, s.median, color=colour, lw=1.8, label=label)
        ax.fill_between(steps, s.q25, s.q75, color=colour, alpha=0.18, lw=0)
    top_title, lost_title, legend_title = _experiment_titles(target, values.shape[2], large)
    ax.set_yscale("log")
    ax.set_title(top_title, fontsize=10)
    ax.set_ylabel("min |Σ| of fused covariance [m⁴]")
    if all(s.missing is not None for s in cases):
        ax.text(0.5, 0.5, "no track held by any UAV count", transform=ax.transAxes, ha="center")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=8.5,
              title=legend_title, title_fontsize=8.5)
    ax.grid(True, which="both", alpha=0.3)
    bx.set_ylabel("lost [%]")
    bx.yaxis.set_major_formatter(PercentFormatter(decimals=0))
    shares = [100 * s.lost_share for s in cases if s.detected]
    top = max((float(np.nanmax(v)) for v in shares if np.isfinite(v).any()), default=0.0)
    bx.set_ylim(0, min(100.0, max(10.0, 1.15 * top)))
    bx.set_title(lost_title, fontsize=9)
    bx.set_xlabel("time step")
    bx.grid(True, alpha=0.3)
    return fig


def save_experiment_figures(results: str | Path, out_dir: str | Path) -> list[Path]:
    """The paper's Figs. 3–8 (per target) and 9 (all targets) from an experiment's results:
    per number of UAVs the median min determinant of the fused covariance over the runs holding
    a track (band: 25th–75th percentile, n per legend entry) and the share of lost tracks; the
    scenario map (Fig. 2); and one run as a GIF."""
    import tomllib

    import xarray as xr

    from ..world.scenario import scenario_from_dict

    plt = _agg()
    with xr.open_dataset(results, engine="scipy") as src:
        ds = src.load()
    out = Path(out_dir)
    targets = [str(name) for name in ds["target"].values]
    names = experiment_figure_names(targets)
    check_outputs(out, names)
    scenario_png, *panel_files, animation = names
    written = [save_scenario_plot(scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"])),
                                  out / scenario_png)]
    for fname, target in zip(panel_files, [*targets, None], strict=True):
        fig = _experiment_figure(ds, target)
        try:
            written.append(_save(fig, out / fname))
        finally:
            plt.close(fig)
    written.append(save_experiment_animation(ds, out / animation))
    return written


def experiment_figure_names(targets: Sequence[str]) -> list[str]:
    """The files :func:`save_experiment_figures` writes for an experiment of ``targets``, in its
    order: the scenario, one panel per target, all targets, the animation. A target's name is
    written with only letters, digits, ``-``, ``_`` and ``.`` (others become ``_``), so that no
    name can lead out of the folder."""
    import re

    def safe(name: str) -> str:
        return re.sub(r"[^A-Za-z0-9_.-]", "_", name).lstrip(".") or "_"

    return ["fig2_scenario.png", *(f"fig{3 + j}_{safe(name)}.png" for j, name in enumerate(targets)),
            "fig9_all_targets.png", "run_animation.gif"]


def _experiment_movie(ds: Any, case: int = -1, run: int = 0) -> _Movie:
    import tomllib

    from ..world.scenario import scenario_from_dict

    sc = scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"]))
    n_uav = int(ds["uavs"].values[case])
    tracks = _Tracks(np.asarray(ds["best_track_xy_m"].values[case, run], dtype=float),
                     np.asarray(ds["best_track_cov_m2"].values[case, run], dtype=float))
    uav_xy = np.asarray(ds["uav_xy_m"].values[case, run, :n_uav], dtype=float)
    target_xy = np.asarray(ds["target_xy_m"].values, dtype=float)
    measured = np.asarray(ds["measured"].values[case, run, :n_uav])
    return _tracking_movie(sc, [u.name for u in sc.uavs[:n_uav]], uav_xy, target_xy, measured,
                           lambda k: f"{_plural(n_uav)}, run {run}, step {k}", tracks)


def save_experiment_animation(ds: Any, path: str | Path, case: int = -1, run: int = 0, fps: int = 4) -> Path:
    """One run of an experiment as a GIF: UAVs (named), targets, the sight lines of each step's
    measurements, and 2-σ ellipses of the best fused track of each target."""
    return _write_gif(_experiment_movie(ds, case, run), path, fps)
