"""The multi-start Nelder–Mead planner: known optima, warm starts, feasibility, reproducibility."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import Window
from minlp_track.world.dynamics import rollout_arrays


def _one_target_window(make_window, scenario, horizon: int = 1) -> Window:
    w = make_window(scenario, 1, horizon=horizon)
    open_sky = replace(w, buildings=(), area_m=None,
                         target_names=w.target_names[:1], track_mean=w.track_mean[:1],
                         track_cov=w.track_cov[:1])
    return open_sky


def test_finds_the_known_optimum_of_a_one_step_window(scenario, make_window):
    """H = 1, one target, open sky: the optimum by exhaustive search over a fine control grid."""
    w = _one_target_window(make_window, scenario)
    lo, hi = w.control_bounds()
    s, d = np.meshgrid(np.linspace(lo[0, 0, 0], hi[0, 0, 0], 301), np.linspace(lo[0, 0, 1], hi[0, 0, 1], 301))
    grid = np.stack([s.ravel(), d.ravel()], axis=-1)[:, None, None, :]
    best_grid = evaluate(w, grid).objective.min()
    res = NelderMeadPlanner(starts=4, max_evaluations=400).plan(w, np.random.default_rng(0))
    assert res.feasible
    assert res.objective <= best_grid * (1 + 1e-6)
    assert res.objective >= best_grid * (1 - 1e-3)  # the grid is fine: nothing much better exists


def test_plans_respect_the_kinematics_and_are_re_checked(scenario, make_window):
    w = make_window(scenario, 2)
    res = NelderMeadPlanner(starts=3, max_evaluations=300).plan(w, np.random.default_rng(1))
    lo, hi = w.control_bounds()
    assert np.all(res.controls >= lo - 1e-12) and np.all(res.controls <= hi + 1e-12)
    x0 = np.array([u.xy_m for u in w.uavs])
    th0 = np.array([u.heading_rad for u in w.uavs])
    xy, _ = rollout_arrays(x0, th0, res.controls[..., 0], res.controls[..., 1], w.dt_s)
    np.testing.assert_allclose(res.xy, xy)
    again = evaluate(w, res.controls)
    assert res.objective == again.objective[0]
    assert res.feasible == bool(again.feasible[0])
    assert res.evaluations <= 300 + 3 * (w.n_controls + 1)


def test_same_seed_same_plan(scenario, make_window):
    w = make_window(scenario, 2)
    p = NelderMeadPlanner(starts=3, max_evaluations=200)
    a = p.plan(w, np.random.default_rng(5))
    b = p.plan(w, np.random.default_rng(5))
    np.testing.assert_array_equal(a.controls, b.controls)
    c = p.plan(w, np.random.default_rng(6))
    assert not np.array_equal(a.controls, c.controls)


def test_matches_the_best_of_as_many_random_plans(scenario, make_window):
    """On a one-UAV window pure random search at the same budget is a strong competitor (it came
    within 0.01 % of the planner here, once slightly ahead); the planner must be within 0.1 %."""
    w = make_window(scenario, 1, step=12)
    large = NelderMeadPlanner(starts=8, max_evaluations=1500).plan(w, np.random.default_rng(0))
    lo, hi = w.control_bounds()
    ev = evaluate(w, np.random.default_rng(1).uniform(lo, hi, (1500, *lo.shape)))
    best_random = ev.objective[ev.feasible].min()
    assert large.objective <= best_random * (1 + 1e-3)


def test_a_window_without_targets_is_planned_feasibly(scenario, make_window):
    w = make_window(scenario, 1)
    empty = replace(w, target_names=(), track_mean=np.zeros((0, 4)),
                      track_cov=np.zeros((0, 4, 4)))
    res = NelderMeadPlanner(starts=2, max_evaluations=100).plan(empty, np.random.default_rng(0))
    assert res.feasible and res.objective == 0.0


def test_bad_planner_settings_are_refused():
    with pytest.raises(ValueError, match="starts = 0"):
        NelderMeadPlanner(starts=0)
    with pytest.raises(ValueError, match="max_evaluations"):
        NelderMeadPlanner(max_evaluations=0)
    assert math.isfinite(NelderMeadPlanner().initial_step)


def test_compiled_penalty_equals_the_evaluators_verdict(scenario):
    """The compiled penalised objective against its definition on the evaluator's output:
    objective where feasible, cap (1 + weighted violations) elsewhere."""
    from minlp_track.examples import synthetic_window
    from minlp_track.kernels.search import FEASIBILITY_TOL as KERNEL_TOL
    from minlp_track.planning.base import ControlEncoding
    from minlp_track.planning.nelder_mead import SAFETY_WEIGHT, SearchObjective
    from minlp_track.problem.objective import FEASIBILITY_TOL, evaluate

    assert KERNEL_TOL == FEASIBILITY_TOL
    w = synthetic_window(scenario, 3, 8)
    enc = ControlEncoding(w)
    z = np.random.default_rng(5).uniform(-3, 3, (200, enc.n))
    fun = SearchObjective(w, enc)
    got = fun(z)
    ev = evaluate(w, enc.decode(z))
    weighted = sum(v * SAFETY_WEIGHT.get(name, 1.0) for name, v in ev.violations.items())
    want = np.where(ev.feasible, ev.objective, fun.cap * (1.0 + weighted))
    assert ev.feasible.any() and (~ev.feasible).any()  # both branches are exercised
    np.testing.assert_allclose(got, want, rtol=1e-12)
    assert fun.evaluations == 200 and fun.best_f == got.min()
