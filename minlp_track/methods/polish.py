"""The polish as a method (``polish``): Ipopt on the smooth piece of the window around a start plan
(:mod:`minlp_track.exact.polish`), re-checked by the evaluator — a local value, never a bound. In a
report it polishes the heuristic's plan (and, when better, its plan starts the exact methods); in
the closed loop it is :class:`~minlp_track.exact.polish.PolishPlanner`.

The aimed planner polished (``aimed-polish``): :class:`~minlp_track.exact.polish.PolishPlanner`
around :class:`~minlp_track.planning.aimed.AimedPlanner` — the aimed planner's plan (its starts
aimed at the targets find the measurements the paper's heuristic misses), then Ipopt on the smooth
piece around it (which moves the plan within the measurements it takes); the evaluator keeps the
better of the two, so it is never worse than the aimed planner on the same random stream. Its
settings are the aimed planner's parameters; in a report it starts from the best plan so far
(the aimed planner's warm start), and runs at most :data:`POLISH_TIME_CAP_S`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from .registry import Capability, MethodSpec, PlannerOptions, Request

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window

#: The longest a report lets the polish run (s).
POLISH_TIME_CAP_S = 30.0
#: The polish's solver column (:data:`minlp_track.exact.polish.POLISH_SOLVER`, written out here so
#: that listing the methods loads no solver code).
POLISH_SOLVER = "Ipopt (bundled with CasADi)"


def _polish(window: Window, request: Request) -> MethodResult:
    from ..exact.polish import polish_row

    assert request.start is not None  # (NEEDS_START: the contract gives it one)
    return polish_row(window, request.start, request.time_limit_s)


def _polish_planner(options: PlannerOptions) -> Planner:
    from ..exact.polish import PolishPlanner
    from ..planning.nelder_mead import NelderMeadPlanner

    return PolishPlanner(NelderMeadPlanner(starts=options.starts, max_evaluations=options.evaluations),
                         options.time_limit_s)


def _aimed_polish_planner_of(settings: Mapping[str, Any], time_limit_s: float) -> Planner:
    from ..exact.polish import PolishPlanner
    from ..planning.aimed import AimedPlanner

    return PolishPlanner(AimedPlanner(**settings), time_limit_s, name="aimed-polish",
                         first_label="aimed planner")


def _aimed_polish(window: Window, request: Request) -> MethodResult:
    import numpy as np

    from ..exact.results import from_plan
    from .heuristics import with_start

    planner = _aimed_polish_planner_of(request.settings, request.time_limit_s)
    if request.start is not None:
        window = with_start(window, request.start)
    res = planner.plan(window, np.random.default_rng(request.seed))
    row = from_plan(res, AIMED_POLISH_LABEL)
    note = f"{row.message}; {res.message}" if res.message else row.message
    return replace(row, solver=POLISH_SOLVER, message=note)


def _aimed_polish_planner(options: PlannerOptions) -> Planner:
    return _aimed_polish_planner_of({"starts": options.starts, "max_evaluations": options.evaluations},
                                    options.time_limit_s)


def _check_aimed_polish(settings: Mapping[str, Any]) -> None:
    """Its settings are the aimed planner's parameters (an unknown one refused by name)."""
    from .heuristics import AIMED

    assert AIMED.check_settings is not None
    AIMED.check_settings(settings)


POLISH = MethodSpec(
    name="polish", label="heuristic + Ipopt polish (local, CasADi native)", short="polish",
    capabilities=(Capability.PLAN | Capability.LOCAL_VALUE | Capability.NEEDS_START | Capability.WARM_START
                  | Capability.GIVES_START | Capability.TIME_LIMIT | Capability.FLIES_LOOP),
    run=_polish, planner=_polish_planner, solver=POLISH_SOLVER,
    summary="the start plan polished by Ipopt on the smooth piece around it (native CasADi; a local value)",
    requires=("casadi",), distributions=("casadi",), install_hint="install it with `pip install casadi`",
    time_cap_s=POLISH_TIME_CAP_S, announce="Ipopt polish of the heuristic's plan (local)")

#: The aimed planner polished: its row's name in a gap report.
AIMED_POLISH_LABEL = "aimed planner + Ipopt polish (local, CasADi native)"
AIMED_POLISH = MethodSpec(
    name="aimed-polish", label=AIMED_POLISH_LABEL, short="aimed + polish",
    capabilities=(Capability.PLAN | Capability.LOCAL_VALUE | Capability.WARM_START | Capability.TIME_LIMIT
                  | Capability.FLIES_LOOP),
    run=_aimed_polish, planner=_aimed_polish_planner, solver=POLISH_SOLVER,
    summary="the aimed planner's plan polished by Ipopt (native CasADi; the better of the two; local)",
    requires=("casadi",), distributions=("casadi",), install_hint="install it with `pip install casadi`",
    check_settings=_check_aimed_polish, time_cap_s=POLISH_TIME_CAP_S,
    announce="aimed planner + Ipopt polish (local)")

SPECS = (POLISH, AIMED_POLISH)
