"""SCIP on the window's MINLP (1)–(30), through Pyomo's persistent SCIP interface.

The dual bound reported is SCIP's global bound for the model; the model leaves out the window's
stricter additions (arcs, area, terminal loiter), so it is a valid lower bound for the window
too. The model's only approximation is the Taylor ``sinc`` (error below 2e-10).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ...core.errors import SolverMissingError
from ...core.status import TerminationCondition, termination_from
from ...problem.window import Window
from ..results import MethodResult
from .options import check_scip_settings, read_scip_settings
from .pyomo_run import Answer, global_row, solve_on_model

if TYPE_CHECKING:
    from ..formulations.pyomo_literal import FormulationOptions

#: SCIP's status words (``Model.getStatus()``) → termination.
SCIP_TERMINATION: Mapping[str, TerminationCondition] = {
    "optimal": TerminationCondition.OPTIMAL,
    "gaplimit": TerminationCondition.GAP_LIMIT,
    "timelimit": TerminationCondition.TIME_LIMIT,
    "nodelimit": TerminationCondition.NODE_LIMIT,
    "totalnodelimit": TerminationCondition.NODE_LIMIT,
    "stallnodelimit": TerminationCondition.NODE_LIMIT,
    "memlimit": TerminationCondition.MEMORY_LIMIT,
    "userinterrupt": TerminationCondition.INTERRUPTED,
    "terminate": TerminationCondition.INTERRUPTED,
    "infeasible": TerminationCondition.INFEASIBLE,
}


def _scip_solver() -> Any:
    """Pyomo's persistent SCIP interface (it exposes the PySCIPOpt model: status, node count)."""
    import pyomo.environ  # noqa: F401  (registers the solver plugins with the factory)
    from pyomo.contrib.solver.common.factory import SolverFactory

    return SolverFactory("scip_persistent")


def scip_versions(scip: Any) -> tuple[str, str]:
    """``("SCIP 10.0.1", "PySCIPOpt 6.3.0 via Pyomo 6.9.2")``: the solver's version and the
    interface's, named separately."""
    import pyomo

    try:
        import pyscipopt

        iface = f"PySCIPOpt {pyscipopt.__version__} via Pyomo {pyomo.__version__}"
    except ImportError:  # pragma: no cover - the driver needs it
        iface = f"Pyomo {pyomo.__version__}"
    try:
        major, minor, tech = scip.getMajorVersion(), scip.getMinorVersion(), scip.getTechVersion()
        solver = f"SCIP {major}.{minor}.{tech}"
    except AttributeError:
        solver = f"SCIP {scip.version()}" if hasattr(scip, "version") else "SCIP"
    return solver, iface


def _add_warm_start(solver: Any, model: Any) -> None:
    """Hand the model's current variable values to SCIP as a full solution (objective auxiliary
    included; fixed variables too, since unset means 0)."""
    import pyomo.environ as pyo

    solver.set_instance(model)
    scip = solver._solver_model
    sol = scip.createSol()
    for var in model.component_data_objects(pyo.Var):
        svar = solver._pyomo_var_to_solver_var_map.get(var)
        if svar is not None and var.value is not None:
            scip.setSolVal(sol, svar, float(var.value))
    if solver._obj_var is not None:
        active = next(model.component_data_objects(pyo.Objective, active=True))
        scip.setSolVal(sol, solver._obj_var, float(pyo.value(active)))
    scip.addSol(sol, free=True)


