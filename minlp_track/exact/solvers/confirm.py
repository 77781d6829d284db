"""No global solver's "infeasible" is taken on its word.

SCIP 10.0.2 called a feasible window of the toolkit infeasible (``solvers/README.md``: an
epsilon-sized fixing in its presolve, absolute feasibility tolerances on rows of magnitude 1e5).
So a proved infeasibility — a row whose termination is ``infeasible`` or whose certified bound is
``+inf`` — from SCIP, MAiNGO or Gurobi passes :func:`confirm_infeasible` before it is printed or
stored, on every path (``gap``, ``solve_scip`` cold, ``export --scip``/``--maingo``,
``simulate --planner scip``); each driver calls it once on its row. The checks, cheapest first:

1. *A known plan.* The warm start, if the window's evaluator accepts it, contradicts the claim.
2. *A cheap heuristic run* (a few hundred evaluations, a fixed seed): a plan it finds and the
   evaluator accepts contradicts the claim.
3. *A proof.* The branch and bound on the controls (:mod:`minlp_track.exact.branch_bound`), which
   discards a box only when it is proved to hold no feasible plan of the window, runs within the
   solver's own limits: if every box is discarded the window is infeasible and ``+inf`` is a
   certified lower bound on its optimum; a plan it finds contradicts the claim.

A contradicted claim becomes an ``error`` row (no bound, the plan that refutes it named); a claim
neither contradicted nor proved becomes ``unconfirmed infeasible`` (no bound); only a proved one
stays ``infeasible`` with its certified ``+inf``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from ...core.status import SolutionStatus, TerminationCondition
from ..results import MethodResult, recheck

if TYPE_CHECKING:
    from ...problem.window import Window

#: Evaluations of the heuristic run that looks for a plan contradicting a claim (step 2).
CONFIRM_EVALUATIONS = 400
#: Branched boxes the proof (step 3) may take at most, beside the solver's own time limit.
CONFIRM_MAX_NODES = 20_000


@dataclass(frozen=True)
class Confirmation:
    """How far a solver's infeasibility claim was checked.

    Attributes
    ----------
    max_nodes, evaluations:
        The proof's node limit (its time limit is the solver's, an argument of
        :func:`confirm_infeasible`); the heuristic's evaluation budget (0: not run).
    seed:
        The heuristic's random seed (its draws come from ``numpy.random.default_rng(seed)``).
    """

    max_nodes: int | None = CONFIRM_MAX_NODES
    evaluations: int = CONFIRM_EVALUATIONS
    seed: int = 0


def claims_infeasible(row: MethodResult) -> bool:
    """Whether ``row`` says that no plan is feasible: an ``infeasible`` termination, or a
    certified bound of ``+inf``."""
    return row.proved_infeasible or (row.bound_certified and row.bound is not None
                                     and math.isinf(row.bound) and row.bound > 0)


def confirm_infeasible(window: Window, row: MethodResult, warm_start: NDArray[np.float64] | None = None,
                       time_limit_s: float = 10.0, check: Confirmation | None = None) -> MethodResult:
    """``row`` unchanged unless it claims infeasibility (:func:`claims_infeasible`); then the claim
    is contradicted (``error``), proved (``infeasible``, certified ``+inf``) or neither
    (``unconfirmed infeasible``, no bound), as the module docstring says. ``warm_start`` is a
    plan known to the caller (controls ``(U, H, 2)``); the proof runs for at most ``time_limit_s``
    (the solver's own limit, by every driver) and ``check``'s other limits.

    Every global solver's driver returns its row through this function (one call)."""
    if not claims_infeasible(row):
        return row
    check = check or Confirmation()
    plan = _known_plan(window, warm_start, check)
    if plan is not None:
        return refuted(row, *plan)
    from ..branch_bound import branch_and_bound

    proof, _ = branch_and_bound(window, time_limit_s, 0.0, None, max_nodes=check.max_nodes)
    if proof.has_plan and proof.objective is not None:
        return refuted(row, proof.objective, f"the branch and bound ({proof.nodes} boxes)")
    if proof.termination is TerminationCondition.INFEASIBLE:
        return replace(row, termination=TerminationCondition.INFEASIBLE, solution=SolutionStatus.NONE,
                       bound=math.inf, bound_certified=True, controls=None,
                       message=f"{row.message}; confirmed: the branch and bound proved that no box of "
                               f"controls holds a feasible plan of the window ({proof.nodes} boxes)")
    stopped = (TerminationCondition.INTERRUPTED if proof.termination is TerminationCondition.INTERRUPTED
               else TerminationCondition.UNCONFIRMED_INFEASIBLE)
    return replace(row, termination=stopped, solution=SolutionStatus.NONE, objective=None, bound=None,
                   bound_certified=False, controls=None,
                   message=f"{row.message}; {row.solver or 'the solver'} said infeasible, not confirmed: no "
                           f"plan contradicts it, and the branch and bound stopped ({proof.termination}, "
                           f"{proof.nodes} boxes) without proving every box infeasible; no bound is "
                           "certified")


def refuted(row: MethodResult, objective: float, who: str) -> MethodResult:
    """``row``'s infeasibility claim contradicted by a plan of ``who`` that the window's evaluator
    accepts (value ``objective``): an ``error`` row without a bound."""
    return replace(row, termination=TerminationCondition.ERROR, solution=SolutionStatus.NONE, objective=None,
                   bound=None, bound_certified=False, controls=None,
                   message=f"refuted: {row.solver or 'the solver'} said infeasible, but the window's "
                           f"evaluator accepts the plan of {who} ({objective:.9g}); reported as failed, no "
                           f"bound (it said: {row.termination}; {row.message})")


def _known_plan(window: Window, warm_start: NDArray[np.float64] | None,
                check: Confirmation) -> tuple[float, str] | None:
    """A plan the window's evaluator accepts, ``(objective, whose)``: the warm start, else the
    heuristic's (a short run); None if neither is accepted."""
    if warm_start is not None:
        verdict = recheck(window, np.asarray(warm_start, dtype=float))
        if verdict.feasible:
            return verdict.objective, "the warm start"
    if check.evaluations <= 0:
        return None
    from ...planning.nelder_mead import NelderMeadPlanner

    planner = NelderMeadPlanner(starts=2, max_evaluations=check.evaluations)
    found = planner.plan(window, np.random.default_rng(check.seed))
    if not found.feasible:
        return None
    verdict = recheck(window, found.controls)
    return (verdict.objective, f"a short heuristic run ({check.evaluations} evaluations, seed {check.seed})"
            ) if verdict.feasible else None


__all__ = ["CONFIRM_EVALUATIONS", "CONFIRM_MAX_NODES", "Confirmation", "claims_infeasible",
           "confirm_infeasible", "refuted"]
