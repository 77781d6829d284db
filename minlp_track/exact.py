"""Exact methods for one window, and the one result record every method reports in.

Status reporting keeps *why it stopped* (``termination``: optimal, gap limit, time limit,
infeasible, error, or, for the heuristic, budget) apart from *what came back* (``solution``:
none, feasible, locally optimal, globally optimal). Every solution is re-evaluated by the window's
evaluator before it is reported; a solution that fails the evaluator's check says so.
"""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .objective import evaluate
from .planning import PlanResult
from .window import Window


class SolverMissingError(RuntimeError):
    """A solver is not installed; the message says how to install it."""


@dataclass(frozen=True, eq=False)
class MethodResult:
    """One method's answer for one window (a row of ``minlp-track gap``).

    ``objective`` is the evaluator's value of the returned plan (None: no plan); ``bound`` a lower
    bound on the window's optimum, ``bound_certified`` true only for a proved bound (SCIP's global
    dual bound, or a relaxation proved valid).
    """

    name: str
    termination: str
    solution: str
    objective: float | None
    bound: float | None
    bound_certified: bool
    wall_s: float
    nodes: int | None = None
    solver: str = ""
    message: str = ""
    controls: NDArray[np.float64] | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "status": self.termination, "solution": self.solution,
                "objective": self.objective, "bound": self.bound,
                "bound_certified": self.bound_certified, "wall_s": self.wall_s, "nodes": self.nodes,
                "solver": self.solver, "message": self.message}


def relative_gap(incumbent: float | None, bound: float | None) -> float | None:
    """The one gap formula: (incumbent − bound) / |incumbent| (None when either is missing)."""
    if incumbent is None or bound is None:
        return None
    if incumbent == 0.0:
        return 0.0 if bound >= 0.0 else math.inf
    return (incumbent - bound) / abs(incumbent)


def from_plan(result: PlanResult, name: str = "heuristic (multi-start Nelder-Mead)") -> MethodResult:
    """The heuristic's result as a row: a plan, no bound; an infeasible one names what it breaks."""
    message = f"{result.evaluations} evaluations"
    if not result.feasible:
        broken = ", ".join(f"{k} by {v:.3g}" for k, v in result.violations.items() if v > 1e-6)
        message += f"; no feasible plan found, the least violating one breaks {broken}"
    return MethodResult(name, "evaluation budget", result.status if result.feasible else "infeasible",
                        result.objective, None, False, result.wall_s, None, "minlp-track", message,
                        result.controls)


def _recheck(window: Window, controls: NDArray[np.float64]) -> tuple[float, bool, str]:
    ev = evaluate(window, controls)
    broken = [k for k, v in ev.violations.items() if v[0] > 1e-6]
    return float(ev.objective[0]), bool(ev.feasible[0]), ", ".join(broken)


def _option_file(path: str | Path | None, packaged: str) -> list[tuple[str, int, str]]:
    """``(source, line number, text)`` of the non-comment lines of an option file (the packaged
    ``minlp_track/data/<packaged>`` when ``path`` is None)."""
    from importlib import resources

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


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Send the process's standard output (file descriptor 1) to /dev/null for a while."""
    import os
    import sys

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


def _scip_solver() -> Any:
    """Pyomo's persistent SCIP interface (it exposes the PySCIPOpt model: status, node count)."""
    from pyomo.contrib.solver.common.factory import SolverFactory

    return SolverFactory("scip_persistent")


