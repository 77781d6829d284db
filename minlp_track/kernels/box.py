r"""Compiled box bound of the branch and bound: position discs, variance bounds, dominating
information, the shadow test, the feasibility screens and the Kalman recursion of the bound, one
pass per box without temporaries, the loop over boxes inside the kernel, with the tangent bound
of :mod:`minlp_track.kernels.tangent` in the same pass; and the search's bookkeeping (the open
boxes' heap, child construction, split scores, pseudo-costs). The maths — why each piece
bounds every plan of a box — is in :mod:`minlp_track.exact.branch_bound` (points 1–5 of its
docstring), :mod:`minlp_track.exact.shadows` (the shadow test) and
:mod:`minlp_track.exact.information_bound` (the eigenvalue bound :math:`\ell`); those modules
call these kernels through their public numpy-array functions.

The arithmetic is the numpy code's, operation for operation where the order is visible, so the
bounds are the ones the numpy code computed, with two exceptions at the level of rounding: the
chord's sinc is the evaluator's :math:`\sin u/u` (:func:`minlp_track.kernels.dynamics.sinc`;
numpy's ``sinc(u/π)`` differs in the last bit for 1 % of arguments), and a sum of heading changes
is a running sum (numpy summed pairwise from eight terms on). The shortcuts — a box takes over
what it shares with the box before it (:func:`_box_bounds`), the shadow test refuses directions
far outside a wedge before computing angles (:func:`disc_hidden`), the inside test looks at the
half-planes before the distance (:func:`first_bad_step`) — change no result.

Array layouts (built by :class:`minlp_track.exact.box_context.BoxContext`):

- boxes ``lo, hi (N, U, H, 2)``; discs ``centres (U, H, 2)``, ``radii (U, H)`` per box;
- ``radar (U, 8)``: the constants of :func:`variance_lower_bounds` (indices ``RC_*``);
- packed footprints as :func:`minlp_track.world.geometry.packed_footprints` makes them (the buildings
  grown by the arc margin, then the buildings themselves), with masks ``(U, 2 n_buildings)``
  saying which footprints concern which UAV;
- shadows (:class:`minlp_track.exact.shadows.ShadowSet`): row s of ``wedge (S, 8)`` holds its
  target's position, the wedge's axis, its angles ``lo, hi`` from the axis and the quick-refusal
  numbers of :func:`disc_hidden` (columns ``W_*``); ``front (S, T)`` indexes its front triangles
  in a packed set (``-1``: none); the shadows of disc index ``g`` and target j are
  ``start[g J + j] : start[g J + j + 1]``.

Helpers index whole arrays (``a[b, k, 0]``) rather than take slices or tuples of them, and the
stages with many arrays and early exits are functions of their own rather than inlined in a
loop: a view or an inlined call made inside a loop costs atomic reference counts, which were most
of the time of a first version.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba.extending import register_jitable
from numpy.typing import NDArray

from ..core.constants import RHO2_FLOOR_M2
from ._jit import inline, jit
from .dynamics import sinc
from .geometry import footprint_distance
from .kalman import objective_one, propagate_one, riccati_flow
from .tangent import information_spread, tangent_bound, tangent_reference, tangent_scratch

INFO_CAP = 1e12  # m⁻²: the information of one measurement is capped here (module docstring of branch_bound)
MU_GRID = tuple(float(v) for v in np.geomspace(1e-4, 10.0, 25))  # point 3: the μ tried
_MU = np.array(MU_GRID)
_ONE_MU = 1.0 + _MU
_TWO_PI = 2 * math.pi

# the columns of the per-UAV radar constants (exact.box_context.box_radar_constants)
RC_K, RC_L4, RC_LP4, RC_SR2, RC_KAPPA, RC_RADIAL, RC_LP2, RC_T4 = range(8)
# the columns of a shadow's row (exact.shadows.ShadowSet.wedge)
W_OX, W_OY, W_AX, W_AY, W_LO, W_HI, W_REJECT_LO, W_REJECT_HI = range(8)


@inline
def _np_max(x: float, y: float) -> float:
    """``numpy.maximum`` of two numbers (a NaN wins)."""
    return x if (x >= y or x != x) else y


@inline
def _np_min(x: float, y: float) -> float:
    """``numpy.minimum`` of two numbers (a NaN wins)."""
    return x if (x <= y or x != x) else y


@register_jitable
def eigenvalue_floor(rho2: Any, dz: Any, radial: float, lp2: float, t4: float) -> Any:
    r""":math:`\ell(\rho) = \min(\sigma_r^2L^2\rho^2/(\rho^2+\Delta z^2),\;
    \rho^2\lambda_\phi^2(1-\lambda_\theta^4)/2)` of :mod:`minlp_track.exact.information_bound`
    (point 1) at squared ground range ``rho2``, with ``radial`` :math:`= \sigma_r^2L^2`, ``lp2``
    :math:`= \lambda_\phi^2` and ``t4`` :math:`= 1-\lambda_\theta^4`. Plain arithmetic
    (``register_jitable``): :func:`~minlp_track.exact.information_bound.min_eigenvalue_bound`
    calls it on numpy arrays, the box kernels on numbers."""
    return np.minimum(radial * rho2 / (rho2 + dz * dz), rho2 * lp2 * 0.5 * t4)


# ---------------------------------------------------------------------------------------------
# point 1: where the UAVs can be
# ---------------------------------------------------------------------------------------------


@inline
def uav_discs(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, a: int, x0: float, y0: float,
              th0: float, dt: float, centres: NDArray[np.float64], radii: NDArray[np.float64]) -> None:
    """Discs ``centres[a] (H, 2)``, ``radii[a] (H,)`` holding UAV a's positions at steps 1..H over
    box b of ``lo, hi (N, U, H, 2)`` (point 1)."""
    before_lo = 0.0
    before_hi = 0.0
    sx = 0.0
    sy = 0.0
    rsum = 0.0
    for i in range(lo.shape[2]):
        d_lo, d_hi = lo[b, a, i, 1], hi[b, a, i, 1]
        phi_lo = th0 + before_lo + d_lo / 2
        phi_hi = th0 + before_hi + d_hi / 2
        before_lo += d_lo
        before_hi += d_hi
        phi_mid, width = (phi_lo + phi_hi) / 2, phi_hi - phi_lo
        abs_max = _np_max(abs(d_lo), abs(d_hi))
        abs_min = 0.0 if (d_lo <= 0 and d_hi >= 0) else _np_min(abs(d_lo), abs(d_hi))
        chord_lo = lo[b, a, i, 0] * dt * sinc(abs_max / 2)
        chord_hi = hi[b, a, i, 0] * dt * sinc(abs_min / 2)
        chord_mid = (chord_lo + chord_hi) / 2
        spread = 2 * math.sin(width / 4) if width < _TWO_PI else 2.0
        sx += chord_mid * math.cos(phi_mid)
        sy += chord_mid * math.sin(phi_mid)
        rsum += (chord_hi - chord_lo) / 2 + chord_mid * spread
        cx, cy = x0 + sx, y0 + sy
        centres[a, i, 0] = cx
        centres[a, i, 1] = cy
        # rounding: a relative 1e-12 of the distances involved, far below any tolerance
        radii[a, i] = rsum + 1e-12 * (1.0 + _np_max(abs(cx), abs(cy)))


@inline
def box_discs(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, xy0: NDArray[np.float64],
              th0: NDArray[np.float64], dt: float, centres: NDArray[np.float64],
              radii: NDArray[np.float64]) -> None:
    """:func:`uav_discs` for every UAV of box b."""
    for a in range(lo.shape[1]):
        uav_discs(lo, hi, b, a, xy0[a, 0], xy0[a, 1], th0[a], dt, centres, radii)


@jit
def disc_table(lo: NDArray[np.float64], hi: NDArray[np.float64], xy0: NDArray[np.float64],
               th0: NDArray[np.float64], dt: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Discs ``(N, U, H, 2)``, ``(N, U, H)`` of boxes ``(N, U, H, 2)``."""
    n_b, n_u, n_h = lo.shape[0], lo.shape[1], lo.shape[2]
    centres = np.empty((n_b, n_u, n_h, 2))
    radii = np.empty((n_b, n_u, n_h))
    c = np.empty((n_u, n_h, 2))
    r = np.empty((n_u, n_h))
    for b in range(n_b):
        box_discs(lo, hi, b, xy0, th0, dt, c, r)
        centres[b] = c
        radii[b] = r
    return centres, radii


