"""The polish as a method (``polish``): Ipopt on the smooth piece of the window around a start plan
(:mod:`minlp_track.exact.polish`), re-checked by the evaluator — a local value, never a bound. In a
report it polishes the heuristic's plan (and, when better, its plan starts the exact methods); in
the closed loop it is :class:`~minlp_track.exact.polish.PolishPlanner`."""

from __future__ import annotations

from typing import TYPE_CHECKING

from .registry import Capability, MethodSpec, PlannerOptions, Request

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window

#: The longest a report lets the polish run (s).
POLISH_TIME_CAP_S = 30.0


def _polish(window: Window, request: Request) -> MethodResult:
    from ..exact.polish import polish_row

    assert request.start is not None  # (NEEDS_START: the contract gives it one)
    return polish_row(window, request.start, request.time_limit_s)


def _polish_planner(options: PlannerOptions) -> Planner:
    from ..exact.polish import PolishPlanner
    from ..planning.nelder_mead import NelderMeadPlanner

    return PolishPlanner(NelderMeadPlanner(starts=options.starts, max_evaluations=options.evaluations),
                         options.time_limit_s)


POLISH = MethodSpec(
    name="polish", label="heuristic + Ipopt polish (local, CasADi native)", short="polish",
    capabilities=(Capability.PLAN | Capability.LOCAL_VALUE | Capability.NEEDS_START | Capability.WARM_START
                  | Capability.GIVES_START | Capability.TIME_LIMIT | Capability.FLIES_LOOP),
    run=_polish, planner=_polish_planner, solver="Ipopt (bundled with CasADi)",
    summary="the start plan polished by Ipopt on the smooth piece around it (native CasADi; a local value)",
    requires=("casadi",), distributions=("casadi",), install_hint="install it with `pip install casadi`",
    time_cap_s=POLISH_TIME_CAP_S, announce="Ipopt polish of the heuristic's plan (local)")

SPECS = (POLISH,)
