"""The polish planner: the heuristic, then Ipopt on the smooth piece of the window around its plan
(:mod:`minlp_track.exact.solvers.casadi_native`), re-checked by the evaluator — ``--planner polish``."""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np

from ..core.status import termination_from
from ..planning.base import PlanResult, result_from_evaluation
from ..planning.nelder_mead import NelderMeadPlanner
from ..problem.window import Window
from .results import MethodResult, recheck, row_or_failure
from .solvers.casadi_local import IPOPT_TERMINATION
from .solvers.casadi_native import polish

#: The name of the polish's row in a gap report, and its solver.
POLISH_NAME = "heuristic + Ipopt polish (local, CasADi native)"
POLISH_SOLVER = "Ipopt (bundled with CasADi)"


def polish_row(window: Window, plan: np.ndarray, time_limit_s: float = 10.0) -> MethodResult:
    """The polish of ``plan`` (the heuristic's) as a gap report's row: Ipopt's termination, the
    evaluator's verdict on the plan returned, never a bound; a polish that fails is its ``error``
    row (:func:`~minlp_track.exact.results.row_or_failure`), not the end of the report."""
    return row_or_failure(POLISH_NAME, POLISH_SOLVER,
                          partial(_polish_row, window, plan, time_limit_s))


def _polish_row(window: Window, plan: np.ndarray, time_limit_s: float) -> MethodResult:
    import casadi as ca

    r = polish(window, plan, time_limit_s=time_limit_s)
    check = recheck(window, r.controls)
    message = (f"Ipopt {r.ipopt_status}, {r.iterations} iterations; plan from {r.accepted}; "
               f"heuristic {r.start_objective:.9g} -> {r.objective:.9g}")
    if not check.feasible:  # (from a plan the evaluator rejects: there is no piece to polish)
        message += f"; the plan violates {check.broken}"
    return MethodResult(name=POLISH_NAME, termination=termination_from(IPOPT_TERMINATION, r.ipopt_status),
                        solution=check.solution(), objective=check.objective, bound=None,
                        bound_certified=False, wall_s=r.wall_s, solver=POLISH_SOLVER, message=message,
                        controls=r.controls,
                        interface=f"CasADi {ca.CasadiMeta.version()} (native, SX graph via nlpsol)")


@dataclass(frozen=True)
class PolishPlanner:
    """A :class:`~minlp_track.planning.base.Planner`: ``heuristic`` (default the paper's multi-start
    Nelder–Mead), then :func:`~minlp_track.exact.solvers.casadi_native.polish` of its plan (at most
    ``rounds`` Ipopt solves of ``max_iterations`` iterations, ``time_limit_s`` in all). The plan
    returned is the evaluator's verdict on the better of the two; the heuristic's plan is kept
    when it is infeasible (there is no piece around it to polish), and when the evaluator does not
    find the polished plan feasible and at least as good (the polish's own contract; checked here
    again, so that the planner is never worse than its first plan whatever the polish answers).

    ``name`` is the planner's name (``"polish"``; ``"aimed-polish"`` around the aimed planner,
    :mod:`minlp_track.methods.polish`), ``first_label`` the first planner's name in its messages."""

    heuristic: Any = None  # a Planner; default NelderMeadPlanner()
    time_limit_s: float = 10.0
    rounds: int = 3
    max_iterations: int = 200
    name: str = "polish"
    first_label: str = "heuristic"

    def __post_init__(self) -> None:
        if not (isinstance(self.name, str) and self.name):
            raise ValueError(f"name = {self.name!r}: must be a non-empty string")
        if not self.time_limit_s > 0:
            raise ValueError(f"time_limit_s = {self.time_limit_s!r}: must be > 0")
        for name in ("rounds", "max_iterations"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} = {v!r}: must be an integer >= 1")

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        t0 = time.perf_counter()
        first = (self.heuristic or NelderMeadPlanner()).plan(window, rng)
        if not first.feasible:
            return PlanResult(self.name, first.solution, first.objective, first.violations, first.controls,
                              first.xy, first.evaluations, time.perf_counter() - t0,
                              f"{self.first_label} plan kept: infeasible, nothing to polish")
        result = polish(window, first.controls, self.max_iterations, self.time_limit_s, self.rounds)
        out = result_from_evaluation(
            self.name, window, result.controls, first.evaluations, time.perf_counter() - t0,
            f"polish: {result.accepted} (Ipopt {result.ipopt_status}, {result.iterations} iterations); "
            f"{self.first_label} {first.objective:.9g} -> {result.objective:.9g}")
        if not (out.feasible and out.objective <= first.objective):  # the evaluator keeps the better plan
            out = PlanResult(self.name, first.solution, first.objective, first.violations, first.controls,
                             first.xy, first.evaluations, time.perf_counter() - t0,
                             f"{self.first_label} plan kept: the evaluator finds the polished plan "
                             f"{'worse' if out.feasible else 'infeasible'} ({out.objective:.9g})")
        out.extra.update({"heuristic_objective": first.objective,
                          "ipopt_iterations": float(result.iterations), "polish_wall_s": result.wall_s})
        return out
