"""The command line: the scenario job, its picture, and clear errors without tracebacks."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from minlp_track.cli import main
from minlp_track.world.scenario import default_scenario_text


def test_scenario_summary(capsys):
    assert main(["scenario"]) == 0
    out = capsys.readouterr().out
    assert "fig2-reconstruction" in out
    assert "8 convex prisms" in out and "T6" in out and "U5" in out


def test_scenario_plot_is_written(tmp_path: Path, capsys):
    png = tmp_path / "fig2.png"
    assert main(["scenario", "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert list(tmp_path.iterdir()) == [png]  # no temporary file left behind


def test_bad_scenario_file_gives_one_clear_line(tmp_path: Path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(default_scenario_text().replace("height_m = 150.0", "height_m = -150.0", 1))
    assert main(["scenario", "--scenario", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "buildings[0].height_m = -150.0: must be in (0, 10000] m" in err
    assert "Traceback" not in err


def test_plot_into_missing_directory_is_refused_before_work(tmp_path: Path, capsys):
    assert main(["scenario", "--plot", str(tmp_path / "no" / "fig.png")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert not (tmp_path / "no").exists()


def test_console_script_help_lists_subcommands():
    out = subprocess.run([sys.executable, "-m", "minlp_track.cli", "--help"], capture_output=True,
                         text=True, check=True).stdout
    assert "scenario" in out


def test_scenario_loads_from_models_directory(capsys):
    path = Path(__file__).resolve().parents[2] / "models" / "scenarios" / "one_building.toml"
    assert main(["scenario", "--scenario", str(path)]) == 0
    assert "one-building" in capsys.readouterr().out


def test_written_files_get_normal_permissions(tmp_path: Path):
    import os

    png = tmp_path / "fig.png"
    assert main(["scenario", "--plot", str(png)]) == 0
    umask = os.umask(0)
    os.umask(umask)
    assert png.stat().st_mode & 0o777 == 0o666 & ~umask


def test_output_piped_into_a_closed_reader_ends_quietly(tmp_path: Path):
    # `head` exits after one line while the plot is still being drawn: the later writes hit a
    # closed pipe
    cmd = f"{sys.executable} -u -m minlp_track.cli scenario --plot {tmp_path / 'f.png'} | head -1"
    proc = subprocess.run(cmd, shell=True, capture_output=True, text=True)
    assert proc.returncode == 0
    assert "Traceback" not in proc.stderr


@pytest.mark.slow
def test_simulate_writes_json_plot_and_animation(tmp_path: Path, capsys):
    import json

    args = ["simulate", "--uavs", "2", "--steps", "3", "--seed", "4", "--starts", "3",
            "--evaluations", "120", "--quiet", "--json", str(tmp_path / "r.json"),
            "--plot", str(tmp_path / "r.png"), "--animate", str(tmp_path / "r.gif")]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "2 UAV(s), 3 steps" in out and "building entries 0" in out
    data = json.loads((tmp_path / "r.json").read_text())
    assert {"dt_s", "uav_xy_m", "target_xy_m", "min_det_fused_cov"} <= set(data)
    assert (tmp_path / "r.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "r.gif").read_bytes()[:4] == b"GIF8"
    first = (tmp_path / "r.json").read_text()
    assert main(args) == 0  # the same seed gives the same file
    assert (tmp_path / "r.json").read_text() == first


def test_the_aimed_planner_flies_simulate_and_experiment(tmp_path: Path, capsys):
    import json

    args = ["simulate", "--uavs", "2", "--steps", "2", "--seed", "4", "--evaluations", "200", "--quiet",
            "--planner", "aimed", "--json", str(tmp_path / "a.json")]
    assert main(args) == 0
    assert "aimed" in json.loads((tmp_path / "a.json").read_text())["settings"]["planner"]
    assert main(["experiment", "--uavs", "1", "--runs", "1", "--steps", "2", "--planner", "aimed",
                 "--evaluations", "100", "--out", str(tmp_path / "e.nc")]) == 0
    assert main(["simulate", "--planner", "aimed", "--exact-time-limit", "3", "--steps", "1"]) == 2
    assert ("--exact-time-limit: applies only with --planner polish or aimed-polish or bnb or scip"
            in capsys.readouterr().err)


def test_simulate_refuses_bad_arguments(capsys):
    assert main(["simulate", "--uavs", "9", "--steps", "1"]) == 2
    assert "--uavs 9: the scenario defines only 5 UAVs" in capsys.readouterr().err
    assert main(["simulate", "--uavs", "0"]) == 2  # argparse's error: its exit code, returned
    assert "--uavs '0': must be >= 1" in capsys.readouterr().err


def test_window_command_saves_a_window_that_loads_and_evaluates(tmp_path: Path, capsys):
    import numpy as np

    from minlp_track.problem.objective import evaluate
    from minlp_track.problem.window import load_window

    out = tmp_path / "w.json"
    assert main(["window", "--uavs", "2", "--step", "2", "--uav", "2", "--starts", "3",
                 "--evaluations", "100", "--out", str(out)]) == 0
    assert "window of U2 at step 2" in capsys.readouterr().out
    w = load_window(out)
    assert w.step == 2 and w.uavs[0].name == "U2" and w.n_targets > 0
    lo, hi = w.control_bounds()
    assert evaluate(w, (lo + hi) / 2).objective.shape == (1,)
    assert np.all(np.isfinite(w.track_cov))
