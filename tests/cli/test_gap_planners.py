"""``gap --planner``: planners beside the methods on one window (a tiny one: H = 1, a node limit),
each plan re-evaluated by the evaluator, its gap certified against the best bound only when one
exists, a failing planner its own row while the others go on, a bad name one line naming
``--planner`` before any work."""

from __future__ import annotations

import json
import shutil
import sys
import uuid
from pathlib import Path

import numpy as np
import pytest

from minlp_track.cli import main
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import load_window

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "tests" / "data" / "outside_planners.py"
TINY = ["--horizon", "1", "--node-limit", "40"]


@pytest.fixture
def outside(tmp_path, monkeypatch) -> str:
    """tests/data/outside_planners.py under a fresh module name in the working folder."""
    name = f"outside_{uuid.uuid4().hex[:8]}"
    shutil.copy(SOURCE, tmp_path / f"{name}.py")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", ".", str(tmp_path))])
    yield name
    sys.modules.pop(name, None)


def _gap(tmp_path: Path, *options: str) -> tuple[dict, str]:
    out = tmp_path / f"gap{uuid.uuid4().hex[:6]}.json"
    where = TINY if "--window" not in options else TINY[2:]  # (a saved window fixes its horizon)
    assert main(["gap", *where, "--json", str(out), *options]) == 0
    return json.loads(out.read_text()), str(out)


def test_planners_are_rows_beside_the_methods_re_evaluated_and_certified(outside, tmp_path, capsys):
    win = tmp_path / "w.json"
    assert main(["window", "--horizon", "1", "--out", str(win)]) == 0
    capsys.readouterr()
    data, _ = _gap(tmp_path, "--window", str(win), "--planner", "heuristic,aimed",
                   "--planner", f"{outside}:Straight", "--planner", f"{outside}:Boasts")
    text = capsys.readouterr().out
    w = load_window(win)
    rows = {p["name"]: p for p in data["planners"]}
    assert list(rows) == ["heuristic", "aimed", f"{outside}:Straight", f"{outside}:Boasts"]
    best = data["best_bound"]
    assert best is not None
    for p in rows.values():  # every stored number the evaluator's, the plan in the file
        ev = evaluate(w, np.array(p["controls"]))
        assert p["objective"] == float(ev.objective[0]) and p["feasible"] == bool(ev.feasible[0])
        assert p["status"] == ("feasible" if p["feasible"] else "infeasible")
        if p["feasible"]:
            assert p["gap"] == pytest.approx((p["objective"] - best) / abs(p["objective"]), rel=1e-12)
            assert f"certified within {100 * p['gap']:.2f} %" in text
    assert rows[f"{outside}:Boasts"]["objective"] > 0  # not the -1e9 it claims
    # the heuristic planner with the seed's generator is the heuristic row's plan
    assert rows["heuristic"]["objective"] == data["methods"][0]["objective"]
    assert "planners (each plan re-evaluated by the window's evaluator):" in text


def test_a_planner_that_fails_is_its_row_and_the_others_go_on(outside, tmp_path, capsys):
    data, _ = _gap(tmp_path, "--planner", f"{outside}:Raises,{outside}:NotFinite,{outside}:NotAResult,aimed")
    text = capsys.readouterr().out
    rows = {p["name"]: p for p in data["planners"]}
    assert [rows[n]["status"] for n in rows] == ["failed", "failed", "failed", "feasible"]
    assert "raised ZeroDivisionError: boom" in rows[f"{outside}:Raises"]["message"]
    assert "controls not finite (1 NaN or infinite)" in rows[f"{outside}:NotFinite"]["message"]
    assert "returned dict, not a PlanResult" in rows[f"{outside}:NotAResult"]["message"]
    assert all(rows[n]["controls"] is None and rows[n]["objective"] is None for n in list(rows)[:3])
    assert f"{outside}:Raises: failed: planner {outside}:Raises at step 5, UAV U1: raised" in text


@pytest.mark.parametrize(("value", "reason"), [
    ("nosuch", "'nosuch' is no planner: it must be one of heuristic, aimed"),
    ("{m}:missing", "--planner '{m}:missing': module '{m}' has no attribute 'missing'"),
    ("{m}:NoPlan", "--planner '{m}:NoPlan': not a planner: its instance (NoPlan) lacks"),
    ("aimed,{m}:broken_factory", "--planner '{m}:broken_factory': the factory raised RuntimeError"),
])
def test_a_name_that_gives_no_planner_is_one_line_naming_planner_before_any_work(
        outside, value, reason, capsys, monkeypatch):
    import minlp_track.loop.simulation as simulation

    def no_work(*args, **kwargs):
        raise AssertionError("work started before the planners were made")

    monkeypatch.setattr(simulation, "window_at", no_work)
    assert main(["gap", *TINY, "--planner", value.format(m=outside)]) == 2
    last = capsys.readouterr().err.strip().splitlines()[-1]  # (argparse prints its usage first)
    assert reason.format(m=outside) in last and "--planner" in last, last


def test_without_planner_the_json_and_the_table_are_as_before(tmp_path, capsys):
    data, _ = _gap(tmp_path)
    assert list(data) == ["window", "methods", "best_bound", "gap", "heuristic_feasible", "gap_of_reducible",
                          "no_information_objective"]
    text = capsys.readouterr().out
    assert "planners (" not in text and "planner notes" not in text


def test_no_certified_bound_no_certified_gap(tiny):
    """From Python: a report whose methods certify nothing prints no planner's gap."""
    from minlp_track.studies.gap import run_gap

    report = run_gap(tiny, (), planners=["aimed"], settings={"information": {}})
    assert report.best_bound is not None  # the information bound certifies one
    bare = type(report)(report.window, report.methods[:1], report.planners)  # the heuristic's row only
    assert bare.best_bound is None and "certified within" not in bare.table()
    assert "no method certified a bound, so no planner's gap is certified" in bare.table()
    assert bare.to_json_dict()["planners"][0]["gap"] is None
    assert report.to_json_dict()["planners"][0]["gap"] is not None
