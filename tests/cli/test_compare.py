"""``minlp-track compare``: the table, the file (planner dimension, pairing, stored metrics equal
to a fresh recomputation), resuming, a different spec refused, a failing outside planner recorded
while the rest goes on, bad input in one line naming the option, and the plot."""

from __future__ import annotations

import shutil
import sys
import uuid
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from minlp_track.cli import main
from minlp_track.studies import compare as cmp
from minlp_track.studies.compare import CompareSpec, compare_spec_from_json, open_compare

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "tests" / "data" / "outside_planners.py"
TINY = ["--uavs", "1-2", "--runs", "2", "--steps", "3", "--starts", "2", "--evaluations", "100"]


@pytest.fixture(scope="module")
def flown(tmp_path_factory) -> tuple[Path, str]:
    """heuristic against aimed, 1-2 UAVs, 2 runs of 3 steps: the file and what the command printed."""
    import contextlib
    import io

    out = tmp_path_factory.mktemp("compare") / "c.nc"
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        assert main(["compare", "--planners", "heuristic,aimed", *TINY, "--out", str(out)]) == 0
    return out, text.getvalue()


def test_the_table_names_every_uav_count_planner_and_metric(flown):
    _, printed = flown
    assert "1 UAV: difference = planner − heuristic" in printed and "2 UAVs: difference" in printed
    assert "negative = better than heuristic" in printed
    assert printed.count("| planner | runs done | metric | mean | difference [95 % CI] |") == 2
    for label in ("paper's metric at the end (m⁴)", "lost tracks at the end",
                  "mean log10 metric over the run", "time per plan"):
        assert printed.count(f"| {label} |") == 4  # 2 planners x 2 UAV counts
    assert printed.count("| aimed | 2 |") == 2 and printed.count("| heuristic | 2 |") == 2
    assert "wrote " in printed and "8 of 8 runs done, 0 failed" in printed


def test_the_file_pairs_the_planners_on_the_same_runs(flown):
    out, _ = flown
    ds = open_compare(out)
    assert ds["planner"].values.tolist() == ["heuristic", "aimed"]
    assert dict(ds.sizes) == {"planner": 2, "uavs": 2, "run": 2, "target": 6, "step": 4, "plan_step": 3,
                              "uav": 2, "xy": 2}
    assert ds["done"].values.all() and not (ds["error"].values.astype(str) != "").any()
    starts = ds["uav_xy_m"].values[..., 0, :]  # (planner, uavs, run, uav, xy) at step 0
    np.testing.assert_array_equal(starts[0], starts[1])
    assert not np.array_equal(ds["uav_xy_m"].values[0], ds["uav_xy_m"].values[1])  # then they differ
    spec = compare_spec_from_json(ds.attrs["compare_spec"])
    assert spec.planners == ("heuristic", "aimed") and spec.runs == 2 and spec.steps == 3
    assert "planner_source" not in ds.attrs  # no outside planner
    assert np.isfinite(ds["plan_time_s"].values).all() and (ds["plan_time_s"].values > 0).all()


def test_two_planners_fly_from_the_same_starts_with_the_same_truth(scenario):
    from minlp_track.loop.planners import make_planner
    from minlp_track.loop.simulation import simulate

    runs = [simulate(scenario, 2, 3, 1234, make_planner(p, 2, 100), random_starts=True)
            for p in ("heuristic", "aimed")]
    a, b = runs
    np.testing.assert_array_equal(a.uav_xy_m[:, 0], b.uav_xy_m[:, 0])
    np.testing.assert_array_equal(a.uav_heading_rad[:, 0], b.uav_heading_rad[:, 0])
    np.testing.assert_array_equal(a.target_xy_m, b.target_xy_m)
    assert not np.array_equal(a.uav_xy_m, b.uav_xy_m)  # the planners did fly differently


def test_stored_metrics_equal_a_fresh_recomputation_of_one_run(flown, scenario):
    from minlp_track.loop.planners import make_planner
    from minlp_track.loop.simulation import simulate
    from minlp_track.studies.experiment import paper_metric
    from minlp_track.studies.paired import METRICS, run_summaries

    out, _ = flown
    ds = open_compare(out)
    spec = compare_spec_from_json(ds.attrs["compare_spec"])
    p, c, r = 1, 1, 1  # aimed, 2 UAVs, run 1
    seed = int(ds["run_seed"].values[c, r])
    run = simulate(scenario, 2, spec.steps, seed, make_planner("aimed", spec.starts, spec.evaluations),
                   random_starts=True)
    metric = paper_metric(run.det_uav, spec.large_det_m4)
    np.testing.assert_array_equal(ds["min_det"].values[p, c, r], metric)
    np.testing.assert_array_equal(ds["uav_xy_m"].values[p, c, r], run.uav_xy_m)
    fresh = run_summaries(metric, ds["plan_wall_s"].values[p, c, r], spec.large_det_m4)
    for name in METRICS:  # plan times are the stored ones (wall times differ between runs)
        np.testing.assert_allclose(ds[name].values[p, c, r], fresh[name])
    end = metric[:, -1]
    assert ds["lost_fraction"].values[p, c, r] == pytest.approx(
        np.mean(np.isnan(end) | (end == spec.large_det_m4)))


