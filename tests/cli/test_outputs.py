"""Every output of every command on a faulty disk, through a link, onto a FIFO, beside a folder of
its name, or while another process writes it: one line naming the file, never a traceback, and
never a lost result (``gap`` prints its table before the line about its JSON).

The disk's faults are injected in this process (the tests run as root, whom ``chmod`` does not
stop, and no small file system can be mounted): ``open``/``os.open``/``os.replace``/``os.mkdir``
of a path inside the test's output folder raise the ``OSError`` a full (``ENOSPC``) or read-only
(``EROFS``) disk raises; everything else (numba's cache, pytest) is left alone.
"""

from __future__ import annotations

import builtins
import errno
import fcntl
import io
import os
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from minlp_track.cli import main
from minlp_track.core import fileio

ONE_BUILDING = str(Path(__file__).resolve().parents[2] / "models" / "scenarios" / "one_building.toml")
TINY_PLANS = ["--starts", "1", "--evaluations", "20"]

#: Each command with one output ``{out}`` (a file or a folder) and the tiniest work that writes it.
COMMANDS = {
    "scenario": (["scenario", "--scenario", ONE_BUILDING, "--plot", "{out}"], "s.png"),
    "simulate": (["simulate", "--scenario", ONE_BUILDING, "--steps", "1", "--horizon", "1", *TINY_PLANS,
                  "--quiet", "--json", "{out}"], "run.json"),
    "window": (["window", "--scenario", ONE_BUILDING, "--step", "0", "--horizon", "1", *TINY_PLANS,
                "--out", "{out}"], "w.json"),
    "gap": (["gap", "--window", "{window}", "--time-limit", "5", "--node-limit", "5", "--json", "{out}"],
            "g.json"),
    "export": (["export", "--window", "{window}", "--time-limit", "5", "--out", "{out}"], "lib"),
    "experiment": (["experiment", "--scenario", ONE_BUILDING, "--uavs", "1", "--runs", "1", "--steps", "1",
                    "--horizon", "1", *TINY_PLANS, "--out", "{out}"], "r.nc"),
    "census": (["census", "--scenario", ONE_BUILDING, "--uavs", "1", "--runs", "1", "--steps", "1", "--every",
                "1", "--horizon", "1", "--node-limit", "5", *TINY_PLANS, "--out", "{out}"], "c.nc"),
    "plot": (["plot", "{census}", "--out", "{out}"], "figs"),
}
FOLDER_OUTPUTS = {"export", "plot"}
TABLE_LINE = "best certified bound"  # in gap's table


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, tiny):
    """A saved window and a finished census (the input of ``plot``), outside the output folder."""
    folder = tmp_path_factory.mktemp("inputs")
    window = folder / "w.json"
    tiny.save(window)
    census = folder / "c.nc"
    argv, _ = COMMANDS["census"]
    assert main([a.format(out=census) for a in argv]) == 0
    return {"window": str(window), "census": str(census)}


@pytest.fixture
def out_dir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    folder = tmp_path / "out"
    folder.mkdir()
    return folder


def _argv(command, inputs, out):
    argv, _ = COMMANDS[command]
    return [a.format(out=out, **inputs) for a in argv]


def _run(argv, capsys):
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _one_error_line(err, *names):
    assert "Traceback" not in err, err
    lines = [line for line in err.splitlines() if "error" in line]
    assert len(lines) == 1, err
    for name in names:
        assert str(name) in lines[0], (name, lines[0])
    return lines[0]


# ------------------------------------------------------------------------------------------------
# The disk's faults


def _inside(path, root):
    try:
        return os.path.realpath(os.fspath(path)).startswith(str(root))
    except TypeError:  # a file descriptor
        return False


def _fault(code):
    def raise_it(path):
        raise OSError(code, os.strerror(code), os.fspath(path))

    return raise_it


WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT


class _FullFile:
    """A file opened for writing on a full disk: it opens, and every write fails."""

    def __init__(self, f, name, code):
        self._f, self._name, self._code = f, name, code

    def write(self, data):
        raise OSError(self._code, os.strerror(self._code), os.fspath(self._name))

    def writelines(self, lines):
        self.write("")

    def __getattr__(self, attr):
        return getattr(self._f, attr)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._f.close()


