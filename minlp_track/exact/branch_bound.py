r"""Spatial branch and bound on the controls: a certified bound that tightens as boxes shrink.

The MINLP (1)–(30) has few *decisions* — a speed and a heading change per UAV and step — and
everything else (positions, line of sight, covariances) is a function of them. So instead of
branching on SCIP's lifted variables, branch on the control box
:math:`[\underline u, \overline u] \subset \mathbb R^{U\times H\times 2}` directly and bound the
objective over each box. The bound of a box is the objective of the Kalman recursion run with an
information matrix :math:`\bar S_{jk}` that dominates (Loewner order) the fused information of
every plan in the box; by the monotonicity of point 3 of
:mod:`minlp_track.exact.information_bound` its covariances are below every plan's and its
objective is a valid lower bound on the box.

Bounding a box
--------------
1. *Where the UAVs can be.* Over step i the exact arc moves a UAV by the chord
   :math:`L_i e(\varphi_i)` with :math:`L_i = S_i\,\Delta t\,\mathrm{sinc}(\delta_i/2)` and
   :math:`\varphi_i = \theta_0 + \sum_{m<i}\delta_m + \delta_i/2`. Over the box :math:`L_i \in
   [\underline L_i, \overline L_i]` (sinc is even and decreasing on :math:`[0, \pi]`) and
   :math:`\varphi_i` in an interval of width :math:`w_i`, so the chord lies in the disc of centre
   :math:`\bar L_i e(\bar\varphi_i)` and radius :math:`(\overline L_i - \underline L_i)/2 + \bar L_i\,
   2\sin(w_i/4)`. Positions are sums of chords, hence in the sum of the discs.
2. *How well it can measure.* In the radial/tangential frame of the ground offset the converted
   covariance is diagonal (:func:`minlp_track.sensing.ground_covariance_entries`),
   :math:`R = a(\rho^2)\,e_re_r^\top + b(\rho^2)\,e_te_t^\top` with :math:`b(x) =
   \tfrac12 s(x)(1 - \lambda_\theta^4 c(x))`, :math:`s` increasing and :math:`c = x/(x+\varepsilon)
   \le 1` increasing (:math:`\varepsilon` the floor of the squared ground range, kept exactly), and
   :math:`a(x) = \kappa(x + \varepsilon) + q(x) - \tfrac12\lambda_\theta^4 s(x)(1 - c(x))` where
   :math:`\kappa = 1/L^2 - 2 + \tfrac14(1+\lambda_\theta^4)(1+\lambda_\phi^4)` is tiny and
   :math:`q(x) = \mathrm{const} - C/(x + \varepsilon + \Delta z^2)`, :math:`C \ge 0`, increasing (the
   radial variance is a near-cancellation of two :math:`O(\rho^2)` terms, so it is bounded in this
   form). Over a ground-range interval :math:`[\underline x, \overline x]`:
   :math:`a \ge \underline a = \min(\kappa(\underline x+\varepsilon), \kappa(\overline x+\varepsilon))
   + q(\underline x) - \tfrac12\lambda_\theta^4 s(\overline x)\,\varepsilon/(\underline x+\varepsilon)`
   and :math:`b \ge \underline b = \tfrac12 s(\underline x)(1 - \lambda_\theta^4 c(\overline x))`,
   each also :math:`\ge \ell(\underline x)` (the eigenvalue bound of
   :mod:`minlp_track.exact.information_bound`).
   With :math:`\alpha = 1/\underline a`, :math:`\beta = 1/\underline b`,
   :math:`R^{-1} \preceq \alpha e_re_r^\top + \beta e_te_t^\top`.
3. *From where.* If the disc of radius r around c keeps a distance d > r from the target, the
   bearing differs from the centre's by at most :math:`\epsilon` with :math:`\sin\epsilon = r/d`.
   Write :math:`A(\phi) = \sigma I + \Delta\,u(\phi)u(\phi)^\top` (:math:`\sigma = \min(\alpha,
   \beta)`, :math:`\Delta = |\alpha-\beta|`, u the direction of the larger information, within
   :math:`\epsilon` of its direction :math:`u_c` at the centre). For every :math:`\mu > 0`,
   :math:`uu^\top \preceq (1+\mu)u_cu_c^\top + m_2\,u_c^\perp u_c^{\perp\top}` with
   :math:`m_2 = \sin^2\epsilon\,(1+\mu)/(\mu + \sin^2\epsilon)` (the 2×2 condition
   :math:`\cos^2\delta/(1+\mu) + \sin^2\delta/m_2 \le 1` is tightest at :math:`|\delta| = \epsilon`),
   so :math:`R^{-1} \preceq \sigma I + \Delta((1+\mu)u_cu_c^\top + m_2 u_c^\perp u_c^{\perp\top})`;
   :math:`\mu \to 0` is the isotropic :math:`\max(\alpha,\beta) I` (also used when d ≤ r). The
   :math:`\mu` of a fixed grid with the least determinant is taken. (Adding :math:`\Delta\sin\epsilon
   \, I` instead, as a first version did, over-states the small information by
   :math:`\Delta\sin\epsilon`: near overhead, where the tangential information is ten times the
   radial, that was +70 % for a 0.85 m disc at 16 m.)
4. *Whether it can see.* ψ = 0 where the disc is proved hidden (the shadow test of
   :mod:`minlp_track.exact.shadows`), out of radar range, or — for a neighbour — out of the
   planning UAV's comms reach (the least 3-D distance the two discs allow); ψ ≤ 1 elsewhere.
5. *Whether the box holds a feasible plan.* A box is discarded when some step's disc lies deeper
   than the evaluator's tolerance inside a building taller than the UAV, strictly inside a building
   grown by the arc margin (then a chord of the arc check crosses it), wholly outside the area
   of operations, when two UAVs' discs are closer than ε₁ everywhere, or when both terminal
   loiter circles reach into one grown building for every final state of the box: no plan in it
   is feasible. (Without the arc and loiter rules, plans that hug a wall — feasible for the
   paper's sample-only constraints, not for the window's — held a 5 % gap open.)

As a box shrinks to a point the discs shrink to the positions, the intervals to the values and the
bound to the objective wherever line of sight is decided, so best-first branching closes the gap.
The incumbent is the best feasible box centre (each re-checked by the window's evaluator) or the
warm start. The certified bound at any moment is the least bound over the open boxes (or the
incumbent, if smaller); boxes whose bound is not below the incumbent are pruned.

What is *not* covered: the bound is valid for the evaluator's objective (the integration rule of
:mod:`minlp_track.objective`); a bound on the literal collocated model equals it only as far as the
two agree (the consistency tests, 1e-7). Information is capped at 1e12 (m⁻²), as in
:func:`minlp_track.exact.information_bound.lower_covariances`.
"""

