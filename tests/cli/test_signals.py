"""SIGINT, SIGTERM and SIGHUP stop every long command as Ctrl-C does: the table printed, the JSON
and result files written with every finished window and run, exit status 128 + the signal's
number, one line on stderr (no traceback, not even a Dask worker's), no process left behind.

Each command runs in a child process (its own session, so that Ctrl-C can be sent to its whole
process group as a terminal does, and its descendants can be found); the signal is sent once the
command says (on stdout/stderr, or by a file it makes) that it is at the work the signal must stop.
No assertion depends on the machine's speed: every run is long enough to be still at its work when
the signal arrives, and only the finished work's presence is checked. Also in-process: signals
delivered from a timer thread into loops of compiled kernel calls never become a ``SystemError``.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest

from minlp_track import default_scenario
from minlp_track.core.signals import StopSignal, deferred, exit_status, interrupt_in_chain, stop_signals
from minlp_track.examples import synthetic_window
from minlp_track.loop.simulation import LoopOptions

pytestmark = pytest.mark.skipif(not hasattr(signal, "SIGHUP") or not Path("/proc").is_dir(),
                                reason="POSIX signals and /proc (Linux)")

SIGNALS = [signal.SIGINT, signal.SIGTERM, getattr(signal, "SIGHUP", signal.SIGTERM)]
#: How long a command may take to stop once signalled (a hang fails the test, not the run).
STOP_TIMEOUT_S = 120.0


@pytest.fixture(scope="module")
def long_window(tmp_path_factory):
    """A window whose branch and bound, at gap tolerance 0, runs far longer than a signal takes
    to arrive (H = 5: minutes to close the gap)."""
    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=5))
    return w.save(tmp_path_factory.mktemp("signals") / "long.json")


def _session_pids(sid: int) -> list[int]:
    """The live processes of session ``sid`` (zombies are dead: not counted)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()  # after "pid (comm) "
        if int(fields[3]) == sid and fields[0] != "Z":
            out.append(int(entry.name))
    return out


class _Child:
    """A ``minlp-track`` command in its own session, its stdout and stderr read as they come."""

    def __init__(self, argv: list[str], cwd: Path, tty: bool = False) -> None:
        """``tty``: stderr is a terminal (a pseudo-terminal), where the progress bars draw."""
        import pty

        env = dict(os.environ, NUMBA_NUM_THREADS="1", PYTHONUNBUFFERED="1")
        err_read, err_write = pty.openpty() if tty else os.pipe()
        if tty:  # 24 x 120 characters (a terminal of no size gets no bar)
            import fcntl
            import struct
            import termios

            fcntl.ioctl(err_write, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))
        self.proc = subprocess.Popen([sys.executable, "-m", "minlp_track.cli", *argv], cwd=cwd, env=env,
                                     stdout=subprocess.PIPE, stderr=err_write, start_new_session=True)
        os.close(err_write)
        self.text = {"out": "", "err": ""}
        self.changed = threading.Condition()
        assert self.proc.stdout is not None
        self.readers = [threading.Thread(target=self._read, args=(k, fd), daemon=True)
                        for k, fd in (("out", self.proc.stdout.fileno()), ("err", err_read))]
        for t in self.readers:
            t.start()

    def _read(self, key: str, fd: int) -> None:
        while True:
            try:
                chunk = os.read(fd, 4096)
            except OSError:  # a pseudo-terminal's end (EIO)
                chunk = b""
            if not chunk:
                break
            with self.changed:
                self.text[key] += chunk.decode(errors="replace")
                self.changed.notify_all()
        with self.changed:
            self.changed.notify_all()

    def wait_for(self, ready: Callable[[], bool], what: str) -> None:
        """Until ``ready()`` (checked whenever output arrives, and at least every 0.2 s)."""
        with self.changed:
            while not ready():
                if self.proc.poll() is not None and not any(t.is_alive() for t in self.readers):
                    rc, err = self.proc.returncode, self.text["err"]
                    raise AssertionError(f"ended (rc {rc}) before {what}:\n{err}")
                self.changed.wait(0.2)

    def stop(self, signum: int) -> int:
        """Send ``signum`` (Ctrl-C: to the process group, as a terminal does; the others: to the
        command alone), wait for the end; its exit status."""
        if signum == signal.SIGINT:
            os.killpg(self.proc.pid, signum)
        else:
            self.proc.send_signal(signum)
        rc = self.proc.wait(STOP_TIMEOUT_S)
        for t in self.readers:
            t.join(10)
        return rc

    def orphans(self) -> list[int]:
        """Processes of the command's session still alive once it ended (a grace of 10 s for a
        worker that the cluster's shutdown ended a moment after the command); then ended."""
        deadline = time.monotonic() + 10.0
        while (left := _session_pids(self.proc.pid)) and time.monotonic() < deadline:
            time.sleep(0.1)
        for pid in left:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        return left

    def kill(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()


@contextlib.contextmanager
def _command(argv: list[str], cwd: Path, tty: bool = False) -> Iterator[_Child]:
    child = _Child(argv, cwd, tty)
    try:
        yield child
    finally:
        child.kill()


def _progress(child: _Child, label: str, at_least: int = 1) -> Callable[[], bool]:
    """Whether the progress bar ``label`` has counted ``at_least`` finished items."""
    def ready() -> bool:
        counts = re.findall(rf"{re.escape(label)}.*?(\d+)/(\d+)", child.text["err"])
        return any(int(done) >= at_least for done, _ in counts)
    return ready


def _counted(child: _Child, label: str) -> int:
    counts = re.findall(rf"{re.escape(label)}.*?(\d+)/(\d+)", child.text["err"])
    return max(int(done) for done, _ in counts)


def _assert_clean_stop(child: _Child, rc: int, signum: int) -> None:
    err = child.text["err"]
    assert rc == 128 + signum, (rc, err)
    assert "Traceback" not in err and "SystemError" not in err, err
    assert "interrupted" in err, err
    assert child.orphans() == []


# ---------------------------------------------------------------------------------------------
# The commands


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_gap_prints_its_table_and_writes_its_json(long_window, tmp_path, signum):
    out = tmp_path / "gap.json"
    argv = ["gap", "--window", str(long_window), "--time-limit", "600", "--gap-tol", "0", "--json", str(out)]
    with _command(argv, tmp_path) as child:
        # the whole line: a signal within the progress line is gap's (run_gap's), not the branch and bound's
        child.wait_for(lambda: re.search(r"running branch and bound.*\n", child.text["err"]) is not None,
                       "the branch and bound")
        rc = child.stop(signum)
    _assert_clean_stop(child, rc, signum)
    assert "branch and bound on the controls" in child.text["out"], child.text
    assert "interrupted" in child.text["out"]
    methods = {m["name"]: m for m in json.loads(out.read_text())["methods"]}
    assert methods["branch and bound on the controls"]["termination"] == "interrupted"
    assert "heuristic (multi-start Nelder-Mead)" in methods


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_census_keeps_every_finished_window(tmp_path, signum):
    import xarray as xr

    out = tmp_path / "c.nc"
    argv = ["census", "--uavs", "1", "--runs", "4", "--steps", "20", "--every", "1", "--horizon", "2",
            "--node-limit", "2000", "--out", str(out)]
    with _command(argv, tmp_path) as child:
        child.wait_for(_progress(child, "census windows", 2), "two windows")
        rc = child.stop(signum)
    _assert_clean_stop(child, rc, signum)
    with xr.open_dataset(out, engine="scipy") as ds:
        done, errors = int(ds["done"].values.sum()), ds["error"].values.astype(str)
    assert done >= _counted(child, "census windows") >= 2  # every window counted is in the file
    assert (errors == "").all(), errors[errors != ""]  # the interrupt is no failed window
    assert done < ds["done"].size  # it did stop


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_experiment_keeps_every_finished_run(tmp_path, signum):
    _experiment(tmp_path, signum, [])


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=lambda s: signal.Signals(s).name)
def test_experiment_on_dask_keeps_its_runs_hides_the_workers_and_closes_the_cluster(tmp_path, signum):
    pytest.importorskip("dask.distributed")
    _experiment(tmp_path, signum, ["--workers", "1"])


