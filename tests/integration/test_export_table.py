"""The bounds table never trades a better known bound for a worse one."""

from __future__ import annotations

import csv

import pytest

from minlp_track.studies.export import export_window, merge_rows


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
    from minlp_track.studies.export import check_instance_name, check_table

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


def _library(folder):
    """Every file of an export folder with its bytes (temporary folders included, by name)."""
    return {p.name: (p.read_bytes() if p.is_file() else None) for p in folder.iterdir()}


def _whole(folder):
    """The library in ``folder`` agrees with its table: every instance's point has the table's
    primal and every instance file of the table is there; nothing half-written is left."""
    import json

    from minlp_track.studies.export import INSTANCE_FILES, SOLU, solu_text

    rows = _rows(folder / "bounds.csv")
    assert (folder / SOLU).read_text(encoding="utf-8") == solu_text(list(rows.values()))
    for name, row in rows.items():
        for suffix in INSTANCE_FILES:
            assert (folder / f"{name}{suffix}").is_file(), (name, suffix)
        plan = json.loads((folder / f"{name}.plan.json").read_text(encoding="utf-8"))
        meta = json.loads((folder / f"{name}.meta.json").read_text(encoding="utf-8"))
        assert f"{plan['objective']:.10g}" == row["primal"] == meta["primal"]["value"]
    assert not [p for p in folder.iterdir() if p.name.startswith(".")]


@pytest.mark.slow
@pytest.mark.parametrize("where", ["_best_known", "write_solution", "_write_table"])
def test_an_export_stopped_before_its_moves_leaves_the_library_as_it_was(tiny, tmp_path, monkeypatch, where):
    import minlp_track.studies.export as export

    export_window(tiny, "t", tmp_path, time_limit_s=0.3)
    before = _library(tmp_path)

    def stop(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(export, where, stop)
    with pytest.raises(KeyboardInterrupt):
        export_window(tiny, "u", tmp_path, seed=3, time_limit_s=0.3)
    assert _library(tmp_path) == before
    _whole(tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("moves", [0, 1, 5, 10])
def test_an_export_killed_during_its_moves_is_finished_by_the_next(tiny, tmp_path, monkeypatch, moves):
    """A process that dies after ``moves`` of its file moves (SystemExit stands for the kill: no
    clean-up of the export runs after it) leaves ``.commit-u``, whose moves the next export
    finishes before its own."""
    import os

    import minlp_track.studies.export as export

    export_window(tiny, "t", tmp_path, time_limit_s=0.3)
    done = []

    def dying_replace(src, dst):
        if len(done) == moves:
            raise SystemExit("killed")
        done.append(dst)
        os.replace(src, dst)

    monkeypatch.setattr(export, "_move", dying_replace)
    with pytest.raises(SystemExit):
        export_window(tiny, "u", tmp_path, seed=3, time_limit_s=0.3)
    monkeypatch.undo()
    assert (tmp_path / ".commit-u").is_dir()
    assert export.finish_interrupted_exports(tmp_path) == ["u"]
    _whole(tmp_path)
    assert set(_rows(tmp_path / "bounds.csv")) == {"t", "u"}


@pytest.mark.slow
def test_a_signal_during_the_moves_is_raised_after_them(tiny, tmp_path, monkeypatch):
    import os
    import signal

    import minlp_track.studies.export as export

    real = os.replace

    def signalled_replace(src, dst):
        os.kill(os.getpid(), signal.SIGINT)  # held off until the moves are done
        real(src, dst)

    monkeypatch.setattr(export, "_move", signalled_replace)
    with pytest.raises(KeyboardInterrupt):
        export_window(tiny, "u", tmp_path, time_limit_s=0.3)
    monkeypatch.undo()
    _whole(tmp_path)
    assert set(_rows(tmp_path / "bounds.csv")) == {"u"}


def test_staging_folders_of_dead_exports_are_removed_and_live_ones_kept(tmp_path):
    import os

    from minlp_track.studies.export import finish_interrupted_exports

    dead, live, other = (tmp_path / ".partial-999999999-abc", tmp_path / f".partial-{os.getpid()}-abc",
                         tmp_path / ".partial-xyz")
    for d in (dead, live, other):
        d.mkdir()
        (d / "t.nl").write_text("g3\n", encoding="utf-8")
    assert finish_interrupted_exports(tmp_path) == []
    assert not dead.exists() and live.is_dir() and other.is_dir()  # other: not an export's name


@pytest.mark.slow
def test_an_export_writes_through_a_library_file_that_is_a_link(tiny, tmp_path):
    """The library's files are outputs like any other: one that is a symbolic link (a table kept
    elsewhere) is written through, the link stays a link."""
    out, elsewhere = tmp_path / "lib", tmp_path / "kept"
    out.mkdir()
    elsewhere.mkdir()
    export_window(tiny, "t", out, time_limit_s=0.3)
    (out / "bounds.csv").rename(elsewhere / "bounds.csv")
    (out / "bounds.csv").symlink_to(elsewhere / "bounds.csv")
    export_window(tiny, "u", out, seed=3, time_limit_s=0.3)
    assert (out / "bounds.csv").is_symlink()
    assert set(_rows(elsewhere / "bounds.csv")) == {"t", "u"}
