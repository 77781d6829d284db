"""Planners from outside the package: ``module:attribute`` names and the ``minlp_track.planners``
entry points, checked against the :class:`~minlp_track.planning.base.Planner` protocol.

Names
-----
Wherever a planner is accepted by name (:func:`minlp_track.loop.planners.make_planner`, the
``--planner`` and ``--compare`` options), a name that is not one of the registry's is

* ``module:attribute`` (``greedy:Greedy``, ``mypkg.planners:make``): the module is imported (the
  current folder is searched after :data:`sys.path`, so a file ``greedy.py`` there is found) and
  the attribute taken, dotted attributes allowed (``mypkg:Outer.Inner``);
* or the name of an entry point of the group :data:`ENTRY_POINT_GROUP`, whose value is such a
  ``module:attribute`` (a distribution declares it in its ``pyproject.toml``:
  ``[project.entry-points."minlp_track.planners"] greedy = "greedy:Greedy"``).

The object found is a class with no required arguments (it is instantiated), a factory (a
callable that is no planner: it is called with no arguments and must return one) or a planner
instance. The planner must have a ``name`` (a non-empty string) and a callable ``plan(window,
rng)``; this is checked when the planner is made, before any work. The heuristic's budget
(``--starts``, ``--evaluations``) is the built-in planners': an outside planner sets its own.

In the loop
-----------
The planner is wrapped in :class:`PluginPlanner`, which runs it and checks each answer: it must
be a :class:`~minlp_track.planning.base.PlanResult` whose controls have the window's shape
``(U, H, 2)`` and are finite. The controls are then re-checked by the window's evaluator
(:func:`~minlp_track.planning.base.result_from_evaluation`): the objective, the feasibility and
the violations recorded are the evaluator's, never the planner's own bookkeeping, and the plan's
time is measured around the call. With a time limit per plan (``plan_time_limit_s``, ``--plan-time-limit``),
a plan that took longer fails: the limit is checked when the plan returns (a Python function cannot
be stopped safely from outside: a planner that never returns is not stopped; give it a budget of
its own). A planner that raises, answers with a malformed plan or takes too long, raises
:class:`PlannerFailure` naming it, the step and the UAV: the experiment records the run as
failed with that reason and goes on, the census the run (the flown planner) or the window (a
compared one), as they record any other failure.

On a Dask cluster every worker imports the module again by its name: it must be importable there
(installed, or on the workers' ``PYTHONPATH``). A worker that cannot import it fails the task with
the import error, which the sweep records as the run's or window's reason.
"""

from __future__ import annotations

import functools
import importlib
import importlib.metadata
import os
import sys
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..planning.base import Planner, PlanResult, result_from_evaluation
from ..problem.window import Window

#: The entry-point group of outside planners.
ENTRY_POINT_GROUP = "minlp_track.planners"


class PlannerLoadError(ValueError):
    """A name gives no planner: ``planner = 'name': reason`` (:attr:`name`, :attr:`reason`)."""

    def __init__(self, name: str, reason: str) -> None:
        self.name, self.reason = name, reason
        super().__init__(f"planner = {name!r}: {reason}")


class PlannerFailure(RuntimeError):
    """An outside planner raised or answered with a malformed plan (the message says which)."""


@dataclass(frozen=True)
class PlannerSource:
    """Where an outside planner came from: its ``module:attribute``, its version ("" if it has
    none) and the entry point it was named by ("" if none)."""

    full_name: str
    version: str = ""
    entry_point: str = ""


def is_reference(name: str) -> bool:
    """Whether ``name`` is written ``module:attribute`` (dotted identifiers on both sides)."""
    module, sep, attr = name.partition(":")
    return bool(sep) and all(p.isidentifier() for part in (module, attr) for p in part.split("."))


def entry_points() -> dict[str, importlib.metadata.EntryPoint]:
    """The installed entry points of :data:`ENTRY_POINT_GROUP`, by name (nothing is imported)."""
    return {ep.name: ep for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)}


def is_outside_name(name: str) -> bool:
    """Whether ``name`` may name an outside planner: ``module:attribute``, or an entry point's
    name (looked up, not loaded)."""
    return is_reference(name) or name in entry_points()


def _import(module: str) -> Any:
    """``module`` imported; the current folder is searched after :data:`sys.path` (module docstring)."""
    here = os.getcwd()
    if here not in sys.path and "" not in sys.path:
        sys.path.append(here)
    return importlib.import_module(module)


def _version(module: Any) -> str:
    """The module's ``__version__``, else its top-level package's, else its distribution's ("")."""
    top = module.__name__.partition(".")[0]
    for m in (module, sys.modules.get(top)):
        v = getattr(m, "__version__", None)
        if isinstance(v, str) and v:
            return v
    return _distribution_version(top)


@functools.lru_cache(maxsize=64)
def _distribution_version(top: str) -> str:
    """The version of the distribution that installs the top-level module ``top`` ("": none).
    Cached: the look-up reads every installed distribution's file list (a fifth of a second), and
    the census makes a compared planner once per window."""
    for dist in importlib.metadata.packages_distributions().get(top, []):
        try:
            return importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            continue
    return ""