def solve_scip(window: Window, time_limit_s: float = 60.0, settings: dict[str, Any] | None = None,
               warm_start: NDArray[np.float64] | None = None, tight: bool = True) -> MethodResult:
    """Solve the window's MINLP (1)–(30) globally with SCIP (through Pyomo).

    ``tight`` uses the tightened formulation (same optimum, see
    :func:`minlp_track.formulations.pyomo_literal.tighten`), otherwise the literal one.
    ``warm_start`` (controls ``(U, H, 2)``, e.g. the heuristic's plan) is completed to a full
    solution and handed to SCIP before it starts. ``settings`` are SCIP parameters (default:
    :func:`read_scip_settings`, i.e. the packaged ``scip.set``).

    SCIP's log is silenced: through Pyomo's output capture a long log can hang the process
    (see ``solvers/README.md``). The dual bound is SCIP's global bound for the model, which
    leaves out the window's stricter additions (arcs, area, terminal loiter), so it is a valid
    lower bound for the window too; the model's only approximation is the Taylor ``sinc``
    (error below 2e-10).
    """
    import pyomo.environ as pyo

    from .formulations.pyomo_literal import FormulationOptions, assign_solution, build_model

    solver = _scip_solver()
    if not solver.available():
        raise SolverMissingError("SCIP is not available: install it with `pip install pyscipopt`")
    t0 = time.perf_counter()
    opt = FormulationOptions(los=window.los_mode, tight=tight)
    model = build_model(window, opt)
    name = "SCIP (tightened MINLP)" if tight else "SCIP (literal MINLP)"
    if warm_start is not None:  # a full solution, objective auxiliary included
        assign_solution(model, window, np.asarray(warm_start, dtype=float), opt)
        solver.set_instance(model)
        scip = solver._solver_model
        sol = scip.createSol()
        for var in model.component_data_objects(pyo.Var):
            svar = solver._pyomo_var_to_solver_var_map.get(var)
            if svar is not None and var.value is not None:  # fixed ones too: unset means 0
                scip.setSolVal(sol, svar, float(var.value))
        if solver._obj_var is not None:
            active = next(model.component_data_objects(pyo.Objective, active=True))
            scip.setSolVal(sol, solver._obj_var, float(pyo.value(active)))
        scip.addSol(sol, free=True)
    build_s = time.perf_counter() - t0
    res = solver.solve(model, time_limit=max(1.0, time_limit_s - build_s),
                       solver_options={**(read_scip_settings() if settings is None else settings),
                                       "display/verblevel": 0},
                       raise_exception_on_nonoptimal_result=False, load_solutions=False)
    wall = time.perf_counter() - t0
    scip = getattr(solver, "_solver_model", None)
    status = scip.getStatus() if scip is not None else str(res.termination_condition)
    nodes = int(scip.getNNodes()) if scip is not None else None
    version = f"SCIP {'.'.join(map(str, res.solver_version))}" if res.solver_version else "SCIP"
    termination = {"optimal": "optimal", "gaplimit": "gap limit", "timelimit": "time limit",
                   "infeasible": "infeasible", "userinterrupt": "interrupted",
                   "nodelimit": "node limit", "memlimit": "memory limit"}.get(status, f"error ({status})")
    bound = res.objective_bound
    bound = None if bound is None or not math.isfinite(bound) else float(bound)
    if termination == "infeasible":
        return MethodResult(name, termination, "none", None, math.inf, True, wall, nodes,
                            version, "no plan satisfies (2)-(30)")
    if res.incumbent_objective is None:
        return MethodResult(name, termination, "none", None, bound, bound is not None,
                            wall, nodes, version, "no solution found")
    res.solution_loader.load_vars()
    controls = np.array([[[model.S[a, k].value, model.delta[a, k].value] for k in model.K] for a in model.U])
    objective, feasible, broken = _recheck(window, controls)
    solution = "globally optimal" if termination == "optimal" else "feasible"
    message = f"SCIP incumbent {res.incumbent_objective:.6g}; re-evaluated {objective:.6g}"
    if not feasible:
        solution = "fails the window's check"
        message += f"; violates {broken}"
    return MethodResult(name, termination, solution, objective, bound, bound is not None,
                        wall, nodes, version, message, controls)


