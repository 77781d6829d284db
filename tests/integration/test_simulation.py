"""The closed loop: reproducible, safe, and doing what the algorithm says."""

from __future__ import annotations

import json

import numpy as np
import pytest

from minlp_track.loop.simulation import build_window, check_contact_margin, shift_plan, simulate
from minlp_track.planning.nelder_mead import NelderMeadPlanner

CHEAP = NelderMeadPlanner(starts=3, max_evaluations=150)


@pytest.mark.slow
def test_same_seed_reproduces_a_run_exactly(scenario):
    a = simulate(scenario, 2, 4, seed=11, planner=CHEAP, random_starts=True)
    b = simulate(scenario, 2, 4, seed=11, planner=CHEAP, random_starts=True)
    assert json.dumps(a.to_json_dict()) == json.dumps(b.to_json_dict())
    c = simulate(scenario, 2, 4, seed=12, planner=CHEAP, random_starts=True)
    assert not np.array_equal(a.uav_xy_m, c.uav_xy_m)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(5))
def test_no_uav_enters_a_building_over_seeded_runs(scenario, seed):
    run = simulate(scenario, 3, 10, seed=seed, planner=CHEAP, random_starts=True)
    assert run.building_entries == 0
    assert all(s == "feasible" for row in run.plan_status for s in row)
    assert run.min_separation_m >= scenario.team.separation_min_m


def test_flown_steps_respect_the_kinematics(scenario):
    run = simulate(scenario, 2, 6, seed=3, planner=CHEAP)
    dt = scenario.time.dt_s
    step = np.linalg.norm(np.diff(run.uav_xy_m, axis=1), axis=-1)
    turn = np.abs(np.diff(run.uav_heading_rad, axis=1))
    for u, spec in enumerate(scenario.uavs[:2]):
        assert np.all(step[u] <= spec.speed_max_mps * dt + 1e-9)
        shortest = spec.speed_min_mps * dt * np.sinc(spec.heading_change_max_rad / 2 / np.pi)
        assert np.all(step[u] >= shortest - 1e-9)
        assert np.all(turn[u] <= spec.heading_change_max_rad + 1e-12)


def test_tracks_exist_only_with_information_and_are_dropped_after_three_steps(scenario):
    run = simulate(scenario, 1, 12, seed=0, planner=CHEAP)
    held = ~np.isnan(run.det_uav[0])  # (J, K+1)
    measured = run.measured[0]
    drop = scenario.tracking.drop_after_steps
    for j in range(held.shape[0]):
        for k in range(held.shape[1]):
            recent = measured[j, max(0, k - drop): k + 1].any()
            assert held[j, k] == recent, (j, k)  # one UAV: information is its own measurements


def test_run_json_has_what_the_issue_asks(scenario, tmp_path):
    run = simulate(scenario, 2, 3, seed=0, planner=CHEAP)
    data = json.loads(run.save_json(tmp_path / "r.json").read_text())
    assert data["dt_s"] == scenario.time.dt_s
    assert np.array(data["uav_xy_m"]).shape == (2, 4, 2)
    assert np.array(data["target_xy_m"]).shape == (6, 4, 2)
    assert len(data["min_det_fused_cov"]) == 6 and len(data["min_det_fused_cov"][0]) == 4


def test_window_pins_higher_priority_neighbours_and_warm_starts_from_shared_plans(scenario):
    from minlp_track.loop.simulation import LoopOptions
    from minlp_track.world.dynamics import initial_uav_states

    st = initial_uav_states(scenario, 2)
    plan0 = np.column_stack([np.full(5, 30.0), np.linspace(-0.1, 0.1, 5)])
    plan1 = np.column_stack([np.full(5, 25.0), np.zeros(5)])
    w = build_window(scenario, 3, 1, [1, 0], st, {}, {1: plan1}, {0: plan0}, LoopOptions())
    assert w.uavs[0].name == "U2" and w.uavs[1].name == "U1"
    assert w.uavs[1].fixed_controls == ((30.0, -0.1),)  # U1 already chose this step
    prior = np.array(w.uavs[0].prior_controls)  # own last plan, shifted, one loiter step appended
    np.testing.assert_array_equal(prior[:4], plan1[1:])
    spec = scenario.uavs[1]
    assert prior[4, 0] == spec.speed_min_mps and abs(prior[4, 1]) == spec.heading_change_max_rad
    assert shift_plan(plan1) == tuple(map(tuple, np.vstack([plan1[1:], plan1[-1:]])))
    lo, hi = w.control_bounds()
    assert lo[1, 0, 0] == hi[1, 0, 0] == 30.0


def test_a_feasible_plan_shifted_with_its_loiter_step_is_feasible_again(scenario, make_window):
    """Recursive feasibility: fly the first step of a feasible plan; the shifted plan is feasible."""
    from minlp_track.loop.simulation import LoopOptions
    from minlp_track.problem.objective import evaluate
    from minlp_track.world.dynamics import UavState, dubins_step

    for step in (4, 9, 14):
        w = make_window(scenario, 1, step=step)
        res = NelderMeadPlanner(starts=4, max_evaluations=300).plan(w, np.random.default_rng(step))
        assert res.feasible
        s0 = w.uavs[0]
        xy1, th1 = dubins_step(np.array(s0.xy_m), s0.heading_rad, *res.controls[0, 0], w.dt_s)
        state = UavState((float(xy1[0]), float(xy1[1])), float(th1), float(res.controls[0, 0, 0]))
        shifted = np.array(shift_plan(res.controls[0], scenario, 0, state, scenario.world.extent_m))
        w2 = build_window(scenario, step + 1, 0, [0], [state], {}, {}, {}, LoopOptions())
        ev = evaluate(w2, shifted[None])
        for name in ("(8)-(9) buildings", "arcs between samples", "area of operations",
                     "terminal loiter circle"):
            assert ev.violations[name][0] == 0.0, (step, name)


def test_contact_margin_of_the_default_scenario(scenario):
    assert check_contact_margin(scenario, 5) == []


def test_bad_run_arguments(scenario):
    with pytest.raises(ValueError, match="n_uavs = 9"):
        simulate(scenario, 9, 1, seed=0)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [3685993410, 1284190969])
def test_runs_that_once_flew_into_buildings_now_stay_clear(scenario, seed):
    """Regressions from the first full experiment: a loiter test with round margins beside an arc
    test with mitred ones (1 UAV), and a warm start discarded because one UAV had no shared plan
    (3 UAVs); both flew infeasible plans, the second into a building."""
    n, steps = (1, 55) if seed == 3685993410 else (3, 6)  # the failures began at steps 49 and 0
    run = simulate(scenario, n, steps, seed=seed, random_starts=True)  # the experiment's planner
    assert run.building_entries == 0
    assert all(s == "feasible" for row in run.plan_status for s in row)
