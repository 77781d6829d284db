"""The continuous rule in the exact Pyomo model: Kalman–Bucy (12)–(14) collocated on each step with
``pyomo.dae`` (Radau), against the evaluator's exact flow; accepted by Ipopt (through CasADi's
.nl import) and SCIP."""

from __future__ import annotations

import itertools
from dataclasses import replace

import casadi as ca
import numpy as np
import pyomo.environ as pyo
import pytest
from pyomo.core.expr.visitor import identify_variables

from minlp_track import default_scenario
from minlp_track.exact.formulations.pyomo_literal import (
    FormulationOptions,
    assign_solution,
    build_model,
    unsupported_reason,
)
from minlp_track.exact.solvers.casadi_local import _import_nl, _solve_quietly
from minlp_track.exact.solvers.scip import solve_scip
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.problem.objective import evaluate

COVARIANCE_PARTS = ("Sig", "dSig", "Sp")


@pytest.fixture(scope="module")
def window():
    """Two UAVs, H = 1, the continuous rule with one sub-interval; a plan that sees targets (H = 2
    behaves the same, at three times the cost: docs/model.md)."""
    w = synthetic_window(default_scenario(), 2, 5, LoopOptions(horizon_steps=1))
    return replace(w, integration="kalman-bucy", integration_subintervals=1)


@pytest.fixture(scope="module")
def plan(window):
    lo, hi = window.control_bounds()
    c = lo + (hi - lo) * np.random.default_rng(4).random(lo.shape)
    assert evaluate(window, c).psi.sum() >= 2
    return c


def _collocated_objective(window, plan, ncp, nfe):
    """The collocated model's objective at fixed controls: everything but the covariances fixed at
    the plan's values, the collocation equations solved by Ipopt (a square system)."""
    m = build_model(window, FormulationOptions(collocation_points=ncp, collocation_elements=nfe))
    assign_solution(m, window, plan)
    for var in m.component_objects(pyo.Var):
        if var.local_name not in COVARIANCE_PARTS:
            var.fix()
        else:  # the no-information bounds hold the exact flow, not necessarily a coarse scheme's
            for v in var.values():
                v.setlb(None)
                v.setub(None)
    for idx in m.dSig:  # the derivative at an element's start enters no equation
        if idx[-1] == 0.0:
            m.dSig[idx].fix(0.0)
    for con in m.component_data_objects(pyo.Constraint, active=True):
        if all(v.fixed for v in identify_variables(con.body)):
            con.deactivate()
    nl, _ = _import_nl(m)
    x = ca.vertcat(*nl.x)
    assert x.numel() == ca.vertcat(*nl.g).numel()  # square
    solver = ca.nlpsol("square", "ipopt", {"x": x, "f": 0, "g": ca.vertcat(*nl.g)},
                       {"print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes", "ipopt.tol": 1e-12})
    _, xs, word = _solve_quietly(solver, {"x0": nl.x_init, "lbx": nl.x_lb, "ubx": nl.x_ub,
                                          "lbg": nl.g_lb, "ubg": nl.g_ub})
    assert word in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), word
    return float(ca.Function("f", [x], [nl.f])(xs))


def test_collocated_objective_converges_to_the_evaluator_s_at_first_order(window, plan):
    """Radau with one point (implicit Euler) on 1, 2, 4, 8 elements per step: the error of the
    objective halves with the elements (order 1, the scheme's 2 ncp − 1)."""
    exact = float(evaluate(window, plan).objective[0])
    errors = [abs(_collocated_objective(window, plan, 1, nfe) / exact - 1) for nfe in (1, 2, 4, 8)]
    ratios = [a / b for a, b in itertools.pairwise(errors)]
    assert all(1.7 < r < 2.3 for r in ratios), (errors, ratios)
    assert errors[-1] < 0.05


def test_more_radau_points_are_more_accurate(window, plan):
    """Two points on 4 and 8 elements: far below one point's error, and shrinking (order 3 at
    the elements' ends; the stiff steps where a target is seen reduce what is observed)."""
    exact = float(evaluate(window, plan).objective[0])
    one = abs(_collocated_objective(window, plan, 1, 8) / exact - 1)
    two = [abs(_collocated_objective(window, plan, 2, nfe) / exact - 1) for nfe in (4, 8)]
    assert two[0] < one / 10 and two[1] < two[0] / 3, (one, two)


def test_the_collocated_model_has_the_equations_named(window):
    m = build_model(window)
    for name in ("c12_14_riccati", "c13_start", "c13_end", "dSig_disc_eq", "lift"):
        assert hasattr(m, name), name
    assert sorted(m.tau)[:2] == [0.0, pytest.approx(0.155051, abs=1e-6)]  # Radau, 3 points


def test_more_subintervals_are_refused_by_the_model_with_the_reason(window):
    w = replace(window, integration_subintervals=3)
    assert "integration_subintervals = 1" in unsupported_reason(w)
    with pytest.raises(ValueError, match="this window has 3"):
        build_model(w)


@pytest.mark.parametrize(("field", "value"), [("collocation_points", 0), ("collocation_elements", 11),
                                              ("collocation_points", 2.0)])
def test_bad_collocation_options_are_refused(field, value):
    with pytest.raises(ValueError, match=f"FormulationOptions.{field}"):
        FormulationOptions(**{field: value})


def test_scip_accepts_the_collocated_model(tiny):
    """SCIP on the tightened collocated model of a one-step window, node-limited: its plan is
    re-checked by the evaluator under the continuous rule, and its bound — of the collocated
    model, an approximation of the rule — is not reported as certified."""
    w = replace(tiny, integration="kalman-bucy", integration_subintervals=1)
    row = solve_scip(w, 60.0, {"limits/nodes": 5}, warm_start=None)
    assert row.termination.value != "error", row.message
    assert not row.bound_certified
    if row.controls is not None:
        assert row.objective == pytest.approx(float(evaluate(w, row.controls).objective[0]), rel=1e-12)