def _inject(monkeypatch, root, code, at):
    """Make ``at`` fail with ``code`` inside ``root``: "write" (files open, writes fail), "open"
    (files do not open for writing), "os.open", "replace", "mkdir"."""
    fail = _fault(code)
    real_open, real_os_open, real_replace, real_mkdir = builtins.open, os.open, os.replace, os.mkdir

    def fake_open(file, mode="r", *args, **kwargs):
        writing = isinstance(mode, str) and set(mode) & set("wax+") and _inside(file, root)
        if writing and "open" in at:
            fail(file)
        f = real_open(file, mode, *args, **kwargs)
        return _FullFile(f, file, code) if writing else f

    def fake_os_open(path, flags, *args, **kwargs):
        if flags & WRITE_FLAGS and _inside(path, root):
            fail(path)
        return real_os_open(path, flags, *args, **kwargs)

    def fake_replace(src, dst, *args, **kwargs):
        if _inside(dst, root):
            fail(dst)
        return real_replace(src, dst, *args, **kwargs)

    def fake_mkdir(path, *args, **kwargs):
        if _inside(path, root):
            fail(path)
        return real_mkdir(path, *args, **kwargs)

    fakes = {"open": [(builtins, "open", fake_open), (io, "open", fake_open)],
             "os.open": [(os, "open", fake_os_open)], "replace": [(os, "replace", fake_replace)],
             "mkdir": [(os, "mkdir", fake_mkdir)]}
    fakes["write"] = fakes["open"]
    for module, name, fake in {entry for key in at for entry in fakes[key]}:
        monkeypatch.setattr(module, name, fake)


#: fault -> (errno, what fails, whether the work runs before it is found)
FAULTS = {
    "disk full while writing": (errno.ENOSPC, {"write"}, True),
    "disk full at the rename": (errno.ENOSPC, {"replace"}, True),
    "read-only disk": (errno.EROFS, {"open", "os.open", "replace", "mkdir"}, False),
    "permission lost before the rename": (errno.EACCES, {"replace"}, True),
}


@pytest.mark.parametrize("fault", list(FAULTS))
@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_disk_fault_is_one_line_naming_the_output(command, fault, inputs, out_dir, monkeypatch, capsys):
    code_errno, at, after_work = FAULTS[fault]
    out = out_dir / COMMANDS[command][1]
    argv = _argv(command, inputs, out)
    _inject(monkeypatch, out_dir, code_errno, at)
    code, stdout, err = _run(argv, capsys)
    assert code == 2
    line = _one_error_line(err, out)
    assert os.strerror(code_errno) in line
    if command == "gap" and after_work:  # the table first, then the line about the JSON
        assert TABLE_LINE in stdout
    monkeypatch.undo()
    left = sorted(p.name for p in out_dir.rglob(".*"))
    assert left == [], f"temporaries or lock files left: {left}"


@pytest.mark.parametrize("command", ["experiment", "census"])
def test_a_disk_that_fills_mid_sweep_leaves_the_last_good_file(command, inputs, out_dir, monkeypatch, capsys):
    """The first save works, the next ones meet a full disk: one line, and the file on disk is
    the last one written whole (the sweep resumes from it once there is room)."""
    from minlp_track.studies.census import open_census
    from minlp_track.studies.experiment import check_results_file

    out = out_dir / COMMANDS[command][1]
    argv = [*_argv(command, inputs, out)]
    argv[argv.index("--runs") + 1] = "2"
    real_replace, saves = os.replace, []

    def replace(src, dst, *args, **kwargs):
        if _inside(dst, out_dir):
            saves.append(dst)
            if len(saves) > 1:
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), os.fspath(dst))
        return real_replace(src, dst, *args, **kwargs)

    monkeypatch.setattr(os, "replace", replace)
    code, _, err = _run(argv, capsys)
    monkeypatch.undo()
    assert code == 2
    assert "No space left on device" in _one_error_line(err, out)
    assert len(saves) > 1
    (open_census if command == "census" else check_results_file)(out)  # whole, and readable


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a chmod 0o555 folder")
@pytest.mark.parametrize("command", ["gap", "window", "experiment"])
def test_a_read_only_folder_by_permissions(command, inputs, out_dir, capsys):
    out = out_dir / COMMANDS[command][1]
    out_dir.chmod(0o555)
    try:
        code, _, err = _run(_argv(command, inputs, out), capsys)
    finally:
        out_dir.chmod(0o755)
    assert code == 2
    _one_error_line(err, out)


# ------------------------------------------------------------------------------------------------
# Links, FIFOs, and names taken by folders


@pytest.mark.parametrize("command", list(COMMANDS))
def test_an_output_that_is_a_link_is_written_through(command, inputs, out_dir, capsys):
    """The link stays a link; the file (or folder) it names gets the output."""
    name = COMMANDS[command][1]
    real = out_dir / "elsewhere" / name
    real.parent.mkdir()
    if command in FOLDER_OUTPUTS:
        real.mkdir()
    link = out_dir / name
    link.symlink_to(real)
    code, _, err = _run(_argv(command, inputs, link), capsys)
    assert code == 0, err
    assert link.is_symlink() and os.readlink(link) == str(real)
    if command in FOLDER_OUTPUTS:
        assert any(real.iterdir())
    else:
        assert real.is_file() and real.stat().st_size > 0


