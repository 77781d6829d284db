"""The experiment: file, dimensions, attributes, figures, resuming, reproducibility, failures, Dask."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from minlp_track.cli import main
from minlp_track.studies import experiment as exp
from minlp_track.studies.experiment import ExperimentSpec, paper_metric, run_experiment
from minlp_track.world.scenario import default_scenario_text

SPEC = ExperimentSpec(uav_counts=(1, 2), runs=2, steps=3, seed=5, starts=3, evaluations=100)


def test_paper_metric_counts_only_informed_uavs_and_large_after_a_drop():
    nan = np.nan
    det = np.array([[[nan, 10.0, 8.0, nan, nan]],  # UAV 0: tracks steps 1-2, then drops
                    [[nan, nan, 20.0, 30.0, nan]]])  # UAV 1: steps 2-3
    out = paper_metric(det, large_det=1e9)
    np.testing.assert_array_equal(out[0], [nan, 10.0, 8.0, 30.0, 1e9])


@pytest.mark.slow
def test_tiny_experiment_end_to_end(scenario, tmp_path):
    out = tmp_path / "r.nc"
    ds = run_experiment(scenario, default_scenario_text(), SPEC, out)
    assert int(ds["done"].sum()) == 4
    with xr.open_dataset(out, engine="scipy") as f:
        assert dict(f.sizes) == {"uavs": 2, "run": 2, "target": 6, "step": 4, "uav": 2, "xy": 2, "xy2": 2}
        assert json.loads(f.attrs["spec"])["runs"] == 2 and "RECONSTRUCTION" in f.attrs["scenario_toml"]
        assert "numpy" in json.loads(f.attrs["versions"])
        assert np.isfinite(f["min_det"].values).any()
        assert np.all(f["building_entries"].values == 0)
        seeds = f["run_seed"].values
    assert len(set(seeds.ravel())) == 4  # independent streams per run
    assert main(["plot", str(out), "--out", str(tmp_path / "figs")]) == 0
    names = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert "fig2_scenario.png" in names and "fig9_all_targets.png" in names and len(names) == 9
    assert (tmp_path / "figs" / "run_animation.gif").read_bytes()[:4] == b"GIF8"


@pytest.mark.slow
def test_resuming_skips_finished_runs_and_same_seed_same_contents(scenario, tmp_path, monkeypatch):
    out = tmp_path / "r.nc"
    run_experiment(scenario, default_scenario_text(), SPEC, out)
    first = xr.open_dataset(out, engine="scipy").load()
    calls = []
    real = exp.run_one
    monkeypatch.setattr(exp, "run_one", lambda *a: calls.append(a) or real(*a))
    run_experiment(scenario, default_scenario_text(), SPEC, out)
    assert calls == []  # everything was done
    other = tmp_path / "again.nc"
    run_experiment(scenario, default_scenario_text(), SPEC, other)
    second = xr.open_dataset(other, engine="scipy").load()
    xr.testing.assert_identical(first.drop_attrs(), second.drop_attrs())
    with pytest.raises(ValueError, match="another spec"):
        run_experiment(scenario, default_scenario_text(), ExperimentSpec((1,), 1, 3, 6), out)


def test_a_failing_run_is_recorded_and_the_sweep_goes_on(scenario, tmp_path, monkeypatch):
    real = exp.run_one

    def flaky(toml, spec, n, seed):
        if n == 2:
            raise RuntimeError("boom")
        return real(toml, spec, n, seed)

    monkeypatch.setattr(exp, "run_one", flaky)
    ds = run_experiment(scenario, default_scenario_text(), SPEC, tmp_path / "r.nc")
    assert ds["done"].values.tolist() == [[1, 1], [0, 0]]
    assert "RuntimeError: boom" in str(ds["error"].values[1, 0])
    monkeypatch.setattr(exp, "run_one", real)
    ds = run_experiment(scenario, default_scenario_text(), SPEC, tmp_path / "r.nc")  # resume retries
    assert int(ds["done"].sum()) == 4


@pytest.mark.slow
def test_dask_local_cluster_on_loopback_gives_the_same_numbers(scenario, tmp_path):
    pytest.importorskip("dask.distributed")
    spec = ExperimentSpec(uav_counts=(1,), runs=2, steps=2, seed=9, starts=2, evaluations=60)
    serial = run_experiment(scenario, default_scenario_text(), spec, tmp_path / "a.nc")
    dask = run_experiment(scenario, default_scenario_text(), spec, tmp_path / "b.nc", workers=2)
    np.testing.assert_array_equal(serial["min_det"].values, dask["min_det"].values)


def test_experiment_command_and_bad_input(tmp_path, capsys):
    out = tmp_path / "r.nc"
    assert main(["experiment", "--uavs", "1", "--runs", "1", "--steps", "2", "--starts", "2",
                 "--evaluations", "50", "--out", str(out)]) == 0
    assert "1 of 1 runs done, 0 failed" in capsys.readouterr().out
    assert main(["experiment", "--uavs", "0-2", "--out", str(out)]) == 2
    assert "UAV counts must be >= 1" in capsys.readouterr().err
    assert main(["experiment", "--uavs", "1-9", "--runs", "1", "--steps", "2", "--out",
                 str(tmp_path / "x.nc")]) == 2
    assert "defines 5 UAVs" in capsys.readouterr().err
    assert not (tmp_path / "x.nc").exists()
    assert main(["plot", str(tmp_path / "none.nc"), "--out", str(tmp_path)]) == 2
    assert Path(out).exists()


def test_a_failed_run_prints_its_reason_and_the_command_says_so(tmp_path, capsys, monkeypatch):
    def broken(toml, spec, n, seed):
        raise RuntimeError("the radar fell off")

    monkeypatch.setattr(exp, "run_one", broken)
    assert main(["experiment", "--uavs", "1", "--runs", "2", "--steps", "2", "--starts", "2",
                 "--evaluations", "50", "--out", str(tmp_path / "r.nc")]) == 1
    captured = capsys.readouterr()
    assert "run 0 with 1 UAV(s) failed: RuntimeError: the radar fell off" in captured.err
    assert "run 1 with 1 UAV(s) failed" in captured.err and "2 failed" in captured.out


def test_stale_temporaries_of_a_killed_write_are_removed_on_start(scenario, tmp_path):
    from minlp_track.core.fileio import stale_temporaries

    out = tmp_path / "r.nc"
    stale = tmp_path / ".r.nc.ab12_XYZ.nc"  # what atomic_path leaves when killed mid-write
    stale.write_bytes(b"half")
    keep = [tmp_path / ".r.nc.notmine", tmp_path / "other.nc", tmp_path / ".s.nc.ab12_XYZ.nc"]
    for p in keep:
        p.write_bytes(b"x")
    assert stale_temporaries(out) == [stale]
    run_experiment(scenario, default_scenario_text(), ExperimentSpec((1,), 1, 1, 3, starts=2, evaluations=40),
                   out)
    assert not stale.exists() and all(p.exists() for p in keep) and out.exists()
