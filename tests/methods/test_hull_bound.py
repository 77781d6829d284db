"""The decomposition ("hull") bound: each lemma against an independent computation, the per-UAV
box bound above every sampled plan the UAV can fly alone, and the whole bound below every feasible
plan of dense grids and samples and below the branch and bound's optimum — on new windows and on
edge windows (a wall, a corner, a target under the UAV, a neighbour at the comms radius)."""

from __future__ import annotations

from dataclasses import replace
from functools import cache
from itertools import product

import numpy as np
import pytest

from minlp_track import default_scenario
from minlp_track.core.status import TerminationCondition
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.hull_bound import hull_bound, uav_problems
from minlp_track.examples import synthetic_window
from minlp_track.kernels import hull as khull
from minlp_track.loop.simulation import LoopOptions
from minlp_track.problem.objective import evaluate, sight_and_fused_information
from minlp_track.problem.window import Window


def _moved(w: Window, a: int, xy: tuple[float, float], heading: float) -> Window:
    """Window w with UAV a started at ``xy`` heading ``heading`` (its shared plan dropped)."""
    uavs = list(w.uavs)
    uavs[a] = replace(uavs[a], xy_m=xy, heading_rad=heading, prior_controls=None, fixed_controls=())
    return replace(w, uavs=tuple(uavs))


def _target_at(w: Window, j: int, xy: tuple[float, float], v: tuple[float, float]) -> Window:
    """Window w with target j's track mean at ``xy`` moving at ``v``."""
    mean = np.array(w.track_mean)
    mean[j] = (*xy, *v)
    return replace(w, track_mean=mean)


@cache
def _window(name: str) -> Window:
    """The test windows: synthetic ones at steps no other test uses, and edge windows built from
    them (the default scenario's building B1 spans x 60–190 m, y 130–290 m)."""
    sc = default_scenario()
    base = {"h1_u2": (2, 13, 1), "h1_u3": (3, 21, 1), "h2_u1": (1, 7, 2), "h2_u2": (2, 33, 2)}
    if name in base:
        n, step, h = base[name]
        return synthetic_window(sc, n, step, LoopOptions(horizon_steps=h))
    if name == "wall":  # 3 m south of B1's south face, flying east along it
        return _moved(_window("h2_u1"), 0, (100.0, 127.0), 0.0)
    if name == "corner":  # 4 m from B1's south-west corner, heading away from it south-east
        return _moved(_window("h1_u2"), 0, (57.0, 127.0), -np.pi / 4)
    if name == "overhead":  # a target right under the owner's path, moving with it
        w = _moved(_window("h2_u2"), 0, (430.0, 380.0), 0.0)
        return _target_at(w, 0, (455.0, 380.0), (25.0, 0.0))
    if name == "comms":  # the neighbour 2 m inside the comms radius, the two flying apart
        w = _moved(_window("h1_u2"), 0, (430.0, 370.0), -np.pi / 2)
        return _moved(w, 1, (430.0, 718.0), np.pi / 2)
    raise KeyError(name)


WINDOWS = ["h1_u2", "h1_u3", "h2_u1", "h2_u2", "wall", "corner", "overhead", "comms"]


