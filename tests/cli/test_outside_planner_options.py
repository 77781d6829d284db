"""Outside planners on the command line: one line naming the option and the value for each way a
name gives no planner, an outside planner flying simulate and certified by a census beside the
heuristic (every stored number re-checked with the evaluator), a compared planner's failures
recorded per window, and docs/planners.md's worked example run as the page shows it."""

from __future__ import annotations

import json
import shlex
import shutil
import sys
import uuid
from pathlib import Path

import numpy as np
import pytest

from minlp_track.cli import main
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import window_from_dict
from minlp_track.studies.census import open_census

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "tests" / "data" / "outside_planners.py"
PAGE = ROOT / "docs" / "planners.md"
TINY = ["--uavs", "1-2", "--runs", "1", "--steps", "4", "--every", "3", "--horizon", "2",
        "--node-limit", "200", "--starts", "2", "--evaluations", "100"]


@pytest.fixture
def outside(tmp_path, monkeypatch) -> str:
    """tests/data/outside_planners.py under a fresh module name in the working folder (as a user's
    file beside the command: the current folder is searched)."""
    name = f"outside_{uuid.uuid4().hex[:8]}"
    shutil.copy(SOURCE, tmp_path / f"{name}.py")
    (tmp_path / f"broken_{name}.py").write_text("import no_such_module_here\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", ".", str(tmp_path))])
    yield name
    for m in (name, f"broken_{name}"):
        sys.modules.pop(m, None)


ERRORS = [
    ("broken_{m}:X", "module 'broken_{m}' does not import: ModuleNotFoundError: No module named "
                     "'no_such_module_here'"),
    ("{m}:missing", "module '{m}' has no attribute 'missing'"),
    ("{m}:NoPlan", "not a planner: its instance (NoPlan) lacks a method 'plan(window, rng)'"),
    ("{m}:broken_factory", "the factory raised RuntimeError: no licence when called with no arguments"),
]


