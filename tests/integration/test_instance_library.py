"""The committed instance library (``models/instances``), MINLPLib style: every recorded primal is a
point the evaluator accepts with that objective, no recorded dual lies above a known primal, the
``.solu`` summary and the metadata agree with the table."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from minlp_track.exact.results import bound_contradicts
from minlp_track.problem.objective import evaluate
from minlp_track.problem.window import load_window
from minlp_track.studies.export import (
    BOUND_MODELS,
    CERTIFIERS,
    META_SUFFIX,
    OPT_GAP,
    PLAN_SUFFIX,
    RELAXATION_SUFFIX,
    SOL_SUFFIX,
    SOLU,
    TABLE,
    WINDOW_SUFFIX,
    export_window,
    exported_relaxation,
    solu_text,
)

LIBRARY = Path(__file__).resolve().parents[2] / "models" / "instances"


def _rows(folder: Path) -> list[dict[str, str]]:
    with (folder / TABLE).open(newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


ROWS = _rows(LIBRARY)


@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_every_recorded_primal_is_a_point_the_evaluator_accepts(row):
    """On the relaxation's window (the problem the ``.nl`` is); whether it also satisfies the
    stricter ``.window.json`` is recorded, and true."""
    name = row["instance"]
    stricter = load_window(LIBRARY / f"{name}{WINDOW_SUFFIX}")
    window = load_window(LIBRARY / f"{name}{RELAXATION_SUFFIX}")
    assert window.to_dict() == exported_relaxation(stricter).to_dict()
    point = json.loads((LIBRARY / f"{name}{PLAN_SUFFIX}").read_text(encoding="utf-8"))
    ev = evaluate(window, np.array(point["controls"]))
    assert bool(ev.feasible[0]), f"{name}: the recorded primal point violates {ev.violations}"
    assert float(ev.objective[0]) == pytest.approx(float(row["primal"]), rel=1e-9)
    assert point["objective"] == pytest.approx(float(row["primal"]), rel=1e-9)
    strict = evaluate(stricter, np.array(point["controls"]))
    assert point["feasible_in_window_json"] == bool(strict.feasible[0]), strict.violations


def _solu(name: str) -> float:
    for line in (LIBRARY / SOLU).read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] in ("=opt=", "=best=") and parts[1] == name:
            return float(parts[2])
    raise AssertionError(f"{name}: no primal in {SOLU}")


def _scip_model(name: str):
    pyscipopt = pytest.importorskip("pyscipopt")
    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(str(LIBRARY / f"{name}.nl"))  # SCIP's own reader (it reads the .col/.row names)
    return m


@pytest.mark.solver
@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_scip_reading_the_nl_accepts_the_full_primal_point_with_the_solu_objective(row):
    """``NAME.sol`` has every column of ``NAME.nl`` in ``.col`` order, and SCIP's checkSol (all
    rows, bounds, integrality) accepts it with the ``.solu`` objective on SCIP's objective column
    (the one column SCIP adds: the ``.nl`` objective is nonlinear) — and refuses it 0.1 % lower."""
    name = row["instance"]
    columns = (LIBRARY / f"{name}.col").read_text(encoding="utf-8").split()
    text = (LIBRARY / f"{name}{SOL_SUFFIX}").read_text(encoding="utf-8")
    lines = [line.split() for line in text.splitlines()]
    assert [n for n, _ in lines] == columns
    m = _scip_model(name)
    extra = [v for v in m.getVars() if v.name not in set(columns)]
    assert len(extra) == 1 and len(m.getVars()) == len(columns) + 1
    objective = _solu(name)
    sol = m.readSolFile(str(LIBRARY / f"{name}{SOL_SUFFIX}"))
    checks = {"completely": True, "checkbounds": True, "checkintegrality": True, "checklprows": True,
              "original": True}
    m.setSolVal(sol, extra[0], objective)
    assert m.checkSol(sol, **checks)
    m.setSolVal(sol, extra[0], objective * (1 - 1e-3))
    assert not m.checkSol(sol, **checks)


@pytest.mark.solver
@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_the_nl_has_no_more_equalities_than_continuous_columns(row):
    """Read by SCIP: with the controls fixed the continuous part is square or underdetermined."""
    m = _scip_model(row["instance"])
    controls = 2 * int(row["uavs"]) * int(row["horizon_steps"])
    cont = sum(v.vtype() == "CONTINUOUS" for v in m.getVars()) - controls - 1  # SCIP's objective column
    eq = sum(m.getLhs(c) == m.getRhs(c) for c in m.getConss())
    assert 0 < eq <= cont, (cont, eq)


@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_the_files_are_plain(row):
    """No comments in the ``.nl`` (CasADi's reader stops at them; names are in ``.row``/``.col``),
    which CasADi reads whole; the ``.gms`` ends with its SOLVE statement (no reporting code)."""
    name = row["instance"]
    nl = (LIBRARY / f"{name}.nl").read_text(encoding="utf-8")
    assert "#" not in nl
    gms = (LIBRARY / f"{name}.gms").read_text(encoding="utf-8").rstrip().splitlines()
    assert gms[-1].upper().startswith("SOLVE ") and sum(line.upper().startswith("SOLVE") for line in gms) == 1
    casadi = pytest.importorskip("casadi")
    builder = casadi.NlpBuilder()
    builder.import_nl(str(LIBRARY / f"{name}.nl"), {"verbose": False})
    assert len(builder.x) == int(row["variables"]) and len(builder.g) == int(row["constraints"])


@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_no_recorded_dual_lies_above_a_known_primal(row):
    assert not bound_contradicts(float(row["dual"]), float(row["primal"])), row["instance"]
    for c in CERTIFIERS:  # nor any certifier's own
        if row[f"dual_{c}"]:
            assert not bound_contradicts(float(row[f"dual_{c}"]), float(row["primal"])), (row["instance"], c)
            assert float(row[f"dual_{c}"]) <= float(row["dual"]) * (1 + 1e-12), "dual is the best of them"


def test_the_solu_summary_and_the_metadata_agree_with_the_table():
    assert (LIBRARY / SOLU).read_text(encoding="utf-8") == solu_text(ROWS)
    for row in ROWS:
        meta = json.loads((LIBRARY / f"{row['instance']}{META_SUFFIX}").read_text(encoding="utf-8"))
        assert {"source", "application", "problem_type", "size", "primal", "dual"} <= set(meta)
        assert meta["primal"]["value"] == row["primal"] and meta["dual"]["value"] == row["dual"]
        assert meta["size"]["binaries"] == int(row["binaries"])
        for side in ("primal", "dual"):
            assert meta[side]["source"] and meta[side]["date"]
        recorded = {c for c in CERTIFIERS if row[f"dual_{c}"]}
        assert set(meta.get("duals", {})) == recorded
        for c in recorded:
            assert meta["duals"][c]["value"] == row[f"dual_{c}"] and meta["duals"][c]["date"]
            assert meta["duals"][c]["model"] == BOUND_MODELS[c]  # which model the bound was computed on
        assert meta["dual"]["model"] in BOUND_MODELS.values()


def test_solu_lines_follow_minlplib():
    rows = [{"instance": "a", "primal": "1.0", "dual": str(1.0 - OPT_GAP / 2)},
            {"instance": "b", "primal": "2.0", "dual": "1.5"},
            {"instance": "c", "primal": "", "dual": "0.5"},
            {"instance": "d", "primal": "", "dual": "inf"}]
    lines = [line.split() for line in solu_text(rows).splitlines()]
    assert lines == [["=opt=", "a", "1.0"], ["=best=", "b", "2.0"], ["=bestdual=", "b", "1.5"],
                     ["=bestdual=", "c", "0.5"], ["=inf=", "d"]]


@pytest.mark.slow
def test_export_writes_the_point_the_metadata_and_the_summary(tiny, tmp_path):
    row = export_window(tiny, "t", tmp_path, time_limit_s=0.5)
    point = json.loads((tmp_path / f"t{PLAN_SUFFIX}").read_text(encoding="utf-8"))
    ev = evaluate(exported_relaxation(tiny), np.array(point["controls"]))
    assert bool(ev.feasible[0]) and float(ev.objective[0]) == pytest.approx(float(row["primal"]), rel=1e-9)
    meta = json.loads((tmp_path / f"t{META_SUFFIX}").read_text(encoding="utf-8"))
    assert meta["primal"]["solver"].startswith("minlp-track") and meta["dual"]["time_s"] >= 0
    assert (tmp_path / SOLU).read_text(encoding="utf-8") == solu_text(_rows(tmp_path))
    # re-exporting never loses the recorded primal, and the point on disk is always the kept one's
    rows = _rows(tmp_path)
    for seed in (5, 6):
        export_window(tiny, "t", tmp_path, seed=seed, time_limit_s=0.2)
        kept = _rows(tmp_path)[0]
        assert float(kept["primal"]) <= float(rows[0]["primal"])
        point = json.loads((tmp_path / f"t{PLAN_SUFFIX}").read_text(encoding="utf-8"))
        again = evaluate(exported_relaxation(tiny), np.array(point["controls"]))
        assert float(again.objective[0]) == pytest.approx(float(kept["primal"]), rel=1e-9)
        meta = json.loads((tmp_path / f"t{META_SUFFIX}").read_text(encoding="utf-8"))
        assert meta["primal"]["value"] == kept["primal"] and meta["dual"]["value"] == kept["dual"]


@pytest.mark.solver
def test_export_keeps_each_certifiers_bound_beside_the_others(tiny, tmp_path):
    """SCIP's and MAiNGO's bounds go in their own columns and the metadata's ``duals``; exporting
    again without them keeps them (a certified bound of the same instance is not forgotten)."""
    pytest.importorskip("maingopy")
    from minlp_track.examples import hidden_window

    w = hidden_window(tiny)  # the UAV hidden: all three prove the optimum fast
    row = export_window(w, "h", tmp_path, time_limit_s=120.0, solvers=("scip", "maingo"))
    assert row["dual_bnb"] and row["dual_scip"] and row["dual_maingo"]
    for c in CERTIFIERS:
        assert float(row[f"dual_{c}"]) == pytest.approx(float(row["primal"]), rel=1e-4)
    meta = json.loads((tmp_path / f"h{META_SUFFIX}").read_text(encoding="utf-8"))
    assert meta["duals"]["maingo"]["solver"].startswith("MAiNGO")
    assert meta["duals"]["scip"]["termination"] == "optimal"
    again = export_window(w, "h", tmp_path, time_limit_s=5.0)
    assert again["dual_scip"] == row["dual_scip"] and again["dual_maingo"] == row["dual_maingo"]
    meta = json.loads((tmp_path / f"h{META_SUFFIX}").read_text(encoding="utf-8"))
    assert meta["duals"]["scip"]["value"] == row["dual_scip"]
    with pytest.raises(ValueError, match="solvers"):
        export_window(w, "h", tmp_path, solvers=("baron",))


#: Nodes within which free SCIP finds a feasible point of the H = 1 instance by itself (measured:
#: its first solution at node 186; a node limit, so the same everywhere). Before each symmetric
#: relation was written once it found none in 120-290 s.
FREE_SCIP_NODES = 200


@pytest.mark.slow
@pytest.mark.solver
def test_free_scip_finds_a_point_of_the_h1_instance_by_itself_and_never_says_infeasible(monkeypatch):
    """SCIP's default settings on the ``.nl`` alone, no start point (``bench_library_scip``, which
    measures the 60 s runs of every instance)."""
    pytest.importorskip("pyscipopt")
    monkeypatch.syspath_prepend(str(LIBRARY.parents[1]))  # the benchmarks package
    from benchmarks.bench_library_scip import free_scip

    r = free_scip(LIBRARY / "w_fig2-reconstruction_u1_h1_s5", time_limit_s=600.0, nodes=FREE_SCIP_NODES)
    assert r["status"] == "nodelimit" and r["solutions"] >= 1, r
    assert r["objective"] >= _solu("w_fig2-reconstruction_u1_h1_s5") * (1 - 1e-6)  # nothing below the optimum