def test_a_link_written_through_keeps_the_files_permissions(inputs, out_dir, capsys):
    real = out_dir / "real.json"
    real.write_text("{}")
    real.chmod(0o640)
    link = out_dir / "g.json"
    link.symlink_to(real)
    code, _, err = _run(_argv("gap", inputs, link), capsys)
    assert code == 0, err
    assert (real.stat().st_mode & 0o777) == 0o640 and '"methods"' in real.read_text()


@pytest.fixture
def alarm():
    """Fail (rather than hang) a test whose command blocks on a FIFO."""

    def expire(signum, frame):
        raise TimeoutError("the command blocked")

    old = signal.signal(signal.SIGALRM, expire)
    signal.alarm(60)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_fifo_as_output_is_refused_before_the_work(command, inputs, out_dir, capsys, alarm):
    fifo = out_dir / COMMANDS[command][1]
    os.mkfifo(fifo)
    code, stdout, err = _run(_argv(command, inputs, fifo), capsys)
    assert code == 2
    assert "FIFO" in _one_error_line(err, fifo)
    assert TABLE_LINE not in stdout


@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_loop_of_links_as_output_is_refused(command, inputs, out_dir, capsys):
    loop = out_dir / COMMANDS[command][1]
    loop.symlink_to(loop.name)
    code, _, err = _run(_argv(command, inputs, loop), capsys)
    assert code == 2
    assert "loop of symbolic links" in _one_error_line(err, loop)


@pytest.mark.parametrize("option", ["--json", "--window", "--scip-settings"])
def test_a_name_too_long_is_one_line(option, inputs, out_dir, capsys):
    long_name = str(out_dir / ("x" * 300 + ".json"))
    argv = {"--json": ["gap", "--window", inputs["window"], "--json", long_name],
            "--window": ["gap", "--window", long_name],
            "--scip-settings": ["gap", "--scip", "--scip-settings", long_name]}[option]
    code, _, err = _run(argv, capsys)
    assert code == 2
    assert "File name too long" in _one_error_line(err)


@pytest.fixture
def unix_socket(out_dir):
    """A socket file in the output folder: a non-regular file that is safe to aim at (never aim a
    test at /dev/null: code that replaces its outputs would replace the machine's)."""
    path = out_dir / "sock.json"
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(path))
    yield path
    sock.close()


@pytest.mark.parametrize("command", ["gap", "window", "experiment", "scenario"])
def test_a_socket_as_output_is_refused(command, inputs, out_dir, unix_socket, capsys):
    code, _, err = _run(_argv(command, inputs, unix_socket), capsys)
    assert code == 2
    assert "socket" in _one_error_line(err, unix_socket)
    assert unix_socket.is_socket()


def _collision(command, out_dir, inputs):
    """``(output, the path in the way)``: a name the command writes taken by a folder or a file."""
    out = out_dir / COMMANDS[command][1]
    if command == "plot":
        (out / "census_gap_distribution.png").mkdir(parents=True)
        return out, out / "census_gap_distribution.png"
    if command == "export":
        (out / "instances.solu").mkdir(parents=True)
        return out, out / "instances.solu"
    if command == "census":
        (out_dir / "c.windows").write_text("not a folder")
        return out, out_dir / "c.windows"
    out.mkdir()  # a single-file output: a folder of its name
    return out, out


EXPORT_NAME = "w_one-building_u1_h1_s3"


@pytest.mark.parametrize("command", list(COMMANDS))
def test_an_output_name_taken_by_a_folder_or_file_is_refused_before_the_work(command, inputs, out_dir,
                                                                              capsys):
    out, in_the_way = _collision(command, out_dir, inputs)
    code, stdout, err = _run(_argv(command, inputs, out), capsys)
    assert code == 2
    _one_error_line(err, in_the_way)
    assert TABLE_LINE not in stdout and "wrote" not in stdout


@pytest.mark.parametrize(("command", "name", "make"), [
    ("export", "bounds.csv", os.mkfifo),
    ("export", f"{EXPORT_NAME}.nl", os.mkdir),
    ("export", f"{EXPORT_NAME}.sol", os.mkfifo),
    ("plot", "census_worst_windows.png", os.mkfifo),
])
def test_every_file_of_a_folder_output_is_checked(command, name, make, inputs, out_dir, capsys, alarm):
    out = out_dir / COMMANDS[command][1]
    out.mkdir()
    make(out / name)
    code, _, err = _run(_argv(command, inputs, out), capsys)
    assert code == 2
    _one_error_line(err, out / name)


