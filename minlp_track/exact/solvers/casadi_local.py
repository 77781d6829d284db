"""Local solves through CasADi of the *same* model as SCIP's: Ipopt on the continuous relaxation,
Bonmin's B-BB on the MINLP. Both are local methods on this nonconvex problem: their values are
reported as values, never as bounds.

The model is the tightened Pyomo MINLP, written as AMPL ``.nl`` and imported with
``casadi.NlpBuilder`` (one source of truth for the transcription).
"""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ...core.status import TerminationCondition, termination_from
from ...problem.window import Window
from ..results import MethodResult, Recheck
from .deadline import in_solver_child, silenced
from .options import read_ipopt_options
from .pyomo_run import Answer, bounded_row, solve_on_model

if TYPE_CHECKING:
    from ..formulations.pyomo_literal import FormulationOptions

#: Ipopt's return status words (CasADi ``stats()["return_status"]``) → termination.
IPOPT_TERMINATION: Mapping[str, TerminationCondition] = {
    "Solve_Succeeded": TerminationCondition.CONVERGED,
    "Solved_To_Acceptable_Level": TerminationCondition.CONVERGED,
    "Maximum_CpuTime_Exceeded": TerminationCondition.TIME_LIMIT,
    "Maximum_WallTime_Exceeded": TerminationCondition.TIME_LIMIT,
    "Maximum_Iterations_Exceeded": TerminationCondition.ITERATION_LIMIT,
    "Infeasible_Problem_Detected": TerminationCondition.LOCALLY_INFEASIBLE,
    "User_Requested_Stop": TerminationCondition.INTERRUPTED,
    "Restoration_Failed": TerminationCondition.ERROR,
    "Error_In_Step_Computation": TerminationCondition.ERROR,
    "Invalid_Number_Detected": TerminationCondition.ERROR,
    "Internal_Error": TerminationCondition.ERROR,
}

#: Bonmin's status words (CasADi ``stats()["return_status"]``) → termination. Bonmin says
#: LIMIT_EXCEEDED for any of its limits; the driver sets only a time limit.
BONMIN_TERMINATION: Mapping[str, TerminationCondition] = {
    "SUCCESS": TerminationCondition.CONVERGED,
    "LIMIT_EXCEEDED": TerminationCondition.TIME_LIMIT,
    "INFEASIBLE": TerminationCondition.LOCALLY_INFEASIBLE,
    "USER_INTERRUPT": TerminationCondition.INTERRUPTED,
    "MINLP_ERROR": TerminationCondition.ERROR,
    "CONTINUOUS_UNBOUNDED": TerminationCondition.ERROR,
}

CASADI_METHODS = ("ipopt", "bonmin")
CASADI_LABELS = {"ipopt": "Ipopt (continuous relaxation, local)",
           "bonmin": "Bonmin B-BB (local on this nonconvex MINLP)"}

def _import_nl(model: Any) -> tuple[Any, list[str]]:
    """The Pyomo model as a CasADi ``NlpBuilder`` and its variables' names, in order.

    Labels (``.col``) come from a labelled write; CasADi's importer rejects its comments, so it
    reads a second, unlabelled write of the same model (same variable order).
    """
    import casadi as ca

    with tempfile.TemporaryDirectory() as tmp:
        model.write(f"{tmp}/m.nl", format="nl", io_options={"symbolic_solver_labels": True})
        names = (Path(tmp) / "m.col").read_text().split()
        model.write(f"{tmp}/plain.nl", format="nl", io_options={"symbolic_solver_labels": False})
        nl = ca.NlpBuilder()
        nl.import_nl(f"{tmp}/plain.nl", {"verbose": False})
    return nl, names


def _solve_quietly(solver: Any, inputs: dict[str, Any]) -> tuple[float, NDArray[np.float64], str]:
    """Run a CasADi solver with the process's stdout silenced: ``(f, x, return status)``."""
    with silenced(1):  # the COIN-OR solvers print from C++ whatever their log levels
        sol = solver(**inputs)
    return float(sol["f"]), np.asarray(sol["x"]).ravel(), str(solver.stats().get("return_status", "unknown"))


def _nlpsol(method: str, nl: Any, time_limit_s: float) -> Any:
    import casadi as ca

    prob = {"x": ca.vertcat(*nl.x), "f": nl.f, "g": ca.vertcat(*nl.g)}
    if method == "ipopt":
        ipopt_opts = {f"ipopt.{k}": v for k, v in read_ipopt_options().items()}
        return ca.nlpsol("relax", "ipopt", prob, {  # option_file_name "": no ./ipopt.opt
            **ipopt_opts, "ipopt.option_file_name": "", "print_time": 0, "ipopt.print_level": 0,
            "ipopt.sb": "yes",
            "ipopt.max_cpu_time": time_limit_s, "ipopt.max_wall_time": time_limit_s})
    return ca.nlpsol("minlp", "bonmin", prob, {
        "print_time": 0, "discrete": nl.discrete, "bonmin.time_limit": time_limit_s,
        "bonmin.honor_original_bounds": "yes", "bonmin.bb_log_level": 0,
        "bonmin.nlp_log_level": 0})


#: Option files Bonmin reads from the working directory whatever it is told (no option turns
#: them off): Bonmin's own, and Ipopt's for its sub-problems.
STRAY_OPTION_FILES = ("bonmin.opt", "ipopt.opt")


