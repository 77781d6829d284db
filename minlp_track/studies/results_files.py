"""The layout of the toolkit's NetCDF files (experiment results, census), checked when one is opened.

An experiment's or a census's file names its spec and its scenario in attributes; the dataset the
writer starts from for that spec and scenario (its ``_empty_dataset``) is the layout the file
must have: every variable, with its dimensions, shape and kind of data, and every coordinate's
values. A file that carries the attributes but not the layout (a variable dropped, a dimension
cut by ``isel``, an int turned float, a coordinate relabelled) is refused in one line naming the
file and the first difference, before a resume or a plot indexes into it.

The spec's sizes are checked against the file's dimensions first (:func:`size_problem`), so that
an edited spec attribute (``"runs": 1000000000``) cannot make the check build a huge dataset.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

if TYPE_CHECKING:
    from ..world.entities import Scenario

__all__ = ["LayoutError", "check_layout", "file_scenario_and_spec", "layout_problem", "load_toolkit_file",
           "size_problem"]

T = TypeVar("T")


class LayoutError(ValueError):
    """A toolkit NetCDF file whose variables are not those its writer produces (names the file)."""


#: Kinds of data that a NetCDF 3 round trip keeps: strings come back as objects (or bytes or
#: unicode arrays), integers may narrow (int64 coordinates come back int32).
_KINDS = {"O": "OSU", "U": "OSU", "S": "OSU", "i": "iu", "u": "iu", "f": "f", "b": "bi"}


def load_toolkit_file(path: Path, attrs: tuple[str, ...], kind: str, command: str) -> Any:
    """The NetCDF file at ``path``, loaded, if it carries the attributes ``attrs`` of the files of
    ``minlp-track COMMAND`` (``kind``: "an experiment results file", "a census file", ...); a
    ValueError naming the file otherwise: not NetCDF 3, or NetCDF without those attributes."""
    import xarray as xr

    try:
        with xr.open_dataset(path, engine="scipy") as src:
            ds = src.load()
    except Exception as exc:  # xarray/scipy raise many kinds for a file that is not NetCDF 3
        first = str(exc).splitlines()[0] if str(exc) else ""
        raise ValueError(f"{path}: not {kind} (NetCDF written by minlp-track {command}): "
                         f"{type(exc).__name__}: {first}") from None
    missing = [a for a in attrs if a not in ds.attrs]
    if missing:
        raise ValueError(f"{path}: a NetCDF file, but not one of minlp-track {command} (no "
                         f"{', '.join(missing)} attribute)")
    return ds


def size_problem(ds: Any, sizes: Mapping[str, int]) -> str | None:
    """The first dimension whose length in ``ds`` is not ``sizes`` (the spec's), in words, or None."""
    for dim, n in sizes.items():
        got = ds.sizes.get(dim)
        if got is None:
            return f"it has no dimension {dim!r}"
        if got != n:
            return f"its dimension {dim!r} has length {got}, the file's spec says {n}"
    return None


def layout_problem(ds: Any, expected: Any) -> str | None:
    """The first way in which ``ds`` differs from the writer's dataset ``expected``, in words, or
    None: a missing variable, other dimensions, another shape, another kind of data, another
    coordinate value, or a ``done`` flag that is not 0 or 1. Extra variables are allowed."""
    for name, var in expected.variables.items():
        if name not in ds.variables:
            return f"it has no variable {name!r}"
        got = ds.variables[name]
        if tuple(got.dims) != tuple(var.dims):
            return f"variable {name!r} has dimensions {tuple(got.dims)}, not {tuple(var.dims)}"
        if got.shape != var.shape:
            return f"variable {name!r} has shape {got.shape}, not {var.shape}"
        if got.dtype.kind not in _KINDS.get(var.dtype.kind, var.dtype.kind):
            return f"variable {name!r} holds {got.dtype}, not {var.dtype}"
    for name in expected.coords:
        want, have = expected[name].values.tolist(), ds[name].values.tolist()
        if want != have:
            return f"coordinate {name!r} is {_short(have)}, the file's spec says {_short(want)}"
    if "done" in expected:
        flags = np.asarray(ds["done"].values)
        if not np.isin(flags, (0, 1)).all():
            odd = sorted(set(flags.ravel().tolist()) - {0, 1})[:3]
            return f"variable 'done' holds {odd}, not only 0 and 1"
    return None


def check_layout(ds: Any, path: str | Path, what: str, sizes: Callable[[], Mapping[str, int]],
                 expected: Callable[[], Any]) -> None:
    """Raise :class:`LayoutError` naming ``path`` unless ``ds`` has the layout of its writer:
    ``sizes()`` the spec's dimension lengths (checked first), ``expected()`` the writer's dataset
    for the file's spec and scenario. ``what`` names the kind of file ("a census file")."""
    problem = size_problem(ds, sizes()) or layout_problem(ds, expected())
    if problem is not None:
        raise LayoutError(f"{path}: {what} whose layout is not the one its spec and scenario give: "
                          f"{problem} (a damaged or edited file: it can be neither resumed nor plotted)")


def file_scenario_and_spec(ds: Any, path: str | Path, what: str, spec_attr: str,
                           parse_spec: Callable[[str], T]) -> tuple[Scenario, T]:
    """The scenario (attribute ``scenario_toml``) and the spec (attribute ``spec_attr``, read by
    ``parse_spec``) that a file names; a ValueError naming the file and the attribute if either is
    not one. ``what`` names the kind of file ("a census file")."""
    import tomllib

    from ..world.scenario import scenario_from_dict

    try:
        spec = parse_spec(ds.attrs[spec_attr])
    except (ValueError, TypeError, KeyError, AttributeError) as exc:
        raise ValueError(f"{path}: {what} whose {spec_attr} attribute is not a spec "
                         f"({type(exc).__name__}: {exc})") from None
    try:
        scenario = scenario_from_dict(tomllib.loads(ds.attrs["scenario_toml"]), f"{path} (scenario_toml)")
    except (ValueError, TypeError, AttributeError) as exc:  # TOMLDecodeError, ScenarioError: ValueErrors
        raise ValueError(f"{path}: {what} whose scenario_toml attribute is not a scenario "
                         f"({type(exc).__name__}: {exc})") from None
    return scenario, spec


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