def _experiment(tmp_path: Path, signum: int, extra: list[str]) -> None:
    import xarray as xr

    out = tmp_path / "e.nc"
    argv = ["experiment", "--uavs", "1", "--runs", "40", "--steps", "40", "--out", str(out), *extra]
    with _command(argv, tmp_path) as child:
        child.wait_for(_progress(child, "experiment runs", 1), "a finished run")
        rc = child.stop(signum)
    _assert_clean_stop(child, rc, signum)
    assert "distributed" not in child.text["err"], child.text["err"]  # no worker's log either
    with xr.open_dataset(out, engine="scipy") as ds:
        done, errors = int(ds["done"].values.sum()), ds["error"].values.astype(str)
    assert done >= _counted(child, "experiment runs") >= 1
    assert (errors == "").all(), errors[errors != ""]
    assert done < 40


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_simulate_stops_in_one_line(tmp_path, signum):
    out = tmp_path / "run.json"
    argv = ["simulate", "--steps", "2000", "--json", str(out)]
    with _command(argv, tmp_path, tty=True) as child:  # (its progress bar draws only on a terminal)
        child.wait_for(_progress(child, "simulate 1 UAV(s)", 1), "a step")
        rc = child.stop(signum)
    _assert_clean_stop(child, rc, signum)
    assert not out.exists()  # an unfinished run is not written as if it were one


@pytest.fixture(scope="module")
def short_window(tmp_path_factory):
    """A window whose export writes its files for seconds (H = 2: thousands of rows)."""
    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=2))
    return w.save(tmp_path_factory.mktemp("signals") / "short.json")


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_export_signalled_while_writing_leaves_a_whole_library(short_window, tmp_path, signum):
    from minlp_track.studies.export import INSTANCE_FILES, TABLE

    lib = tmp_path / "lib"
    lib.mkdir()
    argv = ["export", "--window", str(short_window), "--out", str(lib), "--name", "w", "--time-limit", "1"]
    with _command(argv, tmp_path) as child:  # the staging folder exists while the files are written
        child.wait_for(lambda: any(p.name.startswith(".partial-") for p in lib.iterdir()), "its staging")
        rc = child.stop(signum)
    _assert_clean_stop(child, rc, signum)
    left = sorted(p.name for p in lib.iterdir())
    assert not [n for n in left if n.startswith(".")], left  # no staging or half-committed folder
    instance = [f"w{suffix}" for suffix in INSTANCE_FILES]
    if (lib / TABLE).exists():  # stopped after the commit began: the whole instance and its row
        assert set(instance) <= set(left) and "w," in (lib / TABLE).read_text(), left
    else:  # stopped before: nothing
        assert left == []


