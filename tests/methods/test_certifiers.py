"""Three certifiers, one answer: SCIP, MAiNGO and the branch and bound (and Gurobi where the window
fits its pip licence) certify bounds that no method's feasible plan beats, and where they prove
an optimum, the optima agree to the gap tolerance.

Node limits decide every outcome here; the time limits are safety caps a working machine does not
reach."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from minlp_track import load_scenario
from minlp_track.cli import main
from minlp_track.core.status import TerminationCondition
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.exact.formulations.pyomo_literal import FormulationOptions, assign_solution, build_model
from minlp_track.exact.results import bound_contradicts
from minlp_track.exact.solvers.options import read_scip_settings
from minlp_track.examples import hidden_window, synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate
from minlp_track.studies.gap import run_gap

maingo = pytest.importorskip("minlp_track.exact.solvers.maingo")
pytest.importorskip("maingopy")

ROOT = Path(__file__).resolve().parents[2]
SAFETY_CAP_S = 600.0
GAP_TOL = 1e-4  # MAiNGO's epsilonR and the export's tolerance: "agree" means within this


def _one_target(w):
    return replace(w, target_names=w.target_names[:1], track_mean=w.track_mean[:1], track_cov=w.track_cov[:1])


@pytest.fixture(scope="module")
def world():
    return load_scenario(ROOT / "models" / "scenarios" / "one_building.toml")


@pytest.fixture(scope="module")
def tiny(world):
    return _one_target(synthetic_window(world, 1, 3, LoopOptions(horizon_steps=1)))


@pytest.fixture(scope="module")
def windows(world, tiny):
    """H = 1, one UAV: the hidden window (analytic optimum), the tiny window (the target visible),
    and the same UAV one step later."""
    later = _one_target(synthetic_window(world, 1, 6, LoopOptions(horizon_steps=1)))
    return {"hidden": hidden_window(tiny), "tiny": tiny, "later": later}


def test_the_translation_keeps_double_precision(tiny):
    """maingopy 0.10.3 turns a float operand into single precision (2.7·x → 2.700000047683716·x);
    the translator must not: MAiNGO's values of the objective and of every row at a plan equal
    Pyomo's (the big-M rows of (15)–(16) cancel 2e6 against 2e6 + 1e-2)."""
    import maingopy as mg
    import pyomo.environ as pyo

    plan = NelderMeadPlanner(starts=2, max_evaluations=80).plan(tiny, np.random.default_rng(0))
    for covariance in ("inverse", "explicit"):
        opt = FormulationOptions(los=tiny.los_mode, tight=True, covariance=covariance)
        m = build_model(tiny, opt)
        maingo.bound_for_maingo(m, tiny)
        assign_solution(m, tiny, plan.controls, opt)
        model = maingo.maingo_model(m)
        point = model.get_initial_point()
        values, _ = mg.MAiNGO(model).evaluate_model_at_point(point)
        obj = next(m.component_data_objects(pyo.Objective, active=True))
        assert values[0] == pytest.approx(pyo.value(obj), rel=1e-12)
        expected = []
        for row in model.rows:  # MAiNGO's order: the objective, inequalities, then equalities
            if not row.equality:
                if row.has_ub():
                    expected.append(pyo.value(row.body) - pyo.value(row.upper))
                if row.has_lb():
                    expected.append(pyo.value(row.lower) - pyo.value(row.body))
        expected += [pyo.value(r.body) - pyo.value(r.upper) for r in model.rows if r.equality]
        np.testing.assert_allclose(values[1:], expected, rtol=1e-9, atol=1e-7)
        assert max(values[1:1 + len(expected) - sum(r.equality for r in model.rows)]) <= 1e-6


