"""The tangent (second-order) box bound: each lemma against an independent computation, the bound
below every sampled plan of small boxes, and its error shrinking with the square of the width."""

from __future__ import annotations

import numpy as np
import pytest

from minlp_track import default_scenario
from minlp_track.exact.branch_bound import (
    BoxContext,
    box_lower_bounds,
    box_radar_constants,
    tangent_terms,
)
from minlp_track.examples import synthetic_window
from minlp_track.kernels import kalman as kkal
from minlp_track.kernels import tangent as ktan
from minlp_track.kernels.sensing import covariance_entries
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.world.dynamics import rollout_arrays
from minlp_track.world.entities import Radar

RADAR = Radar(10.0, 1.5, 1.5)
RC = np.ascontiguousarray(box_radar_constants(RADAR)[None])


def _g(d: np.ndarray, dz: float, w: np.ndarray) -> float:
    """<W, R^-1(d)> from the evaluator's covariance, inverted by numpy."""
    rxx, rxy, ryy = covariance_entries(d[0], d[1], dz, *RC[0, :4])
    return float(np.sum(w * np.linalg.inv(np.array([[rxx, rxy], [rxy, ryy]]))))


def _psd(rng: np.random.Generator, scale: float = 1.0) -> np.ndarray:
    a = rng.normal(size=(2, 2))
    return a @ a.T * scale


def test_weighted_information_and_its_gradient_match_numpy_and_central_differences():
    rng = np.random.default_rng(0)
    for _ in range(100):
        w = _psd(rng, 10 ** rng.uniform(-8, -2))
        d = rng.normal(size=2) * 10 ** rng.uniform(-1, 2.7)
        dz = -100.0 * rng.uniform(0.0, 1.5)
        g, gx, gy = ktan.weighted_information(d[0], d[1], dz, w[0, 0], w[0, 1], w[1, 1], RC, 0)
        assert g == pytest.approx(_g(d, dz, w), rel=1e-9)
        h = 1e-6 * max(1.0, np.linalg.norm(d))
        num = np.array([(_g(d + h * e, dz, w) - _g(d - h * e, dz, w)) / (2 * h) for e in np.eye(2)])
        assert np.linalg.norm(np.array([gx, gy]) - num) <= 1e-4 * np.linalg.norm(num) + 1e-300


def test_hessian_eigenvalue_bound_holds_over_the_disc_and_is_tight_for_small_discs():
    rng = np.random.default_rng(1)
    ratios = []
    for dist in (0.5, 5.0, 30.0, 300.0):
        for r_frac in (1e-3, 1e-2, 1e-1, 0.9):
            for _ in range(15):
                w = _psd(rng)
                ang = rng.uniform(0, 2 * np.pi)
                c, r = dist * np.array([np.cos(ang), np.sin(ang)]), dist * r_frac
                dz = -100.0 * rng.uniform(0.2, 1.5)
                y0, y1 = max(0.0, dist - r) ** 2, (dist + r) ** 2
                bound = ktan.largest_eigenvalue_bound(*ktan.hessian_entries(
                    c[0] - r, c[0] + r, c[1] - r, c[1] + r, y0, y1, dz * dz, w[0, 0], w[0, 1], w[1, 1],
                    RC, 0))

                def grad(p: np.ndarray, w=w, dz=dz) -> np.ndarray:
                    return np.array(ktan.weighted_information(p[0], p[1], dz, w[0, 0], w[0, 1], w[1, 1],
                                                              RC, 0)[1:])
                top = -np.inf
                for _ in range(5):
                    a, rr = rng.uniform(0, 2 * np.pi), r * np.sqrt(rng.uniform())
                    d = c + rr * np.array([np.cos(a), np.sin(a)])
                    h = 1e-5 * max(1.0, np.linalg.norm(d))
                    hess = np.array([(grad(d + h * e) - grad(d - h * e)) / (2 * h) for e in np.eye(2)])
                    top = max(top, np.linalg.eigvalsh(0.5 * (hess + hess.T)).max())
                assert top <= bound + 1e-6 * abs(bound) + 1e-12
                if r_frac == 1e-3:
                    ratios.append(bound / abs(top))
    assert np.median(ratios) < 1.5  # the entries' intervals shrink to the point's Hessian


