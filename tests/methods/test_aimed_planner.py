"""The aimed planner (starts aimed at the targets, steady turns, per-UAV polish) and the
evaluation budget both planners must honour."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from minlp_track.loop.planners import make_planner
from minlp_track.planning.aimed import AimedPlanner, pursuit_plans, steady_turn_plans
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import load_window
from minlp_track.world.dynamics import rollout_arrays

DATA = Path(__file__).resolve().parents[1] / "data"


@settings(max_examples=12, deadline=None)
@given(budget=st.integers(1, 400), n_uavs=st.integers(1, 3), aimed=st.booleans(),
       seed=st.integers(0, 9))
def test_no_planner_spends_more_than_its_evaluation_budget(scenario, make_window, budget, n_uavs, aimed,
                                                          seed):
    """The lock-step Nelder-Mead once overshot its budget by up to one round (1,206 of 1,200)."""
    w = make_window(scenario, n_uavs, horizon=3)
    planner = (AimedPlanner if aimed else NelderMeadPlanner)(starts=4, max_evaluations=budget)
    res = planner.plan(w, np.random.default_rng(seed))
    assert 1 <= res.evaluations <= budget


def test_the_heuristic_stops_exactly_at_its_budget_in_a_window_it_does_not_converge_in():
    w = load_window(DATA / "steady_turn_window.json")
    res = NelderMeadPlanner(max_evaluations=1200).plan(w, np.random.default_rng(0))
    assert res.evaluations == 1200


def test_pursuit_points_each_uav_at_its_target_within_the_turn_limit(scenario, make_window):
    w = make_window(scenario, 2, horizon=3)
    lo, hi = w.control_bounds()
    base = np.clip(np.zeros_like(lo), lo, hi)
    plans = pursuit_plans(w, base, (1.0, 0.0))
    assert plans.shape == (2 * w.n_targets * 2, 2, 3, 2)
    assert np.all(plans >= lo - 1e-12) and np.all(plans <= hi + 1e-12)
    goal = w.predicted_mean[..., :2]
    for a in range(2):
        for j in range(w.n_targets):
            plan = plans[(a * w.n_targets + j) * 2]  # full speed
            other = 1 - a
            np.testing.assert_array_equal(plan[other], base[other])  # only UAV a is aimed
            np.testing.assert_allclose(plan[a, :, 0], hi[a, :, 0])
            u = w.uavs[a]
            xy, th = rollout_arrays(np.array(u.xy_m), u.heading_rad, plan[a, :, 0], plan[a, :, 1], w.dt_s)
            for k in range(3):  # the turn taken is the one towards the target, or the limit
                d = goal[j, k + 1] - xy[k]
                want = (math.atan2(d[1], d[0]) - th[k] + math.pi) % (2 * math.pi) - math.pi
                assert plan[a, k, 1] == pytest.approx(np.clip(want, lo[a, k, 1], hi[a, k, 1]))
            slow = plans[(a * w.n_targets + j) * 2 + 1]
            np.testing.assert_allclose(slow[a, :, 0], lo[a, :, 0])


def test_aimed_and_steady_starts_keep_pinned_steps(scenario, make_window):
    w = make_window(scenario, 2, horizon=3)
    pinned = replace(w.uavs[1], fixed_controls=((30.0, 0.1),))
    w = replace(w, uavs=(w.uavs[0], pinned))
    lo, hi = w.control_bounds()
    base = (lo + hi) / 2
    for plans in (pursuit_plans(w, base, (1.0,)), steady_turn_plans(w, base)):
        np.testing.assert_array_equal(plans[:, 1, 0], np.broadcast_to([30.0, 0.1], plans[:, 1, 0].shape))
    turns = steady_turn_plans(w, base)
    assert turns.shape == (12, 2, 3, 2)
    np.testing.assert_allclose(turns[0, 0, :, 1], lo[0, :, 1])  # hard right at minimum speed
    np.testing.assert_allclose(turns[0, 0, :, 0], lo[0, :, 0])
    np.testing.assert_allclose(turns[5, 0, :, 1], hi[0, :, 1])  # hard left at maximum speed


def test_aimed_plans_are_reproducible_within_bounds_and_re_checked(scenario, make_window):
    w = make_window(scenario, 2, horizon=3)
    a = AimedPlanner().plan(w, np.random.default_rng(4))
    b = AimedPlanner().plan(w, np.random.default_rng(4))
    np.testing.assert_array_equal(a.controls, b.controls)
    lo, hi = w.control_bounds()
    assert np.all(a.controls >= lo - 1e-12) and np.all(a.controls <= hi + 1e-12)
    ev = evaluate(w, a.controls)
    assert a.objective == ev.objective[0] and a.feasible == bool(ev.feasible[0])


def test_aimed_finds_the_steady_turn_the_heuristic_misses():
    """A 1-UAV H = 5 window of the census's pilot run (seed 0, run 1 of 1 UAV, step 10): keeping the
    second target in sight means turning hard the other way; the heuristic's descents find it from
    one random start in six, the aimed planner's steady-turn start every time."""
    w = load_window(DATA / "steady_turn_window.json")
    best_known = 0.030429  # the best plan any method found (objective of the evaluator)
    aimed = [AimedPlanner().plan(w, np.random.default_rng(s)).objective for s in range(4)]
    heuristic = [NelderMeadPlanner().plan(w, np.random.default_rng(s)).objective for s in range(4)]
    assert max(aimed) <= best_known * 1.02
    assert sum(h > 2 * best_known for h in heuristic) >= 3


def test_planner_names():
    assert isinstance(make_planner("aimed", 5, 300), AimedPlanner)
    assert make_planner("aimed", 5, 300).max_evaluations == 300
    with pytest.raises(ValueError, match="planner = 'x'"):
        make_planner("x")
    with pytest.raises(ValueError, match="polish_share"):
        AimedPlanner(polish_share=1.0)
    with pytest.raises(ValueError, match="max_evaluations"):
        AimedPlanner(max_evaluations=0)
