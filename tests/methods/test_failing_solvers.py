"""A failing solver is a row, never the end of the report (issue 23, section 3).

A solver that fails where it runs — raises at solve time, dies of a signal, is refused by its
licence, cannot take the window — becomes one ``error`` (or ``skipped``) row that quotes it;
the heuristic, information-bound and branch-and-bound rows are still printed and the JSON is
still written. Settings whose failure can be seen before any work are refused in one line naming
the setting. A solver's process never outlives the process that started it.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from minlp_track.cli import main
from minlp_track.core.errors import SolverMissingError
from minlp_track.core.status import SolutionStatus, TerminationCondition
from minlp_track.exact.results import failed_row, row_or_failure
from minlp_track.exact.solvers import deadline, options
from minlp_track.exact.solvers import scip as scip_driver
from minlp_track.exact.solvers.deadline import SolverFailure, call_with_deadline, quoted_errors

pytestmark = pytest.mark.solver

MISSING = "/nonexistent-folder-of-minlp-track/out"

#: (setting, value, what SCIP or the up-front check says). Each is accepted by SCIP's setParam;
#: each but the last fails when SCIP solves (the last: SIGSEGV inside SCIP 10.0.2's symmetry
#: detection on the README's default window, a hang past the limit on the tiny one).
SCIP_SOLVE_TIME_FAILURES = [
    ("visual/vbcfilename", f"{MISSING}/a.vbc", "does not exist"),
    ("visual/bakfilename", f"{MISSING}/a.bak", "does not exist"),
    ("heuristics/alns/rewardfilename", f"{MISSING}/reward.txt", "does not exist"),
    ("estimation/regforestfilename", f"{MISSING}/forest.rfcsv", "no such readable file"),
    ("nlp/solver", "nosuch", "no such NLP solver"),
    ("nlpi/ipopt/linear_solver", "ma57", "libhsl"),
    ("nlpi/ipopt/linear_solver", "pardiso", "fails when it solves"),
]


#: Cousins refused up front too: other file parameters, a folder where a file goes, a relative
#: missing folder, a solver name in the wrong case, linear solvers Ipopt refuses (SCIP then goes on
#: without them: the setting would be ignored in silence) or cannot load.
SCIP_UP_FRONT_COUSINS = [
    ("heuristics/repair/filename", f"{MISSING}/start.sol", "no such readable file"),
    ("nlpi/ipopt/optfile", f"{MISSING}/ipopt.opt", "no such readable file"),
    ("visual/vbcfilename", "/", "cannot write it"),
    ("visual/vbcfilename", "no-such-subfolder/a.vbc", "does not exist"),
    ("nlp/solver", "IPOPT", "no such NLP solver"),
    ("nlpi/ipopt/linear_solver", "spral", "goes on without it"),
    ("nlpi/ipopt/linear_solver", "nosuch", "goes on without it"),
    ("nlpi/ipopt/linear_solver", "ma27", "libhsl"),
]


def _gap(tmp_path: Path, window: Any, *extra: str, name: str = "gap") -> tuple[int, dict[str, Any], str]:
    """``minlp-track gap`` on ``window`` (tiny limits): its code, its JSON and its stdout+stderr."""
    wfile, out = tmp_path / f"{name}.window.json", tmp_path / f"{name}.json"
    window.save(wfile)
    rc = main(["gap", "--window", str(wfile), "--time-limit", "2", "--node-limit", "20", "--json", str(out),
               *extra])
    data = json.loads(out.read_text()) if out.exists() else {}
    return rc, data, ""


def _rows(data: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {m["name"].split(" (")[0]: m for m in data["methods"]}


def _assert_report_whole(data: dict[str, Any], out: str) -> None:
    """The heuristic, information-bound and branch-and-bound rows are there, in the JSON and the table."""
    rows = _rows(data)
    assert rows["heuristic"]["termination"] == "evaluation limit"
    assert rows["heuristic"]["solution"] == "feasible"
    assert rows["information bound"]["bound_certified"]
    assert rows["branch and bound on the controls"]["bound_certified"]
    assert data["best_bound"] is not None
    for name in ("heuristic", "information bound", "branch and bound on the controls",
                 "best certified bound"):
        assert name in out
    assert "Traceback" not in out


@pytest.mark.parametrize(("name", "value", "said"), SCIP_SOLVE_TIME_FAILURES + SCIP_UP_FRONT_COUSINS)
def test_a_scip_setting_that_fails_at_solve_time_is_refused_before_any_work(name, value, said, tiny,
                                                                            tmp_path, capsys):
    settings = tmp_path / "bad.set"
    settings.write_text(f"{name} = {value!r}\n".replace("'", '"'))
    rc, data, _ = _gap(tmp_path, tiny, "--scip", "--scip-settings", str(settings))
    err = capsys.readouterr().err
    assert rc == 2 and data == {}
    [line] = [x for x in err.splitlines() if x.startswith("minlp-track: error")]
    assert f"{name} = {value!r}" in line and said in line
    assert "running heuristic" not in err  # refused before any work


def test_good_scip_settings_pass_the_probe_and_print_nothing(capfd):
    options.check_scip_settings({**options.read_scip_settings(), "nlpi/ipopt/linear_solver": "mumps",
                                 "nlp/solver": "ipopt", "visual/vbcfilename": "-"})
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize(("name", "value", "said"), SCIP_SOLVE_TIME_FAILURES)
def test_a_scip_setting_that_fails_at_solve_time_is_an_error_row(name, value, said, tiny, tmp_path, capsys,
                                                                  monkeypatch):
    """Past the up-front checks (switched off here, as for a failure no check foresees) the
    solver's failure is the SCIP row, quoting SCIP; every other row is printed and written."""
    monkeypatch.setattr(options, "check_scip_settings", lambda *a, **k: None)
    monkeypatch.setattr(scip_driver, "check_scip_settings", lambda *a, **k: None)
    settings = tmp_path / "bad.set"
    settings.write_text(f"{name} = {value!r}\n".replace("'", '"'))
    rc, data, _ = _gap(tmp_path, tiny, "--scip", "--scip-settings", str(settings))
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    row = _rows(data)["SCIP"]
    assert row["termination"] == "error" and row["solution"] == "none"
    assert row["bound"] is None and not row["bound_certified"] and row["objective"] is None
    assert row["message"].startswith("failed: ") and "SCIP" in row["message"] and name in row["message"]
    assert "error; none" in out.out


