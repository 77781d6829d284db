"""The closed-loop adapter: an exact method behind the :class:`~minlp_track.planning.base.Planner`
interface, so that ``simulate``/``experiment --planner scip|bnb`` fly it."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.status import TerminationCondition
from ..planning.base import PlanResult, result_from_evaluation
from ..planning.nelder_mead import NelderMeadPlanner
from ..problem.window import Window
from .branch_bound import branch_and_bound
from .results import MethodResult, row_or_failure
from .solvers.scip import solve_scip

_LABELS = {"scip": "SCIP", "bnb": "branch and bound"}
#: The exact methods an :class:`ExactPlanner` can fly: SCIP and the branch and bound.
EXACT_METHODS = tuple(_LABELS)


@dataclass(frozen=True)
class ExactPlanner:
    """A :class:`~minlp_track.planning.base.Planner` that plans with an exact method, so it can fly the
    closed loop: the heuristic first (its plan is the warm start and the fallback), then
    ``method`` — ``"scip"`` (:func:`~minlp_track.exact.solvers.scip.solve_scip`) or ``"bnb"``
    (:func:`~minlp_track.exact.branch_bound.branch_and_bound`, stopping at ``gap_tol``) — for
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

    def _solve(self, window: Window, start: np.ndarray | None) -> MethodResult:
        """The exact method's row; a solver that fails (crashes, raises) is its error row
        (:func:`~minlp_track.exact.results.row_or_failure`), so the heuristic's plan is flown and the
        plan's message says why, instead of the failure ending the closed loop."""
        if self.method == "scip":
            return row_or_failure("SCIP", "SCIP",
                                  lambda: solve_scip(window, self.time_limit_s, warm_start=start))
        return row_or_failure("branch and bound", "branch and bound",
                              lambda: branch_and_bound(window, self.time_limit_s, self.gap_tol, start)[0])

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        t0 = time.perf_counter()
        first = (self.heuristic or NelderMeadPlanner()).plan(window, rng)
        exact = self._solve(window, first.controls if first.feasible else None)
        if exact.termination is TerminationCondition.INTERRUPTED:  # Ctrl-C ends the run, not the plan
            raise KeyboardInterrupt
        wall = time.perf_counter() - t0
        label = _LABELS[self.method]
        better = exact.objective is not None and (not first.feasible or exact.objective < first.objective)
        if exact.has_plan and better and exact.controls is not None:
            return result_from_evaluation(self.name, window, exact.controls, first.evaluations, wall,
                                          f"{label}: {exact.termination}; bound {exact.bound}")
        return PlanResult(self.name, first.solution, first.objective, first.violations, first.controls,
                          first.xy, first.evaluations, wall,
                          f"heuristic plan kept ({label}: {exact.termination}, {exact.solution}; "
                          f"bound {exact.bound}{_why(exact)})")


def _why(row: MethodResult) -> str:
    """The failure's quote for a plan kept because the exact method failed (empty otherwise)."""
    return f"; {row.message}" if row.termination is TerminationCondition.ERROR and row.message else ""
