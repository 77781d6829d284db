"""``export`` names every file it wrote (its "wrote" line listed three of the eleven)."""

from __future__ import annotations

from pathlib import Path

from minlp_track.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_the_wrote_line_lists_every_file_of_the_library(tmp_path, capsys):
    out = tmp_path / "lib"
    assert main(["export", "--scenario", str(ROOT / "models" / "scenarios" / "one_building.toml"),
                 "--horizon", "1", "--time-limit", "5", "--out", str(out)]) == 0
    line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("wrote "))
    listed = line.removeprefix("wrote ").split(", ")
    assert sorted(Path(p).name for p in listed) == sorted(f.name for f in out.iterdir())
    assert {Path(p).suffix for p in listed} >= {".nl", ".gms", ".sol", ".json", ".csv", ".solu"}