def test_presolving_off_is_not_refused_and_never_ends_the_report(tiny, tmp_path, capsys, monkeypatch):
    """``presolving/maxrounds = 0`` is a valid setting (SCIP 10.0.2 dies of SIGSEGV with it in its
    symmetry detection on the README's default window, and outlives its limit on the tiny one):
    whatever it does, the report is whole."""
    monkeypatch.setattr(deadline, "HARD_LIMIT_SLACK_S", 1.0)
    settings = tmp_path / "off.set"
    settings.write_text("presolving/maxrounds = 0\n")
    options.check_scip_settings({"presolving/maxrounds": 0})
    rc, data, _ = _gap(tmp_path, tiny, "--scip", "--scip-settings", str(settings))
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    assert _rows(data)["SCIP"]["termination"] in ("error", "time limit", "optimal", "gap limit")


def _segfault(*args: Any, **kwargs: Any) -> None:
    os.kill(os.getpid(), signal.SIGSEGV)


@pytest.mark.parametrize("driver", ["scip", "casadi"])
def test_a_solver_killed_by_a_signal_is_an_error_row_naming_the_signal(driver, tiny, tmp_path, capsys,
                                                                      monkeypatch):
    if driver == "scip":
        monkeypatch.setattr(scip_driver, "_solve_scip_here", _segfault)
        extra = ["--scip"]
    else:
        import minlp_track.exact.solvers.casadi_local as cl

        monkeypatch.setattr(cl, "_solve_casadi_here", _segfault)
        extra = ["--casadi"]
    rc, data, _ = _gap(tmp_path, tiny, *extra)
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    failed = [m for m in data["methods"] if m["termination"] == "error"]
    assert failed and all("killed by signal SIGSEGV" in m["message"] for m in failed)
    assert len(failed) == (1 if driver == "scip" else 2)  # the other CasADi solve ran too


