"""Bad command-line input gets a one-line error naming the option and the value, before any work.

Each row: the arguments, and a piece of the message the user must see. "Before any work" is
checked by the absence of the progress line that starts building a window.
"""

from __future__ import annotations

import pytest

from minlp_track.cli import main

BAD = [
    (["gap", "--time-limit", "nan"], "--time-limit 'nan': must be a finite number of seconds > 0"),
    (["gap", "--time-limit", "inf"], "--time-limit 'inf': must be a finite number of seconds > 0"),
    (["gap", "--time-limit", "0"], "--time-limit '0': must be a finite number of seconds > 0"),
    (["gap", "--time-limit", "soon"], "--time-limit 'soon': must be a number of seconds"),
    (["gap", "--gap-tol", "nan"], "--gap-tol 'nan': must be in [0, 1)"),
    (["gap", "--gap-tol", "1"], "--gap-tol '1': must be in [0, 1)"),
    (["gap", "--gap-tol", "-0.1"], "--gap-tol '-0.1': must be in [0, 1)"),
    (["export", "--time-limit", "nan"], "--time-limit 'nan': must be a finite number of seconds > 0"),
    (["simulate", "--planner", "bnb", "--exact-time-limit", "nan"],
     "--exact-time-limit 'nan': must be a finite number of seconds > 0"),
    (["experiment", "--exact-time-limit", "-1", "--out", "r.nc"],
     "--exact-time-limit '-1': must be a finite number of seconds > 0"),
    (["gap", "--window", "{window}", "--horizon", "3"], "cannot be combined with --horizon"),
    (["gap", "--window", "{window}", "--uavs", "2", "--step", "4"], "cannot be combined with --uavs, --step"),
    (["export", "--window", "{window}", "--scenario", "x.toml"], "cannot be combined with --scenario"),
    (["gap", "--window", "{missing}"], "no such file"),
    (["gap", "--scip", "--scip-settings", "{missing}"], "--scip-settings {missing}: no such file"),
    (["gap", "--json", "{dir}"], "is a directory"),
    (["gap", "--json", "{missing}/deeper/r.json"], "does not exist"),
    (["simulate", "--plot", "{dir}/run.txt"], "--plot {dir}/run.txt: the file name must end in .png"),
    (["simulate", "--animate", "{dir}/run.png"], "--animate {dir}/run.png: the file name must end in .gif"),
    (["simulate", "--json", "{dir}"], "--json {dir}: is a directory"),
    (["scenario", "--plot", "{dir}/map.gif"], "the file name must end in .png"),
    (["export", "--out", "{window}"], "is a file, expected a directory"),
    (["export", "--out", "{missing}/a/b"], "its parent directory does not exist"),
    # found by trying some 500 inputs as a careful user would
    (["simulate", "--seed", "-1"], "--seed '-1': must be >= 0"),
    (["gap", "--seed", "-3"], "--seed '-3': must be >= 0"),
    (["window", "--horizon", "201", "--out", "{dir}/w.json"], "--horizon '201': must be <= 200"),
    (["simulate", "--steps", "1000000000"], "--steps '1000000000': must be <= 100000"),
    (["gap", "--step", "1000000000"], "--step '1000000000': must be <= 100000"),
    (["experiment", "--runs", "100000000", "--out", "{dir}/r.nc"], "--runs '100000000': must be <= 10000"),
    (["experiment", "--uavs", "5-1", "--out", "{dir}/r.nc"], "the range 5-1 runs backwards"),
    (["gap", "--time-limit", "1e308"], "must be a finite number of seconds > 0 and <= 3.2e+07"),
    (["gap", "--window", "{dir}"], "is a directory, expected a file"),
    (["gap", "--window", ""], "is a directory, expected a file"),
    (["gap", "--json", ""], "is a directory"),
    (["gap", "--no-branch-bound", "--node-limit", "5"], "--node-limit: set the branch and bound"),
    (["gap", "--no-branch-bound", "--gap-tol", "0.1"], "--gap-tol: set the branch and bound"),
    (["gap", "--scip-settings", "{settings}"], "--scip-settings: set SCIP, which runs only with --scip"),
    (["gap", "--scip", "--no-scip"], "unrecognized arguments: --no-scip"),  # removed: it did nothing
    (["gap", "--scip", "--scip-settings", "{bad_settings}"], "limits/nosuch = 3: SCIP refuses it"),
    (["gap", "--scip", "--scip-settings", "{time_settings}"], "limits/time = 1000: the time limit is set by"),
    (["gap", "--window", "{window}", "--json", "{window}"], "the same file as --window"),
    (["simulate", "--json", "{dir}/same.png", "--plot", "{dir}/same.png"], "the same file as --plot"),
    (["simulate", "--exact-time-limit", "3"], "--exact-time-limit: applies only with --planner"),
    (["window", "--out", "{dir}/w.toml"], "--out {dir}/w.toml: the file name must end in .json"),
    (["experiment", "--out", "{dir}/r.txt"], "the file name must end in .nc"),
    (["experiment", "--out", "{window_nc}", "--runs", "1", "--steps", "1"], "not an experiment results file"),
    (["plot", "{window}", "--out", "{dir}/figs"], "not an experiment results file"),
    (["plot", "{dir}", "--out", "{dir}/figs"], "is a directory, expected a file"),
    (["export", "--name", "..", "--window", "{window}", "--out", "{dir}/e"], "name = '..': use letters"),
    (["export", "--window", "{window}", "--out", "{foreign_table_dir}"], "not a bounds table of minlp-track"),
    (["scenario", "--scenario", "{latin1}"], "is not UTF-8 text"),
    (["gap", "--window", "{binary}"], "not UTF-8 text"),
    (["simulate", "--json", "/proc/x.json"], "cannot write there"),
]


@pytest.fixture
def paths(tmp_path, tiny):
    window = tmp_path / "w.json"
    tiny.save(window)
    files = {"settings": "limits/gap = 0.01\n", "bad_settings": "limits/nosuch = 3\n",
             "time_settings": "limits/time = 1000\n"}
    out = {"window": str(window), "missing": str(tmp_path / "missing"), "dir": str(tmp_path)}
    for key, text in files.items():
        (tmp_path / f"{key}.set").write_text(text)
        out[key] = str(tmp_path / f"{key}.set")
    (tmp_path / "w.nc").write_text(window.read_text())
    out["window_nc"] = str(tmp_path / "w.nc")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "bounds.csv").write_text("foo,bar\n1,2\n")
    out["foreign_table_dir"] = str(foreign)
    (tmp_path / "latin1.toml").write_bytes('name = "caf\u00e9"\n'.encode("latin-1"))
    out["latin1"] = str(tmp_path / "latin1.toml")
    (tmp_path / "binary.json").write_bytes(bytes(range(256)))
    out["binary"] = str(tmp_path / "binary.json")
    return out


@pytest.mark.parametrize(("argv", "message"), BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_input_is_refused_with_a_message_naming_it(argv, message, paths, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = [a.format(**paths) for a in argv]
    with pytest.raises(SystemExit) as exc_info:
        raise SystemExit(main(argv))
    assert exc_info.value.code == 2
    err = capsys.readouterr().err
    assert message.format(**paths) in err
    assert "Traceback" not in err and "building the window" not in err
    assert len([line for line in err.splitlines() if "error" in line]) == 1


def test_export_defaults_to_a_new_folder_not_the_committed_library(tmp_path, monkeypatch):
    from minlp_track.cli import build_parser

    args = build_parser().parse_args(["export"])
    assert args.out == "exported"