def test_resuming_skips_done_runs_and_another_spec_is_refused(flown, monkeypatch, capsys, tmp_path):
    out, _ = flown
    copy = tmp_path / "c.nc"
    shutil.copy(out, copy)
    calls = []
    monkeypatch.setattr(cmp, "compare_run_one", lambda *a: calls.append(a))
    assert main(["compare", "--planners", "heuristic,aimed", *TINY, "--out", str(copy)]) == 0
    assert calls == [] and "8 of 8 runs done" in capsys.readouterr().out
    assert main(["compare", "--planners", "heuristic,aimed", *TINY[:-2], "--evaluations", "90",
                 "--out", str(copy)]) == 2
    err = capsys.readouterr().err
    assert f"{copy}: holds a comparison with another spec or scenario" in err and calls == []


def test_plot_draws_the_paired_differences(flown, tmp_path, capsys):
    out, _ = flown
    assert main(["plot", str(out), "--out", str(tmp_path / "figs")]) == 0
    drawn = tmp_path / "figs" / "compare_differences.png"
    assert drawn.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f"wrote {drawn}" in capsys.readouterr().out


def test_a_failing_outside_planner_is_recorded_and_the_rest_goes_on(tmp_path, monkeypatch, capsys):
    name = f"outside_{uuid.uuid4().hex[:8]}"
    shutil.copy(SOURCE, tmp_path / f"{name}.py")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", ".", str(tmp_path))])
    try:
        planner = f"{name}:RaisesForTheSecondUav"  # fails in every 2-UAV run
        status = main(["compare", "--planners", f"heuristic,{planner}", "--uavs", "1-2", "--runs", "1",
                       "--steps", "2", "--starts", "2", "--evaluations", "60", "--out", "f.nc"])
    finally:
        sys.modules.pop(name, None)
    captured = capsys.readouterr()
    assert status == 1
    assert f"run 0 with 2 UAV(s), planner {planner}, failed: PlannerFailure: planner {planner} at step 0, " \
           "UAV U2" in captured.err
    assert "3 of 4 runs done, 1 failed" in captured.out
    ds = xr.open_dataset(tmp_path / "f.nc", engine="scipy").load()
    assert ds["done"].values.tolist() == [[[1], [1]], [[1], [0]]]
    assert f'"full_name": "{planner}"' in ds.attrs["planner_source"] and '"version": "2.5"' in ds.attrs[
        "planner_source"]


@pytest.mark.parametrize(("argv", "message"), [
    (["--planners", "heuristic"], "--planners 'heuristic': name at least two planners"),
    (["--planners", "aimed,aimed"], "--planners 'aimed,aimed': names aimed twice"),
    (["--planners", "heuristic,greedy"], "--planners 'heuristic,greedy': 'greedy' is no planner"),
    (["--planners", "heuristic,aimed", "--uavs", "1-6"], "--uavs 6: the scenario defines only 5 UAVs"),
    (["--planners", "heuristic,no_such_module_x:P"], "--planners 'no_such_module_x:P': module"),
    (["--planners", "heuristic,aimed", "--exact-time-limit", "2"], "--exact-time-limit: applies only"),
])
def test_bad_input_is_one_line_naming_the_option(argv, message, tmp_path, capsys):
    assert main(["compare", *argv, "--runs", "1", "--steps", "1", "--out", str(tmp_path / "x.nc")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert message in err[-1] and not (tmp_path / "x.nc").exists()


def test_the_spec_checks_its_planners():
    with pytest.raises(ValueError, match="at least two"):
        CompareSpec(("heuristic",), (1,), 1, 1, 0)
    with pytest.raises(ValueError, match="names 'aimed' twice"):
        CompareSpec(("aimed", "heuristic", "aimed"), (1,), 1, 1, 0)
    with pytest.raises(ValueError, match="'nope'"):
        CompareSpec(("heuristic", "nope"), (1,), 1, 1, 0)
    with pytest.raises(ValueError, match="integration"):
        CompareSpec(("heuristic", "aimed"), (1,), 1, 1, 0, integration="euler")
    with pytest.raises(ValueError, match="plan_time_limit_s"):
        CompareSpec(("heuristic", "aimed"), (1,), 1, 1, 0, plan_time_limit_s=1.0)
    spec = CompareSpec(("heuristic", "aimed"), (1, 2), 3, 4, 5, integration="kalman-bucy")
    assert compare_spec_from_json(spec.to_json()) == spec


@pytest.mark.slow
def test_a_local_dask_cluster_gives_the_serial_numbers(scenario, tmp_path):
    pytest.importorskip("dask.distributed")
    from minlp_track.studies.compare import run_compare
    from minlp_track.world.scenario import default_scenario_text

    spec = CompareSpec(("heuristic", "aimed"), (1,), 2, 2, 9, starts=2, evaluations=60)
    serial = run_compare(scenario, default_scenario_text(), spec, tmp_path / "a.nc")
    dask = run_compare(scenario, default_scenario_text(), spec, tmp_path / "b.nc", workers=1)
    np.testing.assert_array_equal(serial["min_det"].values, dask["min_det"].values)
    np.testing.assert_array_equal(serial["uav_xy_m"].values, dask["uav_xy_m"].values)
    assert dask["done"].values.all()
