"""The registry of methods: every way the toolkit plans or bounds one window, by name.

A *method* is anything that answers for one window with a
:class:`~minlp_track.exact.results.MethodResult` row: a planner (the heuristic, the aimed
planner), a certified bound (the information bound, the branch and bound), a global solver (SCIP,
MAiNGO, Gurobi), a local one (Ipopt, Bonmin, the polish). Each is described once, by a
:class:`MethodSpec` declared in its own module of this package beside the code that calls it
(:data:`BACKENDS` lists those modules), and every reader takes the methods from here: the gap
report (:func:`minlp_track.studies.gap.run_gap`), the export's certifiers
(:data:`minlp_track.studies.export.CERTIFIERS`), the closed loop's planners
(:func:`minlp_track.loop.planners.make_planner`), and the command line (``--method``,
``--planner``, ``minlp-track methods``).

The contract
------------
:meth:`MethodSpec.solve` is the one way to run a method::

    spec.solve(window, time_limit_s=60.0, start=plan, settings={...}, node_limit=None,
               gap_tol=1e-2, seed=0, progress=print) -> MethodResult

It never raises for a solver's failure (the failure is the row's ``error``, through
:func:`~minlp_track.exact.results.row_or_failure`), an interrupt is an ``interrupted`` row, a
window the method cannot take is a ``skipped`` row with the reason. It raises only for bad input
(a setting it refuses: :class:`ValueError`) and for a solver that is not installed
(:class:`~minlp_track.core.errors.SolverMissingError`, whose message is the install hint). What a
method does with each argument is stated by its :class:`Capability` flags: ``start`` is used by
the methods with :attr:`~Capability.WARM_START`, ``node_limit`` by those with
:attr:`~Capability.NODE_LIMIT`, ``time_limit_s`` by those with :attr:`~Capability.TIME_LIMIT`.

Availability and version
------------------------
:meth:`MethodSpec.availability` and :meth:`MethodSpec.version` import no solver: they look the
packages up (:func:`importlib.util.find_spec`, :func:`importlib.metadata.version`), so listing the
methods, or refusing a missing one before any work, costs milliseconds. The one exception is
Gurobi with a licence file (``GRB_LICENSE_FILE``): whether Gurobi accepts a licence only Gurobi
can say, so its check opens a Gurobi environment in a child process
(:func:`minlp_track.exact.solvers.gurobi.licence_problem`).

Loading
-------
:data:`BACKENDS` maps each built-in method's name to the module that declares it; a module is
imported when its method is first asked for, and the solver's own driver (Pyomo, CasADi, the
solver) only when the method runs. Code outside the package adds a method with :func:`register`.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from enum import Flag, StrEnum, auto
from functools import partial
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray

    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window


class Capability(Flag):
    """What a method does (a set of flags)."""

    FLIES_LOOP = auto()
    """It can fly the closed loop: :attr:`MethodSpec.planner` makes its planner (``--planner``)."""
    LOCAL_VALUE = auto()
    """Its plan's value is a local one: never a bound (the heuristics, Ipopt, Bonmin, the polish)."""
    CERTIFIED_BOUND = auto()
    """It reports a proved lower bound on the window's optimum (or proves that no plan is feasible)."""
    PLAN = auto()
    """It returns a plan, re-checked by the window's evaluator."""
    WARM_START = auto()
    """It starts from the ``start`` it is given and never returns a plan worse than it."""
    NEEDS_START = auto()
    """It runs only from a start plan (a report leaves it out when there is none)."""
    GIVES_START = auto()
    """In a report, its plan (when better) is the start of the methods after it."""
    NODE_LIMIT = auto()
    """It stops after ``node_limit`` nodes or boxes: a result that does not depend on the machine."""
    TIME_LIMIT = auto()
    """It stops at ``time_limit_s`` (a time limit per plan in the closed loop)."""


class AvailabilityState(StrEnum):
    """Whether a method can run here."""

    AVAILABLE = "available"
    LIMITED = "limited"
    """It runs, within a stated limit (Gurobi's size-limited pip licence)."""
    MISSING = "missing"
    """Something it needs is not installed; the reason is the install hint."""


