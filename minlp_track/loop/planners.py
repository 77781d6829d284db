"""The planners by name: what ``--planner`` (``simulate``, ``experiment``, ``census``) accepts.

The names are the registry's methods that fly the closed loop
(:attr:`~minlp_track.methods.registry.Capability.FLIES_LOOP`, :mod:`minlp_track.methods.registry`):
the paper's heuristic, the aimed planner (:class:`~minlp_track.planning.aimed.AimedPlanner`), the
heuristic polished by Ipopt (:class:`~minlp_track.exact.polish.PolishPlanner`), and the exact
methods (the branch and bound, SCIP) behind the heuristic's warm start
(:class:`~minlp_track.methods.exact_planner.ExactPlanner`). Each makes its own planner; none is
loaded before it is asked for.

Any other name is an outside planner (:mod:`minlp_track.loop.plugins`): ``module:attribute`` or
an entry point of the group ``minlp_track.planners``, checked against the
:class:`~minlp_track.planning.base.Planner` protocol when it is made, its answers checked and
re-evaluated in the loop.
"""

from __future__ import annotations

from ..methods import registry
from ..methods.registry import Capability, PlannerOptions
from ..planning.base import Planner
from . import plugins


def planner_names() -> tuple[str, ...]:
    """The planners the closed loop can fly now, in the registry's order (a method registered from
    outside the package with :attr:`~minlp_track.methods.registry.Capability.FLIES_LOOP` too)."""
    return tuple(s.name for s in registry.specs(Capability.FLIES_LOOP))


#: The built-in planners the closed loop can fly (``--planner``'s choices).
PLANNER_NAMES = planner_names()
#: The exact methods among them (a certified bound behind the heuristic's warm start).
EXACT_PLANNERS = tuple(s.name for s in registry.specs(Capability.FLIES_LOOP | Capability.CERTIFIED_BOUND))
#: Those of them that take a time limit per plan (``--exact-time-limit``).
TIMED_PLANNERS = tuple(s.name for s in registry.specs(Capability.FLIES_LOOP | Capability.TIME_LIMIT))


def make_planner(name: str, starts: int = 8, evaluations: int = 1200,
                 exact_time_limit_s: float = 10.0, plan_time_limit_s: float | None = None) -> Planner:
    """The planner called ``name`` (:func:`planner_names`) with the heuristic's ``starts`` and
    ``evaluations`` (per plan) and, for a planner of :data:`TIMED_PLANNERS`, its time limit per plan;
    an outside planner (``module:attribute`` or an entry point's name, :mod:`~minlp_track.loop.plugins`)
    is made as it says, wrapped in :class:`~minlp_track.loop.plugins.PluginPlanner` with the time
    limit per plan ``plan_time_limit_s`` (None: none; the registry's planners have theirs). A
    :class:`~minlp_track.loop.plugins.PlannerLoadError` (a :class:`ValueError`, ``planner = 'name':
    ...``) says why a name gives no planner."""
    names = planner_names()
    if name not in names:
        if plugins.is_outside_name(name):
            return plugins.make_plugin(name, plan_time_limit_s)
        raise plugins.PlannerLoadError(name, planner_rule())
    factory = registry.get(name).planner
    assert factory is not None  # (every FLIES_LOOP method has one: MethodSpec checks)
    return factory(PlannerOptions(starts=starts, evaluations=evaluations, time_limit_s=exact_time_limit_s))


def is_planner_name(name: str) -> bool:
    """Whether ``name`` may name a planner (a registry planner, ``module:attribute``, an entry
    point's name); whether it gives one, :func:`make_planner` says (it imports the module)."""
    return name in planner_names() or plugins.is_outside_name(name)


def planner_rule() -> str:
    """What a planner's name must be, in words (the errors of the specs)."""
    installed = ", ".join(plugins.entry_points()) or "none installed"
    return (f"must be one of {', '.join(planner_names())}, module:attribute, or an entry point of "
            f"{plugins.ENTRY_POINT_GROUP} ({installed})")


def planner_source(name: str) -> plugins.PlannerSource | None:
    """Where the outside planner ``name`` comes from (None for a registry planner); it is made
    once, as a check (:class:`~minlp_track.loop.plugins.PlannerLoadError` if it cannot be)."""
    return None if name in planner_names() else plugins.describe(name)


def is_outside(name: str) -> bool:
    """Whether ``name`` names an outside planner (not one of the registry's)."""
    return name not in planner_names() and plugins.is_outside_name(name)
