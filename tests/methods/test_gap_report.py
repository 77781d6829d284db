"""The gap report: what it certifies, and what it refuses to call a gap or a certificate."""

from __future__ import annotations

import json
import math

import numpy as np

from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.results import MethodResult
from minlp_track.studies.gap import GapReport, refute_contradicted

PLAN = np.zeros((1, 1, 2))


def _heuristic(objective: float, feasible: bool = True) -> MethodResult:
    return MethodResult(name="heuristic", termination="evaluation limit",
                        solution="feasible" if feasible else "infeasible", objective=objective, bound=None,
                        bound_certified=False, wall_s=0.1, nodes=None, solver="minlp-track", message="",
                        controls=PLAN)


def test_a_certified_infeasibility_against_an_accepted_plan_is_reported_as_failed():
    rows = (_heuristic(0.5),
            MethodResult(name="SCIP", termination="infeasible", solution="none", objective=None,
                         bound=math.inf, bound_certified=True, wall_s=1.0),
            MethodResult(name="bnb", termination="gap limit", solution="feasible", objective=0.51,
                         bound=0.49, bound_certified=True, wall_s=1.0, controls=PLAN))
    out = refute_contradicted(rows)
    scip = out[1]
    assert scip.termination is TerminationCondition.ERROR and not scip.bound_certified
    assert "refuted" in scip.message and "infeasibility" in scip.message and "heuristic" in scip.message
    assert out[2] is rows[2] and out[0] is rows[0]
    rep = GapReport(None, out)  # type: ignore[arg-type]
    assert rep.best_bound == 0.49 and abs(rep.gap - 0.02) < 1e-12


def test_a_bound_above_a_feasible_plan_is_refuted_but_one_within_tolerance_is_kept():
    rows = (_heuristic(1.0),
            MethodResult(name="A", termination="optimal", solution="none", objective=None, bound=1.0 + 1e-9,
                         bound_certified=True, wall_s=1.0),
            MethodResult(name="B", termination="time limit", solution="none", objective=None, bound=1.01,
                         bound_certified=True, wall_s=1.0))
    out = refute_contradicted(rows)
    assert out[1].bound_certified and not out[2].bound_certified
    assert "bound 1.01" in out[2].message


def test_a_plan_the_evaluator_rejects_refutes_nothing_and_gets_no_gap():
    rows = (_heuristic(0.7, feasible=False),
            MethodResult(name="bnb", termination="time limit", solution="none", objective=None, bound=0.9,
                         bound_certified=True, wall_s=1.0))
    assert refute_contradicted(rows) == rows
    rep = GapReport(None, rows)  # type: ignore[arg-type]
    assert rep.gap is None and rep.reducible_gap is None


def test_the_table_says_infeasible_instead_of_printing_a_gap(tiny):
    rows = (MethodResult(name="heuristic", termination="evaluation limit",
                         solution=SolutionStatus.INFEASIBLE, objective=0.02, bound=None,
                         bound_certified=False, wall_s=0.1, nodes=None, solver="minlp-track",
                         message="breaks separation", controls=PLAN),
            MethodResult(name="bnb", termination="time limit", solution="none", objective=None, bound=0.01,
                         bound_certified=True, wall_s=1.0))
    rep = GapReport(tiny, rows)
    table = rep.table()
    assert "plan infeasible" in table and "heuristic found no feasible plan" in table
    assert "%" not in table.split("best certified bound")[1].split("\n")[0]
    data = rep.to_json_dict()
    assert data["gap"] is None and data["heuristic_feasible"] is False
    json.dumps(data, allow_nan=False)


def test_a_window_whose_numbers_overflow_is_refused_before_any_work(tiny):
    from dataclasses import replace

    import pytest

    from minlp_track.exact.branch_bound import branch_and_bound
    from minlp_track.problem.objective import evaluate
    from minlp_track.studies.gap import run_gap

    broken = replace(tiny, process_noise_psd=1e300)  # past the validated range: NaN covariances
    with pytest.raises(ValueError, match="objective overflows"):
        run_gap(broken)
    with pytest.raises(ValueError, match="objective overflows"):
        branch_and_bound(broken, max_nodes=10)
    lo, hi = broken.control_bounds()
    with np.errstate(all="ignore"):
        ev = evaluate(broken, (lo + hi) / 2)
    assert not np.isfinite(ev.objective[0]) and not ev.feasible[0]  # a NaN plan is no plan


def test_scip_settings_without_scip_are_refused_not_ignored(tiny, monkeypatch):
    """SCIP runs only on request; its settings without the request are an error, raised before
    the heuristic or any other method starts."""
    import pytest

    import minlp_track.studies.gap as gap
    from minlp_track.planning.nelder_mead import NelderMeadPlanner

    def no_work(*args, **kwargs):
        raise AssertionError("work started before the options were checked")

    monkeypatch.setattr(NelderMeadPlanner, "plan", no_work)
    with pytest.raises(ValueError, match="settings of 'scip': SCIP runs only when it is among the methods"):
        gap.run_gap(tiny, settings={"scip": {"limits/gap": 0.01}})
    with pytest.raises(ValueError, match="heuristic setting 'budget': not a parameter of NelderMeadPlanner"):
        gap.run_gap(tiny, settings={"heuristic": {"budget": 3}})
    with pytest.raises(ValueError, match="method 'cplex': no such method"):
        gap.run_gap(tiny, ("cplex",))
