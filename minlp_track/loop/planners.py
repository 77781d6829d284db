"""The planners by name: what ``--planner`` (``simulate``, ``experiment``, ``census``) accepts.

Above both :mod:`minlp_track.planning` (the heuristics) and :mod:`minlp_track.exact` (the exact
methods, which plan with a heuristic's warm start), so that neither imports the other's caller.
"""

from __future__ import annotations

from ..planning.aimed import AimedPlanner
from ..planning.base import Planner
from ..planning.nelder_mead import NelderMeadPlanner

#: The exact methods that can fly the closed loop (:class:`~minlp_track.exact.loop_planner.ExactPlanner`,
#: whose :data:`~minlp_track.exact.loop_planner.EXACT_METHODS` are the same names; named here too so
#: that the command line knows them without loading the solver layer).
EXACT_PLANNERS = ("scip", "bnb")

#: The planners the closed loop can fly: the paper's heuristic, the aimed planner
#: (:class:`~minlp_track.planning.aimed.AimedPlanner`), the heuristic polished by Ipopt
#: (:class:`~minlp_track.exact.polish.PolishPlanner`), and the exact methods (SCIP, the branch
#: and bound), each warm-started with the heuristic.
PLANNER_NAMES = ("heuristic", "aimed", "polish", *EXACT_PLANNERS)


def make_planner(name: str, starts: int = 8, evaluations: int = 1200,
                 exact_time_limit_s: float = 10.0) -> Planner:
    """The planner called ``name`` (:data:`PLANNER_NAMES`) with the heuristic's ``starts`` and
    ``evaluations`` (per plan) and, for an exact method or the polish, its time limit per plan."""
    if name not in PLANNER_NAMES:
        raise ValueError(f"planner = {name!r}: must be one of {', '.join(PLANNER_NAMES)}")
    heuristic = NelderMeadPlanner(starts=starts, max_evaluations=evaluations)
    if name == "heuristic":
        return heuristic
    if name == "aimed":
        return AimedPlanner(starts=starts, max_evaluations=evaluations)
    if name == "polish":
        from ..exact.polish import PolishPlanner  # imported when needed: it loads CasADi

        return PolishPlanner(heuristic, exact_time_limit_s)
    from ..exact.loop_planner import ExactPlanner  # imported when needed: it loads the solver layer

    return ExactPlanner(name, exact_time_limit_s, heuristic=heuristic)
