"""Gurobi on the window's MINLP (1)–(30), where the window fits the pip package's licence.

Gurobi 12 and later solve nonconvex MINLPs with general nonlinear functions (``sin``, ``cos``,
division) to global optimality; Pyomo reaches it through ``gurobi_direct_minlp``. The pip package
(``pip install gurobipy``) carries a size-limited licence: a model with nonlinear constraints may
have at most 200 variables and 200 constraints. Only the smallest windows fit (one UAV, one step,
one target, one building: under 100 variables); a larger one is skipped before anything runs,
with a message saying why, and a full licence (``GRB_LICENSE_FILE``) lifts the limit.

As for every solver: the plan is re-checked by the window's evaluator, the dual bound is
Gurobi's global bound and is marked certified (and refuted by
:func:`minlp_track.studies.gap.refute_contradicted` if it lies above a plan the evaluator accepts).
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ...core.errors import SolverMissingError
from ...core.status import TerminationCondition, termination_from
from ..results import MethodResult, skipped
from .deadline import SolverFailure, call_with_deadline
from .pyomo_run import Answer, global_row, solve_on_model

if TYPE_CHECKING:
    from ...problem.window import Window
    from ..formulations.pyomo_literal import FormulationOptions


#: Gurobi through Pyomo's ``gurobi_direct_minlp``: the names of Pyomo's termination conditions
#: (``pyomo.contrib.solver.common.results.TerminationCondition``) → termination. Pyomo reports
#: Gurobi's node limit as ``iterationLimit``.
GUROBI_TERMINATION: Mapping[str, TerminationCondition] = {
    "convergenceCriteriaSatisfied": TerminationCondition.OPTIMAL,
    "maxTimeLimit": TerminationCondition.TIME_LIMIT,
    "iterationLimit": TerminationCondition.ITERATION_LIMIT,
    "provenInfeasible": TerminationCondition.INFEASIBLE,
    "interrupted": TerminationCondition.INTERRUPTED,
    "error": TerminationCondition.ERROR,
    "licensingProblems": TerminationCondition.ERROR,
}

#: The pip licence's limits for a model with nonlinear constraints.
SIZE_LIMITED_VARIABLES = SIZE_LIMITED_CONSTRAINTS = 200
NAME = "Gurobi (tightened MINLP)"


def gurobi_available() -> bool:
    """Whether ``gurobipy`` (12 or later) can be imported."""
    try:
        import gurobipy
    except ImportError:
        return False
    return bool(gurobipy.gurobi.version() >= (12, 0, 0))


def require_gurobi() -> None:
    """Raise :class:`~minlp_track.core.errors.SolverMissingError` (with how to install it) unless
    Gurobi 12 or later can be imported."""
    if not gurobi_available():
        raise SolverMissingError("Gurobi is not available: install it with `pip install gurobipy` "
                                 "(12 or later)")


def gurobi_version() -> str:
    import gurobipy

    return "Gurobi " + ".".join(str(v) for v in gurobipy.gurobi.version())


def _size(window: Window) -> tuple[int, int]:
    """Free variables and active constraints of the window's tightened model."""
    import pyomo.environ as pyo

    from ..formulations.pyomo_literal import FormulationOptions, build_model

    m = build_model(window, FormulationOptions(los=window.los_mode, tight=True))
    n_var = sum(1 for v in m.component_data_objects(pyo.Var) if not v.fixed)
    n_con = sum(1 for _ in m.component_data_objects(pyo.Constraint, active=True))
    return n_var, n_con


def gurobi_skip_reason(window: Window) -> str | None:
    """Why Gurobi cannot run on ``window`` here (not installed; too large for the pip licence; the
    licence ``GRB_LICENSE_FILE`` names missing or refused: :func:`licence_problem`), or None. A
    full licence is recognised by the environment variable ``GRB_LICENSE_FILE``."""
    if not gurobi_available():
        return "Gurobi is not installed: pip install gurobipy (12 or later)"
    licence = os.environ.get("GRB_LICENSE_FILE")
    if licence:
        return licence_problem(licence)
    n_var, n_con = _size(window)
    if n_var > SIZE_LIMITED_VARIABLES or n_con > SIZE_LIMITED_CONSTRAINTS:
        return (f"skipped: the window's model has {n_var} variables and {n_con} constraints; the "
                f"pip licence of Gurobi allows {SIZE_LIMITED_VARIABLES} and "
                f"{SIZE_LIMITED_CONSTRAINTS} with nonlinear constraints (set GRB_LICENSE_FILE for a "
                "full licence)")
    return None


#: How long opening a Gurobi environment with the licence may take (a token server answers).
LICENCE_CHECK_S = 30.0


def _open_environment() -> None:
    import gurobipy

    env = gurobipy.Env(empty=True)
    env.setParam("OutputFlag", 0)
    env.start()
    env.dispose()


