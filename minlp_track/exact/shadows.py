r"""The shadow test: where a building proves that no plan can see a target.

Used by the information bound (:mod:`minlp_track.exact.information_bound`), the branch and bound
(:mod:`minlp_track.exact.branch_bound`) and the tightened formulation
(:func:`minlp_track.exact.formulations.pyomo_literal.tighten`).

Argument
--------
If every point a UAV can reach at step k lies in the *shadow* of one
building as seen from a target's predicted position, :math:`\psi = 0` there for every plan.
For a building taller than the flight altitude the segment test is planar: a point p is in the
shadow of footprint P from t iff the segment t→p meets P. Sufficient, and what we check: the
reachable disc lies strictly inside the angular wedge that P subtends at t (so the ray from t
through each of its points meets P), and keeps a positive distance from every *front
triangle* (t, a, b) over an edge [a, b] of P that faces t. Along a ray of the wedge, the
points before the ray enters P are exactly those in the front triangle of the edge it enters
through; a point outside all of them is inside P or beyond its near side, so the segment from
t meets P. (Points inside P are hidden too: the evaluator's segment test counts a segment
that starts inside a building as blocked.) Then that (UAV, step, target) contributes no
information.

Who cannot talk: a neighbour's information counts only within the planning UAV's comms radius;
if their reachable discs are farther apart than that, it contributes none (:func:`sight_possible`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry import inflate_footprint, paired_footprint_distances, polygon_area
from ..scenario import Building
from ..window import Window


def reachable_discs(window: Window) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Centres ``(U, 2)`` and radii ``(U, H)``: after k steps UAV u is within ``k S_max dt`` of its start."""
    centres = np.array([u.xy_m for u in window.uavs], dtype=float)
    radii = np.array([[k * u.speed_max_mps * window.dt_s for k in range(1, window.horizon_steps + 1)]
                      for u in window.uavs])
    return centres, radii


@dataclass(frozen=True, eq=False)
class Shadow:
    """What a footprint P hides from a ground point t (module docstring): the wedge of
    directions ``[lo, hi]`` (rad, measured from ``axis``) it subtends at t, and the *front*
    triangles (t, a, b) over the edges [a, b] of P that face t — the points of the wedge a ray
    from t reaches before it enters P."""

    target_xy: NDArray[np.float64]
    axis: NDArray[np.float64]
    lo: float
    hi: float
    front: tuple[Building, ...]


def shadow_of(target_xy: NDArray[np.float64], footprint: NDArray[np.float64]) -> Shadow | None:
    """The :class:`Shadow` of ``footprint`` seen from ``target_xy`` (None if it proves nothing:
    the footprint surrounds t or subtends half a turn or more)."""
    t = np.asarray(target_xy, dtype=float)
    fp = np.asarray(footprint, dtype=float)
    if polygon_area(fp) < 0:
        fp = fp[::-1]  # counter-clockwise: the interior on the left of each edge
    rel = fp - t
    axis = rel.mean(axis=0)
    if np.linalg.norm(axis) == 0:
        return None
    ang = np.arctan2(axis[0] * rel[:, 1] - axis[1] * rel[:, 0], rel @ axis)
    lo, hi = float(ang.min()), float(ang.max())
    if hi - lo >= math.pi:
        return None
    front = []
    for a, b in zip(fp, np.roll(fp, -1, axis=0), strict=True):
        e = b - a
        if e[1] * (t[0] - a[0]) - e[0] * (t[1] - a[1]) > 0:  # t strictly outside this edge's line
            front.append(Building("front", (tuple(b), tuple(a), tuple(t)), 1.0))  # CCW
    return Shadow(t, axis, lo, hi, tuple(front))


def window_shadows(window: Window) -> list[list[list[list[Shadow]]]]:
    """``[u][k][j]``: the shadows of the buildings taller than UAV u (grown by the line-of-sight
    margin) seen from target j's predicted position at step k+1."""
    out = []
    for u in window.uavs:
        tall = [inflate_footprint(b.footprint_m, window.los_margin_m) for b in window.buildings
                if b.height_m + window.los_margin_m > u.altitude_m]
        per_k = []
        for k in range(window.horizon_steps):
            per_j = []
            for j in range(window.n_targets):
                t = window.predicted_xyz[j, k + 1, :2]
                per_j.append([s for s in (shadow_of(t, fp) for fp in tall) if s is not None])
            per_k.append(per_j)
        out.append(per_k)
    return out


