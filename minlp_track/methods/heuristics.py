"""The heuristics as methods: the paper's multi-start Nelder–Mead (``heuristic``) and the aimed
planner (``aimed``), :mod:`minlp_track.planning`.

Their settings are the planner's own parameters (``{"starts": 4, "max_evaluations": 400}``); a
``start`` becomes every UAV's warm start (the plan it last shared, which each planner evaluates
first, so the plan returned is never worse); the seed draws their random starts.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from .registry import Capability, MethodSpec, PlannerOptions, Request

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window

_KIND = Capability.PLAN | Capability.LOCAL_VALUE | Capability.WARM_START | Capability.FLIES_LOOP
AIMED_NAME = "aimed planner (Nelder-Mead from aimed starts, polished per UAV)"


def _planner_class(name: str) -> type:
    if name == "heuristic":
        from ..planning.nelder_mead import NelderMeadPlanner

        return NelderMeadPlanner
    from ..planning.aimed import AimedPlanner

    return AimedPlanner


def _checker(name: str) -> Any:
    def check(settings: Mapping[str, Any]) -> None:
        """Settings are the planner's parameters: an unknown one, or ``name``, is refused by name."""
        cls = _planner_class(name)
        fields = {f.name for f in dataclasses.fields(cls)} - {"name"}
        unknown = [k for k in settings if k not in fields]
        if unknown:
            raise ValueError(f"{name} setting {unknown[0]!r}: not a parameter of {cls.__name__} "
                             f"(its parameters: {', '.join(sorted(fields))})")
        cls(**settings)  # its own checks of the values

    return check


def with_start(window: Window, start: Any) -> Window:
    """``window`` with ``start`` ``(U, H, 2)`` as every UAV's warm start (``prior_controls``)."""
    import numpy as np

    plan = np.asarray(start, dtype=float)
    uavs = tuple(replace(u, prior_controls=tuple((float(s), float(d)) for s, d in plan[a]))
                 for a, u in enumerate(window.uavs))
    return replace(window, uavs=uavs)


def _runner(name: str, label: str) -> Any:
    def run(window: Window, request: Request) -> MethodResult:
        import numpy as np

        from ..exact.results import from_plan

        planner = _planner_class(name)(**request.settings)
        if request.start is not None:
            window = with_start(window, request.start)
        return from_plan(planner.plan(window, np.random.default_rng(request.seed)), label)

    return run


def _heuristic_planner(options: PlannerOptions) -> Planner:
    from ..planning.nelder_mead import NelderMeadPlanner

    return NelderMeadPlanner(starts=options.starts, max_evaluations=options.evaluations)


def _aimed_planner(options: PlannerOptions) -> Planner:
    from ..planning.aimed import AimedPlanner

    return AimedPlanner(starts=options.starts, max_evaluations=options.evaluations)


#: The heuristic's row name (:data:`minlp_track.exact.results.HEURISTIC_NAME`, which a test holds
#: equal; written out here so that listing the methods loads no model code).
HEURISTIC_LABEL = "heuristic (multi-start Nelder-Mead)"


HEURISTIC = MethodSpec(
    name="heuristic", label=HEURISTIC_LABEL, short="heuristic",
    capabilities=_KIND | Capability.GIVES_START, run=_runner("heuristic", HEURISTIC_LABEL),
    summary="the paper's multi-start Nelder-Mead on the controls (a plan, no bound)",
    check_settings=_checker("heuristic"), planner=_heuristic_planner, announce="heuristic")
AIMED = MethodSpec(
    name="aimed", label=AIMED_NAME, short="aimed planner", capabilities=_KIND,
    run=_runner("aimed", AIMED_NAME),
    summary="Nelder-Mead from starts aimed at the targets, polished per UAV (a plan, no bound)",
    check_settings=_checker("aimed"), planner=_aimed_planner, announce="aimed planner")

SPECS = (HEURISTIC, AIMED)
