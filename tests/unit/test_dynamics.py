"""Dubins UAV steps (3)–(6) and targets on routes."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.integrate
from hypothesis import given
from hypothesis import strategies as st

from minlp_track.world.dynamics import (
    UavState,
    control_violation,
    dubins_step,
    initial_uav_states,
    random_uav_starts,
    rollout,
    target_state,
)
from minlp_track.world.entities import Target
from minlp_track.world.geometry import inside_buildings, points_in_polygon


@given(st.floats(-math.pi, math.pi), st.floats(0, 40), st.floats(-0.6, 0.6), st.floats(0.1, 3))
def test_exact_arc_matches_integrating_3_to_5(theta, speed, dh, dt):
    xy, th = dubins_step(np.array([10.0, -5.0]), theta, speed, dh, dt)
    sol = scipy.integrate.solve_ivp(
        lambda t, y: [speed * math.cos(y[2]), speed * math.sin(y[2]), dh / dt],
        (0, dt), [10.0, -5.0, theta], rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(xy, sol.y[:2, -1], atol=1e-6)
    assert th == pytest.approx(sol.y[2, -1])


@given(st.lists(st.tuples(st.floats(22.352, 37.9984), st.floats(-math.radians(30), math.radians(30))),
                min_size=1, max_size=12))
def test_plans_respect_the_kinematics(controls):
    s = np.array([c[0] for c in controls])
    d = np.array([c[1] for c in controls])
    xy, th = rollout(UavState((0.0, 0.0), 3.0, 30.0), s, d, 1.0)
    steps = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    # the chord of an arc of length S dt turning by d: S dt sinc(d/2), never more than S dt
    np.testing.assert_allclose(steps, s * np.sinc(d / 2 / np.pi), rtol=1e-12)
    assert np.all(steps <= s * 1.0 + 1e-9)
    np.testing.assert_allclose(np.diff(th), d, atol=1e-12)
    assert np.all(np.abs(np.diff(th)) <= math.radians(30) + 1e-12)


def test_heading_is_unwrapped_through_pi():
    _, th = rollout(UavState((0.0, 0.0), math.radians(170), 30.0), [30.0] * 3,
                     [math.radians(20)] * 3, 1.0)
    assert th[-1] == pytest.approx(math.radians(230))  # not wrapped to -130 degrees
    assert np.all(np.diff(th) > 0)


def test_rollout_is_vectorised_over_candidate_plans():
    rng = np.random.default_rng(0)
    s = rng.uniform(22, 38, (7, 5))
    d = rng.uniform(-0.5, 0.5, (7, 5))
    start = UavState((1.0, 2.0), 0.3, 25.0)
    xy, th = rollout(start, s, d, 1.0)
    assert xy.shape == (7, 6, 2) and th.shape == (7, 6)
    for k in range(7):
        xk, tk = rollout(start, s[k], d[k], 1.0)
        np.testing.assert_allclose(xy[k], xk)
        np.testing.assert_allclose(th[k], tk)


def test_control_violation(scenario):
    uav = scenario.uavs[0]
    sv, tv = control_violation(uav, [20.0, 30.0, 40.0], [0.0, math.radians(31), -math.radians(45)], 1.0)
    np.testing.assert_allclose(sv, [uav.speed_min_mps - 20.0, 0.0, 40.0 - uav.speed_max_mps])
    np.testing.assert_allclose(tv, [0.0, math.radians(1), math.radians(15)], atol=1e-12)


def test_target_follows_its_route():
    tgt = Target("T", ((0.0, 0.0), (100.0, 0.0), (100.0, 50.0)), (10.0, 5.0))
    pos, vel = target_state(tgt, np.array([0.0, 5.0, 10.0, 14.0, 20.0, 100.0]))
    np.testing.assert_allclose(pos, [[0, 0], [50, 0], [100, 0], [100, 20], [100, 50], [100, 50]])
    np.testing.assert_allclose(vel, [[10, 0], [10, 0], [0, 5], [0, 5], [0, 0], [0, 0]])


def test_looping_target_is_periodic():
    tgt = Target("T", ((0.0, 0.0), (30.0, 0.0), (30.0, 40.0)), (10.0, 10.0, 10.0), loop=True)
    period = (30 + 40 + 50) / 10.0
    t = np.linspace(0, 30, 301)
    np.testing.assert_allclose(target_state(tgt, t)[0], target_state(tgt, t + period)[0], atol=1e-9)


def test_default_targets_stay_in_the_streets(scenario):
    t = np.arange(0.0, scenario.time.run_steps * scenario.time.dt_s + 1, 0.25)
    for tgt in scenario.targets:
        pos, vel = target_state(tgt, t)
        for b in scenario.buildings:
            assert not points_in_polygon(pos, b.footprint_m).any(), (tgt.name, b.name)
        speed = np.linalg.norm(vel, axis=1)
        assert np.all(speed <= scenario.target_limits.speed_max_mps + 1e-9)


def test_random_starts_are_reproducible_free_and_separated(scenario):
    a = random_uav_starts(scenario, 5, np.random.default_rng(42))
    b = random_uav_starts(scenario, 5, np.random.default_rng(42))
    assert a == b
    assert a != random_uav_starts(scenario, 5, np.random.default_rng(43))
    xyz = np.array([[*s.xy_m, 100.0] for s in a])
    assert not inside_buildings(scenario.buildings, xyz).any()
    d = np.linalg.norm(xyz[:, None, :2] - xyz[None, :, :2], axis=-1)
    assert d[np.triu_indices(5, 1)].min() >= scenario.team.separation_min_m
    for s, u in zip(a, scenario.uavs, strict=True):
        assert u.speed_min_mps <= s.speed_mps <= u.speed_max_mps


def test_fixed_starts_come_from_the_file(scenario):
    starts = initial_uav_states(scenario, 2)
    assert starts[0] == UavState((60.0, 40.0), 0.0, 30.0)
    with pytest.raises(ValueError, match="the scenario defines 5 UAVs"):
        random_uav_starts(scenario, 6, np.random.default_rng(0))


@pytest.mark.slow
def test_loiter_circle_test_agrees_with_flying_the_loiter(scenario):
    """The closed-form circle test against densely sampled loiter flights (hard turn, min speed)."""
    from minlp_track.world.dynamics import arc_displacement, loiter_violation

    rng = np.random.default_rng(5)
    uav = scenario.uavs[0]
    n = 400
    xy = np.column_stack([rng.uniform(0, 900, n), rng.uniform(0, 850, n)])
    th = rng.uniform(-np.pi, np.pi, n)
    per_dir = loiter_violation(scenario.buildings, None, xy, th, uav.altitude_m, uav.speed_min_mps,
                               uav.heading_change_max_rad, scenario.time.dt_s, margin_m=1.0,
                               per_direction=True)
    steps = int(np.ceil(2 * np.pi / uav.heading_change_max_rad))
    frac = np.linspace(0, 1, 2001)
    agree = 0
    for d, sign in enumerate((1.0, -1.0)):
        dh = sign * uav.heading_change_max_rad
        for i in range(n):
            pts = [xy[i] + arc_displacement(th[i], uav.speed_min_mps, dh * steps, scenario.time.dt_s * steps,
                                            frac)]
            path = np.column_stack([pts[0], np.full(len(frac), uav.altitude_m)])
            hit_dense = inside_buildings(scenario.buildings, path, 1.0).any()
            near = inside_buildings(scenario.buildings, path, 1.5).any() != inside_buildings(
                scenario.buildings, path, 0.5).any()
            if near:
                continue  # within half a metre of the margin: sampling resolution
            assert hit_dense == (per_dir[i, d] > 0), (i, d)
            agree += 1
    assert agree > 0.9 * 2 * n
    assert 0.1 < np.mean(per_dir > 0) < 0.9  # both outcomes well represented