@pytest.mark.parametrize("full", [True, False])
def test_adjoint_weights_are_the_gradient_and_the_objective_is_convex_in_the_information(full):
    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=5))
    p0 = np.ascontiguousarray(w.track_cov, dtype=float)
    phi, qd = (np.ascontiguousarray(x, dtype=float) for x in w.transition)
    gamma = np.ascontiguousarray(w.gamma, dtype=float)
    n_h, n_j = w.horizon_steps, p0.shape[0]

    def objective(info: np.ndarray) -> tuple[float, np.ndarray]:
        cov = kkal.propagate_batch(p0, phi, qd, info[None])[0]
        return kkal.objective_one(cov, gamma, w.dt_s, full, np.empty((n_h, n_j))), cov

    def draw(rng: np.random.Generator) -> np.ndarray:
        a = rng.normal(size=(n_h, n_j, 2, 2))
        return a @ np.swapaxes(a, -1, -2) * 10 ** rng.uniform(-4, -1, (n_h, n_j, 1, 1))

    rng = np.random.default_rng(2)
    for _ in range(20):
        s = draw(rng)
        f, cov = objective(s)
        weights = np.empty((n_h, n_j, 2, 2))
        ktan.adjoint_weights(phi, qd, cov, gamma, w.dt_s, full, weights, np.empty((5, 4, 4)))
        assert np.all(np.linalg.eigvalsh(weights) >= -1e-12 * np.abs(weights).max())
        b = rng.normal(size=(n_h, n_j, 2, 2))
        ds = (b + np.swapaxes(b, -1, -2)) * 1e-7 * np.abs(s).max()
        change = (objective(s + ds)[0] - objective(s - ds)[0]) / 2
        assert change == pytest.approx(-np.sum(weights * ds), rel=1e-5)
        other = draw(rng)  # the tangent plane at s lies below the objective everywhere
        assert objective(other)[0] >= f - np.sum(weights * (other - s)) - 1e-12 * abs(f)


def _windows():
    sc = default_scenario()
    return [window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=3)),
            window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=5)),
            synthetic_window(sc, 2, 5, LoopOptions(horizon_steps=3)),
            synthetic_window(sc, 3, 10, LoopOptions(horizon_steps=2))]


@pytest.fixture(scope="module")
def windows():
    out = []
    for w in _windows():
        plan = NelderMeadPlanner(starts=4, max_evaluations=600).plan(w, np.random.default_rng(0))
        out.append((w, plan.controls))
    return out


def test_tangent_bound_is_below_every_sampled_plan_of_small_boxes(windows):
    """Boxes of 0.1–5 % of the control ranges around good plans and around random ones: the
    combined bound is below the objective of 100 sampled plans (corners included) of each, and
    the tangent bound is the larger one in most of the boxes near good plans (else this test
    would not test it)."""
    rng = np.random.default_rng(3)
    wins = checked = 0
    for w, plan in windows:
        lo, hi = w.control_bounds()
        first, both = BoxContext.of(w, tangent=False), BoxContext.of(w, tangent=True)
        centres = np.concatenate([np.clip(plan + rng.normal(0, 0.02, (20, *lo.shape)) * (hi - lo), lo, hi),
                                  rng.uniform(lo, hi, (20, *lo.shape))])
        half = (hi - lo) * rng.uniform(0.0005, 0.025, (len(centres), 1, 1, 1))
        b_lo, b_hi = np.maximum(lo, centres - half), np.minimum(hi, centres + half)
        l1, _ = box_lower_bounds(first, b_lo, b_hi)
        l2, infeasible = box_lower_bounds(both, b_lo, b_hi)
        assert np.all(l2 >= l1)
        wins += int(np.sum((l2 > l1 * (1 + 1e-9))[:20]))
        for i in np.flatnonzero(~infeasible):
            plans = rng.uniform(b_lo[i], b_hi[i], (100, *lo.shape))
            plans[:2] = b_lo[i], b_hi[i]
            f = evaluate(w, plans).objective
            assert l2[i] <= f.min() * (1 + 1e-12), (i, l2[i], f.min())
            checked += 1
    assert checked > 100
    assert wins >= 0.6 * 20 * len(windows)


