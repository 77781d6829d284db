"""minlp-track: decentralized UAV tracking among buildings, and the exact MINLP (1)–(30) behind it."""

from .core.errors import ScenarioError
from .world.entities import Scenario
from .world.geometry import line_of_sight
from .world.scenario import default_scenario, load_scenario, scenario_from_dict

__all__ = [
    "Scenario",
    "ScenarioError",
    "default_scenario",
    "line_of_sight",
    "load_scenario",
    "scenario_from_dict",
]
__version__ = "0.1.0"
