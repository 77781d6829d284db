"""Solver option files in each solver's native format (``solvers/README.md`` explains them).

The packaged defaults live in ``minlp_track/data/`` so that they exist after a plain
``pip install .``; a user tunes a solver by pointing a driver to a copy.
"""

from __future__ import annotations

import functools
import os
import sys
import tempfile
from importlib import resources
from pathlib import Path
from typing import Any

from .deadline import SolverFailure, call_with_deadline, can_fork, quoted_errors, silenced


def _option_file(path: str | Path | None, packaged: str) -> list[tuple[str, int, str]]:
    """``(source, line number, text)`` of the non-comment lines of an option file (the packaged
    ``minlp_track/data/<packaged>`` when ``path`` is None)."""
    if path is None:
        text = resources.files("minlp_track").joinpath("data", packaged).read_text("utf-8")
        source = f"<built-in {packaged}>"
    else:
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as exc:
            raise ValueError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        source = str(path)
    lines = [(source, n, raw.split("#", 1)[0].strip()) for n, raw in enumerate(text.splitlines(), 1)]
    return [line for line in lines if line[2]]


def read_scip_settings(path: str | Path | None = None) -> dict[str, Any]:
    """Parameters from a SCIP ``.set`` file (``name = value`` lines, ``#`` comments); the packaged
    defaults (``minlp_track/data/scip.set``) when ``path`` is None."""
    out: dict[str, Any] = {}
    for source, n, line in _option_file(path, "scip.set"):
        if "=" not in line:
            raise ValueError(f"{source}:{n}: {line!r}: expected 'name = value'")
        key, value = (part.strip() for part in line.split("=", 1))
        low = value.lower()
        out[key] = (low == "true") if low in ("true", "false") else _number_or_text(value)
    return out


def read_ipopt_options(path: str | Path | None = None) -> dict[str, Any]:
    """Options from an Ipopt ``.opt`` file (``name value`` lines, ``#`` comments); the packaged
    defaults (``minlp_track/data/ipopt.opt``) when ``path`` is None."""
    out: dict[str, Any] = {}
    for source, n, line in _option_file(path, "ipopt.opt"):
        parts = line.split()
        if len(parts) != 2:
            raise ValueError(f"{source}:{n}: {line!r}: expected 'name value'")
        out[parts[0]] = _number_or_text(parts[1])
    return out


def _number_or_text(value: str) -> Any:
    try:
        return int(value)
    except ValueError:
        try:
            return float(value)
        except ValueError:
            return value.strip('"')


def check_scip_settings(settings: dict[str, Any], source: str = "<settings>") -> None:
    """Refuse, before any work, SCIP parameters SCIP does not know or whose values it refuses
    (each is applied to a throw-away SCIP model), and ``limits/time``, which would override the
    method's own time limit (give that to the driver instead)."""
    if "limits/time" in settings:
        raise ValueError(f"{source}: limits/time = {settings['limits/time']!r}: the time limit is set by "
                         "the driver's time limit (--time-limit), not by the settings file")
    try:
        import pyscipopt
    except ImportError:  # the driver says how to install it
        return
    model = pyscipopt.Model()
    model.hideOutput()
    for name, value in settings.items():
        with silenced(2):  # SCIP prints its C error trail for a refused value
            try:
                model.setParam(name, value)
                reason = None
            except Exception as exc:  # PySCIPOpt raises KeyError, ValueError, Warning, ...
                reason = str(exc.args[0] if isinstance(exc, KeyError) and exc.args else exc).strip()
                reason = reason or type(exc).__name__
        if reason is not None:
            raise ValueError(f"{source}: {name} = {value!r}: SCIP refuses it ({reason})")
    _check_scip_files(settings, source)
    _check_nlp_solver(settings, source)
    probe_scip_settings(settings, source)


#: SCIP parameters naming a file SCIP writes (its folder must exist and be writable) ...
SCIP_OUTPUT_FILES = ("visual/vbcfilename", "visual/bakfilename", "heuristics/alns/rewardfilename")
#: ... and a file SCIP reads (it must exist). Any other ``.../...filename`` is taken as written.
SCIP_INPUT_FILES = ("estimation/regforestfilename", "heuristics/repair/filename", "nlpi/ipopt/optfile",
                    "solvingphases/feassetname", "solvingphases/improvesetname", "solvingphases/proofsetname")
#: The value that means "no file" (SCIP's default), beside the empty string.
NO_FILE = "-"


