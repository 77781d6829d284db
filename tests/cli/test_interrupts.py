"""Ctrl-C ends the command (exit 130) and keeps what was finished, wherever it lands."""

from __future__ import annotations

import numpy as np
import pytest

import minlp_track.exact.branch_bound as bb
from minlp_track.core.status import TerminationCondition
from minlp_track.methods.exact_planner import ExactPlanner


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
    import minlp_track.exact.branch_bound as bb_module
    import minlp_track.exact.solvers.scip as scip_module
    from minlp_track.planning.nelder_mead import NelderMeadPlanner

    def crash(*args, **kwargs):
        raise RuntimeError("the solver process ended with exit code -11")

    if method == "scip":
        monkeypatch.setattr(scip_module, "solve_scip", crash)
    else:
        monkeypatch.setattr(bb_module, "branch_and_bound", crash)
    cheap = NelderMeadPlanner(starts=2, max_evaluations=100)
    res = ExactPlanner(method, 5.0, heuristic=cheap).plan(tiny, np.random.default_rng(0))
    heur = cheap.plan(tiny, np.random.default_rng(0))
    assert res.feasible and res.objective == heur.objective
    assert "heuristic plan kept" in res.message and "exit code -11" in res.message


def _interrupt() -> None:
    raise KeyboardInterrupt


def _system_error_of_an_interrupt() -> None:
    """What numba's dispatcher raises when an interrupt lands in a kernel's call-back under
    Python's own SIGINT handler (minlp_track.core.signals)."""
    try:
        raise KeyboardInterrupt
    except KeyboardInterrupt as exc:
        raise SystemError("CPUDispatcher(box_bounds) returned a result with an exception set") from exc


INTERRUPTS = [pytest.param(_interrupt, id="KeyboardInterrupt"),
              pytest.param(_system_error_of_an_interrupt, id="SystemError from an interrupt")]


@pytest.mark.parametrize("interrupt", INTERRUPTS)
def test_an_interrupt_ends_a_serial_census_and_is_no_failed_window(tmp_path, monkeypatch, interrupt):
    from minlp_track import default_scenario
    from minlp_track.studies import census as census_mod
    from minlp_track.studies.census import CensusSpec, open_census, run_census
    from minlp_track.world.scenario import default_scenario_text

    real, calls = census_mod.census_window, []

    def second_interrupted(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            interrupt()
        return real(*args, **kwargs)

    monkeypatch.setattr(census_mod, "census_window", second_interrupted)
    spec = CensusSpec(uav_counts=(1,), runs=1, steps=6, every=2, horizons=(1,), node_limit=100)
    out = tmp_path / "c.nc"
    with pytest.raises(KeyboardInterrupt):
        run_census(default_scenario(), default_scenario_text(), spec, out)
    saved = open_census(out)
    assert int(saved["done"].values.sum()) == 1  # the window before it, on disk
    assert (saved["error"].values.astype(str) == "").all()  # the interrupt is no failed window


@pytest.mark.parametrize("interrupt", INTERRUPTS)
def test_an_interrupt_ends_a_serial_experiment_and_is_no_failed_run(tmp_path, monkeypatch, interrupt):
    import xarray as xr

    from minlp_track import default_scenario
    from minlp_track.studies import experiment as exp
    from minlp_track.world.scenario import default_scenario_text

    real, calls = exp.run_one, []

    def second_interrupted(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            interrupt()
        return real(*args, **kwargs)

    monkeypatch.setattr(exp, "run_one", second_interrupted)
    out = tmp_path / "r.nc"
    with pytest.raises(KeyboardInterrupt):
        exp.run_experiment(default_scenario(), default_scenario_text(), exp.ExperimentSpec((1,), 3, 2, 0),
                           out)
    with xr.open_dataset(out, engine="scipy") as ds:
        assert ds["done"].values.tolist() == [[1, 0, 0]]  # the run before it, on disk
        assert (ds["error"].values.astype(str) == "").all()