def test_tangent_bound_error_shrinks_like_the_square_of_the_width(windows):
    """Around a good plan, shrinking the box tenfold shrinks the combined bound's error at least
    30-fold, the dominating-information bound's only about tenfold. The error is measured against
    the box's minimum, estimated to second order by the corner downhill of the centre's gradient
    (central differences) and by 2000 sampled plans."""
    rng = np.random.default_rng(4)
    w, plan = windows[0]
    lo, hi = w.control_bounds()
    errors = {}
    for tangent in (False, True):
        ctx = BoxContext.of(w, tangent=tangent)
        for frac in (0.01, 0.001):
            half = (hi - lo) * frac / 2
            b_lo, b_hi = np.maximum(lo, plan - half), np.minimum(hi, plan + half)
            centre, step = (b_lo + b_hi) / 2, (b_hi - b_lo) / 2
            grad = np.zeros(lo.size)
            for q in range(lo.size):
                e = np.zeros(lo.size)
                e[q] = 1e-3 * step.ravel()[q]
                pair = evaluate(w, np.stack([centre + e.reshape(lo.shape), centre - e.reshape(lo.shape)]))
                grad[q] = pair.objective[0] - pair.objective[1]
            corner = centre - np.sign(grad).reshape(lo.shape) * step
            sampled = np.concatenate([corner[None], rng.uniform(b_lo, b_hi, (2000, *lo.shape))])
            f = evaluate(w, sampled).objective.min()
            errors[tangent, frac] = f - box_lower_bounds(ctx, b_lo[None], b_hi[None])[0][0]
    assert errors[False, 0.01] / errors[False, 0.001] < 15
    assert errors[True, 0.01] / errors[True, 0.001] > 30
    assert errors[True, 0.001] < 0.05 * errors[False, 0.001]


def _weighted_sum(w, plans, weights, vis) -> np.ndarray:
    """sum over the kept (a, k, j) of <W_jk, R^-1> at each plan's positions, by numpy
    (positions from the evaluator's rollout, R from the evaluator's covariance, inverted by numpy)."""
    xy, _ = rollout_arrays(np.array([u.xy_m for u in w.uavs]), np.array([u.heading_rad for u in w.uavs]),
                           plans[..., 0], plans[..., 1], w.dt_s)
    targets = np.swapaxes(w.predicted_xyz[:, 1:], 0, 1)  # (H, J, 3)
    out = np.zeros(len(plans))
    for a, k, j in zip(*np.nonzero(vis), strict=True):
        d = targets[k, j, :2] - xy[:, a, k + 1]
        rxx, rxy, ryy = covariance_entries(d[:, 0], d[:, 1], targets[k, j, 2] - w.uavs[a].altitude_m,
                                           *RC[0, :4])
        det = rxx * ryy - rxy * rxy
        out += (weights[k, j, 0, 0] * ryy - 2 * weights[k, j, 0, 1] * rxy + weights[k, j, 1, 1] * rxx) / det
    return out


