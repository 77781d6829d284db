"""The native CasADi transcription (``casadi.Opti``) against the evaluator, and the polish planner:
Ipopt on the smooth piece around the heuristic's plan, re-checked by the evaluator."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from minlp_track import default_scenario
from minlp_track.cli import main
from minlp_track.exact.polish import PolishPlanner
from minlp_track.exact.solvers import casadi_native as cn
from minlp_track.examples import synthetic_window
from minlp_track.loop.planners import make_planner
from minlp_track.loop.simulation import LoopOptions, window_at
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate


@pytest.fixture(scope="module")
def window():
    return synthetic_window(default_scenario(), 2, 5, LoopOptions(horizon_steps=3))


def _plans(w, count, seed=0):
    lo, hi = w.control_bounds()
    return lo + (hi - lo) * np.random.default_rng(seed).random((count, *lo.shape))


@pytest.mark.parametrize(("rule", "n", "rel"), [("discrete", 4, 1e-12), ("kalman-bucy", 1, 1e-5),
                                                ("kalman-bucy", 4, 1e-7)])
def test_native_objective_equals_the_evaluator_at_fixed_controls(window, rule, n, rel):
    """At a plan, with the plan's own sight pattern, the native model's objective is the
    evaluator's: exactly for the discrete rule (the same arithmetic), to the collocation
    integrator's error for the continuous one (Radau, 3 points on 4 elements per sub-interval)."""
    w = replace(window, integration=rule, integration_subintervals=n)
    for plan in _plans(w, 3, seed=7):
        f = cn.objective_function(w, cn._sample_sight(w, plan))
        exact = float(evaluate(w, plan).objective[0])
        assert float(f(plan.reshape(-1))) == pytest.approx(exact, rel=rel)


def test_collocation_integrator_converges_to_the_exact_flow(window):
    """More elements per sub-interval: the native continuous rule approaches the evaluator's."""
    import casadi as ca

    w = replace(window, integration="kalman-bucy", integration_subintervals=1)
    plan = _plans(w, 1, seed=3)[0]
    psi = cn._sample_sight(w, plan)
    j = int(np.argmax(psi.sum(axis=(0, 1))))  # the target measured most (a stiff flow)
    assert psi[:, :, j].any()
    errors = []
    for elements in (2, 4, 8):  # one element per sub-interval: Newton fails on the stiff steps
        flow = cn.riccati_integrator(w, elements=elements)
        c = ca.MX.sym("c", w.n_controls)
        traj = cn.trajectory(w, c)
        info = cn.fused_information(w, traj, psi)
        p = ca.DM(np.asarray(w.track_cov[j], dtype=float))
        for k in range(w.horizon_steps):
            p = cn._full(flow(x0=cn._upper(p), p=ca.vertcat(*[v / w.dt_s for v in info[k][j]]))["xf"])
        val = ca.Function("p", [c], [p[0, 0]])(plan.reshape(-1))
        ref = evaluate(w, plan).cov[0, -1, j, 0, 0]
        errors.append(abs(float(val) / ref - 1))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-6, errors


def test_the_piece_keeps_the_plan_s_measurements(window):
    """At Ipopt's point of the piece every measurement the plan counted still counts (sight,
    range, contact), the evaluator accepts the point, and its objective is at most the piece's
    (a measurement the pattern leaves out only adds information)."""
    import casadi as ca

    plan = NelderMeadPlanner(max_evaluations=300).plan(window, np.random.default_rng(0)).controls
    nlp, loose = cn.piece(window, plan)
    assert loose == 0
    solver, inputs = nlp.solver({"print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes",
                                 "ipopt.max_iter": 100})
    sol = solver(**inputs)
    point = np.asarray(sol["x"]).ravel()[:window.n_controls].reshape(plan.shape)
    lo, hi = window.control_bounds()
    point = np.clip(point, lo, hi)
    before, after = cn._sample_sight(window, plan), cn._sample_sight(window, point)
    assert before.any() and np.all(after[before])
    assert bool(evaluate(window, point).feasible[0])
    piece_value = float(ca.Function("f", [ca.vertcat(*nlp.x)], [nlp.f])(point.reshape(-1)))
    assert piece_value >= float(evaluate(window, point).objective[0]) * (1 - 1e-9)


def test_polish_improves_the_readme_window():
    """UAV 1's window at step 5 (the README's `gap --horizon 5` window): the polish lowers the
    heuristic's objective (measured 0.100289 -> 0.100022; B&B optimum known 0.0999152)."""
    w = window_at(default_scenario(), 1, 5, 0, options=LoopOptions(horizon_steps=5))
    planner = PolishPlanner(NelderMeadPlanner(), time_limit_s=600.0, rounds=3, max_iterations=200)
    out = planner.plan(w, np.random.default_rng(0))
    assert out.feasible
    assert out.objective < out.extra["heuristic_objective"] * (1 - 1e-3)
    assert out.objective >= 0.0999152 * (1 - 1e-6)  # never below the certified optimum


def test_polish_planner_by_name_and_its_bad_settings():
    assert isinstance(make_planner("polish", exact_time_limit_s=3.0), PolishPlanner)
    with pytest.raises(ValueError, match="rounds = 0"):
        PolishPlanner(rounds=0)
    with pytest.raises(ValueError, match="time_limit_s"):
        PolishPlanner(time_limit_s=0.0)


def test_polish_flies_the_closed_loop(tmp_path):
    out = tmp_path / "run.json"
    assert main(["simulate", "--uavs", "2", "--steps", "1", "--planner", "polish", "--evaluations", "100",
                 "--starts", "2", "--exact-time-limit", "5", "--quiet", "--json", str(out)]) == 0
    assert "PolishPlanner" in json.loads(out.read_text())["settings"]["planner"]


def test_gap_polish_row_is_a_re_checked_local_value(capsys):
    from minlp_track.studies.gap import run_gap

    w = window_at(default_scenario(), 1, 5, 0, options=LoopOptions(horizon_steps=3))
    report = run_gap(w, ("polish", "bnb"), time_limit_s=60.0, node_limit=50)
    row = next(m for m in report.methods if m.name.startswith("heuristic + Ipopt polish"))
    assert row.has_plan and not row.bound_certified and row.bound is None
    assert row.objective == pytest.approx(float(evaluate(w, row.controls).objective[0]), rel=1e-15)
    assert row.objective <= report.heuristic.objective
    assert main(["gap", "--horizon", "1", "--polish", "--node-limit", "20"]) == 0
    assert "heuristic + Ipopt polish" in capsys.readouterr().out
