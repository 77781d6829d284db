"""Ctrl-C ends the command (exit 130) and keeps what was finished, wherever it lands."""

from __future__ import annotations

import numpy as np
import pytest

import minlp_track.exact.branch_bound as bb
from minlp_track.exact.planner import ExactPlanner
from minlp_track.status import TerminationCondition


def _interrupted_box_bounds(monkeypatch, after: int = 2) -> None:
    real, calls = bb.box_lower_bounds, []

    def flaky(*args, **kwargs):
        calls.append(1)
        if len(calls) > after:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(bb, "box_lower_bounds", flaky)


def test_an_interrupted_exact_planner_stops_the_closed_loop(tiny, monkeypatch):
    _interrupted_box_bounds(monkeypatch)
    with pytest.raises(KeyboardInterrupt):
        ExactPlanner("bnb", 60.0).plan(tiny, np.random.default_rng(0))


def test_an_interrupted_export_keeps_its_row_and_exits_130(tiny, tmp_path, monkeypatch, capsys):
    from minlp_track.cli import main

    _interrupted_box_bounds(monkeypatch)
    path = tiny.save(tmp_path / "w.json")
    assert main(["export", "--window", str(path), "--out", str(tmp_path / "e"), "--name", "t"]) == 130
    table = (tmp_path / "e" / "bounds.csv").read_text()
    assert "t," in table and str(TerminationCondition.INTERRUPTED) in table
    assert "interrupted" in capsys.readouterr().err


@pytest.mark.parametrize("method", ["scip", "bnb"])
def test_a_failing_exact_method_keeps_the_heuristic_plan_in_the_closed_loop(tiny, monkeypatch, method):
    """A solver that raises (a crash in its process comes back as an exception) is the plan's
    reason, not the end of the run: the heuristic's plan is flown and its message quotes the failure."""
    import minlp_track.exact.planner as exact_planner
    from minlp_track.planning import NelderMeadPlanner

    def crash(*args, **kwargs):
        raise RuntimeError("the solver process ended with exit code -11")

    monkeypatch.setattr(exact_planner, "solve_scip" if method == "scip" else "branch_and_bound", crash)
    cheap = NelderMeadPlanner(starts=2, max_evaluations=100)
    res = ExactPlanner(method, 5.0, heuristic=cheap).plan(tiny, np.random.default_rng(0))
    heur = cheap.plan(tiny, np.random.default_rng(0))
    assert res.feasible and res.objective == heur.objective
    assert "heuristic plan kept" in res.message and "exit code -11" in res.message
