"""Exact methods and the gap: statuses that cannot mislead, bound <= incumbent <= heuristic."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from minlp_track import load_scenario
from minlp_track.cli import main
from minlp_track.core.errors import SolverMissingError
from minlp_track.exact.results import relative_gap
from minlp_track.exact.solvers.options import read_scip_settings
from minlp_track.exact.solvers.scip import solve_scip
from minlp_track.loop.simulation import LoopOptions
from minlp_track.planning.nelder_mead import NelderMeadPlanner
from minlp_track.studies.gap import run_gap

ROOT = Path(__file__).resolve().parents[2]
# Node and iteration limits decide these tests' outcomes, never the machine's speed: the time limits
# below are safety caps that a working machine does not reach.
SAFETY_CAP_S = 600.0


def scip_nodes(n: int) -> dict[str, object]:
    """The packaged SCIP settings with a node limit of ``n``."""
    return {**read_scip_settings(), "limits/nodes": n}


def test_one_gap_formula():
    assert relative_gap(10.0, 8.0) == pytest.approx(0.2)
    assert relative_gap(10.0, None) is None
    assert relative_gap(0.0, 0.0) == 0.0


def test_missing_solver_gets_an_install_hint(tiny, monkeypatch, capsys, tmp_path):
    import minlp_track.exact.solvers.scip as exact

    class Missing:
        def available(self) -> bool:
            return False

    monkeypatch.setattr(exact, "_scip_solver", lambda: Missing())
    with pytest.raises(SolverMissingError, match="pip install pyscipopt"):
        solve_scip(tiny)
    path = tiny.save(tmp_path / "tiny.json")
    assert main(["gap", "--window", str(path), "--scip"]) == 2
    assert "pip install pyscipopt" in capsys.readouterr().err


@pytest.mark.solver
@pytest.mark.slow
def test_gap_report_orders_bound_incumbent_heuristic(tiny):
    rep = run_gap(tiny, ("bnb", "scip"), time_limit_s=SAFETY_CAP_S, gap_tol=1e-3, node_limit=5000,
                  settings={"scip": scip_nodes(20)})
    assert any("SCIP" in m.name for m in rep.methods)
    bb = next(m for m in rep.methods if m.name.startswith("branch and bound"))
    assert bb.bound_certified and bb.termination in ("gap limit", "optimal")
    assert rep.best_bound == pytest.approx(max(m.bound for m in rep.methods if m.bound_certified))
    assert rep.gap <= 1e-3 + 1e-12  # the heuristic is the optimum of this tiny window, certified
    assert 0.0 <= rep.reducible_gap <= 1.0
    best = rep.best_bound
    assert best is not None and best <= rep.heuristic.objective + 1e-12
    for m in rep.methods:
        if m.objective is not None and m.solution != "infeasible":
            assert best <= m.objective + 1e-6 * abs(m.objective)
    assert 0.0 <= rep.gap <= 1.0
    assert "heuristic gap" in rep.table()


@pytest.mark.slow
def test_gap_command_writes_the_json_the_issue_asks(tmp_path, capsys):
    out = tmp_path / "gap.json"
    assert main(["gap", "--horizon", "2", "--node-limit", "500", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    assert {"methods", "best_bound", "gap"} <= set(data)
    for m in data["methods"]:
        assert {"name", "termination", "solution", "objective", "bound", "bound_certified",
                "wall_s"} <= set(m)
    assert data["best_bound"] is not None and 0 <= data["gap"] <= 1
    assert "information bound" in capsys.readouterr().out


def test_gap_refuses_bad_input(capsys, tmp_path):
    # the full table of bad inputs is tests/cli/test_bad_input.py; main() returns argparse's code too
    assert main(["gap", "--time-limit", "0"]) == 2
    assert "--time-limit '0': must be a finite number of seconds > 0" in capsys.readouterr().err
    assert main(["gap", "--gap-tol", "1.5"]) == 2
    assert "--gap-tol '1.5': must be in [0, 1)" in capsys.readouterr().err
    assert main(["gap", "--window", str(tmp_path / "none.json")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_export_writes_standard_files_and_one_table_row_per_instance(tiny, tmp_path):
    import csv

    from minlp_track.studies.export import export_window

    row = export_window(tiny, "tiny", tmp_path)
    for suffix in ("nl", "gms", "window.json"):
        assert (tmp_path / f"tiny.{suffix}").stat().st_size > 0
    assert "c15" in (tmp_path / "tiny.gms").read_text()  # constraints keep their equation names
    export_window(tiny, "tiny", tmp_path)  # again: the row is replaced, not duplicated
    rows = list(csv.DictReader((tmp_path / "bounds.csv").open()))
    assert [r["instance"] for r in rows] == ["tiny"]
    assert float(rows[0]["dual"]) <= float(rows[0]["primal"]) and row["sense"] == "min"
    with pytest.raises(ValueError, match="name = 'a b'"):
        export_window(tiny, "a b", tmp_path)
    assert not list(tmp_path.glob(".*"))  # nothing half-written left behind


@pytest.mark.solver
@pytest.mark.slow
def test_scip_s_tightened_bound_starts_at_the_information_bound(scenario):
    """(Its warm start, node limit and re-check: tests/methods/test_conformance.py.)"""
    from minlp_track.loop.simulation import window_at

    w = window_at(scenario, 1, 5, 0, planner=NelderMeadPlanner(starts=3, max_evaluations=200),
                  options=LoopOptions(horizon_steps=1))
    tight_bound = solve_scip(w, SAFETY_CAP_S, scip_nodes(20), tight=True).bound
    from minlp_track.exact.information_bound import information_bound

    assert tight_bound >= information_bound(w).bound * (1 - 1e-9)  # starts at the cheap bound


def test_scip_settings_files(tmp_path):
    from minlp_track.exact.solvers.options import read_scip_settings

    assert read_scip_settings()["display/verblevel"] == 0
    f = tmp_path / "my.set"
    f.write_text("# comment\nlimits/gap = 0.01\nlimits/nodes = 5\nnumerics/feastol = 1e-7\n")
    assert read_scip_settings(f) == {"limits/gap": 0.01, "limits/nodes": 5, "numerics/feastol": 1e-7}
    f.write_text("limits/gap 0.01\n")
    with pytest.raises(ValueError, match=r"my\.set:1: 'limits/gap 0\.01': expected 'name = value'"):
        read_scip_settings(f)


def test_casadi_takes_ipopt_and_bonmin_only(tiny):
    """(That their values are never bounds, and re-checked: tests/methods/test_conformance.py.)"""
    from minlp_track.exact.solvers.casadi_local import solve_casadi

    with pytest.raises(ValueError, match="method = 'knitro'"):
        solve_casadi(tiny, "knitro")


def test_ipopt_options_file():
    from minlp_track.exact.solvers.options import read_ipopt_options

    opts = read_ipopt_options()
    assert opts["max_iter"] == 3000 and opts["mu_strategy"] == "adaptive"


@pytest.mark.parametrize("method", [pytest.param("scip", marks=pytest.mark.solver), "bnb"])
def test_exact_methods_can_plan_in_the_closed_loop(tiny, method, monkeypatch):
    import minlp_track.exact.branch_bound as bb_module
    import minlp_track.exact.solvers.scip as scip_module
    from minlp_track.loop.planners import EXACT_PLANNERS
    from minlp_track.loop.simulation import simulate
    from minlp_track.methods.exact_planner import ExactPlanner, exact_methods

    assert set(EXACT_PLANNERS) <= set(exact_methods())  # the names --planner takes are ones it flies

    # node limits (the planner takes only a time limit): the flown plans do not depend on the speed
    real_bb = bb_module.branch_and_bound
    monkeypatch.setattr(bb_module, "branch_and_bound",
                        lambda *args, **kwargs: real_bb(*args, **{**kwargs, "max_nodes": 2000}))
    monkeypatch.setattr(scip_module, "solve_scip",
                        lambda *args, **kwargs: solve_scip(*args[:2], **kwargs, settings=scip_nodes(20)))
    sc = load_scenario(ROOT / "models" / "scenarios" / "one_building.toml")
    cheap = NelderMeadPlanner(starts=3, max_evaluations=150)
    planner = ExactPlanner(method, time_limit_s=SAFETY_CAP_S, heuristic=cheap)
    run = simulate(sc, 1, 2, seed=0, planner=planner, options=LoopOptions(horizon_steps=1))
    assert run.building_entries == 0
    assert all(s == "feasible" for row in run.plan_status for s in row)
    res = planner.plan(tiny, np.random.default_rng(0))
    heur = cheap.plan(tiny, np.random.default_rng(0))
    assert res.objective <= heur.objective * (1 + 1e-12)
    with pytest.raises(ValueError, match="method = 'cplex'"):
        ExactPlanner("cplex")


def test_ctrl_c_in_the_gap_job_keeps_what_it_has_and_runs_nothing_more(tiny, monkeypatch):
    import minlp_track.exact.branch_bound as bb

    real, calls = bb.box_lower_bounds, []

    def interrupted(*args, **kwargs):  # Ctrl-C after the root box
        calls.append(1)
        if len(calls) > 1:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(bb, "box_lower_bounds", interrupted)
    rep = run_gap(tiny, time_limit_s=SAFETY_CAP_S, node_limit=10_000)  # stops at the second call
    names = [m.name for m in rep.methods]
    assert names[-1].startswith("branch and bound") and rep.methods[-1].termination == "interrupted"
    assert not any("SCIP" in n for n in names)
    assert rep.best_bound is not None and rep.best_bound <= rep.heuristic.objective