def test_information_spread_holds_for_sampled_plans_and_the_uphill_corner(windows):
    """The heart of the tangent bound, checked without the Kalman recursion: over each box the
    weighted information rises above its value at the centre by at most the spread, at 200
    sampled plans and at the corner uphill of the centre's gradient (where a missing
    second-order term shows first). And the combined bound is max(first bound, reference −
    spread)."""
    rng = np.random.default_rng(5)
    tight = []
    for w, plan in windows:
        lo, hi = w.control_bounds()
        ctx = BoxContext.of(w, tangent=True)
        centres = np.clip(plan + rng.normal(0, 0.05, (12, *lo.shape)) * (hi - lo), lo, hi)
        half = (hi - lo) * rng.uniform(0.002, 0.05, (len(centres), 1, 1, 1))
        b_lo, b_hi = np.maximum(lo, centres - half), np.minimum(hi, centres + half)
        f_ref, spread, weights, vis = tangent_terms(ctx, b_lo, b_hi)
        l1, _ = box_lower_bounds(BoxContext.of(w, tangent=False), b_lo, b_hi)
        l2, infeasible = box_lower_bounds(ctx, b_lo, b_hi)
        ok = ~infeasible
        assert np.allclose(l2[ok], np.maximum(l1, f_ref - spread)[ok], rtol=1e-12, atol=0)
        for i in range(len(centres)):
            c = (b_lo[i] + b_hi[i]) / 2
            step = (b_hi[i] - b_lo[i]) / 2
            grad = np.zeros(lo.size)
            for q in range(lo.size):
                e = np.zeros(lo.size)
                e[q] = 1e-4 * step.ravel()[q]
                pair = _weighted_sum(w, np.stack([c + e.reshape(lo.shape), c - e.reshape(lo.shape)]),
                                     weights[i], vis[i])
                grad[q] = pair[0] - pair[1]
            plans = np.concatenate([(c + np.sign(grad).reshape(lo.shape) * step)[None],
                                    rng.uniform(b_lo[i], b_hi[i], (200, *lo.shape))])
            rise = _weighted_sum(w, plans, weights[i], vis[i]) - _weighted_sum(w, c[None], weights[i], vis[i])
            assert rise.max() <= spread[i] * (1 + 1e-9) + 1e-300
            if spread[i] > 0:
                tight.append(rise.max() / spread[i])
    assert np.median(tight) > 0.5  # the spread is close to the real rise: a loose one tests nothing


def test_linear_part_bound_covers_first_and_second_order_of_the_chords():
    """Point 4 on its own: for random weights V and boxes of one UAV's controls, the first-order
    part is the centre's gradient (central differences) times the half-widths, and the second-order
    part bounds what the exact chords add beyond the gradient, at sampled plans and corners."""
    rng = np.random.default_rng(6)
    dt, th0 = 1.0, 0.3

    def dsum(u: np.ndarray, v: np.ndarray) -> np.ndarray:  # D(u) = sum_i V_i . chord_i(u)
        xy, _ = rollout_arrays(np.zeros(2), np.array(th0), u[..., 0], u[..., 1], dt)
        chords = np.diff(xy, axis=-2)
        return np.einsum("...ic,ic->...", chords, v)

    worst = {(n, t): 0.0 for n in (1, 4) for t in (True, False)}
    for trial in range(120):
        # one step: each second-order term alone; speeds pinned: only the heading changes' terms
        n_h, turns_only = (1, 4)[trial % 4 // 2], trial % 2 == 0
        lo = np.stack([rng.uniform(22, 35, n_h), rng.uniform(-0.5, 0.4, n_h)], -1)
        hi = lo + np.stack([np.zeros(n_h) if turns_only else rng.uniform(0.01, 3, n_h),
                            rng.uniform(0.001, 0.3, n_h)], -1)
        c, h = (lo + hi) / 2, (hi - lo) / 2
        v = rng.normal(size=(n_h, 2))  # V_i, the weights of the chords
        first, second = ktan.linear_part_bound(c, h, hi[:, 0].copy(), th0, dt, v, np.zeros((n_h, 2)))
        grad = np.zeros((n_h, 2))
        for q in np.ndindex(n_h, 2):
            e = np.zeros((n_h, 2))
            e[q] = 1e-6
            grad[q] = (dsum(c + e, v) - dsum(c - e, v)) / 2e-6
        assert first == pytest.approx(np.sum(np.abs(grad) * h), rel=1e-5)
        corners = c + h * rng.choice([-1.0, 1.0], (64, n_h, 2))
        plans = np.concatenate([corners, rng.uniform(lo, hi, (200, n_h, 2))])
        beyond = dsum(plans, v) - dsum(c, v) - np.einsum("pic,ic->p", plans - c, grad)
        assert beyond.max() <= second * (1 + 1e-6)
        worst[n_h, turns_only] = max(worst[n_h, turns_only], beyond.max() / second)
    assert min(worst.values()) > 0.3  # the second-order part is not vacuous
