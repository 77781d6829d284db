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
from minlp_track.export import (
    CERTIFIERS,
    META_SUFFIX,
    OPT_GAP,
    PLAN_SUFFIX,
    SOLU,
    TABLE,
    export_window,
    exported_relaxation,
    solu_text,
)
from minlp_track.objective import evaluate
from minlp_track.window import load_window

LIBRARY = Path(__file__).resolve().parents[1] / "models" / "instances"


def _rows(folder: Path) -> list[dict[str, str]]:
    with (folder / TABLE).open(newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


ROWS = _rows(LIBRARY)


@pytest.mark.parametrize("row", ROWS, ids=[r["instance"] for r in ROWS])
def test_every_recorded_primal_is_a_point_the_evaluator_accepts(row):
    name = row["instance"]
    window = exported_relaxation(load_window(LIBRARY / f"{name}.window.json"))
    point = json.loads((LIBRARY / f"{name}{PLAN_SUFFIX}").read_text(encoding="utf-8"))
    ev = evaluate(window, np.array(point["controls"]))
    assert bool(ev.feasible[0]), f"{name}: the recorded primal point violates {ev.violations}"
    assert float(ev.objective[0]) == pytest.approx(float(row["primal"]), rel=1e-9)
    assert point["objective"] == pytest.approx(float(row["primal"]), rel=1e-9)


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
    from minlp_track.exact.shadows import hidden_window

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
