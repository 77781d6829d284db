"""The census: certified gaps of the closed loop's windows, its file, resuming, failures, the CLI,
its figures, and a real multi-process Dask cluster giving the serial run's numbers."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from minlp_track.cli import main
from minlp_track.exact.branch_bound import branch_and_bound
from minlp_track.problem.objective import evaluate, no_information_objective
from minlp_track.problem.window import load_window, window_from_dict
from minlp_track.studies import census as census_mod
from minlp_track.studies.census import (
    CensusSpec,
    census_summary,
    census_table,
    open_census,
    run_census,
    window_file_name,
    windows_dir,
)
from minlp_track.world.scenario import default_scenario_text

#: A census small enough for a test: 1- and 2-UAV runs, windows at steps 0 and 3, H = 2.
TINY = CensusSpec(uav_counts=(1, 2), runs=1, steps=6, every=3, horizons=(2,), seed=3, node_limit=400,
                  save_above=0.0)
#: What may differ between two runs of the same census: the clocks.
CLOCKS = ("plan_wall_s", "bnb_wall_s")


@pytest.fixture(scope="module")
def tiny_census(tmp_path_factory):
    from minlp_track import default_scenario

    out = tmp_path_factory.mktemp("census") / "tiny.nc"
    run_census(default_scenario(), default_scenario_text(), TINY, out)
    return out


def _same_numbers(a, b) -> None:
    for name in a.data_vars:
        if name in CLOCKS:
            continue
        va, vb = a[name].values, b[name].values
        if va.dtype.kind in "fc":
            np.testing.assert_array_equal(va, vb, err_msg=name)
        else:
            assert (va.astype(str) == vb.astype(str)).all(), name


def test_every_window_is_certified_and_its_numbers_come_from_the_evaluator(tiny_census):
    ds = open_census(tiny_census)
    used = ds["done"].values.astype(bool)
    assert int(used.sum()) == (1 + 2) * 2  # every UAV's window at steps 0 and 3
    assert (ds["error"].values.astype(str) == "").all()
    for at in zip(*np.nonzero(used), strict=True):
        window = window_from_dict(json.loads(ds["window_json"].values[at]))
        n_u, h = window.n_uavs, window.horizon_steps
        assert ds["window_uavs"].values[at] == n_u and ds["window_targets"].values[at] == window.n_targets
        plan = ds["plan_controls"].values[(*at, 0)][:n_u, :h]
        ev = evaluate(window, plan)
        assert bool(ev.feasible[0]) == bool(ds["feasible"].values[(*at, 0)])
        assert float(ev.objective[0]) == ds["objective"].values[(*at, 0)]
        bound, f = ds["bound"].values[at], ds["objective"].values[(*at, 0)]
        assert bound <= ds["bnb_objective"].values[at] <= f  # the warm start is kept: never worse
        assert ds["gap"].values[(*at, 0)] == pytest.approx((f - bound) / f)
        assert 0.0 <= ds["excess"].values[(*at, 0)] <= ds["gap"].values[(*at, 0)] + 1e-12
        f0 = no_information_objective(window)
        assert ds["no_information"].values[at] == f0
        assert ds["reducible_left"].values[(*at, 0)] == pytest.approx((f - bound) / (f0 - bound))
        best = ds["bnb_controls"].values[at][:n_u, :h]
        assert float(evaluate(window, best).objective[0]) == ds["bnb_objective"].values[at]


def test_a_census_window_is_the_loops_window_and_its_bound_that_of_the_branch_and_bound(tiny_census):
    """The same window re-solved alone (saved JSON, same warm start, same node limit) gives the
    same bound: the census adds bookkeeping, not a different search."""
    ds = open_census(tiny_census)
    at = (0, 1, 0, 1, 1)  # the 2-UAV run, step 3, the second UAV's window
    name = window_file_name(2, 2, 0, 3, 1)
    saved = windows_dir(tiny_census) / name
    assert saved.is_file()  # save_above = 0: every window with a positive gap is saved
    window = load_window(saved)
    assert window.step == 3 and window.uavs[0].name == "U2"
    warm = ds["plan_controls"].values[(*at, 0)][:window.n_uavs, :window.horizon_steps]
    res, _ = branch_and_bound(window, math.inf, TINY.gap_tol, warm, max_nodes=TINY.node_limit)
    assert res.bound == ds["bound"].values[at]
    assert res.objective == ds["bnb_objective"].values[at]


def test_the_summary_counts_shares_of_windows(tiny_census):
    ds = open_census(tiny_census)
    rows = census_summary(ds)
    total = next(r for r in rows if r.window_uavs == 0)
    assert total.windows == 6
    gaps = ds["gap"].values[..., 0][ds["done"].values.astype(bool)]
    assert total.within[0] == pytest.approx(np.mean(gaps <= 0.01))
    assert total.worst_gap == pytest.approx(gaps.max())
    assert sum(r.windows for r in rows if r.window_uavs) == total.windows
    table = census_table(ds)
    assert "| 2 | heuristic | all | 6 |" in table and "proved > 50 % worse" in table


def test_resuming_computes_nothing_again_and_another_spec_is_refused(tiny_census, tmp_path, monkeypatch):
    from minlp_track import default_scenario

    copy = tmp_path / "resume.nc"
    copy.write_bytes(tiny_census.read_bytes())

    def boom(*args, **kwargs):
        raise AssertionError("a finished window was certified again")

    monkeypatch.setattr(census_mod, "census_run", boom)
    monkeypatch.setattr(census_mod, "census_window", boom)
    again = run_census(default_scenario(), default_scenario_text(), TINY, copy)
    _same_numbers(open_census(tiny_census), again)
    with pytest.raises(ValueError, match="another spec or scenario"):
        run_census(default_scenario(), default_scenario_text(), replace(TINY, node_limit=401), copy)


def test_a_failing_window_is_recorded_and_the_census_goes_on(tmp_path, monkeypatch):
    from minlp_track import default_scenario

    real = census_mod.census_window
    calls = []

    def flaky(window_dict, spec_json, seed, flown):
        calls.append(1)
        if len(calls) == 2:
            raise FloatingPointError("injected")
        return real(window_dict, spec_json, seed, flown)

    monkeypatch.setattr(census_mod, "census_window", flaky)
    spec = replace(TINY, uav_counts=(2,))
    ds = run_census(default_scenario(), default_scenario_text(), spec, tmp_path / "f.nc")
    errors = ds["error"].values.astype(str)
    assert (errors != "").sum() == 1 and "FloatingPointError: injected" in errors[errors != ""][0]
    assert int(ds["done"].values.sum()) == 3
    # resuming tries the failed window again (and only it)
    monkeypatch.setattr(census_mod, "census_window", real)
    calls.clear()
    again = run_census(default_scenario(), default_scenario_text(), spec, tmp_path / "f.nc")
    assert int(again["done"].values.sum()) == 4 and (again["error"].values.astype(str) == "").all()


def test_spec_names_the_bad_field():
    with pytest.raises(ValueError, match="node_limit, time_limit_s"):
        replace(TINY, time_limit_s=5.0)
    with pytest.raises(ValueError, match="every"):
        replace(TINY, every=0)
    with pytest.raises(ValueError, match="compare"):
        replace(TINY, compare=("heuristic",))
    with pytest.raises(ValueError, match="planner = 'fast'"):
        replace(TINY, planner="fast")
    with pytest.raises(ValueError, match="save_above"):
        replace(TINY, save_above=math.nan)


@pytest.mark.parametrize(("argv", "message"), [
    (["--every", "7", "--steps", "6"], "--every 7: must be <= --steps 6"),
    (["--uavs", "1-6"], "--uavs 6: the scenario defines only 5 UAVs"),
    (["--node-limit", "5", "--time-limit", "3"], "not allowed with argument"),
    (["--compare", "heuristic"], "names the flown --planner heuristic"),
    (["--compare", "fast"], "--compare 'fast'"),
    (["--horizon", "0"], "--horizon '0': must be >= 1"),
    (["--save-above", "-1"], "--save-above '-1'"),
])
def test_census_command_refuses_bad_input_before_any_work(argv, message, tmp_path, capsys):
    code = main(["census", *argv, "--out", str(tmp_path / "c.nc")])
    assert code == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "c.nc").exists()


def test_census_command_out_must_be_netcdf(tmp_path, capsys):
    assert main(["census", "--out", str(tmp_path / "c.csv")]) == 2
    assert "--out" in capsys.readouterr().err


def test_census_command_and_its_figures(tmp_path, capsys):
    out = tmp_path / "c.nc"
    code = main(["census", "--uavs", "1", "--runs", "1", "--steps", "4", "--every", "2", "--horizon", "1",
                 "--node-limit", "200", "--seed", "1", "--out", str(out)])
    assert code == 0
    printed = capsys.readouterr().out
    assert "| 1 | heuristic | all | 2 |" in printed and f"wrote {out}" in printed
    assert main(["plot", str(out), "--out", str(tmp_path / "fig")]) == 0
    names = sorted(p.name for p in (tmp_path / "fig").iterdir())
    assert names == ["census_gap_distribution.png", "census_gap_vs_controls.png", "census_worst_windows.png"]


def _start(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=log.open("wb"),
                            stderr=subprocess.STDOUT, env={**os.environ, "PYTHONUNBUFFERED": "1"})


def _address(scheduler_file: Path, proc: subprocess.Popen[bytes], timeout_s: float = 60.0) -> str:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if scheduler_file.is_file():
            try:
                return str(json.loads(scheduler_file.read_text())["address"])
            except (ValueError, KeyError):
                pass  # being written
        assert proc.poll() is None, "the dask scheduler exited"
        time.sleep(0.2)
    raise AssertionError("the dask scheduler did not start")


@pytest.mark.slow
def test_a_real_dask_cluster_gives_the_serial_numbers(tiny_census, tmp_path):
    """A scheduler and two worker processes on the loopback address, started as a user would;
    the census through ``--scheduler`` equals the serial run's (node-limited: reproducible)."""
    pytest.importorskip("dask.distributed")
    sched_file = tmp_path / "scheduler.json"
    procs = [_start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                     "--scheduler-file", str(sched_file)], tmp_path / "scheduler.log")]
    try:
        address = _address(sched_file, procs[0])
        for k in range(2):
            procs.append(_start(["worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
                                 "--host", "127.0.0.1", "--name", f"w{k}"], tmp_path / f"worker{k}.log"))
        from dask.distributed import Client

        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=120)
        out = tmp_path / "dask.nc"
        s = TINY
        code = main(["census", "--uavs", "1,2", "--runs", str(s.runs), "--steps", str(s.steps),
                     "--every", str(s.every), "--horizon", "2", "--seed", str(s.seed), "--node-limit",
                     str(s.node_limit), "--save-above", "0", "--scheduler", address, "--out", str(out)])
        assert code == 0
        _same_numbers(open_census(tiny_census), open_census(out))
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs[::-1]:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()


