"""The one result record every method reports in, and the status vocabulary it uses.

This module sits below every driver (SCIP, CasADi, the branch and bound, the information bound,
the heuristic's adapter): each imports it, it imports none of them.

Statuses are the two enumerations of :mod:`minlp_track.core.status` (why a method stopped; what came
back); each backend's table of its own words is in the backend's module.

How the result records relate
-----------------------------
* :class:`minlp_track.planning.base.PlanResult` — a *planner's* answer (the heuristic, or
  :class:`~minlp_track.methods.exact_planner.ExactPlanner`) as the closed loop consumes it: always a plan,
  with its :class:`SolutionStatus` (feasible or infeasible) and violations.
* :class:`MethodResult` (here) — one *method's* row for one window in ``minlp-track gap``: a plan
  or none, a bound or none, both statuses; :func:`from_plan` turns a PlanResult into one.
* :class:`minlp_track.exact.information_bound.BoundResult` — the information bound's value
  alone (no plan); :func:`minlp_track.studies.gap.run_gap` reports it as a MethodResult row.
* :class:`minlp_track.loop.simulation.RunResult` — a whole closed-loop run (many windows' PlanResults
  flown).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..core.status import SolutionStatus, TerminationCondition
from ..problem.objective import FEASIBILITY_TOL, evaluate

if TYPE_CHECKING:
    from ..planning.base import PlanResult
    from ..problem.window import Window


@dataclass(frozen=True, eq=False, kw_only=True)
class MethodResult:
    """One method's answer for one window (a row of ``minlp-track gap``).

    Keyword-only: a row is built by name, through the builders below (:func:`skipped`,
    :func:`failed_row`, :func:`interrupted_row`, :func:`killed_row`, :func:`from_plan`,
    :func:`from_bound`) or by a driver naming every field it sets.

    Attributes
    ----------
    name:
        What ran, for people ("SCIP (tightened MINLP)").
    termination, solution:
        Why it stopped; what came back, as re-checked by the window's evaluator.
    objective:
        The evaluator's value of the returned plan (None: no plan).
    bound:
        A lower bound on the window's optimum (None: none); ``+inf`` for a proved infeasibility.
    bound_certified:
        True only for a proved bound (SCIP's global dual bound, the information bound, the branch
        and bound's least open-box bound). A local method's value is never one.
    wall_s, nodes:
        Wall time; branched nodes or boxes (None where the method has none).
    solver, interface:
        The solver and its version ("SCIP 10.0.1"), and the interface it was reached through
        ("PySCIPOpt 6.3.0 via Pyomo 6.9"), empty where there is none.
    message:
        The details: the backend's own status word, what a rejected plan violates, ...
    controls:
        The plan ``(U, H, 2)`` (None: no plan).
    """

    name: str
    termination: TerminationCondition
    solution: SolutionStatus
    objective: float | None
    bound: float | None
    bound_certified: bool
    wall_s: float
    nodes: int | None = None
    solver: str = ""
    message: str = ""
    controls: NDArray[np.float64] | None = None
    interface: str = ""

    def __post_init__(self) -> None:  # a plain string is coerced, a wrong one refused
        object.__setattr__(self, "termination", TerminationCondition(self.termination))
        object.__setattr__(self, "solution", SolutionStatus(self.solution))

    @property
    def has_plan(self) -> bool:
        """A plan came back and the window's evaluator accepts it."""
        return self.controls is not None and self.solution.has_plan

    @property
    def proved_optimal(self) -> bool:
        """The plan is proved globally optimal (to the method's tolerance)."""
        return self.termination is TerminationCondition.OPTIMAL and self.solution is SolutionStatus.OPTIMAL

    @property
    def proved_infeasible(self) -> bool:
        """The method proved that no plan is feasible."""
        return self.termination is TerminationCondition.INFEASIBLE

    def to_dict(self) -> dict[str, Any]:
        """The record as plain JSON types (the plan left out), one key per attribute."""
        return {"name": self.name, "termination": str(self.termination), "solution": str(self.solution),
                "objective": self.objective, "bound": self.bound,
                "bound_certified": self.bound_certified, "wall_s": self.wall_s, "nodes": self.nodes,
                "solver": self.solver, "interface": self.interface, "message": self.message}


def skipped(name: str, reason: str, solver: str = "") -> MethodResult:
    """A report row for a method that did not run on this input, and why."""
    return MethodResult(name=name, termination=TerminationCondition.SKIPPED, solution=SolutionStatus.NONE,
                        objective=None, bound=None, bound_certified=False, wall_s=0.0, solver=solver,
                        message=reason)


def failed_row(name: str, solver: str, exc: BaseException, wall_s: float = 0.0,
               context: str = "") -> MethodResult:
    """A report row for a method whose solver failed (``error``: no plan, no bound), quoting the
    failure — a :class:`~minlp_track.exact.solvers.deadline.SolverFailure` names the exception or the
    signal that killed the solver's process and what the solver wrote — and ``context`` (e.g.
    the settings it ran with)."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    message = f"failed: {text}" + (f" ({context})" if context else "")
    return MethodResult(name=name, termination=TerminationCondition.ERROR, solution=SolutionStatus.NONE,
                        objective=None, bound=None, bound_certified=False, wall_s=wall_s, solver=solver,
                        message=message)


def interrupted_row(name: str, solver: str, wall_s: float, in_process: bool = False) -> MethodResult:
    """A report row for a method stopped by an interrupt before it gave an answer (``in_process``:
    a method of this process, not a solver's child process)."""
    message = ("interrupted before it answered: no plan, no bound" if in_process else
               "interrupted before the solver answered (its process was stopped); no plan, no bound")
    return MethodResult(name=name, termination=TerminationCondition.INTERRUPTED, solution=SolutionStatus.NONE,
                        objective=None, bound=None, bound_certified=False, wall_s=wall_s, solver=solver,
                        message=message)


def killed_row(name: str, solver: str, who: str, time_limit_s: float, wall_s: float, hard_s: float,
               interface: str = "") -> MethodResult:
    """The row of a solver call killed past its hard limit
    (:func:`~minlp_track.exact.solvers.deadline.run_bounded`): a time limit, no plan, no bound;
    ``who`` is what did not stop ("MAiNGO", "building the model and solving it")."""
    return MethodResult(name=name, termination=TerminationCondition.TIME_LIMIT, solution=SolutionStatus.NONE,
                        objective=None, bound=None, bound_certified=False, wall_s=wall_s, solver=solver,
                        message=f"killed after {hard_s:.1f} s: {who} did not stop at the time limit of "
                                f"{time_limit_s:g} s", interface=interface)


def from_bound(name: str, bound: float, certified: bool, wall_s: float, note: str) -> MethodResult:
    """A bound alone as a row (a direct computation: ``completed``, a value, no plan)."""
    return MethodResult(name=name, termination=TerminationCondition.COMPLETED, solution=SolutionStatus.NONE,
                        objective=None, bound=bound, bound_certified=certified, wall_s=wall_s,
                        solver="minlp-track", message=note)


def row_or_failure(name: str, solver: str, call: Callable[[], MethodResult], context: str = "",
                   interrupt_row: bool = False, in_process: bool = False) -> MethodResult:
    """``call()``'s row — or, when it raises, :func:`failed_row`: the one place where a solver
    failure becomes a report row, so that a failing solver never ends a report (``minlp-track
    gap``, ``export``). With ``interrupt_row`` an interrupt (Ctrl-C, or a signal the command line
    turns into one; also as the ``SystemError`` compiled code makes of it) becomes
    :func:`interrupted_row` too (``in_process``: of a method of this process; the caller then
    stops and reports); otherwise it goes on up. A solver that is not installed
    (:class:`~minlp_track.core.errors.SolverMissingError`) is no failure of a run: it goes on up, for
    the caller's one-line error with the install hint."""
    from ..core.errors import SolverMissingError
    from ..core.signals import interrupt_in_chain

    t0 = time.perf_counter()
    try:
        return call()
    except KeyboardInterrupt:
        if not interrupt_row:
            raise
        return interrupted_row(name, solver, time.perf_counter() - t0, in_process)
    except SolverMissingError:
        raise
    except Exception as exc:  # any failure of a solver is reported, never raised
        if interrupt_in_chain(exc):
            if not interrupt_row:
                raise
            return interrupted_row(name, solver, time.perf_counter() - t0, in_process)
        return failed_row(name, solver, exc, time.perf_counter() - t0, context)


def collocated_row(window: Window, row: MethodResult) -> MethodResult:
    """A global solver's row for ``window``: under the continuous rule its model is the collocated
    one (:func:`minlp_track.exact.formulations.pyomo_literal.build_model`), which approximates the
    rule's exact flow to the scheme's error, so its bound (or infeasibility) is that model's and is
    not reported as certified; its plan was re-checked by the evaluator as always."""
    if not window.continuous or not row.bound_certified:
        return row
    from dataclasses import replace

    return replace(row, bound_certified=False,
                   message=f"{row.message}; the bound is the collocated model's (Kalman-Bucy rule, Radau): "
                           "an approximation of the rule's exact flow, not a certificate")


def relative_gap(incumbent: float | None, bound: float | None) -> float | None:
    """The one gap formula: (incumbent − bound) / ``|incumbent|`` (None when either is missing)."""
    if incumbent is None or bound is None:
        return None
    if incumbent == 0.0:
        return 0.0 if bound >= 0.0 else math.inf
    return (incumbent - bound) / abs(incumbent)


#: A certified bound more than this (relative) above a plan the evaluator accepted is refuted.
CONTRADICTION_RTOL = 1e-6


def bound_contradicts(bound: float, objective: float) -> bool:
    """Whether a "certified" lower ``bound`` lies above the ``objective`` of a plan the window's
    evaluator accepts (beyond :data:`CONTRADICTION_RTOL`): then it was no bound."""
    return bound > objective + CONTRADICTION_RTOL * abs(objective) + 1e-15


HEURISTIC_NAME = "heuristic (multi-start Nelder-Mead)"


def from_plan(result: PlanResult, name: str = HEURISTIC_NAME) -> MethodResult:
    """A planner's result as a row: a plan, no bound; an infeasible one names what it breaks."""
    message = f"{result.evaluations} evaluations"
    if not result.feasible:
        broken = ", ".join(f"{k} by {v:.3g}" for k, v in result.violations.items() if v > FEASIBILITY_TOL)
        message += f"; no feasible plan found, the least violating one breaks {broken}"
    return MethodResult(name=name, termination=TerminationCondition.EVALUATION_LIMIT,
                        solution=result.solution, objective=result.objective, bound=None,
                        bound_certified=False, wall_s=result.wall_s, solver="minlp-track", message=message,
                        controls=result.controls)


@dataclass(frozen=True)
class Recheck:
    """The window evaluator's verdict on a method's plan."""

    objective: float
    feasible: bool
    broken: str  # the violated constraints' names, comma separated

    def solution(self, proved_optimal: bool = False) -> SolutionStatus:
        """The plan's :class:`SolutionStatus`."""
        if not self.feasible:
            return SolutionStatus.INFEASIBLE
        return SolutionStatus.OPTIMAL if proved_optimal else SolutionStatus.FEASIBLE

    def incumbent_note(self, solver: str, incumbent: float) -> str:
        """``"SCIP incumbent 0.1; re-evaluated 0.1[; violates ...]"``: a global solver's own value
        of its plan beside the evaluator's verdict (every driver's message)."""
        note = f"{solver} incumbent {incumbent:.6g}; re-evaluated {self.objective:.6g}"
        return note + (f"; violates {self.broken}" if not self.feasible else "")


def recheck(window: Window, controls: NDArray[np.float64]) -> Recheck:
    """Re-evaluate ``controls`` with the window's evaluator (every driver's last step)."""
    ev = evaluate(window, controls)
    broken = [k for k, v in ev.violations.items() if v[0] > FEASIBILITY_TOL]
    return Recheck(float(ev.objective[0]), bool(ev.feasible[0]), ", ".join(broken))


__all__ = [
    "CONTRADICTION_RTOL", "HEURISTIC_NAME", "MethodResult", "Recheck", "bound_contradicts",
    "collocated_row", "failed_row", "from_bound", "from_plan", "interrupted_row", "killed_row", "recheck",
    "relative_gap", "row_or_failure", "skipped",
]