@dataclass(frozen=True)
class Availability:
    """A method's :class:`AvailabilityState` and its reason (the limit; the install hint)."""

    state: AvailabilityState
    reason: str = ""

    @classmethod
    def available(cls) -> Availability:
        return cls(AvailabilityState.AVAILABLE)

    @classmethod
    def limited(cls, reason: str) -> Availability:
        return cls(AvailabilityState.LIMITED, reason)

    @classmethod
    def missing(cls, hint: str) -> Availability:
        return cls(AvailabilityState.MISSING, hint)

    @property
    def usable(self) -> bool:
        """It can run (available, or within its limit)."""
        return self.state is not AvailabilityState.MISSING

    def __str__(self) -> str:
        return f"{self.state}: {self.reason}" if self.reason else str(self.state)


@dataclass(frozen=True, kw_only=True)
class Request:
    """The arguments of one :meth:`MethodSpec.solve` call, as a method's entry point gets them."""

    time_limit_s: float
    start: NDArray[np.float64] | None = None
    settings: Mapping[str, Any] = field(default_factory=dict)
    node_limit: int | None = None
    gap_tol: float = 1e-2
    seed: int = 0
    progress: Callable[[str], None] | None = None

    def say(self, text: str) -> None:
        """A progress line (nothing without ``progress``)."""
        if self.progress is not None:
            self.progress(text)

    def heartbeat(self, who: str) -> Callable[[float], None] | None:
        """``beat(elapsed_s)`` for a solver's child process: ``"  SCIP: 20 s of 60 s"``."""
        if self.progress is None:
            return None
        say, limit = self.progress, self.time_limit_s

        def beat(t: float) -> None:
            say(f"  {who}: {t:.0f} s of {limit:g} s")

        return beat


@dataclass(frozen=True, kw_only=True)
class PlannerOptions:
    """What the closed loop gives a planner by name: the heuristic's ``starts`` and ``evaluations``
    (per plan), and the time limit per plan of a method with :attr:`Capability.TIME_LIMIT`."""

    starts: int = 8
    evaluations: int = 1200
    time_limit_s: float = 10.0


def _no_settings(name: str, settings: Mapping[str, Any]) -> None:
    if settings:
        raise ValueError(f"settings of {name!r}: {', '.join(map(repr, settings))}: it takes no settings")


