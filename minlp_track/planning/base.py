"""What every planner shares: the :class:`Planner` interface, its :class:`PlanResult` (numbers
from the window's evaluator, :func:`minlp_track.problem.objective.evaluate`, never from the
planner's own bookkeeping), and the bounded encoding of the controls the searches work in."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from ..core.status import SolutionStatus
from ..problem.objective import evaluate
from ..problem.window import Window


@dataclass(frozen=True, eq=False)
class PlanResult:
    """One planner's answer for one window, as re-checked by the evaluator.

    ``solution`` is :attr:`~minlp_track.core.status.SolutionStatus.FEASIBLE` (every constraint within
    the evaluator's tolerance) or :attr:`~minlp_track.core.status.SolutionStatus.INFEASIBLE` (the
    least-violating plan found is returned, with its violations). A planner always returns a
    plan; :class:`minlp_track.exact.results.MethodResult` is the record of one method's row in a
    gap report, :func:`minlp_track.exact.results.from_plan` converts.
    """

    method: str
    solution: SolutionStatus
    objective: float
    violations: dict[str, float]
    controls: NDArray[np.float64]  # (U, H, 2)
    xy: NDArray[np.float64]  # (U, H+1, 2)
    evaluations: int
    wall_s: float
    message: str = ""
    extra: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "solution", SolutionStatus(self.solution))

    @property
    def feasible(self) -> bool:
        """The evaluator accepts the plan."""
        return self.solution.has_plan


class Planner(Protocol):
    """Anything that plans a window: the heuristic (:class:`NelderMeadPlanner`) and the exact
    methods (:class:`minlp_track.methods.exact_planner.ExactPlanner`, SCIP or the branch and bound)."""

    @property
    def name(self) -> str: ...

    def plan(self, window: Window, rng: np.random.Generator) -> PlanResult: ...


def result_from_evaluation(method: str, window: Window, controls: NDArray[np.float64],
                           evaluations: int, wall_s: float, message: str = "") -> PlanResult:
    """Re-check ``controls`` with the evaluator and wrap the verdict (used by every planner)."""
    ev = evaluate(window, controls)
    viol = {k: float(v[0]) for k, v in ev.violations.items()}
    status = SolutionStatus.FEASIBLE if bool(ev.feasible[0]) else SolutionStatus.INFEASIBLE
    return PlanResult(method, status, float(ev.objective[0]), viol, np.array(controls, dtype=float),
                      ev.xy[0], evaluations, wall_s, message)


class ControlEncoding:
    """Map between the search's free variables z (unconstrained) and full control arrays
    ``(U, H, 2)``: :math:`c = \\ell + (u-\\ell)(1 + \\sin z)/2` of the controls that are not pinned.
    ``bounds = (lo, hi)``, each ``(U, H, 2)``, narrows the window's control bounds to a box inside
    them (the branch and bound's local search); controls of zero width are pinned."""

    def __init__(self, window: Window, bounds: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None
                 ) -> None:
        lo, hi = window.control_bounds() if bounds is None else (np.asarray(b, dtype=float) for b in bounds)
        self.lo, self.hi = lo, hi
        self.free = (hi - lo) > 0  # pinned (fixed) controls are not variables
        self.n = int(self.free.sum())
        self.free_index = np.flatnonzero(self.free.ravel()).astype(np.int64)  # flat, C order
        self.span = np.ascontiguousarray((hi - lo)[self.free], dtype=float)

    def decode(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """``z (..., n)`` → controls ``(..., U, H, 2)`` within bounds."""
        out = np.broadcast_to(self.lo, (*z.shape[:-1], *self.lo.shape)).copy()
        span = (self.hi - self.lo)[self.free]
        out[..., self.free] = self.lo[self.free] + span * (1.0 + np.sin(z)) / 2.0
        return out

    def encode(self, controls: NDArray[np.float64]) -> NDArray[np.float64]:
        c = np.asarray(controls, dtype=float)[..., self.free]
        span = (self.hi - self.lo)[self.free]
        return np.arcsin(np.clip(2.0 * (c - self.lo[self.free]) / span - 1.0, -1.0, 1.0))