def test_a_failure_keeps_the_solvers_words_and_the_signal():
    assert call_with_deadline(_segfault, 30.0)[1].reason.startswith(
        "the solver process was killed by signal SIGSEGV")

    def fails() -> None:
        sys.stderr.write("some warning\n[/build/src/scip/visual.c:148] ERROR: error creating file </x/a>\n"
                         "[scip_solve.c:1907] ERROR: Error <-8> in function call\n")
        raise OSError("SCIP: cannot create file!")

    kind, exc = call_with_deadline(fails, 30.0)
    assert kind == "raised" and isinstance(exc, SolverFailure)
    assert exc.reason == "OSError: SCIP: cannot create file!"
    assert exc.said == "[visual.c:148] ERROR: error creating file </x/a>"
    row = failed_row("SCIP (tightened MINLP)", "SCIP", exc, 1.5, "settings: a = 1")
    assert row.termination is TerminationCondition.ERROR and row.solution is SolutionStatus.NONE
    assert row.bound is None and not row.bound_certified and row.wall_s == 1.5
    assert "cannot create file" in row.message and "visual.c:148" in row.message and "a = 1" in row.message


def test_the_quote_is_the_solvers_error_lines_not_its_trail():
    text = ("[/__w/x/src/scip/nlpi_ipopt.cpp:472] ERROR: Exception of type: LIBRARY_FAILURE at line 90:\n"
            " Exception message: libhsl.so: cannot open shared object file\n"
            "[nlpi.c:605] ERROR: Error <0> in function call\n")
    assert quoted_errors(text) == ("[nlpi_ipopt.cpp:472] ERROR: Exception of type: LIBRARY_FAILURE at line "
                                   "90: | Exception message: libhsl.so: cannot open shared object file")
    assert quoted_errors("a\nb\nc\nd\n") == "b | c | d"
    assert quoted_errors("") == ""


def test_row_or_failure_turns_an_exception_or_an_interrupt_into_a_row():
    def boom() -> Any:
        raise RuntimeError("no licence")

    def interrupted() -> Any:
        raise KeyboardInterrupt

    assert row_or_failure("X", "x", boom).termination is TerminationCondition.ERROR
    assert "no licence" in row_or_failure("X", "x", boom).message
    stopped = row_or_failure("X", "x", interrupted, interrupt_row=True)
    assert stopped.termination is TerminationCondition.INTERRUPTED
    with pytest.raises(KeyboardInterrupt):  # where the caller would go on (export): the interrupt goes up
        row_or_failure("X", "x", interrupted)

    def missing() -> Any:
        raise SolverMissingError("X is not available: pip install x")

    with pytest.raises(SolverMissingError):  # not a failure of a run: the one-line install hint
        row_or_failure("X", "x", missing)


def test_in_process_a_failure_is_a_solver_failure_too(monkeypatch):
    monkeypatch.setattr(deadline, "can_fork", lambda: False)

    def boom() -> None:
        raise ValueError("inside")

    kind, exc = call_with_deadline(boom, 30.0)
    assert kind == "raised" and isinstance(exc, SolverFailure) and exc.reason == "ValueError: inside"


# --------------------------------------------------------------------------------------------
# a solver's process never outlives its parent

PARENT = textwrap.dedent("""
    import os, sys, time
    from minlp_track.exact.solvers.deadline import call_with_deadline

    def solve(path):
        with open(path, "w") as f:
            f.write(str(os.getpid()))
        time.sleep(600)  # a long solve

    call_with_deadline(solve, 600.0, sys.argv[1])
""")