@pytest.mark.parametrize(("value", "reason"), ERRORS)
@pytest.mark.parametrize("command", [
    ["simulate", "--steps", "2"],
    ["experiment", "--uavs", "1", "--runs", "1", "--steps", "2", "--out", "x.nc"],
    ["census", *TINY, "--out", "x.nc"],
])
def test_a_name_that_gives_no_planner_is_one_line_before_any_work(outside, value, reason, command, capsys):
    value = value.format(m=outside)
    assert main([*command, "--planner", value]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"minlp-track: error: --planner {value!r}: {reason.format(m=outside)}"
    assert not Path("x.nc").exists()


def test_compare_names_the_option(outside, capsys):
    assert main(["census", *TINY, "--compare", f"aimed,{outside}:missing", "--out", "x.nc"]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"minlp-track: error: --compare '{outside}:missing': module '{outside}' has no "
                   "attribute 'missing'")
    assert main(["census", *TINY, "--compare", "nope", "--out", "x.nc"]) == 2
    assert "--compare 'nope': 'nope' is no planner: it must be one of heuristic" in capsys.readouterr().err


def test_an_outside_planner_flies_simulate_and_its_failure_is_one_line(outside, tmp_path, capsys):
    assert main(["simulate", "--uavs", "2", "--steps", "3", "--planner", f"{outside}:Straight", "--quiet",
                 "--json", "run.json"]) == 0
    run = json.loads((tmp_path / "run.json").read_text(encoding="utf-8"))
    assert f"{outside}:Straight 2.5" in run["settings"]["planner"]
    capsys.readouterr()
    argv = ["simulate", "--uavs", "2", "--steps", "3", "--planner", f"{outside}:WrongShape", "--quiet"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"minlp-track: error: --planner {outside}:WrongShape: planner {outside}:WrongShape "
                          "at step 0, UAV U1: controls of shape (1, 1, 2), the window's is (1, ")
    assert len(err.splitlines()) == 1


def _recheck(ds) -> int:
    """Every stored plan of every certified window re-evaluated: objective and feasibility as stored."""
    done = ds["done"].values.astype(bool)
    for at in zip(*np.nonzero(done), strict=True):
        window = window_from_dict(json.loads(ds["window_json"].values[at]))
        n_u, h = window.n_uavs, window.horizon_steps
        for p in range(ds.sizes["planner"]):
            ev = evaluate(window, ds["plan_controls"].values[(*at, p)][:n_u, :h])
            assert float(ev.objective[0]) == ds["objective"].values[(*at, p)]
            assert bool(ev.feasible[0]) == bool(ds["feasible"].values[(*at, p)])
        assert ds["bound"].values[at] <= ds["objective"].values[at].min() + 1e-9
    return int(done.sum())


def test_a_census_certifies_an_outside_planner_beside_the_heuristic(outside, capsys):
    # (flown here: the heuristic; flying straight would enter a building. The worked example below
    # flies an outside planner in a census.)
    name = f"{outside}:Boasts"  # it claims -1e9: the evaluator's numbers are stored
    assert main(["census", *TINY, "--compare", name, "--out", "c.nc"]) == 0
    out = capsys.readouterr().out
    assert f"| 2 | {name} | all | 6" in out and "| 2 | heuristic | all | 6 |" in out
    ds = open_census(Path("c.nc"))
    assert list(ds["planner"].values) == ["heuristic", name]
    assert _recheck(ds) == 6
    assert json.loads(ds.attrs["planner_source"]) == {
        name: {"full_name": name, "version": "2.5", "entry_point": ""}}


def test_a_compared_planner_that_fails_fails_its_windows_and_the_census_goes_on(outside, capsys):
    name = f"{outside}:RaisesForTheSecondUav"
    assert main(["census", *TINY, "--compare", name, "--out", "c.nc"]) == 1
    err = capsys.readouterr().err
    assert f"planner {name} at step 0, UAV U2: raised ZeroDivisionError: second UAV" in err
    ds = open_census(Path("c.nc"))
    errors = ds["error"].values.astype(str)
    failed = errors != ""
    assert int(failed.sum()) == 2  # U2's windows at steps 0 and 3 of the 2-UAV run
    assert all("PlannerFailure" in e for e in errors[failed])
    assert _recheck(ds) == 4  # the windows of U1 (1-UAV and 2-UAV runs) are certified


def _worked_example() -> tuple[str, list[str], list[str]]:
    """docs/planners.md's planner (the python block that starts ``# randsearch.py``), its census
    command line and the table the page shows."""
    text = PAGE.read_text(encoding="utf-8")
    code = text.split("```python\n# randsearch.py", 1)[1].split("```", 1)[0]
    command = next(line for line in text.splitlines() if line.startswith("minlp-track census --planner rand"))
    shown = text.split(command, 1)[1].split("```text\n", 1)[1].split("```", 1)[0]
    return "# randsearch.py" + code, shlex.split(command)[1:], shown.splitlines()


def _without_times(lines: list[str]) -> list[str]:
    """The table's rows without their last cell (the median plan time differs between machines)."""
    return [line.rsplit("|", 2)[0] if line.startswith("| 3 |") else line for line in lines]


def _run_page_command(code: str, argv: list[str], folder: Path, monkeypatch, capsys) -> list[str]:
    """The page's command, run in ``folder`` beside the page's planner (``randsearch.py``) as a
    user runs it; the lines it printed."""
    (folder / "randsearch.py").write_text(code, encoding="utf-8")
    monkeypatch.chdir(folder)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", ".", str(folder))])
    try:
        assert main(argv) == 0
    finally:
        sys.modules.pop("randsearch", None)
    return capsys.readouterr().out.strip().splitlines()


def test_the_worked_example_gives_the_pages_numbers(tmp_path, monkeypatch, capsys):
    code, argv, shown = _worked_example()
    printed = _run_page_command(code, argv, tmp_path, monkeypatch, capsys)
    assert _without_times(printed) == _without_times(shown)
    ds = open_census(tmp_path / "randsearch.nc")
    assert _recheck(ds) == 12
    assert json.loads(ds.attrs["planner_source"])["randsearch:RandomSearch"]["version"] == "0.1"


def _compare_example() -> tuple[list[str], list[str]]:
    """docs/planners.md's compare command line for the worked example and the tables it shows."""
    text = PAGE.read_text(encoding="utf-8")
    command = next(line for line in text.splitlines()
                   if line.startswith("minlp-track compare --planners heuristic,randsearch"))
    shown = text.split(command, 1)[1].split("```text\n", 1)[1].split("```", 1)[0]
    return shlex.split(command)[1:], shown.splitlines()


def _without_plan_times(lines: list[str]) -> list[str]:
    """A comparison's tables without the time-per-plan rows (times differ between machines)."""
    return [line for line in lines if not line.startswith("| | | time per plan")]


def test_the_worked_example_compares_in_the_loop_as_the_page_shows(tmp_path, monkeypatch, capsys):
    import xarray as xr

    code, _, _ = _worked_example()
    argv, shown = _compare_example()
    printed = _run_page_command(code, argv, tmp_path, monkeypatch, capsys)
    assert _without_plan_times(printed) == _without_plan_times(shown)
    assert sum(line.startswith("| | | time per plan") for line in printed) == 4
    with xr.open_dataset(tmp_path / "randcompare.nc", engine="scipy") as ds:
        assert json.loads(ds.attrs["planner_source"])["randsearch:RandomSearch"]["version"] == "0.1"


def test_on_dask_the_workers_import_the_planner_and_a_worker_that_cannot_fails_the_run(
        outside, tmp_path, monkeypatch, capsys):
    """A local cluster's workers import the module from the current folder, as the command does; a
    worker without the module (deleted once the command has checked it) fails the run with the
    import error, recorded, and the census ends (no hang)."""
    pytest.importorskip("distributed")
    from minlp_track.studies import census as census_mod

    assert main(["census", *TINY, "--compare", f"{outside}:Straight", "--workers", "1", "--out", "a.nc"]) == 0
    assert _recheck(open_census(Path("a.nc"))) == 6
    capsys.readouterr()

    gone = f"gone_{outside}"
    shutil.copy(SOURCE, tmp_path / f"{gone}.py")
    checked = census_mod.planner_source

    def check_then_delete(name: str):
        source = checked(name)
        if name.startswith(gone):
            (tmp_path / f"{gone}.py").unlink()
            shutil.rmtree(tmp_path / "__pycache__", ignore_errors=True)
        return source

    monkeypatch.setattr(census_mod, "planner_source", check_then_delete)
    try:
        argv = ["census", *TINY, "--planner", f"{gone}:Straight", "--workers", "1", "--out", "b.nc"]
        assert main(argv) == 1
    finally:
        sys.modules.pop(gone, None)
    err = capsys.readouterr().err
    assert f"PlannerLoadError: planner = '{gone}:Straight': module '{gone}' does not import: " \
           f"ModuleNotFoundError: No module named '{gone}'" in err
    ds = open_census(Path("b.nc"))
    errors = ds["error"].values.astype(str)
    assert not ds["done"].values.any() and int((errors != "").sum()) == 6  # both runs' windows
    assert all("does not import" in e for e in errors[errors != ""])


def test_the_plan_time_limit_fails_slow_plans_and_is_refused_without_an_outside_planner(outside, capsys):
    assert main(["census", *TINY, "--compare", f"{outside}:Sleeps", "--plan-time-limit", "0.001",
                 "--out", "c.nc"]) == 1
    errors = open_census(Path("c.nc"))["error"].values.astype(str)
    failed = errors[errors != ""]
    assert failed.size == 6 and all("the limit per plan is 0.001 s" in e for e in failed)
    capsys.readouterr()
    assert main(["simulate", "--steps", "1", "--plan-time-limit", "3"]) == 2
    assert capsys.readouterr().err.strip() == ("minlp-track: error: --plan-time-limit: applies only to an "
                                               "outside planner (module:attribute or an entry point's name)")


def test_an_entry_points_name_is_a_planner_on_the_command_line(outside, tmp_path, monkeypatch, capsys):
    dist = tmp_path / "cli_planners_dist-0.3.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: cli-planners-dist\nVersion: 0.3\n",
                                   encoding="utf-8")
    (dist / "entry_points.txt").write_text(f"[minlp_track.planners]\nstraight-cli = {outside}:Straight\n",
                                           encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert main(["census", *TINY, "--compare", "straight-cli", "--out", "c.nc"]) == 0
    ds = open_census(Path("c.nc"))
    assert list(ds["planner"].values) == ["heuristic", "straight-cli"]
    assert _recheck(ds) == 6
    assert json.loads(ds.attrs["planner_source"]) == {
        "straight-cli": {"full_name": f"{outside}:Straight", "version": "2.5", "entry_point": "straight-cli"}}
    capsys.readouterr()
    assert main(["census", *TINY, "--compare", "straight-clj", "--out", "d.nc"]) == 2
    assert "(straight-cli)" in capsys.readouterr().err  # the installed entry points are named