@pytest.mark.parametrize("covariance", ["explicit", "inverse"])
def test_the_reduced_space_model_is_the_same_problem(tiny, covariance):
    """Eliminating the explicitly defined variables leaves the controls, the binaries and the
    implicitly defined variables; at a plan's settled point the reduced model's objective is the
    evaluator's and every row holds within MAiNGO's tolerance."""
    import maingopy as mg

    plan = NelderMeadPlanner(starts=2, max_evaluations=80).plan(tiny, np.random.default_rng(0))
    opt = FormulationOptions(los=tiny.los_mode, tight=True, covariance=covariance)
    m = build_model(tiny, opt)
    maingo.bound_for_maingo(m, tiny)
    assign_solution(m, tiny, plan.controls, opt)
    maingo.settle_definitions(m)
    full, reduced = maingo.maingo_model(m), maingo.maingo_model(m, reduced=True)
    assert len(reduced.pyomo_vars) < len(full.pyomo_vars)
    names = {v.name for v in reduced.pyomo_vars}
    assert {"S[0,0]", "delta[0,0]"} <= names and not any(n.startswith(("x[", "y[", "theta[")) for n in names)
    if covariance == "explicit":  # only the denominators and the objective's variables stay continuous
        kept = {n.split("[")[0] for v in reduced.pyomo_vars if v.is_continuous() for n in [v.name]}
        assert kept == {"S", "delta", "q", "R_det", "K_den", "D"}
    values, _ = mg.MAiNGO(reduced).evaluate_model_at_point(reduced.get_initial_point())
    assert values[0] == pytest.approx(plan.objective, rel=1e-9)
    n_eq = sum(r.equality for r in reduced.rows)
    ineq, eq = values[1:len(values) - n_eq], values[len(values) - n_eq:]
    assert max(ineq) <= 1e-6 and max(abs(e) for e in eq) <= 1e-6


def test_every_variable_gets_a_valid_finite_bound(tiny):
    opt = FormulationOptions(los=tiny.los_mode, tight=True)
    m = build_model(tiny, opt)
    maingo.bound_for_maingo(m, tiny)
    plan = NelderMeadPlanner(starts=2, max_evaluations=80).plan(tiny, np.random.default_rng(1))
    assign_solution(m, tiny, plan.controls, opt)
    for v in maingo.maingo_model(m).pyomo_vars:
        assert v.lb is not None and v.ub is not None and np.isfinite([v.lb, v.ub]).all(), v.name
        assert v.lb - 1e-9 <= v.value <= v.ub + 1e-9, v.name  # the plan's point lies inside


@pytest.mark.solver
@pytest.mark.slow
@pytest.mark.parametrize("name", ["tiny", "later"])
def test_no_certified_bound_beats_a_feasible_plan(windows, name):
    """Every certifier's bound lies below every feasible plan any method returned (each plan
    re-checked by the evaluator); the branch and bound proves the optimum, and no certifier's
    bound exceeds it."""
    w = windows[name]
    rep = run_gap(w, ("bnb", "scip", "maingo"), time_limit_s=SAFETY_CAP_S, seed=0, gap_tol=GAP_TOL,
                  node_limit=20000, settings={"heuristic": {"starts": 2, "max_evaluations": 120},
                                              "scip": {**read_scip_settings(), "limits/nodes": 60},
                                              "maingo": {"BAB_maxIterations": 60}})
    plans = [m for m in rep.methods if m.has_plan]
    assert len(plans) >= 3  # heuristic, branch and bound, SCIP and/or MAiNGO
    for m in plans:
        ev = evaluate(w, m.controls)
        assert bool(ev.feasible[0]) and float(ev.objective[0]) == pytest.approx(m.objective, rel=1e-12)
    best = min(m.objective for m in plans)
    certified = [m for m in rep.methods if m.bound_certified]
    assert {"MAiNGO", "SCIP"} <= {m.name.split(" ")[0] for m in certified}
    for m in certified:
        assert not bound_contradicts(m.bound, best), m.name
        assert m.termination is not TerminationCondition.ERROR, m.message
    bb = next(m for m in rep.methods if m.name.startswith("branch and bound"))
    assert bb.termination is TerminationCondition.GAP_LIMIT  # proved within GAP_TOL
    assert bb.objective == pytest.approx(best, rel=GAP_TOL)


