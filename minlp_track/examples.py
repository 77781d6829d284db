"""Reproducible windows for tests, benchmarks and the documentation's examples.

Neither is used by the library itself: they are fixtures, kept in one module above the closed
loop (:func:`synthetic_window` builds its window with the loop's own window builder).

- :func:`synthetic_window` — a window at the scenario file's starts with every target known at
  its true state, without running the loop;
- :func:`hidden_window` — a window whose optimum is known analytically (nothing can be measured
  from any reachable point).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .estimation.tracking import Track
from .exact.shadows import sight_possible
from .loop.simulation import LoopOptions, build_window
from .problem.window import Window
from .world.dynamics import initial_uav_states, targets_at
from .world.entities import Scenario


def synthetic_window(
    scenario: Scenario, n_uavs: int = 1, step: int = 5, options: LoopOptions | None = None,
    position_std_m: tuple[float, float] = (20.0, 17.3), velocity_std_mps: tuple[float, float] = (5.5, 4.5),
) -> Window:
    """A reproducible window without running the loop, for tests and benchmarks.

    The first ``n_uavs`` UAVs at their file starts are all in the window (whatever their
    distance), and UAV 0's picture holds every target at its true state at ``step`` with a
    diagonal covariance of the given standard deviations.
    """
    states = initial_uav_states(scenario, n_uavs)
    pos, vel = targets_at(scenario, step * scenario.time.dt_s)
    var = np.array([*position_std_m, *velocity_std_mps]) ** 2
    tracks = {j: Track(j, np.concatenate([pos[j], vel[j]]), np.diag(var), step)
              for j in range(len(scenario.targets))}
    return build_window(scenario, step, 0, list(range(n_uavs)), states, tracks, {}, {},
                        options or LoopOptions())


def hidden_window(window: Window, building: int = 0, clearance_m: float = 60.0) -> Window:
    """``window`` with its first UAV moved behind ``building`` as seen from the first target's
    predicted position at step 1, heading away from it, ``clearance_m`` beyond the building's
    far corner: a window whose optimum is known analytically when every reachable point stays
    in the shadow — nothing can be measured, so every plan's objective is the no-information
    objective. Raises ``ValueError`` when the move does not hide every (UAV, step, target) (the
    test that makes the optimum known: :func:`sight_possible`)."""
    fp = np.asarray(window.buildings[building].footprint_m, dtype=float)
    centre, target = fp.mean(axis=0), window.predicted_xyz[0, 1, :2]
    away = (centre - target) / np.linalg.norm(centre - target)
    start = centre + away * (np.abs(fp - centre).max() + clearance_m)
    uav = replace(window.uavs[0], xy_m=(float(start[0]), float(start[1])),
                  heading_rad=float(np.arctan2(away[1], away[0])))
    out = replace(window, uavs=(uav, *window.uavs[1:]))
    if sight_possible(out).any():
        raise ValueError(f"hidden_window: with clearance {clearance_m:g} m behind building {building}, "
                         "some reachable point still sees a target")
    return out