def solve_casadi(window: Window, method: str = "ipopt", time_limit_s: float = 30.0,
                 warm_start: NDArray[np.float64] | None = None) -> MethodResult:
    """Local solves through CasADi of the *same* model: the tightened Pyomo MINLP, written as AMPL
    ``.nl`` and imported with ``casadi.NlpBuilder`` (one source of truth for the transcription).

    ``method="ipopt"`` solves the continuous relaxation (binaries relaxed to [0, 1]) locally: its
    value is reported as what it is — a local value of a relaxation, *not* a bound — and its
    controls, which are valid controls, are re-evaluated as a plan. ``method="bonmin"`` runs
    Bonmin's B-BB on the MINLP; on this nonconvex problem it is a local method too: an incumbent
    at best, never a bound.
    """
    import tempfile

    import casadi as ca

    from .formulations.pyomo_literal import FormulationOptions, assign_solution, build_model

    if method not in ("ipopt", "bonmin"):
        raise ValueError(f"method = {method!r}: must be 'ipopt' or 'bonmin'")
    t0 = time.perf_counter()
    opt = FormulationOptions(los=window.los_mode, tight=True)
    model = build_model(window, opt)
    if warm_start is not None:
        assign_solution(model, window, np.asarray(warm_start, dtype=float), opt)
    with tempfile.TemporaryDirectory() as tmp:
        # labels (.col) come from a labelled write; CasADi's importer rejects its comments, so it
        # reads a second, unlabelled write of the same model (same variable order)
        model.write(f"{tmp}/m.nl", format="nl", io_options={"symbolic_solver_labels": True})
        names = (Path(tmp) / "m.col").read_text().split()
        model.write(f"{tmp}/plain.nl", format="nl", io_options={"symbolic_solver_labels": False})
        nl = ca.NlpBuilder()
        nl.import_nl(f"{tmp}/plain.nl", {"verbose": False})
    x = ca.vertcat(*nl.x)
    prob = {"x": x, "f": nl.f, "g": ca.vertcat(*nl.g)}
    if method == "ipopt":
        ipopt_opts = {f"ipopt.{k}": v for k, v in read_ipopt_options().items()}
        solver = ca.nlpsol("relax", "ipopt", prob, {
            **ipopt_opts, "print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes",
            "ipopt.max_cpu_time": time_limit_s})
        label = "Ipopt (continuous relaxation, local)"
    else:
        solver = ca.nlpsol("minlp", "bonmin", prob, {
            "print_time": 0, "discrete": nl.discrete, "bonmin.time_limit": time_limit_s,
            "bonmin.honor_original_bounds": "yes", "bonmin.bb_log_level": 0, "bonmin.nlp_log_level": 0})
        label = "Bonmin B-BB (local on this nonconvex MINLP)"
    try:
        with _quiet_stdout():  # the COIN-OR solvers print from C++ whatever their log levels
            sol = solver(x0=nl.x_init, lbx=nl.x_lb, ubx=nl.x_ub, lbg=nl.g_lb, ubg=nl.g_ub)
    except RuntimeError as exc:
        return MethodResult(label, "error", "none", None, None, False, time.perf_counter() - t0, None,
                            f"CasADi {ca.CasadiMeta.version()} / {method}",
                            f"solver error: {str(exc).strip().splitlines()[-1]}")
    stats = solver.stats()
    wall = time.perf_counter() - t0
    status = str(stats.get("return_status", "unknown"))
    value = float(sol["f"])
    xs = np.asarray(sol["x"]).ravel()
    by_name = dict(zip(names, xs, strict=False))
    version = f"CasADi {ca.CasadiMeta.version()} / {method}"
    termination = {"Solve_Succeeded": "locally optimal", "SUCCESS": "locally optimal",
                   "Maximum_CpuTime_Exceeded": "time limit", "LIMIT_EXCEEDED": "time limit",
                   "Maximum_Iterations_Exceeded": "iteration limit",
                   "Infeasible_Problem_Detected": "infeasible (locally)",
                   "INFEASIBLE": "infeasible (locally)"}.get(status, f"stopped ({status})")
    try:
        controls = np.array([[[by_name[f"S[{a},{k}]"], by_name[f"delta[{a},{k}]"]] for k in model.K]
                             for a in model.U])
    except KeyError:
        return MethodResult(label, termination, "none", None, None, False, wall, None, version,
                            f"{status}; solution has no controls")
    lo, hi = window.control_bounds()
    controls = np.clip(controls, lo, hi)
    found = math.isfinite(value) and abs(value) < 1e40
    if not found:
        return MethodResult(label, termination, "none", None, None, False, wall, None, version,
                            f"{status}: no solution found")
    objective, feasible, broken = _recheck(window, controls)
    relax = method == "ipopt"
    message = (f"{status}; relaxation value {value:.6g} (a local value, not a bound); its controls "
               f"re-evaluated as a plan" if relax else f"{status}; Bonmin value {value:.6g}, re-evaluated")
    if not feasible:
        message += f"; the plan violates {broken}"
    local_value = value if relax and termination == "locally optimal" else None
    if relax and local_value is None:
        message = message.replace(f"relaxation value {value:.6g} (a local value, not a bound)",
                                  "no relaxation value (the local solve did not converge)")
    return MethodResult(label, termination, "feasible" if feasible else "fails the window's check",
                        objective, local_value, False, wall, None, version, message, controls)


EXACT_METHODS = ("scip", "bnb")


@dataclass(frozen=True)
class ExactPlanner:
    """A :class:`~minlp_track.planning.Planner` that plans with an exact method, so it can fly the
    closed loop: the heuristic first (its plan is the warm start and the fallback), then
    ``method`` — ``"scip"`` (:func:`solve_scip`) or ``"bnb"``
    (:func:`minlp_track.branch_bound.branch_and_bound`, stopping at ``gap_tol``) — for
    ``time_limit_s``; the better plan *as re-checked by the window's evaluator* is returned (the
    exact plan must also pass the window's stricter checks)."""

    method: str = "scip"
    time_limit_s: float = 10.0
    heuristic: Any = None  # a Planner; default NelderMeadPlanner()
    gap_tol: float = 1e-2

    def __post_init__(self) -> None:
        if self.method not in EXACT_METHODS:
            raise ValueError(f"method = {self.method!r}: must be one of {', '.join(EXACT_METHODS)}")
        if not self.time_limit_s > 0:
            raise ValueError(f"time_limit_s = {self.time_limit_s!r}: must be > 0")

    @property
    def name(self) -> str:
        return self.method

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        from .branch_bound import branch_and_bound
        from .planning import NelderMeadPlanner, result_from_evaluation

        t0 = time.perf_counter()
        first = (self.heuristic or NelderMeadPlanner()).plan(window, rng)
        start = first.controls if first.feasible else None
        if self.method == "scip":
            exact = solve_scip(window, self.time_limit_s, warm_start=start)
        else:
            exact = branch_and_bound(window, self.time_limit_s, self.gap_tol, start)[0]
        wall = time.perf_counter() - t0
        label = exact.name.split(" (")[0]
        if (exact.controls is not None and exact.solution in ("feasible", "globally optimal")
                and (not first.feasible or (exact.objective or math.inf) < first.objective)):
            return result_from_evaluation(self.name, window, exact.controls, first.evaluations, wall,
                                          f"{label}: {exact.termination}; bound {exact.bound}")
        return PlanResult(self.name, first.status, first.objective, first.violations, first.controls,
                          first.xy, first.evaluations, wall,
                          f"heuristic plan kept ({label}: {exact.termination}, {exact.solution}; "
                          f"bound {exact.bound})")
