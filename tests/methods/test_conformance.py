"""Every registered method, one contract: each property stated once, for every method that is
installed here and has the capability it is about (:mod:`minlp_track.methods.registry`).

1. Never worse than its warm start (methods that take one).
2. An unavoidable wall — no feasible plan — is reported as such: no plan the evaluator accepts, a
   proof of infeasibility from the exact methods, never a certified bound a plan contradicts.
3. The analytic optimum of a window where nothing can be seen (the no-information objective, for
   every plan) is found, and bounded (and proved, by the exact methods).
4. A node limit says so, with what it had (a certified bound below every plan).
5. Every result is the window's evaluator's: a plan's objective and feasibility are re-checked,
   a local value is never a bound, a window a method cannot take is a ``skipped`` row saying why.

Node and evaluation limits decide every outcome; the time limits are safety caps a working machine
does not reach. A method not installed is skipped (with its install hint).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from minlp_track import default_scenario, load_scenario
from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.results import MethodResult, bound_contradicts
from minlp_track.examples import hidden_window, synthetic_window
from minlp_track.loop.simulation import LoopOptions
from minlp_track.methods import registry
from minlp_track.methods.registry import Capability
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.problem.objective import evaluate, no_information_objective
from minlp_track.problem.window import Window
from minlp_track.world.entities import Building

ROOT = Path(__file__).resolve().parents[2]
SAFETY_CAP_S = 600.0


def _scip(**more: Any) -> dict[str, Any]:
    from minlp_track.exact.solvers.options import read_scip_settings

    return {**read_scip_settings(), **more}


#: Each method's settings for these tests: small budgets, so that outcomes are quick and decided by
#: counts (a method not named here runs with its defaults); :data:`PROVING` where a proof is the point.
CHEAP: dict[str, Callable[[], dict[str, Any]]] = {
    "heuristic": lambda: {"starts": 2, "max_evaluations": 150},
    "aimed": lambda: {"starts": 2, "max_evaluations": 150},
    "scip": lambda: _scip(**{"limits/nodes": 20}),
    "maingo": lambda: {"BAB_maxIterations": 20},
    "gurobi": lambda: {"NodeLimit": 20},
}
PROVING: dict[str, dict[str, Any]] = {"scip": {"limits/nodes": 1000}, "maingo": {"BAB_maxIterations": 1000},
                                      "gurobi": {"NodeLimit": 1000}}
#: How to stop each method after ``n`` nodes, where the contract's ``node_limit`` does not
#: (methods without :attr:`Capability.NODE_LIMIT`): the solver's own setting.
NODE_SETTINGS: dict[str, Callable[[int], dict[str, Any]]] = {
    "scip": lambda n: _scip(**{"limits/nodes": n}),
    "maingo": lambda n: {"BAB_maxIterations": n},
    "gurobi": lambda n: {"NodeLimit": n},
}
NODE_LIMIT = 1000  # for the methods with Capability.NODE_LIMIT, where a limit is not the point


def methods(capability: Capability | None = None, where: Callable[[registry.MethodSpec], bool] | None = None,
            slow_if_solver: bool = False) -> list[Any]:
    """pytest params: every registered method (with ``capability``; passing ``where``), marked
    ``solver`` where it runs an external solver (and ``slow`` too with ``slow_if_solver``),
    skipped with the install hint where it is not installed."""
    out = []
    for spec in registry.specs(capability):
        if where is not None and not where(spec):
            continue
        marks: list[Any] = []
        if spec.requires:
            marks.append(pytest.mark.solver)
            if slow_if_solver:
                marks.append(pytest.mark.slow)
        found = spec.availability()
        if not found.usable:
            marks.append(pytest.mark.skip(reason=f"{spec.name}: {found}"))
        out.append(pytest.param(spec.name, marks=marks, id=spec.name))
    return out


def _no_model(spec: registry.MethodSpec) -> bool:
    """The methods that build no Pyomo model (whose size, and a global solver's time, grow fast with
    the UAVs and the horizon: SCIP needs minutes for 20 nodes at H = 5)."""
    return "pyomo" not in spec.requires


def solve(name: str, window: Window, start: np.ndarray | None = None, settings: dict[str, Any] | None = None,
          node_limit: int | None = NODE_LIMIT, gap_tol: float = 1e-4) -> MethodResult:
    """Method ``name``'s row through the registry's contract, with :data:`CHEAP` settings."""
    spec = registry.get(name)
    chosen = CHEAP[name]() if name in CHEAP else {}
    return spec.solve(window, time_limit_s=SAFETY_CAP_S, start=start, settings={**chosen, **(settings or {})},
                      node_limit=node_limit, gap_tol=gap_tol, seed=0)


def _re_checked(window: Window, row: MethodResult) -> None:
    """Property 5 on one row: the evaluator's value and verdict of its plan; no plan, no objective."""
    if row.controls is None:
        assert row.objective is None and not row.has_plan, row.message
        return
    ev = evaluate(window, row.controls)
    assert row.objective == pytest.approx(float(ev.objective[0]), rel=1e-12), row.message
    assert row.has_plan == bool(ev.feasible[0]), row.message
    lo, hi = window.control_bounds()  # (a solver's plan within its feasibility tolerance)
    slack_lo, slack_hi = 1e-6 * (1 + abs(lo)), 1e-6 * (1 + abs(hi))
    assert np.all(row.controls >= lo - slack_lo) and np.all(row.controls <= hi + slack_hi)


