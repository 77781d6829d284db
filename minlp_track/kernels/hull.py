r"""Compiled pieces of the decomposition ("hull") bound: the tangent plane's terms at a reference
information sequence, the certified upper bound of one UAV's weighted information over a box of
its own controls, and that weighted information at plans. The maths — why the per-UAV problems
bound the joint one, and why each piece here bounds its part — is in
:mod:`minlp_track.exact.hull_bound`; the box bound reuses the discs, screens, shadow test and
dominating matrices of :mod:`minlp_track.kernels.box` and the Taylor / centred form of
:mod:`minlp_track.kernels.tangent`, called with one UAV's arrays (``U = 1``).

Array layouts: one UAV's boxes ``lo, hi (N, 1, H, 2)``; the weights ``W (H, J, 2, 2)``; and the
UAV's constants in one tuple ``uav`` (built by :class:`minlp_track.exact.hull_bound._UavProblem`):

``(a, dt, x0, y0, th0 (1,), alt (1,), targets (H, J, 3), rc (1, 8), range_max, contact,
shadows, triangles, screens, footprints)`` — a its index in the window (the shadows are indexed
by the disc index ``a H + k``), its start, its radar constants (columns ``RC_*`` of
:mod:`minlp_track.kernels.box`), ``contact = (limited, c0 (H, 2), r0 (H,), dz2, comm_r2)`` (the
owner's discs over its whole control box; ``limited`` false for the owner and without the comms
limit), the window's shadows ``(start, wedge, front)`` and packed ``triangles``, ``screens =
(mask (1, F), pad (1, F), loiter_mask (1, F), limits (1, 2), has_area, area, tol, loiter)`` and the
packed ``footprints`` of :func:`~minlp_track.kernels.box.box_bounds`.

Each step's quadtree (:func:`grid_max`) is ``grid = (origin (H, 2), side (H,), levels, cache,
cells, bounds, refinements)`` (:func:`grid_tables`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit
from .box import (
    MU_GRID,
    disc_hidden,
    first_bad_step,
    ground_offset,
    information_above,
    loiter_impossible,
    uav_discs,
)
from .dynamics import rollout_row
from .geometry import footprint_distance, pair_blocked
from .kalman import objective_one, propagate_one
from .tangent import (
    adjoint_weights,
    hessian_entries,
    information_spread,
    largest_eigenvalue_bound,
    tangent_scratch,
    weighted_information,
)
from .window import add_information

_NO_FINAL = (0.0, 0.0, 0.0)  # grid_max's ``final`` at a step that is not the last


@jit
def information_objective(info: NDArray[np.float64], p0: NDArray[np.float64], phi: NDArray[np.float64],
                          qd: NDArray[np.float64], gamma: NDArray[np.float64], dt: float,
                          full: bool) -> float:
    """Objective (1) of the discrete rule for the fused information ``info (H, J, 2, 2)``."""
    n_h, n_j = info.shape[0], info.shape[1]
    cov = np.empty((n_h, n_j, 4, 4))
    propagate_one(p0, phi, qd, info, cov, np.empty((4, 4)), np.empty((4, 4)))
    return objective_one(cov, gamma, dt, full, np.empty((n_h, n_j)))


@jit
def reference_terms(info: NDArray[np.float64], p0: NDArray[np.float64], phi: NDArray[np.float64],
                    qd: NDArray[np.float64], gamma: NDArray[np.float64], dt: float,
                    full: bool) -> tuple[float, NDArray[np.float64]]:
    r"""At the reference information :math:`S^\circ` = ``info (H, J, 2, 2)``: objective (1)
    :math:`F(S^\circ)` and the weights :math:`W = -\partial F/\partial S(S^\circ)` ``(H, J, 2, 2)``
    (:func:`minlp_track.kernels.tangent.adjoint_weights`)."""
    n_h, n_j = info.shape[0], info.shape[1]
    cov = np.empty((n_h, n_j, 4, 4))
    propagate_one(p0, phi, qd, info, cov, np.empty((4, 4)), np.empty((4, 4)))
    f = objective_one(cov, gamma, dt, full, np.empty((n_h, n_j)))
    w = np.empty((n_h, n_j, 2, 2))
    adjoint_weights(phi, qd, cov, gamma, dt, full, w, np.empty((5, 4, 4)))
    return f, w


# ---------------------------------------------------------------------------------------------
# one disc: what it may see, whether it may be flown
# ---------------------------------------------------------------------------------------------


@inline
def _visible(cx: float, cy: float, r: float, k: int, j: int, uav: tuple[Any, ...]) -> bool:
    """Whether some point of the disc may see target j at step k: within radar range and not
    proved hidden by a shadow of (UAV a, step k) (:func:`~minlp_track.kernels.box.disc_hidden`)."""
    a, targets, alt, range_max = uav[0], uav[6], uav[5], uav[8]
    start, wedge, front = uav[10]
    sv, se, sl, sn, so = uav[11]
    dz = targets[k, j, 2] - alt[0]
    _, _, _, x_lo, _ = ground_offset(cx, cy, r, targets[k, j, 0], targets[k, j, 1])
    if not math.sqrt(x_lo + dz * dz) <= range_max:
        return False
    g = (a * targets.shape[0] + k) * targets.shape[1] + j
    return not disc_hidden(cx, cy, r, start[g], start[g + 1], wedge, front, sv, se, sl, sn, so)


@inline
def _may_talk(cx: float, cy: float, r: float, k: int, uav: tuple[Any, ...]) -> bool:
    """Whether some point of the disc may be within the owner's comms reach at step k (always,
    for the owner itself and without the comms limit): the least 3-D distance between the disc
    and the owner's disc."""
    limited, c0, r0, dz2, comm_r2 = uav[9]
    if not limited:
        return True
    dx, dy = cx - c0[k, 0], cy - c0[k, 1]
    apart = max(0.0, math.sqrt(dx * dx + dy * dy) - r - r0[k])
    return apart * apart + dz2 <= comm_r2


