"""Branch and bound on the controls: every piece of its bound holds, and it certifies small gaps."""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track.exact.branch_bound import (
    BoxContext,
    _variance_lower_bounds,
    box_lower_bounds,
    branch_and_bound,
    dominating_information,
    position_discs,
)
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import load_window
from minlp_track.world.dynamics import rollout_arrays
from minlp_track.world.entities import Radar
from minlp_track.world.scenario import load_scenario
from minlp_track.world.sensing import expected_ground_covariance

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
# Node limits decide these tests' outcomes (the search is deterministic); the time limit is only a
# safety cap that a working machine never reaches (the runs take well under a second).
SAFETY_CAP_S = 600.0
radars = st.builds(Radar, st.floats(0.5, 30), st.floats(0.1, 5), st.floats(0.0, 5))


def _radial_tangential(radar: Radar, off: np.ndarray, dz: float) -> tuple[np.ndarray, np.ndarray]:
    """The converted covariance's variances along and across the ground offset, computed from
    the world-frame matrix (independent of the bound's algebra)."""
    r = expected_ground_covariance(np.zeros(3), np.array([off[..., 0], off[..., 1], np.full(len(off), dz)]).T,
                                   radar)
    e = off / np.linalg.norm(off, axis=-1, keepdims=True)
    t = np.stack([-e[:, 1], e[:, 0]], -1)
    return np.einsum("ni,nij,nj->n", e, r, e), np.einsum("ni,nij,nj->n", t, r, t)


@settings(max_examples=200)
@given(radars, st.floats(0.0, 900.0), st.floats(0.0, 60.0), st.floats(20, 300))
def test_variance_bounds_hold_over_the_range_interval(radar, rho_lo, width, alt):
    rho_lo = max(rho_lo, 1e-3)  # exactly overhead there is no bearing to measure along
    rho = np.linspace(rho_lo, rho_lo + width, 41)
    off = np.stack([rho, np.zeros_like(rho)], -1)
    a, b = _radial_tangential(radar, off, -alt)
    a_lo, b_lo = _variance_lower_bounds(radar, np.array(rho_lo**2), np.array((rho_lo + width) ** 2), -alt)
    assert np.all(a >= a_lo * (1 - 1e-9) - 1e-9)
    assert np.all(b >= b_lo * (1 - 1e-9) - 1e-9)


@settings(max_examples=200)
@given(radars, st.floats(-400, 400), st.floats(-400, 400), st.floats(0.0, 40.0), st.floats(20, 300),
       st.integers(0, 2**31))
def test_dominating_information_is_above_every_point_of_the_disc(radar, cx, cy, radius, alt, seed):
    rng = np.random.default_rng(seed)
    m, _ = dominating_information(radar, np.array([cx, cy]), np.array(radius), np.zeros(2), np.array(-alt))
    ang = rng.uniform(0, 2 * np.pi, 60)
    rad = radius * np.sqrt(rng.uniform(0, 1, 60))
    p = np.array([cx, cy]) + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
    r = expected_ground_covariance(np.column_stack([p, np.full(60, alt)]), np.zeros(3), radar)
    r_inv = np.linalg.inv(r)
    gap = np.linalg.eigvalsh(m[None] - r_inv)
    assert gap.min() >= -1e-9 * np.abs(m).max()


WINDOWS = [(1, 4, 3), (1, 12, 2), (2, 8, 2), (3, 15, 1)]


@pytest.fixture(scope="module")
def windows(scenario):
    return [synthetic_window(scenario, n, step, LoopOptions(horizon_steps=h)) for n, step, h in WINDOWS]


@pytest.mark.slow
@settings(max_examples=60)
@given(st.integers(0, len(WINDOWS) - 1), st.floats(1e-4, 1.0), st.integers(0, 2**31))
def test_box_bound_is_below_every_plan_in_the_box_and_discs_hold_the_positions(windows, which, frac, seed):
    w = windows[which]
    rng = np.random.default_rng(seed)
    lo, hi = w.control_bounds()
    width = (hi - lo) * frac * rng.uniform(0.2, 1.0, lo.shape)
    b_lo = lo + (hi - lo - width) * rng.uniform(0, 1, lo.shape)
    b_hi = b_lo + width
    ctx = BoxContext.of(w)
    lb, infeasible = box_lower_bounds(ctx, b_lo[None], b_hi[None])
    plans = rng.uniform(b_lo, b_hi, (200, *lo.shape))
    plans[:2] = b_lo, b_hi  # the corners too
    ev = evaluate(w, plans)
    assert np.all(ev.objective >= lb[0] * (1 - 1e-9))
    if infeasible[0]:
        assert not ev.feasible.any()
    centres, radii = position_discs(ctx, b_lo[None], b_hi[None])
    x0 = np.array([u.xy_m for u in w.uavs])
    th0 = np.array([u.heading_rad for u in w.uavs])
    xy, _ = rollout_arrays(x0, th0, plans[..., 0], plans[..., 1], w.dt_s)
    assert np.all(np.linalg.norm(xy[:, :, 1:] - centres, axis=-1) <= radii)