def test_a_census_windows_folder_holding_a_folder_named_like_a_window(inputs, out_dir, capsys):
    (out_dir / "c.windows" / "h1_u1_run0_step0_uav1.json").mkdir(parents=True)
    code, _, err = _run(_argv("census", inputs, out_dir / "c.nc"), capsys)
    assert code == 2
    _one_error_line(err, "h1_u1_run0_step0_uav1.json")


# ------------------------------------------------------------------------------------------------
# Two writers


@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_second_writer_is_refused_before_the_work(command, inputs, out_dir, capsys):
    """The lock held through another open file (as another process would hold it)."""
    out = out_dir / COMMANDS[command][1]
    lock = fileio.lock_file(out)
    with open(lock, "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        code, stdout, err = _run(_argv(command, inputs, out), capsys)
    assert code == 2
    assert "another process" in _one_error_line(err, out)
    assert not out.exists() and TABLE_LINE not in stdout


def test_two_processes_on_one_out(inputs, out_dir, capsys):
    """A real second process holds the lock: the sweep is refused naming it, and runs once it is gone."""
    out = out_dir / "r.nc"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys; from minlp_track.core.fileio import output_lock\n"
         f"with output_lock({str(out)!r}):\n    print('held', flush=True); sys.stdin.read()"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        code, _, err = _run(_argv("experiment", inputs, out), capsys)
        assert code == 2
        assert f"pid {holder.pid}" in _one_error_line(err, out, "another process")
    finally:
        holder.communicate("", timeout=60)
    assert not fileio.lock_file(out).exists()
    code, stdout, err = _run(_argv("experiment", inputs, out), capsys)
    assert code == 0, err
    assert "1 of 1 runs done" in stdout


@pytest.mark.parametrize("sweep", ["experiment", "census"])
def test_the_sweeps_lock_their_file_when_called_from_python(sweep, tmp_path):
    """Not only the command line: ``run_experiment``/``run_census`` hold the lock themselves (and
    nest inside the command's)."""
    from minlp_track import load_scenario
    from minlp_track.studies.census import CensusSpec, run_census
    from minlp_track.studies.experiment import ExperimentSpec, run_experiment

    text = Path(ONE_BUILDING).read_text()
    sc = load_scenario(ONE_BUILDING)
    out = tmp_path / f"{sweep}.nc"
    with open(fileio.lock_file(out), "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(fileio.OutputBusyError, match="another process"):
            if sweep == "experiment":
                run_experiment(sc, text, ExperimentSpec((1,), 1, 1, 0, "heuristic", 1, 20, 1.0, 1), out)
            else:
                run_census(sc, text, CensusSpec((1,), 1, 1, 1, (1,), 0, 5, None, 0.01, "heuristic", (), 1, 20,
                                                0.05, 1.0), out)
    assert not out.exists()


def test_the_lock_nests_within_one_process(tmp_path):
    out = tmp_path / "x.nc"
    with fileio.output_lock(out) as outer, fileio.output_lock(out) as inner:
        assert outer == inner and outer.exists()
    assert not outer.exists()


def test_the_lock_is_free_again_after_a_failed_command(inputs, out_dir, capsys):
    out = out_dir / "g.json"
    assert _run(["gap", "--window", str(out_dir / "missing.json"), "--json", str(out)], capsys)[0] == 2
    with fileio.output_lock(out):
        pass
    assert not fileio.lock_file(out).exists()


def test_a_lock_file_removed_under_a_waiting_opener_is_not_shared(tmp_path):
    """The protocol of :func:`fileio.output_lock`: who locks a lock file that was unlinked starts again."""
    out = tmp_path / "x.nc"
    with fileio.output_lock(out) as lock:
        stale = os.open(lock, os.O_RDWR)  # opened while held, as a racing process might
    fcntl.flock(stale, fcntl.LOCK_EX | fcntl.LOCK_NB)  # it gets the old, unlinked file
    try:
        with fileio.output_lock(out) as again:  # a new name, a new file: not blocked by the stale lock
            assert os.fstat(stale).st_ino != os.stat(again).st_ino
    finally:
        os.close(stale)


# ------------------------------------------------------------------------------------------------
# Inputs read once, and a scheduler that is not one


def _feed(fifo, text):
    def write():
        with open(fifo, "w") as f:
            f.write(text)

    thread = threading.Thread(target=write, daemon=True)
    thread.start()
    return thread


@pytest.mark.parametrize(("command", "done"), [
    ("scenario", "scenario   one-building"), ("experiment", "1 of 1 runs done, 0 failed"),
    ("census", "1 windows certified, 0 failed"), ("simulate", "plans: 1, infeasible 0"),
])
def test_a_scenario_from_a_pipe_is_read_once(command, done, inputs, out_dir, tmp_path, capsys, alarm):
    """``--scenario <(cat f)``: the sweeps store the scenario's text beside reading it, once."""
    fifo = tmp_path / "scenario.fifo"
    os.mkfifo(fifo)
    feeder = _feed(fifo, Path(ONE_BUILDING).read_text())
    argv = [str(fifo) if a == ONE_BUILDING else a
            for a in _argv(command, inputs, out_dir / COMMANDS[command][1])]
    code, stdout, err = _run(argv, capsys)
    feeder.join(timeout=5)
    assert code == 0, err
    assert done in stdout


def test_a_window_from_a_pipe_is_read_once(inputs, out_dir, tmp_path, capsys, alarm):
    fifo = tmp_path / "window.fifo"
    os.mkfifo(fifo)
    feeder = _feed(fifo, Path(inputs["window"]).read_text())
    code, stdout, err = _run(["gap", "--window", str(fifo), "--node-limit", "5", "--json",
                              str(out_dir / "g.json")], capsys)
    feeder.join(timeout=5)
    assert code == 0, err
    assert TABLE_LINE in stdout


@pytest.mark.parametrize(("argv", "message"), [
    (["plot", "{fifo}", "--out", "{out}/figs"], "is a FIFO (a pipe), which can be read only once"),
    (["scenario", "--scenario", "{socket}"], "is a socket, expected a regular file"),
    (["experiment", "--scenario", "{socket}", "--out", "{out}/r.nc"], "is a socket, expected a regular file"),
    (["gap", "--window", "{socket}"], "is a socket, expected a regular file"),
    (["gap", "--scip", "--scip-settings", "{socket}"], "is a socket, expected a regular file"),
    (["plot", "{socket}", "--out", "{out}/figs"], "is a socket, expected a regular file"),
])
def test_inputs_that_cannot_be_read_as_files_are_refused(argv, message, out_dir, tmp_path, unix_socket,
                                                         capsys, alarm):
    fifo = tmp_path / "in.fifo"
    os.mkfifo(fifo)
    code, _, err = _run([a.format(fifo=fifo, out=out_dir, socket=unix_socket) for a in argv], capsys)
    assert code == 2
    assert message in _one_error_line(err)


@pytest.mark.parametrize("argv", [["scenario", "--scenario", "/dev/zero"], ["gap", "--window", "/dev/zero"]])
def test_an_endless_device_as_input_is_refused(argv):
    """In a child process with its memory capped: code that read /dev/zero would fill the machine's."""
    import resource

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (4 * 2**30, 4 * 2**30))

    done = subprocess.run([sys.executable, "-m", "minlp_track.cli", *argv], capture_output=True, text=True,
                          timeout=120, preexec_fn=cap)
    assert done.returncode == 2
    assert "/dev/zero: is a character device, expected a regular file" in _one_error_line(done.stderr)


@pytest.fixture
def silent_server():
    """A TCP server on the loopback that accepts connections and never says a word."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(8)
    accepted = []

    def accept():
        while True:
            try:
                accepted.append(server.accept()[0])
            except OSError:
                return

    threading.Thread(target=accept, daemon=True).start()
    yield f"tcp://127.0.0.1:{server.getsockname()[1]}"
    server.close()
    for conn in accepted:
        conn.close()


@pytest.mark.parametrize("command", ["experiment", "census"])
def test_a_scheduler_that_is_not_dask_is_given_up_in_one_line(command, silent_server, inputs, out_dir,
                                                               monkeypatch, capsys):
    from minlp_track.loop import dist

    monkeypatch.setattr(dist, "SCHEDULER_TIMEOUT_S", 0.5)  # the stated 10 s, shortened for the suite
    argv = [*_argv(command, inputs, out_dir / COMMANDS[command][1]), "--scheduler", silent_server]
    code, _, err = _run(argv, capsys)
    assert code == 2
    assert "no Dask scheduler answered within 0.5 s" in _one_error_line(err, silent_server)


def test_check_scheduler_names_a_bad_address():
    from minlp_track.loop.dist import check_scheduler

    with pytest.raises(RuntimeError, match=r"--scheduler nosuch://x: no Dask scheduler answered .*unknown"):
        check_scheduler("nosuch://x", 0.5)