# ---------------------------------------------------------------------------------------------
# points 2-3: how well, and from where, a disc can measure
# ---------------------------------------------------------------------------------------------


@inline
def _scale(x: float, dz2: float, lp4: float, sr2: float) -> float:
    """:math:`s(x)`, increasing in x (point 2)."""
    y = x + RHO2_FLOOR_M2
    return (y + dz2 + sr2) * 0.5 * (1.0 + lp4 * (y - dz2) / (y + dz2))


@inline
def variance_lower_bounds(x_lo: float, x_hi: float, dz: float, rc: NDArray[np.float64],
                          a: int) -> tuple[float, float]:
    r"""Lower bounds ``(a, b)`` on the radial and tangential converted variances over squared
    ground ranges in ``[x_lo, x_hi]`` (point 2; UAV a's radar constants ``rc[a]``), each at least
    :func:`eigenvalue_floor`.

    :math:`a(x) = h(x) - \lambda_\theta^4 s(x)\varepsilon/(2(x+\varepsilon))` with
    :math:`h(x) = kx + (1+\lambda_\theta^4)s(x)/2`; written out, :math:`h(x) =
    \kappa(x+\varepsilon) + \mathrm{const} - C/(x+\varepsilon+\Delta z^2)` with C ≥ 0: the two
    O(x) terms of h cancel to the small slope κ, so κ's term and the increasing rest are bounded
    apart (bounding kx and s(x) apart would lose O(x) to the cancellation)."""
    eps = RHO2_FLOOR_M2
    k, l4, lp4, sr2, kappa = rc[a, RC_K], rc[a, RC_L4], rc[a, RC_LP4], rc[a, RC_SR2], rc[a, RC_KAPPA]
    dz2 = dz * dz
    s_lo = _scale(x_lo, dz2, lp4, sr2)
    s_hi = _scale(x_hi, dz2, lp4, sr2)
    rest_lo = (k * x_lo + 0.5 * (1.0 + l4) * s_lo) - kappa * (x_lo + eps)  # increasing: its minimum
    var_a = (_np_min(kappa * (x_lo + eps), kappa * (x_hi + eps)) + rest_lo
             - 0.5 * l4 * s_hi * eps / (x_lo + eps))
    var_b = 0.5 * s_lo * (1.0 - l4 * (x_hi / (x_hi + eps)))
    ell = eigenvalue_floor(x_lo, dz, rc[a, RC_RADIAL], rc[a, RC_LP2], rc[a, RC_T4])
    return _np_max(var_a, ell), _np_max(var_b, ell)


@inline
def ground_offset(cx: float, cy: float, r: float, tx: float,
                  ty: float) -> tuple[float, float, float, float, float]:
    """Offset ``(ox, oy)`` from the disc's centre to the target, its length, and the least and
    largest squared ground range over the disc."""
    ox, oy = tx - cx, ty - cy
    dist = math.sqrt(ox * ox + oy * oy)
    near = _np_max(0.0, dist - r)
    far = dist + r
    return ox, oy, dist, near * near, far * far


@inline
def information_above(ox: float, oy: float, dist: float, r: float, x_lo: float, x_hi: float,
                      dz: float, rc: NDArray[np.float64], a: int,
                      work: NDArray[np.float64]) -> tuple[float, float, float]:
    r"""Entries ``(m00, m01, m11)`` of an information matrix above :math:`R^{-1}` from every point
    of a disc of radius r whose centre is ``(ox, oy)`` (length ``dist``) from the target
    (points 2–3): :math:`M = \sigma I + \Delta((1+\mu)u_cu_c^\top + m_2(I - u_cu_c^\top))` with
    the μ of :data:`MU_GRID` of least determinant (μ → 0: the isotropic bound; ties to the
    smaller μ). ``work (2, len(MU_GRID))`` is scratch: the grid's m₂ and determinants are
    computed in one loop the compiler vectorises, then searched."""
    a_var, b_var = variance_lower_bounds(x_lo, x_hi, dz, rc, a)
    alpha = _np_min(1.0 / a_var if a_var > 0 else math.inf, INFO_CAP)
    beta = _np_min(1.0 / b_var if b_var > 0 else math.inf, INFO_CAP)
    if dist > r:
        s = _np_min(r / dist, 1.0)
        s2 = s * s
    else:
        s2 = 1.0
    big, small = _np_max(alpha, beta), _np_min(alpha, beta)
    delta = big - small
    for i in range(_MU.shape[0]):
        m2 = s2 * _ONE_MU[i] / (_MU[i] + s2)
        work[0, i] = m2
        work[1, i] = (big + delta * _MU[i]) * (small + delta * m2)
    best_det = big * big  # mu = 0: isotropic
    best_mu = 0.0
    best_m2 = 1.0
    for i in range(_MU.shape[0]):
        if work[1, i] < best_det:
            best_det, best_mu, best_m2 = work[1, i], _MU[i], work[0, i]
    norm = dist if dist > 0 else 1.0
    ex, ey = ox / norm, oy / norm
    ux, uy = (ex, ey) if alpha >= beta else (-ey, ex)  # the direction of the larger information
    coef = delta * (1.0 + best_mu - best_m2)
    iso = small + delta * best_m2
    return coef * (ux * ux) + iso, coef * (ux * uy), coef * (uy * uy) + iso