def test_box_bound_becomes_the_objective_as_the_box_shrinks(windows):
    w = windows[0]
    lo, hi = w.control_bounds()
    x = (lo + hi) / 2 + 0.1 * (hi - lo)
    f = evaluate(w, x).objective[0]
    errs = []
    for width in (1e-1, 1e-2, 1e-3, 1e-4):
        half = width * (hi - lo)
        lb, _ = box_lower_bounds(BoxContext.of(w), (x - half)[None], (x + half)[None])
        errs.append((f - lb[0]) / f)
    assert all(e >= -1e-9 for e in errs)
    assert errs[-1] < 1e-3 and all(b < a for a, b in itertools.pairwise(errs))


def _grid_minimum(w, n: int = 401) -> float:
    lo, hi = w.control_bounds()
    s, d = np.meshgrid(np.linspace(lo[0, 0, 0], hi[0, 0, 0], n), np.linspace(lo[0, 0, 1], hi[0, 0, 1], n))
    ev = evaluate(w, np.stack([s.ravel(), d.ravel()], -1).reshape(-1, 1, 1, 2))
    return float(np.where(ev.feasible, ev.objective, np.inf).min())


def test_known_optimum_by_enumeration_is_certified(tiny):
    """H = 1, one target: the optimum by exhaustive enumeration of a 401 x 401 control grid is
    bracketed by the certificate — bound <= grid optimum, incumbent <= grid optimum, gap <= 1e-4."""
    grid = _grid_minimum(tiny)
    heur = NelderMeadPlanner(starts=4, max_evaluations=400).plan(tiny, np.random.default_rng(0))
    res, trace = branch_and_bound(tiny, SAFETY_CAP_S, 1e-4, warm_start=heur.controls, max_nodes=5000)
    assert res.termination in ("gap limit", "optimal") and res.bound_certified  # ~500 boxes suffice
    assert res.nodes < 5000
    assert res.bound <= grid + 1e-12
    assert res.objective <= grid * (1 + 1e-9) and res.objective <= heur.objective
    assert (res.objective - res.bound) / res.objective <= 1e-4
    assert evaluate(tiny, res.controls).feasible[0]
    assert trace.rows[-1][2] == pytest.approx(res.bound)


def test_default_window_h3_is_certified_within_one_percent(scenario):
    """The issue's aim on the default scenario's kind of window (here a synthetic one, H = 3)."""
    w = synthetic_window(scenario, 1, 5, LoopOptions(horizon_steps=3))
    heur = NelderMeadPlanner().plan(w, np.random.default_rng(0))
    res, _ = branch_and_bound(w, SAFETY_CAP_S, 1e-2, warm_start=heur.controls, max_nodes=2000)
    assert res.termination == "gap limit"  # within 2,000 boxes (it needs none beyond the root today)
    assert res.bound <= res.objective <= heur.objective
    assert (heur.objective - res.bound) / heur.objective <= 0.02  # heuristic within 2 %, certified


