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

The shadows are built here (:class:`ShadowSet`, one :class:`Shadow` per target and building); the
test of discs against them is compiled (:func:`minlp_track.kernels.box.disc_hidden`), called by
:meth:`ShadowSet.hidden` and, inside its per-box kernel, by the branch and bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kernels import box as kbox
from ..problem.window import Window
from ..world.entities import Building
from ..world.geometry import inflate_footprint, packed_footprints, polygon_area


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


def _oriented(footprint: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """A footprint's vertices counter-clockwise (the interior on the left of each edge), each
    edge's end and its vector: what :func:`_shadow` needs of it for any target."""
    fp = np.asarray(footprint, dtype=float)
    if polygon_area(fp) < 0:
        fp = fp[::-1]
    nxt = np.roll(fp, -1, axis=0)
    return fp, nxt, nxt - fp


def _shadow(t: NDArray[np.float64], fp: NDArray[np.float64], nxt: NDArray[np.float64],
            edge: NDArray[np.float64]) -> Shadow | None:
    """The :class:`Shadow` of a footprint, given as its :func:`_oriented` arrays, seen from ``t``
    (None if it proves nothing: the footprint surrounds t or subtends half a turn or more)."""
    rel = fp - t
    axis = rel.mean(axis=0)
    if np.linalg.norm(axis) == 0:
        return None
    ang = np.arctan2(axis[0] * rel[:, 1] - axis[1] * rel[:, 0], rel @ axis)
    lo, hi = float(ang.min()), float(ang.max())
    if hi - lo >= math.pi:
        return None
    outside = edge[:, 1] * (t[0] - fp[:, 0]) - edge[:, 0] * (t[1] - fp[:, 1]) > 0  # t beyond the edge's line
    front = tuple(Building("front", (tuple(b), tuple(a), tuple(t)), 1.0)  # CCW
                  for a, b, out in zip(fp, nxt, outside.tolist(), strict=True) if out)
    return Shadow(t, axis, lo, hi, front)


def window_shadows(window: Window) -> list[list[list[list[Shadow]]]]:
    """``[u][k][j]``: the shadows of the buildings taller than UAV u (grown by the line-of-sight
    margin) seen from target j's predicted position at step k+1."""
    out = []
    for u in window.uavs:
        tall = [_oriented(inflate_footprint(b.footprint_m, window.los_margin_m)) for b in window.buildings
                if b.height_m + window.los_margin_m > u.altitude_m]
        per_k = []
        for k in range(window.horizon_steps):
            per_j = []
            for j in range(window.n_targets):
                t = np.asarray(window.predicted_xyz[j, k + 1, :2], dtype=float)
                per_j.append([s for s in (_shadow(t, *fp) for fp in tall) if s is not None])
            per_k.append(per_j)
        out.append(per_k)
    return out


@dataclass(frozen=True, eq=False)
class ShadowSet:
    """Shadows stacked for the compiled test (:func:`minlp_track.kernels.box.disc_hidden`), for
    ``n_discs`` discs (the steps of one UAV, or every (UAV, step) pair) and ``n_targets`` targets:
    the shadows that may hide disc g from target j are ``start[g J + j] : start[g J + j + 1]``.
    Row s of ``wedge`` holds shadow s's target position, axis, angles ``lo, hi`` and the numbers
    of the kernel's quick refusal (columns ``kernels.box.W_*``); ``front[s]`` indexes its front
    triangles in the packed ``triangles`` (padded by repeating one; ``-1`` where it has none)."""

    n_discs: int
    n_targets: int
    start: NDArray[np.intp]  # (n_discs * n_targets + 1,)
    wedge: NDArray[np.float64]  # (S, 8)
    front: NDArray[np.intp]  # (S, T)
    triangles: tuple[NDArray[np.float64], ...]  # geometry.packed_footprints of the front triangles

    @classmethod
    def of(cls, per_disc: list[list[list[Shadow]]]) -> ShadowSet:
        """From ``per_disc[g][j]``, the shadows that may hide disc g from target j."""
        n_j = len(per_disc[0]) if per_disc else 0
        flat = [s for per_j in per_disc for ss in per_j for s in ss]
        counts = [len(ss) for per_j in per_disc for ss in per_j]
        tris: list[Building] = []
        n_t = max((len(s.front) for s in flat), default=1)
        front = np.zeros((len(flat), max(n_t, 1)), dtype=np.intp)
        for i, s in enumerate(flat):
            ids = list(range(len(tris), len(tris) + len(s.front)))
            tris.extend(s.front)
            front[i] = (ids + [ids[-1]] * (front.shape[1] - len(ids))) if ids else -1
        wedge = np.zeros((len(flat), 8))
        for i, s in enumerate(flat):
            wedge[i, kbox.W_OX:kbox.W_OY + 1] = s.target_xy
            wedge[i, kbox.W_AX:kbox.W_AY + 1] = s.axis
            wedge[i, kbox.W_LO], wedge[i, kbox.W_HI] = s.lo, s.hi
            # the quick refusal of directions outside the wedge needs the axis inside it
            usable = s.lo < 0 < s.hi
            size = float(np.linalg.norm(s.axis))
            wedge[i, kbox.W_REJECT_LO] = ((math.cos(s.lo) - 1e-9) if usable else -2.0) * size
            wedge[i, kbox.W_REJECT_HI] = ((math.cos(s.hi) - 1e-9) if usable else -2.0) * size
        start = np.concatenate([[0], np.cumsum(counts)]).astype(np.intp)
        return cls(len(per_disc), n_j, start, wedge, front, packed_footprints(tuple(tris)))

    def hidden(self, centres: NDArray[np.float64], radii: NDArray[np.float64],
               n_targets: int) -> NDArray[np.bool_]:
        """``(N, G, J)``: whether every point of disc (``centres (N, G, 2)``, ``radii (N, G)``) g
        is proved hidden from target j by one of the shadows (module docstring).
        Conservative: False unless proved. Compiled
        (:func:`minlp_track.kernels.box.hidden_table`)."""
        if radii.shape[1:] != (self.n_discs,) or n_targets != self.n_targets:
            raise ValueError(f"discs {radii.shape[1:]} and {n_targets} targets: the set is for "
                             f"({self.n_discs},) and {self.n_targets}")
        c, r = (np.array(x, dtype=float, order="C") for x in (centres, radii))  # the kind compiled
        v, e, len2, nrm, off = self.triangles
        return kbox.hidden_table(c, r, n_targets, self.start, self.wedge, self.front, v, e, len2, nrm, off)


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