@inline
def _excluded(cx: float, cy: float, r: float, uav: tuple[Any, ...]) -> bool:
    """Whether no point of the disc is a position the UAV may take at a step: the disc lies
    wholly outside the area, or deeper than the pad inside one of its screened footprints (the
    rules of :func:`~minlp_track.kernels.box.first_bad_step` for one disc)."""
    mask, pad, _, _, has_area, area, tol, _ = uav[12]
    fv, fe, fl, fn, fo = uav[13]
    if has_area and (cx - r > area[1, 0] + tol or cx + r < area[0, 0] - tol
                     or cy - r > area[1, 1] + tol or cy + r < area[0, 1] - tol):
        return True
    for f in range(fv.shape[0]):
        if mask[0, f] and footprint_distance(cx, cy, f, fv, fe, fl, fn, fo) < -(r + pad[0, f]):
            return True
    return False


@inline
def _circle_blocked(cx: float, cy: float, spread: float, rho: float, uav: tuple[Any, ...]) -> bool:
    """Whether the loiter circle of radius ρ around every centre within ``spread`` of ``(cx,
    cy)`` reaches more than the tolerance into one grown building of the loiter rule, or out of
    the area."""
    _, _, loiter_mask, _, has_area, area, tol, _ = uav[12]
    fv, fe, fl, fn, fo = uav[13]
    if has_area and (cx + spread < area[0, 0] + rho - tol or cx - spread > area[1, 0] - rho + tol
                     or cy + spread < area[0, 1] + rho - tol or cy - spread > area[1, 1] - rho + tol):
        return True
    for f in range(fv.shape[0]):
        if loiter_mask[0, f] and footprint_distance(cx, cy, f, fv, fe, fl, fn, fo) + spread < rho - tol:
            return True
    return False


@inline
def _loiter_blocked(qx: float, qy: float, r: float, mid: float, width: float, uav: tuple[Any, ...]) -> bool:
    """Whether no final state with its position in the disc and its heading in ``mid ± width/2``
    has a clear loiter circle (the terminal loiter rule): the rule of
    :func:`~minlp_track.kernels.box.loiter_impossible` for the disc, and also a circle that leaves
    the area for every such state (the evaluator counts that too). The circle's centre is the
    position moved by ρ normal to the heading; over the heading interval it moves by at most
    :math:`\\rho\\,2\\sin(w/4)`, and the disc adds its radius."""
    dt, limits, loiter = uav[1], uav[12][3], uav[12][7]
    if not loiter:
        return False
    rho = limits[0, 0] * dt / limits[0, 1]
    lx, ly = -math.sin(mid) * rho, math.cos(mid) * rho
    spread = r + rho * 2.0 * math.sin(min(width, 2.0 * math.pi) / 4.0)
    return (_circle_blocked(qx + lx, qy + ly, spread, rho, uav)
            and _circle_blocked(qx - lx, qy - ly, spread, rho, uav))


