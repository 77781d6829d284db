"""The global solvers as methods: SCIP (``scip``), MAiNGO (``maingo``) and Gurobi (``gurobi``) on
the window's tightened MINLP (:mod:`minlp_track.exact.solvers`), each started at the ``start``
plan, each with a certified dual bound. SCIP also flies the closed loop
(:class:`~minlp_track.methods.exact_planner.ExactPlanner`).

Their settings are the solver's own parameters: SCIP's (``{"limits/nodes": 100}``; default the
packaged ``scip.set``), MAiNGO's (over the driver's defaults, e.g. ``{"BAB_maxIterations": 100}``),
Gurobi's ``MIPGap`` and ``NodeLimit``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from .registry import Availability, Capability, MethodSpec, PlannerOptions, Request, distribution_version

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..planning.base import Planner
    from ..problem.window import Window

_KIND = Capability.PLAN | Capability.CERTIFIED_BOUND | Capability.WARM_START | Capability.TIME_LIMIT
_ANNOUNCE = "{short} (time limit {time_limit_s:g} s, started at the heuristic's plan)"


def _formulation_reason(window: Window) -> str | None:
    from ..exact.formulations.pyomo_literal import unsupported_reason

    return unsupported_reason(window)


def _scip(window: Window, request: Request) -> MethodResult:
    from ..exact.solvers.scip import solve_scip

    return solve_scip(window, request.time_limit_s, dict(request.settings) or None, warm_start=request.start,
                      heartbeat=request.heartbeat("SCIP"))


def _check_scip(settings: Mapping[str, Any]) -> None:
    from ..exact.solvers.options import check_scip_settings

    check_scip_settings(dict(settings))


def _scip_planner(options: PlannerOptions) -> Planner:
    from ..planning.nelder_mead import NelderMeadPlanner
    from .exact_planner import ExactPlanner

    return ExactPlanner("scip", options.time_limit_s,
                        heuristic=NelderMeadPlanner(starts=options.starts,
                                                    max_evaluations=options.evaluations))


def _maingo(window: Window, request: Request) -> MethodResult:
    from ..exact.solvers.maingo import solve_maingo

    return solve_maingo(window, request.time_limit_s, dict(request.settings) or None,
                        warm_start=request.start, heartbeat=request.heartbeat("MAiNGO"))


def _check_maingo(settings: Mapping[str, Any]) -> None:
    from ..exact.solvers.maingo import check_maingo_settings

    check_maingo_settings(dict(settings))


def _maingo_skip(window: Window) -> str | None:
    from ..exact.solvers.maingo import maingo_skip_reason

    return maingo_skip_reason(window)


def _gurobi(window: Window, request: Request) -> MethodResult:
    from ..exact.solvers.gurobi import solve_gurobi

    options = {_GUROBI_SETTINGS[k]: v for k, v in request.settings.items()}
    return solve_gurobi(window, request.time_limit_s, warm_start=request.start,
                        heartbeat=request.heartbeat("Gurobi"), **options)


#: Gurobi's settings: its parameter → the driver's argument.
_GUROBI_SETTINGS = {"MIPGap": "mip_gap", "NodeLimit": "node_limit"}


def _check_gurobi(settings: Mapping[str, Any]) -> None:
    for key, val in settings.items():
        if key not in _GUROBI_SETTINGS:
            raise ValueError(f"Gurobi setting {key!r}: the driver sets only {', '.join(_GUROBI_SETTINGS)}")
        kind: type = int if key == "NodeLimit" else float
        numeric = isinstance(val, int) if kind is int else isinstance(val, int | float)
        if isinstance(val, bool) or not numeric or not val > 0:
            raise ValueError(f"Gurobi setting {key!r} = {val!r}: must be a positive {kind.__name__}")


#: Gurobi 12 is the first to solve MINLPs with general nonlinear functions.
GUROBI_MAJOR = 12


def _gurobi_probe() -> Availability:
    """Gurobi 12 or later (its version read, not imported) and its licence: the pip package's
    size-limited one, or the licence ``GRB_LICENSE_FILE`` names, which only Gurobi can judge
    (checked by opening an environment in a child process)."""
    found = distribution_version("gurobipy") or "0"
    try:
        major = int(found.split(".")[0])
    except ValueError:
        major = 0
    if major < GUROBI_MAJOR:
        return Availability.missing(f"gurobipy {found} is too old: install it with `pip install gurobipy` "
                                    f"({GUROBI_MAJOR} or later)")
    licence = os.environ.get("GRB_LICENSE_FILE")
    if not licence:
        from ..exact.solvers.gurobi import SIZE_LIMITED_CONSTRAINTS, SIZE_LIMITED_VARIABLES

        return Availability.limited(f"the pip licence: models of at most {SIZE_LIMITED_VARIABLES} variables "
                                    f"and {SIZE_LIMITED_CONSTRAINTS} constraints (set GRB_LICENSE_FILE for a "
                                    "full licence)")
    from ..exact.solvers.gurobi import licence_problem

    problem = licence_problem(licence)
    return Availability.limited(problem) if problem else Availability.available()


SCIP = MethodSpec(
    name="scip", label="SCIP (tightened MINLP)", short="SCIP",
    capabilities=_KIND | Capability.FLIES_LOOP, run=_scip, planner=_scip_planner, solver="SCIP",
    summary="SCIP on the tightened MINLP through Pyomo (a plan and a certified dual bound)",
    requires=("pyomo", "pyscipopt"), distributions=("PySCIPOpt", "Pyomo"),
    install_hint="install it with `pip install pyscipopt`", check_settings=_check_scip,
    skip_reason=_formulation_reason, in_process=False,
    library_model="the tightened MINLP of NAME.relaxation.window.json (pyomo_literal tight=True: NAME.nl's "
                  "model plus the reach cuts, hidden measurements fixed to 0 and the objective's "
                  "determinants bounded below by the information bound; same optimum), not NAME.nl",
    announce=_ANNOUNCE.replace("{short}", "SCIP"))
MAINGO = MethodSpec(
    name="maingo", label="MAiNGO (tightened MINLP)", short="MAiNGO", capabilities=_KIND, run=_maingo,
    solver="MAiNGO",
    summary="MAiNGO on the tightened MINLP in reduced space (a plan and a certified dual bound)",
    requires=("pyomo", "maingopy"), distributions=("maingopy", "Pyomo"),
    install_hint="install it with `pip install 'minlp-track[maingo]'` (PyPI maingopy)",
    check_settings=_check_maingo, skip_reason=_maingo_skip, in_process=False,
    library_model="the tightened MINLP of NAME.relaxation.window.json with the explicit covariance "
                  "update in reduced space (minlp_track.exact.solvers.maingo; same optimum), not NAME.nl",
    announce=_ANNOUNCE.replace("{short}", "MAiNGO"))
GUROBI = MethodSpec(
    name="gurobi", label="Gurobi (tightened MINLP)", short="Gurobi", capabilities=_KIND, run=_gurobi,
    solver="Gurobi",
    summary="Gurobi on the tightened MINLP where the window fits its licence (a plan and a certified "
            "dual bound)",
    requires=("pyomo", "gurobipy"), distributions=("gurobipy", "Pyomo"),
    install_hint="install it with `pip install gurobipy` (12 or later)", probe=_gurobi_probe,
    check_settings=_check_gurobi,
    skip_reason=_formulation_reason, in_process=False, announce=_ANNOUNCE.replace("{short}", "Gurobi"))

SPECS = (SCIP, MAINGO, GUROBI)