def licence_problem(path: str) -> str | None:
    """Why the licence that ``GRB_LICENSE_FILE`` names cannot run Gurobi (None: it can): no such
    file, or Gurobi refuses it (expired, another machine's, not a licence) — checked by opening
    an environment in a child process, before any model is built."""
    what = f"skipped: GRB_LICENSE_FILE = {path!r}"
    fallback = "; unset it to run under the pip package's size-limited licence"
    if not os.path.isfile(path) or not os.access(path, os.R_OK):
        return f"{what}: no such readable file{fallback}"
    kind, payload = call_with_deadline(_open_environment, LICENCE_CHECK_S)
    if kind == "raised" and isinstance(payload, SolverFailure):
        return f"{what}: Gurobi refuses it ({payload.reason}){fallback}"
    return None


def skipped_row(reason: str) -> MethodResult:
    """A report row for a Gurobi run that did not happen, and why."""
    return skipped(NAME, reason, "Gurobi")


def solve_gurobi(window: Window, time_limit_s: float = 60.0, warm_start: NDArray[np.float64] | None = None,
                 mip_gap: float = 1e-4, node_limit: int | None = None,
                 heartbeat: Callable[[float], None] | None = None) -> MethodResult:
    """Solve the window's tightened MINLP globally with Gurobi (to the relative ``mip_gap``, within
    ``node_limit`` branch-and-bound nodes if given).

    ``warm_start`` (controls ``(U, H, 2)``) is completed to a full point whose binaries start
    Gurobi. A window too large for the licence returns :func:`skipped_row` without running."""
    if node_limit is not None and node_limit < 1:
        raise ValueError(f"node_limit: {node_limit!r}, must be at least 1")
    require_gurobi()
    reason = gurobi_skip_reason(window)
    if reason is not None:
        return skipped_row(reason)

    return global_row(_GurobiBackend(mip_gap, node_limit), window, time_limit_s, warm_start, heartbeat,
                      here=_solve_gurobi_here, who="Gurobi")


def _solve_gurobi_here(backend: _GurobiBackend, window: Window, time_limit_s: float,
                       warm_start: NDArray[np.float64] | None) -> MethodResult:
    """:func:`solve_gurobi` in this process (no hard limit)."""
    return solve_on_model(backend, window, time_limit_s, warm_start)


@dataclass(frozen=True)
class _GurobiBackend:
    """Gurobi as a :class:`~minlp_track.exact.solvers.pyomo_run.PyomoBackend`, through Pyomo's
    ``gurobi_direct_minlp`` (a warm start's binaries start it)."""

    mip_gap: float = 1e-4
    node_limit: int | None = None
    name: str = NAME
    short: str = "Gurobi"

    def options(self, window: Window) -> FormulationOptions:
        from ..formulations.pyomo_literal import FormulationOptions

        return FormulationOptions(los=window.los_mode, tight=True)

    def prepare(self, model: Any, window: Window, warm: bool) -> None:
        return None

    def solve(self, model: Any, window: Window, warm: bool, started: float, time_limit_s: float) -> Answer:
        import pyomo.environ  # noqa: F401  (registers the solver plugins)
        from pyomo.contrib.solver.common.factory import SolverFactory

        solver = SolverFactory("gurobi_direct_minlp")
        left = max(1.0, time_limit_s - (time.perf_counter() - started))
        limits = {} if self.node_limit is None else {"NodeLimit": self.node_limit}
        res = solver.solve(model, time_limit=left, raise_exception_on_nonoptimal_result=False,
                           load_solutions=False, warmstart_discrete_vars=warm,
                           solver_options={"MIPGap": self.mip_gap, "OutputFlag": 0, **limits})
        word = res.termination_condition.name
        termination = termination_from(GUROBI_TERMINATION, word)
        nodes = getattr(res.extra_info, "NodeCount", None)
        if termination is TerminationCondition.ITERATION_LIMIT and self.node_limit is not None \
                and nodes is not None and nodes >= self.node_limit:  # Pyomo's name for Gurobi's node limit
            termination = TerminationCondition.NODE_LIMIT
        bound = res.objective_bound
        bound = None if bound is None or not math.isfinite(bound) else float(bound)
        value_of = None
        if res.incumbent_objective is not None:
            res.solution_loader.load_vars()
            value_of = _value
        return Answer(termination=termination, status_note=f"Gurobi status {word}",
                      incumbent=res.incumbent_objective, bound=bound, certified=bound is not None,
                      nodes=None if nodes is None else int(nodes), solver=gurobi_version(),
                      interface="gurobi_direct_minlp (Pyomo)", value_of=value_of)


def _value(var: Any) -> float:
    return float(var.value)