@pytest.mark.solver
def test_gurobi_is_skipped_with_the_reason_where_the_window_exceeds_its_licence(windows, world):
    gurobi = pytest.importorskip("minlp_track.exact.solvers.gurobi")
    if not gurobi.gurobi_available():
        pytest.skip("gurobipy 12+ not installed")
    # (where it fits, the analytic optimum: tests/methods/test_conformance.py)
    big = synthetic_window(world, 1, 3, LoopOptions(horizon_steps=2))
    skipped = gurobi.solve_gurobi(big, SAFETY_CAP_S)
    assert skipped.objective is None and not skipped.bound_certified
    assert skipped.termination is TerminationCondition.SKIPPED
    assert "pip licence" in skipped.message and "variables" in skipped.message


def test_maingo_settings_are_checked_by_name():
    with pytest.raises(ValueError, match="maxTime"):
        maingo.check_maingo_settings({"maxTime": 3})
    with pytest.raises(ValueError, match="epsilonR"):
        maingo.check_maingo_settings({"epsilonR": "tight"})


@pytest.mark.solver
def test_gap_maingo_from_the_command_line(windows, tmp_path, capsys):
    path = tmp_path / "w.json"
    windows["hidden"].save(path)
    out = tmp_path / "gap.json"
    assert main(["gap", "--window", str(path), "--maingo", "--node-limit", "200", "--time-limit", "120",
                 "--json", str(out)]) == 0
    table = capsys.readouterr().out
    assert "MAiNGO (tightened MINLP, explicit update, reduced space)" in table
    rows = {r["name"]: r for r in json.loads(out.read_text())["methods"]}
    row = rows["MAiNGO (tightened MINLP, explicit update, reduced space)"]
    assert row["termination"] == "optimal" and row["bound_certified"]
    assert row["solver"].startswith("MAiNGO ")


def _not_installed(monkeypatch, package: str) -> None:
    """The registry finds ``package`` missing (as on a machine without it)."""
    from minlp_track.methods import registry

    real = registry.installed
    monkeypatch.setattr(registry, "installed", lambda m: m != package and real(m))


@pytest.mark.parametrize("solver, flag, hint", [("maingopy", "--maingo", "minlp-track[maingo]"),
                                               ("gurobipy", "--gurobi", "pip install gurobipy"),
                                               ("gurobipy", "--method=bnb,gurobi", "pip install gurobipy")])
def test_gap_without_the_solver_is_a_clear_error(windows, tmp_path, capsys, monkeypatch, solver, flag, hint):
    _not_installed(monkeypatch, solver)
    path = tmp_path / "w.json"
    windows["tiny"].save(path)
    assert main(["gap", "--window", str(path), flag, "--node-limit", "10"]) == 2
    assert hint in capsys.readouterr().err


@pytest.mark.solver
def test_gurobi_and_the_branch_and_bound_never_contradict_each_other(windows):
    """On the step-6 window (one target visible; Gurobi proves it optimal in about 60,000 nodes:
    ``benchmarks/bench_certifiers.py``), a node-limited Gurobi run: its certified bound lies
    below the branch and bound's plan and the branch and bound's below Gurobi's, and both plans
    pass the evaluator."""
    gurobi = pytest.importorskip("minlp_track.exact.solvers.gurobi")
    if not gurobi.gurobi_available():
        pytest.skip("gurobipy 12+ not installed")
    w = windows["later"]
    plan = NelderMeadPlanner(starts=2, max_evaluations=120).plan(w, np.random.default_rng(0))
    g = gurobi.solve_gurobi(w, SAFETY_CAP_S, warm_start=plan.controls, node_limit=3000)
    bb, _ = branch_and_bound(w, SAFETY_CAP_S, GAP_TOL, plan.controls, max_nodes=20000)
    assert bb.termination is TerminationCondition.GAP_LIMIT
    assert g.termination in (TerminationCondition.NODE_LIMIT, TerminationCondition.OPTIMAL)
    assert g.has_plan and g.bound_certified and bb.has_plan
    assert not bound_contradicts(g.bound, bb.objective) and not bound_contradicts(bb.bound, g.objective)
    assert g.bound <= g.objective * (1 + 1e-9)


def test_export_maingo_without_maingo_is_a_clear_error(tmp_path, capsys, monkeypatch):
    _not_installed(monkeypatch, "maingopy")
    assert main(["export", "--horizon", "1", "--out", str(tmp_path / "lib"), "--maingo",
                 "--time-limit", "1"]) == 2
    assert "minlp-track[maingo]" in capsys.readouterr().err