@jit
def variance_table(x_lo: NDArray[np.float64], x_hi: NDArray[np.float64], dz: NDArray[np.float64],
                   rc: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`variance_lower_bounds` elementwise over flat arrays ``(N,)``; ``rc (1, 8)``."""
    var_a = np.empty(x_lo.shape[0])
    var_b = np.empty(x_lo.shape[0])
    for i in range(x_lo.shape[0]):
        var_a[i], var_b[i] = variance_lower_bounds(x_lo[i], x_hi[i], dz[i], rc, 0)
    return var_a, var_b


@jit
def information_table(centre: NDArray[np.float64], radius: NDArray[np.float64],
                      target: NDArray[np.float64], dz: NDArray[np.float64],
                      rc: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`information_above` elementwise over flat arrays: ``centre, target (N, 2)``,
    ``radius, dz (N,)``, ``rc (1, 8)`` → matrices ``(N, 2, 2)`` and least squared ground ranges
    ``(N,)``."""
    n = centre.shape[0]
    work = np.empty((2, _MU.shape[0]))
    m = np.empty((n, 2, 2))
    x_near = np.empty(n)
    for i in range(n):
        r = radius[i]
        ox, oy, dist, x_lo, x_hi = ground_offset(centre[i, 0], centre[i, 1], r, target[i, 0], target[i, 1])
        m00, m01, m11 = information_above(ox, oy, dist, r, x_lo, x_hi, dz[i], rc, 0, work)
        m[i, 0, 0], m[i, 0, 1], m[i, 1, 0], m[i, 1, 1] = m00, m01, m01, m11
        x_near[i] = x_lo
    return m, x_near


# ---------------------------------------------------------------------------------------------
# point 4: the shadow test (argument: minlp_track.exact.shadows)
# ---------------------------------------------------------------------------------------------


@inline
def disc_hidden(cx: float, cy: float, r: float, s_begin: int, s_end: int, wedge: NDArray[np.float64],
                front: NDArray[np.intp], v: NDArray[np.float64], e: NDArray[np.float64],
                len2: NDArray[np.float64], nrm: NDArray[np.float64], off: NDArray[np.float64]) -> bool:
    """Whether one of the shadows ``s_begin:s_end`` proves every point of the disc hidden: the
    disc lies strictly inside the shadow's wedge and keeps a positive distance from each of its
    front triangles (packed ``v, e, len2, nrm, off``).

    A direction more than 1e-9 rad outside the wedge is refused before its angle is computed:
    with ``along`` its component along the axis, the angle θ from the axis exceeds the wedge's
    side (``hi`` for θ ≥ 0, ``lo`` below) when ``along < (cos(side) - 1e-9) |axis| dist``
    (``W_REJECT_*``); rounding errors are ~1e-15 there, so the wedge test would refuse it too."""
    for s in range(s_begin, s_end):
        dx, dy = cx - wedge[s, W_OX], cy - wedge[s, W_OY]
        dist = math.sqrt(dx * dx + dy * dy)
        if not dist > r:
            continue
        ax, ay = wedge[s, W_AX], wedge[s, W_AY]
        across, along = ax * dy - ay * dx, ax * dx + ay * dy
        if along < wedge[s, W_REJECT_HI if across >= 0 else W_REJECT_LO] * dist:
            continue
        w_lo, w_hi = wedge[s, W_LO], wedge[s, W_HI]
        a_c = math.atan2(across, along)
        if not w_lo < a_c < w_hi:  # then a_c -/+ half fails too (half >= 0)
            continue
        half = math.asin(_np_min(_np_max(r / (dist if dist > 0 else 1.0), 0.0), 1.0))  # np.clip
        if not (a_c - half > w_lo and a_c + half < w_hi):
            continue
        clear = True
        for col in range(front.shape[1]):
            t = front[s, col]
            if t >= 0 and not footprint_distance(cx, cy, t, v, e, len2, nrm, off) > r:
                clear = False
                break
        if clear:
            return True
    return False


@jit
def hidden_table(centres: NDArray[np.float64], radii: NDArray[np.float64], n_targets: int,
                 start: NDArray[np.intp], wedge: NDArray[np.float64], front: NDArray[np.intp],
                 v: NDArray[np.float64], e: NDArray[np.float64], len2: NDArray[np.float64],
                 nrm: NDArray[np.float64], off: NDArray[np.float64]) -> NDArray[np.bool_]:
    """``(N, G, J)``: :func:`disc_hidden` for the discs ``centres (N, G, 2)``, ``radii (N, G)``,
    disc g of a row against the shadows of (g, j)."""
    n_b, n_g = radii.shape
    out = np.zeros((n_b, n_g, n_targets), dtype=np.bool_)
    for b in range(n_b):
        for g in range(n_g):
            for j in range(n_targets):
                i = g * n_targets + j
                out[b, g, j] = disc_hidden(centres[b, g, 0], centres[b, g, 1], radii[b, g], start[i],
                                           start[i + 1], wedge, front, v, e, len2, nrm, off)
    return out


# ---------------------------------------------------------------------------------------------
# point 5: whether a box holds a feasible plan
# ---------------------------------------------------------------------------------------------


@jit
def first_bad_step(k_from: int, centres: NDArray[np.float64], radii: NDArray[np.float64],
                   mask: NDArray[np.bool_], pad: NDArray[np.float64], v: NDArray[np.float64],
                   e: NDArray[np.float64], len2: NDArray[np.float64], nrm: NDArray[np.float64],
                   off: NDArray[np.float64], has_area: bool, area: NDArray[np.float64], sep_lim: float,
                   tol: float) -> int:
    """The first step from ``k_from`` on at which one box's discs fail a screen of point 5 that
    depends on that step's discs alone (H if none): a disc wholly outside the area; two UAVs
    closer than ε₁ for every plan (the farthest their discs allow is below ``sep_lim`` = ε₁ −
    tolerance); a disc deeper than ``pad[a, f]`` inside one of UAV a's ``mask``'ed packed
    footprints f (the buildings taller than it, pad = the tolerance, or the buildings grown by the
    arc margin that it starts outside of, pad = 1e-9: then a chord of the arc check crosses it).

    The signed distance is negative only inside, where every edge's half-plane value is negative
    (the sign test of :func:`~minlp_track.kernels.geometry.footprint_distance`, the same sums):
    the distance is computed only for a point that no half-plane puts outside."""
    n_u, n_h = radii.shape
    for k in range(k_from, n_h):
        for a in range(n_u):
            cx, cy, r = centres[a, k, 0], centres[a, k, 1], radii[a, k]
            if has_area and (cx - r > area[1, 0] + tol or cx + r < area[0, 0] - tol
                             or cy - r > area[1, 1] + tol or cy + r < area[0, 1] - tol):
                return k
            for b in range(a + 1, n_u):
                dx, dy = cx - centres[b, k, 0], cy - centres[b, k, 1]
                if math.sqrt(dx * dx + dy * dy) + r + radii[b, k] < sep_lim:
                    return k
            for f in range(v.shape[0]):
                if not mask[a, f]:
                    continue
                inside = True
                for q in range(nrm.shape[1]):
                    if cx * nrm[f, q, 0] + cy * nrm[f, q, 1] + off[f, q] >= 0.0:
                        inside = False
                        break
                if inside and footprint_distance(cx, cy, f, v, e, len2, nrm, off) < -(r + pad[a, f]):
                    return k
    return n_h


@jit
def loiter_impossible(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int,
                      centres: NDArray[np.float64], radii: NDArray[np.float64],
                      th0: NDArray[np.float64], dt: float, limits: NDArray[np.float64],
                      mask: NDArray[np.bool_], v: NDArray[np.float64], e: NDArray[np.float64],
                      len2: NDArray[np.float64], nrm: NDArray[np.float64], off: NDArray[np.float64],
                      tol: float) -> bool:
    """Point 5's loiter rule for box b: whether, for some UAV a, both terminal loiter circles
    reach into one of its grown buildings (row a of ``mask``; none without the loiter rule) for
    every plan of the box. The circle centre is the final position moved by the loiter radius
    (speed and turn ``limits[a]``) normal to the final heading; over the box's heading interval
    of width W it moves by at most ``rho 2 sin(W/4)``, and the final disc adds its radius."""
    last = radii.shape[1] - 1
    for a in range(radii.shape[0]):
        s_lo = 0.0
        s_hi = 0.0
        for i in range(lo.shape[2]):
            s_lo += lo[b, a, i, 1]
            s_hi += hi[b, a, i, 1]
        th_lo, th_hi = th0[a] + s_lo, th0[a] + s_hi
        mid = 0.5 * (th_lo + th_hi)
        rho = limits[a, 0] * dt / limits[a, 1]
        lx, ly = -math.sin(mid) * rho, math.cos(mid) * rho
        spread = radii[a, last] + rho * 2.0 * math.sin(_np_min(th_hi - th_lo, _TWO_PI) / 4)
        reach = rho - tol
        blocked = 0
        for side in range(2):
            sgn = 1.0 if side == 0 else -1.0
            cx, cy = centres[a, last, 0] + sgn * lx, centres[a, last, 1] + sgn * ly
            for f in range(v.shape[0]):
                if mask[a, f] and footprint_distance(cx, cy, f, v, e, len2, nrm, off) + spread < reach:
                    blocked += 1
                    break
        if blocked == 2:
            return True
    return False


# ---------------------------------------------------------------------------------------------
# the bound of a box
# ---------------------------------------------------------------------------------------------


@inline
def _same(x: float, y: float) -> bool:
    """Whether two numbers are the same float (zeros of either sign told apart)."""
    return x == y and math.copysign(1.0, x) == math.copysign(1.0, y)


@inline
def shared_steps(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, c: int) -> int:
    """How many leading steps boxes b and c of ``lo, hi (N, U, H, 2)`` share for every UAV: the
    discs, screens and information of those steps are the same numbers in both."""
    n_u, n_h = lo.shape[1], lo.shape[2]
    for i in range(n_h):
        for a in range(n_u):
            for q in range(2):
                if not (_same(lo[b, a, i, q], lo[c, a, i, q]) and _same(hi[b, a, i, q], hi[c, a, i, q])):
                    return i
    return n_h


@inline
def _in_contact(centres: NDArray[np.float64], radii: NDArray[np.float64], a: int, k: int,
                dz2: float, comm_r2: float) -> bool:
    """Whether UAV a can be within UAV 0's comms radius at step k: the least 3-D distance the two
    discs allow (``dz2`` the squared altitude difference)."""
    dx, dy = centres[a, k, 0] - centres[0, k, 0], centres[a, k, 1] - centres[0, k, 1]
    apart = _np_max(0.0, math.sqrt(dx * dx + dy * dy) - radii[a, k] - radii[0, k])
    return apart * apart + dz2 <= comm_r2


@inline
def box_information(k_from: int, centres: NDArray[np.float64], radii: NDArray[np.float64],
                    targets: NDArray[np.float64], alt: NDArray[np.float64], rc: NDArray[np.float64],
                    range_max: NDArray[np.float64], comm_limited: bool, comm_r2: float,
                    dz_uav2: NDArray[np.float64], start: NDArray[np.intp], wedge: NDArray[np.float64],
                    front: NDArray[np.intp], v: NDArray[np.float64], e: NDArray[np.float64],
                    len2: NDArray[np.float64], nrm: NDArray[np.float64], off: NDArray[np.float64],
                    talk: NDArray[np.bool_], work: NDArray[np.float64], info: NDArray[np.float64],
                    changed: NDArray[np.int64], vis: NDArray[np.bool_], xr: NDArray[np.float64],
                    mbar: NDArray[np.float64]) -> None:
    """Rows ``k >= k_from`` of the dominating fused information ``info (H, J, 2, 2)`` of one box's
    discs (points 2–4): the sum over UAVs, in their order, of :func:`information_above` where
    sight is possible — for a neighbour in contact with UAV 0, within radar range, and not
    proved hidden by a shadow of (UAV a, step k) (disc index ``a H + k``; packed front triangles
    ``v, e, len2, nrm, off``). ``changed[j]`` becomes the first step whose row for target j
    differs from what ``info`` held (H if none). ``vis (U, H, J)`` records which (a, k, j) may
    see (those that contribute), ``xr (U, H, J, 2)`` their squared ground-range intervals and
    ``mbar (U, H, J, 3)`` their dominating matrices' entries (the tangent bound,
    :mod:`minlp_track.kernels.tangent`, reads them)."""
    n_u, n_h = radii.shape
    n_j = targets.shape[1]
    changed[:] = n_h
    for k in range(k_from, n_h):
        for a in range(n_u):
            talk[a] = not (a > 0 and comm_limited) or _in_contact(centres, radii, a, k, dz_uav2[a], comm_r2)
        for j in range(n_j):
            s00 = 0.0
            s01 = 0.0
            s11 = 0.0
            for a in range(n_u):
                vis[a, k, j] = False
                if not talk[a]:
                    continue
                cx, cy, r = centres[a, k, 0], centres[a, k, 1], radii[a, k]
                dz = targets[k, j, 2] - alt[a]
                ox, oy, dist, x_lo, x_hi = ground_offset(cx, cy, r, targets[k, j, 0], targets[k, j, 1])
                if not math.sqrt(x_lo + dz * dz) <= range_max[a]:
                    continue
                g = (a * n_h + k) * n_j + j
                if disc_hidden(cx, cy, r, start[g], start[g + 1], wedge, front, v, e, len2, nrm, off):
                    continue
                vis[a, k, j] = True
                xr[a, k, j, 0] = x_lo
                xr[a, k, j, 1] = x_hi
                m00, m01, m11 = information_above(ox, oy, dist, r, x_lo, x_hi, dz, rc, a, work)
                mbar[a, k, j, 0], mbar[a, k, j, 1], mbar[a, k, j, 2] = m00, m01, m11
                s00 += m00
                s01 += m01
                s11 += m11
            if changed[j] == n_h and not (_same(info[k, j, 0, 0], s00) and _same(info[k, j, 0, 1], s01)
                                          and _same(info[k, j, 1, 1], s11)):
                changed[j] = k
            info[k, j, 0, 0] = s00
            info[k, j, 0, 1] = s01
            info[k, j, 1, 0] = s01
            info[k, j, 1, 1] = s11


@inline
def resume_kalman(p0: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
                  info: NDArray[np.float64], changed: NDArray[np.int64], cov: NDArray[np.float64],
                  p: NDArray[np.float64], tmp: NDArray[np.float64]) -> None:
    """Bring ``cov (H, J, 4, 4)``, the covariances of the previous information, up to date with
    ``info``: for each target j the recursion (:func:`~minlp_track.kernels.kalman.propagate_one`)
    is run from step ``changed[j]`` on, from the covariance before it — the same numbers as a run
    from the start, whose earlier steps had the same information. All targets from the start:
    one call on the whole arrays."""
    n_h, n_j = info.shape[0], info.shape[1]
    if np.all(changed == 0):
        propagate_one(p0, phi, qd, info, cov, p, tmp)
        return
    for j in range(n_j):
        k0 = changed[j]
        if k0 >= n_h:
            continue
        begin = p0[j:j + 1] if k0 == 0 else cov[k0 - 1, j:j + 1]
        propagate_one(begin, phi, qd, info[k0:, j:j + 1], cov[k0:, j:j + 1], p, tmp)


@inline
def sub_boxes(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, n_sub: int,
              f_lo: NDArray[np.float64], f_hi: NDArray[np.float64]) -> None:
    """Box b of ``lo, hi (N, U, H, 2)`` as a box ``f_lo[0], f_hi[0] (U, H n, 2)`` of the sampling
    window: each step's speed interval n times, its heading change interval divided by n. A plan
    of box b flown to the end of sub-interval i of step k is the sampling window's plan of
    repeated controls flown k n + i + 1 sub-steps, so the discs of this box hold it."""
    for a in range(lo.shape[1]):
        for k in range(lo.shape[2]):
            for i in range(n_sub):
                f_lo[0, a, k * n_sub + i, 0] = lo[b, a, k, 0]
                f_hi[0, a, k * n_sub + i, 0] = hi[b, a, k, 0]
                f_lo[0, a, k * n_sub + i, 1] = lo[b, a, k, 1] / n_sub
                f_hi[0, a, k * n_sub + i, 1] = hi[b, a, k, 1] / n_sub


@inline
def continuous_kalman(p0: NDArray[np.float64], q: float, dt: float, n_sub: int,
                      phi_h: NDArray[np.float64], qd_h: NDArray[np.float64], info: NDArray[np.float64],
                      changed: NDArray[np.int64], cov: NDArray[np.float64], p: NDArray[np.float64],
                      work: NDArray[np.float64]) -> None:
    """The continuous rule's recursion of the bound (:func:`~minlp_track.kernels.kalman.riccati_flow`
    over each sub-interval with the dominating information ``info (H n, J, 2, 2)`` as its rate),
    brought up to date from the step holding sample ``changed[j]`` on, as :func:`resume_kalman`
    does for the discrete rule. The Riccati flow is monotone in the Loewner order — in the start
    (a larger start stays larger) and antitone in the rate (comparison theorem for Riccati
    equations) — so the covariances lie below those of every plan of the box."""
    n_h, n_j = cov.shape[0], cov.shape[1]
    for j in range(n_j):
        k0 = changed[j] // n_sub
        if k0 >= n_h:
            continue
        p[:, :] = p0[j] if k0 == 0 else cov[k0 - 1, j]
        for k in range(k0, n_h):
            for i in range(n_sub):
                s = info[k * n_sub + i, j]
                riccati_flow(p, s[0, 0] / dt, s[0, 1] / dt, s[1, 1] / dt, q, dt / n_sub, phi_h, qd_h, work)
            cov[k, j] = p


@inline
def _box_rule(b: int, shared: int, lo: NDArray[np.float64], hi: NDArray[np.float64], dt: float,
              xy0: NDArray[np.float64], th0: NDArray[np.float64], centres: NDArray[np.float64],
              radii: NDArray[np.float64], targets: NDArray[np.float64], alt: NDArray[np.float64],
              rc: NDArray[np.float64], range_max: NDArray[np.float64], comm_limited: bool,
              comm_r2: float, dz_uav2: NDArray[np.float64], shadows: tuple[Any, ...],
              triangles: tuple[NDArray[np.float64], ...], talk: NDArray[np.bool_],
              work_mu: NDArray[np.float64], info: NDArray[np.float64], changed: NDArray[np.int64],
              vis: NDArray[np.bool_], xr: NDArray[np.float64], mbar: NDArray[np.float64],
              p0: NDArray[np.float64], phi: NDArray[np.float64], qd: NDArray[np.float64],
              cov: NDArray[np.float64], p: NDArray[np.float64], tmp: NDArray[np.float64],
              cont: tuple[Any, ...] | None) -> None:
    """Box b's dominating information and the covariances ``cov`` of the bound's recursion
    (``shared`` leading steps shared with box b - 1): the discrete rule's with ``cont`` None, else
    the continuous rule's, ``cont = (n, q, phi_h, qd_h, f_lo, f_hi, f_centres, f_radii, f_info,
    f_vis, f_xr, f_mbar, work)`` (its sub-intervals and scratch, :func:`box_bounds_continuous`)."""
    start, wedge, front = shadows
    sv, se, sl, sn, so = triangles
    if cont is None:
        box_information(shared, centres, radii, targets, alt, rc, range_max, comm_limited, comm_r2,
                        dz_uav2, start, wedge, front, sv, se, sl, sn, so, talk, work_mu, info, changed,
                        vis, xr, mbar)
        if b == 0:
            changed[:] = 0
        resume_kalman(p0, phi, qd, info, changed, cov, p, tmp)
    else:
        n_sub, q, phi_h, qd_h, f_lo, f_hi, f_centres, f_radii, f_info, f_vis, f_xr, f_mbar, work = cont
        sub_boxes(lo, hi, b, n_sub, f_lo, f_hi)
        box_discs(f_lo, f_hi, 0, xy0, th0, dt / n_sub, f_centres, f_radii)
        box_information(shared * n_sub, f_centres, f_radii, targets, alt, rc, range_max, comm_limited,
                        comm_r2, dz_uav2, start, wedge, front, sv, se, sl, sn, so, talk, work_mu,
                        f_info, changed, f_vis, f_xr, f_mbar)
        if b == 0:
            changed[:] = 0
        continuous_kalman(p0, q, dt, n_sub, phi_h, qd_h, f_info, changed, cov, p, work)


@inline
def _box_bounds(lo: NDArray[np.float64], hi: NDArray[np.float64], dt: float, xy0: NDArray[np.float64],
                th0: NDArray[np.float64], alt: NDArray[np.float64], targets: NDArray[np.float64],
                rc: NDArray[np.float64], range_max: NDArray[np.float64], comm_limited: bool,
                comm_r2: float, dz_uav2: NDArray[np.float64], screens: tuple[Any, ...],
                footprints: tuple[NDArray[np.float64], ...], shadows: tuple[Any, ...],
                triangles: tuple[NDArray[np.float64], ...], kalman: tuple[NDArray[np.float64], ...],
                full: bool, tangent: bool, cutoff: float, cont: tuple[Any, ...] | None) -> tuple[
                    NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
    """The body of :func:`box_bounds` (``cont`` None) and :func:`box_bounds_continuous`; the rule's
    part of each box is :func:`_box_rule`."""
    p0, phi, qd, gamma = kalman
    mask, pad, loiter_mask, limits, has_area, area, sep_lim, tol = screens
    fv, fe, fl, fn, fo = footprints
    n_b, n_u, n_h = lo.shape[0], lo.shape[1], lo.shape[2]
    n_j = targets.shape[1]
    lb = np.empty(n_b)
    infeasible = np.empty(n_b, dtype=np.bool_)
    centres = np.empty((n_u, n_h, 2))
    radii = np.empty((n_u, n_h))
    info = np.zeros((n_h, n_j, 2, 2))
    cov = np.empty((n_h, n_j, 4, 4))
    det = np.empty((n_h, n_j))
    changed = np.empty(n_j, dtype=np.int64)
    talk = np.empty(n_u, dtype=np.bool_)
    work_mu = np.empty((2, _MU.shape[0]))
    p = np.empty((4, 4))
    tmp = np.empty((4, 4))
    vis = np.zeros((n_u, n_h, n_j), dtype=np.bool_)
    xr = np.zeros((n_u, n_h, n_j, 2))
    mbar = np.zeros((n_u, n_h, n_j, 3))
    scratch = tangent_scratch(n_u, n_h, n_j)
    scores = np.zeros((n_b, n_u, n_h, 2))
    bad = n_h  # the first step at which the previous box failed a screen of point 5 (H: none)
    for b in range(n_b):
        shared = 0 if b == 0 else shared_steps(lo, hi, b, b - 1)
        box_discs(lo, hi, b, xy0, th0, dt, centres, radii)
        if bad >= shared:
            bad = first_bad_step(shared, centres, radii, mask, pad, fv, fe, fl, fn, fo, has_area, area,
                                 sep_lim, tol)
        infeasible[b] = bad < n_h or loiter_impossible(lo, hi, b, centres, radii, th0, dt, limits,
                                                       loiter_mask, fv, fe, fl, fn, fo, tol)
        _box_rule(b, shared, lo, hi, dt, xy0, th0, centres, radii, targets, alt, rc, range_max,
                  comm_limited, comm_r2, dz_uav2, shadows, triangles, talk, work_mu, info, changed, vis,
                  xr, mbar, p0, phi, qd, cov, p, tmp, cont)
        lb[b] = _np_max(objective_one(cov, gamma, dt, full, det), 0.0)
        if tangent and cont is None and not infeasible[b] and lb[b] < cutoff:
            second = tangent_bound(lo, hi, b, centres, radii, vis, xr, mbar, targets, alt, xy0, th0, dt, rc,
                                   kalman, full, scratch, scores[b])
            if second > lb[b]:  # a NaN never wins
                lb[b] = second
    return lb, infeasible, scores.reshape((n_b, n_u * n_h * 2))


@jit
def box_bounds(lo: NDArray[np.float64], hi: NDArray[np.float64], dt: float, xy0: NDArray[np.float64],
               th0: NDArray[np.float64], alt: NDArray[np.float64], targets: NDArray[np.float64],
               rc: NDArray[np.float64], range_max: NDArray[np.float64], comm_limited: bool,
               comm_r2: float, dz_uav2: NDArray[np.float64], screens: tuple[Any, ...],
               footprints: tuple[NDArray[np.float64], ...], shadows: tuple[Any, ...],
               triangles: tuple[NDArray[np.float64], ...], kalman: tuple[NDArray[np.float64], ...],
               full: bool, tangent: bool, cutoff: float) -> tuple[
                   NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
    """Lower bounds ``(N,)`` on the objective over the boxes ``lo, hi (N, U, H, 2)`` and which
    boxes provably hold no feasible plan ``(N,)``: per box its discs, the screens, the dominating
    information, then the Kalman recursion and objective (1) of the evaluator
    (:func:`~minlp_track.kernels.kalman.propagate_one`, ``kalman = (p0, phi, qd, gamma)``).
    ``screens = (mask, pad, loiter_mask, limits, has_area, area, sep_lim, tol)`` for
    :func:`first_bad_step` and :func:`loiter_impossible` on the packed ``footprints``;
    ``shadows = (start, wedge, front)`` on the packed ``triangles``.

    What a box shares with the one before it is not computed again: the steps before the first
    control in which they differ have the same discs, screens and information rows, and each
    target's recursion resumes at the first step whose information changed (siblings, next to
    each other, share the steps before their split; a target no disc can see shares them all).
    The numbers are those of computing every box afresh.

    With ``tangent``, the bound of each feasible box whose bound is below ``cutoff`` (the
    incumbent: the others are pruned anyway) is the larger of that and the tangent bound of
    :mod:`minlp_track.kernels.tangent`, and its per-control shares of the spread go to the third
    output ``(N, U H 2)`` (zeros where it was not computed).

    Of the discrete rule; :func:`box_bounds_continuous` is the continuous rule's entry (the
    caller picks by the window's rule: :meth:`minlp_track.exact.box_context.BoxContext.bounds`).
    Both run :func:`_box_bounds`, compiled per rule: this entry passes no continuous scratch, so
    its compilation never reaches :func:`sub_boxes`, :func:`continuous_kalman` or the Riccati
    flow (numba compiles every function a kernel's source reaches, whichever branch runs, but
    drops a branch on ``cont is None`` when ``cont`` is an argument typed None)."""
    return _box_bounds(lo, hi, dt, xy0, th0, alt, targets, rc, range_max, comm_limited, comm_r2, dz_uav2,
                       screens, footprints, shadows, triangles, kalman, full, tangent, cutoff, None)


@jit
def box_bounds_continuous(lo: NDArray[np.float64], hi: NDArray[np.float64], dt: float,
                          xy0: NDArray[np.float64], th0: NDArray[np.float64], alt: NDArray[np.float64],
                          targets: NDArray[np.float64], rc: NDArray[np.float64],
                          range_max: NDArray[np.float64], comm_limited: bool, comm_r2: float,
                          dz_uav2: NDArray[np.float64], screens: tuple[Any, ...],
                          footprints: tuple[NDArray[np.float64], ...], shadows: tuple[Any, ...],
                          triangles: tuple[NDArray[np.float64], ...],
                          kalman: tuple[NDArray[np.float64], ...], full: bool, cutoff: float,
                          sampling: tuple[Any, ...]) -> tuple[
                              NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
    """:func:`box_bounds` under the continuous rule, ``sampling = (n, q, phi_h, qd_h)``: the
    information is bounded at the rule's measurement times, the ends of the ``n`` sub-intervals
    of every step — ``targets`` and the shadows are then those of the sampling window
    (:meth:`minlp_track.problem.window.Window.sampling_window`), whose discs hold the positions
    there — and the recursion is :func:`continuous_kalman`; no tangent bound (it is of the
    discrete rule: the third output is zeros)."""
    n_sub, q, phi_h, qd_h = sampling
    n_u, n_h, n_j = lo.shape[1], lo.shape[2], targets.shape[1]
    n_s = n_h * n_sub  # the continuous rule's samples, their discs and information
    cont = (n_sub, q, phi_h, qd_h, np.empty((1, n_u, n_s, 2)), np.empty((1, n_u, n_s, 2)),
            np.empty((n_u, n_s, 2)), np.empty((n_u, n_s)), np.zeros((n_s, n_j, 2, 2)),
            np.zeros((n_u, n_s, n_j), dtype=np.bool_), np.zeros((n_u, n_s, n_j, 2)),
            np.zeros((n_u, n_s, n_j, 3)), np.empty((6, 8, 8)))
    return _box_bounds(lo, hi, dt, xy0, th0, alt, targets, rc, range_max, comm_limited, comm_r2, dz_uav2,
                       screens, footprints, shadows, triangles, kalman, full, False, cutoff, cont)


@jit
def tangent_terms(lo: NDArray[np.float64], hi: NDArray[np.float64], dt: float, xy0: NDArray[np.float64],
                  th0: NDArray[np.float64], alt: NDArray[np.float64], targets: NDArray[np.float64],
                  rc: NDArray[np.float64], range_max: NDArray[np.float64], comm_limited: bool,
                  comm_r2: float, dz_uav2: NDArray[np.float64], shadows: tuple[Any, ...],
                  triangles: tuple[NDArray[np.float64], ...], kalman: tuple[NDArray[np.float64], ...],
                  full: bool) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64],
                                       NDArray[np.bool_]]:
    """The tangent bound's parts for each box of ``lo, hi (N, U, H, 2)``, for tests and
    diagnostics (:func:`box_bounds` computes the same in its pass): the reference objective
    ``(N,)``, the information spread ``(N,)`` (:func:`~minlp_track.kernels.tangent.information_spread`),
    the weights ``W (N, H, J, 2, 2)`` and the (a, k, j) kept ``(N, U, H, J)``."""
    start, wedge, front = shadows
    sv, se, sl, sn, so = triangles
    n_b, n_u, n_h = lo.shape[0], lo.shape[1], lo.shape[2]
    n_j = targets.shape[1]
    centres = np.empty((n_u, n_h, 2))
    radii = np.empty((n_u, n_h))
    info = np.zeros((n_h, n_j, 2, 2))
    changed = np.empty(n_j, dtype=np.int64)
    talk = np.empty(n_u, dtype=np.bool_)
    work = np.empty((2, _MU.shape[0]))
    scratch = tangent_scratch(n_u, n_h, n_j)
    score = np.empty((n_u, n_h, 2))
    f_ref = np.empty(n_b)
    spread = np.empty(n_b)
    weights = np.empty((n_b, n_h, n_j, 2, 2))
    vis = np.zeros((n_b, n_u, n_h, n_j), dtype=np.bool_)
    xr = np.zeros((n_u, n_h, n_j, 2))
    mbar = np.zeros((n_u, n_h, n_j, 3))
    for b in range(n_b):
        box_discs(lo, hi, b, xy0, th0, dt, centres, radii)
        box_information(0, centres, radii, targets, alt, rc, range_max, comm_limited, comm_r2, dz_uav2,
                        start, wedge, front, sv, se, sl, sn, so, talk, work, info, changed, vis[b], xr,
                        mbar)
        f_ref[b] = tangent_reference(lo, hi, b, vis[b], targets, alt, xy0, th0, dt, rc, kalman, full,
                                     scratch)
        spread[b] = information_spread(lo, hi, b, centres, radii, vis[b], xr, mbar, targets, alt, th0, dt,
                                       rc, scratch, score)
        weights[b] = scratch[7]
    return f_ref, spread, weights, vis


# ---------------------------------------------------------------------------------------------
# the search's bookkeeping (exact.branch_bound): the open boxes' heap, children, pseudo-costs
# ---------------------------------------------------------------------------------------------


@inline
def _before(k1: float, r1: int, k2: float, r2: int) -> bool:
    """``(k1, r1) < (k2, r2)`` as Python compares tuples (a key equal to the other: by row)."""
    if k1 == k2:
        return r1 < r2
    return k1 < k2


@inline
def _sift_down(keys: NDArray[np.float64], rows: NDArray[np.int64], start: int, pos: int) -> None:
    """``heapq._siftdown``: move the entry at ``pos`` up towards ``start`` to its place."""
    key, row = keys[pos], rows[pos]
    while pos > start:
        parent = (pos - 1) >> 1
        if _before(key, row, keys[parent], rows[parent]):
            keys[pos], rows[pos] = keys[parent], rows[parent]
            pos = parent
            continue
        break
    keys[pos], rows[pos] = key, row


@inline
def heap_push(keys: NDArray[np.float64], rows: NDArray[np.int64], size: int, key: float,
              row: int) -> int:
    """``heapq.heappush`` of ``(key, row)`` on the heap ``keys[:size], rows[:size]``; the new size."""
    keys[size], rows[size] = key, row
    _sift_down(keys, rows, 0, size)
    return size + 1


@inline
def heap_pop(keys: NDArray[np.float64], rows: NDArray[np.int64], size: int) -> tuple[float, int, int]:
    """``heapq.heappop``: the least ``(key, row)`` and the new size (the same algorithm, so the
    same order as the Python heap even among equal keys)."""
    size -= 1
    last_key, last_row = keys[size], rows[size]
    if size == 0:
        return last_key, last_row, 0
    key, row = keys[0], rows[0]
    keys[0], rows[0] = last_key, last_row
    pos = 0
    child = 1
    while child < size:  # heapq._siftup: down to a leaf along the lesser children, then back up
        right = child + 1
        if right < size and not _before(keys[child], rows[child], keys[right], rows[right]):
            child = right
        keys[pos], rows[pos] = keys[child], rows[child]
        pos = child
        child = 2 * pos + 1
    keys[pos], rows[pos] = last_key, last_row
    _sift_down(keys, rows, 0, pos)
    return key, row, size


@jit
def take_boxes(keys: NDArray[np.float64], rows: NDArray[np.int64], size: int, batch: int,
               cutoff: float) -> tuple[int, NDArray[np.int64], NDArray[np.float64]]:
    """Pop up to ``batch`` boxes whose bound is below ``cutoff`` off the heap (the others popped
    on the way are pruned): the new size, their rows and bounds."""
    take = np.empty(batch, dtype=np.int64)
    take_lb = np.empty(batch)
    n = 0
    while size > 0 and n < batch:
        key, row, size = heap_pop(keys, rows, size)
        if key < cutoff:
            take[n], take_lb[n] = row, key
            n += 1
    return size, take[:n], take_lb[:n]


@jit
def push_boxes(keys: NDArray[np.float64], rows: NDArray[np.int64], size: int,
               store_lo: NDArray[np.float64], store_hi: NDArray[np.float64], n_rows: int,
               lo: NDArray[np.float64], hi: NDArray[np.float64], bounds: NDArray[np.float64],
               store_score: NDArray[np.float64], score: NDArray[np.float64]) -> int:
    """Store boxes ``lo, hi (N, D)`` (with their split scores ``score (N, D)``) at rows ``n_rows,
    n_rows + 1, …`` and push their bounds, in order; the heap's new size."""
    for i in range(lo.shape[0]):
        store_lo[n_rows + i] = lo[i]
        store_hi[n_rows + i] = hi[i]
        store_score[n_rows + i] = score[i]
        size = heap_push(keys, rows, size, bounds[i], n_rows + i)
    return size


@inline
def _split_dim(lo: NDArray[np.float64], hi: NDArray[np.float64], r: int, weights: NDArray[np.float64],
               rates: NDArray[np.float64]) -> int:
    """``argmax((hi - lo) * weights * rates)`` over row r (the first largest; a NaN first)."""
    best = 0
    best_v = (hi[r, 0] - lo[r, 0]) * weights[0] * rates[0]
    if best_v != best_v:
        return 0
    for d in range(1, lo.shape[1]):
        v = (hi[r, d] - lo[r, d]) * weights[d] * rates[d]
        if v != v:
            return d
        if v > best_v:
            best, best_v = d, v
    return best


@jit
def choose_dims(lo: NDArray[np.float64], hi: NDArray[np.float64], weights: NDArray[np.float64],
                rates: NDArray[np.float64]) -> NDArray[np.int64]:
    """:func:`_split_dim` for every row of boxes ``(N, D)``."""
    dim = np.empty(lo.shape[0], dtype=np.int64)
    for r in range(lo.shape[0]):
        dim[r] = _split_dim(lo, hi, r, weights, rates)
    return dim


@jit
def split_boxes(store_lo: NDArray[np.float64], store_hi: NDArray[np.float64], take: NDArray[np.int64],
                weights: NDArray[np.float64], rates: NDArray[np.float64],
                store_score: NDArray[np.float64]) -> tuple[
                    NDArray[np.int64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """For each stored box ``take[i]``: the control to split — the largest of its tangent-bound
    scores ``store_score[take[i]]`` (those of a control of zero width excluded) where one is
    positive, else :func:`_split_dim` — its centre
    ``(n, D)``, and its two halves at rows ``2i`` (lower) and ``2i + 1`` (upper) of ``(2n, D)``:
    siblings next to each other, for :func:`box_bounds` to share their common steps."""
    n, n_d = take.shape[0], store_lo.shape[1]
    dim = np.empty(n, dtype=np.int64)
    centre = np.empty((n, n_d))
    c_lo = np.empty((2 * n, n_d))
    c_hi = np.empty((2 * n, n_d))
    for i in range(n):
        t = take[i]
        for d in range(n_d):
            lo_d, hi_d = store_lo[t, d], store_hi[t, d]
            centre[i, d] = 0.5 * (lo_d + hi_d)
            c_lo[2 * i, d], c_hi[2 * i, d] = lo_d, hi_d
            c_lo[2 * i + 1, d], c_hi[2 * i + 1, d] = lo_d, hi_d
        best, best_v = -1, 0.0
        for d in range(n_d):
            v = store_score[t, d]
            if v > best_v and store_hi[t, d] > store_lo[t, d]:
                best, best_v = d, v
        dim[i] = best if best >= 0 else _split_dim(store_lo, store_hi, t, weights, rates)
        mid = centre[i, dim[i]]
        c_hi[2 * i, dim[i]] = mid
        c_lo[2 * i + 1, dim[i]] = mid
    return dim, centre, c_lo, c_hi


@inline
def record_gain(dim: int, width: float, gain: float, weights: NDArray[np.float64],
                gains: NDArray[np.float64], counts: NDArray[np.float64]) -> None:
    """A pseudo-cost observation: a split of ``width`` at ``dim`` gained ``gain`` in bound. An
    infinite gain (both children proved infeasible before any plan is known) is not a rate: it
    is left out, as a NaN one would be (it made every rate ∞, then NaN, and the search split
    controls of zero width)."""
    score = width * weights[dim]
    if score > 0 and gain < math.inf:
        gains[dim] += _np_max(gain, 0.0) / score
        counts[dim] += 1.0


@jit
def record_gains(dim: NDArray[np.int64], lo: NDArray[np.float64], hi: NDArray[np.float64],
                 gain: NDArray[np.float64], weights: NDArray[np.float64], gains: NDArray[np.float64],
                 counts: NDArray[np.float64]) -> None:
    """:func:`record_gain` for splits of boxes ``(N, D)`` at ``dim``, in order."""
    for i in range(dim.shape[0]):
        record_gain(dim[i], hi[i, dim[i]] - lo[i, dim[i]], gain[i], weights, gains, counts)


@jit
def settle_children(lb: NDArray[np.float64], infeasible: NDArray[np.bool_], c_lo: NDArray[np.float64],
                    c_hi: NDArray[np.float64], take: NDArray[np.int64], take_lb: NDArray[np.float64],
                    dim: NDArray[np.int64], incumbent: float, weights: NDArray[np.float64],
                    gains: NDArray[np.float64], counts: NDArray[np.float64],
                    store_lo: NDArray[np.float64], store_hi: NDArray[np.float64], n_rows: int,
                    keys: NDArray[np.float64], rows: NDArray[np.int64], size: int,
                    c_score: NDArray[np.float64], store_score: NDArray[np.float64]) -> tuple[int, int]:
    """After :func:`split_boxes` and :func:`box_bounds`: each child's bound is raised to its
    parent's (a child lies in its parent), each split's gain — the better child's bound (∞ if
    infeasible) capped at the incumbent, minus the parent's — is recorded as a pseudo-cost, and
    the feasible children whose bound is below the incumbent are stored and pushed, the lower
    halves first, then the upper ones, each in the order of their parents. The new row count and
    heap size."""
    n = take.shape[0]
    for i in range(n):
        low, high = 2 * i, 2 * i + 1
        lb[low] = _np_max(lb[low], take_lb[i])
        lb[high] = _np_max(lb[high], take_lb[i])
        pair = _np_min(math.inf if infeasible[low] else lb[low], math.inf if infeasible[high] else lb[high])
        t, d = take[i], dim[i]
        record_gain(d, store_hi[t, d] - store_lo[t, d], _np_min(pair, incumbent) - take_lb[i], weights,
                    gains, counts)
    for half in range(2):
        for i in range(n):
            c = 2 * i + half
            if not infeasible[c] and lb[c] < incumbent:
                store_lo[n_rows] = c_lo[c]
                store_hi[n_rows] = c_hi[c]
                store_score[n_rows] = c_score[c]
                size = heap_push(keys, rows, size, lb[c], n_rows)
                n_rows += 1
    return n_rows, size