# ---------------------------------------------------------------------------------------------
# In-process: the handler, the compiled-call race, the deferred block


def _shower(signum: int, times: int, rng: np.random.Generator, work: Callable[[], None]) -> dict[str, int]:
    """Deliver ``signum`` ``times`` times from a timer thread at random moments into ``work()``
    repeated; how each delivery ended."""
    seen: dict[str, int] = {}
    for _ in range(times):
        timer = threading.Timer(float(rng.uniform(0.0, 0.01)), os.kill, (os.getpid(), signum))
        outcome = "not delivered"
        try:
            try:
                timer.start()
                for _ in range(100_000):
                    work()
            except KeyboardInterrupt:
                outcome = "interrupt"
            except SystemError as exc:
                outcome = f"SystemError ({'from an interrupt' if interrupt_in_chain(exc) else 'other'})"
            timer.join()
        except KeyboardInterrupt:  # arrived after the work: counted, not a failure
            outcome = "interrupt"
        seen[outcome] = seen.get(outcome, 0) + 1
    return seen


@pytest.fixture(scope="module")
def box_call():
    """One call of the compiled box bound (returns arrays: their boxing calls Python back)."""
    import minlp_track.exact.branch_bound as bb

    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=2))
    ctx = bb.BoxContext.of(w, True)
    lo, hi = (np.asarray(v, dtype=float)[None] for v in w.control_bounds())
    bb.box_lower_bounds(ctx, lo, hi)  # compiled (or loaded) before the clock starts
    return lambda: bb.box_lower_bounds(ctx, lo, hi)


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_a_signal_into_compiled_calls_is_an_interrupt_never_a_system_error(box_call, signum):
    with stop_signals():
        seen = _shower(signum, 60, np.random.default_rng(signum), box_call)
    assert seen == {"interrupt": 60}


def test_without_the_handler_the_race_is_real_and_recognised(box_call):
    """Python's own SIGINT handler raises inside the call-back: some deliveries end as the
    SystemError this module exists for, each recognised as an interrupt by interrupt_in_chain."""
    seen = _shower(signal.SIGINT, 60, np.random.default_rng(7), box_call)
    assert seen.get("SystemError (from an interrupt)", 0) >= 1  # 59 of 60 on Python 3.11, numba 0.61
    assert "SystemError (other)" not in seen and sum(seen.values()) == 60


def test_an_interrupted_branch_and_bound_under_the_handler_reports_interrupted():
    from minlp_track.core.status import TerminationCondition
    from minlp_track.exact.branch_bound import branch_and_bound

    w = synthetic_window(default_scenario(), 1, 5, LoopOptions(horizon_steps=5))
    branch_and_bound(w, 1.0, 0.0, max_nodes=64)  # compiled before the signals
    rng = np.random.default_rng(3)
    with stop_signals():
        for _ in range(10):
            timer = threading.Timer(float(rng.uniform(0.0, 0.3)), os.kill, (os.getpid(), signal.SIGTERM))
            timer.start()
            res, _ = branch_and_bound(w, 600.0, 0.0)
            timer.join()
            assert res.termination is TerminationCondition.INTERRUPTED
            assert res.bound is None or res.bound <= (res.objective or np.inf)


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_a_signal_in_a_deferred_block_waits_for_its_end(signum):
    done = []
    with stop_signals(), pytest.raises(StopSignal) as caught:
        with deferred():
            signal.raise_signal(signum)
            done.append("the block ran to its end")
        done.append("never")
    assert done == ["the block ran to its end"] and caught.value.signum == signum
    assert exit_status() == 128 + signum


def test_ignored_signals_stay_ignored_and_handlers_are_restored():
    before = signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        with stop_signals():
            assert signal.getsignal(signal.SIGHUP) is signal.SIG_IGN  # nohup's SIGHUP
            assert signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL
            signal.raise_signal(signal.SIGHUP)  # ignored: nothing happens
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGHUP, before)


@pytest.mark.parametrize("exc, expected", [
    (KeyboardInterrupt(), True),
    (StopSignal(signal.SIGTERM), True),
    (ValueError("x"), False),
    (SystemError("returned a result with an exception set"), False),
])
def test_interrupt_in_chain(exc, expected):
    assert interrupt_in_chain(exc) is expected
    try:
        try:
            raise exc
        except BaseException as inner:
            raise SystemError("CPUDispatcher(box_bounds) returned a result with an exception set") from inner
    except SystemError as outer:
        assert interrupt_in_chain(outer) is expected
