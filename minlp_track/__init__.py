"""minlp-track: decentralized UAV tracking among buildings, and the exact MINLP (1)–(30) behind it.

The public names below are loaded on first use (PEP 562 module ``__getattr__``), so that ``import
minlp_track`` imports nothing heavy — no numba kernels, Pyomo, CasADi or Dask — until a name that
needs them is used. Each is documented in the module that defines it; everything else is imported
from its module (the layers: ``core``, ``kernels``, ``world``, ``estimation``, ``problem``,
``planning``, ``exact``, ``loop``, ``studies``, ``plots``, ``interop``, ``cli``).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from .core.version import __version__

#: Each public name and the module that defines it.
_PUBLIC = {
    "Scenario": "minlp_track.world.entities",
    "ScenarioError": "minlp_track.core.errors",
    "default_scenario": "minlp_track.world.scenario",
    "load_scenario": "minlp_track.world.scenario",
    "scenario_from_dict": "minlp_track.world.scenario",
    "line_of_sight": "minlp_track.world.geometry",
    "Window": "minlp_track.problem.window",
    "load_window": "minlp_track.problem.window",
    "evaluate": "minlp_track.problem.objective",
    "NelderMeadPlanner": "minlp_track.planning.nelder_mead",
    "AimedPlanner": "minlp_track.planning.aimed",
    "information_bound": "minlp_track.exact.information_bound",
    "branch_and_bound": "minlp_track.exact.branch_bound",
    "solve_scip": "minlp_track.exact.solvers.scip",
    "window_at": "minlp_track.loop.simulation",
    "simulate": "minlp_track.loop.simulation",
    "run_gap": "minlp_track.studies.gap",
}

__all__ = [  # the names of _PUBLIC, spelled out for linters and ``from minlp_track import *``
    "AimedPlanner", "NelderMeadPlanner", "Scenario", "ScenarioError", "Window", "__version__",
    "branch_and_bound", "default_scenario", "evaluate", "information_bound", "line_of_sight",
    "load_scenario", "load_window", "run_gap", "scenario_from_dict", "simulate", "solve_scip",
    "window_at",
]


def __getattr__(name: str) -> Any:
    """The public ``name``, imported from its module on first use (then cached here)."""
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'minlp_track' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_PUBLIC})


if TYPE_CHECKING:  # what type checkers and editors see; at run time __getattr__ loads them
    from .core.errors import ScenarioError
    from .exact.branch_bound import branch_and_bound
    from .exact.information_bound import information_bound
    from .exact.solvers.scip import solve_scip
    from .loop.simulation import simulate, window_at
    from .planning.aimed import AimedPlanner
    from .planning.nelder_mead import NelderMeadPlanner
    from .problem.objective import evaluate
    from .problem.window import Window, load_window
    from .studies.gap import run_gap
    from .world.entities import Scenario
    from .world.geometry import line_of_sight
    from .world.scenario import default_scenario, load_scenario, scenario_from_dict
