r"""Geometry of the urban world: convex prisms, their faces and edges, Plücker lines, line of sight.

This module is the single source of geometric truth: the scenario validator, the simulator and the
model builders all call it.

Buildings are convex prisms standing on the ground plane :math:`z = 0`: a counter-clockwise convex
footprint :math:`v_1 \dots v_n` and a height :math:`h`. Their *faces* are the :math:`n` walls and the
roof (the paper's box is :math:`n = 4`: 5 faces of 4 edges, the counts in (8)–(9) and (15)–(25)). The
floor is never a face: both ends of every sight line and every UAV position have :math:`z \ge 0`.

Plücker coordinates
-------------------
A line through points :math:`a` and :math:`b` has Plücker coordinates :math:`\Lambda = (d, m)` with
direction :math:`d = b - a` and moment :math:`m = a \times b`. The *side operator*

.. math:: G(\Lambda_1, \Lambda_2) = d_1 \cdot m_2 + d_2 \cdot m_1

is zero when the lines meet and otherwise its sign tells how one winds around the other. A line
pierces the interior of a convex polygon with consistently directed edges :math:`E_u` exactly when all
:math:`G(\Lambda, E_u)` share one strict sign — the test that (15)–(17) encode with binaries — and
meets the closed polygon when none has the opposite sign.

Two line-of-sight modes
-----------------------
``"line"``
    The literal test of (15)–(25): the *infinite* line through UAV and target must pierce no face.
    A building behind the UAV (or behind the target) therefore occludes, falsely.
``"segment"``
    The exact test: a face blocks only if the line pierces it *and* the two end points lie strictly on
    opposite sides of the face's plane, i.e. the segment itself crosses the face. The simulator's
    default.

The segment test is exact for every segment whose end points lie outside the (closed) buildings,
which a valid world guarantees: UAVs fly outside buildings, targets drive outside them. (An end
point inside a building may go unnoticed: the floor is no face.)

Faces are closed: a sight line that crosses a face's plane on the face's boundary (through an
edge or a corner) is blocked. This is the conservative reading, and it matters: with strict signs a
line exactly through two opposite corner edges of a box would see straight through it — the
exploit an exact solver finds: given a literal encoding with open sign indicators, SCIP placed
sight lines exactly through a building's corner edges (see ``docs/model.md``, "Line of sight").
A strictly positive ``margin_m`` inflates every building by that much, which is how the exact
models make the strict inequality (16) robust (see ``docs/model.md``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kernels import geometry as kgeo
from .entities import Building, Scenario

LosMode = Literal["line", "segment"]
Packed = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64],
               NDArray[np.float64]]  # packed footprints: vertices, edges, |edge|², normals, offsets

# ----------------------------------------------------------------------------------------------
# Planar polygons (footprints)
# ----------------------------------------------------------------------------------------------


def polygon_turns(footprint: ArrayLike) -> NDArray[np.float64]:
    """Cross products of consecutive edges at each vertex of a closed polygon (shape ``(n,)``).

    All positive means strictly convex and counter-clockwise; all negative, strictly convex and
    clockwise; mixed signs or zeros mean non-convex or degenerate (collinear/repeated vertices).
    """
    v = np.asarray(footprint, dtype=float)
    e_in = v - np.roll(v, 1, axis=0)
    e_out = np.roll(v, -1, axis=0) - v
    return e_in[:, 0] * e_out[:, 1] - e_in[:, 1] * e_out[:, 0]


def polygon_area(footprint: ArrayLike) -> float:
    """Signed area (shoelace formula): positive for counter-clockwise vertex order."""
    v = np.asarray(footprint, dtype=float)
    w = np.roll(v, -1, axis=0)
    return 0.5 * float(np.sum(v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1]))


#: A footprint's edges and its vertices' distances to the chord through their neighbours must
#: be at least this long, and its interior angles at least :data:`FOOTPRINT_MIN_ANGLE_DEG`: a
#: sliver's mitred growth (:func:`inflate_footprint`) and its face normals lose their digits.
FOOTPRINT_MIN_FEATURE_M = 1e-3
FOOTPRINT_MIN_ANGLE_DEG = 1.0


def footprint_problem(footprint: ArrayLike) -> str | None:
    """What makes ``footprint`` unusable as a building's base, in words, or None if nothing.

    It must be a *simple* strictly convex polygon with counter-clockwise vertices: every turn
    positive **and** the turns adding up to one full turn (a pentagram's turns all have one
    sign too, but add up to two turns, and the half-plane tests of this module would answer for
    a different set); and not degenerate (edges, vertex heights over the chord of their
    neighbours, interior angles as in :data:`FOOTPRINT_MIN_FEATURE_M`).
    """
    v = np.asarray(footprint, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3:
        return "must be a list of at least 3 [x, y] points"
    if not np.all(np.isfinite(v)):
        return "must be finite"
    turns = polygon_turns(v)
    if np.all(turns < 0):
        return "vertices must be counter-clockwise (they are clockwise)"
    if not np.all(turns > 0):
        return "footprint must be strictly convex (no reflex or collinear vertices)"
    e_in = v - np.roll(v, 1, axis=0)
    e_out = np.roll(v, -1, axis=0) - v
    turning = np.arctan2(turns, np.einsum("ij,ij->i", e_in, e_out)).sum()
    if abs(turning - 2 * np.pi) > 1e-6:
        return (f"footprint must be a simple polygon: its edges turn {turning / (2 * np.pi):.3g} "
                "times around (a star, not a convex polygon)")
    edge = np.linalg.norm(e_out, axis=1)
    if edge.min() < FOOTPRINT_MIN_FEATURE_M:
        return f"footprint is degenerate: an edge is shorter than {FOOTPRINT_MIN_FEATURE_M:g} m"
    chord = v - np.roll(v, 1, axis=0)
    across = np.roll(v, -1, axis=0) - np.roll(v, 1, axis=0)
    height = np.abs(chord[:, 0] * across[:, 1] - chord[:, 1] * across[:, 0]) / np.linalg.norm(across, axis=1)
    if height.min() < FOOTPRINT_MIN_FEATURE_M:
        return (f"footprint is degenerate: a vertex lies within {FOOTPRINT_MIN_FEATURE_M:g} m of the line "
                "through its neighbours (a sliver)")
    interior = np.pi - np.arctan2(turns, np.einsum("ij,ij->i", e_in, e_out))
    if np.degrees(interior.min()) < FOOTPRINT_MIN_ANGLE_DEG:
        return (f"footprint is degenerate: an interior angle is below {FOOTPRINT_MIN_ANGLE_DEG:g} degree "
                "(a sliver)")
    return None


def edge_halfplanes(footprint: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Outward unit normals ``(n, 2)`` and offsets ``(n,)`` of a CCW convex footprint.

    A point ``q`` is strictly inside when ``normals @ q + offsets < 0`` for every edge.
    """
    v = np.asarray(footprint, dtype=float)
    e = np.roll(v, -1, axis=0) - v
    normals = np.stack([e[:, 1], -e[:, 0]], axis=1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    offsets = -np.einsum("ij,ij->i", normals, v)
    return normals, offsets


def points_in_polygon(xy: ArrayLike, footprint: ArrayLike, margin_m: float = 0.0) -> NDArray[np.bool_]:
    """Whether points ``(..., 2)`` lie strictly inside a CCW convex footprint grown by ``margin_m``."""
    normals, offsets = edge_halfplanes(footprint)
    q = np.asarray(xy, dtype=float)
    return np.all(q @ normals.T + offsets < margin_m, axis=-1)


def segment_polygon_overlap(
    p: ArrayLike, q: ArrayLike, footprint: ArrayLike, margin_m: float = 0.0
) -> NDArray[np.bool_]:
    """Whether planar segments ``p→q`` (each ``(..., 2)``) meet the open interior of a footprint.

    Cyrus–Beck clipping of the segment against the footprint's half-planes grown by ``margin_m``;
    touching the boundary is not an overlap.
    """
    normals, offsets = edge_halfplanes(footprint)
    p = np.asarray(p, dtype=float)
    q = np.asarray(q, dtype=float)
    p, q = np.broadcast_arrays(p, q)
    f0 = p @ normals.T + offsets - margin_m  # (..., n): negative inside
    df = (q - p) @ normals.T
    t_lo = np.zeros(p.shape[:-1])
    t_hi = np.ones(p.shape[:-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -f0 / df
    entering = df < 0
    leaving = df > 0
    parallel_out = (df == 0) & (f0 >= 0)
    t_lo = np.maximum(t_lo, np.max(np.where(entering, t, -np.inf), axis=-1))
    t_hi = np.minimum(t_hi, np.min(np.where(leaving, t, np.inf), axis=-1))
    return (t_lo < t_hi) & ~np.any(parallel_out, axis=-1)


@lru_cache(maxsize=64)
def packed_footprints(buildings: tuple[Building, ...]) -> Packed:
    """Vertices, edges, squared edge lengths, outward normals and offsets of all footprints
    ``(n_buildings, n, ...)``, padded to one vertex count by repeating the last vertex (a
    zero-length edge, which changes no distance) and the last half-plane (which changes no inside
    test): the arrays :mod:`minlp_track.kernels.geometry` reads. Cached; read-only."""
    n_max = max((len(b.footprint_m) for b in buildings), default=1)
    shape = (len(buildings), n_max)
    v, e, nrm = np.zeros((*shape, 2)), np.zeros((*shape, 2)), np.zeros((*shape, 2))
    off = np.zeros(shape)
    for h, b in enumerate(buildings):
        fp = np.asarray(b.footprint_m, dtype=float)
        k = len(fp)
        normals, offsets = edge_halfplanes(fp)
        v[h, :k], v[h, k:] = fp, fp[-1]
        e[h, :k] = np.roll(fp, -1, axis=0) - fp
        e[h, k:] = 0.0
        nrm[h, :k], nrm[h, k:] = normals, normals[-1]
        off[h, :k], off[h, k:] = offsets, offsets[-1]
    len2 = np.einsum("hni,hni->hn", e, e)
    out: Packed = (v, e, np.where(len2 > 0, len2, 1.0), nrm, off)
    for arr in out:
        arr.setflags(write=False)
    return out


def footprint_distances(xy: ArrayLike, buildings: Sequence[Building]) -> NDArray[np.float64]:
    """Signed distance ``(..., n_buildings)`` from ground points ``(..., 2)`` to each footprint:
    positive outside (Euclidean distance to the polygon), negative inside (minus the distance to
    the nearest edge). Compiled (:func:`minlp_track.kernels.geometry.footprint_distance`)."""
    p = np.asarray(xy, dtype=float)
    if not buildings:
        return np.zeros((*p.shape[:-1], 0))
    flat = np.ascontiguousarray(p.reshape(-1, 2))
    out = kgeo.footprint_distance_table(flat, *packed_footprints(tuple(buildings)))
    return out.reshape(*p.shape[:-1], len(buildings))


def paired_footprint_distances(xy: ArrayLike, buildings: Sequence[Building],
                               which: ArrayLike) -> NDArray[np.float64]:
    """Signed distance ``(P,)`` from each point ``xy (P, 2)`` to its own footprint
    ``buildings[which[p]]`` (same convention as :func:`footprint_distances`)."""
    p = np.ascontiguousarray(np.asarray(xy, dtype=float).reshape(-1, 2))
    w = np.ascontiguousarray(np.asarray(which, dtype=np.intp).ravel())
    return kgeo.paired_footprint_distance(p, w, *packed_footprints(tuple(buildings)))


def polygons_overlap(a: ArrayLike, b: ArrayLike, tol_m: float = 1e-9) -> bool:
    """Whether two convex polygons' interiors intersect (separating-axis test; touching is not)."""
    pa = np.asarray(a, dtype=float)
    pb = np.asarray(b, dtype=float)
    for poly in (pa, pb):
        normals, _ = edge_halfplanes(poly if polygon_area(poly) > 0 else poly[::-1])
        for n in normals:
            sa, sb = pa @ n, pb @ n
            if sa.max() <= sb.min() + tol_m or sb.max() <= sa.min() + tol_m:
                return False
    return True


def inflate_footprint(footprint: ArrayLike, margin_m: float) -> NDArray[np.float64]:
    """Move every edge of a CCW convex footprint outward by ``margin_m`` (mitred corners).

    The result contains every point within ``margin_m`` of the original footprint.
    """
    v = np.asarray(footprint, dtype=float)
    if margin_m == 0.0:
        return v.copy()
    normals, _ = edge_halfplanes(v)
    n_prev = np.roll(normals, 1, axis=0)  # normal of the edge ending at vertex k
    bisector = (normals + n_prev) / (1.0 + np.einsum("ij,ij->i", normals, n_prev))[:, None]
    return v + margin_m * bisector


# ----------------------------------------------------------------------------------------------
# Prisms, faces and Plücker coordinates
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Faces:
    """All faces of a set of convex prisms, packed for vectorised tests.

    Attributes
    ----------
    normal:
        ``(F, 3)`` outward unit normals :math:`\\nu_{h\\ell}` of (8).
    offset:
        ``(F,)`` offsets :math:`d_{h\\ell}`: a point :math:`P` is on the outer side of face
        :math:`\\ell` of building :math:`h` when :math:`P \\cdot \\nu_{h\\ell} + d_{h\\ell} > 0`.
    edge_a, edge_b:
        ``(F, E, 3)`` directed edges :math:`a \\to b` of each face, counter-clockwise seen from
        outside; faces with fewer than ``E`` edges are padded (see ``edge_mask``).
    edge_mask:
        ``(F, E)`` true for real edges. Padding repeats a real edge of the same face, so it never
        changes the minimum or maximum of a face's side products.
    building:
        ``(F,)`` index of the building each face belongs to.
    plucker:
        ``(F, E, 6)``: Plücker coordinates of every edge arranged as ``(m, d)``, so that
        ``d_l · plucker[..., :3] + m_l · plucker[..., 3:]`` is the side operator of a line
        ``(d_l, m_l)`` with it (what the compiled test :mod:`minlp_track.kernels.geometry` reads).
    start:
        ``(n_buildings + 1,)``: the faces of building h are ``start[h]:start[h+1]``.
    box:
        ``(n_buildings, 6)``: each (grown) building's bounding box, minimum then maximum corner.
    """

    normal: NDArray[np.float64]
    offset: NDArray[np.float64]
    edge_a: NDArray[np.float64]
    edge_b: NDArray[np.float64]
    edge_mask: NDArray[np.bool_]
    building: NDArray[np.int64]
    plucker: NDArray[np.float64]
    start: NDArray[np.int64]
    box: NDArray[np.float64]

    @property
    def n_faces(self) -> int:
        return int(self.normal.shape[0])


def prism_faces(footprint: ArrayLike, height_m: float) -> list[NDArray[np.float64]]:
    """Vertex loops ``(k, 3)`` of a prism's walls and roof, each counter-clockwise seen from outside."""
    v = np.asarray(footprint, dtype=float)
    n = len(v)
    loops = []
    for k in range(n):
        a, b = v[k], v[(k + 1) % n]
        loops.append(
            np.array([[a[0], a[1], 0.0], [b[0], b[1], 0.0], [b[0], b[1], height_m], [a[0], a[1], height_m]])
        )
    loops.append(np.column_stack([v, np.full(n, height_m)]))
    return loops


@lru_cache(maxsize=64)
def _faces_cached(buildings: tuple[Building, ...], margin_m: float) -> Faces:
    loops: list[NDArray[np.float64]] = []
    owner: list[int] = []
    for h, b in enumerate(buildings):
        fp = inflate_footprint(b.footprint_m, margin_m)
        for loop in prism_faces(fp, b.height_m + margin_m):
            loops.append(loop)
            owner.append(h)
    n_edges = max((len(lp) for lp in loops), default=4)
    n_faces = len(loops)
    edge_a = np.zeros((n_faces, n_edges, 3))
    edge_b = np.zeros((n_faces, n_edges, 3))
    mask = np.zeros((n_faces, n_edges), dtype=bool)
    normal = np.zeros((n_faces, 3))
    offset = np.zeros(n_faces)
    for f, loop in enumerate(loops):
        k = len(loop)
        edge_a[f, :k] = loop
        edge_b[f, :k] = np.roll(loop, -1, axis=0)
        edge_a[f, k:] = edge_a[f, k - 1]  # padding: repeat the last real edge
        edge_b[f, k:] = edge_b[f, k - 1]
        mask[f, :k] = True
        nrm = np.cross(loop[1] - loop[0], loop[2] - loop[1])
        nrm /= np.linalg.norm(nrm)
        normal[f] = nrm
        offset[f] = -float(nrm @ loop[0])
    de, me = plucker(edge_a, edge_b)
    lines = np.ascontiguousarray(np.concatenate([me, de], axis=-1)).reshape(n_faces, n_edges, 6)
    building = np.asarray(owner, dtype=np.int64)
    start = np.concatenate([[0], np.cumsum(np.bincount(building, minlength=len(buildings)))]).astype(np.int64)
    box = np.zeros((len(buildings), 6))
    for h in range(len(buildings)):
        corners = edge_a[start[h]:start[h + 1]].reshape(-1, 3)
        box[h, :3], box[h, 3:] = corners.min(axis=0), corners.max(axis=0)
    for arr in (edge_a, edge_b, mask, normal, offset, building, lines, start, box):
        arr.setflags(write=False)
    return Faces(normal, offset, edge_a, edge_b, mask, building, lines, start, box)


def building_faces(buildings: Sequence[Building], margin_m: float = 0.0) -> Faces:
    """Faces of the given buildings, each grown outward by ``margin_m`` (cached; arrays read-only)."""
    if margin_m < 0:
        raise ValueError(f"margin_m = {margin_m!r}: must be >= 0")
    return _faces_cached(tuple(buildings), float(margin_m))


def plucker(a: ArrayLike, b: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Plücker coordinates ``(d, m) = (b - a, a × b)`` of the lines through ``a`` and ``b``."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return b - a, cross(a, b)


def cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Cross product over the last axis (``numpy.cross`` is several times slower on small arrays)."""
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1]
    out[..., 1] = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    out[..., 2] = a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]
    return out


def side(
    line1: tuple[ArrayLike, ArrayLike], line2: tuple[ArrayLike, ArrayLike]
) -> NDArray[np.float64]:
    """Side operator :math:`G(\\Lambda_1, \\Lambda_2) = d_1 \\cdot m_2 + d_2 \\cdot m_1` (broadcasts)."""
    d1, m1 = (np.asarray(x, dtype=float) for x in line1)
    d2, m2 = (np.asarray(x, dtype=float) for x in line2)
    return np.sum(d1 * m2, axis=-1) + np.sum(d2 * m1, axis=-1)


def blocked(
    a: ArrayLike, b: ArrayLike, faces: Faces, mode: LosMode = "segment"
) -> NDArray[np.bool_]:
    """Whether any face blocks the line/segment between ``a`` and ``b`` (broadcast ``(..., 3)``).

    A face blocks a line when the line's side products with all the face's edges share one sign,
    zero included (closed faces: a line through an edge or corner is blocked); a segment, when
    in addition its end points lie strictly on opposite sides of the face's plane. Compiled
    (:func:`minlp_track.kernels.geometry.pair_blocked`).
    """
    if mode not in ("line", "segment"):
        raise ValueError(f"mode = {mode!r}: must be 'line' or 'segment'")
    a_arr, b_arr = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    if a_arr.shape[-1] != 3:
        raise ValueError(f"points must have shape (..., 3), got {a_arr.shape}")
    shape = a_arr.shape[:-1]
    a_flat = np.ascontiguousarray(a_arr.reshape(-1, 3))
    b_flat = np.ascontiguousarray(b_arr.reshape(-1, 3))
    out = kgeo.blocked_pairs(a_flat, b_flat, faces.normal, faces.offset, faces.plucker, faces.start,
                             faces.box, mode == "segment")
    return out.reshape(shape)


def line_of_sight(
    scenario: Scenario,
    uav_xyz: ArrayLike,
    target_xyz: ArrayLike,
    mode: LosMode = "segment",
    margin_m: float = 0.0,
) -> NDArray[np.bool_]:
    """Line of sight between UAV and target positions, vectorised.

    Parameters
    ----------
    scenario:
        Supplies the buildings.
    uav_xyz, target_xyz:
        Arrays of shape ``(..., 3)`` that broadcast against each other.
    mode:
        ``"segment"`` (exact, default) or ``"line"`` (the literal infinite-line test of (15)–(25)).
    margin_m:
        Grow every building by this much first (robust strict inequality (16)).

    Returns
    -------
    numpy.ndarray of bool, the broadcast shape without the last axis: true where nothing blocks.
    """
    return ~blocked(uav_xyz, target_xyz, building_faces(scenario.buildings, margin_m), mode)


def inside_buildings(
    buildings: Sequence[Building], xyz: ArrayLike, margin_m: float = 0.0
) -> NDArray[np.bool_]:
    """Whether points ``(..., 3)`` lie strictly inside any building grown by ``margin_m``.

    This is the negation of (8)–(9): a point is outside a building when it is on the outer side of
    at least one of its faces.
    """
    p = np.asarray(xyz, dtype=float)
    out = np.zeros(p.shape[:-1], dtype=bool)
    for b in buildings:
        in_xy = points_in_polygon(p[..., :2], b.footprint_m, margin_m)
        out |= in_xy & (p[..., 2] < b.height_m + margin_m) & (p[..., 2] > -margin_m)
    return out