from __future__ import annotations

import heapq
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..dynamics import grown_buildings, loiter_centres, sinc
from ..geometry import footprint_distances
from ..objective import (
    FEASIBILITY_TOL,
    check_window_numbers,
    evaluate,
    objective_from_cov,
    objective_values,
    propagate,
)
from ..scenario import Building, Radar
from ..sensing import RHO2_FLOOR_M2
from ..window import Window
from .information_bound import min_eigenvalue_bound
from .results import MethodResult, SolutionStatus, TerminationCondition, recheck, relative_gap
from .shadows import ShadowSet, window_shadows

INFO_CAP = 1e12
MU_GRID = tuple(float(v) for v in np.geomspace(1e-4, 10.0, 25))


@dataclass(frozen=True, eq=False)
class BoxContext:
    """Everything about a window the box bound needs, computed once."""

    window: Window
    xy0: NDArray[np.float64]  # (U, 2)
    heading0: NDArray[np.float64]  # (U,)
    targets: NDArray[np.float64]  # (H, J, 3) predicted positions at steps 1..H
    shadows: tuple[ShadowSet, ...]  # per UAV
    tall: tuple[tuple[Building, ...], ...]  # per UAV: buildings it cannot fly over
    grown: tuple[tuple[Building, ...], ...]  # per UAV: the same grown as the arc check grows them
    weights: NDArray[np.float64]  # (U, H, 2) branching weight per unit of control width

    @classmethod
    def of(cls, window: Window) -> BoxContext:
        xy0 = np.array([u.xy_m for u in window.uavs], dtype=float)
        th0 = np.array([u.heading_rad for u in window.uavs], dtype=float)
        tgt = np.swapaxes(window.predicted_xyz[:, 1:], 0, 1).copy()
        tall = tuple(tuple(b for b in window.buildings
                           if b.height_m - u.altitude_m > FEASIBILITY_TOL) for u in window.uavs)
        grown = tuple(grown_buildings(tuple(b for b in window.buildings
                                            if b.height_m + window.arc_margin_m > u.altitude_m),
                                      window.arc_margin_m) for u in window.uavs)
        n_h = window.horizon_steps
        w = np.zeros((window.n_uavs, n_h, 2))
        for a, u in enumerate(window.uavs):
            step = u.speed_max_mps * window.dt_s
            for i in range(n_h):
                # how much one unit of width widens the sum of the position discs' radii (point 1)
                w[a, i, 0] = 0.5 * window.dt_s * (n_h - i)
                w[a, i, 1] = step * (0.25 * (n_h - i) + 0.5 * sum(n_h - m for m in range(i + 1, n_h)))
        shadows = tuple(ShadowSet.of(per_u) for per_u in window_shadows(window))
        return cls(window, xy0, th0, tgt, shadows, tall, grown, w)


