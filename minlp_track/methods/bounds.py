"""The toolkit's own certified bounds as methods: the information bound (``information``,
:mod:`minlp_track.exact.information_bound`) and the branch and bound on the controls (``bnb``,
:mod:`minlp_track.exact.branch_bound`), which also flies the closed loop
(:class:`~minlp_track.methods.exact_planner.ExactPlanner`)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from .registry import Capability, MethodSpec, PlannerOptions, Request

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window


def _information(window: Window, request: Request) -> MethodResult:
    from ..exact.information_bound import information_bound
    from ..exact.results import from_bound

    ib = information_bound(window)
    return from_bound(ib.name, ib.bound, ib.certified, ib.wall_s, ib.note)


#: How often the branch and bound's progress is reported (s).
PROGRESS_EVERY_S = 10.0


def _branch_and_bound(window: Window, request: Request) -> MethodResult:
    """The branch and bound, stopping at ``gap_tol`` or ``node_limit``; with ``progress`` its
    incumbent, bound and open boxes every :data:`PROGRESS_EVERY_S`."""
    from ..exact.branch_bound import branch_and_bound
    from ..exact.results import relative_gap

    last = [0.0]

    def report(wall: float, incumbent: float, bound: float, n_open: int) -> None:
        if wall - last[0] >= PROGRESS_EVERY_S:
            last[0] = wall
            g = relative_gap(incumbent, bound) if math.isfinite(incumbent) else None
            request.say(f"  {wall:.0f} s: incumbent {incumbent:.6g}, bound {bound:.6g}, gap "
                        f"{'-' if g is None else f'{100 * g:.2f} %'}, {n_open} open boxes")

    return branch_and_bound(window, request.time_limit_s, request.gap_tol, request.start,
                            max_nodes=request.node_limit,
                            progress=report if request.progress is not None else None)[0]


def _bnb_planner(options: PlannerOptions) -> Planner:
    from ..planning.nelder_mead import NelderMeadPlanner
    from .exact_planner import ExactPlanner

    return ExactPlanner("bnb", options.time_limit_s,
                        heuristic=NelderMeadPlanner(starts=options.starts,
                                                    max_evaluations=options.evaluations))


INFORMATION = MethodSpec(
    name="information", label="information bound", short="information bound",
    capabilities=Capability.CERTIFIED_BOUND, run=_information,
    summary="every UAV seeing every target from its nearest reachable range, unless proved hidden "
            "(a certified bound, no plan; milliseconds)",
    library_model="NAME.relaxation.window.json: the information bound on the evaluator's covariances "
                  "(minlp_track.exact.information_bound), no MINLP",
    announce="information bound")
BRANCH_AND_BOUND = MethodSpec(
    name="bnb", label="branch and bound on the controls", short="branch and bound",
    capabilities=(Capability.PLAN | Capability.CERTIFIED_BOUND | Capability.WARM_START | Capability.NODE_LIMIT
                  | Capability.TIME_LIMIT | Capability.FLIES_LOOP),
    run=_branch_and_bound, planner=_bnb_planner,
    summary="spatial branch and bound on the controls through the window's evaluator (a plan and a "
            "certified bound)",
    library_model="NAME.relaxation.window.json through the window's evaluator: minlp-track's branch and "
                  "bound on the controls (minlp_track.exact.branch_bound), no MINLP",
    announce="branch and bound on the controls (time limit {time_limit_s:g} s, gap tolerance {gap_pct:g} %)")

SPECS = (INFORMATION, BRANCH_AND_BOUND)