@dataclass(frozen=True, eq=False)
class ShadowSet:
    """One UAV's shadows over a window, stacked for a vectorised test: shadow s hides discs of
    step ``step[s]`` from target ``target[s]``; ``front[s]`` indexes its front triangles in
    ``triangles`` (padded by repeating one)."""

    step: NDArray[np.intp]
    target: NDArray[np.intp]
    origin: NDArray[np.float64]  # (S, 2)
    axis: NDArray[np.float64]  # (S, 2)
    lo: NDArray[np.float64]
    hi: NDArray[np.float64]
    front: NDArray[np.intp]  # (S, T)
    triangles: tuple[Building, ...]

    @classmethod
    def of(cls, per_step: list[list[list[Shadow]]]) -> ShadowSet:
        flat = [(k, j, s) for k, per_j in enumerate(per_step) for j, ss in enumerate(per_j) for s in ss]
        tris: list[Building] = []
        n_t = max((len(f[2].front) for f in flat), default=1)
        front = np.zeros((len(flat), max(n_t, 1)), dtype=np.intp)
        for i, (_, _, s) in enumerate(flat):
            ids = list(range(len(tris), len(tris) + len(s.front)))
            tris.extend(s.front)
            front[i] = (ids + [ids[-1]] * (front.shape[1] - len(ids))) if ids else -1
        return cls(np.array([f[0] for f in flat], dtype=np.intp),
                   np.array([f[1] for f in flat], dtype=np.intp),
                   np.array([f[2].target_xy for f in flat]).reshape(-1, 2),
                   np.array([f[2].axis for f in flat]).reshape(-1, 2),
                   np.array([f[2].lo for f in flat]), np.array([f[2].hi for f in flat]),
                   front, tuple(tris))

    def hidden(self, centres: NDArray[np.float64], radii: NDArray[np.float64],
               n_targets: int) -> NDArray[np.bool_]:
        """``(N, H, J)``: whether every point of disc (``centres (N, H, 2)``, ``radii (N, H)``) of
        step k is proved hidden from target j by one of the shadows (module docstring).
        Conservative: False unless proved."""
        n_b, n_h = radii.shape
        out = np.zeros((n_b, n_h, n_targets), dtype=bool)
        if not len(self.step):
            return out
        c = centres[:, self.step]  # (N, S, 2)
        r = radii[:, self.step]
        d = c - self.origin
        dist = np.linalg.norm(d, axis=-1)
        ax = self.axis
        a_c = np.arctan2(ax[:, 0] * d[..., 1] - ax[:, 1] * d[..., 0],
                         ax[:, 0] * d[..., 0] + ax[:, 1] * d[..., 1])
        half = np.arcsin(np.clip(r / np.where(dist > 0, dist, 1.0), 0.0, 1.0))
        n_i, s_i = np.nonzero((dist > r) & (a_c - half > self.lo) & (a_c + half < self.hi))
        if len(n_i):  # the front distances only where the wedge test passed (the costly part)
            ok = np.ones(len(n_i), dtype=bool)
            for col in range(self.front.shape[1]):
                tri = self.front[s_i, col]
                has = tri >= 0
                ok[has] &= paired_footprint_distances(c[n_i[has], s_i[has]], self.triangles,
                                                      tri[has]) > r[n_i[has], s_i[has]]
            out[n_i[ok], self.step[s_i[ok]], self.target[s_i[ok]]] = True
        return out


def sight_possible(window: Window) -> NDArray[np.bool_]:
    """``(U, H, J)``: False where no plan can give UAV u line of sight to target j at step k."""
    centres, radii = reachable_discs(window)
    out = np.ones((window.n_uavs, window.horizon_steps, window.n_targets), dtype=bool)
    for a, per_step in enumerate(window_shadows(window)):
        steps = np.broadcast_to(centres[a], (1, window.horizon_steps, 2))
        out[a] = ~ShadowSet.of(per_step).hidden(steps, radii[a][None], window.n_targets)[0]
        if a > 0 and window.comm_limited:  # a neighbour's information needs it within C_i
            apart = np.maximum(0.0, np.linalg.norm(centres[a] - centres[0]) - radii[a] - radii[0])
            dz = window.uavs[a].altitude_m - window.uavs[0].altitude_m
            out[a, apart**2 + dz * dz > window.uavs[0].comm_radius_m ** 2] = False
    return out