def _skip_if_skipped(row: MethodResult) -> None:
    if row.termination is TerminationCondition.SKIPPED:
        pytest.skip(f"{row.name}: {row.message}")


# --------------------------------------------------------------------------------------------
# windows


@pytest.fixture(scope="module")
def one_building():
    return load_scenario(ROOT / "models" / "scenarios" / "one_building.toml")


def _walled(w: Window) -> Window:
    """A UAV facing a 150 m wall 15 m ahead that it cannot turn away from in time: no plan is feasible."""
    box = (Building("wall", ((0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0)), 150.0),)
    uav = replace(w.uavs[0], xy_m=(-15.0, 50.0), heading_rad=0.0)
    return replace(w, uavs=(uav,), buildings=box, area_m=None)


#: The walled windows: the tiny one (H = 1; every method), and the default scenario's at its horizon
#: (the methods without a model).
WALLS: dict[str, tuple[Callable[[], Window], Callable[[registry.MethodSpec], bool]]] = {
    "tiny": (lambda: _walled(_tiny()), lambda spec: True),
    "default-scenario": (lambda: _walled(synthetic_window(default_scenario(), 1, 5, LoopOptions())),
                         _no_model),
}


def _random_feasible_start(w: Window, seed: int = 3) -> np.ndarray:
    lo, hi = w.control_bounds()
    cands = np.random.default_rng(seed).uniform(lo, hi, (50, *lo.shape))
    return cands[np.flatnonzero(evaluate(w, cands).feasible)[0]]


def _mid_box(w: Window) -> np.ndarray:
    lo, hi = w.control_bounds()
    return (lo + hi) / 2


def _heuristic_plan(w: Window) -> np.ndarray:
    return NelderMeadPlanner(starts=3, max_evaluations=200).plan(w, np.random.default_rng(1)).controls


def _two_uavs() -> Window:
    return synthetic_window(default_scenario(), 2, 5, LoopOptions(horizon_steps=3))


def _kalman_bucy(w: Window, n: int) -> Window:
    return replace(w, integration="kalman-bucy", integration_subintervals=n)


def _tiny() -> Window:
    """The ``tiny`` fixture's window (conftest): one UAV, one step, one target, one building."""
    w = synthetic_window(load_scenario(ROOT / "models" / "scenarios" / "one_building.toml"), 1, 3,
                         LoopOptions(horizon_steps=1))
    return replace(w, target_names=w.target_names[:1], track_mean=w.track_mean[:1], track_cov=w.track_cov[:1])


def _closed_loop_window() -> Window:
    from minlp_track.loop.simulation import window_at

    return window_at(default_scenario(), 1, 5, 0, planner=NelderMeadPlanner(starts=3, max_evaluations=200),
                     options=LoopOptions(horizon_steps=1))


def _better_heuristic_plan(w: Window) -> np.ndarray:
    return NelderMeadPlanner(starts=4, max_evaluations=400).plan(w, np.random.default_rng(0)).controls