def _file_problem(name: str, value: str) -> str | None:
    """Why SCIP could not use ``value`` as the file of parameter ``name`` (None: it can)."""
    path = Path(value)
    if name in SCIP_INPUT_FILES:
        if not path.is_file() or not os.access(path, os.R_OK):
            return "no such readable file (SCIP reads it)"
        return None
    folder = path.parent
    if not folder.is_dir():
        return f"the folder {str(folder)!r} does not exist (SCIP writes the file)"
    if path.is_dir() or not os.access(folder, os.W_OK):
        return "SCIP cannot write it (a folder, or a folder not writable)"
    return None


def _check_scip_files(settings: dict[str, Any], source: str) -> None:
    """Refuse file parameters SCIP would fail on at solve time (a missing folder or input file)."""
    for name, value in settings.items():
        is_file = name in SCIP_INPUT_FILES or name in SCIP_OUTPUT_FILES or name.endswith("filename")
        if not is_file or not isinstance(value, str) or value in ("", NO_FILE):
            continue
        problem = _file_problem(name, value)
        if problem is not None:
            raise ValueError(f"{source}: {name} = {value!r}: {problem}")


def scip_nlp_solvers() -> tuple[str, ...]:
    """The NLP solvers (NLPIs) this SCIP has (each has a parameter ``nlpi/<name>/priority``)."""
    import pyscipopt

    params = pyscipopt.Model().getParams()
    return tuple(sorted({k.split("/")[1] for k in params
                         if k.startswith("nlpi/") and k.endswith("/priority")}))


def _check_nlp_solver(settings: dict[str, Any], source: str) -> None:
    value = settings.get("nlp/solver")
    if value is None or value == "":
        return
    known = scip_nlp_solvers()
    if value not in known:
        raise ValueError(f"{source}: nlp/solver = {value!r}: this SCIP has no such NLP solver "
                         f"(it has: {', '.join(known) or 'none'}; '' chooses by priority)")


#: A probe solve's limits: SCIP's time limit, and the wall time after which the probe is killed.
PROBE_TIME_LIMIT_S, PROBE_WALL_S = 2.0, 20.0


def _probe_solve(settings: tuple[tuple[str, Any], ...]) -> str:
    """SCIP with ``settings`` on a two-variable nonconvex MINLP (its NLP solver, heuristics and
    output files all start): the error lines SCIP wrote while it solved anyway (an option value
    its NLP solver refused, and went on without), or the exception it raises (its error lines
    left on stderr, for :func:`~minlp_track.exact.solvers.deadline.call_with_deadline` to quote)."""
    import pyscipopt

    m = pyscipopt.Model()
    m.hideOutput()
    x, y = m.addVar("x", lb=-2, ub=3), m.addVar("y", lb=-2, ub=3)
    z = m.addVar("z", vtype="B")
    m.addCons(x * x + y * y <= 4 + z)
    m.addCons(x * y >= 0.5)
    m.setObjective(-x - y + z)
    for name, value in settings:
        m.setParam(name, value)
    m.setParam("limits/time", PROBE_TIME_LIMIT_S)
    m.setParam("display/verblevel", 0)
    with tempfile.TemporaryFile() as log:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(log.fileno(), 2)
        try:
            m.optimize()
        except BaseException:
            os.dup2(saved, 2)
            log.seek(0)
            os.write(2, log.read())
            raise
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        log.seek(0)
        return quoted_errors(log.read().decode("utf-8", "replace"), fallback=False)


@functools.lru_cache(maxsize=64)
def _probe_failure(settings: tuple[tuple[str, Any], ...]) -> str | None:
    """What SCIP says when a probe solve with ``settings`` fails (None: it does not)."""
    kind, payload = call_with_deadline(_probe_solve, PROBE_WALL_S, settings)
    if kind == "raised" and isinstance(payload, SolverFailure):
        return f"SCIP accepts it but fails when it solves ({payload})"
    if kind == "ok" and payload:
        return f"SCIP accepts it but reports an error when it solves and goes on without it ({payload})"
    return None  # a probe that hangs proves nothing: the solve's row will say what happens


def probe_scip_settings(settings: dict[str, Any], source: str = "<settings>") -> None:
    """Refuse, before any work, settings SCIP accepts one by one but fails on when it solves (an
    NLP solver's linear solver that is not installed, ...): SCIP solves a tiny MINLP with them in
    a child process, and on a failure the setting that fails alone is named. Skipped where a
    child cannot be started (:func:`~minlp_track.exact.solvers.deadline.can_fork`)."""
    if not settings or not can_fork():
        return
    try:
        items = tuple(sorted(settings.items()))
        hash(items)
    except TypeError:
        return
    said = _probe_failure(items)
    if said is None:
        return
    for name, value in items:
        alone = _probe_failure(((name, value),))
        if alone is not None:
            raise ValueError(f"{source}: {name} = {value!r}: {alone}")
    raise ValueError(f"{source}: these settings together: {said}")
