"""The status vocabulary of every method: why it stopped, and what came back.

Two enumerations keep *why a method stopped* apart from *what came back*, as Pyomo's
``contrib.solver.common.results`` does:

* :class:`TerminationCondition` — optimal (proved), converged (a local method's criteria met),
  a limit (gap, time, node, iteration, evaluation, memory), interrupted, infeasible (proved),
  unconfirmed infeasible (a global solver's claim neither proved nor contradicted), locally
  infeasible (a local method's verdict, no proof), completed (a direct computation), error,
  unknown.
* :class:`SolutionStatus` — none (no plan), infeasible (a plan came back but the window's
  evaluator rejects it), feasible (the evaluator accepts it), optimal (accepted, and proved
  globally optimal).

Both are :class:`enum.StrEnum`, so tables and JSON keep their words. What a backend says is
mapped by one table in each backend's own module
(:data:`~minlp_track.exact.solvers.scip.SCIP_TERMINATION`,
:data:`~minlp_track.exact.solvers.casadi_local.IPOPT_TERMINATION` and
:data:`~minlp_track.exact.solvers.casadi_local.BONMIN_TERMINATION`,
:data:`~minlp_track.exact.solvers.maingo.MAINGO_TERMINATION`,
:data:`~minlp_track.exact.solvers.gurobi.GUROBI_TERMINATION`); a word a table lacks maps to
``unknown`` (:func:`termination_from`) and the drivers keep the backend's own word in their
message. Our own methods (the branch and bound, the heuristic, the information bound) emit the
enumerations directly.

This module imports nothing of the package, so every layer (planners, drivers, reports) can use it.
"""

from __future__ import annotations

from collections.abc import Mapping
from enum import StrEnum


class TerminationCondition(StrEnum):
    """Why a method stopped."""

    OPTIMAL = "optimal"
    """Proved globally optimal: every part of the search space is pruned (or, for SCIP, its gap
    closed to its own tolerance)."""
    CONVERGED = "converged"
    """A local method met its convergence criteria: a local optimum at best, nothing proved."""
    GAP_LIMIT = "gap limit"
    """The certified gap reached the requested tolerance."""
    TIME_LIMIT = "time limit"
    NODE_LIMIT = "node limit"
    ITERATION_LIMIT = "iteration limit"
    EVALUATION_LIMIT = "evaluation limit"
    """The heuristic spent its evaluation budget (its normal way to stop)."""
    MEMORY_LIMIT = "memory limit"
    INTERRUPTED = "interrupted"
    """Ctrl-C (or the solver's user interrupt): what was found so far is reported."""
    INFEASIBLE = "infeasible"
    """Proved: no plan satisfies the model's constraints (a global solver's claim is confirmed
    first: :mod:`minlp_track.exact.solvers.confirm`)."""
    UNCONFIRMED_INFEASIBLE = "unconfirmed infeasible"
    """A global solver said infeasible, no known plan contradicts it, but it is not proved either
    (:func:`minlp_track.exact.solvers.confirm.confirm_infeasible`): no bound is certified."""
    LOCALLY_INFEASIBLE = "locally infeasible"
    """A local method converged to a point of local infeasibility: no proof of anything."""
    COMPLETED = "completed"
    """A direct computation that always finishes (the information bound)."""
    ERROR = "error"
    SKIPPED = "skipped"
    """The method did not run on this input (e.g. a window beyond a solver licence's size limit);
    the record's message says why."""
    UNKNOWN = "unknown"
    """The backend said something its table lacks (its word is in the message)."""

    @property
    def is_limit(self) -> bool:
        """Stopped by a limit the user set (or a default one), not by a proof or convergence."""
        return self in _LIMITS


_LIMITS = frozenset({TerminationCondition.GAP_LIMIT, TerminationCondition.TIME_LIMIT,
                     TerminationCondition.NODE_LIMIT, TerminationCondition.ITERATION_LIMIT,
                     TerminationCondition.EVALUATION_LIMIT, TerminationCondition.MEMORY_LIMIT})


class SolutionStatus(StrEnum):
    """What came back, *as re-checked by the window's evaluator*."""

    NONE = "none"
    """No plan."""
    INFEASIBLE = "infeasible"
    """A plan came back, but the window's evaluator rejects it (see the record's message)."""
    FEASIBLE = "feasible"
    """The evaluator accepts the plan."""
    OPTIMAL = "optimal"
    """The evaluator accepts the plan and the method proved it globally optimal."""

    @property
    def has_plan(self) -> bool:
        """A plan the evaluator accepts."""
        return self in (SolutionStatus.FEASIBLE, SolutionStatus.OPTIMAL)


def termination_from(table: Mapping[str, TerminationCondition], word: str) -> TerminationCondition:
    """The termination a backend's ``word`` means by its ``table``; ``unknown`` if it lacks it."""
    return table.get(word, TerminationCondition.UNKNOWN)
