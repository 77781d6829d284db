"""Hard time limits: a call that does not stop at its own limit is killed, and says so."""

from __future__ import annotations

import time

import pytest

from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.solvers import deadline
from minlp_track.exact.solvers.deadline import SolverFailure, call_with_deadline, hard_limit_s


def _boom() -> None:
    raise ValueError("bad input inside the solver")


def test_a_call_returns_its_value_or_its_exception():
    assert call_with_deadline(sum, 30.0, [1, 2, 3]) == ("ok", 6)
    kind, exc = call_with_deadline(_boom, 30.0)
    assert kind == "raised" and isinstance(exc, SolverFailure) and isinstance(exc.__cause__, ValueError)
    assert exc.reason == "ValueError: bad input inside the solver"


def test_a_call_that_outlives_its_limit_is_killed():
    assert call_with_deadline(time.sleep, 0.2, 60.0) == ("killed", None)


def test_in_a_daemonic_process_the_call_runs_in_process(monkeypatch):
    monkeypatch.setattr(deadline, "can_fork", lambda: False)
    assert call_with_deadline(sum, 0.0, [4, 5]) == ("ok", 9)


def test_the_hard_limit_is_the_time_limit_plus_the_stated_slack():
    assert hard_limit_s(10.0) == pytest.approx(10.0 * (1 + deadline.HARD_LIMIT_SLACK_REL)
                                               + deadline.HARD_LIMIT_SLACK_S)
    assert hard_limit_s(10.0) < hard_limit_s(20.0)


@pytest.mark.slow
def test_a_local_solver_that_ignores_its_limit_is_reported_as_a_time_limit(tiny, monkeypatch):
    import minlp_track.exact.solvers.casadi_local as cl

    def hang(solver, inputs):
        time.sleep(600)

    monkeypatch.setattr(cl, "_solve_quietly", hang)
    monkeypatch.setattr(deadline, "HARD_LIMIT_SLACK_S", 0.5)
    res = cl.solve_casadi(tiny, "bonmin", time_limit_s=0.5)
    assert res.termination is TerminationCondition.TIME_LIMIT and res.solution is SolutionStatus.NONE
    assert "killed" in res.message and res.bound is None and not res.bound_certified


def test_a_long_call_beats_while_it_works(monkeypatch):
    monkeypatch.setattr(deadline, "HEARTBEAT_S", 0.05)
    beats: list[float] = []
    assert call_with_deadline(time.sleep, 30.0, 0.5, heartbeat=beats.append) == ("ok", None)
    assert beats and all(b > 0 for b in beats) and beats == sorted(beats)
