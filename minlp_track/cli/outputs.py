"""The rules every output and input of a command follows, checked before any work starts.

Outputs: a file's folder exists and can be written, the file is a regular one (a FIFO would
block, a device be replaced), its extension is the command's, a symbolic link is written through;
a folder's parent exists. Each checked output is locked until the command ends (a second writer is
refused in one line naming the file), no output may be an input or another output, and a disk
fault of any output is one line naming it (:func:`writes_outputs`).

Inputs: regular files, or a FIFO where the command reads the input once (``--window <(cat
w.json)``); folders, devices and sockets are refused, as is a FIFO read more than once. The
scenario is read once (:func:`read_scenario_with_text` keeps its text for the sweeps to resume).
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import os
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

from ..core.errors import ScenarioError
from ..world.entities import Scenario
from ..world.scenario import default_scenario, load_scenario
from .console import CliError

#: The extensions of a picture (``--plot``).
PICTURE_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg")
#: The largest text input read (bytes): a scenario, a window, a settings file are kilobytes.
INPUT_TEXT_MAX_BYTES = 256 * 2**20

#: The output locks a command holds (see :func:`writes_outputs`), innermost command last.
_HELD_LOCKS: list[contextlib.ExitStack] = []


def writes_outputs(command: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    """Run a command holding the lock of every output it checked (:func:`hold_lock`) until it
    ends, and turn a disk fault of any output (:class:`~minlp_track.core.fileio.OutputError`: full,
    read-only, ...) into the one-line error naming the file."""
    from ..core.fileio import OutputError

    @functools.wraps(command)
    def run(args: argparse.Namespace) -> int:
        with contextlib.ExitStack() as locks:
            _HELD_LOCKS.append(locks)
            try:
                return command(args)
            except OutputError as exc:
                raise CliError(str(exc)) from None
            except BrokenPipeError:  # stdout closed (``| head``): main stops quietly
                raise
            except OSError as exc:  # a writer outside fileio's (a library's own staging): still one line
                raise CliError(os_error_line(exc)) from None
            finally:
                _HELD_LOCKS.remove(locks)

    return run


def os_error_line(exc: OSError) -> str:
    """``FILE: reason`` of an ``OSError`` (its one line, with the file it names if it names one)."""
    if exc.filename is None:
        return str(exc) or type(exc).__name__
    return f"{exc.filename}: {exc.strerror or exc}"


def hold_lock(path: Path, what: str) -> None:
    """Take the lock of the output ``path`` for the rest of the command (a second process
    writing it is refused in one line, before any work)."""
    from ..core.fileio import OutputError, output_lock

    if not _HELD_LOCKS:  # a helper called outside a command: nothing to hold the lock for
        return
    try:
        _HELD_LOCKS[-1].enter_context(output_lock(path))
    except OutputError as exc:
        raise CliError(f"{what}: {str(exc).removeprefix(f'{path}: ')}") from None


def output_path(value: str, option: str, suffixes: tuple[str, ...] = ()) -> Path:
    """An output file checked before any work starts: its folder exists and is writable, it is
    not a folder nor any other non-regular file (a FIFO would block, a device be replaced), its
    extension is one of ``suffixes`` (any, if empty); then locked for the command. A symbolic
    link is written through (the file it names is replaced, the link kept)."""
    from ..core.fileio import file_kind, output_target

    p = Path(value)
    if suffixes and p.suffix.lower() not in suffixes:
        raise CliError(f"{option} {value}: the file name must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise CliError(f"{option} {value}: is a directory, expected a file name")
    kind = file_kind(p)
    if kind not in (None, "a regular file"):
        raise CliError(f"{option} {value}: is {kind}, not a regular file (outputs are regular files)")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise CliError(f"{option} {value}: directory {parent} does not exist")
    target = output_target(p)
    if not target.parent.is_dir():
        raise CliError(f"{option} {value}: a link to {target}, whose directory does not exist")
    check_writable_dir(target.parent, f"{option} {value}")
    if target.exists() and not os.access(target, os.W_OK):
        raise CliError(f"{option} {value}: not writable")
    hold_lock(p, f"{option} {value}")
    return p


def check_writable_dir(folder: Path, what: str) -> None:
    """Create and remove a file in ``folder``: the only test that also holds for root and for
    file systems that refuse files whatever the permission bits say (``/proc``)."""
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".minlp-track-check-"):
            pass
    except OSError as exc:
        raise CliError(f"{what}: cannot write there ({exc.strerror or exc})") from None


def output_dir(value: str, option: str) -> Path:
    """An output folder checked before any work starts: not a file, its parent exists (it is
    made, with :func:`make_output_dir`, only once the work is about to write); then locked for
    the command (the lock file ``.NAME.lock`` is beside it)."""
    from ..core.fileio import file_kind

    out = Path(value)
    kind = file_kind(out)
    if kind not in (None, "a directory"):
        raise CliError(f"{option} {value}: is {'a file' if kind == 'a regular file' else kind}, "
                       "expected a directory")
    if not (out.parent if str(out.parent) else Path(".")).is_dir():
        raise CliError(f"{option} {value}: its parent directory does not exist")
    hold_lock(out, f"{option} {value}")
    return out


def make_output_dir(out: Path, option: str) -> Path:
    """Make the folder :func:`output_dir` checked, and prove it can be written."""
    try:
        out.mkdir(exist_ok=True)
    except OSError as exc:
        raise CliError(f"{option} {out}: cannot make the directory ({exc.strerror or exc})") from None
    check_writable_dir(out, f"{option} {out}")
    return out


def free_names(folder: Path, names: Sequence[str], what: str) -> None:
    """Refuse, before the work, an output ``folder/NAME`` that exists and is not a regular file
    (a folder named like a figure, a FIFO named like the table): writing it would fail at the
    end, or block."""
    from ..core.fileio import OutputError, check_outputs

    try:
        check_outputs(folder, names)
    except OutputError as exc:
        raise CliError(f"{what}: {exc}") from None


def free_prefix(folder: Path, prefix: str, what: str) -> None:
    """:func:`free_names` for every entry of ``folder`` whose name starts with ``prefix``."""
    if folder.is_dir():
        free_names(folder, sorted(p.name for p in folder.iterdir() if p.name.startswith(prefix)), what)


def distinct_paths(inputs: dict[str, str | None], outputs: dict[str, str | None]) -> None:
    """No output may overwrite an input or another output."""
    seen: dict[Path, str] = {}
    for option, value in [*inputs.items(), *outputs.items()]:
        if value is None:
            continue
        key = Path(os.path.realpath(value))  # Path.resolve raises on a loop of links
        if key in seen:
            kind = "an input" if seen[key] in inputs else "another output"
            raise CliError(f"{option} {value}: the same file as {seen[key]} ({kind}); "
                           "it would be overwritten")
        seen[key] = option


def input_file(value: str, option: str, reads_once: bool = False, missing_ok: bool = False) -> Path:
    """An input file checked before any work starts: a regular file, or a FIFO where the command
    reads the input once (``reads_once``: ``--window <(cat w.json)``). A folder, device or socket
    is refused (``/dev/zero`` would be read for ever), as is a FIFO for an input read more than
    once. ``missing_ok``: a missing file is left to the reader (its own message)."""
    from ..core.fileio import file_kind

    p = Path(value)
    kind = file_kind(p)
    if kind == "a directory":
        raise CliError(f"{option} {value}: is a directory, expected a file")
    if kind is None:
        if missing_ok:
            return p
        raise CliError(f"{option} {value}: no such file")
    if kind == "a FIFO" and not reads_once:
        raise CliError(f"{option} {value}: is a FIFO (a pipe), which can be read only once; this command "
                       "reads its input more than once: give a regular file")
    if kind not in ("a regular file", "a FIFO"):
        raise CliError(f"{option} {value}: is {kind}, expected a regular file")
    if not os.access(p, os.R_OK):
        raise CliError(f"{option} {value}: not readable")
    return p


def read_scenario(path: str | None) -> Scenario:
    """``--scenario``: the file's scenario, or the built-in one."""
    if path is not None:
        input_file(path, "--scenario", reads_once=True, missing_ok=True)
    return default_scenario() if path is None else load_scenario(path)


