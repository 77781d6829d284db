"""The aimed planner polished (``aimed-polish``, :mod:`minlp_track.methods.polish`): the aimed
planner's plan, then Ipopt around it, the evaluator keeping the better plan."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from minlp_track.exact import polish as polish_module
from minlp_track.loop.planners import PLANNER_NAMES, TIMED_PLANNERS, make_planner
from minlp_track.methods import registry
from minlp_track.methods.registry import Capability
from minlp_track.planning.aimed import AimedPlanner
from minlp_track.problem.objective import evaluate

pytest.importorskip("casadi")

#: (UAVs, step, horizon, seed) of the windows of the property: one to three UAVs, early and late steps.
WINDOWS = [(1, 5, 3, 0), (1, 20, 3, 3), (2, 5, 3, 1), (2, 30, 2, 4), (3, 10, 2, 2)]


@pytest.mark.parametrize(("n_uavs", "step", "horizon", "seed"), WINDOWS)
def test_never_worse_than_the_aimed_planner_on_the_same_random_stream(scenario, make_window, n_uavs, step,
                                                                      horizon, seed):
    w = make_window(scenario, n_uavs, step=step, horizon=horizon)
    aimed = AimedPlanner(starts=4, max_evaluations=300).plan(w, np.random.default_rng(seed))
    both = make_planner("aimed-polish", starts=4, evaluations=300, exact_time_limit_s=30.0)
    res = both.plan(w, np.random.default_rng(seed))
    assert res.method == "aimed-polish"
    assert res.extra["heuristic_objective"] == aimed.objective  # the same first plan: the same stream
    assert res.feasible or not aimed.feasible
    assert res.objective <= aimed.objective
    again = evaluate(w, res.controls)  # every number the evaluator's
    assert float(again.objective[0]) == res.objective and bool(again.feasible[0]) == res.feasible


def test_a_polish_that_answers_worse_is_not_taken(scenario, make_window, monkeypatch):
    """The evaluator keeps the better plan whatever the polish answers (the check can fail:
    without it the worse plan below would be returned)."""
    w = make_window(scenario, 1, step=5, horizon=3)
    aimed = AimedPlanner(starts=4, max_evaluations=300).plan(w, np.random.default_rng(0))
    lo, hi = w.control_bounds()
    worse = np.clip(aimed.controls + 0.5 * (hi - lo), lo, hi)
    assert float(evaluate(w, worse).objective[0]) > aimed.objective

    real_polish = polish_module.polish

    def fake(window, plan, *args):
        real = real_polish(window, plan, 1, 1.0, 1)
        return replace(real, controls=worse, objective=float(evaluate(window, worse).objective[0]))

    monkeypatch.setattr(polish_module, "polish", fake)
    res = make_planner("aimed-polish", starts=4, evaluations=300).plan(w, np.random.default_rng(0))
    np.testing.assert_array_equal(res.controls, aimed.controls)
    assert res.objective == aimed.objective and "aimed planner plan kept" in res.message


def test_it_flies_the_loop_by_name(scenario):
    from minlp_track.loop.simulation import LoopOptions, simulate

    assert "aimed-polish" in PLANNER_NAMES and "aimed-polish" in TIMED_PLANNERS
    spec = registry.get("aimed-polish")
    assert spec.has(Capability.FLIES_LOOP | Capability.LOCAL_VALUE | Capability.WARM_START)
    run = simulate(scenario, 2, 3, 0, make_planner("aimed-polish", starts=2, evaluations=150,
                                                   exact_time_limit_s=20.0),
                   LoopOptions(horizon_steps=2), random_starts=True)
    assert np.isfinite(run.plan_objective).all() and run.min_separation_m > 0


def test_its_row_takes_the_aimed_planner_s_settings_and_refuses_others(scenario, make_window):
    spec = registry.get("aimed-polish")
    with pytest.raises(ValueError, match="aimed setting 'iterations': not a parameter of AimedPlanner"):
        spec.checked_settings({"iterations": 3})
    w = make_window(scenario, 1, step=5, horizon=2)
    row = spec.solve(w, settings={"starts": 2, "max_evaluations": 100}, seed=0, time_limit_s=30.0)
    assert row.name == "aimed planner + Ipopt polish (local, CasADi native)" and row.bound is None
    assert not row.bound_certified and float(evaluate(w, row.controls).objective[0]) == row.objective