def test_time_limit_returns_what_it_had(scenario, monkeypatch):
    """A clock that advances 0.1 s per reading (not the machine's): the search stops at the first
    check past the limit, after a few batches, with the bound and incumbent it had then — the
    same as a node-limited run over the same boxes."""
    import minlp_track.exact.branch_bound as bb

    w = synthetic_window(scenario, 2, 8, LoopOptions(horizon_steps=3))
    heur = NelderMeadPlanner(starts=4, max_evaluations=400).plan(w, np.random.default_rng(0))
    assert heur.feasible
    ticks = itertools.count()
    monkeypatch.setattr(bb, "time", SimpleNamespace(perf_counter=lambda: 0.1 * next(ticks)))
    res, trace = bb.branch_and_bound(w, 0.45, 0.0, warm_start=heur.controls)
    assert res.termination == "time limit" and res.bound_certified
    assert res.wall_s >= 0.45 and 0 < res.nodes <= 1 + 2 + 4 + 8  # four batches of <= 1, 2, 4, 8 boxes
    assert res.bound <= res.objective <= heur.objective * (1 + 1e-12)
    assert trace.rows[-1][2] == pytest.approx(res.bound)
    monkeypatch.undo()
    again, _ = branch_and_bound(w, SAFETY_CAP_S, 0.0, warm_start=heur.controls, max_nodes=res.nodes)
    assert again.termination == "node limit" and again.nodes == res.nodes
    assert (again.bound, again.objective) == (res.bound, res.objective)


def test_a_memory_limit_says_so(scenario):
    """(The node limit, for every method: tests/methods/test_conformance.py.)"""
    w = synthetic_window(scenario, 1, 5, LoopOptions(horizon_steps=3))
    res, _ = branch_and_bound(w, SAFETY_CAP_S, 0.0, max_open=500)
    assert res.termination == "memory limit" and res.bound <= res.objective


def test_interrupt_keeps_a_valid_bound(tiny, monkeypatch):
    """Ctrl-C in the middle of a batch (boxes off the heap, children not yet in) loses nothing."""
    import minlp_track.exact.branch_bound as bb

    real = bb.box_lower_bounds
    calls = {"n": 0}

    def flaky(ctx, lo, hi, *rest):
        calls["n"] += 1
        if calls["n"] == 4:
            raise KeyboardInterrupt
        return real(ctx, lo, hi, *rest)

    monkeypatch.setattr(bb, "box_lower_bounds", flaky)
    res, _ = bb.branch_and_bound(tiny, SAFETY_CAP_S, 0.0, batch=1, max_nodes=10_000)  # stops at call 4
    assert res.termination == "interrupted"
    assert res.bound <= _grid_minimum(tiny) + 1e-12


@pytest.mark.parametrize("loiter", [True, False])
def test_boxes_discarded_near_walls_hold_no_feasible_plan(scenario, loiter):
    """The pruning rules (samples in buildings, in the arc check's grown buildings, terminal loiter
    circles blocked) against the evaluator, on small boxes around plans that hit walls."""
    w = synthetic_window(scenario, 1, 30, LoopOptions(horizon_steps=3))
    w = replace(w, uavs=(replace(w.uavs[0], xy_m=(600.0, 100.0), heading_rad=0.3),),  # by B4
                terminal_loiter=loiter)
    rng = np.random.default_rng(7)
    lo, hi = w.control_bounds()
    centres = rng.uniform(lo, hi, (4000, *lo.shape))
    half = (hi - lo) * rng.uniform(0.001, 0.03, (4000, 1, 1, 1))
    b_lo, b_hi = np.maximum(lo, centres - half), np.minimum(hi, centres + half)
    _, infeasible = box_lower_bounds(BoxContext.of(w), b_lo, b_hi)
    flagged = np.flatnonzero(infeasible)
    assert len(flagged) > 50
    for i in flagged[:150]:
        plans = rng.uniform(b_lo[i], b_hi[i], (40, *lo.shape))
        plans[:2] = b_lo[i], b_hi[i]
        assert not evaluate(w, plans).feasible.any()
    assert evaluate(w, centres[~infeasible]).feasible.any()


def test_cold_start_finds_a_plan_and_the_bound_passes_the_stuck_value():
    """Issue 12, bug 1. Without a warm start, in a window whose feasible plans are a sliver (the
    UAV near the area's edge, heading out), both children of early splits were infeasible before
    any plan was known: the pseudo-costs became ∞, then NaN, the search split controls of zero
    width, found no plan in 20,000 boxes and stopped its bound at 7.17e-05 below feasible plans
    of 9.16e-05. Now the bound moves past that and the local search finds the sliver."""
    w = load_window(DATA / "cold_start_window.json")
    res, _ = branch_and_bound(w, SAFETY_CAP_S, gap_tol=0.0, max_nodes=20_000)
    best = _grid_minimum(w)  # 9.1577e-05, grid of 401 x 401
    assert res.objective is not None and res.objective <= best * (1 + 1e-3)
    assert 9.1e-05 < res.bound <= best + 1e-15


