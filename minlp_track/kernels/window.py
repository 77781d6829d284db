r"""The compiled evaluator of a planning window: objective (1) and every constraint's violation for
a batch of plans, each plan in one pass without temporaries. The equations, the integration rule
and the violations' units are those of :mod:`minlp_track.objective` (which wraps these kernels
and is the package's one evaluator); :class:`WindowArrays` is the window flattened into the
arrays they read.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..sensing import covariance_entries
from ._jit import inline, jit
from .dynamics import arc_offset, loiter_one, rollout_row
from .geometry import pair_blocked
from .kalman import objective_one, propagate_one

N_CONSTRAINTS = 8  # the order of minlp_track.objective.CONSTRAINTS


@inline
def sight_information(xy: NDArray[np.float64], alt: NDArray[np.float64], targets: NDArray[np.float64],
                      normal: NDArray[np.float64], offset: NDArray[np.float64],
                      plucker: NDArray[np.float64], segment: bool, comm_r2: float,
                      range_max: NDArray[np.float64], radar: NDArray[np.float64],
                      psi: NDArray[np.bool_], info: NDArray[np.float64]) -> None:
    """ψ ``(U, H, J)`` and fused information ``info (H, J, 2, 2)`` of one plan's trajectories
    ``xy (U, H+1, 2)``: line of sight, contact with UAV 0 (3-D distance within ``comm_r2``, inf
    when not limited) and radar range; then :math:`S_{jk} = \\sum_u \\psi_{ujk} R_{ujk}^{-1}`."""
    n_u, n_h, n_j = psi.shape
    info[:] = 0.0
    for u in range(n_u):
        z = alt[u]
        dz_c = z - alt[0]
        for k in range(n_h):
            x, y = xy[u, k + 1, 0], xy[u, k + 1, 1]
            gx, gy = x - xy[0, k + 1, 0], y - xy[0, k + 1, 1]
            talk = gx * gx + gy * gy + dz_c * dz_c <= comm_r2
            for j in range(n_j):
                tx, ty, tz = targets[k, j, 0], targets[k, j, 1], targets[k, j, 2]
                dx, dy, dz = tx - x, ty - y, tz - z
                ok = talk and math.sqrt(dx * dx + dy * dy + dz * dz) <= range_max[u]
                if ok:
                    ok = not pair_blocked(x, y, z, tx, ty, tz, normal, offset, plucker, segment)
                psi[u, k, j] = ok
                if ok:
                    rxx, rxy, ryy = covariance_entries(dx, dy, dz, radar[u, 0], radar[u, 1], radar[u, 2],
                                             radar[u, 3])
                    det = rxx * ryy - rxy * rxy
                    info[k, j, 0, 0] += ryy / det
                    info[k, j, 0, 1] -= rxy / det
                    info[k, j, 1, 0] -= rxy / det
                    info[k, j, 1, 1] += rxx / det


@jit
def evaluate_plans(controls: NDArray[np.float64], xy0: NDArray[np.float64], th0: NDArray[np.float64],
                   alt: NDArray[np.float64], dt: float, targets: NDArray[np.float64],
                   normal: NDArray[np.float64], offset: NDArray[np.float64],
                   plucker: NDArray[np.float64], segment: bool, comm_r2: float,
                   range_max: NDArray[np.float64], radar: NDArray[np.float64],
                   p0: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
                   gamma: NDArray[np.float64], full: bool, keep: bool) -> tuple[
        NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_],
        NDArray[np.float64], NDArray[np.float64]]:
    """Objective (1) of plans ``controls (B, U, H, 2)``, with the trajectories ``(B, U, H+1, 2)``,
    headings ``(B, U, H+1)``, ψ ``(B, U, H, J)``, determinants ``(B, H, J)`` and covariances
    ``(B, H, J, 4, 4)`` — the last only with ``keep`` (else one plan's, overwritten)."""
    n_b, n_u, n_h = controls.shape[0], controls.shape[1], controls.shape[2]
    n_j = targets.shape[1]
    obj = np.empty(n_b)
    xy = np.empty((n_b, n_u, n_h + 1, 2))
    th = np.empty((n_b, n_u, n_h + 1))
    psi = np.empty((n_b, n_u, n_h, n_j), dtype=np.bool_)
    det = np.empty((n_b, n_h, n_j))
    cov = np.empty((n_b if keep else 1, n_h, n_j, 4, 4))
    info = np.empty((n_h, n_j, 2, 2))
    p = np.empty((4, 4))
    tmp = np.empty((4, 4))
    for b in range(n_b):
        for u in range(n_u):
            rollout_row(xy0[u, 0], xy0[u, 1], th0[u], controls[b, u, :, 0], controls[b, u, :, 1],
                        dt, xy[b, u], th[b, u])
        sight_information(xy[b], alt, targets, normal, offset, plucker, segment, comm_r2,
                          range_max, radar, psi[b], info)
        c = cov[b if keep else 0]
        propagate_one(p0, phi, qd, info, c, p, tmp)
        obj[b] = objective_one(c, gamma, dt, full, det[b])
    return obj, xy, th, psi, det, cov


@inline
def _depth(x: float, y: float, z: float, normal: NDArray[np.float64], offset: NDArray[np.float64],
           start: NDArray[np.int64]) -> float:
    """Deepest penetration of a point into a building (faces of building h: ``start[h]:start[h+1]``)."""
    worst = 0.0
    for h in range(start.shape[0] - 1):
        outer = -math.inf
        for f in range(start[h], start[h + 1]):
            outer = max(outer, x * normal[f, 0] + y * normal[f, 1] + z * normal[f, 2] + offset[f])
        worst = max(worst, -outer)
    return worst


@inline
def _arc_crossings(x: float, y: float, z: float, th: float, s: float, d: float, dt: float, n: int,
                   normal: NDArray[np.float64], offset: NDArray[np.float64],
                   plucker: NDArray[np.float64]) -> int:
    """How many of the ``n`` chords of the polyline through one step's arc cross a (grown) face."""
    count = 0
    px, py = x, y
    for i in range(1, n + 1):
        ox, oy = arc_offset(th, s, d, dt, i / n)
        qx, qy = x + ox, y + oy
        if pair_blocked(px, py, z, qx, qy, z, normal, offset, plucker, True):
            count += 1
        px, py = qx, qy
    return count


@jit
def plan_violations(controls: NDArray[np.float64], xy: NDArray[np.float64], th: NDArray[np.float64],
                    dt: float, alt: NDArray[np.float64], limits: NDArray[np.float64],
                    n_fixed: NDArray[np.int64], fixed: NDArray[np.float64], separation_m: float,
                    normal: NDArray[np.float64], offset: NDArray[np.float64], start: NDArray[np.int64],
                    arc_n: int, arc_normal: NDArray[np.float64], arc_offset_: NDArray[np.float64],
                    arc_plucker: NDArray[np.float64], area: NDArray[np.float64], has_area: bool,
                    loiter: bool, tall: NDArray[np.bool_], v: NDArray[np.float64],
                    e: NDArray[np.float64], len2: NDArray[np.float64], nrm: NDArray[np.float64],
                    off: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(B, 8)`` violations of plans ``controls (B, U, H, 2)`` with trajectories ``xy, th`` in
    the order of :data:`minlp_track.objective.CONSTRAINTS`. ``limits (U, 3)``: speed bounds and
    the heading change bound; UAV u's first ``n_fixed[u]`` steps are pinned to ``fixed``;
    ``normal, offset, start``: the buildings' faces; ``arc_*``: the faces grown by the arc margin
    (``arc_n`` chords a step, 0: no check); ``tall (U, n_buildings)`` and the packed grown
    footprints: the loiter check."""
    n_b, n_u, n_h = controls.shape[0], controls.shape[1], controls.shape[2]
    out = np.zeros((n_b, N_CONSTRAINTS))
    for b in range(n_b):
        turn_v = speed_v = fixed_v = sep_v = depth_v = arcs_v = area_v = loiter_v = 0.0
        for u in range(n_u):
            for k in range(n_h):
                s, d = controls[b, u, k, 0], controls[b, u, k, 1]
                turn_v = max(turn_v, abs(d) - limits[u, 2])
                speed_v = max(speed_v, limits[u, 0] - s, s - limits[u, 1])
                if k < n_fixed[u]:
                    fixed_v = max(fixed_v, abs(s - fixed[u, k, 0]), abs(d - fixed[u, k, 1]))
                x, y = xy[b, u, k + 1, 0], xy[b, u, k + 1, 1]
                for w in range(u + 1, n_u):
                    gx, gy = x - xy[b, w, k + 1, 0], y - xy[b, w, k + 1, 1]
                    sep_v = max(sep_v, separation_m - math.sqrt(gx * gx + gy * gy))
                depth_v = max(depth_v, _depth(x, y, alt[u], normal, offset, start))
                if arc_n > 0:
                    arcs_v += _arc_crossings(xy[b, u, k, 0], xy[b, u, k, 1], alt[u], th[b, u, k], s,
                                             d, dt, arc_n, arc_normal, arc_offset_, arc_plucker)
                if has_area:
                    area_v = max(area_v, area[0, 0] - x, x - area[1, 0], area[0, 1] - y, y - area[1, 1])
            if loiter:
                left, right = loiter_one(xy[b, u, n_h, 0], xy[b, u, n_h, 1], th[b, u, n_h],
                                         limits[u, 0], limits[u, 2], dt, tall[u], v, e, len2, nrm, off,
                                         area, has_area)
                loiter_v = max(loiter_v, min(left, right))
        out[b, 0], out[b, 1], out[b, 2], out[b, 3] = turn_v, speed_v, fixed_v, sep_v
        out[b, 4], out[b, 5], out[b, 6], out[b, 7] = depth_v, arcs_v, area_v, loiter_v
    return out


@jit
def sight_information_batch(xy: NDArray[np.float64], alt: NDArray[np.float64],
                            targets: NDArray[np.float64], normal: NDArray[np.float64],
                            offset: NDArray[np.float64], plucker: NDArray[np.float64], segment: bool,
                            comm_r2: float, range_max: NDArray[np.float64],
                            radar: NDArray[np.float64]) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """:func:`sight_information` for trajectories ``xy (B, U, H+1, 2)``: ψ ``(B, U, H, J)`` and
    information ``(B, H, J, 2, 2)``."""
    n_b, n_u, n_h = xy.shape[0], xy.shape[1], xy.shape[2] - 1
    n_j = targets.shape[1]
    psi = np.empty((n_b, n_u, n_h, n_j), dtype=np.bool_)
    info = np.empty((n_b, n_h, n_j, 2, 2))
    for b in range(n_b):
        sight_information(xy[b], alt, targets, normal, offset, plucker, segment, comm_r2, range_max,
                          radar, psi[b], info[b])
    return psi, info
