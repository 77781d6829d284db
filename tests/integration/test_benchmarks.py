"""Smoke test of the benchmarks: every benchmark runs once, in-process, at a tiny size (node and
evaluation limits, one repeat), and prints its tables with as many cells per row as headers."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def tables(text: str) -> list[list[list[str]]]:
    """The markdown tables of ``text``: per table, the header's cells then each row's."""
    out: list[list[list[str]]] = []
    lines = text.splitlines()
    for i, line in enumerate(lines[1:], 1):
        if line.startswith("|---"):
            rows = [lines[i - 1]]
            rows += _run_of_rows(lines[i + 1:])
            out.append([[c.strip() for c in r.strip().strip("|").split("|")] for r in rows])
    return out


def _run_of_rows(lines: list[str]) -> list[str]:
    rows = []
    for line in lines:
        if not line.startswith("|"):
            break
        rows.append(line)
    return rows


def run_bench(name: str, argv: list[str], capsys, monkeypatch) -> tuple[object, list[list[list[str]]]]:
    monkeypatch.syspath_prepend(str(ROOT))  # the benchmarks package sits next to tests/
    module = importlib.import_module(f"benchmarks.{name}")
    result = module.main(argv)
    found = tables(capsys.readouterr().out)
    for table in found:
        header, *rows = table
        assert rows, f"{name}: a table without rows"
        assert all(len(r) == len(header) for r in rows), f"{name}: rows and header disagree: {table}"
    return result, found


@pytest.mark.slow
def test_line_of_sight_benchmark(capsys, monkeypatch):
    _, found = run_bench("bench_line_of_sight", ["--pairs", "10,200", "--repeats", "1", "--min-time", "0"],
                         capsys, monkeypatch)
    (table,) = found
    methods = [r[1] for r in table[1:]]
    assert methods.count("loop, one pair per call") == 1 and len(methods) == 5  # the loop up to 100 only


@pytest.mark.slow
def test_planner_benchmark(capsys, monkeypatch):
    _, found = run_bench("bench_planner", ["--repeats", "1", "--plans", "16", "--min-time", "0",
                                           "--max-uavs", "2", "--quality", "1:10,2:10", "--starts", "2",
                                           "--evaluations", "40"], capsys, monkeypatch)
    evaluator, latency, quality = found
    assert len(evaluator) == 1 + 4 and len(latency) == 1 + 2 * 2 and len(quality) == 1 + 2
    assert [r[7] for r in latency[1:]] == ["1/1"] * 4  # the one seed's plan is feasible


@pytest.mark.slow
def test_experiment_benchmark(capsys, monkeypatch):
    # serial and one Dask cluster (each cluster costs seconds to start; 1 worker is the same path)
    _, found = run_bench("bench_experiment", ["--runs", "1", "--steps", "1", "--workers", "0,2",
                                              "--starts", "2", "--evaluations", "20"], capsys, monkeypatch)
    (table,) = found
    assert [r[0] for r in table[1:]] == ["serial", "Dask, 2 workers"]


def _check_gap_reports(reports) -> None:
    for rep in reports:
        heur = rep.heuristic.objective
        assert rep.best_bound is not None and rep.best_bound <= heur * (1 + 1e-12)
        assert 0.0 <= rep.gap <= 1.0


GAP_TINY = ["--horizons", "1", "--step", "1", "--node-limit", "50", "--time-limit", "600"]


@pytest.mark.slow
def test_gap_benchmark(capsys, monkeypatch):
    reports, found = run_bench("bench_gap", [*GAP_TINY, "--uavs", "1,2", "--long-horizon", "2"],
                               capsys, monkeypatch)
    (table,) = found
    assert len(table) == 1 + 3 and len(reports) == 3
    _check_gap_reports(reports)
    assert [len(r.methods) for r in reports] == [4, 4, 3]  # heuristic, info bound, B&B to 1 % (and 0.1 %)
    reports, found = run_bench("bench_gap", [*GAP_TINY, "--uavs", "2", "--sample", "0", "--steps", "1"],
                               capsys, monkeypatch)
    assert len(found[0]) == 1 + 1 and found[0][1][0].startswith("run of 2, seed 0, step 1: ")
    _check_gap_reports(reports)


@pytest.mark.slow
@pytest.mark.solver
def test_gap_benchmark_with_scip(capsys, monkeypatch):
    reports, found = run_bench("bench_gap", [*GAP_TINY, "--uavs", "1", "--scip", "--scip-nodes", "1",
                                             "--long-horizon", "2", "--scenario",
                                             str(ROOT / "models" / "scenarios" / "one_building.toml")],
                               capsys, monkeypatch)
    (table,) = found
    assert len(table) == 1 + 2
    assert "node limit" in table[1][7] and "node limit" in table[1][8]  # SCIP literal and tightened
    assert table[2][7:9] == ["-", "-"]  # the long-horizon row runs no SCIP
    _check_gap_reports(reports)


@pytest.mark.solver
def test_certifiers_benchmark(capsys, monkeypatch):
    pytest.importorskip("maingopy")
    rows, _ = run_bench("bench_certifiers", ["--windows", "hidden", "--time-limit", "300"], capsys,
                            monkeypatch)
    assert rows[0][0] == "window" and {r[0] for r in rows[1:]} == {"hidden"}
    assert len(rows) - 1 >= 4  # branch and bound, SCIP, MAiNGO twice (and Gurobi if installed)
    for r in rows[1:]:  # the analytic optimum: every certifier proves it
        assert r[4] in ("optimal", "gap limit") and float(r[3].split()[0]) <= 1e-2


@pytest.mark.slow
def test_scaling_benchmark(capsys, monkeypatch):
    rows, found = run_bench("bench_scaling", ["--controls", "2,4", "--time-limit", "600"], capsys,
                            monkeypatch)
    (table,) = found
    assert [r[0] for r in table[1:]] == ["2", "4"]
    for _, before, after in rows:  # both certify these small windows; no bound above the other's plan
        for r in (before, after):
            assert str(r.termination) in ("gap limit", "optimal")
        assert before.bound <= after.objective * (1 + 1e-12) and after.bound <= before.objective * (1 + 1e-12)


@pytest.mark.slow
def test_census_benchmark(capsys, monkeypatch):
    # one Dask cluster besides the serial run (each costs seconds to start); the benchmark itself
    # asserts that every configuration computes the serial run's numbers
    rows, found = run_bench("bench_census", ["--uavs", "1", "--runs", "1", "--steps", "2", "--every", "1",
                                             "--horizon", "1", "--node-limit", "50", "--workers", "2"],
                            capsys, monkeypatch)
    (table,) = found
    assert [r[0] for r in table[1:]] == ["in this process", "Dask, 2 workers"]
    assert [n for _, _, n in rows] == [2, 2]


@pytest.mark.slow
def test_closed_loop_benchmark(capsys, monkeypatch):
    out, found = run_bench("bench_closed_loop", ["--uavs", "1-2", "--runs", "1", "--steps", "3",
                                                 "--processes", "1"], capsys, monkeypatch)
    (table,) = found
    assert [(r[0], r[1]) for r in table[1:]] == [("1", "heuristic"), ("1", "aimed"), ("2", "heuristic"),
                                                  ("2", "aimed")]
    assert table[1][6] == "1.00×"  # the baseline against itself
    assert all(len(v) == 1 for v in out.values())


def test_census_findings(tmp_path, capsys, monkeypatch):
    from minlp_track import default_scenario
    from minlp_track.studies.census import CensusSpec, run_census
    from minlp_track.world.scenario import default_scenario_text

    spec = CensusSpec((1,), 1, 4, 2, (1,), seed=1, node_limit=100, compare=("aimed",))
    run_census(default_scenario(), default_scenario_text(), spec, tmp_path / "c.nc")
    classes, found = run_bench("census_findings", [str(tmp_path / "c.nc"), "--planner", "aimed"], capsys,
                               monkeypatch)
    (table,) = found
    assert sum(len(v) for v in classes.values()) == 2
    assert sum(int(r[1]) for r in table[1:]) == 2


def test_polish_benchmark(capsys, monkeypatch):
    _, found = run_bench("bench_polish", ["--sets", "readme", "--rules", "discrete,kalman-bucy"], capsys,
                         monkeypatch)
    header, *rows = found[0]
    assert header[0] == "window" and len(rows) == 2
    for r in rows:  # the polish never returns a worse plan than the heuristic's
        assert float(r[4]) <= float(r[2])