# ---------------------------------------------------------------------------------------------
# each step's quadtree: the step's term bounded over squares
# ---------------------------------------------------------------------------------------------


@inline
def _square_parts(qx: float, qy: float, h: float, k: int, uav: tuple[Any, ...], w: NDArray[np.float64],
                  work: NDArray[np.float64]) -> tuple[float, float]:
    r"""Two upper bounds on :math:`\sum_j \bar\psi_{akj}(p)\langle W_{jk}, R^{-1}(t_{jk} - p)\rangle`
    over the square of centre ``(qx, qy)`` and half-side h, over the targets its circumscribed
    disc may see (:func:`_may_talk`, :func:`_visible`): the Taylor form :math:`G(q) +
    (|\partial_xG| + |\partial_yG|)h + \Lambda^+h^2` (:math:`|p - q|^2 \le 2h^2`; Λ bounds the
    largest eigenvalue of the Hessian over the square, from the interval entries of
    :func:`~minlp_track.kernels.tangent.hessian_entries`) and the dominating matrices'
    :math:`\sum_j\langle W, \bar M\rangle` (:func:`~minlp_track.kernels.box.information_above`).
    Both -inf where no position of the square is allowed (:func:`_excluded`)."""
    alt, targets, rc = uav[5], uav[6], uav[7]
    r = h * math.sqrt(2.0) * (1.0 + 1e-12)
    if _excluded(qx, qy, r, uav):
        return -math.inf, -math.inf
    if not _may_talk(qx, qy, r, k, uav):
        return 0.0, 0.0
    g_c = gx = gy = flat = 0.0
    h00_0 = h00_1 = h01_0 = h01_1 = h11_0 = h11_1 = 0.0
    for j in range(targets.shape[1]):
        if not _visible(qx, qy, r, k, j, uav):
            continue
        tx, ty, dz = targets[k, j, 0], targets[k, j, 1], targets[k, j, 2] - alt[0]
        w00, w01, w11 = w[k, j, 0, 0], w[k, j, 0, 1], w[k, j, 1, 1]
        ox, oy, dist, x_lo, x_hi = ground_offset(qx, qy, r, tx, ty)
        m00, m01, m11 = information_above(ox, oy, dist, r, x_lo, x_hi, dz, rc, 0, work)
        flat += w00 * m00 + 2.0 * w01 * m01 + w11 * m11
        g, dgx, dgy = weighted_information(tx - qx, ty - qy, dz, w00, w01, w11, rc, 0)
        g_c += g
        gx -= dgx  # d = t - p: the gradient in p is minus the gradient in d
        gy -= dgy
        e = hessian_entries(tx - qx - h, tx - qx + h, ty - qy - h, ty - qy + h, x_lo, x_hi, dz * dz,
                            w00, w01, w11, rc, 0)
        h00_0, h00_1, h01_0, h01_1 = h00_0 + e[0], h00_1 + e[1], h01_0 + e[2], h01_1 + e[3]
        h11_0, h11_1 = h11_0 + e[4], h11_1 + e[5]
    lam = max(largest_eigenvalue_bound(h00_0, h00_1, h01_0, h01_1, h11_0, h11_1), 0.0)
    taylor = g_c + (abs(gx) + abs(gy)) * h + lam * h * h
    return (math.inf if taylor != taylor else taylor), (math.inf if flat != flat else flat)


@inline
def _square_bound(qx: float, qy: float, h: float, k: int, uav: tuple[Any, ...], w: NDArray[np.float64],
                  work: NDArray[np.float64]) -> float:
    """The smaller of :func:`_square_parts` (-inf: no position of the square is allowed)."""
    taylor, flat = _square_parts(qx, qy, h, k, uav, w, work)
    return min(taylor, flat)