@contextlib.contextmanager
def away_from_option_files() -> Iterator[str]:
    """Run Bonmin where no stray option file is read: in the solver's child process
    (:func:`~minlp_track.exact.solvers.deadline.in_solver_child`) the block runs in an empty folder. In
    this process itself (where no child can be started) the working directory is everyone's and
    is left alone: a stray file found there is named — yields the note for the row, ``""`` when
    there is none."""
    if in_solver_child():
        with tempfile.TemporaryDirectory() as empty:
            back = os.getcwd()
            os.chdir(empty)
            try:
                yield ""
            finally:
                os.chdir(back)
        return
    found = [name for name in STRAY_OPTION_FILES if Path(name).is_file()]
    yield (f"; read {', '.join('./' + f for f in found)} from the working directory {os.getcwd()} "
           "(Bonmin reads it whatever the driver sets: its options apply)") if found else ""


def solve_casadi(window: Window, method: str = "ipopt", time_limit_s: float = 30.0,
                 warm_start: NDArray[np.float64] | None = None,
                 heartbeat: Callable[[float], None] | None = None) -> MethodResult:
    """A local solve of the window's tightened MINLP through CasADi (module docstring).

    ``method="ipopt"`` solves the continuous relaxation (binaries relaxed to [0, 1]) locally: its
    value is reported as what it is — a local value of a relaxation, *not* a bound — and its
    controls, which are valid controls, are re-evaluated as a plan. ``method="bonmin"`` runs
    Bonmin's B-BB on the MINLP: an incumbent at best, never a bound.

    The whole call (model build included) returns within
    :func:`~minlp_track.exact.solvers.deadline.hard_limit_s` of ``time_limit_s``: the solver gets what is
    left of the limit after the build, and a call that outlives the hard limit is killed and
    reported as a time limit without a plan. ``heartbeat(elapsed_s)`` is called every few
    seconds while it runs (progress).
    """
    if method not in CASADI_METHODS:
        raise ValueError(f"method = {method!r}: must be 'ipopt' or 'bonmin'")

    return bounded_row(_CasadiBackend(method), window, time_limit_s, warm_start, heartbeat,
                       here=_solve_casadi_here, who="it", solver=_solver_name(method), interface=_interface)


def _solver_name(method: str) -> str:
    return f"{'Ipopt' if method == 'ipopt' else 'Bonmin'} (bundled with CasADi)"


def _interface() -> str:
    import casadi as ca

    return f"CasADi {ca.CasadiMeta.version()}, model imported from AMPL .nl"


def _solve_casadi_here(backend: _CasadiBackend, window: Window, time_limit_s: float,
                       warm_start: NDArray[np.float64] | None) -> MethodResult:
    """:func:`solve_casadi` in this process (no hard limit)."""
    return solve_on_model(backend, window, time_limit_s, warm_start)


@dataclass(frozen=True)
class _CasadiBackend:
    """Ipopt or Bonmin as a :class:`~minlp_track.exact.solvers.pyomo_run.PyomoBackend`: the model
    written as ``.nl`` and read by CasADi; the solution's controls clipped into their bounds and
    re-checked, a value reported as what it is (module docstring)."""

    method: str

    @property
    def name(self) -> str:
        return CASADI_LABELS[self.method]

    @property
    def short(self) -> str:
        return _solver_name(self.method)

    def options(self, window: Window) -> FormulationOptions:
        from ..formulations.pyomo_literal import FormulationOptions

        return FormulationOptions(los=window.los_mode, tight=True)

    def prepare(self, model: Any, window: Window, warm: bool) -> None:
        return None

    def solve(self, model: Any, window: Window, warm: bool, started: float, time_limit_s: float) -> Answer:
        nl, names = _import_nl(model)
        solver_name, iface = self.short, _interface()
        stray = ""
        try:
            with away_from_option_files() as stray:
                solver = _nlpsol(self.method, nl, max(0.1, time_limit_s - (time.perf_counter() - started)))
                value, xs, word = _solve_quietly(solver, {"x0": nl.x_init, "lbx": nl.x_lb, "ubx": nl.x_ub,
                                                          "lbg": nl.g_lb, "ubg": nl.g_ub})
        except RuntimeError as exc:
            text = str(exc).strip()
            return Answer(termination=TerminationCondition.ERROR, solver=solver_name, interface=iface,
                          note=f"solver error: {text.splitlines()[-1] if text else repr(exc)}{stray}")
        relax = self.method == "ipopt"
        if relax:
            stray = ""  # Ipopt itself is told not to read ./ipopt.opt
        termination = termination_from(IPOPT_TERMINATION if relax else BONMIN_TERMINATION, word)
        by_name = dict(zip(names, xs, strict=False))
        if not all(f"{v}[{a},{k}]" in by_name for v in ("S", "delta") for a in model.U for k in model.K):
            return Answer(termination=termination, solver=solver_name, interface=iface,
                          note=f"{word}; solution has no controls{stray}")
        if not (math.isfinite(value) and abs(value) < 1e40):
            return Answer(termination=termination, solver=solver_name, interface=iface,
                          note=f"{word}: no solution found{stray}")
        local_value = value if relax and termination is TerminationCondition.CONVERGED else None

        def describe(check: Recheck) -> str:
            if not relax:
                message = f"{word}; Bonmin value {value:.6g}, re-evaluated"
            elif local_value is not None:
                message = (f"{word}; relaxation value {value:.6g} (a local value, not a bound); its controls "
                           "re-evaluated as a plan")
            else:
                message = (f"{word}; no relaxation value (the local solve did not converge); its controls "
                           "re-evaluated")
            if not check.feasible:
                message += f"; the plan violates {check.broken}"
            return message + stray

        return Answer(termination=termination, solver=solver_name, interface=iface, incumbent=value,
                      bound=local_value, certified=False, value_of=lambda var: float(by_name[var.name]),
                      describe=describe, clip=True)