#: (window, start, which methods; slow for the external solvers): a heuristic's plan on the tiny
#: window (every method), a heuristic's plan on a window the closed loop planned (step 5, H = 1;
#: every method), a random feasible plan (the default scenario, one UAV, step 10, the scenario's
#: horizon), the middle of the control box (H = 3), and a heuristic's plan on two UAVs under either
#: covariance rule (these three for the methods without a model).
START_CASES: dict[str, tuple[Callable[[], Window], Callable[[Window], np.ndarray],
                             Callable[[registry.MethodSpec], bool], bool]] = {
    "heuristic-plan-tiny": (_tiny, _heuristic_plan, lambda spec: True, False),
    "closed-loop-H1": (_closed_loop_window, _better_heuristic_plan, lambda spec: True, True),
    "random-plan": (lambda: synthetic_window(default_scenario(), 1, 10, LoopOptions()),
                    _random_feasible_start, _no_model, True),
    "mid-box-H3": (lambda: synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=3)),
                   _mid_box, _no_model, True),
    "heuristic-plan-2-UAVs-discrete": (lambda: _two_uavs(), _heuristic_plan, _no_model, True),
    "heuristic-plan-2-UAVs-kalman-bucy": (lambda: _kalman_bucy(_two_uavs(), 2), _heuristic_plan, _no_model,
                                          True),
}


#: "Never worse" to this relative tolerance: Gurobi is started at the plan's binaries only (Pyomo's
#: ``warmstart_discrete_vars``), and its plan then differs from the start's by its own
#: tolerances (3e-7 relative measured on the tiny window); every other method keeps the start's
#: value exactly.
WARM_START_RTOL = 1e-6


def _start_params() -> list[Any]:
    out = []
    for case, (_, _, which, slow) in START_CASES.items():
        for p in methods(Capability.PLAN | Capability.WARM_START, where=which):
            marks = [*p.marks, *([pytest.mark.slow] if slow and registry.get(p.values[0]).requires else [])]
            out.append(pytest.param(p.values[0], case, marks=marks, id=f"{p.values[0]}-{case}"))
    # the heuristics' budget, from none past the start to a generous one
    for case in ("random-plan", "mid-box-H3"):
        for budget in (1, 40, 600):
            for name in ("heuristic", "aimed"):
                out.append(pytest.param(name, case, {"max_evaluations": budget},
                                        id=f"{name}-{case}-budget-{budget}"))
    return out


# --------------------------------------------------------------------------------------------
# 1. never worse than its warm start


@pytest.mark.parametrize(("name", "case", "settings"),
                         [p if len(p.values) == 3 else pytest.param(*p.values, None, marks=p.marks, id=p.id)
                          for p in _start_params()])
def test_never_worse_than_its_warm_start(name, case, settings):
    make, start_of, _, _ = START_CASES[case]
    w = make()
    start = start_of(w)
    ev = evaluate(w, start)
    assert ev.feasible[0]  # the start is a plan the evaluator accepts
    row = solve(name, w, start, settings)
    _skip_if_skipped(row)
    assert row.has_plan, row.message
    assert row.objective <= float(ev.objective[0]) * (1 + WARM_START_RTOL) + 1e-15, row.message
    _re_checked(w, row)
    if row.bound_certified:
        assert row.bound <= row.objective * (1 + 1e-9) + 1e-15


@pytest.mark.solver
@pytest.mark.slow
def test_the_literal_scip_model_keeps_the_warm_start_too():
    """The SCIP driver's literal formulation (no reach cuts, not a registered method of its own)."""
    pytest.importorskip("pyscipopt")
    from minlp_track.exact.solvers.scip import solve_scip

    w = _closed_loop_window()
    start = _better_heuristic_plan(w)
    res = solve_scip(w, SAFETY_CAP_S, _scip(**{"limits/nodes": 20}), warm_start=start, tight=False)
    assert res.termination == "node limit"
    assert res.objective is not None and res.objective <= float(evaluate(w, start).objective[0]) * (1 + 1e-9)
    assert res.bound <= res.objective + 1e-9


# --------------------------------------------------------------------------------------------
# 2. an unavoidable wall


