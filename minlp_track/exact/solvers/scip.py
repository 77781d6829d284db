"""SCIP on the window's MINLP (1)–(30), through Pyomo's persistent SCIP interface.

The dual bound reported is SCIP's global bound for the model; the model leaves out the window's
stricter additions (arcs, area, terminal loiter), so it is a valid lower bound for the window
too. The model's only approximation is the Taylor ``sinc`` (error below 2e-10).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...core.errors import SolverMissingError
from ...core.status import SolutionStatus, TerminationCondition, termination_from
from ...problem.window import Window
from ..results import MethodResult, collocated_row, recheck
from .confirm import confirm_infeasible
from .deadline import run_bounded
from .options import check_scip_settings, read_scip_settings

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

    def killed(wall_s: float, hard_s: float) -> MethodResult:
        return MethodResult(_name(tight, covariance), TerminationCondition.TIME_LIMIT, SolutionStatus.NONE,
                            None, None, False, wall_s, None, "SCIP",
                            f"killed after {hard_s:.1f} s: building the model and solving it did not "
                            f"stop at the time limit of {time_limit_s:g} s")

    row = run_bounded(_solve_scip_here, time_limit_s, killed, window, time_limit_s, settings, warm_start,
                      tight, covariance, heartbeat=heartbeat)
    return confirm_infeasible(window, collocated_row(window, row), warm_start, time_limit_s)


def _name(tight: bool, covariance: str = "inverse") -> str:
    form = "tightened MINLP" if tight else "literal MINLP"
    return f"SCIP ({form})" if covariance == "inverse" else f"SCIP ({form}, {covariance} update)"


def _solve_scip_here(window: Window, time_limit_s: float, settings: dict[str, Any] | None,
                     warm_start: NDArray[np.float64] | None, tight: bool,
                     covariance: str = "inverse") -> MethodResult:
    """:func:`solve_scip` in this process (no hard limit)."""
    from ..formulations.pyomo_literal import FormulationOptions, assign_solution, build_model

    solver = _scip_solver()
    t0 = time.perf_counter()
    opt = FormulationOptions(los=window.los_mode, tight=tight,
                             covariance=covariance)  # type: ignore[arg-type]
    model = build_model(window, opt)
    name = _name(tight, covariance)
    if warm_start is not None:
        assign_solution(model, window, np.asarray(warm_start, dtype=float), opt)
        _add_warm_start(solver, model)
    else:
        solver.set_instance(model)  # the translation to SCIP counts against the limit too
    left = time_limit_s - (time.perf_counter() - t0)
    if left <= 0:
        version, iface = scip_versions(solver._solver_model)
        return MethodResult(name, TerminationCondition.TIME_LIMIT, SolutionStatus.NONE, None, None, False,
                            time.perf_counter() - t0, 0, version,
                            f"building the model and handing it to SCIP took "
                            f"{time.perf_counter() - t0:.1f} s of the {time_limit_s:g} s limit: SCIP did "
                            "not start", None, iface)
    res = solver.solve(model, time_limit=left,
                       solver_options={**(read_scip_settings() if settings is None else settings),
                                       "display/verblevel": 0},
                       raise_exception_on_nonoptimal_result=False, load_solutions=False)
    wall = time.perf_counter() - t0
    scip = getattr(solver, "_solver_model", None)
    word = scip.getStatus() if scip is not None else str(res.termination_condition)
    nodes = int(scip.getNNodes()) if scip is not None else None
    version, iface = scip_versions(scip) if scip is not None else ("SCIP", "")
    termination = termination_from(SCIP_TERMINATION, word)
    status_note = f"SCIP status {word!r}"
    bound = res.objective_bound
    bound = None if bound is None or not math.isfinite(bound) else float(bound)

    def row(solution: SolutionStatus, objective: float | None, bound: float | None, certified: bool,
            message: str, controls: NDArray[np.float64] | None = None) -> MethodResult:
        return MethodResult(name, termination, solution, objective, bound, certified, wall, nodes,
                            version, f"{status_note}; {message}", controls, iface)

    if termination is TerminationCondition.INFEASIBLE:
        return row(SolutionStatus.NONE, None, math.inf, True, "no plan satisfies (2)-(30)")
    if res.incumbent_objective is None:
        return row(SolutionStatus.NONE, None, bound, bound is not None, "no solution found")
    res.solution_loader.load_vars()
    controls = np.array([[[model.S[a, k].value, model.delta[a, k].value] for k in model.K] for a in model.U])
    check = recheck(window, controls)
    message = check.incumbent_note("SCIP", res.incumbent_objective)
    return row(check.solution(termination is TerminationCondition.OPTIMAL), check.objective, bound,
               bound is not None, message, controls)
