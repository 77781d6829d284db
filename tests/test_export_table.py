"""The bounds table never trades a better known bound for a worse one."""

from __future__ import annotations

import csv

import pytest

from minlp_track.export import export_window, merge_rows


def test_merge_keeps_the_lower_primal_and_the_higher_dual_with_their_sources():
    old = {"primal": "1.0", "primal_source": "old plan", "dual": "0.9", "dual_source": "60 s run"}
    new = {"primal": "1.1", "primal_source": "new plan", "dual": "0.5", "dual_source": "2 s run"}
    out = merge_rows(old, new)
    assert (out["primal"], out["primal_source"], out["dual"], out["dual_source"]) == (
        "1.0", "old plan", "0.9", "60 s run")
    better = {"primal": "0.95", "primal_source": "b", "dual": "0.92", "dual_source": "c"}
    assert merge_rows(old, better) == better
    assert merge_rows({"primal": "", "dual": "0.1"}, new)["primal"] == "1.1"


def _rows(path):
    with path.open(newline="", encoding="utf-8") as fh:
        return {r["instance"]: r for r in csv.DictReader(fh)}


@pytest.mark.slow
def test_re_exporting_the_same_window_keeps_a_better_recorded_dual(tiny, tmp_path):
    first = export_window(tiny, "t", tmp_path, time_limit_s=2.0)
    table = tmp_path / "bounds.csv"
    # a dual recorded earlier that no valid new run can beat (a hair above the plan's value;
    # the merge rule does not judge validity, the instance-library test does)
    better = float(first["primal"]) * (1 + 1e-7)
    rows = _rows(table)
    rows["t"]["dual"], rows["t"]["dual_source"] = f"{better:.10g}", "a long run"
    with table.open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows["t"]))
        w.writeheader()
        w.writerows(rows.values())
    export_window(tiny, "t", tmp_path, time_limit_s=0.5)
    again = _rows(table)["t"]
    assert float(again["dual"]) == float(f"{better:.10g}") and again["dual_source"] == "a long run"
    # a different window under the same name replaces the row
    from dataclasses import replace

    other = replace(tiny, step=tiny.step + 1)
    export_window(other, "t", tmp_path, time_limit_s=0.5)
    assert _rows(table)["t"]["dual_source"] != "a long run"


def test_a_recorded_dual_above_the_plan_is_dropped_not_kept():
    old = {"primal": "0.5", "primal_source": "edited", "dual": "99.0", "dual_source": "edited"}
    new = {"primal": "4.3178", "primal_source": "run", "dual": "4.30", "dual_source": "run"}
    out = merge_rows(old, new)
    assert out["primal"] == "0.5" and out["dual"] == "4.30" and "refuted" in out["dual_source"]


def test_names_and_foreign_tables_are_refused_before_writing(tmp_path):
    from minlp_track.export import check_instance_name, check_table

    for bad in ("..", "a/b", "x:y", "é", "", ".hidden", "a b"):
        with pytest.raises(ValueError, match="letters, digits"):
            check_instance_name(bad)
    check_instance_name("w_fig2-reconstruction_u1_h5_s5")
    (tmp_path / "bounds.csv").write_text("foo,bar\n1,2\n")
    with pytest.raises(ValueError, match="not a bounds table"):
        check_table(tmp_path)
    (tmp_path / "bounds.csv").write_bytes(b"\xb4\x00\xff")
    with pytest.raises(ValueError, match=r"bounds\.csv: not a bounds table"):
        check_table(tmp_path)
