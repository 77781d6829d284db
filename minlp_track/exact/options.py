"""Solver option files in each solver's native format (``solvers/README.md`` explains them).

The packaged defaults live in ``minlp_track/data/`` so that they exist after a plain
``pip install .``; a user tunes a solver by pointing a driver to a copy.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

from .deadline import silenced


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