def position_discs(ctx: BoxContext, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Centres ``(N, U, H, 2)`` and radii ``(N, U, H)`` of discs holding the positions at steps
    1..H of every plan in the boxes ``lo, hi (N, U, H, 2)`` (point 1 of the module docstring)."""
    dt = ctx.window.dt_s
    d_lo, d_hi = lo[..., 1], hi[..., 1]
    zero = np.zeros((*lo.shape[:-2], 1))
    before_lo = np.concatenate([zero, np.cumsum(d_lo, axis=-1)[..., :-1]], axis=-1)
    before_hi = np.concatenate([zero, np.cumsum(d_hi, axis=-1)[..., :-1]], axis=-1)
    phi_lo = ctx.heading0[:, None] + before_lo + d_lo / 2
    phi_hi = ctx.heading0[:, None] + before_hi + d_hi / 2
    phi_mid, width = (phi_lo + phi_hi) / 2, phi_hi - phi_lo
    abs_max = np.maximum(np.abs(d_lo), np.abs(d_hi))
    abs_min = np.where((d_lo <= 0) & (d_hi >= 0), 0.0, np.minimum(np.abs(d_lo), np.abs(d_hi)))
    chord_lo = lo[..., 0] * dt * sinc(abs_max / 2)
    chord_hi = hi[..., 0] * dt * sinc(abs_min / 2)
    chord_mid = (chord_lo + chord_hi) / 2
    spread = np.where(width < 2 * math.pi, 2 * np.sin(np.minimum(width, 2 * math.pi) / 4), 2.0)
    rad = (chord_hi - chord_lo) / 2 + chord_mid * spread
    step = chord_mid[..., None] * np.stack([np.cos(phi_mid), np.sin(phi_mid)], axis=-1)
    centres = ctx.xy0[:, None, :] + np.cumsum(step, axis=-2)
    radii = np.cumsum(rad, axis=-1)
    # rounding: a relative 1e-12 of the distances involved, far below any tolerance
    radii = radii + 1e-12 * (1.0 + np.abs(centres).max(axis=-1))
    return centres, radii


def _variance_lower_bounds(radar: Radar, x_lo: NDArray[np.float64], x_hi: NDArray[np.float64],
                           dz: float | NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """Lower bounds on the radial and tangential converted variances ``a, b`` over squared ground
    ranges in ``[x_lo, x_hi]`` (point 2 of the module docstring)."""
    lt = math.exp(-(radar.azimuth_std_rad**2) / 2)
    lp = math.exp(-(radar.elevation_std_rad**2) / 2)
    k = 1.0 / (lt * lp) ** 2 - 2.0
    l4, lp4, dz2, eps = lt**4, lp**4, dz * dz, RHO2_FLOOR_M2

    def scale(x: NDArray[np.float64]) -> NDArray[np.float64]:  # increasing in x
        y = x + eps
        return (y + dz2 + radar.range_std_m**2) * 0.5 * (1.0 + lp4 * (y - dz2) / (y + dz2))

    def frac(x: NDArray[np.float64]) -> NDArray[np.float64]:  # x / (x + eps), increasing, <= 1
        return x / (x + eps)

    # a(x) = h(x) - l4 scale(x) eps / (2 (x + eps)) with h(x) = k x + (1 + l4) scale(x) / 2. Written
    # out, h(x) = kappa (x + eps) + const - C / (x + eps + dz2) with C >= 0: the two O(x) terms of
    # h cancel to the small slope kappa, so bound kappa's term and the increasing rest apart
    # (bounding k x and scale(x) apart would lose O(x) to the cancellation).
    kappa = k + 0.25 * (1.0 + l4) * (1.0 + lp4)

    def h(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return k * x + 0.5 * (1.0 + l4) * scale(x)

    rest_lo = h(x_lo) - kappa * (x_lo + eps)  # increasing in x: its minimum
    a = (np.minimum(kappa * (x_lo + eps), kappa * (x_hi + eps)) + rest_lo
         - 0.5 * l4 * scale(x_hi) * eps / (x_lo + eps))
    b = 0.5 * scale(x_lo) * (1.0 - l4 * frac(x_hi))
    ell = min_eigenvalue_bound(radar, x_lo, dz)
    return np.maximum(a, ell), np.maximum(b, ell)


def dominating_information(radar: Radar, centre: NDArray[np.float64], radius: NDArray[np.float64],
                           target_xy: NDArray[np.float64], dz: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.float64]]:
    """An information matrix ``(..., 2, 2)`` above (Loewner order) :math:`R^{-1}` of a measurement
    from every point of the disc (``centre (..., 2)``, ``radius (...)``) of a target at
    ``target_xy (..., 2)`` and height difference ``dz`` (target minus UAV); and the least squared
    ground range over the disc ``(...)``. Points 2–3 of the module docstring; broadcasts."""
    off = np.asarray(target_xy, dtype=float) - np.asarray(centre, dtype=float)
    dist = np.linalg.norm(off, axis=-1)
    rr = np.asarray(radius, dtype=float)
    dist, rr, dz_b = np.broadcast_arrays(dist, rr, np.asarray(dz, dtype=float))
    x_lo = np.maximum(0.0, dist - rr) ** 2
    x_hi = (dist + rr) ** 2
    a_var, b_var = _variance_lower_bounds(radar, x_lo, x_hi, dz_b)
    with np.errstate(divide="ignore"):
        alpha = np.minimum(np.where(a_var > 0, 1.0 / a_var, np.inf), INFO_CAP)
        beta = np.minimum(np.where(b_var > 0, 1.0 / b_var, np.inf), INFO_CAP)
    # point 3: A(phi) = small I + delta u(phi) u(phi)^T with u the direction of the larger
    # information, within eps of its direction u_c at the centre. For every mu > 0,
    # u u^T <= (1 + mu) u_c u_c^T + m2(mu) u_c' u_c'^T with m2 = s^2 (1 + mu) / (mu + s^2),
    # s = sin(eps) (the 2 x 2 condition is tightest at |phi - phi_c| = eps); mu -> 0 is the
    # isotropic bound. Take the mu of a fixed grid with the least determinant.
    s2 = np.where(dist > rr, np.minimum(rr / np.where(dist > rr, dist, 1.0), 1.0) ** 2, 1.0)
    big, small = np.maximum(alpha, beta), np.minimum(alpha, beta)
    delta = big - small
    best_det = big * big  # mu = 0: isotropic
    best_mu = np.zeros_like(big)
    best_m2 = np.ones_like(big)
    for mu in MU_GRID:
        m2 = s2 * (1.0 + mu) / (mu + s2)
        det = (big + delta * mu) * (small + delta * m2)
        better = det < best_det
        best_det = np.where(better, det, best_det)
        best_mu = np.where(better, mu, best_mu)
        best_m2 = np.where(better, m2, best_m2)
    radial_larger = alpha >= beta
    e = off / np.where(dist > 0, dist, 1.0)[..., None]
    e_t = np.stack([-e[..., 1], e[..., 0]], axis=-1)
    u = np.where(radial_larger[..., None], e, e_t)
    # M = small I + delta ((1 + mu) u u^T + m2 (I - u u^T))
    coef = delta * (1.0 + best_mu - best_m2)
    m = coef[..., None, None] * (u[..., :, None] * u[..., None, :])
    iso = small + delta * best_m2
    m[..., 0, 0] += iso
    m[..., 1, 1] += iso
    return m, x_lo


def _loiter_impossible(ctx: BoxContext, a: int, lo: NDArray[np.float64], hi: NDArray[np.float64],
                       end_xy: NDArray[np.float64], end_r: NDArray[np.float64]) -> NDArray[np.bool_]:
    """``(N,)``: whether both terminal loiter circles of UAV a reach into one grown building for
    every plan of the boxes (``lo, hi (N, H, 2)``, final-position discs ``end_xy, end_r``), i.e.
    the evaluator's terminal-loiter check fails everywhere in them. The circle centre is the final
    position moved by the loiter radius normal to the final heading; over the box's heading
    interval of width W it moves by at most ``rho 2 sin(W/4)``."""
    u = ctx.window.uavs[a]
    th_lo = ctx.heading0[a] + lo[..., 1].sum(axis=-1)
    th_hi = ctx.heading0[a] + hi[..., 1].sum(axis=-1)
    centres, rho = loiter_centres(end_xy, 0.5 * (th_lo + th_hi), u.speed_min_mps,
                                  u.heading_change_max_rad, ctx.window.dt_s)  # (N, 2, 2), (N,)
    rho = np.broadcast_to(rho, th_lo.shape)
    spread = end_r + rho * 2.0 * np.sin(np.minimum(th_hi - th_lo, 2 * math.pi) / 4)  # (N,)
    dist = footprint_distances(centres, ctx.grown[a])  # (N, 2, buildings)
    reach = (rho - FEASIBILITY_TOL)[:, None, None]
    blocked_dir = np.any(dist + spread[:, None, None] < reach, axis=-1)  # (N, 2)
    return np.all(blocked_dir, axis=-1)


def box_lower_bounds(ctx: BoxContext, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> tuple[
        NDArray[np.float64], NDArray[np.bool_]]:
    """Lower bounds ``(N,)`` on the objective over the boxes ``lo, hi (N, U, H, 2)``, and which
    boxes provably hold no feasible plan ``(N,)`` (their bound is then meaningless)."""
    w = ctx.window
    n_b, n_u, n_h = lo.shape[:3]
    n_j = w.n_targets
    centres, radii = position_discs(ctx, lo, hi)
    info = np.zeros((n_b, n_h, n_j, 2, 2))
    infeasible = np.zeros(n_b, dtype=bool)
    tol = FEASIBILITY_TOL
    for a, u in enumerate(w.uavs):
        c, r = centres[:, a], radii[:, a]  # (N, H, 2), (N, H)
        # 5. feasibility
        if w.arc_substeps > 0 and ctx.grown[a]:
            # a sample strictly inside a grown building makes its chords cross it (this implies
            # the test against the buildings themselves, which the grown ones contain)
            fd = footprint_distances(c, ctx.grown[a])  # (N, H, buildings)
            infeasible |= np.any(fd < -(r[..., None] + 1e-9), axis=(1, 2))
        elif ctx.tall[a] and u.altitude_m > tol:
            fd = footprint_distances(c, ctx.tall[a])
            infeasible |= np.any(fd < -(r[..., None] + tol), axis=(1, 2))
        if w.terminal_loiter and ctx.grown[a]:
            infeasible |= _loiter_impossible(ctx, a, lo[:, a], hi[:, a], c[:, -1], r[:, -1])
        if w.area_m is not None:
            a_lo, a_hi = np.asarray(w.area_m[0]), np.asarray(w.area_m[1])
            out = (c - r[..., None] > a_hi + tol) | (c + r[..., None] < a_lo - tol)
            infeasible |= np.any(out, axis=(1, 2))
        for b in range(a + 1, n_u):
            far = np.linalg.norm(c - centres[:, b], axis=-1) + r + radii[:, b]
            infeasible |= np.any(far < w.separation_min_m - tol, axis=1)
        # 2.-3. information
        dz = ctx.targets[..., 2] - u.altitude_m  # (H, J)
        m, x_lo = dominating_information(u.radar, c[:, :, None, :], r[:, :, None],
                                         ctx.targets[None, :, :, :2], dz[None])
        # 4. sight
        possible = ~ctx.shadows[a].hidden(c, r, n_j)
        if u.radar.range_max_m is not None:
            near = np.sqrt(x_lo + dz[None] ** 2)
            possible &= near <= u.radar.range_max_m
        if a > 0 and w.comm_limited:  # the least 3-D distance the two discs allow
            apart = np.maximum(0.0, np.linalg.norm(c - centres[:, 0], axis=-1) - r - radii[:, 0])
            dz_uav = u.altitude_m - w.uavs[0].altitude_m
            possible &= (apart**2 + dz_uav**2 <= w.uavs[0].comm_radius_m ** 2)[..., None]
        info += possible[..., None, None] * m
    lb = objective_from_cov(w, propagate(w, info))[0]
    return np.maximum(lb, 0.0), infeasible


class PseudoCosts:
    """Which control to split: the one with the largest expected bound gain, the usual
    pseudo-cost rule of branch and bound. A split's *score* is the width it removes weighted by
    how much it shrinks the position discs (:attr:`BoxContext.weights`); each dimension keeps the
    mean bound gain per unit of score its past splits gave. Until a dimension has been split its
    rate is the mean of the others', and every rate is floored at a tenth of the mean, so no
    control is starved (in a 3-UAV window whose neighbours are out of reach until UAV 1's plan is
    pinned down, this is what makes the search split UAV 1's controls first)."""

    def __init__(self, ctx: BoxContext) -> None:
        self.weights = ctx.weights.ravel()
        self.gain = np.zeros(self.weights.size)
        self.count = np.zeros(self.weights.size)

    def rates(self) -> NDArray[np.float64]:
        seen = self.count > 0
        if not seen.any():
            return np.ones_like(self.gain)
        rate = np.where(seen, self.gain / np.maximum(self.count, 1), 0.0)
        mean = float(rate[seen].mean())
        if mean <= 0:
            return np.ones_like(self.gain)
        return np.maximum(np.where(seen, rate, mean), 0.1 * mean)

    def choose(self, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> NDArray[np.intp]:
        """The flat index of the control to split, for each box ``(N, D)``."""
        return np.argmax((hi - lo) * self.weights * self.rates(), axis=1)

    def update(self, dim: NDArray[np.intp], lo: NDArray[np.float64], hi: NDArray[np.float64],
               gain: NDArray[np.float64]) -> None:
        """Record the bound gains ``(N,)`` of splitting boxes ``(N, D)`` at ``dim``."""
        rows = np.arange(len(dim))
        score = (hi[rows, dim] - lo[rows, dim]) * self.weights[dim]
        ok = score > 0
        np.add.at(self.gain, dim[ok], np.maximum(gain[ok], 0.0) / score[ok])
        np.add.at(self.count, dim[ok], 1.0)


@dataclass(frozen=True, eq=False)
class BranchBoundTrace:
    """The run's history: ``(wall_s, incumbent, bound, open boxes)`` rows, one per report."""

    rows: tuple[tuple[float, float, float, int], ...]


class _Incumbent:
    """The best feasible plan found so far (each candidate re-checked by the window's evaluator)."""

    def __init__(self, window: Window, warm_start: NDArray[np.float64] | None) -> None:
        self.window = window
        self.x: NDArray[np.float64] | None = None
        self.f = math.inf
        if warm_start is not None:
            ev = evaluate(window, warm_start)
            if ev.feasible[0]:
                self.x, self.f = np.asarray(warm_start, dtype=float).copy(), float(ev.objective[0])

    def consider(self, points: NDArray[np.float64]) -> None:
        """Take the best feasible plan among ``points`` if it is better; the constraints are
        checked only for plans whose objective would improve it."""
        f = objective_values(self.window, points)
        better = np.flatnonzero(f < self.f)
        if not len(better):
            return
        ev = evaluate(self.window, points[better])
        f_ok = np.where(ev.feasible, ev.objective, math.inf)
        i = int(np.argmin(f_ok))
        if f_ok[i] < self.f:
            self.x, self.f = points[better[i]].copy(), float(f_ok[i])


class _OpenBoxes:
    """The open boxes, best first: their corners in a store grown by doubling, a heap of
    ``(bound, row)``. ``pending`` is the least bound of boxes taken off the heap whose children
    are not yet stored (so the certified bound never skips them)."""

    def __init__(self, lo: NDArray[np.float64], hi: NDArray[np.float64]) -> None:
        self.lo = np.empty((1024, lo.size))
        self.hi = np.empty((1024, lo.size))
        self.n = 0
        self.heap: list[tuple[float, int]] = []
        self.pending = math.inf

    def __len__(self) -> int:
        return len(self.heap)

    def least(self) -> float:
        return min(self.heap[0][0] if self.heap else math.inf, self.pending)

    def push(self, lo: NDArray[np.float64], hi: NDArray[np.float64], bounds: NDArray[np.float64]) -> None:
        """Store boxes ``(N, D)`` with their bounds ``(N,)``."""
        if self.n + len(lo) > len(self.lo):
            grow = max(len(self.lo), len(lo))
            self.lo = np.concatenate([self.lo, np.empty_like(self.lo[:grow])])
            self.hi = np.concatenate([self.hi, np.empty_like(self.hi[:grow])])
        self.lo[self.n:self.n + len(lo)] = lo
        self.hi[self.n:self.n + len(lo)] = hi
        for i, lb_i in enumerate(bounds.tolist()):
            heapq.heappush(self.heap, (lb_i, self.n + i))
        self.n += len(lo)

    def take(self, batch: int, cutoff: float) -> tuple[list[int], list[float]]:
        """Up to ``batch`` best boxes whose bound is below ``cutoff`` (the others are pruned)."""
        take: list[int] = []
        take_lb: list[float] = []
        while self.heap and len(take) < batch:
            lb_i, i_box = heapq.heappop(self.heap)
            if lb_i < cutoff:
                take.append(i_box)
                take_lb.append(lb_i)
        return take, take_lb


def _stop_reason(n_open: int, incumbent: float, bound: float, wall: float, nodes: int,
                 limits: tuple[float, float, int | None, int]) -> TerminationCondition | None:
    """Why the search stops now (None: go on); ``limits`` = (time, gap, nodes, open boxes)."""
    time_limit_s, gap_tol, max_nodes, max_open = limits
    if not n_open:
        return TerminationCondition.OPTIMAL if math.isfinite(incumbent) else TerminationCondition.INFEASIBLE
    gap = relative_gap(incumbent, bound) if math.isfinite(incumbent) else None
    if gap is not None and gap <= gap_tol:
        return TerminationCondition.GAP_LIMIT
    if wall >= time_limit_s:
        return TerminationCondition.TIME_LIMIT
    if max_nodes is not None and nodes >= max_nodes:
        return TerminationCondition.NODE_LIMIT
    if n_open >= max_open:
        return TerminationCondition.MEMORY_LIMIT
    return None


def _branch(ctx: BoxContext, boxes: _OpenBoxes, costs: PseudoCosts, incumbent: _Incumbent,
            take: list[int], take_lb: list[float]) -> None:
    """Split each taken box in two along its pseudo-cost control, bound the children and store
    those that may hold a plan better than the incumbent."""
    shape = ctx.window.control_bounds()[0].shape
    idx = np.array(take)
    plo, phi = boxes.lo[idx], boxes.hi[idx]
    incumbent.consider(0.5 * (plo + phi).reshape(-1, *shape))  # each branched box's centre, once
    dim = costs.choose(plo, phi)
    rows_i = np.arange(len(idx))
    mid = 0.5 * (plo[rows_i, dim] + phi[rows_i, dim])
    c_lo = np.concatenate([plo, plo])
    c_hi = np.concatenate([phi, phi])
    c_hi[rows_i, dim] = mid
    c_lo[len(idx) + rows_i, dim] = mid
    lb, infeasible = box_lower_bounds(ctx, c_lo.reshape(-1, *shape), c_hi.reshape(-1, *shape))
    parent = np.array(take_lb * 2)
    lb = np.maximum(lb, parent)  # a child lies in its parent: the parent's bound holds too
    pair = np.where(infeasible, math.inf, lb).reshape(2, -1).min(axis=0)
    costs.update(dim, plo, phi, np.minimum(pair, incumbent.f) - parent[: len(idx)])
    keep = np.flatnonzero(~infeasible & (lb < incumbent.f))
    boxes.push(c_lo[keep], c_hi[keep], lb[keep])


def branch_and_bound(
    window: Window, time_limit_s: float = 60.0, gap_tol: float = 1e-2,
    warm_start: NDArray[np.float64] | None = None, max_nodes: int | None = None,
    batch: int = 64, progress: Callable[[float, float, float, int], None] | None = None,
    max_open: int = 4_000_000,
) -> tuple[MethodResult, BranchBoundTrace]:
    """Best-first branch and bound over the control box (see the module docstring).

    Parameters
    ----------
    window:
        The planning window.
    time_limit_s, gap_tol, max_nodes, max_open:
        Limits: stops when the gap (incumbent − bound)/``|incumbent|`` is at most ``gap_tol`` (gap
        limit; a proof of optimality when every box is pruned: optimal), at ``time_limit_s``
        (time limit), after ``max_nodes`` branched boxes (node limit: a bound that does not
        depend on the machine's speed), with ``max_open`` boxes open (memory limit: about 300
        bytes a box, 1.2 GB at the default), or on Ctrl-C (interrupted); whatever it had is
        returned.
    warm_start:
        A plan ``(U, H, 2)`` to start from (kept as incumbent if the evaluator accepts it).
    batch:
        Boxes branched per step (their children are bounded together).
    progress:
        ``progress(wall_s, incumbent, bound, open)``, called about once a second.

    Returns
    -------
    (MethodResult, BranchBoundTrace)
        The row (its bound is always certified) and the run's history.

    Examples
    --------
    >>> from minlp_track import default_scenario
    >>> from minlp_track.simulation import synthetic_window, LoopOptions
    >>> from minlp_track.exact import branch_and_bound
    >>> w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=1))
    >>> res, trace = branch_and_bound(w, gap_tol=1e-3, max_nodes=500)
    >>> res.bound_certified and res.bound <= res.objective
    True
    >>> str(res.termination) in ("optimal", "gap limit", "node limit")
    True
    """
    t0 = time.perf_counter()
    check_window_numbers(window)
    ctx = BoxContext.of(window)
    lo0, hi0 = (np.asarray(v, dtype=float) for v in window.control_bounds())
    incumbent = _Incumbent(window, warm_start)
    boxes = _OpenBoxes(lo0, hi0)
    incumbent.consider(((lo0 + hi0) / 2)[None])
    lb0, inf0 = box_lower_bounds(ctx, lo0[None], hi0[None])
    boxes.push(lo0.ravel()[None], hi0.ravel()[None], lb0[:1] if not inf0[0] else lb0[:0])
    nodes = 0
    costs = PseudoCosts(ctx)
    trace: list[tuple[float, float, float, int]] = []
    limits = (time_limit_s, gap_tol, max_nodes, max_open)
    termination = TerminationCondition.TIME_LIMIT
    last_report = -math.inf
    try:
        while True:
            wall = time.perf_counter() - t0
            bound = min(boxes.least(), incumbent.f)
            if wall - last_report >= 1.0 or not len(boxes):
                last_report = wall
                trace.append((wall, incumbent.f, bound, len(boxes)))
                if progress is not None:
                    progress(wall, incumbent.f, bound, len(boxes))
            stop = _stop_reason(len(boxes), incumbent.f, bound, wall, nodes, limits)
            if stop is not None:
                termination = stop
                break
            room = batch if max_nodes is None else min(batch, max_nodes - nodes)  # the limit exactly
            take, take_lb = boxes.take(room, incumbent.f)
            if not take:
                continue
            nodes += len(take)
            boxes.pending = min(take_lb)  # off the heap but not yet replaced by their children
            _branch(ctx, boxes, costs, incumbent, take, take_lb)
            boxes.pending = math.inf
    except KeyboardInterrupt:
        termination = TerminationCondition.INTERRUPTED
    wall = time.perf_counter() - t0
    bound = min(boxes.least(), incumbent.f)
    trace.append((wall, incumbent.f, bound, len(boxes)))
    result = _result(window, termination, incumbent, bound, wall, nodes, len(boxes), gap_tol)
    return result, BranchBoundTrace(tuple(trace))


BRANCH_AND_BOUND_NAME = "branch and bound on the controls"


def _result(window: Window, termination: TerminationCondition, incumbent: _Incumbent, bound: float,
            wall: float, nodes: int, n_open: int, gap_tol: float) -> MethodResult:
    name = BRANCH_AND_BOUND_NAME
    if incumbent.x is None:
        if termination is TerminationCondition.INFEASIBLE:
            return MethodResult(name, termination, SolutionStatus.NONE, None, math.inf, True, wall, nodes,
                                "minlp-track", "every box is proved to hold no feasible plan")
        return MethodResult(name, termination, SolutionStatus.NONE, None, bound, True, wall, nodes,
                            "minlp-track", "no feasible plan found yet")
    check = recheck(window, incumbent.x)
    # infeasible cannot happen (only feasible points are kept), but it would say so if it did
    solution = check.solution(termination is TerminationCondition.OPTIMAL)
    gap = relative_gap(check.objective, bound)
    message = (f"{nodes} boxes branched, {n_open} open; certified gap "
               f"{100 * (gap or 0.0):.3g} % (tolerance {100 * gap_tol:g} %)")
    if not check.feasible:
        message += f"; violates {check.broken}"
    return MethodResult(name, termination, solution, check.objective, bound, True, wall, nodes,
                        "minlp-track", message, incumbent.x)