def test_a_scheduler_that_does_not_answer_is_a_clear_error(tmp_path, capsys, monkeypatch):
    pytest.importorskip("dask.distributed")
    monkeypatch.setattr("minlp_track.loop.dist.SCHEDULER_TIMEOUT_S", 1.0)
    code = main(["census", "--uavs", "1", "--runs", "1", "--steps", "2", "--every", "1", "--horizon", "1",
                 "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path / "c.nc")])
    assert code == 2
    assert "--scheduler tcp://127.0.0.1:9: no Dask scheduler answered" in capsys.readouterr().err


def test_ctrl_c_keeps_the_finished_windows_and_the_same_command_resumes(tmp_path, monkeypatch):
    import minlp_track.exact.branch_bound as exact
    from minlp_track import default_scenario
    from minlp_track.core import status as results

    real_bb = exact.branch_and_bound
    calls = []

    def interrupted_second(window, *args, **kwargs):  # the B&B returns "interrupted" on Ctrl-C
        calls.append(1)
        res, trace = real_bb(window, *args, **kwargs)
        if len(calls) == 2:
            res = replace(res, termination=results.TerminationCondition.INTERRUPTED)
        return res, trace

    monkeypatch.setattr(exact, "branch_and_bound", interrupted_second)
    out = tmp_path / "i.nc"
    with pytest.raises(KeyboardInterrupt):
        run_census(default_scenario(), default_scenario_text(), TINY, out)
    saved = open_census(out)
    assert int(saved["done"].values.sum()) == 1  # the first window, not the interrupted one
    assert (saved["termination"].values.astype(str) != "interrupted").all()
    monkeypatch.setattr(exact, "branch_and_bound", real_bb)
    again = run_census(default_scenario(), default_scenario_text(), TINY, out)
    assert int(again["done"].values.sum()) == 6


def test_every_variable_of_the_file_says_what_it_holds(tiny_census):
    ds = open_census(tiny_census)
    assert set(ds.data_vars) == set(census_mod.VARIABLES)
    assert all(ds[name].attrs.get("description") for name in ds.data_vars)


def test_several_horizons_a_time_limit_and_a_compared_planner(tmp_path, capsys):
    out = tmp_path / "h.nc"
    code = main(["census", "--uavs", "2", "--runs", "1", "--steps", "2", "--every", "1", "--horizon", "1,2",
                 "--time-limit", "0.5", "--planner", "aimed", "--compare", "heuristic",
                 "--evaluations", "200", "--out", str(out)])
    assert code == 0
    ds = open_census(out)
    assert list(ds["horizon"].values) == [1, 2] and list(ds["planner"].values) == ["aimed", "heuristic"]
    assert int(ds["done"].values.sum()) == 2 * 2 * 2  # horizons x steps x UAVs
    stops = set(ds["termination"].values[ds["done"].values.astype(bool)])
    assert stops <= {"optimal", "gap limit", "time limit"}
    assert (ds["evaluations"].values[ds["done"].values.astype(bool)] <= 200).all()
    table = capsys.readouterr().out
    assert "| 1 | aimed | all | 4 |" in table and "| 2 | heuristic | all | 4 |" in table
    assert main(["plot", str(out), "--out", str(tmp_path / "fig")]) == 0