def missing_protocol(obj: Any) -> str | None:
    """What ``obj`` lacks of the :class:`~minlp_track.planning.base.Planner` protocol (None: nothing)."""
    lacks = []
    name = getattr(obj, "name", None)
    if not (isinstance(name, str) and name):
        lacks.append("a 'name' (a non-empty string)")
    if not callable(getattr(obj, "plan", None)):
        lacks.append("a method 'plan(window, rng)'")
    return " and ".join(lacks) if lacks else None


def load(name: str) -> tuple[Planner, PlannerSource]:
    """The planner called ``name`` (``module:attribute`` or an entry point's name) and where it came
    from; a :class:`PlannerLoadError` (a :class:`ValueError`, ``planner = 'name': ...``) saying what
    went wrong otherwise: the module does not import (the import error quoted), the attribute is
    missing, the object is no planner (what it lacks), its class or factory raises."""
    where = ""
    entry = ""
    if is_reference(name):
        reference = name
    else:
        found = entry_points().get(name)
        if found is None:
            raise PlannerLoadError(name, "no such planner")
        reference, entry = found.value.replace(" ", ""), name
        if not is_reference(reference):
            raise PlannerLoadError(name, f"the entry point's value {found.value!r} is not module:attribute")
        where = f"entry point {reference!r}: "
    module_name, _, attr = reference.partition(":")
    try:
        module = _import(module_name)
    except Exception as exc:  # any error of the module's own code: it does not import
        raise PlannerLoadError(name, f"{where}module {module_name!r} does not import: "
                                     f"{type(exc).__name__}: {exc}") from None
    obj: Any = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise PlannerLoadError(name, f"{where}module {module_name!r} has no attribute {attr!r}")
        obj = getattr(obj, part)
    if isinstance(obj, type) or (callable(obj) and missing_protocol(obj) is not None):
        kind = "class" if isinstance(obj, type) else "factory"
        try:
            made = obj()
        except Exception as exc:
            raise PlannerLoadError(name, f"{where}the {kind} raised {type(exc).__name__}: {exc} when "
                                         "called with no arguments") from None
    else:
        made, kind = obj, "object"
    lacks = missing_protocol(made)
    if lacks is not None:
        what = {"class": "its instance", "factory": "what the factory returned"}.get(kind, "the object")
        raise PlannerLoadError(name, f"{where}not a planner: {what} ({type(made).__name__}) lacks {lacks}")
    return made, PlannerSource(reference, _version(module), entry)


@dataclass(frozen=True, eq=False)
class PluginPlanner:
    """An outside planner, its answers checked and re-evaluated (module docstring)."""

    inner: Planner
    source: PlannerSource
    time_limit_s: float | None = None

    @property
    def name(self) -> str:
        return str(self.inner.name)

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        who = f"planner {self.source.full_name} at step {window.step}, UAV {window.uavs[0].name}"
        t0 = time.perf_counter()
        try:
            res = self.inner.plan(window, rng)
        except (KeyboardInterrupt, SystemExit):
            raise
        except Exception as exc:
            raise PlannerFailure(f"{who}: raised {type(exc).__name__}: {exc}") from exc
        wall_s = time.perf_counter() - t0
        if self.time_limit_s is not None and wall_s > self.time_limit_s:
            raise PlannerFailure(f"{who}: took {wall_s:.3g} s, the limit per plan is {self.time_limit_s:g} s")
        if not isinstance(res, PlanResult):
            raise PlannerFailure(f"{who}: returned {type(res).__name__}, not a PlanResult")
        try:
            controls = np.asarray(res.controls, dtype=float)
        except (TypeError, ValueError) as exc:
            raise PlannerFailure(f"{who}: its controls are not numbers: {exc}") from None
        shape = (window.n_uavs, window.horizon_steps, 2)
        if controls.shape != shape:
            raise PlannerFailure(f"{who}: controls of shape {controls.shape}, the window's is {shape} "
                                 "(UAVs, horizon steps, speed and heading change)")
        if not np.isfinite(controls).all():
            raise PlannerFailure(f"{who}: controls not finite ({int((~np.isfinite(controls)).sum())} "
                                 "NaN or infinite)")
        try:
            evaluations = int(res.evaluations)
        except (TypeError, ValueError, OverflowError):
            evaluations = 0
        return result_from_evaluation(self.name, window, controls, evaluations, wall_s, str(res.message))

    def __repr__(self) -> str:
        version = f" {self.source.version}" if self.source.version else ""
        return f"PluginPlanner({self.source.full_name}{version})"


def make_plugin(name: str, time_limit_s: float | None = None) -> PluginPlanner:
    """The outside planner called ``name``, wrapped (:func:`load`), with a time limit per plan
    (None: none)."""
    return PluginPlanner(*load(name), time_limit_s)


def describe(name: str) -> PlannerSource:
    """Where the outside planner ``name`` comes from (it is made once, as a check)."""
    return load(name)[1]
