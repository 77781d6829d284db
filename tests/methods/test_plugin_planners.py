"""Outside planners (minlp_track.loop.plugins): named as module:attribute or by an entry point,
checked against the Planner protocol when made, their answers checked and re-evaluated in the
loop, their failures recorded by the experiment as a failed run with the reason."""

from __future__ import annotations

import shutil
import sys
import uuid
from pathlib import Path

import numpy as np
import pytest

from minlp_track import default_scenario
from minlp_track.loop import plugins
from minlp_track.loop.planners import is_planner_name, make_planner, planner_source
from minlp_track.loop.plugins import PlannerFailure, PlannerLoadError, PluginPlanner
from minlp_track.loop.simulation import simulate
from minlp_track.problem.objective import evaluate
from minlp_track.studies.census import CensusSpec
from minlp_track.studies.experiment import ExperimentSpec, run_experiment
from minlp_track.world.scenario import default_scenario_text

SOURCE = Path(__file__).resolve().parents[1] / "data" / "outside_planners.py"


@pytest.fixture
def outside(tmp_path, monkeypatch) -> str:
    """The module of tests/data/outside_planners.py under a fresh name, importable."""
    name = f"outside_{uuid.uuid4().hex[:8]}"
    shutil.copy(SOURCE, tmp_path / f"{name}.py")
    (tmp_path / f"broken_{name}.py").write_text("import no_such_module_here\n", encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield name
    for m in (name, f"broken_{name}"):
        sys.modules.pop(m, None)


@pytest.fixture(scope="module")
def window():
    """A window of two UAVs at step 2, H = 5."""
    from minlp_track.examples import synthetic_window
    from minlp_track.loop.simulation import LoopOptions

    return synthetic_window(default_scenario(), 2, 2, LoopOptions(horizon_steps=5))


@pytest.mark.parametrize("attr", ["Straight", "make", "instance"])
def test_a_class_a_factory_and_an_instance_each_give_the_planner(outside, attr, window):
    planner = make_planner(f"{outside}:{attr}")
    assert isinstance(planner, PluginPlanner) and planner.name == "straight"
    assert planner.source == plugins.PlannerSource(f"{outside}:{attr}", "2.5", "")
    res = planner.plan(window, np.random.default_rng(0))
    assert res.controls.shape == (window.n_uavs, window.horizon_steps, 2)
    assert res.objective == float(evaluate(window, res.controls).objective[0])


@pytest.mark.parametrize(("attr", "message"), [
    ("missing", "module '{m}' has no attribute 'missing'"),
    ("NoPlan", "not a planner: its instance (NoPlan) lacks a method 'plan(window, rng)'"),
    ("not_a_planner", "not a planner: the object (int) lacks a 'name' (a non-empty string) and a method"),
    ("broken_factory", "the factory raised RuntimeError: no licence when called with no arguments"),
    ("NeedsArguments", "the class raised TypeError: "),
])
def test_a_name_that_gives_no_planner_says_why(outside, attr, message):
    with pytest.raises(PlannerLoadError) as got:
        make_planner(f"{outside}:{attr}")
    assert str(got.value).startswith(f"planner = '{outside}:{attr}': {message.format(m=outside)}")


def test_a_module_that_does_not_import_is_quoted(outside):
    with pytest.raises(PlannerLoadError, match=f"planner = 'broken_{outside}:X': module 'broken_{outside}' "
                                               "does not import: ModuleNotFoundError: No module named "
                                               "'no_such_module_here'"):
        make_planner(f"broken_{outside}:X")
    with pytest.raises(PlannerLoadError, match="planner = 'nothing': must be one of heuristic, aimed"):
        make_planner("nothing")
    assert not is_planner_name("nothing") and is_planner_name("a.b:C") and not is_planner_name("a:")


@pytest.mark.parametrize(("attr", "message"), [
    ("Raises", r"raised ZeroDivisionError: boom"),
    ("WrongShape", r"controls of shape \(2, 1, 2\), the window's is \(2, 5, 2\)"),
    ("NotFinite", r"controls not finite \(1 NaN or infinite\)"),
    ("NotAResult", r"returned dict, not a PlanResult"),
])
def test_a_failing_or_malformed_answer_is_a_planner_failure(outside, attr, message, window):
    planner = make_planner(f"{outside}:{attr}")
    assert window.n_uavs == 2 and window.horizon_steps == 5  # (the shapes of the messages)
    with pytest.raises(PlannerFailure, match=f"planner {outside}:{attr} at step 2, UAV U1: {message}"):
        planner.plan(window, np.random.default_rng(0))


def test_the_recorded_numbers_are_the_evaluators(outside, window):
    res = make_planner(f"{outside}:Boasts").plan(window, np.random.default_rng(0))
    ev = evaluate(window, res.controls)
    assert res.objective == float(ev.objective[0]) > 0  # not the -1e9 it claimed
    assert res.violations == {k: float(v[0]) for k, v in ev.violations.items()}
    assert res.feasible == bool(ev.feasible[0])


def test_an_outside_planner_flies_the_loop(outside):
    sc = default_scenario()
    run = simulate(sc, 2, 3, 1, make_planner(f"{outside}:Straight"), random_starts=True)
    assert run.plan_objective.shape == (3, 2) and np.isfinite(run.plan_objective).all()
    assert f"{outside}:Straight 2.5" in run.settings["planner"]
    # flying straight at the middle speed: each step's displacement is that speed times dt
    speeds = np.linalg.norm(np.diff(run.uav_xy_m, axis=1), axis=-1) / sc.time.dt_s
    mid = [(u.speed_min_mps + u.speed_max_mps) / 2 for u in sc.uavs[:2]]
    np.testing.assert_allclose(speeds, np.repeat(np.array(mid)[:, None], 3, axis=1), rtol=1e-9)


def test_an_entry_point_names_a_planner(outside, tmp_path, monkeypatch):
    dist = tmp_path / "outside_planners_dist-1.4.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: outside-planners-dist\nVersion: 1.4\n",
                                   encoding="utf-8")
    (dist / "entry_points.txt").write_text(f"[minlp_track.planners]\nstraight-ep = {outside}:make\n",
                                           encoding="utf-8")
    assert "straight-ep" in plugins.entry_points()
    assert is_planner_name("straight-ep")
    CensusSpec((1,), 1, 2, 1, (2,), planner="straight-ep")  # accepted by the specs
    planner = make_planner("straight-ep")
    assert isinstance(planner, PluginPlanner) and planner.name == "straight"
    assert planner_source("straight-ep") == plugins.PlannerSource(f"{outside}:make", "2.5", "straight-ep")
    assert planner_source("heuristic") is None
    (dist / "entry_points.txt").write_text("[minlp_track.planners]\nbad-ep = not a reference\n",
                                           encoding="utf-8")
    with pytest.raises(PlannerLoadError, match="planner = 'bad-ep': the entry point's value 'not a ref"):
        make_planner("bad-ep")


