r"""Motion: Dubins UAVs (3)–(6) and ground targets on their routes.

UAV discretisation (a documented choice, see ``docs/model.md``)
-----------------------------------------------------------------
Over one step of length :math:`\Delta t` the control is held: speed :math:`S` and heading change
:math:`\delta` (so the turn rate is :math:`\dot\theta = \delta/\Delta t`, and (5)
:math:`|\dot\theta| \le \Omega` becomes :math:`|\delta| \le \Omega\Delta t`). Integrating (3)–(4)
exactly along the resulting circular arc gives

.. math::

   x^+ = x + S\Delta t\,\mathrm{sinc}(\delta/2)\cos(\theta + \delta/2), \qquad
   y^+ = y + S\Delta t\,\mathrm{sinc}(\delta/2)\sin(\theta + \delta/2), \qquad
   \theta^+ = \theta + \delta,

with :math:`\mathrm{sinc}(u) = \sin(u)/u`, which is smooth through :math:`\delta = 0` (a straight
leg). The heading is *unwrapped* (not confined to :math:`[-\pi, \pi]`): the literal bound (28)
combined with (5) would forbid turning through :math:`\pm\pi`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kernels import dynamics as kdyn
from .entities import Building, Point, Scenario, Target, Uav
from .geometry import inflate_footprint, inside_buildings, packed_footprints


@dataclass(frozen=True)
class UavState:
    """Position at the UAV's fixed altitude, unwrapped heading and current speed."""

    xy_m: tuple[float, float]
    heading_rad: float
    speed_mps: float

    def xyz(self, altitude_m: float) -> NDArray[np.float64]:
        return np.array([self.xy_m[0], self.xy_m[1], altitude_m])


def arc_displacement(
    heading: ArrayLike, speed: ArrayLike, dheading: ArrayLike, dt_s: float, fraction: ArrayLike = 1.0
) -> NDArray[np.float64]:
    """Displacement ``(..., 2)`` after ``fraction`` of a step along the exact arc (broadcasts;
    compiled: :func:`minlp_track.kernels.dynamics.arc_offset`)."""
    args = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (heading, speed, dheading, fraction)))
    shape = args[0].shape
    flat = [np.ascontiguousarray(x.reshape(-1)) for x in args]
    return kdyn.arc_offsets(flat[0], flat[1], flat[2], float(dt_s), flat[3]).reshape(*shape, 2)