@dataclass(frozen=True, kw_only=True)
class MethodSpec:
    """One method (module docstring).

    Attributes
    ----------
    name:
        Its name in the registry, ``--method`` and ``--planner`` (``"scip"``).
    label:
        Its row's name in reports where it does not answer itself (skipped, failed, interrupted):
        ``"SCIP (tightened MINLP)"``.
    short:
        Its name in sentences and progress lines (``"SCIP"``).
    capabilities:
        What it does (:class:`Capability`).
    run:
        The entry point: ``run(window, request) -> MethodResult``; it may raise (a solver's
        failure), :meth:`solve` makes that a row.
    summary:
        One line for ``minlp-track methods``.
    solver:
        The solver column of its skipped, failed and interrupted rows.
    requires:
        The top-level modules it imports (looked up, not imported: :meth:`availability`).
    distributions:
        The installed distributions whose versions are its version (:meth:`version`).
    install_hint:
        How to install what :attr:`requires` names.
    check_settings:
        Refuses settings it cannot take (:class:`ValueError` naming the key); None: it takes none.
    skip_reason:
        Why it does not take a window (None: it does); then :meth:`solve` returns a ``skipped`` row.
    probe:
        A check beyond the imports (Gurobi's version and licence); None: none.
    planner:
        ``planner(PlannerOptions) -> Planner``: its closed-loop planner (with
        :attr:`Capability.FLIES_LOOP`).
    time_cap_s:
        A report gives it at most this time (a local method needs no more), or None.
    library_model:
        On which model its certified bound is computed, as the instance library's metadata says
        (``minlp-track export``: a method with one is a certifier of the library).
    in_process:
        It runs in this process (its interrupted row says so), not in a solver's child process.
    announce:
        Its progress line when a report starts it (``str.format`` fields: ``time_limit_s``,
        ``gap_pct``); empty: none.
    """

    name: str
    label: str
    short: str
    capabilities: Capability
    run: Callable[[Window, Request], MethodResult]
    summary: str
    solver: str = "minlp-track"
    requires: tuple[str, ...] = ()
    distributions: tuple[str, ...] = ("minlp-track",)
    install_hint: str = ""
    check_settings: Callable[[Mapping[str, Any]], None] | None = None
    skip_reason: Callable[[Window], str | None] | None = None
    probe: Callable[[], Availability] | None = None
    planner: Callable[[PlannerOptions], Planner] | None = None
    time_cap_s: float | None = None
    library_model: str = ""
    in_process: bool = True
    announce: str = ""

    def __post_init__(self) -> None:
        if not self.name or not self.name.replace("-", "").replace("_", "").isalnum():
            raise ValueError(f"name = {self.name!r}: letters, digits, '-' and '_' only")
        if Capability.FLIES_LOOP in self.capabilities and self.planner is None:
            raise ValueError(f"{self.name}: a method that flies the loop needs its planner factory")

    def has(self, capability: Capability) -> bool:
        """Whether it has every flag of ``capability``."""
        return capability in self.capabilities

    def availability(self) -> Availability:
        """Whether it can run here (module docstring: no solver is imported)."""
        missing = [m for m in self.requires if not installed(m)]
        if missing:
            return Availability.missing(self.install_hint or f"install {', '.join(missing)}")
        return self.probe() if self.probe is not None else Availability.available()

    def version(self) -> str:
        """``"PySCIPOpt 6.3.0, Pyomo 6.11.0"``: the versions of its :attr:`distributions`."""
        return ", ".join(f"{d} {distribution_version(d) or '(not installed)'}" for d in self.distributions)

    def require(self) -> None:
        """Raise :class:`~minlp_track.core.errors.SolverMissingError` (the install hint) unless it
        can run here."""
        from ..core.errors import SolverMissingError

        found = self.availability()
        if not found.usable:
            raise SolverMissingError(f"{self.name} ({self.short}) is not available: {found.reason}")

    def checked_settings(self, settings: Mapping[str, Any] | None) -> dict[str, Any]:
        """``settings`` as a dict, refused (:class:`ValueError`) where the method cannot take them."""
        out = dict(settings or {})
        if self.check_settings is None:
            _no_settings(self.name, out)
        elif out:
            self.check_settings(out)
        return out

    def solve(self, window: Window, *, time_limit_s: float = 60.0, start: NDArray[np.float64] | None = None,
              settings: Mapping[str, Any] | None = None, node_limit: int | None = None, gap_tol: float = 1e-2,
              seed: int = 0, progress: Callable[[str], None] | None = None) -> MethodResult:
        """Its row for ``window`` (the contract of the module docstring)."""
        from ..exact.results import row_or_failure, skipped

        chosen = self.checked_settings(settings)
        if node_limit is not None and node_limit < 1:
            raise ValueError(f"node_limit = {node_limit!r}: must be at least 1")
        reason = self.skip_reason(window) if self.skip_reason is not None else None
        if reason is not None:
            return skipped(self.label, reason, self.solver)
        limit = time_limit_s if self.time_cap_s is None else min(self.time_cap_s, time_limit_s)
        takes_start = self.has(Capability.WARM_START) or self.has(Capability.NEEDS_START)
        if self.has(Capability.NEEDS_START) and start is None:
            return skipped(self.label, "it starts from a plan, and none was given", self.solver)
        request = Request(time_limit_s=limit, start=start if takes_start else None, settings=chosen,
                          node_limit=node_limit if self.has(Capability.NODE_LIMIT) else None,
                          gap_tol=gap_tol, seed=seed, progress=progress)
        said = self.announce.format(time_limit_s=limit, gap_pct=100 * gap_tol) if self.announce else ""
        return row_or_failure(self.label, self.solver, partial(self._announced, window, request, said),
                              settings_text(chosen), interrupt_row=True, in_process=self.in_process)

    def _announced(self, window: Window, request: Request, announcement: str) -> MethodResult:
        """The run, after its progress line: a signal that lands while the line is printed is the
        row's interrupt too (outside the protected call it escaped and the report was lost)."""
        if announcement:
            request.say(announcement)
        return self.run(window, request)


