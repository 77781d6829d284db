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
    (["gap", "--scip-settings", "{missing}"], "--scip-settings {missing}: no such file"),
    (["gap", "--json", "{dir}"], "is a directory"),
    (["gap", "--json", "{missing}/deeper/r.json"], "does not exist"),
    (["simulate", "--plot", "{dir}/run.txt"], "--plot {dir}/run.txt: the file name must end in .png"),
    (["simulate", "--animate", "{dir}/run.png"], "--animate {dir}/run.png: the file name must end in .gif"),
    (["simulate", "--json", "{dir}"], "--json {dir}: is a directory"),
    (["scenario", "--plot", "{dir}/map.gif"], "the file name must end in .png"),
    (["export", "--out", "{window}"], "is a file, expected a directory"),
    (["export", "--out", "{missing}/a/b"], "its parent directory does not exist"),
]


@pytest.fixture
def paths(tmp_path, tiny):
    window = tmp_path / "w.json"
    tiny.save(window)
    return {"window": str(window), "missing": str(tmp_path / "missing"), "dir": str(tmp_path)}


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
