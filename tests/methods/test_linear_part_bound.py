"""Point 4 of the tangent bound as a whole, against the exact arcs: over a box of one UAV's
controls, the linear part :math:`D(u) = \\sum_k v_k\\cdot p_k(u)` of the weighted information rises
above its value at the box's centre by at most ``first + second`` of
:func:`minlp_track.kernels.tangent.linear_part_bound`.

The rise is measured without the kernel's Taylor pieces: positions from the evaluator's rollout
(checked here against the closed-form integral of a constant-turn-rate arc), the maximum over the
box estimated from its corners, points along its edges, random points and a bounded local
maximisation from the best of them. The boxes come from real windows (their start headings,
step, speed ranges and heading-rate limits), H = 1–3, many pressed against the heading-rate limit
and many wide, where the first-order part alone falls short of the rise: the test asserts that
it does in a good share of them, so that a bound without its second-order part fails here.
"""

from __future__ import annotations

from dataclasses import replace
from itertools import product

import numpy as np
import pytest
from scipy.optimize import minimize

from minlp_track import default_scenario
from minlp_track.examples import synthetic_window
from minlp_track.kernels import tangent as ktan
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.problem.window import Window
from minlp_track.world.dynamics import rollout_arrays


def _windows() -> list[Window]:
    sc = default_scenario()
    return [window_at(sc, 1, 5, 0, options=LoopOptions(horizon_steps=3)),
            synthetic_window(sc, 1, 5, LoopOptions(horizon_steps=1)),
            synthetic_window(sc, 2, 12, LoopOptions(horizon_steps=2)),
            synthetic_window(sc, 3, 20, LoopOptions(horizon_steps=3)),
            _agile(synthetic_window(sc, 2, 8, LoopOptions(horizon_steps=2)))]


def _agile(w: Window) -> Window:
    """Window w with 2 s steps, turns of up to 70° a step and speeds down to 5 m/s: the chords'
    curvature, which the second-order part bounds, far larger than in the scenario's windows."""
    uavs = tuple(replace(u, heading_change_max_rad=np.deg2rad(70.0), speed_min_mps=5.0) for u in w.uavs)
    return replace(w, dt_s=2.0, uavs=uavs)


def _arc_positions(th0: float, u: np.ndarray, dt: float) -> np.ndarray:
    """Positions ``(H+1, 2)`` from the origin by the closed-form integral of each step's arc
    (constant speed S and turn rate δ/Δt): Δp = (SΔt/δ)(sin(θ+δ) − sin θ, cos θ − cos(θ+δ))."""
    p, th, out = np.zeros(2), th0, [np.zeros(2)]
    for s, d in u:
        if abs(d) < 1e-12:
            p = p + s * dt * np.array([np.cos(th), np.sin(th)])
        else:
            p = p + s * dt / d * np.array([np.sin(th + d) - np.sin(th), np.cos(th) - np.cos(th + d)])
        th += d
        out.append(p)
    return np.array(out)


def _linear_part(th0: float, dt: float, v: np.ndarray, plans: np.ndarray) -> np.ndarray:
    """D(u) = sum_k v_k . p_k(u) for plans ``(N, H, 2)``, positions by the evaluator's rollout
    (from the origin: the start's term is the same at every plan)."""
    xy, _ = rollout_arrays(np.zeros(2), np.array(th0), plans[..., 0], plans[..., 1], dt)
    return np.einsum("nkc,kc->n", xy[:, 1:], v)