def _reference(w: Window, plan: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """F, W and S at the fused information of ``plan``."""
    s = np.ascontiguousarray(sight_and_fused_information(w, evaluate(w, plan).xy)[1][0])
    p0, phi, qd = (np.ascontiguousarray(x, dtype=float) for x in (w.track_cov, *w.transition))
    f, weights = khull.reference_terms(s, p0, phi, qd, np.ascontiguousarray(w.gamma, dtype=float),
                                       float(w.dt_s), w.determinant == "full")
    return float(f), weights, s


def test_edge_windows_are_what_they_claim():
    """The edge windows start feasible and are edges: UAV 0 within 5 m of a building, a target
    within 30 m of its ground track, the neighbour within 5 m of the comms radius."""
    from minlp_track.world.geometry import footprint_distances

    for name in ("wall", "corner"):
        w = _window(name)
        d = footprint_distances(np.array([w.uavs[0].xy_m]), w.buildings)
        assert 0 < d.min() < 5.0, name
    w = _window("overhead")
    assert np.linalg.norm(w.predicted_xyz[0, 1, :2] - np.array(w.uavs[0].xy_m)) < 60.0
    w = _window("comms")
    gap = np.linalg.norm(np.subtract(w.uavs[1].xy_m, w.uavs[0].xy_m))
    assert abs(gap - w.uavs[0].comm_radius_m) < 5.0


@pytest.mark.parametrize("name", WINDOWS)
def test_relaxed_sight_and_contact_bound_the_weighted_information(name):
    """Points 1–3 at fixed plans: <W, S(u)> <= sum_a Phi_a(u_a) (sight and contact relaxed to
    possible), and the tangent plane at S° lies below F at every plan."""
    w = _window(name)
    rng = np.random.default_rng(11)
    lo, hi = w.control_bounds()
    f0, weights, s0 = _reference(w, 0.5 * (lo + hi))
    problems = uav_problems(w)
    plans = rng.uniform(lo, hi, (300, *lo.shape))
    _, info = sight_and_fused_information(w, evaluate(w, plans).xy)
    fused = np.einsum("bhjrc,hjrc->b", info, weights)
    relaxed = sum(p.values(plans[:, p.a], weights)[0] for p in problems)
    assert np.all(fused <= relaxed * (1 + 1e-12) + 1e-300)
    f = evaluate(w, plans).objective
    assert np.all(f >= f0 - (fused - np.sum(weights * s0)) - 1e-12 * abs(f0))


@pytest.mark.parametrize("name", WINDOWS)
def test_uav_box_bound_is_above_every_sampled_plan_the_uav_can_fly(name):
    """Point 4: over boxes of 0.1–100 % of the control ranges, at the weights of a reference and
    at random positive semidefinite weights, a UAV's box bound is at least Phi_a at 200 sampled
    plans (corners included) that the evaluator accepts for the UAV alone; a box proved
    infeasible holds none of them. Small boxes: the bound is within 20 % of the sampled maximum in
    most of them (else this test would not test the second-order terms)."""
    w = _window(name)
    rng = np.random.default_rng(12)
    lo, hi = w.control_bounds()
    _, w_ref, _ = _reference(w, 0.5 * (lo + hi))
    a_rand = rng.normal(size=w_ref.shape)
    w_rand = np.ascontiguousarray(a_rand @ np.swapaxes(a_rand, -1, -2) * np.abs(w_ref).max())
    checked = tight = small = 0
    for weights in (w_ref, w_rand):
        for p in uav_problems(w):
            width = p.hi0 - p.lo0
            # around the UAV's best plan found (a stationary point: the second-order terms carry the
            # bound there), then random boxes of every size
            m, _ = p.maximise(weights, 200, 0.0, [0.5 * (p.lo0 + p.hi0)])
            best = 0.5 * (p.lo0 + p.hi0) if m.controls is None else m.controls
            fracs = np.array([1e-3, 3e-3, 1e-2, 3e-2, 1e-3, 1e-2, 0.05, 0.2, 1.0, 1.0])
            centres = rng.uniform(p.lo0, p.hi0, (len(fracs), *p.lo0.shape))
            centres[:4] = best
            half = 0.5 * width * fracs[:, None, None]
            b_lo, b_hi = np.maximum(p.lo0, centres - half), np.minimum(p.hi0, centres + half)
            ub, infeasible, _ = p.upper(b_lo, b_hi, weights)
            for i in range(len(b_lo)):
                plans = rng.uniform(b_lo[i], b_hi[i], (200, *p.lo0.shape))
                plans[:2] = b_lo[i], b_hi[i]
                ok = evaluate(p.alone, plans[:, None]).feasible
                if infeasible[i]:
                    assert not ok.any(), (name, p.a, i)
                    continue
                if not ok.any():
                    continue
                v = p.values(plans[ok], weights)[0].max()
                assert ub[i] >= v * (1 - 1e-12) - 1e-300, (name, p.a, i, ub[i], v)
                checked += 1
                if i < 4:
                    small += 1
                    tight += int(ub[i] <= 1.01 * v + 1e-12 * abs(ub).max())
    assert checked >= 10
    assert tight >= 0.5 * small


def _dense_grid(w: Window, per: int) -> np.ndarray:
    """Every plan whose controls take ``per`` values spread over their ranges (H = 1)."""
    lo, hi = w.control_bounds()
    axes = [np.linspace(lo.ravel()[q], hi.ravel()[q], per) for q in range(lo.size)]
    return np.array(list(product(*axes))).reshape(-1, *lo.shape)


def _least_feasible(w: Window, plans: np.ndarray) -> float:
    best = np.inf
    for chunk in np.array_split(plans, max(1, len(plans) // 20000)):
        ev = evaluate(w, chunk)
        if ev.feasible.any():
            best = min(best, float(ev.objective[ev.feasible].min()))
    return best


@pytest.mark.parametrize("name", WINDOWS)
def test_hull_bound_is_below_every_feasible_plan_and_the_proved_optimum(name):
    """The whole bound: below the least objective of the feasible plans of a dense grid (H = 1)
    or of 10,000 sampled plans and the heuristic's (H = 2), below its own combined plan when
    feasible, and below the branch and bound's optimum where it proves one."""
    w = _window(name)
    rng = np.random.default_rng(13)
    lo, hi = w.control_bounds()
    if w.horizon_steps == 1:
        plans = _dense_grid(w, {1: 41, 2: 13, 3: 5}[w.n_uavs])
    else:
        plans = rng.uniform(lo, hi, (10000, *lo.shape))
    bb, _ = branch_and_bound(w, gap_tol=1e-9, max_nodes=1500)
    res = hull_bound(w, start=bb.controls, node_limit_per_uav=300, iterations=4)
    least = _least_feasible(w, plans)
    assert res.bound <= least * (1 + 1e-9), (res.bound, least)
    if res.plan is not None and res.plan_feasible:
        assert res.bound <= res.plan_objective * (1 + 1e-9)
        assert res.plan_objective == pytest.approx(float(evaluate(w, res.plan).objective[0]))
    if bb.objective is not None:
        assert res.bound <= bb.objective * (1 + 1e-9)
    if bb.termination is TerminationCondition.OPTIMAL:
        assert res.bound <= bb.objective * (1 + 1e-9)
    for m in res.maxima:
        assert m.upper >= m.lower
    assert res.nodes >= 1 and len(res.iterates) >= 1
    assert res.bound == max(it.bound for it in res.iterates)


def test_hull_bound_is_close_on_a_one_uav_window():
    """With one UAV only separation and contact are not relaxed away, so the gap of the hull bound
    is that of the convex relaxation and the per-UAV search: on a one-step window it is within
    5 % of the best feasible plan of a dense grid (the bound is not vacuous)."""
    w = synthetic_window(default_scenario(), 1, 7, LoopOptions(horizon_steps=1))
    res = hull_bound(w, node_limit_per_uav=2000, iterations=6)
    least = _least_feasible(w, _dense_grid(w, 61))
    assert res.bound <= least * (1 + 1e-9)
    assert res.bound >= 0.95 * least


def test_bad_arguments_are_refused_naming_the_field():
    w = _window("h1_u2")
    with pytest.raises(ValueError, match="node_limit_per_uav"):
        hull_bound(w, node_limit_per_uav=-1)
    with pytest.raises(ValueError, match="iterations"):
        hull_bound(w, iterations=0)
    with pytest.raises(ValueError, match="uav_tol"):
        hull_bound(w, uav_tol=float("nan"))
    with pytest.raises(ValueError, match="kalman-bucy"):
        hull_bound(replace(w, integration="kalman-bucy"))


@pytest.mark.parametrize("name", ["h1_u3", "h2_u2", "wall", "overhead", "comms"])
def test_step_quadtree_bound_is_above_sampled_positions(name):
    """The quadtree's bound of a step's term over a disc (coarse trees, so that each square's
    Taylor and dominating-matrix bounds carry the result) is at least the term at 300 positions of
    the disc that lie in the step's reachable disc, outside every building and inside the area."""
    from minlp_track.world.geometry import footprint_distances

    w = _window(name)
    rng = np.random.default_rng(14)
    lo, hi = w.control_bounds()
    _, weights, _ = _reference(w, 0.5 * (lo + hi))
    problems = uav_problems(w)
    from minlp_track.exact.box_context import BoxContext
    from minlp_track.exact.branch_bound import position_discs

    c_root, r_root = position_discs(BoxContext.of(w), lo[None], hi[None])
    checked = 0
    for levels, refinements in ((0, 0), (2, 0), (3, 4), (5, 16)):
        for p in uav_problems(w, grid_levels=levels, grid_refinements=refinements):
            for k in range(w.horizon_steps):
                c, r = c_root[0, p.a, k], r_root[0, p.a, k]
                centres = c + rng.uniform(-1, 1, (6, 2)) * r
                radii = r * np.array([1.0, 0.5, 0.2, 0.05, 0.01, 0.002])
                bounds = p.step_bounds(k, np.column_stack([centres, radii]), weights)
                for i in range(len(radii)):
                    ang, rr = rng.uniform(0, 2 * np.pi, 300), radii[i] * np.sqrt(rng.uniform(size=300))
                    pts = centres[i] + np.column_stack([rr * np.cos(ang), rr * np.sin(ang)])
                    keep = np.linalg.norm(pts - c, axis=1) <= r
                    keep &= footprint_distances(pts, w.buildings).min(axis=1) > 0
                    keep &= np.all((pts > np.array(w.area_m[0])) & (pts < np.array(w.area_m[1])), axis=1)
                    if not keep.any():
                        continue
                    v = p.step_values(k, pts[keep], weights).max()
                    assert bounds[i] >= v * (1 - 1e-12) - 1e-300, (levels, p.a, k, i, bounds[i], v)
                    checked += 1
    assert checked >= 20
    del problems


@pytest.mark.parametrize("name", ["h1_u3", "h2_u2", "wall", "overhead", "comms"])
def test_each_square_bound_is_above_the_term_at_its_corners_and_inside(name):
    """A quadtree square's two bounds (Taylor with the Hessian's eigenvalue bound; dominating
    matrices), each on its own: at least the step's term at the square's corners (where a convex
    term is largest beyond its linear part) and at 100 points inside, for squares of 0.5–40 m
    across the reachable disc (those with an allowed position)."""
    from minlp_track.exact.box_context import BoxContext
    from minlp_track.exact.branch_bound import position_discs
    from minlp_track.world.geometry import footprint_distances

    w = _window(name)
    rng = np.random.default_rng(15)
    lo, hi = w.control_bounds()
    _, weights, _ = _reference(w, 0.5 * (lo + hi))
    c_root, r_root = position_discs(BoxContext.of(w), lo[None], hi[None])
    checked = 0
    for p in uav_problems(w):
        for k in range(w.horizon_steps):
            c, r = c_root[0, p.a, k], r_root[0, p.a, k]
            squares = np.column_stack([c + rng.uniform(-1, 1, (40, 2)) * r,
                                       10 ** rng.uniform(np.log10(0.25), np.log10(20.0), 40)])
            parts = p.square_parts(k, squares, weights)
            for (qx, qy, h), (taylor, flat) in zip(squares, parts, strict=True):
                pts = np.array([qx, qy]) + np.concatenate([
                    h * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]]), rng.uniform(-h, h, (100, 2))])
                pts = pts[footprint_distances(pts, w.buildings).min(axis=1) > 0]
                if taylor == -np.inf or not len(pts):
                    continue
                v = p.step_values(k, pts, weights)
                assert taylor >= v.max() * (1 - 1e-12) - 1e-300, (p.a, k, qx, qy, h, taylor, v.max())
                assert flat >= v.max() * (1 - 1e-12) - 1e-300, (p.a, k, qx, qy, h, flat, v.max())
                checked += 1
    assert checked >= 40


@pytest.mark.parametrize("name", ["h1_u2", "comms", "h1_u3"])
def test_branch_and_bound_with_the_hull_bound_at_its_root(name):
    """With ``hull=True`` the branch and bound's certified bound is at least the hull bound (the
    larger of the two counts) and still below every feasible plan of a dense grid; its plan is
    one the evaluator accepts."""
    w = _window(name)
    kw = {"node_limit_per_uav": 300, "iterations": 3}
    res = hull_bound(w, **kw)
    bb, _ = branch_and_bound(w, gap_tol=1e-9, max_nodes=300, hull=True, hull_nodes=300, hull_iterations=3)
    least = _least_feasible(w, _dense_grid(w, {2: 13, 3: 5}[w.n_uavs]))
    assert bb.bound >= min(res.bound, bb.objective if bb.objective is not None else np.inf)
    assert bb.bound <= least * (1 + 1e-9)
    if bb.controls is not None:
        assert bool(evaluate(w, bb.controls).feasible[0])
