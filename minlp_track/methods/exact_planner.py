"""The closed-loop adapter: an exact method behind the :class:`~minlp_track.planning.base.Planner`
interface, so that ``simulate``/``experiment --planner scip|bnb`` fly it."""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.status import TerminationCondition
from ..planning.base import PlanResult, result_from_evaluation
from ..planning.nelder_mead import NelderMeadPlanner
from . import registry
from .registry import Capability

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..problem.window import Window

#: What a method needs to plan in the loop behind the heuristic: a plan, from the heuristic's
#: plan as its start, and a certified bound (reported in the plan's message).
EXACT_KIND = Capability.PLAN | Capability.WARM_START | Capability.CERTIFIED_BOUND


def exact_methods() -> tuple[str, ...]:
    """The methods an :class:`ExactPlanner` can fly (:data:`EXACT_KIND`): the branch and bound,
    SCIP, MAiNGO, Gurobi, and any registered method like them."""
    return tuple(s.name for s in registry.specs(EXACT_KIND))


@dataclass(frozen=True)
class ExactPlanner:
    """A :class:`~minlp_track.planning.base.Planner` that plans with an exact method, so it can fly the
    closed loop: the heuristic first (its plan is the warm start and the fallback), then
    ``method`` — a registered method of :func:`exact_methods`, ``"scip"`` or ``"bnb"`` (stopping
    at ``gap_tol``) by ``--planner`` — for ``time_limit_s``; the better plan *as re-checked by
    the window's evaluator* is returned (the exact plan must also pass the window's stricter
    checks)."""

    method: str = "scip"
    time_limit_s: float = 10.0
    heuristic: Any = None  # a Planner; default NelderMeadPlanner()
    gap_tol: float = 1e-2

    def __post_init__(self) -> None:
        if self.method not in exact_methods():
            raise ValueError(f"method = {self.method!r}: must be one of {', '.join(exact_methods())}")
        if not self.time_limit_s > 0:
            raise ValueError(f"time_limit_s = {self.time_limit_s!r}: must be > 0")

    @property
    def name(self) -> str:
        return self.method

    def _solve(self, window: Window, start: np.ndarray | None) -> MethodResult:
        """The exact method's row through the registry's contract: a solver that fails (crashes,
        raises) is its error row, so the heuristic's plan is flown and the plan's message says
        why, instead of the failure ending the closed loop."""
        return registry.get(self.method).solve(window, time_limit_s=self.time_limit_s, start=start,
                                               gap_tol=self.gap_tol)

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult:
        t0 = time.perf_counter()
        first = (self.heuristic or NelderMeadPlanner()).plan(window, rng)
        exact = self._solve(window, first.controls if first.feasible else None)
        if exact.termination is TerminationCondition.INTERRUPTED:  # Ctrl-C ends the run, not the plan
            raise KeyboardInterrupt
        wall = time.perf_counter() - t0
        label = registry.get(self.method).short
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
