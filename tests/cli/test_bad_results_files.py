"""Result files with the toolkit's attributes but not its layout are refused in one line.

Each of these once gave a KeyError or IndexError traceback on resume (``experiment --out f``,
``census --out f``) or on ``plot``: the file is written by the real commands (tiny runs), then
damaged as a user's script might (``xr.open_dataset(f).isel(run=0).to_netcdf(f)``, a variable
dropped, a dimension resized, a dtype changed, an attribute edited)."""

from __future__ import annotations

import json
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

from minlp_track.cli import main
from minlp_track.studies import census, experiment
from minlp_track.world.scenario import default_scenario_text, scenario_from_dict

EXPERIMENT = ["experiment", "--uavs", "1", "--runs", "2", "--steps", "2", "--starts", "2",
              "--evaluations", "40"]
CENSUS = ["census", "--uavs", "1", "--runs", "2", "--steps", "1", "--every", "1", "--horizon", "1",
          "--node-limit", "5", "--starts", "2", "--evaluations", "40"]


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A tiny experiment and a tiny census, written by their commands."""
    folder = tmp_path_factory.mktemp("results")
    files = {"experiment": folder / "e.nc", "census": folder / "c.nc"}
    assert main([*EXPERIMENT, "--out", str(files["experiment"])]) == 0
    assert main([*CENSUS, "--out", str(files["census"])]) == 0
    return files


def _write(ds: Any, path: Path) -> None:
    out = ds.copy()
    for name, var in out.variables.items():
        if var.dtype == object:
            out[name] = var.astype(str)
    out.to_netcdf(path, engine="scipy")


def _load(path: Path) -> Any:
    with xr.open_dataset(path, engine="scipy") as src:
        return src.load()


def _attr(name: str, edit: Callable[[Any], Any]) -> Callable[[Any], Any]:
    def damage(ds: Any) -> Any:
        ds.attrs[name] = edit(ds.attrs[name])
        return ds
    return damage


def _spec(name: str, **changes: Any) -> Callable[[Any], Any]:
    return _attr(name, lambda text: json.dumps({**json.loads(text), **changes}, sort_keys=True))


def _var(name: str, make: Callable[[Any], Any]) -> Callable[[Any], Any]:
    def damage(ds: Any) -> Any:
        ds[name] = make(ds[name])
        return ds
    return damage


def _flag_nan(v: Any) -> Any:
    out = v.astype(float)
    out.values.flat[0] = np.nan
    return out


def _flag_two(v: Any) -> Any:
    out = v.copy()
    out.values.flat[0] = 2
    return out


def _first_done_text(text: str) -> Callable[[Any], Any]:
    def make(v: Any) -> Any:
        out = v.copy()
        out.values[0, 0, 0, 0, 0] = text  # the first window of the tiny census: certified
        return out
    return make


#: (id, kind, damage, what the one line must say). Both kinds share most damages.
COMMON = [
    ("one run kept: isel(run=0)", lambda ds: ds.isel(run=0), "it has no dimension 'run'"),
    ("runs cut: isel(run=[0])", lambda ds: ds.isel(run=[0]),
     "dimension 'run' has length 1, the file's spec says 2"),
    ("done dropped", lambda ds: ds.drop_vars("done"), "it has no variable 'done'"),
    ("error dropped", lambda ds: ds.drop_vars("error"), "it has no variable 'error'"),
    ("done as float with a NaN", _var("done", _flag_nan), "variable 'done' holds float64, not int8"),
    ("done flag 2", _var("done", _flag_two), "variable 'done' holds [2], not only 0 and 1"),
    ("error as numbers", _var("error", lambda v: v.copy(data=np.zeros(v.shape))),
     "variable 'error' holds float64, not object"),
    ("uav count relabelled", lambda ds: ds.assign_coords(uavs=[7]), "coordinate 'uavs' is [7]"),
    ("run seed transposed", _var("run_seed", lambda v: v.transpose()), "variable 'run_seed' has dimensions"),
    ("scenario not TOML", _attr("scenario_toml", lambda t: t + "\n[[["),
     "scenario_toml attribute is not a scenario"),
    ("scenario invalid", _attr("scenario_toml", lambda t: t.replace("dt_s = 1.0", "dt_s = -1.0")),
     "scenario_toml attribute is not a scenario (ScenarioError"),
]
BAD = [
    *[(f"experiment: {i}", "experiment", d, w) for i, d, w in COMMON],
    *[(f"census: {i}", "census", d, w) for i, d, w in COMMON],
    ("experiment: min_det dropped", "experiment", lambda ds: ds.drop_vars("min_det"),
     "no variable 'min_det'"),
    ("experiment: a target's steps cut", "experiment",
     _var("min_det", lambda v: v.isel(step=0)), "variable 'min_det' has dimensions"),
    ("experiment: target coordinate dropped", "experiment", lambda ds: ds.drop_vars("target"),
     "no variable 'target'"),
    ("experiment: steps cut", "experiment", lambda ds: ds.isel(step=slice(0, 2)),
     "dimension 'step' has length 2, the file's spec says 3"),
    ("experiment: spec not JSON", "experiment", _attr("spec", lambda t: t[:-1]),
     "spec attribute is not a spec"),
    ("experiment: spec a number", "experiment", _attr("spec", lambda t: 5), "spec attribute is not a spec"),
    ("experiment: spec with a billion runs", "experiment", _spec("spec", runs=10**9),
     "dimension 'run' has length 2, the file's spec says 1000000000"),
    ("experiment: spec unknown key", "experiment", _spec("spec", speed=1), "spec attribute is not a spec"),
    ("census: window_json dropped", "census", lambda ds: ds.drop_vars("window_json"),
     "no variable 'window_json'"),
    ("census: planner axis doubled", "census", lambda ds: ds.isel(planner=[0, 0]),
     "dimension 'planner' has length 2, the file's spec says 1"),
    ("census: bound as integers", "census", _var("bound", lambda v: v.fillna(0).astype(np.int32)),
     "variable 'bound' holds int32, not float64"),
    ("census: plan controls cut", "census", _var("plan_controls", lambda v: v.isel(h=0)),
     "variable 'plan_controls' has dimensions"),
    ("census: spec with a billion runs", "census", _spec("census_spec", runs=10**9),
     "dimension 'run' has length 2, the file's spec says 1000000000"),
    ("census: spec not JSON", "census", _attr("census_spec", lambda t: "{"),
     "census_spec attribute is not a spec"),
    ("census: spec without a planner", "census", _spec("census_spec", planner="nosuch"),
     "census_spec attribute is not a spec"),
    ("census: a certified window's JSON emptied", "census", _var("window_json", _first_done_text("")),
     "certified window (horizon 1, uavs 1, run 0, step 0, owner 0) has no window JSON"),
    ("census: a certified window's JSON cut", "census", _var("window_json", _first_done_text('{"format"')),
     "has no window JSON"),
    ("census: a certified window's JSON a list", "census", _var("window_json", _first_done_text("[1]")),
     "has no window JSON"),
]


def _one_error_line(err: str, path: Path, what: str) -> None:
    lines = [line for line in err.splitlines() if "error" in line]
    assert len(lines) == 1, err
    assert lines[0].startswith(f"minlp-track: error: {path}: ") and what in lines[0], err
    assert "Traceback" not in err and "nor a census file" not in err, err


@pytest.mark.parametrize(("kind", "damage", "what"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_a_damaged_file_is_refused_in_one_line_on_resume_and_plot(written, tmp_path, capsys, kind, damage,
                                                                   what):
    path = tmp_path / f"{kind}.nc"
    _write(damage(_load(written[kind])), path)
    capsys.readouterr()
    command = EXPERIMENT if kind == "experiment" else CENSUS
    assert main([*command, "--out", str(path)]) == 2  # resume
    _one_error_line(capsys.readouterr().err, path, what)
    assert main(["plot", str(path), "--out", str(tmp_path / "figs")]) == 2
    _one_error_line(capsys.readouterr().err, path, what)
    assert not (tmp_path / "figs").exists() or not any((tmp_path / "figs").iterdir())


@pytest.mark.parametrize("kind", ["experiment", "census"])
def test_the_written_files_are_whole(written, kind):
    """The checks accept what the writers write (and the damaged copies above differ only by the damage)."""
    ds = (experiment.check_results_file if kind == "experiment" else census.open_census)(written[kind])
    assert int(ds["done"].values.sum()) == 2


def _writers_dataset(kind: str) -> tuple[Any, Callable[[Any, Path], None]]:
    text = default_scenario_text()
    sc = scenario_from_dict(tomllib.loads(text))
    if kind == "experiment":
        spec = experiment.ExperimentSpec(uav_counts=(1, 2), runs=2, steps=2, seed=0)
        return experiment._empty_dataset(sc, text, spec), experiment._save
    cspec = census.CensusSpec(uav_counts=(1, 2), runs=2, steps=4, every=2, horizons=(1, 3), seed=0,
                              node_limit=5, compare=("aimed",))
    return census._empty_dataset(sc, text, cspec), census._save


@pytest.mark.parametrize("failed", [0, 3])
@pytest.mark.parametrize("kind", ["experiment", "census"])
def test_plot_of_a_file_with_nothing_finished_says_so(tmp_path, capsys, kind, failed):
    ds, save = _writers_dataset(kind)
    ds["error"].values.flat[:failed] = "RuntimeError: boom"
    path = tmp_path / "r.nc"
    save(ds, path)
    assert main(["plot", str(path), "--out", str(tmp_path / "figs")]) == 2
    what = "window" if kind == "census" else "run"
    _one_error_line(capsys.readouterr().err, path,
                    f"no finished {what} yet ({failed} failed): nothing to plot")


@pytest.mark.parametrize("kind", ["experiment", "census"])
def test_the_size_check_is_the_writers_layout(kind):
    """The cheap dimension check (done before the writer's dataset is built) is the writer's own."""
    ds, _ = _writers_dataset(kind)
    module: Any = experiment if kind == "experiment" else census
    attr = "spec" if kind == "experiment" else "census_spec"
    parse = experiment.spec_from_json if kind == "experiment" else census.census_spec_from_json
    sc = scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"]))
    assert module._sizes(sc, parse(ds.attrs[attr])) == dict(ds.sizes)


def test_a_damaged_census_is_named_as_a_census_not_as_no_experiment(written, tmp_path):
    path = tmp_path / "c.nc"
    _write(_load(written["census"]).drop_vars("gap"), path)
    assert census.is_census_file(path) and not experiment.is_results_file(path)
    with pytest.raises(ValueError, match=r"a census file whose layout .* no variable 'gap'"):
        census.open_census(path)