def _gone(pid: int) -> bool:
    """The process is gone (or a zombie nobody reaped yet: dead all the same)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return True
    return any(line.split()[1] in ("Z", "X") for line in status.splitlines() if line.startswith("State:"))


def _wait_for(test: Any, polls: int = 200) -> bool:
    for _ in range(polls):  # at most 20 s: how long does not matter, only that it happens
        if test():
            return True
        time.sleep(0.1)
    return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM, signal.SIGHUP, signal.SIGABRT,
                                 signal.SIGSEGV])
def test_the_solver_process_dies_with_its_parent(sig, tmp_path):
    pid_file = tmp_path / "child.pid"
    parent = subprocess.Popen([sys.executable, "-c", PARENT, str(pid_file)])
    try:
        assert _wait_for(lambda: pid_file.exists() and pid_file.read_text().strip() != "")
        child = int(pid_file.read_text())
        assert not _gone(child)
        parent.send_signal(sig)
        parent.wait(30)
        assert _wait_for(lambda: _gone(child)), f"solver process {child} outlived its parent"
    finally:
        if parent.poll() is None:
            parent.kill()


def test_a_child_that_does_not_answer_an_interrupt_is_stopped_without_the_long_wait(monkeypatch):
    """The parent is interrupted (a SIGTERM made Ctrl-C reaches only it); the child ignores
    SIGINT: after the grace it is killed and the interrupt goes on — no 10 s wait."""
    monkeypatch.setattr(deadline, "INTERRUPT_ECHO_S", 0.05)
    monkeypatch.setattr(deadline, "INTERRUPT_GRACE_S", 0.2)

    def deaf() -> None:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        time.sleep(600)

    def interrupt(_: float) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(deadline, "HEARTBEAT_S", 0.2)
    with pytest.raises(KeyboardInterrupt):
        call_with_deadline(deaf, 600.0, heartbeat=interrupt)
    assert not [p for p in __import__("multiprocessing").active_children() if p.is_alive()]


def test_a_child_that_answers_an_interrupt_gives_its_answer(monkeypatch):
    """The parent alone is interrupted: the child gets SIGINT and its interrupted answer is kept."""
    monkeypatch.setattr(deadline, "INTERRUPT_ECHO_S", 0.05)
    monkeypatch.setattr(deadline, "HEARTBEAT_S", 0.2)

    def answers() -> str:
        try:
            time.sleep(600)
        except KeyboardInterrupt:
            return "what I have"
        return "finished"

    def interrupt(_: float) -> None:
        raise KeyboardInterrupt

    assert call_with_deadline(answers, 600.0, heartbeat=interrupt) == ("ok", "what I have")


def test_an_interrupted_solver_is_a_row_and_the_rest_are_not_started(tiny, tmp_path, capsys, monkeypatch):
    import minlp_track.exact.solvers.casadi_local as cl

    def interrupted(*args: Any, **kwargs: Any) -> Any:
        raise KeyboardInterrupt

    monkeypatch.setattr(scip_driver, "solve_scip", interrupted)  # where the registry's SCIP looks it up
    monkeypatch.setattr(cl, "_solve_casadi_here", _segfault)
    rc, data, _ = _gap(tmp_path, tiny, "--scip", "--casadi")
    out = capsys.readouterr()
    assert rc != 0
    _assert_report_whole(data, out.out)
    assert _rows(data)["SCIP"]["termination"] == "interrupted"
    assert not any(m["name"].startswith(("Ipopt", "Bonmin")) for m in data["methods"])



# --------------------------------------------------------------------------------------------
# a licence Gurobi refuses, a window MAiNGO cannot take, a stray bonmin.opt


@pytest.mark.parametrize(("content", "said"), [(None, "no such readable file"),
                                               ("bogus\n", "Gurobi refuses it"),
                                               ("HOSTID=00000000\nTYPE=NODE\nEXPIRATION=2001-01-01\n",
                                                "Gurobi refuses it")])
def test_a_stale_gurobi_licence_is_a_skipped_row_with_the_reason(content, said, tiny, tmp_path, capsys,
                                                                monkeypatch):
    pytest.importorskip("gurobipy")
    licence = tmp_path / "gurobi.lic"
    if content is not None:
        licence.write_text(content)
    monkeypatch.setenv("GRB_LICENSE_FILE", str(licence))
    rc, data, _ = _gap(tmp_path, tiny, "--gurobi")
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    row = _rows(data)["Gurobi"]
    assert row["termination"] == "skipped" and "GRB_LICENSE_FILE" in row["message"] and said in row["message"]
    assert str(licence) in row["message"]


def test_a_gurobi_failure_past_the_licence_check_is_an_error_row(tiny, tmp_path, capsys, monkeypatch):
    """A licence that passes the check but fails in the solve (expired meanwhile): an error row."""
    gurobi = pytest.importorskip("minlp_track.exact.solvers.gurobi")
    pytest.importorskip("gurobipy")
    monkeypatch.setenv("GRB_LICENSE_FILE", str(tmp_path / "gone.lic"))
    monkeypatch.setattr(gurobi, "gurobi_skip_reason", lambda w: None)
    rc, data, _ = _gap(tmp_path, tiny, "--gurobi")
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    row = _rows(data)["Gurobi"]
    assert row["termination"] == "error" and "GurobiError" in row["message"] and "gone.lic" in row["message"]


@pytest.mark.parametrize("subintervals", [1, 4])
def test_maingo_on_a_kalman_bucy_window_is_skipped_with_the_reason(subintervals, tiny, tmp_path, capsys):
    pytest.importorskip("maingopy")
    window = replace(tiny, integration="kalman-bucy", integration_subintervals=subintervals)
    rc, data, _ = _gap(tmp_path, window, "--maingo")
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    row = _rows(data)["MAiNGO"]
    assert row["termination"] == "skipped" and row["message"]
    assert ("finite box" if subintervals == 1 else "integration_subintervals = 1") in row["message"]
    from minlp_track.exact.solvers.maingo import solve_maingo

    assert solve_maingo(window, 2.0).termination is TerminationCondition.SKIPPED  # the driver says it too


#: Files that tell Bonmin and Ipopt to stop at once: read, they make their rows a time limit.
STRAY_BONMIN = "bonmin.time_limit 0\n"
STRAY_IPOPT = "max_cpu_time 1e-9\nhessian_approximation nosuch\n"


@pytest.mark.parametrize("in_child", [True, False])
def test_stray_option_files_in_the_working_directory_are_ignored_or_named(in_child, tiny, tmp_path,
                                                                        monkeypatch):
    import minlp_track.exact.solvers.casadi_local as cl

    (tmp_path / "bonmin.opt").write_text(STRAY_BONMIN)
    (tmp_path / "ipopt.opt").write_text(STRAY_IPOPT)
    monkeypatch.chdir(tmp_path)
    if not in_child:
        monkeypatch.setattr(deadline, "can_fork", lambda: False)
    bonmin = cl.solve_casadi(tiny, "bonmin", 5.0)
    ipopt = cl.solve_casadi(tiny, "ipopt", 5.0)
    assert ipopt.termination is TerminationCondition.CONVERGED and "working directory" not in ipopt.message
    if in_child:  # ignored: Bonmin solves as without the files
        assert bonmin.termination is TerminationCondition.CONVERGED and bonmin.has_plan
        assert "bonmin.opt" not in bonmin.message
    else:  # read (nothing can stop it in-process): named in the row
        assert "./bonmin.opt" in bonmin.message and str(tmp_path) in bonmin.message


def test_a_certifier_that_fails_is_a_row_of_the_export_not_its_end(tiny, tmp_path, monkeypatch):
    from minlp_track.studies.export import _certifier_rows, export_window

    monkeypatch.setattr(scip_driver, "_solve_scip_here", _segfault)
    [(name, row)] = _certifier_rows(tiny, 2.0, None, ("scip",))
    assert name == "scip" and row.termination is TerminationCondition.ERROR
    assert "killed by signal SIGSEGV" in row.message and not row.bound_certified
    table = export_window(tiny, "t1", tmp_path, time_limit_s=2.0, solvers=("scip",))
    assert table["dual_scip"] == "" and table["dual_bnb"] != "" and table["primal"] != ""
    assert (tmp_path / "t1.nl").exists() and (tmp_path / "t1.meta.json").exists()


def test_without_room_for_the_childs_stderr_the_call_still_runs_and_fails_as_a_row(monkeypatch):
    import errno

    def full(*args: Any, **kwargs: Any) -> Any:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(deadline.tempfile, "TemporaryFile", full)
    assert call_with_deadline(sum, 30.0, [1, 2]) == ("ok", 3)
    kind, exc = call_with_deadline(_segfault, 30.0)
    assert kind == "raised" and "SIGSEGV" in exc.reason and exc.said == ""


def test_a_polish_that_fails_is_an_error_row(tiny, tmp_path, capsys, monkeypatch):
    import minlp_track.exact.polish as polish

    def fails(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError(".../casadi/interfaces/ipopt/ipopt_interface.cpp:42: Ipopt: invalid option")

    monkeypatch.setattr(polish, "polish", fails)
    rc, data, _ = _gap(tmp_path, tiny, "--polish")
    out = capsys.readouterr()
    assert rc == 0
    _assert_report_whole(data, out.out)
    row = _rows(data)["heuristic + Ipopt polish"]
    assert row["termination"] == "error" and "invalid option" in row["message"]


def test_a_stray_ipopt_opt_is_not_read_by_the_polish(tiny, tmp_path, monkeypatch):
    from minlp_track.exact.polish import polish_row

    (tmp_path / "ipopt.opt").write_text(STRAY_IPOPT)
    monkeypatch.chdir(tmp_path)
    row = polish_row(tiny, np.zeros((tiny.n_uavs, tiny.horizon_steps, 2)), 5.0)
    assert row.termination is TerminationCondition.CONVERGED, row.message
