"""The window and its one numeric evaluator: files, an independent recomputation, properties."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track.core.errors import WindowFileError
from minlp_track.estimation.tracking import H_POS, kf_predict, kf_update
from minlp_track.problem.objective import CONSTRAINTS, evaluate, no_information_objective
from minlp_track.problem.window import Window, load_window
from minlp_track.world.entities import Building
from minlp_track.world.geometry import line_of_sight
from minlp_track.world.sensing import expected_ground_covariance


def random_plans(window: Window, n: int, seed: int = 0) -> np.ndarray:
    lo, hi = window.control_bounds()
    return np.random.default_rng(seed).uniform(lo, hi, (n, *lo.shape))


def reference_objective(window: Window, controls: np.ndarray, scenario) -> float:
    """Independent recomputation: step-by-step Dubins, scenario line of sight, and *sequential*
    Kalman updates (one per measuring UAV) instead of the evaluator's fused information form."""
    n_u, n_h = window.n_uavs, window.horizon_steps
    xy = np.array([u.xy_m for u in window.uavs], dtype=float)
    th = np.array([u.heading_rad for u in window.uavs], dtype=float)
    phi, qd = window.transition
    covs = [c.copy() for c in window.track_cov]
    total = 0.0
    for k in range(n_h):
        for u in range(n_u):
            s, d = controls[u, k]
            chord = s * window.dt_s * (math.sin(d / 2) / (d / 2) if d else 1.0)
            xy[u] += chord * np.array([math.cos(th[u] + d / 2), math.sin(th[u] + d / 2)])
            th[u] += d
        for j in range(window.n_targets):
            tgt = window.predicted_xyz[j, k + 1]
            _, p = kf_predict(np.zeros(4), covs[j], phi, qd)
            for u, uav in enumerate(window.uavs):
                pos = np.array([*xy[u], uav.altitude_m])
                if not line_of_sight(scenario, pos, tgt):
                    continue
                if u > 0 and np.linalg.norm(xy[u] - xy[0]) > window.uavs[0].comm_radius_m:
                    continue
                _, p = kf_update(np.zeros(4), p, np.zeros(2), expected_ground_covariance(pos, tgt, uav.radar))
            covs[j] = p
            total += window.dt_s * window.gamma[j, k] * np.linalg.det(H_POS @ p @ H_POS.T)
    return total


@pytest.mark.parametrize("n_uavs", [1, 3])
def test_evaluator_matches_an_independent_recomputation(scenario, n_uavs, make_window):
    w = make_window(scenario, n_uavs, step=8)
    plans = random_plans(w, 12, seed=n_uavs)
    ev = evaluate(w, plans)
    for b in range(len(plans)):
        assert ev.objective[b] == pytest.approx(reference_objective(w, plans[b], scenario), rel=1e-9)
    assert ev.psi.any() and not ev.psi.all()  # line of sight matters in these windows


def test_batch_equals_one_at_a_time(scenario, make_window):
    w = make_window(scenario, 2)
    plans = random_plans(w, 5)
    ev = evaluate(w, plans)
    for b in range(5):
        one = evaluate(w, plans[b])
        assert one.objective[0] == pytest.approx(ev.objective[b], rel=1e-12)
        for name in CONSTRAINTS:
            assert one.violations[name][0] == pytest.approx(ev.violations[name][b], abs=1e-12)


@settings(max_examples=40)
@given(st.integers(0, 10_000))
def test_covariances_stay_symmetric_positive_definite_and_below_the_no_information_bound(make_window, seed):
    from minlp_track import default_scenario

    sc = default_scenario()
    w = make_window(sc, 2, step=3)
    ev = evaluate(w, random_plans(w, 8, seed))
    np.testing.assert_allclose(ev.cov, np.swapaxes(ev.cov, -1, -2), atol=1e-9)
    assert np.linalg.eigvalsh(ev.cov).min() > 0
    assert np.all(ev.objective <= no_information_objective(w) * (1 + 1e-12))


def test_violations_name_the_broken_constraint(scenario, make_window):
    w = make_window(scenario, 2)
    lo, hi = w.control_bounds()
    ok = np.clip(random_plans(w, 1)[0], lo, hi)
    too_fast = ok.copy()
    too_fast[0, 2, 0] = hi[0, 2, 0] + 3.0
    too_sharp = ok.copy()
    too_sharp[1, 0, 1] = hi[1, 0, 1] + 0.1
    ev = evaluate(w, np.stack([too_fast, too_sharp]))
    assert ev.violations["(6) speed"][0] == pytest.approx(3.0)
    assert ev.violations["(5) heading change"][1] == pytest.approx(0.1)
    assert not ev.feasible.any()