def read_scenario_with_text(path: str | None) -> tuple[Scenario, str]:
    """The scenario and its TOML text (the sweeps store the text in their files to resume), the
    file read once: ``--scenario <(cat f)`` (a pipe) can be read only once."""
    import tomllib

    from ..world.scenario import default_scenario_text, scenario_from_dict

    if path is None:
        return default_scenario(), default_scenario_text()
    input_file(path, "--scenario", reads_once=True, missing_ok=True)
    text = _scenario_text(path)
    try:
        data = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError) as exc:
        raise ScenarioError("<file>", path, f"is not valid TOML: {exc}", path) from None
    return scenario_from_dict(data, source=path), text


def _scenario_text(path: str) -> str:
    """The scenario file's text, read once and at most :data:`INPUT_TEXT_MAX_BYTES` of it."""
    try:
        with open(path, "rb") as f:
            raw = f.read(INPUT_TEXT_MAX_BYTES + 1)
    except OSError as exc:
        raise ScenarioError("<file>", path, f"cannot be read ({exc.strerror or exc})", path) from None
    if len(raw) > INPUT_TEXT_MAX_BYTES:
        raise ScenarioError("<file>", path, f"is larger than {INPUT_TEXT_MAX_BYTES} bytes: not a scenario",
                            path)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError("<file>", path, f"is not UTF-8 text (byte {exc.start}): not a TOML file",
                            path) from None