def test_an_infinite_split_gain_is_not_a_pseudo_cost():
    """Both children infeasible with no incumbent: the gain is ∞ and is not recorded; a finite
    gain is (the kernel that settles children, called directly)."""
    from minlp_track.kernels import box as kbox

    weights = np.ones(4)
    for infeasible, incumbent, recorded in (((True, True), np.inf, 0.0), ((False, True), np.inf, 1.0),
                                            ((True, True), 2.0, 1.0)):
        gains, counts = np.zeros(4), np.zeros(4)
        store_lo, store_hi = np.zeros((8, 4)), np.ones((8, 4))
        keys, rows = np.empty(8), np.empty(8, dtype=np.int64)
        c_lo, c_hi = np.zeros((2, 4)), np.ones((2, 4))
        kbox.settle_children(np.array([1.5, 1.5]), np.array(infeasible), c_lo, c_hi,
                             np.array([0], dtype=np.int64), np.array([1.0]), np.array([2], dtype=np.int64),
                             incumbent, weights, gains, counts, store_lo, store_hi, 1, keys, rows, 0,
                             np.zeros((2, 4)), np.zeros((8, 4)))
        assert np.all(np.isfinite(gains)) and counts[2] == recorded


def test_a_uav_starting_inside_a_grown_building_keeps_its_feasible_plans():
    """Issue 12, bug 2. Arc margin 10 m, no terminal loiter, the UAV 5 m from a wall (inside the
    building grown by the margin) flying along it towards a target ahead: the screen discarded
    every box whose discs lay inside the grown building, and certified "optimal" 6 % above a
    feasible plan. A UAV that starts inside a grown building crosses no face of it by staying."""
    sc = load_scenario(ROOT / "models" / "scenarios" / "one_building.toml")
    w = synthetic_window(sc, 1, 3, LoopOptions(horizon_steps=1))
    w = replace(w, target_names=w.target_names[:1], track_mean=np.array([[140.0, 146.0, -5.0, 0.0]]),
                track_cov=w.track_cov[:1])
    uav = replace(w.uavs[0], xy_m=(200.0, 145.0), heading_rad=np.pi)  # wall y = 150, grown to 140
    w = replace(w, uavs=(uav,), arc_margin_m=10.0, terminal_loiter=False, area_m=None)
    best = _grid_minimum(w)
    res, _ = branch_and_bound(w, SAFETY_CAP_S, gap_tol=0.0, max_nodes=3000)
    assert res.bound <= best * (1 + 1e-12)
    assert res.objective <= best * (1 + 1e-3)
    # the plan along the wall stays inside the grown building and is feasible
    ahead = np.array([[[uav.speed_max_mps, 0.0]]])
    assert evaluate(w, ahead).feasible[0]
    assert not box_lower_bounds(BoxContext.of(w), ahead[None] - 1e-3, ahead[None] + 1e-3)[1][0]


@pytest.mark.slow
@pytest.mark.parametrize("seed, step, horizon", [(101, 12, 1), (202, 25, 1), (303, 8, 2), (404, 18, 2)])
def test_node_limited_bounds_on_new_seeds_never_exceed_a_dense_grid(scenario, seed, step, horizon):
    """Issue 12: windows of random-start runs from seeds no other test uses, the branch and bound
    (tangent bound, local search, smear branching) node-limited and cold-started, against the best
    feasible plan of a dense grid over every control (401² for 2 controls, 21⁴ for 4): the bound
    is never above it, and the incumbent is a feasible plan (so never below the bound)."""
    w = window_at(scenario, 1, step, seed, options=LoopOptions(horizon_steps=horizon), random_starts=True)
    lo, hi = w.control_bounds()
    n = 401 if horizon == 1 else 21
    axes = [np.linspace(lo.ravel()[q], hi.ravel()[q], n) for q in range(lo.size)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, *lo.shape)
    best = np.inf
    for part in np.array_split(grid, 8):
        ev = evaluate(w, part)
        best = min(best, float(np.where(ev.feasible, ev.objective, np.inf).min()))
    res, _ = branch_and_bound(w, SAFETY_CAP_S, gap_tol=0.0, max_nodes=4000)
    assert res.bound_certified and np.isfinite(best)  # the grid holds feasible plans: a real check
    assert res.bound <= best * (1 + 1e-12)
    assert res.objective is not None and res.bound <= res.objective * (1 + 1e-12)
    assert evaluate(w, res.controls[None]).feasible[0]
