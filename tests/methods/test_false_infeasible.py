"""Issue 23 s1: a global solver's "infeasible" is never printed or stored as certified unless it is
confirmed, and the formulation no longer leads SCIP 10 into calling a feasible window infeasible.

The upstream reproductions are ``solvers/scip_false_infeasible*.cip`` (``solvers/README.md``)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.results import MethodResult
from minlp_track.exact.solvers import confirm as confirm_mod
from minlp_track.exact.solvers.confirm import Confirmation, claims_infeasible, confirm_infeasible
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.window import Window, load_window

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
SOLVERS = ROOT / "solvers"
#: A real closed-loop window (default scenario, 2 UAVs, seed 51, step 14, H = 1, UAV 1's window):
#: SCIP without a warm start said "infeasible", certified +inf, the heuristic finds 0.0687138.
COLD = DATA / "scip_cold_false_infeasible_window.json"
#: The H = 1 library instance's relaxation window, whose rows lift[8], lift[9] are the 4-variable .cip.
LIBRARY_H1 = DATA / "library_h1_relaxation_window.json"
#: Node and iteration limits decide these tests, never the machine's speed; time limits are caps.
SAFETY_CAP_S = 600.0

X_FIXED, Y_FIXED = 287.732990286073, 46.2705985056955  # x[0,1], y[0,1] of the 4-variable .cip


def _scip_model(path: Path, settings: dict[str, Any]) -> Any:
    from pyscipopt import Model

    m = Model()
    m.hideOutput()
    m.readProblem(str(path))
    for k, v in settings.items():
        m.setParam(k, v)
    return m


def _scip_version() -> tuple[int, int]:
    from pyscipopt import Model

    m = Model()
    return m.getMajorVersion(), m.getMinorVersion()


def _lift_point(by: dict[str, Any]) -> dict[str, float]:
    dx, dy = 856.3729800613 - X_FIXED, 104.054267269418 - Y_FIXED
    q = dx * dx + dy * dy + 1e-9
    return {"x[0,1]": X_FIXED, "y[0,1]": Y_FIXED, "q[0,1,1]": q, "c2t[0,1,1]": (dx * dx - dy * dy) / q}


def _prior_inverse_point(by: dict[str, Any]) -> dict[str, float]:
    sigma = np.array([[325.818718400989, -0.540114246089388, 49.5, 0.0],
                      [-0.540114246089388, 155.216945214216, 0.0, 49.5],
                      [49.5, 0.0, 50.0, 0.0], [0.0, 49.5, 0.0, 50.0]])
    y = np.linalg.inv(sigma)
    rows = (("x696", "x652", "x658", "x664"), ("x653", "x697", "x670", "x676"),
            ("x659", "x671", "x698", "x682"), ("x665", "x677", "x683", "x699"))
    point = {n: float(sigma[r, c]) for r, names in enumerate(rows) for c, n in enumerate(names)}
    for c, names in ((2, ("x662", "x674", "x710", "x687")), (3, ("x668", "x680", "x686", "x711"))):
        point.update({n: float(y[r, c]) for r, n in enumerate(names)})
    point.update({n: by[n].getLbOriginal() for n in ("x745", "x746", "x747")})
    point["x748"] = 1.0
    return point


# (file, a point that satisfies every row, settings that flip SCIP's verdict to optimal)
CIP_CASES = [
    ("scip_false_infeasible.cip", _lift_point,
     [{"presolving/trivial/maxrounds": 0}, {"presolving/maxrounds": 1}, {"numerics/epsilon": 1e-12},
      {"constraints/nonlinear/varboundrelax": "n"}, {"constraints/nonlinear/conssiderelaxamount": 0.0}]),
    ("scip_false_infeasible_prior_inverse.cip", _prior_inverse_point,
     [{"presolving/donotaggr": True}, {"presolving/maxrounds": 1}, {"constraints/linear/maxprerounds": 0},
      {"numerics/epsilon": 1e-10}]),
]


@pytest.mark.solver
@pytest.mark.parametrize(("name", "point", "flips"), CIP_CASES, ids=[c[0] for c in CIP_CASES])
def test_the_cip_files_reproduce_scips_false_infeasible(name, point, flips):
    """The upstream reproductions: checkSol accepts a point, default SCIP 10.0 says infeasible,
    and each named setting says optimal (solvers/README.md)."""
    if _scip_version()[:1] != (10,):
        pytest.skip(f"measured on SCIP 10.0; this is SCIP {_scip_version()}")
    m = _scip_model(SOLVERS / name, {})
    by = {v.name: v for v in m.getVars()}
    sol = m.createSol()
    for n, v in point(by).items():
        m.setSolVal(sol, by[n], v)
    assert m.checkSol(sol, completely=True)
    m.optimize()
    assert m.getStatus() == "infeasible"
    for settings in flips:
        m = _scip_model(SOLVERS / name, settings)
        m.optimize()
        assert m.getStatus() == "optimal", settings


def _lift_rows_only(window: Window) -> Any:
    """The model of ``window`` with only rows lift[8], lift[9] active (x, y of step 1 fixed by their
    bounds as in the 4-variable .cip) and a constant objective."""
    import pyomo.environ as pyo

    from minlp_track.exact.formulations.pyomo_literal import FormulationOptions, build_model

    m = build_model(window, FormulationOptions(los=window.los_mode, tight=True))
    keep = {id(m.lift[8]), id(m.lift[9])}
    for c in m.component_data_objects(pyo.Constraint, active=True):
        if id(c) not in keep:
            c.deactivate()
    for o in m.component_data_objects(pyo.Objective, active=True):
        o.deactivate()
    m.zero = pyo.Objective(expr=m.c2t[0, 1, 1])
    for var, value in ((m.x[0, 1], X_FIXED), (m.y[0, 1], Y_FIXED)):
        var.setlb(value)
        var.setub(value)
    return m


@pytest.mark.solver
def test_the_toolkits_own_path_to_scip_is_not_misled_by_the_lift_rows():
    """Through Pyomo (the toolkit's path: the rows reach SCIP as expanded polynomials) the two rows
    of the 4-variable .cip are optimal."""
    from minlp_track.exact.solvers.scip import _scip_solver

    solver = _scip_solver()
    solver.set_instance(_lift_rows_only(load_window(LIBRARY_H1)))
    scip = solver._solver_model
    scip.hideOutput()
    scip.optimize()
    assert scip.getStatus() == "optimal"


@pytest.mark.solver
def test_the_lift_rows_written_to_nl_reproduce_the_cip(tmp_path):
    """The same rows written to .nl (a product of sums, as SCIP reads a library instance) are what
    the .cip holds: SCIP 10.0 says infeasible, ``presolving/trivial/maxrounds = 0`` optimal."""
    if _scip_version()[:1] != (10,):
        pytest.skip(f"measured on SCIP 10.0; this is SCIP {_scip_version()}")
    path = tmp_path / "lift.nl"
    _lift_rows_only(load_window(LIBRARY_H1)).write(str(path), io_options={"symbolic_solver_labels": False})
    verdicts = []
    for settings in ({}, {"presolving/trivial/maxrounds": 0}):
        s = _scip_model(path, settings)
        s.optimize()
        verdicts.append(s.getStatus())
    assert verdicts == ["infeasible", "optimal"]


@pytest.mark.solver
def test_scip_cold_on_the_window_it_called_infeasible_is_not_infeasible():
    """SCIP itself (no confirmation layer, node-limited) no longer says infeasible on the window."""
    from minlp_track.exact.solvers.options import read_scip_settings
    from minlp_track.exact.solvers.scip import _ScipBackend, _solve_scip_here

    w = load_window(COLD)
    row = _solve_scip_here(_ScipBackend({**read_scip_settings(), "limits/nodes": 1}), w, SAFETY_CAP_S, None)
    assert row.termination is not TerminationCondition.INFEASIBLE
    assert row.bound is None or math.isfinite(row.bound)


# --- the confirmation layer, with a solver that claims infeasible --------------------------------

def _claim(solver: str = "SCIP 10.0.2") -> MethodResult:
    return MethodResult(name=f"{solver.split()[0]} (tightened MINLP)",
                        termination=TerminationCondition.INFEASIBLE, solution=SolutionStatus.NONE,
                        objective=None, bound=math.inf, bound_certified=True, wall_s=0.1, nodes=0,
                        solver=solver, message=f"{solver} status 'infeasible'; no plan satisfies (2)-(30)")


def _not_certified(row: MethodResult) -> None:
    assert row.termination is not TerminationCondition.INFEASIBLE
    assert not row.bound_certified and row.bound is None
    assert "said infeasible" in row.message


@pytest.fixture
def cold() -> Window:
    return load_window(COLD)


@pytest.fixture
def lying_solvers(monkeypatch):
    """Every global solver's driver gets the claim "infeasible, +inf certified" from its child."""
    import minlp_track.exact.solvers.gurobi as gurobi
    import minlp_track.exact.solvers.maingo as maingo
    import minlp_track.exact.solvers.scip as scip

    for module, solver in ((scip, "SCIP 10.0.2"), (maingo, "MAiNGO 0.8"), (gurobi, "Gurobi 12")):
        here = f"_solve_{solver.split()[0].lower()}_here"
        monkeypatch.setattr(module, here, lambda *a, s=solver, **k: _claim(s))


def _solve_scip(window: Window, start: np.ndarray | None) -> MethodResult:
    from minlp_track.exact.solvers.scip import solve_scip

    return solve_scip(window, 5.0, warm_start=start)


def _solve_maingo(window: Window, start: np.ndarray | None) -> MethodResult:
    from minlp_track.exact.solvers.maingo import solve_maingo

    return solve_maingo(window, 5.0, warm_start=start)


def _solve_gurobi(window: Window, start: np.ndarray | None) -> MethodResult:
    pytest.importorskip("gurobipy")
    from minlp_track.exact.solvers.gurobi import gurobi_skip_reason, solve_gurobi

    if gurobi_skip_reason(window) is not None:
        pytest.skip(gurobi_skip_reason(window))
    return solve_gurobi(window, 5.0, warm_start=start)


def _export(window: Window, start: np.ndarray | None) -> MethodResult:
    from minlp_track.studies.export import _certifier_rows

    return _certifier_rows(window, 5.0, start, ("scip",))[0][1]


def _gap(window: Window, start: np.ndarray | None) -> MethodResult:
    from minlp_track.studies.gap import run_gap

    report = run_gap(window, ("scip",), time_limit_s=5.0,
                     settings={"heuristic": {"starts": 2, "max_evaluations": 200}})
    assert report.best_bound is None or math.isfinite(report.best_bound)
    return next(m for m in report.methods if m.name.startswith("SCIP"))


# (path, call, window): Gurobi's pip licence takes only the small window
PATHS = [("solve_scip", _solve_scip, "cold"), ("solve_maingo", _solve_maingo, "cold"),
         ("solve_gurobi", _solve_gurobi, "tiny"), ("export --scip", _export, "cold"),
         ("gap --scip", _gap, "cold")]


@pytest.mark.solver
@pytest.mark.parametrize("warm", [False, True], ids=["cold", "warm-started"])
@pytest.mark.parametrize(("path", "call", "window"), PATHS, ids=[p[0] for p in PATHS])
def test_a_solver_claiming_infeasible_on_a_feasible_window_is_refuted(request, lying_solvers, path, call,
                                                                     window, warm):
    w = request.getfixturevalue(window)
    start = None
    if warm:
        plan = NelderMeadPlanner(starts=2, max_evaluations=200).plan(w, np.random.default_rng(0))
        assert plan.feasible
        start = plan.controls
    row = call(w, start)
    _not_certified(row)
    assert row.termination is TerminationCondition.ERROR and row.message.startswith("refuted")


@pytest.mark.solver
def test_the_exact_planner_keeps_the_heuristic_plan_when_scip_claims_infeasible(cold, lying_solvers):
    from minlp_track.methods.exact_planner import ExactPlanner

    cheap = NelderMeadPlanner(starts=2, max_evaluations=200)
    planner = ExactPlanner("scip", time_limit_s=5.0, heuristic=cheap)
    res = planner.plan(cold, np.random.default_rng(0))
    assert res.feasible and "heuristic plan kept" in res.message
    # the refuted claim is quoted (it says 'infeasible'), but no bound of +inf is reported
    assert "error" in res.message and "bound None" in res.message and "bound inf" not in res.message


@pytest.mark.parametrize(("termination", "expected"), [
    (TerminationCondition.NODE_LIMIT, TerminationCondition.UNCONFIRMED_INFEASIBLE),
    (TerminationCondition.TIME_LIMIT, TerminationCondition.UNCONFIRMED_INFEASIBLE),
    (TerminationCondition.INTERRUPTED, TerminationCondition.INTERRUPTED),
])
def test_an_unproved_claim_is_unconfirmed_and_uncertified(cold, monkeypatch, termination, expected):
    """Neither contradicted (no plan known, no heuristic) nor proved (the branch and bound stopped):
    the row says so and certifies nothing."""
    import minlp_track.exact.branch_bound as bb

    stopped = MethodResult(name="branch and bound", termination=termination, solution=SolutionStatus.NONE,
                           objective=None, bound=0.01, bound_certified=True, wall_s=0.1, nodes=7)
    monkeypatch.setattr(bb, "branch_and_bound", lambda *a, **k: (stopped, None))
    row = confirm_infeasible(cold, _claim(), None, 5.0, Confirmation(evaluations=0))
    assert row.termination is expected
    _not_certified(row)


def test_a_claim_on_an_infeasible_window_is_confirmed_by_the_branch_and_bound(tiny):
    """A wall the UAV cannot avoid: the branch and bound proves every box infeasible, so the
    claim stays infeasible with a certified +inf."""
    from dataclasses import replace

    from minlp_track.world.entities import Building

    box = (Building("wall", ((0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0)), 150.0),)
    uav = replace(tiny.uavs[0], xy_m=(-15.0, 50.0), heading_rad=0.0)
    w = replace(tiny, uavs=(uav,), buildings=box, area_m=None)
    row = confirm_infeasible(w, _claim(), None, SAFETY_CAP_S, Confirmation(max_nodes=2000))
    assert row.termination is TerminationCondition.INFEASIBLE
    assert row.bound_certified and row.bound == math.inf and "confirmed" in row.message


@pytest.mark.parametrize(("row", "claims"), [
    (_claim(), True),
    (MethodResult(name="x", termination=TerminationCondition.OPTIMAL, solution=SolutionStatus.NONE,
                  objective=None, bound=math.inf, bound_certified=True, wall_s=0.0), True),
    (MethodResult(name="x", termination=TerminationCondition.OPTIMAL, solution=SolutionStatus.NONE,
                  objective=None, bound=math.inf, bound_certified=False, wall_s=0.0), False),
    (MethodResult(name="x", termination=TerminationCondition.TIME_LIMIT, solution=SolutionStatus.NONE,
                  objective=None, bound=0.1, bound_certified=True, wall_s=0.0), False),
    (MethodResult(name="x", termination=TerminationCondition.LOCALLY_INFEASIBLE,
                  solution=SolutionStatus.NONE, objective=None, bound=None, bound_certified=False,
                  wall_s=0.0),
     False),
])
def test_what_counts_as_a_claim_of_infeasibility(row, claims):
    assert claims_infeasible(row) is claims


def test_other_rows_pass_unchanged(cold):
    row = MethodResult(name="x", termination=TerminationCondition.TIME_LIMIT, solution=SolutionStatus.NONE,
                       objective=None, bound=0.1, bound_certified=True, wall_s=0.0)
    assert confirm_infeasible(cold, row) is row


def test_the_warm_start_refutes_before_any_search(cold, monkeypatch):
    """A feasible warm start is enough: neither the heuristic nor the branch and bound runs."""
    import minlp_track.exact.branch_bound as bb

    def forbidden(*_: Any, **__: Any) -> Any:
        raise AssertionError("no search needed")

    monkeypatch.setattr(bb, "branch_and_bound", forbidden)
    monkeypatch.setattr(confirm_mod, "CONFIRM_EVALUATIONS", 0)
    start = NelderMeadPlanner(starts=2, max_evaluations=200).plan(cold, np.random.default_rng(0))
    assert start.feasible
    row = confirm_infeasible(cold, _claim(), start.controls, 5.0, Confirmation(evaluations=0))
    assert row.termination is TerminationCondition.ERROR and "the warm start" in row.message


@pytest.mark.solver
def test_the_gap_json_stores_no_certified_infeasibility(lying_solvers, tmp_path, capsys):
    """What ``gap --scip --json`` prints and stores when SCIP claims infeasible on a feasible window."""
    import json

    from minlp_track.cli import main

    out = tmp_path / "gap.json"
    main(["gap", "--window", str(COLD), "--scip", "--no-branch-bound", "--time-limit", "5",
          "--json", str(out)])
    table = capsys.readouterr().out
    assert "refuted" in table and "inf (certified)" not in table
    rows = [m for m in json.loads(out.read_text(encoding="utf-8"))["methods"] if m["name"].startswith("SCIP")]
    assert [(m["termination"], m["bound"], m["bound_certified"]) for m in rows] == [("error", None, False)]


@pytest.mark.solver
def test_export_keeps_no_dual_from_a_refuted_claim(lying_solvers, tiny, tmp_path):
    from minlp_track.studies.export import export_window

    row = export_window(tiny, "t", tmp_path, time_limit_s=0.5, solvers=("scip",))
    assert row["dual_scip"] == "" and math.isfinite(float(row["dual"]))