def solve_scip(window: Window, time_limit_s: float = 60.0, settings: dict[str, Any] | None = None,
               warm_start: NDArray[np.float64] | None = None, tight: bool = True,
               heartbeat: Callable[[float], None] | None = None,
               covariance: str = "inverse") -> MethodResult:
    """Solve the window's MINLP (1)–(30) globally with SCIP (through Pyomo).

    ``tight`` uses the tightened formulation (same optimum, see
    :func:`minlp_track.exact.formulations.pyomo_literal.tighten`), otherwise the literal one;
    ``covariance`` chooses the update's form (``FormulationOptions.covariance``).
    ``warm_start`` (controls ``(U, H, 2)``, e.g. the heuristic's plan) is completed to a full
    solution and handed to SCIP before it starts. ``settings`` are SCIP parameters (default:
    :func:`~minlp_track.exact.solvers.options.read_scip_settings`, i.e. the packaged ``scip.set``).

    SCIP's log is silenced: through Pyomo's output capture a long log can hang the process
    (see ``solvers/README.md``).

    ``time_limit_s`` covers the whole call: building the model and handing it to SCIP (which
    takes seconds for a few UAVs) count, SCIP gets what is left, and a call that outlives
    :func:`~minlp_track.exact.solvers.deadline.hard_limit_s` is killed (it runs in a child process) and
    reported as a time limit without a plan or bound. ``heartbeat(elapsed_s)`` is called every
    few seconds while it runs (progress).

    SCIP's "infeasible" is not taken on its word: it is checked against the warm start, a short
    heuristic run and the branch and bound (:func:`~minlp_track.exact.solvers.confirm.confirm_infeasible`,
    up to ``time_limit_s`` more), and is reported as certified only when proved.
    """
    if not _scip_solver().available():
        raise SolverMissingError("SCIP is not available: install it with `pip install pyscipopt`")
    if settings is not None:
        check_scip_settings(settings)
    return global_row(_ScipBackend(settings, tight, covariance), window, time_limit_s, warm_start, heartbeat,
                      here=_solve_scip_here, who="building the model and solving it", solver="SCIP")


def _solve_scip_here(backend: _ScipBackend, window: Window, time_limit_s: float,
                     warm_start: NDArray[np.float64] | None) -> MethodResult:
    """:func:`solve_scip` in this process (no hard limit)."""
    return solve_on_model(backend, window, time_limit_s, warm_start)


def _name(tight: bool, covariance: str = "inverse") -> str:
    form = "tightened MINLP" if tight else "literal MINLP"
    return f"SCIP ({form})" if covariance == "inverse" else f"SCIP ({form}, {covariance} update)"


@dataclass(frozen=True)
class _ScipBackend:
    """SCIP as a :class:`~minlp_track.exact.solvers.pyomo_run.PyomoBackend`: the model goes to
    Pyomo's persistent SCIP interface, a warm start as a full solution."""

    settings: dict[str, Any] | None
    tight: bool = True
    covariance: str = "inverse"
    short: str = "SCIP"

    @property
    def name(self) -> str:
        return _name(self.tight, self.covariance)

    def options(self, window: Window) -> FormulationOptions:
        from ..formulations.pyomo_literal import FormulationOptions

        return FormulationOptions(los=window.los_mode, tight=self.tight,
                                  covariance=self.covariance)  # type: ignore[arg-type]

    def prepare(self, model: Any, window: Window, warm: bool) -> None:
        return None

    def solve(self, model: Any, window: Window, warm: bool, started: float, time_limit_s: float) -> Answer:
        solver = _scip_solver()
        if warm:
            _add_warm_start(solver, model)
        else:
            solver.set_instance(model)  # the translation to SCIP counts against the limit too
        left = time_limit_s - (time.perf_counter() - started)
        if left <= 0:
            version, iface = scip_versions(solver._solver_model)
            return Answer(termination=TerminationCondition.TIME_LIMIT, nodes=0, solver=version,
                          interface=iface, note=f"building the model and handing it to SCIP took "
                               f"{time.perf_counter() - started:.1f} s of the {time_limit_s:g} s limit: SCIP "
                               "did not start")
        settings = read_scip_settings() if self.settings is None else self.settings
        res = solver.solve(model, time_limit=left, solver_options={**settings, "display/verblevel": 0},
                           raise_exception_on_nonoptimal_result=False, load_solutions=False)
        scip = getattr(solver, "_solver_model", None)
        word = scip.getStatus() if scip is not None else str(res.termination_condition)
        version, iface = scip_versions(scip) if scip is not None else ("SCIP", "")
        bound = res.objective_bound
        bound = None if bound is None or not math.isfinite(bound) else float(bound)
        value_of = None
        if res.incumbent_objective is not None:
            res.solution_loader.load_vars()
            value_of = _value
        return Answer(termination=termination_from(SCIP_TERMINATION, word),
                      status_note=f"SCIP status {word!r}", incumbent=res.incumbent_objective, bound=bound,
                      certified=bound is not None, nodes=int(scip.getNNodes()) if scip is not None else None,
                      solver=version, interface=iface, value_of=value_of)


def _value(var: Any) -> float:
    return float(var.value)
