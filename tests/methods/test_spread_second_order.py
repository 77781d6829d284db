"""The information spread of the tangent bound over wide boxes, where the second-order part of
the centred form of its linear part (point 4 of :mod:`minlp_track.kernels.tangent`) shows.

:func:`minlp_track.kernels.tangent.information_spread` bounds, over a box of all UAVs' controls,
how far the weighted information :math:`\\sum_{(a,k,j) \\in V} \\langle W_{jk}, R^{-1}_{ajk}(u)
\\rangle` rises above its value at the box's centre. The small boxes of test_tangent_bound.py
leave the second-order part of point 4 untested: a spread that dropped it at its call site still
passed there. Here the boxes are those of test_linear_part_bound.py (pressed against the
heading-rate limit, wide, or random; windows with slow, sharply turning UAVs among them) and the
rise is measured without the kernel: positions from the evaluator's rollout, :math:`R` from the
evaluator's covariance, inverted by numpy, the maximum over the box estimated by corners, random
points and a bounded local maximisation from the best of them. Over these boxes the per-step
terms carry enough slack that the spread stays above that rise even without the second-order
part, so the second test rebuilds the spread from its lemmas (each tested against independent
computations in test_tangent_bound.py and test_linear_part_bound.py) and asks for equality: the
assembly, the second-order part's place in it included, is what it checks.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import minimize

from minlp_track import default_scenario
from minlp_track.exact.branch_bound import BoxContext, box_radar_constants, tangent_terms
from minlp_track.examples import synthetic_window
from minlp_track.kernels import box as kbox
from minlp_track.kernels import tangent as ktan
from minlp_track.kernels.sensing import covariance_entries
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.problem.window import Window
from minlp_track.world.dynamics import rollout_arrays


def _agile(w: Window) -> Window:
    """Window w with 2 s steps, turns of up to 70° a step and speeds down to 5 m/s (as in
    test_linear_part_bound.py): the chords' curvature far larger than in the scenario's windows."""
    uavs = tuple(replace(u, heading_change_max_rad=np.deg2rad(70.0), speed_min_mps=5.0) for u in w.uavs)
    return replace(w, dt_s=2.0, uavs=uavs)


def _windows() -> list[Window]:
    sc = default_scenario()
    return [window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=3)),
            synthetic_window(sc, 1, 5, LoopOptions(horizon_steps=1)),
            synthetic_window(sc, 2, 12, LoopOptions(horizon_steps=2)),
            _agile(synthetic_window(sc, 1, 8, LoopOptions(horizon_steps=2))),
            _agile(synthetic_window(sc, 2, 8, LoopOptions(horizon_steps=2)))]


def _boxes(w: Window, rng: np.random.Generator, count: int) -> tuple[np.ndarray, np.ndarray]:
    """``count`` boxes ``lo, hi (count, U, H, 2)`` built as test_linear_part_bound.py builds one
    UAV's: a third with each heading change's interval at +max or -max, a third wide (40–100 % of
    the ranges), a third of random centre and width."""
    lo_w, hi_w = w.control_bounds()
    span = hi_w - lo_w
    los, his = [], []
    for i in range(count):
        kind = i % 3
        frac = rng.uniform(*((0.05, 0.6), (0.4, 1.0), (0.01, 1.0))[kind], lo_w.shape)
        start = rng.uniform(0, 1 - frac)
        if kind == 0:
            start[..., 1] = np.where(rng.uniform(size=lo_w.shape[:-1]) < 0.5, 0.0, 1 - frac[..., 1])
        los.append(lo_w + start * span)
        his.append(lo_w + (start + frac) * span)
    return np.array(los), np.array(his)


def _weighted_sum(w: Window, plans: np.ndarray, weights: np.ndarray, vis: np.ndarray) -> np.ndarray:
    """The sum over the kept (a, k, j) of <W_jk, R^-1> at each plan ``(N, U, H, 2)``, by numpy."""
    xy, _ = rollout_arrays(np.array([u.xy_m for u in w.uavs]), np.array([u.heading_rad for u in w.uavs]),
                           plans[..., 0], plans[..., 1], w.dt_s)
    targets = np.swapaxes(w.predicted_xyz[:, 1:], 0, 1)  # (H, J, 3)
    out = np.zeros(len(plans))
    for a, k, j in zip(*np.nonzero(vis), strict=True):
        d = targets[k, j, :2] - xy[:, a, k + 1]
        rxx, rxy, ryy = covariance_entries(d[:, 0], d[:, 1], targets[k, j, 2] - w.uavs[a].altitude_m,
                                           *box_radar_constants(w.uavs[a].radar)[:4])
        det = rxx * ryy - rxy * rxy
        out += (weights[k, j, 0, 0] * ryy - 2 * weights[k, j, 0, 1] * rxy + weights[k, j, 1, 1] * rxx) / det
    return out


def _largest_rise(w: Window, lo: np.ndarray, hi: np.ndarray, weights: np.ndarray, vis: np.ndarray,
                  rng: np.random.Generator) -> float:
    """The largest rise of the weighted sum above the centre's found over the box: 64 corners, 300
    random points, then L-BFGS-B from the best of them."""
    c = (lo + hi) / 2
    corners = np.where(rng.uniform(size=(64, *lo.shape)) < 0.5, lo, hi)
    plans = np.concatenate([corners, rng.uniform(lo, hi, (300, *lo.shape))])
    at_c = _weighted_sum(w, c[None], weights, vis)[0]
    values = _weighted_sum(w, plans, weights, vis)

    def neg(x: np.ndarray) -> float:
        return -float(_weighted_sum(w, x.reshape(1, *lo.shape), weights, vis)[0])
    res = minimize(neg, plans[np.argmax(values)].ravel(), method="L-BFGS-B",
                   bounds=list(zip(lo.ravel(), hi.ravel(), strict=True)))
    return max(values.max(), -res.fun) - at_c


def test_spread_is_above_the_rise_over_wide_boxes_at_the_turn_limit():
    """Over wide boxes and boxes at the heading-rate limit the spread is above the largest rise of
    the weighted information found by sampling and local maximisation. (The Taylor terms and the
    dominating matrices leave slack here: the largest rise found is below 0.9 of the spread, so a
    spread without the second-order part still passes this one; the next test catches that.)"""
    rng = np.random.default_rng(21)
    rows = []
    for w in _windows():
        lo, hi = _boxes(w, rng, 9)
        _, spread, weights, vis = tangent_terms(BoxContext.of(w, tangent=True), lo, hi)
        for i in range(len(lo)):
            if not vis[i].any():
                continue
            rows.append((_largest_rise(w, lo[i], hi[i], weights[i], vis[i], rng), spread[i]))
    rise, spread = np.array(rows).T
    assert len(rise) >= 30
    bad = np.flatnonzero(rise > spread * (1 + 1e-9) + 1e-300)
    worst = int(np.argmax(rise / np.maximum(spread, 1e-300)))
    assert bad.size == 0, (f"{bad.size} of {len(rise)} boxes rise above the spread; worst: rise "
                           f"{rise[worst]:.6g}, spread {spread[worst]:.6g}")


def _discs_and_sight(ctx: BoxContext, lo: np.ndarray, hi: np.ndarray, b: int):
    """Box b's position discs, which (a, k, j) may see, their squared ground-range intervals and
    dominating matrices: the inputs :func:`minlp_track.kernels.box.tangent_terms` hands the
    spread, from the same compiled helpers."""
    w, sh = ctx.window, ctx.shadows
    n_u, n_h, n_j = lo.shape[1], lo.shape[2], ctx.targets.shape[1]
    centres, radii = np.empty((n_u, n_h, 2)), np.empty((n_u, n_h))
    kbox.box_discs(lo, hi, b, ctx.xy0, ctx.heading0, float(w.dt_s), centres, radii)
    vis = np.zeros((n_u, n_h, n_j), dtype=np.bool_)
    xr, mbar = np.zeros((n_u, n_h, n_j, 2)), np.zeros((n_u, n_h, n_j, 3))
    kbox.box_information(0, centres, radii, ctx.targets, ctx.altitude, ctx.radar, ctx.range_max,
                         bool(w.comm_limited), ctx.comm_r2, ctx.dz_uav2, sh.start, sh.wedge, sh.front,
                         *sh.triangles, np.empty(n_u, dtype=np.bool_), np.empty((2, len(kbox.MU_GRID))),
                         np.zeros((n_h, n_j, 2, 2)), np.empty(n_j, dtype=np.int64), vis, xr, mbar)
    return centres, radii, vis, xr, mbar


def _spread_rebuilt(ctx: BoxContext, lo: np.ndarray, hi: np.ndarray, weights: np.ndarray,
                    centres: np.ndarray, radii: np.ndarray, vis: np.ndarray, xr: np.ndarray,
                    mbar: np.ndarray) -> tuple[float, float]:
    """Points 2–4 of :mod:`minlp_track.kernels.tangent` summed here from their lemmas (each tested
    on its own in test_tangent_bound.py and test_linear_part_bound.py): per UAV and step the
    Taylor term or the dominating matrices' excess, whichever the kernel's rule picks, then the
    centred form of the linear part, first and second order. Returns (spread, the second-order
    parts' sum). Chord lengths by numpy's sinc, the centre's positions by the evaluator's rollout."""
    w = ctx.window
    dt, rc = float(w.dt_s), ctx.radar
    c, h = (lo + hi) / 2, (hi - lo) / 2
    xy, _ = rollout_arrays(ctx.xy0, ctx.heading0, c[None, ..., 0], c[None, ..., 1], dt)
    xy = xy[0]
    targets = ctx.targets
    n_u, n_h, _ = vis.shape

    def chord(speed: float, dheading: float) -> float:  # S dt sin(δ/2)/(δ/2)
        return float(speed * dt * np.sinc(dheading / 2 / np.pi))
    total = second_sum = 0.0
    for a in range(n_u):
        v = np.zeros((n_h, 2))
        dev = turned = 0.0
        for k in range(n_h):
            d_lo, d_hi = lo[a, k, 1], hi[a, k, 1]
            abs_max = max(abs(d_lo), abs(d_hi))
            abs_min = 0.0 if d_lo <= 0 <= d_hi else min(abs(d_lo), abs(d_hi))
            l_c = chord(c[a, k, 0], c[a, k, 1])
            dev += max(chord(hi[a, k, 0], abs_min) - l_c, l_c - chord(lo[a, k, 0], abs_max))
            dev += l_c * (turned + h[a, k, 1] / 2)
            turned += h[a, k, 1]
            rho = min(dev, 2 * radii[a, k])
            hess = np.zeros(6)
            g_c = flat = 0.0
            cx, cy, r = *centres[a, k], radii[a, k]
            for j in np.flatnonzero(vis[a, k]):
                wm = weights[k, j]
                tx, ty, tz = targets[k, j]
                dz = tz - ctx.altitude[a]
                g, gx, gy = ktan.weighted_information(tx - xy[a, k + 1, 0], ty - xy[a, k + 1, 1], dz,
                                                      wm[0, 0], wm[0, 1], wm[1, 1], rc, a)
                g_c += g
                v[k] -= gx, gy
                hess += ktan.hessian_entries(tx - cx - r, tx - cx + r, ty - cy - r, ty - cy + r,
                                             xr[a, k, j, 0], xr[a, k, j, 1], dz * dz, wm[0, 0], wm[0, 1],
                                             wm[1, 1], rc, a)
                m00, m01, m11 = mbar[a, k, j]
                flat += wm[0, 0] * m00 + 2 * wm[0, 1] * m01 + wm[1, 1] * m11
            flat -= g_c
            taylor = 0.5 * max(ktan.largest_eigenvalue_bound(*hess), 0.0) * rho ** 2
            if flat < taylor + rho * np.hypot(*v[k]):
                total += max(flat, 0.0)
                v[k] = 0.0
            else:
                total += taylor
        vsum = np.ascontiguousarray(np.cumsum(v[::-1], axis=0)[::-1])  # V_i = sum_{k >= i} v_k
        first, second = ktan.linear_part_bound(np.ascontiguousarray(c[a]), np.ascontiguousarray(h[a]),
                                               hi[a, :, 0].copy(), float(ctx.heading0[a]), dt, vsum,
                                               np.zeros((n_h, 2)))
        total += first + second
        second_sum += second
    return total, second_sum


def test_spread_is_the_sum_of_its_parts_second_order_included():
    """The spread of tangent_terms equals its parts summed here, the linear part's second-order
    part included; and that part is above 1e-3 of the spread (a million times the equality's
    tolerance) in at least a quarter of these boxes, else dropping it would go unnoticed here too."""
    rng = np.random.default_rng(23)
    shares = []
    for w in _windows():
        ctx = BoxContext.of(w, tangent=True)
        lo, hi = _boxes(w, rng, 9)
        _, spread, weights, vis = tangent_terms(ctx, lo, hi)
        for b in range(len(lo)):
            centres, radii, seen, xr, mbar = _discs_and_sight(ctx, lo, hi, b)
            assert np.array_equal(seen, vis[b])
            rebuilt, second = _spread_rebuilt(ctx, lo[b], hi[b], weights[b], centres, radii, seen, xr, mbar)
            assert spread[b] == pytest.approx(rebuilt, rel=1e-9, abs=1e-300), (b, spread[b], rebuilt, second)
            if spread[b] > 0:
                shares.append(second / spread[b])
    assert len(shares) >= 30
    assert np.mean(np.array(shares) > 1e-3) >= 0.25
