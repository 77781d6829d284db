r"""Compiled geometry: the segment/line test of sight lines against prism faces, and signed
distances to convex footprints. The maths is in :mod:`minlp_track.world.geometry`, whose public
functions (``blocked``, ``footprint_distances``, …) call these kernels.

Face data (from :func:`minlp_track.world.geometry.building_faces`): ``normal (F, 3)``, ``offset (F,)``
and ``plucker (F, E, 6)``, each edge's Plücker coordinates arranged as ``(m, d)`` so that the side
operator of a line ``(d_l, m_l)`` with it is ``d_l · m + m_l · d``. Padded edges repeat a real
edge of their face (they change no minimum or maximum).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit


@inline
def pair_blocked(ax: float, ay: float, az: float, bx: float, by: float, bz: float,
                 normal: NDArray[np.float64], offset: NDArray[np.float64],
                 plucker: NDArray[np.float64], start: NDArray[np.int64], box: NDArray[np.float64],
                 segment: bool) -> bool:
    """Whether a face blocks the line (``segment=False``) or segment (``True``) a→b.

    A face is pierced when the side products with all its edges share one sign, zero included
    (closed faces); in segment mode the end points must also lie strictly on opposite sides of
    its plane (tested first: it is the cheap test that rejects most faces). In segment mode a
    building (faces ``start[h]:start[h+1]``) whose bounding box ``box[h] = (min xyz, max xyz)``,
    grown by 1 µm, the segment's own bounding box does not meet is skipped: the segment cannot
    touch it, so this changes no answer.
    """
    dx, dy, dz = bx - ax, by - ay, bz - az
    mx, my, mz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n_e = plucker.shape[1]
    lox, hix = min(ax, bx) - 1e-6, max(ax, bx) + 1e-6
    loy, hiy = min(ay, by) - 1e-6, max(ay, by) + 1e-6
    loz, hiz = min(az, bz) - 1e-6, max(az, bz) + 1e-6
    for h in range(start.shape[0] - 1):
        if segment and (hix < box[h, 0] or lox > box[h, 3] or hiy < box[h, 1] or loy > box[h, 4]
                        or hiz < box[h, 2] or loz > box[h, 5]):
            continue
        for f in range(start[h], start[h + 1]):
            if segment:
                sa = ax * normal[f, 0] + ay * normal[f, 1] + az * normal[f, 2] + offset[f]
                sb = bx * normal[f, 0] + by * normal[f, 1] + bz * normal[f, 2] + offset[f]
                if not sa * sb < 0.0:
                    continue
            lo = math.inf
            hi = -math.inf
            for e in range(n_e):
                q = plucker[f, e]
                g = (dx * q[0] + dy * q[1] + dz * q[2]) + (mx * q[3] + my * q[4] + mz * q[5])
                lo = min(lo, g)
                hi = max(hi, g)
                if lo < 0.0 < hi:
                    break
            if lo >= 0.0 or hi <= 0.0:
                return True
    return False


@jit
def blocked_pairs(a: NDArray[np.float64], b: NDArray[np.float64], normal: NDArray[np.float64],
                  offset: NDArray[np.float64], plucker: NDArray[np.float64], start: NDArray[np.int64],
                  box: NDArray[np.float64], segment: bool) -> NDArray[np.bool_]:
    """``(N,)``: :func:`pair_blocked` for the rows of ``a, b (N, 3)``."""
    out = np.zeros(a.shape[0], dtype=np.bool_)
    for i in range(a.shape[0]):
        out[i] = pair_blocked(a[i, 0], a[i, 1], a[i, 2], b[i, 0], b[i, 1], b[i, 2],
                              normal, offset, plucker, start, box, segment)
    return out


@inline
def footprint_distance(px: float, py: float, h: int, v: NDArray[np.float64], e: NDArray[np.float64],
                       len2: NDArray[np.float64], nrm: NDArray[np.float64],
                       off: NDArray[np.float64]) -> float:
    """Signed distance from (px, py) to packed footprint ``h`` (positive outside: the Euclidean
    distance; negative inside: minus the distance to the nearest edge). Packed arrays as
    :func:`minlp_track.world.geometry.packed_footprints` makes them, ``(n_buildings, n, ...)``."""
    best = math.inf
    side = -math.inf
    for n in range(v.shape[1]):
        rx, ry = px - v[h, n, 0], py - v[h, n, 1]
        t = (rx * e[h, n, 0] + ry * e[h, n, 1]) / len2[h, n]
        t = min(max(t, 0.0), 1.0)
        qx, qy = rx - t * e[h, n, 0], ry - t * e[h, n, 1]
        best = min(best, qx * qx + qy * qy)
        side = max(side, px * nrm[h, n, 0] + py * nrm[h, n, 1] + off[h, n])
    d = math.sqrt(best)
    return -d if side < 0.0 else d


@jit
def footprint_distance_table(p: NDArray[np.float64], v: NDArray[np.float64], e: NDArray[np.float64],
                             len2: NDArray[np.float64], nrm: NDArray[np.float64],
                             off: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(N, n_buildings)`` signed distances from points ``p (N, 2)`` to every packed footprint."""
    out = np.empty((p.shape[0], v.shape[0]))
    for i in range(p.shape[0]):
        for h in range(v.shape[0]):
            out[i, h] = footprint_distance(p[i, 0], p[i, 1], h, v, e, len2, nrm, off)
    return out


@jit
def paired_footprint_distance(p: NDArray[np.float64], which: NDArray[np.intp], v: NDArray[np.float64],
                              e: NDArray[np.float64], len2: NDArray[np.float64],
                              nrm: NDArray[np.float64], off: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(N,)`` signed distance from each point ``p (N, 2)`` to its own footprint ``which[i]``."""
    out = np.empty(p.shape[0])
    for i in range(p.shape[0]):
        out[i] = footprint_distance(p[i, 0], p[i, 1], which[i], v, e, len2, nrm, off)
    return out
