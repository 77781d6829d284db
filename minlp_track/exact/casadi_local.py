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
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..window import Window
from .options import read_ipopt_options
from .results import (
    BONMIN_TERMINATION,
    IPOPT_TERMINATION,
    MethodResult,
    SolutionStatus,
    TerminationCondition,
    recheck,
    termination_from,
)

CASADI_METHODS = ("ipopt", "bonmin")


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Send the process's standard output (file descriptor 1) to /dev/null for a while."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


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


def _nlpsol(method: str, nl: Any, time_limit_s: float) -> tuple[Any, str]:
    import casadi as ca

    prob = {"x": ca.vertcat(*nl.x), "f": nl.f, "g": ca.vertcat(*nl.g)}
    if method == "ipopt":
        ipopt_opts = {f"ipopt.{k}": v for k, v in read_ipopt_options().items()}
        return ca.nlpsol("relax", "ipopt", prob, {
            **ipopt_opts, "print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes",
            "ipopt.max_cpu_time": time_limit_s}), "Ipopt (continuous relaxation, local)"
    return ca.nlpsol("minlp", "bonmin", prob, {
        "print_time": 0, "discrete": nl.discrete, "bonmin.time_limit": time_limit_s,
        "bonmin.honor_original_bounds": "yes", "bonmin.bb_log_level": 0,
        "bonmin.nlp_log_level": 0}), "Bonmin B-BB (local on this nonconvex MINLP)"


def solve_casadi(window: Window, method: str = "ipopt", time_limit_s: float = 30.0,
                 warm_start: NDArray[np.float64] | None = None) -> MethodResult:
    """A local solve of the window's tightened MINLP through CasADi (module docstring).

    ``method="ipopt"`` solves the continuous relaxation (binaries relaxed to [0, 1]) locally: its
    value is reported as what it is — a local value of a relaxation, *not* a bound — and its
    controls, which are valid controls, are re-evaluated as a plan. ``method="bonmin"`` runs
    Bonmin's B-BB on the MINLP: an incumbent at best, never a bound.
    """
    import casadi as ca

    from .formulations.pyomo_literal import FormulationOptions, assign_solution, build_model

    if method not in CASADI_METHODS:
        raise ValueError(f"method = {method!r}: must be 'ipopt' or 'bonmin'")
    t0 = time.perf_counter()
    opt = FormulationOptions(los=window.los_mode, tight=True)
    model = build_model(window, opt)
    if warm_start is not None:
        assign_solution(model, window, np.asarray(warm_start, dtype=float), opt)
    nl, names = _import_nl(model)
    solver, label = _nlpsol(method, nl, time_limit_s)
    version = f"{'Ipopt' if method == 'ipopt' else 'Bonmin'} (bundled with CasADi)"
    iface = f"CasADi {ca.CasadiMeta.version()}, model imported from AMPL .nl"

    def row(termination: TerminationCondition, solution: SolutionStatus, message: str,
            objective: float | None = None, value: float | None = None,
            controls: NDArray[np.float64] | None = None) -> MethodResult:
        return MethodResult(label, termination, solution, objective, value, False,
                            time.perf_counter() - t0, None, version, message, controls, iface)

    try:
        with _quiet_stdout():  # the COIN-OR solvers print from C++ whatever their log levels
            sol = solver(x0=nl.x_init, lbx=nl.x_lb, ubx=nl.x_ub, lbg=nl.g_lb, ubg=nl.g_ub)
    except RuntimeError as exc:
        return row(TerminationCondition.ERROR, SolutionStatus.NONE,
                   f"solver error: {str(exc).strip().splitlines()[-1]}")
    word = str(solver.stats().get("return_status", "unknown"))
    termination = termination_from(IPOPT_TERMINATION if method == "ipopt" else BONMIN_TERMINATION, word)
    value = float(sol["f"])
    by_name = dict(zip(names, np.asarray(sol["x"]).ravel(), strict=False))
    try:
        controls = np.array([[[by_name[f"S[{a},{k}]"], by_name[f"delta[{a},{k}]"]] for k in model.K]
                             for a in model.U])
    except KeyError:
        return row(termination, SolutionStatus.NONE, f"{word}; solution has no controls")
    if not (math.isfinite(value) and abs(value) < 1e40):
        return row(termination, SolutionStatus.NONE, f"{word}: no solution found")
    lo, hi = window.control_bounds()
    controls = np.clip(controls, lo, hi)
    check = recheck(window, controls)
    relax = method == "ipopt"
    local_value = value if relax and termination is TerminationCondition.CONVERGED else None
    if not relax:
        message = f"{word}; Bonmin value {value:.6g}, re-evaluated"
    elif local_value is not None:
        message = (f"{word}; relaxation value {value:.6g} (a local value, not a bound); its controls "
                   "re-evaluated as a plan")
    else:
        message = f"{word}; no relaxation value (the local solve did not converge); its controls re-evaluated"
    if not check.feasible:
        message += f"; the plan violates {check.broken}"
    return row(termination, check.solution(), message, check.objective, local_value, controls)