def _dense(lo: np.ndarray, hi: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Corners, five points along each edge, and 400 random points of the box ``lo, hi (H, 2)``."""
    n = lo.size
    signs = np.array(list(product((0.0, 1.0), repeat=n)))
    corners = lo.ravel() + signs * (hi - lo).ravel()
    edges = []
    for q in range(n):
        for t in np.linspace(0.1, 0.9, 5):
            e = corners[signs[:, q] == 0].copy()
            e[:, q] = lo.ravel()[q] + t * (hi - lo).ravel()[q]
            edges.append(e)
    inside = rng.uniform(lo.ravel(), hi.ravel(), (400, n))
    return np.concatenate([corners, *edges, inside]).reshape(-1, *lo.shape)


def _boxes(w: Window, rng: np.random.Generator, count: int):
    """``count`` boxes of each UAV's controls (lo, hi (H, 2)), with the UAV's start heading: a third
    pressed against the heading-rate limit (one side), a third wide (40–100 % of the
    ranges), a third of random centre and width."""
    lo_w, hi_w = w.control_bounds()
    for a, uav in enumerate(w.uavs):
        lo_a, hi_a = lo_w[a], hi_w[a]
        span = hi_a - lo_a
        for i in range(count):
            kind = i % 3
            frac = rng.uniform(*((0.05, 0.6), (0.4, 1.0), (0.01, 1.0))[kind], lo_a.shape)
            start = rng.uniform(0, 1 - frac)
            if kind == 0:  # the heading change's interval ends at +max or at -max
                start[:, 1] = np.where(rng.uniform(size=lo_a.shape[0]) < 0.5, 0.0, 1 - frac[:, 1])
            lo, hi = lo_a + start * span, lo_a + (start + frac) * span
            yield uav.heading_rad, lo, hi


def _rises(seed: int) -> np.ndarray:
    """Per box of every window: (largest rise found, first, second, scale), scale a size of D."""
    rng = np.random.default_rng(seed)
    rows = []
    for w in _windows():
        dt = w.dt_s
        for th0, lo, hi in _boxes(w, rng, 6):
            n_h = lo.shape[0]
            c, h = (lo + hi) / 2, (hi - lo) / 2
            v = rng.normal(size=(n_h, 2)) * 10 ** rng.uniform(-3, 1)
            vsum = np.ascontiguousarray(np.cumsum(v[::-1], axis=0)[::-1])  # V_i = sum_{k>=i} v_k
            first, second = ktan.linear_part_bound(c, h, hi[:, 0].copy(), float(th0), dt, vsum,
                                                   np.zeros((n_h, 2)))
            d_c = _linear_part(th0, dt, v, c[None])[0]
            plans = _dense(lo, hi, rng)
            rise = _linear_part(th0, dt, v, plans) - d_c
            best = plans[np.argmax(rise)]

            def neg(x: np.ndarray, v=v, th0=th0, dt=dt, shape=lo.shape) -> float:
                return -float(_linear_part(th0, dt, v, x.reshape(1, *shape))[0])
            res = minimize(neg, best.ravel(), method="L-BFGS-B",
                           bounds=list(zip(lo.ravel(), hi.ravel(), strict=True)))
            scale = np.abs(v).sum() * hi[:, 0].max() * dt * n_h
            rows.append((max(rise.max(), -res.fun - d_c), first, second, scale))
    return np.array(rows)


@pytest.mark.parametrize("seed", [11, 12])
def test_linear_part_bound_is_above_the_rise_of_the_exact_arcs_over_the_box(seed):
    """first + second is above the largest rise of D over the box found by dense sampling and a
    local maximisation; and in at least a quarter of the boxes that rise is above the first-order
    part alone (else the second-order part would go untested)."""
    top, first, second, scale = _rises(seed).T
    assert len(top) >= 40
    bad = np.flatnonzero(top > first + second + 1e-9 * scale)
    worst = int(np.argmax(top - first - second))
    assert bad.size == 0, (f"{bad.size} of {len(top)} boxes rise above first + second; worst: rise "
                           f"{top[worst]:.6g}, first {first[worst]:.6g}, second {second[worst]:.6g}")
    assert np.mean(top > first + 1e-6 * scale) >= 0.25


def test_the_rollout_is_the_exact_arc():
    """The positions this file trusts: the evaluator's rollout equals the closed-form arc."""
    rng = np.random.default_rng(13)
    for n_h in (1, 2, 3):
        for _ in range(20):
            u = np.stack([rng.uniform(0, 40, n_h), rng.uniform(-0.6, 0.6, n_h)], -1)
            u[rng.uniform(size=n_h) < 0.2, 1] = 0.0
            th0 = rng.uniform(-np.pi, np.pi)
            xy, _ = rollout_arrays(np.zeros(2), np.array(th0), u[None, :, 0], u[None, :, 1], 1.5)
            assert np.allclose(xy[0], _arc_positions(th0, u, 1.5), rtol=0, atol=1e-9)