def dubins_step(
    xy: ArrayLike, heading: ArrayLike, speed: ArrayLike, dheading: ArrayLike, dt_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """One exact-arc Dubins step, vectorised: returns ``(xy_next (..., 2), heading_next (...))``."""
    xy = np.asarray(xy, dtype=float)
    th = np.asarray(heading, dtype=float)
    return xy + arc_displacement(th, speed, dheading, dt_s), th + np.asarray(dheading, dtype=float)


def rollout_arrays(
    xy0: ArrayLike, heading0: ArrayLike, speeds: ArrayLike, dheadings: ArrayLike, dt_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Positions ``(..., H+1, 2)`` and headings ``(..., H+1)`` from controls ``(..., H)``.

    ``xy0 (..., 2)`` and ``heading0 (...)`` broadcast against the controls' leading axes; index 0
    of the result is the start. Compiled (:func:`minlp_track.kernels.dynamics.rollout_row`, the
    evaluator's own rollout): headings are running sums of the heading changes, positions
    running sums of exact-arc displacements.
    """
    s, d = np.broadcast_arrays(np.asarray(speeds, dtype=float), np.asarray(dheadings, dtype=float))
    lead = np.broadcast_shapes(s.shape[:-1], np.shape(heading0), np.shape(xy0)[:-1])
    n_h = s.shape[-1]
    s = np.ascontiguousarray(np.broadcast_to(s, (*lead, n_h)).reshape(-1, n_h))
    d = np.ascontiguousarray(np.broadcast_to(d, (*lead, n_h)).reshape(-1, n_h))
    th0 = np.ascontiguousarray(np.broadcast_to(np.asarray(heading0, dtype=float), lead).reshape(-1))
    p0 = np.ascontiguousarray(np.broadcast_to(np.asarray(xy0, dtype=float), (*lead, 2)).reshape(-1, 2))
    xy, th = kdyn.rollout_rows(p0, th0, s, d, float(dt_s))
    return xy.reshape(*lead, n_h + 1, 2), th.reshape(*lead, n_h + 1)


def rollout(
    state: UavState, speeds: ArrayLike, dheadings: ArrayLike, dt_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """:func:`rollout_arrays` from one :class:`UavState`; leading axes of the controls are plans."""
    return rollout_arrays(state.xy_m, state.heading_rad, speeds, dheadings, dt_s)


def control_violation(
    uav: Uav, speeds: ArrayLike, dheadings: ArrayLike, dt_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Violation of (6) (speed, m/s) and of (5) (heading change, rad) per step; 0 where satisfied."""
    del dt_s  # the heading bound is per step already (heading_change_max_deg)
    s = np.asarray(speeds, dtype=float)
    d = np.abs(np.asarray(dheadings, dtype=float))
    speed_v = np.maximum(0.0, uav.speed_min_mps - s) + np.maximum(0.0, s - uav.speed_max_mps)
    turn_v = np.maximum(0.0, d - uav.heading_change_max_rad)
    return speed_v, turn_v


def loiter_centres(
    xy: ArrayLike, heading: ArrayLike, speed_mps: ArrayLike, turn_rad: ArrayLike, dt_s: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Centres ``(..., 2, 2)`` (left, right) and radius ``(...)`` of the two loiter circles.

    Flying at ``speed_mps`` and turning ``±turn_rad`` per step is, with exact arcs, flying the
    circle of radius :math:`\\rho = S\\,\\Delta t/\\delta` through the current position, tangent to
    the heading: the loiter that keeps a UAV clear for ever if the circle is clear.
    """
    th = np.asarray(heading, dtype=float)
    rho = np.asarray(speed_mps, dtype=float) * dt_s / np.asarray(turn_rad, dtype=float)
    left = np.stack([-np.sin(th), np.cos(th)], axis=-1) * np.asarray(rho)[..., None]
    p = np.asarray(xy, dtype=float)
    return np.stack([p + left, p - left], axis=-2), np.broadcast_to(rho, th.shape)


@lru_cache(maxsize=64)
def grown_buildings(buildings: tuple[Building, ...], margin_m: float) -> tuple[Building, ...]:
    """The buildings with footprints grown by ``margin_m`` (:func:`geometry.inflate_footprint`)."""
    return tuple(replace(b, footprint_m=tuple(map(tuple, inflate_footprint(b.footprint_m, margin_m))),
                         height_m=b.height_m + margin_m) for b in buildings)


def loiter_violation(
    buildings: Sequence[Building], area_m: tuple[Point, Point] | None, xy: ArrayLike,
    heading: ArrayLike, altitude_m: ArrayLike, speed_mps: ArrayLike, turn_rad: ArrayLike,
    dt_s: float, margin_m: float = 1.0, per_direction: bool = False,
) -> NDArray[np.float64]:
    """How far from clear the better of the two loiter circles from states ``(...)`` is, in m.

    Per direction: the sum over buildings taller than the flight altitude of how far the circle
    reaches into the building grown by ``margin_m`` the same way the evaluator's arc check grows
    it (mitred corners; exact circle–polygon distance), plus how
    far the circle leaves ``area_m``. The result is the smaller of the two (0: at least one
    circle is clear), or both ``(..., 2)`` (left, right) with ``per_direction``.
    """
    args = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in
                                 (heading, altitude_m, speed_mps, turn_rad)))
    shape = np.broadcast_shapes(args[0].shape, np.shape(xy)[:-1])
    flat = [np.ascontiguousarray(np.broadcast_to(x, shape).reshape(-1)) for x in args]
    p = np.ascontiguousarray(np.broadcast_to(np.asarray(xy, dtype=float), (*shape, 2)).reshape(-1, 2))
    grown = grown_buildings(tuple(buildings), float(margin_m))
    heights = np.array([b.height_m for b in buildings], dtype=float)
    tall = np.ascontiguousarray(heights[None, :] > flat[1][:, None] - margin_m)
    area = np.zeros((2, 2)) if area_m is None else np.array(area_m, dtype=float)
    out = kdyn.loiter_rows(p, flat[0], flat[2], flat[3], float(dt_s), tall, *packed_footprints(grown),
                           area, area_m is not None).reshape(*shape, 2)
    return out if per_direction else out.min(axis=-1)


# ----------------------------------------------------------------------------------------------
# Targets
# ----------------------------------------------------------------------------------------------


def _legs(target: Target) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    pts = np.asarray(target.waypoints_m, dtype=float)
    if target.loop:
        pts = np.vstack([pts, pts[:1]])
    starts, ends = pts[:-1], pts[1:]
    return starts, ends, np.asarray(target.speed_mps, dtype=float)


def target_state(target: Target, t_s: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Ground-truth position ``(..., 2)`` and velocity ``(..., 2)`` of a target at times ``t_s``.

    The target starts at its first waypoint at ``t = 0`` and drives each leg at that leg's speed.
    """
    t = np.asarray(t_s, dtype=float)
    starts, ends, speeds = _legs(target)
    vec = ends - starts
    length = np.linalg.norm(vec, axis=1)
    unit = vec / length[:, None]
    with np.errstate(divide="ignore"):
        duration = np.where(speeds > 0, length / np.where(speeds > 0, speeds, 1.0), np.inf)
    t_start = np.concatenate([[0.0], np.cumsum(duration)])
    period = t_start[-1]
    if target.loop and np.isfinite(period):
        t = np.mod(t, period)
    leg = np.clip(np.searchsorted(t_start, t, side="right") - 1, 0, len(speeds) - 1)
    tau = np.clip(t - t_start[leg], 0.0, None)
    travelled = np.minimum(speeds[leg] * tau, length[leg])
    pos = starts[leg] + unit[leg] * travelled[..., None]
    moving = (travelled < length[leg]) & (t >= 0)
    vel = unit[leg] * (speeds[leg] * moving)[..., None]
    return pos, vel


def targets_at(scenario: Scenario, t_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """All targets' positions ``(J, 2)`` and velocities ``(J, 2)`` at time ``t_s``."""
    states = [target_state(tg, t_s) for tg in scenario.targets]
    return np.array([p for p, _ in states]), np.array([v for _, v in states])


# ----------------------------------------------------------------------------------------------
# UAV starts
# ----------------------------------------------------------------------------------------------


def random_uav_starts(
    scenario: Scenario, n: int, rng: np.random.Generator, max_tries: int = 10_000
) -> list[UavState]:
    """Random initial states for the first ``n`` UAVs (the paper's random positions and velocities).

    Positions are uniform over ``world.extent_m`` and headings uniform in :math:`[-\\pi, \\pi)`;
    a draw is rejected when the position is inside a building (grown by ``separation_min_m``),
    closer than ``separation_min_m`` to an earlier UAV, or when neither loiter circle from it is
    clear of the buildings and inside the area (a UAV started 20 m in front of a wall at 22 m/s
    cannot avoid it). Speeds are uniform within each UAV's bounds. Every draw comes from ``rng``.
    """
    if not 1 <= n <= len(scenario.uavs):
        raise ValueError(f"n = {n!r}: the scenario defines {len(scenario.uavs)} UAVs (uavs[])")
    (x0, y0), (x1, y1) = scenario.world.extent_m
    sep = scenario.team.separation_min_m
    out: list[UavState] = []
    for uav in scenario.uavs[:n]:
        for _ in range(max_tries):
            xy = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
            p = np.array([xy[0], xy[1], uav.altitude_m])
            if inside_buildings(scenario.buildings, p, sep):
                continue
            if any(math.dist(xy, o.xy_m) < sep for o in out):
                continue
            heading = float(rng.uniform(-math.pi, math.pi))
            if loiter_violation(scenario.buildings, scenario.world.extent_m, xy, heading, uav.altitude_m,
                                uav.speed_min_mps, uav.heading_change_max_rad, scenario.time.dt_s) > 0:
                continue
            break
        else:
            raise RuntimeError(f"no free start found for UAV {uav.name!r} in {max_tries} draws")
        speed = float(rng.uniform(uav.speed_min_mps, uav.speed_max_mps))
        out.append(UavState(xy, heading, speed))
    return out


def initial_uav_states(
    scenario: Scenario, n: int, rng: np.random.Generator | None = None
) -> list[UavState]:
    """Initial states of the first ``n`` UAVs: from the file's ``start_*`` fields, else random.

    A UAV with a complete fixed start keeps it; the others are drawn with
    :func:`random_uav_starts` (so ``rng`` is required as soon as one start is missing).
    """
    drawn: list[UavState] | None = None
    out = []
    for k, uav in enumerate(scenario.uavs[:n]):
        if uav.has_fixed_start:
            out.append(UavState(uav.start_xy_m, math.radians(uav.start_heading_deg),  # type: ignore[arg-type]
                                uav.start_speed_mps))  # type: ignore[arg-type]
            continue
        if rng is None:
            raise ValueError(f"uavs[{k}] ({uav.name!r}) has no complete start_*: pass an rng")
        if drawn is None:
            drawn = random_uav_starts(scenario, n, rng)
        out.append(drawn[k])
    return out
