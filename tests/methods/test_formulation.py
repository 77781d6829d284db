"""The literal Pyomo transcription agrees with the window's evaluator."""

from __future__ import annotations

import numpy as np
import pyomo.environ as pyo
import pytest

from minlp_track import load_scenario
from minlp_track.exact.formulations.pyomo_literal import (
    FormulationOptions,
    assign_solution,
    build_model,
    max_violation,
    sinc_poly,
)
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.problem.objective import evaluate


@pytest.fixture(scope="module")
def small():
    from pathlib import Path

    return load_scenario(Path(__file__).resolve().parents[2] / "models" / "scenarios" / "one_building.toml")


def test_sinc_polynomial_is_exact_to_solver_precision():
    u = np.linspace(-np.radians(15), np.radians(15), 1001)
    assert np.max(np.abs(sinc_poly(u) - np.sinc(u / np.pi))) < 2e-10


@pytest.mark.parametrize("los", ["segment", "line"])
@pytest.mark.parametrize(("n_uavs", "step"), [(1, 3), (2, 6), (2, 11)])
def test_model_admits_the_evaluators_solution_with_its_objective(small, los, n_uavs, step):
    w = synthetic_window(small, n_uavs, step, LoopOptions(horizon_steps=3, los_mode=los))
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(step)
    opt = FormulationOptions(los=los)
    m = build_model(w, opt)
    for _ in range(4):
        plan = rng.uniform(lo, hi)
        assign_solution(m, w, plan, opt)
        viol, where = max_violation(m)
        ev = evaluate(w, plan)
        if ev.feasible[0]:  # infeasible plans violate (7)/(8)/(9) in the model as well
            assert viol < 1e-7, where
        else:
            assert viol > 0 or ev.violations["arcs between samples"][0] > 0 or \
                ev.violations["terminal loiter circle"][0] > 0 or ev.violations["area of operations"][0] > 0
        assert pyo.value(m.obj) == pytest.approx(ev.objective[0], rel=1e-7)


def _admits_with_the_evaluators_objective(m, w, plan, opt, objective):
    """Put the evaluator's solution of ``plan`` into the model: every constraint holds (1e-7) and
    ``objective`` equals the evaluator's (relative 1e-7). Returns the evaluation."""
    assign_solution(m, w, plan, opt)
    ev = evaluate(w, plan)
    assert max_violation(m)[0] < 1e-7
    assert pyo.value(objective) == pytest.approx(ev.objective[0], rel=1e-7)
    return ev


def test_building_violation_shows_in_the_model(small):
    w = synthetic_window(small, 1, 3, LoopOptions(horizon_steps=3))
    from dataclasses import replace

    uav = replace(w.uavs[0], xy_m=(120.0, 200.0), heading_rad=0.0)  # heading into B1 (150..250)
    w = replace(w, uavs=(uav,))
    m = build_model(w)
    plan = np.zeros((1, 3, 2))
    plan[..., 0] = 30.0
    assign_solution(m, w, plan)
    viol, where = max_violation(m)
    assert viol > 0 and ("c08" in where or "c09" in where)


@pytest.mark.slow
@pytest.mark.parametrize("los", ["segment", "line"])
def test_line_of_sight_encoding_matches_where_buildings_block(scenario, los):
    """Default scenario, 8 buildings: the binaries (15)–(25) reproduce blocked and clear sight lines."""
    from minlp_track.world.geometry import line_of_sight

    w = synthetic_window(scenario, 1, 9, LoopOptions(horizon_steps=2, los_mode=los))
    opt = FormulationOptions(los=los)
    m = build_model(w, opt)
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(1)
    seen = []
    for _ in range(6):
        plan = rng.uniform(lo, hi)
        ev = _admits_with_the_evaluators_objective(m, w, plan, opt, m.obj)
        for k in (1, 2):
            p = np.array([*ev.xy[0, 0, k], w.uavs[0].altitude_m])
            for j in range(w.n_targets):
                expected = bool(line_of_sight(scenario, p, w.predicted_xyz[j, k], mode=los))
                assert bool(round(pyo.value(m.psi[0, k, j]))) == expected
                seen.append(expected)
    assert any(seen) and not all(seen)  # both blocked and clear sight lines were checked


@pytest.mark.solver
def test_scip_at_fixed_positions_finds_exactly_the_evaluators_objective(scenario):
    """Anti-cheating check of (15)–(25) and (10)–(14): with the trajectory fixed, SCIP's global
    minimum over every binary and covariance variable is the evaluator's objective — the encoding
    leaves no room to "see" through a building or to shrink a covariance."""
    from pyomo.contrib.solver.common.factory import SolverFactory

    w = synthetic_window(scenario, 1, 9, LoopOptions(horizon_steps=1))
    lo, hi = w.control_bounds()
    plan = np.random.default_rng(1).uniform(lo, hi)
    ev = evaluate(w, plan)
    assert 0 < ev.psi.sum() < ev.psi.size  # some targets hidden, some seen
    m = build_model(w)
    assign_solution(m, w, plan)
    for comp in (m.S, m.delta, m.x, m.y, m.theta, m.q, m.c2t, m.s2t, m.ecc, m.W):
        for v in comp.values():
            v.fix()
    res = SolverFactory("scip_direct").solve(
        m, time_limit=600, solver_options={"display/verblevel": 0, "limits/nodes": 1000},  # nodes decide
        raise_exception_on_nonoptimal_result=False, load_solutions=False)
    assert res.incumbent_objective == pytest.approx(ev.objective[0], rel=1e-6)
    assert res.objective_bound == pytest.approx(ev.objective[0], rel=1e-4)