@jit
def grid_tables(n_h: int, levels: int, refinements: int) -> tuple[NDArray[np.float64], NDArray[np.int64],
                                                                  NDArray[np.float64]]:
    """The cache of :func:`grid_max` — ``(H, (4^(levels+1) - 1) / 3)`` squares of every level,
    NaN where not computed yet — and its work lists (up to ``64 + 3 refinements`` squares)."""
    cap = 64 + 3 * refinements
    return (np.full((n_h, (4 ** (levels + 1) - 1) // 3), np.nan), np.empty((cap, 3), dtype=np.int64),
            np.empty(cap))


@inline
def _meets(cx: float, cy: float, r: float, x0: float, y0: float, size: float, i: int, j: int) -> bool:
    """Whether square (i, j) of side ``size`` from ``(x0, y0)`` meets the disc (with a relative
    1e-12 to spare)."""
    lx, ly = x0 + i * size, y0 + j * size
    dx = max(0.0, lx - cx, cx - (lx + size))
    dy = max(0.0, ly - cy, cy - (ly + size))
    return dx * dx + dy * dy <= r * r * (1.0 + 1e-12) + 1e-18


@inline
def _leaf(k: int, level: int, i: int, j: int, grid: tuple[Any, ...], uav: tuple[Any, ...],
          w: NDArray[np.float64], work: NDArray[np.float64], final: tuple[float, float, float]) -> float:
    """:func:`_square_bound` of square (i, j) of step k's quadtree at ``level`` (computed once,
    kept in the cache); and -inf at the last step (``final = (1, mid, width)``, the box's final
    heading interval) where no final state in the square with its heading in the interval has a
    clear loiter circle (:func:`_loiter_blocked`; not kept: it is of one box)."""
    origin, side, _, cache, _, _, _ = grid
    n = 2 ** level
    size = side[k] / n
    qx, qy = origin[k, 0] + (i + 0.5) * size, origin[k, 1] + (j + 0.5) * size
    idx = (4 ** level - 1) // 3 + i * n + j
    v = cache[k, idx]
    if v != v:
        v = _square_bound(qx, qy, 0.5 * size, k, uav, w, work)
        cache[k, idx] = v
    if final[0] != 0.0 and v > -math.inf:
        if _loiter_blocked(qx, qy, 0.5 * size * math.sqrt(2.0) * (1.0 + 1e-12), final[1], final[2], uav):
            return -math.inf
    return v


@inline
def _first_squares(k: int, cx: float, cy: float, r: float, grid: tuple[Any, ...], uav: tuple[Any, ...],
                   w: NDArray[np.float64], work: NDArray[np.float64],
                   final: tuple[float, float, float]) -> int:
    """The squares of step k's quadtree that meet the disc, at the coarsest level whose squares
    are at most its radius (the finest if none; so at most 25), into ``grid``'s lists with their
    bounds; how many."""
    origin, side, levels, _, cells, bounds, _ = grid
    x0, y0, full = origin[k, 0], origin[k, 1], side[k]
    level = levels
    while level > 0 and full / 2.0 ** (level - 1) <= r:
        level -= 1
    n = 2 ** level
    size = full / n
    i0, i1 = max(math.floor((cx - r - x0) / size), 0), min(math.floor((cx + r - x0) / size), n - 1)
    j0, j1 = max(math.floor((cy - r - y0) / size), 0), min(math.floor((cy + r - y0) / size), n - 1)
    m = 0
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            if _meets(cx, cy, r, x0, y0, size, i, j):
                cells[m, 0], cells[m, 1], cells[m, 2] = level, i, j
                bounds[m] = _leaf(k, level, i, j, grid, uav, w, work, final)
                m += 1
    return m


@inline
def _refine(k: int, cx: float, cy: float, r: float, top: int, m: int, grid: tuple[Any, ...],
            uav: tuple[Any, ...], w: NDArray[np.float64], work: NDArray[np.float64],
            final: tuple[float, float, float]) -> int:
    """Square ``top`` of the lists replaced by its children that meet the disc (none: dropped,
    which only rounding can cause); the lists' new length."""
    origin, side, _, _, cells, bounds, _ = grid
    lv, ti, tj = cells[top, 0] + 1, 2 * cells[top, 1], 2 * cells[top, 2]
    size = side[k] / 2 ** lv
    slot = top
    for d in range(4):
        i, j = ti + d // 2, tj + d % 2
        if _meets(cx, cy, r, origin[k, 0], origin[k, 1], size, i, j):
            if slot < 0:
                slot = m
                m += 1
            cells[slot, 0], cells[slot, 1], cells[slot, 2] = lv, i, j
            bounds[slot] = _leaf(k, lv, i, j, grid, uav, w, work, final)
            slot = -1
    if slot >= 0:
        bounds[top] = -math.inf
    return m


@inline
def grid_max(k: int, cx: float, cy: float, r: float, grid: tuple[Any, ...], uav: tuple[Any, ...],
             w: NDArray[np.float64], work: NDArray[np.float64], final: tuple[float, float, float]) -> float:
    r"""An upper bound on UAV a's step-k term of :math:`\Phi_a` at every allowed position of the
    disc (-inf: none), by a small branch and bound on step k's quadtree: the squares that meet
    the disc (:func:`_first_squares`), then, up to ``refinements`` times, the square of the
    largest bound replaced by its children that meet the disc (until that square is of the finest
    level); the largest :func:`_leaf` bound of the squares kept. The squares kept always cover
    the part of the disc inside the quadtree's square ``origin[k] + [0, side[k]]^2``, which holds
    every position the UAV can reach at step k (so the part of the disc outside it holds none).
    ``final``: see :func:`_leaf` (:data:`_NO_FINAL` but at the last step)."""
    levels, cells, bounds, refinements = grid[2], grid[4], grid[5], grid[6]
    m = _first_squares(k, cx, cy, r, grid, uav, w, work, final)
    for _ in range(refinements):
        top = -1
        for q in range(m):
            if top < 0 or bounds[q] > bounds[top]:
                top = q
        if top < 0 or cells[top, 0] >= levels or bounds[top] == -math.inf:
            break
        m = _refine(k, cx, cy, r, top, m, grid, uav, w, work, final)
    best = -math.inf
    for q in range(m):
        best = max(best, bounds[q])
    return best


# ---------------------------------------------------------------------------------------------
# one box of one UAV
# ---------------------------------------------------------------------------------------------


@inline
def _disc_information(k: int, centres: NDArray[np.float64], radii: NDArray[np.float64], uav: tuple[Any, ...],
                      w: NDArray[np.float64], vis: NDArray[np.bool_], xr: NDArray[np.float64],
                      mbar: NDArray[np.float64], work: NDArray[np.float64]) -> float:
    r"""Step k of one box: ``vis[0, k]`` the targets its disc may see (contact, range, shadows),
    their squared ground-range intervals ``xr`` and dominating matrices ``mbar``; returns
    :math:`\sum_j \langle W, \bar M\rangle` over them."""
    alt, targets, rc = uav[5], uav[6], uav[7]
    cx, cy, r = centres[0, k, 0], centres[0, k, 1], radii[0, k]
    talk = _may_talk(cx, cy, r, k, uav)
    flat = 0.0
    for j in range(targets.shape[1]):
        vis[0, k, j] = talk and _visible(cx, cy, r, k, j, uav)
        if not vis[0, k, j]:
            continue
        dz = targets[k, j, 2] - alt[0]
        ox, oy, dist, x_lo, x_hi = ground_offset(cx, cy, r, targets[k, j, 0], targets[k, j, 1])
        xr[0, k, j, 0] = x_lo
        xr[0, k, j, 1] = x_hi
        m00, m01, m11 = information_above(ox, oy, dist, r, x_lo, x_hi, dz, rc, 0, work)
        mbar[0, k, j, 0], mbar[0, k, j, 1], mbar[0, k, j, 2] = m00, m01, m11
        flat += w[k, j, 0, 0] * m00 + 2.0 * w[k, j, 0, 1] * m01 + w[k, j, 1, 1] * m11
    return flat


@inline
def _centre_value(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, uav: tuple[Any, ...],
                  vis: NDArray[np.bool_], scratch: tuple[NDArray[np.float64], ...]) -> float:
    r"""Box b's centre and half-widths into ``scratch``
    (:func:`~minlp_track.kernels.tangent.tangent_scratch` of one UAV), the centre plan's trajectory,
    and :math:`\sum_{(k,j) \in V} \langle W_{jk}, R^{-1}\rangle` at its positions."""
    dt, x0, y0, th0, alt, targets, rc = uav[1], uav[2], uav[3], uav[4], uav[5], uav[6], uav[7]
    centre, half, xy, th, w = scratch[0], scratch[1], scratch[2], scratch[3], scratch[7]
    n_h = lo.shape[2]
    for i in range(n_h):
        for q in range(2):
            centre[0, i, q] = 0.5 * (lo[b, 0, i, q] + hi[b, 0, i, q])
            half[0, i, q] = 0.5 * (hi[b, 0, i, q] - lo[b, 0, i, q])
    rollout_row(x0, y0, th0[0], centre[0, :, 0], centre[0, :, 1], dt, xy[0], th[0])
    g_c = 0.0
    for k in range(n_h):
        px, py = xy[0, k + 1, 0], xy[0, k + 1, 1]
        for j in range(targets.shape[1]):
            if vis[0, k, j]:
                g_c += weighted_information(targets[k, j, 0] - px, targets[k, j, 1] - py,
                                            targets[k, j, 2] - alt[0], w[k, j, 0, 0], w[k, j, 0, 1],
                                            w[k, j, 1, 1], rc, 0)[0]
    return g_c


@inline
def _screened(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, centres: NDArray[np.float64],
              radii: NDArray[np.float64], uav: tuple[Any, ...]) -> bool:
    """Whether the UAV's own screens prove box b to hold no plan it may fly alone: buildings and
    area (:func:`~minlp_track.kernels.box.first_bad_step`; one UAV, so no separation) and the
    loiter rule (:func:`~minlp_track.kernels.box.loiter_impossible`)."""
    dt, th0 = uav[1], uav[4]
    mask, pad, loiter_mask, limits, has_area, area, tol, _ = uav[12]
    fv, fe, fl, fn, fo = uav[13]
    if first_bad_step(0, centres, radii, mask, pad, fv, fe, fl, fn, fo, has_area, area, -math.inf,
                      tol) < lo.shape[2]:
        return True
    return loiter_impossible(lo, hi, b, centres, radii, th0, dt, limits, loiter_mask, fv, fe, fl, fn, fo, tol)


@inline
def _final_heading(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int,
                   th0: float) -> tuple[float, float, float]:
    """``(1, mid, width)`` of box b's final heading interval (:func:`_leaf`'s ``final``)."""
    s_lo = 0.0
    s_hi = 0.0
    for i in range(lo.shape[2]):
        s_lo += lo[b, 0, i, 1]
        s_hi += hi[b, 0, i, 1]
    return 1.0, th0 + 0.5 * (s_lo + s_hi), s_hi - s_lo


@inline
def _step_caps(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, centres: NDArray[np.float64],
               radii: NDArray[np.float64], uav: tuple[Any, ...], w: NDArray[np.float64],
               grid: tuple[Any, ...], vis: NDArray[np.bool_], xr: NDArray[np.float64],
               mbar: NDArray[np.float64], work: NDArray[np.float64]) -> float:
    """Per step of box b, what its disc may see (:func:`_disc_information`) and the smaller of
    the dominating matrices' bound and the quadtree's (:func:`grid_max`), the matrices scaled
    down to it (only their weighted sum is read); the sum of these per-step bounds, or -inf if
    some step has no allowed position (the box holds no plan the UAV may fly)."""
    n_h = lo.shape[2]
    flat = 0.0
    for k in range(n_h):
        f_k = _disc_information(k, centres, radii, uav, w, vis, xr, mbar, work)
        final = _final_heading(lo, hi, b, uav[4][0]) if k == n_h - 1 else _NO_FINAL
        q_k = grid_max(k, centres[0, k, 0], centres[0, k, 1], radii[0, k], grid, uav, w, work, final)
        if q_k == -math.inf:
            return -math.inf
        q_k = max(q_k, 0.0)
        if q_k < f_k:
            for j in range(mbar.shape[2]):
                for c in range(3):
                    mbar[0, k, j, c] *= q_k / f_k
            f_k = q_k
        flat += f_k
    return flat


@jit
def uav_box_upper(lo: NDArray[np.float64], hi: NDArray[np.float64], uav: tuple[Any, ...],
                  weights: NDArray[np.float64], grid: tuple[Any, ...]) -> tuple[
                      NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
    r"""Upper bounds ``(N,)`` on :math:`\Phi_a(u) = \sum_{kj}\bar\psi_{akj}(u)\,\langle W_{kj},
    R^{-1}_{akj}(u)\rangle` over UAV a's boxes ``lo, hi (N, 1, H, 2)`` (``uav``: the module
    docstring), which boxes hold no plan feasible for the UAV alone ``(N,)`` (their bound is then
    -inf), and each box's per-control shares of its spread ``(N, 1, H, 2)`` (how much each
    control's interval costs the bound; the search splits the largest).

    Per box: the discs (:func:`~minlp_track.kernels.box.uav_discs`); the UAV's own screens
    (:func:`_screened`); per step what the disc may see and the step's "flat" bound
    (:func:`_step_caps`: the dominating matrices or the quadtree, -inf: the box is infeasible);
    then the centre's value plus the Taylor / centred-form spread
    (:func:`~minlp_track.kernels.tangent.information_spread`, which takes per step the smaller of
    its Taylor form and that flat bound), or the flat bounds' sum if smaller. A NaN bound
    becomes +inf."""
    n_b, n_h = lo.shape[0], lo.shape[2]
    n_j = uav[6].shape[1]
    ub = np.empty(n_b)
    infeasible = np.zeros(n_b, dtype=np.bool_)
    scores = np.zeros((n_b, 1, n_h, 2))
    centres = np.empty((1, n_h, 2))
    radii = np.empty((1, n_h))
    vis = np.zeros((1, n_h, n_j), dtype=np.bool_)
    xr = np.zeros((1, n_h, n_j, 2))
    mbar = np.zeros((1, n_h, n_j, 3))
    work = np.empty((2, len(MU_GRID)))
    scratch = tangent_scratch(1, n_h, n_j)
    scratch[7][:] = weights
    for b in range(n_b):
        uav_discs(lo, hi, b, 0, uav[2], uav[3], uav[4][0], uav[1], centres, radii)
        flat = -math.inf
        if not _screened(lo, hi, b, centres, radii, uav):
            flat = _step_caps(lo, hi, b, centres, radii, uav, weights, grid, vis, xr, mbar, work)
        if flat == -math.inf:
            infeasible[b] = True
            ub[b] = -math.inf
            continue
        g_c = _centre_value(lo, hi, b, uav, vis, scratch)
        spread = information_spread(lo, hi, b, centres, radii, vis, xr, mbar, uav[6], uav[5], uav[4], uav[1],
                                    uav[7], scratch, scores[b])
        taylor = g_c + spread
        if taylor != taylor:
            taylor = math.inf
        if flat != flat:
            flat = math.inf
        ub[b] = min(taylor, flat)
    return ub, infeasible, scores


# ---------------------------------------------------------------------------------------------
# the lower side: Phi_a at plans
# ---------------------------------------------------------------------------------------------


@inline
def _point_information(k: int, x: float, y: float, uav: tuple[Any, ...], point_targets: NDArray[np.float64],
                       sight: tuple[Any, ...], info: NDArray[np.float64]) -> None:
    r"""``info[k] +=`` the relaxed information :math:`\sum_j \bar\psi_{akj} R^{-1}_{akj}` of UAV a at
    ``(x, y)`` at step k (``info (H, J, 2, 2)``): the evaluator's line-of-sight test, radar range
    and converted covariance, contact relaxed to possible (:func:`_may_talk` of the point)."""
    alt, rc, range_max = uav[5][0], uav[7], uav[8]
    normal, offset, plucker, start, box, segment = sight
    if not _may_talk(x, y, 0.0, k, uav):
        return
    for j in range(point_targets.shape[1]):
        tx, ty, tz = point_targets[k, j, 0], point_targets[k, j, 1], point_targets[k, j, 2]
        dx, dy, dz = tx - x, ty - y, tz - alt
        if not math.sqrt(dx * dx + dy * dy + dz * dz) <= range_max:
            continue
        if pair_blocked(x, y, alt, tx, ty, tz, normal, offset, plucker, start, box, segment):
            continue
        add_information(info, k, j, dx, dy, dz, rc, 0)


@inline
def _weighted(info: NDArray[np.float64], k: int, weights: NDArray[np.float64]) -> float:
    r""":math:`\sum_j \langle W_{jk}, I_{jk}\rangle` of step k of ``info (H, J, 2, 2)``."""
    total = 0.0
    for j in range(info.shape[1]):
        s = info[k, j]
        total += (weights[k, j, 0, 0] * s[0, 0] + weights[k, j, 0, 1] * (s[0, 1] + s[1, 0])
                  + weights[k, j, 1, 1] * s[1, 1])
    return total


@jit
def uav_values(plans: NDArray[np.float64], uav: tuple[Any, ...], point_targets: NDArray[np.float64],
               sight: tuple[Any, ...], weights: NDArray[np.float64]) -> tuple[
                   NDArray[np.float64], NDArray[np.float64]]:
    r""":math:`\Phi_a` at UAV a's plans ``(B, H, 2)`` and the relaxed information of each
    ``(B, H, J, 2, 2)`` (:math:`\sum_k \bar\psi_{akj} R^{-1}_{akj}`): the evaluator's rollout, then
    per step :func:`_point_information` with the evaluator's targets ``point_targets (H, J, 3)``
    and line-of-sight arrays ``sight = (normal, offset, plucker, start, box, segment)`` of
    :class:`minlp_track.kernels.window.EvalData`."""
    dt, x0, y0, th0 = uav[1], uav[2], uav[3], uav[4][0]
    n_b, n_h = plans.shape[0], plans.shape[1]
    values = np.zeros(n_b)
    info = np.zeros((n_b, n_h, point_targets.shape[1], 2, 2))
    xy = np.empty((n_h + 1, 2))
    th = np.empty(n_h + 1)
    for b in range(n_b):
        rollout_row(x0, y0, th0, plans[b, :, 0], plans[b, :, 1], dt, xy, th)
        for k in range(n_h):
            _point_information(k, xy[k + 1, 0], xy[k + 1, 1], uav, point_targets, sight, info[b])
            values[b] += _weighted(info[b], k, weights)
    return values, info


@jit
def step_values(k: int, points: NDArray[np.float64], uav: tuple[Any, ...], point_targets: NDArray[np.float64],
                sight: tuple[Any, ...], weights: NDArray[np.float64]) -> NDArray[np.float64]:
    r"""UAV a's step-k term of :math:`\Phi_a` at positions ``points (N, 2)`` (what :func:`grid_max`
    bounds), for tests."""
    out = np.empty(points.shape[0])
    info = np.zeros((point_targets.shape[0], point_targets.shape[1], 2, 2))
    for i in range(points.shape[0]):
        info[k] = 0.0
        _point_information(k, points[i, 0], points[i, 1], uav, point_targets, sight, info)
        out[i] = _weighted(info, k, weights)
    return out


@jit
def step_bounds(k: int, discs: NDArray[np.float64], grid: tuple[Any, ...], uav: tuple[Any, ...],
                weights: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`grid_max` of step k for discs ``(N, 3)`` (centre, radius), for tests."""
    out = np.empty(discs.shape[0])
    work = np.empty((2, len(MU_GRID)))
    for i in range(discs.shape[0]):
        out[i] = grid_max(k, discs[i, 0], discs[i, 1], discs[i, 2], grid, uav, weights, work, _NO_FINAL)
    return out


@jit
def square_parts(k: int, squares: NDArray[np.float64], uav: tuple[Any, ...],
                 weights: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`_square_parts` of step k for squares ``(N, 3)`` (centre, half-side): ``(N, 2)``
    Taylor and dominating-matrix bounds, for tests."""
    out = np.empty((squares.shape[0], 2))
    work = np.empty((2, len(MU_GRID)))
    for i in range(squares.shape[0]):
        q = squares[i]
        out[i, 0], out[i, 1] = _square_parts(q[0], q[1], q[2], k, uav, weights, work)
    return out