def settings_text(settings: Mapping[str, Any] | None, limit: int = 6) -> str:
    """``"settings: a = 1, b = 'x'"``: what a solver ran with, for a failed row (``""``: none)."""
    if not settings:
        return ""
    items = [f"{k} = {v!r}" for k, v in settings.items()]
    more = f", ... ({len(items) - limit} more)" if len(items) > limit else ""
    return "settings: " + ", ".join(items[:limit]) + more


def installed(module: str) -> bool:
    """Whether the top-level ``module`` can be imported (looked up, not imported)."""
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def distribution_version(name: str) -> str | None:
    """The installed version of distribution ``name`` (None: not installed)."""
    try:
        return importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        return None


#: The built-in methods, in the order reports list them, and the module that declares each (its
#: ``SPECS``). The order is the gap report's: the heuristic first (the report measures it), the
#: information bound, the polish (whose plan, when better, starts the exact methods), the aimed
#: planner polished, the branch and bound, the global solvers, the local solves.
BACKENDS: dict[str, str] = {
    "heuristic": "minlp_track.methods.heuristics",
    "aimed": "minlp_track.methods.heuristics",
    "information": "minlp_track.methods.bounds",
    "polish": "minlp_track.methods.polish",
    "aimed-polish": "minlp_track.methods.polish",
    "bnb": "minlp_track.methods.bounds",
    # "hull": the hull bound (minlp_track.exact.hull_bound) registers here, in its own module of
    # this package, once it is part of the branch and bound's reports.
    "scip": "minlp_track.methods.global_solvers",
    "maingo": "minlp_track.methods.global_solvers",
    "gurobi": "minlp_track.methods.global_solvers",
    "ipopt": "minlp_track.methods.casadi",
    "bonmin": "minlp_track.methods.casadi",
}

_loaded: dict[str, MethodSpec] = {}
_outside: dict[str, MethodSpec] = {}


def register(spec: MethodSpec) -> MethodSpec:
    """Add a method from outside the package (returns it). A name taken already is refused."""
    if not isinstance(spec, MethodSpec):
        raise TypeError(f"register: {spec!r} is not a MethodSpec")
    if spec.name in BACKENDS or spec.name in _outside:
        taken = get(spec.name)
        raise ValueError(f"method {spec.name!r} is registered already ({taken.label}); choose another name")
    _outside[spec.name] = spec
    return spec


def unregister(name: str) -> None:
    """Remove a method added with :func:`register` (the built-in ones stay)."""
    if name in BACKENDS:
        raise ValueError(f"method {name!r} is built in: it cannot be removed")
    _outside.pop(name, None)


def names() -> tuple[str, ...]:
    """Every method's name, built-in ones first, in report order (imports nothing)."""
    return (*BACKENDS, *_outside)


def get(name: str) -> MethodSpec:
    """The method called ``name`` (its module imported now); :class:`ValueError` naming the
    methods there are otherwise."""
    if name in _outside:
        return _outside[name]
    if name not in BACKENDS:
        raise ValueError(f"method {name!r}: no such method; the methods are {', '.join(names())}")
    if name not in _loaded:
        for spec in importlib.import_module(BACKENDS[name]).SPECS:
            _loaded[spec.name] = spec
    return _loaded[name]


def specs(capability: Capability | None = None) -> tuple[MethodSpec, ...]:
    """Every method (with every flag of ``capability``), in report order."""
    return tuple(s for s in map(get, names()) if capability is None or s.has(capability))


def resolve(chosen: Iterable[str], *, refuse_missing: bool = True) -> tuple[MethodSpec, ...]:
    """The methods named in ``chosen``, in report order, each once; an unknown name is refused
    (:class:`ValueError`) and, with ``refuse_missing``, one that cannot run here
    (:class:`~minlp_track.core.errors.SolverMissingError` with the install hint), naming it."""
    wanted = list(dict.fromkeys(chosen))
    for name in wanted:
        get(name)
    found = tuple(get(n) for n in names() if n in wanted)
    if refuse_missing:
        for spec in found:
            spec.require()
    return found