@pytest.mark.parametrize("step", [4, 9, 15])
def test_tightened_model_admits_the_same_solutions_with_the_same_objective(scenario, step):
    w = synthetic_window(scenario, 1, step, LoopOptions(horizon_steps=2))
    opt = FormulationOptions(tight=True)
    m = build_model(w, opt)
    assert any(v.fixed for v in m.counts.values())  # some measurements proved impossible
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(step)
    for _ in range(5):
        plan = rng.uniform(lo, hi)
        _admits_with_the_evaluators_objective(m, w, plan, opt, m.obj_tight)
        for v in m.component_data_objects(pyo.Var):
            if v.value is not None and v.lb is not None:
                assert v.value >= v.lb - 1e-6 * (1 + abs(v.lb)), v.name


def _continuous_and_equalities(m):
    """``(continuous columns once the controls are fixed, equality rows)`` of a Pyomo model."""
    free = [v for v in m.component_data_objects(pyo.Var) if not v.fixed]
    controls = {id(v) for comp in (m.S, m.delta) for v in comp.values()}
    cont = [v for v in free if not (v.is_binary() or v.is_integer()) and id(v) not in controls]
    eq = [c for c in m.component_data_objects(pyo.Constraint, active=True) if c.equality]
    return len(cont), len(eq)


@pytest.mark.parametrize("tight", [False, True])
@pytest.mark.parametrize("covariance", ["inverse", "explicit"])
@pytest.mark.parametrize(("n_uavs", "steps"), [(1, 1), (1, 3), (2, 2)])
def test_each_symmetric_relation_is_written_once(small, covariance, tight, n_uavs, steps):
    """With the controls fixed the continuous part is square or underdetermined (the full 4 x 4
    products of symmetric matrices plus symmetry rows had 18 rows too many per target and step:
    Ipopt refused SCIP's sub-NLPs, 'too few degrees of freedom')."""
    w = synthetic_window(small, n_uavs, 4, LoopOptions(horizon_steps=steps))
    m = build_model(w, FormulationOptions(covariance=covariance, tight=tight))
    cont, eq = _continuous_and_equalities(m)
    assert eq <= cont, (cont, eq)
    assert not hasattr(m, "c13_symmetry")


@pytest.mark.solver
def test_the_nl_file_read_by_scip_has_no_more_equalities_than_continuous_columns(small, tmp_path):
    """The same count on the written ``.nl``, as SCIP's own reader sees it (SCIP adds its objective
    column and an inequality row for it)."""
    pyscipopt = pytest.importorskip("pyscipopt")
    w = synthetic_window(small, 1, 4, LoopOptions(horizon_steps=2))
    m = build_model(w, FormulationOptions())
    m.write(str(tmp_path / "w.nl"), format="nl")
    s = pyscipopt.Model()
    s.hideOutput()
    s.readProblem(str(tmp_path / "w.nl"))
    cont = sum(v.vtype() == "CONTINUOUS" for v in s.getVars()) - 2 * w.horizon_steps - 1  # controls, objvar
    eq = sum(s.getLhs(c) == s.getRhs(c) for c in s.getConss())
    assert 0 < eq <= cont, (cont, eq)


@pytest.mark.parametrize("seed", range(3))
def test_the_upper_triangle_of_a_product_determines_the_symmetric_factor(seed):
    """Why the upper entries of Σ Y = I suffice: as a linear map of the symmetric Y (Σ Y) their
    determinant is the product of Σ's leading principal minors, and of X Σ (the unknown on the
    left, as in the update) the product of its trailing ones — both positive for Σ ≻ 0."""
    from minlp_track.exact.formulations.pyomo_literal import _UPPER

    rng = np.random.default_rng(seed)
    basis = []
    for r, c in _UPPER:
        e = np.zeros((4, 4))
        e[r, c] = e[c, r] = 1.0
        basis.append(e)
    for _ in range(50):
        b = rng.normal(size=(4, 4)) * np.exp(rng.normal(size=4))
        sigma = b @ b.T + 1e-6 * np.eye(4)
        right = np.array([[(sigma @ e)[r, c] for e in basis] for r, c in _UPPER])
        left = np.array([[(e @ sigma)[r, c] for e in basis] for r, c in _UPPER])
        leading = np.prod([np.linalg.det(sigma[:i, :i]) for i in range(1, 5)])
        trailing = np.prod([np.linalg.det(sigma[i:, i:]) for i in range(4)])
        assert np.linalg.det(right) == pytest.approx(leading, rel=1e-6)
        assert np.linalg.det(left) == pytest.approx(trailing, rel=1e-6)
