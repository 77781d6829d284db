from __future__ import annotations

import copy
import tomllib
from collections.abc import Callable
from typing import Any

import pytest
from hypothesis import HealthCheck, settings

from minlp_track import Scenario, default_scenario, scenario_from_dict
from minlp_track.scenario import default_scenario_text

settings.register_profile(
    "ci", max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("ci")


@pytest.fixture(scope="session")
def scenario() -> Scenario:
    return default_scenario()


@pytest.fixture
def scenario_dict() -> dict[str, Any]:
    return tomllib.loads(default_scenario_text())


def modified(mutate: Callable[[dict[str, Any]], None]) -> dict[str, Any]:
    data = copy.deepcopy(tomllib.loads(default_scenario_text()))
    mutate(data)
    return data


def build(mutate: Callable[[dict[str, Any]], None]) -> Scenario:
    return scenario_from_dict(modified(mutate))


def make_window(scenario: Scenario, n_uavs: int = 1, step: int = 5, horizon: int | None = None,
                **options: Any):
    """A window of the first n UAVs (all in it), every target tracked near its true state."""
    import numpy as np

    from minlp_track.dynamics import initial_uav_states, targets_at
    from minlp_track.simulation import LoopOptions, build_window
    from minlp_track.tracking import Track

    states = initial_uav_states(scenario, n_uavs)
    pos, vel = targets_at(scenario, step * scenario.time.dt_s)
    tracks = {j: Track(j, np.concatenate([pos[j], vel[j]]), np.diag([400.0, 300.0, 30.0, 20.0]), step)
              for j in range(len(scenario.targets))}
    return build_window(scenario, step, 0, list(range(n_uavs)), states, tracks, {}, {},
                        LoopOptions(horizon_steps=horizon, **options))