def test_the_version_falls_back_to_the_distribution(outside, tmp_path, monkeypatch):
    monkeypatch.setattr(plugins.importlib.metadata, "packages_distributions", lambda: {outside: ["numpy"]})
    module = __import__(outside)
    monkeypatch.delattr(module, "__version__")
    assert plugins.describe(f"{outside}:Straight").version == plugins.importlib.metadata.version("numpy")


def test_the_experiment_records_a_failed_run_with_the_reason_and_goes_on(outside, tmp_path):
    sc = default_scenario()
    spec = ExperimentSpec((1, 2), 1, 2, 0, planner=f"{outside}:RaisesForTheSecondUav", horizon_steps=2)
    ds = run_experiment(sc, default_scenario_text(), spec, tmp_path / "x.nc")
    assert ds["done"].values.tolist() == [[1], [0]]
    err = str(ds["error"].values[1, 0])
    assert err.startswith(f"PlannerFailure: planner {outside}:RaisesForTheSecondUav at step 0, UAV U2: "
                          "raised ZeroDivisionError: second UAV")
    assert ds.attrs["planner_source"] == (
        f'{{"{outside}:RaisesForTheSecondUav": {{"entry_point": "", "full_name": '
        f'"{outside}:RaisesForTheSecondUav", "version": "2.5"}}}}')


def test_the_sweeps_make_the_planner_before_any_work(outside, tmp_path):
    sc = default_scenario()
    spec = ExperimentSpec((1,), 1, 2, 0, planner=f"{outside}:NoPlan")
    with pytest.raises(PlannerLoadError, match="not a planner"):
        run_experiment(sc, default_scenario_text(), spec, tmp_path / "x.nc")
    assert not (tmp_path / "x.nc").exists()


def test_a_plan_over_the_time_limit_fails_and_the_limit_applies_only_to_outside_planners(outside, window):
    rng = np.random.default_rng(0)
    with pytest.raises(PlannerFailure, match=f"planner {outside}:Sleeps at step 2, UAV U1: took .* s, the "
                                             "limit per plan is 0.001 s"):
        make_planner(f"{outside}:Sleeps", plan_time_limit_s=0.001).plan(window, rng)
    slow = make_planner(f"{outside}:Sleeps", plan_time_limit_s=1e6).plan(window, rng)
    assert slow.wall_s >= 0.05  # (measured around the call: the sleep counted)
    with pytest.raises(ValueError, match=r"plan_time_limit_s = 3\.0: applies only to outside planners"):
        ExperimentSpec((1,), 1, 2, 0, plan_time_limit_s=3.0)
    with pytest.raises(ValueError, match=r"plan_time_limit_s = nan: must be a finite number of seconds > 0"):
        CensusSpec((1,), 1, 2, 1, (2,), compare=(f"{outside}:Sleeps",), plan_time_limit_s=float("nan"))
    spec = CensusSpec((1,), 1, 2, 1, (2,), compare=(f"{outside}:Sleeps",), plan_time_limit_s=3.0)
    assert '"plan_time_limit_s": 3.0' in spec.to_json()
    assert "plan_time_limit_s" not in CensusSpec((1,), 1, 2, 1, (2,)).to_json()  # (the files of before)
    assert "plan_time_limit_s" not in ExperimentSpec((1,), 1, 2, 0).to_json()