@pytest.mark.parametrize(("name", "case"), [  # (Bonmin searches the tiny wall for half a minute)
    pytest.param(p.values[0], case, marks=p.marks, id=f"{p.values[0]}-{case}")
    for case, (_, which) in WALLS.items() for p in methods(slow_if_solver=True, where=which)])
def test_an_unavoidable_wall_is_reported_as_such(name, case):
    wall = WALLS[case][0]()
    spec = registry.get(name)
    start = None
    if spec.has(Capability.NEEDS_START):  # the heuristic's least violating plan, the one it has
        start = NelderMeadPlanner(starts=2, max_evaluations=150).plan(wall, np.random.default_rng(0)).controls
    row = solve(name, wall, start, PROVING.get(name), node_limit=2000)
    _skip_if_skipped(row)
    assert not row.has_plan, row.message
    _re_checked(wall, row)
    if row.controls is not None:  # a plan came back: the evaluator rejects it, and the row says so
        assert row.solution is SolutionStatus.INFEASIBLE
        assert "(8)-(9) buildings" in row.message, row.message
    if spec.has(Capability.PLAN | Capability.CERTIFIED_BOUND):  # the exact methods prove it
        assert row.termination is TerminationCondition.INFEASIBLE, row.message
        assert row.bound == math.inf and row.bound_certified and row.solution is SolutionStatus.NONE
    elif row.bound_certified:  # a bound alone: finite (it proves nothing about feasibility)
        assert row.bound is not None and math.isfinite(row.bound)


@pytest.mark.parametrize("case", list(WALLS))
def test_the_heuristic_names_the_wall_it_cannot_avoid(case):
    row = solve("heuristic", WALLS[case][0](), settings={"starts": 4, "max_evaluations": 300})
    assert row.solution is SolutionStatus.INFEASIBLE
    assert "no feasible plan found" in row.message and "breaks (8)-(9) buildings by" in row.message


# --------------------------------------------------------------------------------------------
# 3. the analytic optimum


@pytest.mark.parametrize("name", methods())
def test_the_analytic_optimum_of_a_window_where_nothing_can_be_seen(name, tiny):
    """A UAV behind the building from the target's view at every point it can reach: every plan's
    objective is the no-information objective. Plans find it; bounds lie below it; the exact
    methods prove it (the tightened model fixes the hidden measurements by the shadow test)."""
    from minlp_track.exact.shadows import sight_possible

    w = hidden_window(tiny)
    assert not sight_possible(w).any()
    known = no_information_objective(w)
    spec = registry.get(name)
    start = None
    if spec.has(Capability.NEEDS_START) or spec.has(Capability.WARM_START | Capability.CERTIFIED_BOUND):
        start = NelderMeadPlanner(starts=2, max_evaluations=80).plan(w, np.random.default_rng(0)).controls
    row = solve(name, w, start, PROVING.get(name), node_limit=5000, gap_tol=1e-9)
    _skip_if_skipped(row)
    _re_checked(w, row)
    if spec.has(Capability.PLAN):
        assert row.has_plan and row.objective == pytest.approx(known, rel=1e-9), row.message
    if row.bound_certified:
        assert row.bound <= known * (1 + 1e-9)
    if spec.has(Capability.PLAN | Capability.CERTIFIED_BOUND):
        assert row.bound_certified and row.bound >= known * (1 - 1e-4), row.message
        assert row.termination in (TerminationCondition.OPTIMAL, TerminationCondition.GAP_LIMIT), row.message
        if row.termination is TerminationCondition.OPTIMAL:
            assert row.solution is SolutionStatus.OPTIMAL


# --------------------------------------------------------------------------------------------
# 4. a node limit says so


def _limited(spec: registry.MethodSpec) -> bool:
    return spec.has(Capability.NODE_LIMIT) or spec.name in NODE_SETTINGS


#: (window, node limit, slow): far fewer nodes than any exact method needs; the larger window for
#: the methods without a model only.
LIMIT_CASES: dict[str, tuple[Callable[[], Window], int, bool]] = {
    "tiny-10": (_tiny, 10, False),
    "default-H3-100": (lambda: synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=3)), 100,
                       True),
}


