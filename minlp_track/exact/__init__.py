"""Exact methods for one window: formulations, drivers, certified bounds, and the closed-loop
adapter — one layer above the model (:mod:`minlp_track.window`, :mod:`minlp_track.objective`).

Layers, lowest first (each imports only those above it in this list, none imports this package):

==============================================  ========================================================
:mod:`minlp_track.status`                       the status vocabulary (why it stopped; what came back)
:mod:`~minlp_track.exact.results`               :class:`MethodResult`, the gap formula, the re-check
:mod:`~minlp_track.exact.deadline`              hard time limits: solver calls in a child, killed when late
:mod:`~minlp_track.exact.options`               solver option files (``.set``, ``.opt``)
:mod:`~minlp_track.exact.shadows`               the shadow test (where no plan can see a target)
:mod:`~minlp_track.exact.information_bound`     a cheap certified bound
:mod:`~minlp_track.exact.formulations`          the Pyomo transcription of (1)–(30), literal and tightened
:mod:`~minlp_track.exact.branch_bound`          certified branch and bound on the controls
:mod:`~minlp_track.exact.confirm`               a global solver's "infeasible" checked before it counts
:mod:`~minlp_track.exact.scip`                  SCIP (global, certified dual bound)
:mod:`~minlp_track.exact.casadi_local`          Ipopt and Bonmin through CasADi (local: never a bound)
:mod:`~minlp_track.exact.planner`               :class:`ExactPlanner`, an exact method in the closed loop
==============================================  ========================================================
"""

from ..errors import SolverMissingError
from ..status import SolutionStatus, TerminationCondition
from .branch_bound import BranchBoundTrace, branch_and_bound
from .casadi_local import solve_casadi
from .information_bound import BoundResult, information_bound
from .options import read_ipopt_options, read_scip_settings
from .planner import EXACT_METHODS, ExactPlanner
from .results import MethodResult, from_plan, relative_gap
from .scip import solve_scip

__all__ = [
    "EXACT_METHODS", "BoundResult", "BranchBoundTrace", "ExactPlanner", "MethodResult",
    "SolutionStatus", "SolverMissingError", "TerminationCondition", "branch_and_bound",
    "from_plan", "information_bound", "read_ipopt_options", "read_scip_settings",
    "relative_gap", "solve_casadi", "solve_scip",
]