def test_building_separation_and_arc_violations(make_window):
    from minlp_track import default_scenario

    sc = default_scenario()
    w = make_window(sc, 1)
    # from (100, 40) heading north, B1 (x 60..190, y 130..290) is 90 m ahead: flying straight at
    # 30 m/s for 5 s ends at (100, 190), inside B1
    w = replace(w, uavs=(replace(w.uavs[0], xy_m=(100.0, 40.0), heading_rad=math.pi / 2),))
    straight = np.zeros((1, 5, 2))
    straight[..., 0] = 30.0
    ev = evaluate(w, straight)
    assert ev.violations["(8)-(9) buildings"][0] > 0
    # two UAVs driven to the same point
    box = (Building("B", ((1000.0, 1000.0), (1010.0, 1000.0), (1010.0, 1010.0), (1000.0, 1010.0)), 50.0),)
    w2 = make_window(sc, 2)
    x0, y0 = w2.uavs[0].xy_m
    uavs = (w2.uavs[0], replace(w2.uavs[1], xy_m=(x0 + 1.0, y0 + 1.0), heading_rad=w2.uavs[0].heading_rad))
    w2 = replace(w2, uavs=uavs, buildings=box)
    ev2 = evaluate(w2, np.repeat(straight, 2, axis=0)[None].reshape(1, 2, 5, 2))
    assert ev2.violations["(7) separation"][0] == pytest.approx(w2.separation_min_m - math.sqrt(2))


def test_arc_cutting_a_corner_between_samples_is_caught(scenario, make_window):
    # a square building; a UAV whose samples stay outside but whose arc clips the corner
    box = (Building("B", ((0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0)), 150.0),)
    w = make_window(scenario, 1)
    uav = replace(w.uavs[0], xy_m=(88.0, 104.0),
                                heading_rad=math.radians(-30))
    w = replace(w, uavs=(uav,), buildings=box, area_m=None)
    plan = np.zeros((1, 5, 2))
    plan[..., 0] = 30.0
    plan[0, 0, 1] = math.radians(-30)  # (88, 104) -> about (109, 83): the chord crosses the corner
    ev = evaluate(w, plan)
    xy = ev.xy[0, 0]
    assert np.all((xy[:, 0] > 100) | (xy[:, 1] > 100))  # every sample is outside the building
    assert ev.violations["(8)-(9) buildings"][0] == 0.0
    assert ev.violations["arcs between samples"][0] >= 1


def test_window_round_trips_through_json(tmp_path: Path, scenario, make_window):
    w = make_window(scenario, 3, step=7)
    path = w.save(tmp_path / "w.json")
    back = load_window(path)
    assert back.to_dict() == w.to_dict()
    plans = random_plans(w, 4)
    np.testing.assert_array_equal(evaluate(back, plans).objective, evaluate(w, plans).objective)


def test_bad_window_files_name_the_problem(tmp_path: Path, scenario, make_window):
    with pytest.raises(WindowFileError, match="cannot be read"):
        load_window(tmp_path / "none.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(WindowFileError, match="not valid JSON"):
        load_window(bad)
    bad.write_text('{"format": "other"}')
    with pytest.raises(WindowFileError, match="format"):
        load_window(bad)
    d = make_window(scenario).to_dict()
    del d["dt_s"]
    import json

    bad.write_text(json.dumps(d))
    with pytest.raises(WindowFileError, match="dt_s = None: is required but missing"):
        load_window(bad)


def test_controls_of_the_wrong_shape_are_refused(scenario, make_window):
    w = make_window(scenario, 2)
    with pytest.raises(ValueError, match=r"expected \(2, 5, 2\)"):
        evaluate(w, np.zeros((1, 5, 2)))


def test_objective_values_is_the_evaluators_objective(scenario):
    from minlp_track.examples import synthetic_window
    from minlp_track.problem.objective import objective_values

    w = synthetic_window(scenario, 2, 6)
    lo, hi = w.control_bounds()
    plans = np.random.default_rng(1).uniform(lo, hi, (50, *lo.shape))
    assert np.array_equal(objective_values(w, plans), evaluate(w, plans).objective)


def test_compiled_propagation_equals_batched_matrix_products(scenario):
    """The compiled Kalman recursion against the Woodbury form with numpy's batched 4×4 products
    and linear solves (the numpy implementation it replaced), singular information included."""
    from minlp_track.examples import synthetic_window
    from minlp_track.problem.objective import propagate

    w = synthetic_window(scenario, 1, 7)
    r = np.random.default_rng(2).uniform(-1, 1, (64, w.horizon_steps, w.n_targets, 2, 2))
    info = r @ np.swapaxes(r, -1, -2) * np.logspace(-4, 2, 64)[:, None, None, None, None]
    info[::4] = 0.0  # nothing measured
    info[1::4, :, :, 1] = info[1::4, :, :, :, 1] = 0.0  # singular information
    phi, qd = w.transition
    p = np.broadcast_to(w.track_cov, (64, *w.track_cov.shape)).copy()
    ref = np.empty((64, w.horizon_steps, w.n_targets, 4, 4))
    for k in range(w.horizon_steps):
        _, p = kf_predict(np.zeros(4), p, phi, qd)
        s = info[:, k]
        m = np.eye(2) + s @ p[..., :2, :2]
        gain = p[..., :, :2] @ np.linalg.solve(m, s)
        p = p - gain @ p[..., :2, :]
        p = 0.5 * (p + np.swapaxes(p, -1, -2))
        ref[:, k] = p
    fast = propagate(w, info)
    assert np.allclose(fast, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
    assert np.array_equal(fast, np.swapaxes(fast, -1, -2))