def _limit_params() -> list[Any]:
    return [pytest.param(p.values[0], case, id=f"{p.values[0]}-{case}",
                         marks=[*p.marks, *([pytest.mark.slow] if slow and p.marks else [])])
            for case, (_, _, slow) in LIMIT_CASES.items()
            for p in methods(where=lambda s, slow=slow: _limited(s) and (not slow or _no_model(s)))]


@pytest.mark.parametrize(("name", "case"), _limit_params())
def test_a_node_limit_says_so_with_what_it_had(name, case):
    """The row says node limit, and its certified bound lies below the heuristic's plan and its own."""
    make, limit, _ = LIMIT_CASES[case]
    window = make()
    spec = registry.get(name)
    if spec.has(Capability.NODE_LIMIT):
        row = solve(name, window, node_limit=limit, gap_tol=0.0)
    else:
        row = solve(name, window, settings=NODE_SETTINGS[name](limit), node_limit=None, gap_tol=0.0)
    assert row.termination is TerminationCondition.NODE_LIMIT, row.message
    if name in ("bnb", "scip"):  # the limit exactly (not whole batches)
        assert row.nodes == limit
    assert row.bound_certified and row.bound is not None
    heur = NelderMeadPlanner(starts=4, max_evaluations=400).plan(window, np.random.default_rng(0))
    assert not bound_contradicts(row.bound, heur.objective)
    if row.objective is not None:  # a re-evaluated incumbent sits above it
        assert not bound_contradicts(row.bound, row.objective)
    _re_checked(window, row)
    if spec.has(Capability.NODE_LIMIT):  # a node-limited result does not depend on the machine
        again = solve(name, window, node_limit=limit, gap_tol=0.0)
        assert (again.bound, again.objective, again.nodes) == (row.bound, row.objective, row.nodes)


def test_the_heuristic_s_budget_is_its_limit(tiny):
    row = solve("heuristic", tiny, settings={"max_evaluations": 40})
    assert row.termination is TerminationCondition.EVALUATION_LIMIT
    assert row.message.startswith("40 evaluations")


# --------------------------------------------------------------------------------------------
# 5. re-checked by the evaluator


RECHECK_CASES: dict[str, Callable[[Window], Window]] = {
    "tiny": lambda w: w,
    "kalman-bucy-1": lambda w: _kalman_bucy(w, 1),  # the exact formulations take it (collocated)
    "kalman-bucy-3": lambda w: _kalman_bucy(w, 3),  # they do not: skipped, saying why
}


@pytest.mark.parametrize("case", list(RECHECK_CASES))
@pytest.mark.parametrize("name", methods())
def test_every_result_is_the_evaluator_s(name, case, tiny):
    w = RECHECK_CASES[case](tiny)
    spec = registry.get(name)
    start = _heuristic_plan(w) if spec.has(Capability.NEEDS_START) else None
    row = solve(name, w, start)
    if row.termination is TerminationCondition.SKIPPED:
        assert w.continuous and "Kalman-Bucy rule" in row.message, row.message
        assert case == "kalman-bucy-3" or name == "maingo"  # (MAiNGO takes the discrete rule only)
        return
    assert row.termination not in (TerminationCondition.ERROR, TerminationCondition.UNKNOWN), row.message
    _re_checked(w, row)
    if spec.has(Capability.PLAN):
        assert row.has_plan, row.message  # (every method finds a plan here)
    if spec.has(Capability.LOCAL_VALUE):
        assert not row.bound_certified
    if not spec.has(Capability.CERTIFIED_BOUND):
        assert not row.bound_certified, row.message
    if w.continuous and spec.requires and spec.has(Capability.CERTIFIED_BOUND):
        assert not row.bound_certified  # the collocated model's bound approximates the rule's flow


@pytest.mark.parametrize("name", methods(Capability.LOCAL_VALUE,
                                         where=lambda s: not s.has(Capability.WARM_START)))
def test_a_local_solve_converges_on_the_tiny_window_and_is_never_a_bound(name, tiny):
    row = solve(name, tiny)
    assert row.termination is TerminationCondition.CONVERGED and row.objective is not None, row.message
    assert not row.bound_certified
