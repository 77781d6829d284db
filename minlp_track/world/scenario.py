"""Scenarios: the urban world of the paper loaded from TOML, validated, into the frozen dataclasses
of :mod:`minlp_track.world.entities`, and the default scenario.

Every dataclass field mirrors a TOML key of the same name (``docs/scenario.md`` lists them all).
Loading validates the whole file and raises one :class:`~minlp_track.core.errors.ScenarioError`
naming the key, the value and the rule at the first problem found. Validation uses the geometry
(buildings that overlap, routes through buildings) and the dynamics (a UAV start that cannot
loiter clear of the buildings), so this reader sits above both, and they take only the types.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import ScenarioError
from ..core.validation import (
    DT_S,
    HEADING_DEG,
    HEIGHT_M,
    LENGTH_M,
    PROCESS_NOISE,
    SEPARATION_M,
    SIGMA_M,
    SPEED_MAX_MPS,
    SPEED_MPS,
    TOUCH_M,
    VELOCITY_STD_MPS,
    Table,
    finite_number,
)
from . import geometry
from .dynamics import loiter_violation
from .entities import (
    DETERMINANT_OF,
    FUSION_RULES,
    IMPORTANCE_FORMS,
    Building,
    Importance,
    Point,
    Radar,
    Scenario,
    Target,
    TargetLimits,
    Team,
    Time,
    Tracking,
    Uav,
    World,
)

# ----------------------------------------------------------------------------------------------
# Reading: one small typed reader per table, so each error names its full key path
# ----------------------------------------------------------------------------------------------


#: Radar noise below these floors is refused: the converted covariance's tangential variance
#: is a difference, :math:`1 - \lambda^4 \approx 2\sigma^2`, that loses its digits below them (a
#: range noise of 1e-6 m and angle noise of 1e-6° gave a singular information matrix, 1e-300 a
#: negative determinant).
RANGE_STD_MIN_M = 1e-3
ANGLE_STD_MIN_DEG = 1e-2
#: ... and above these (an azimuth noise of 1e6 degrees divided by zero, 360 degrees of elevation
#: noise left a singular covariance).
RANGE_STD_MAX_M = 1e5
ANGLE_STD_MAX_DEG = 45.0
#: Runs longer than this are refused: the run's records grow with its steps (1e9 steps asked for
#: 45 GiB).
RUN_STEPS_MAX = 100_000
#: Windows longer than this are refused: the evaluator's arrays grow with the horizon (a batch of
#: plans holds every step's covariances), and 100,000 steps asked for 2.3 TiB. It is 40 times the
#: paper's horizon.
HORIZON_STEPS_MAX = 200
HORIZON_WHY = "the evaluator's memory grows with the horizon"


def read_radar(t: Table) -> Radar:
    radar = Radar(
        range_std_m=t.number("range_std_m", lambda x: RANGE_STD_MIN_M <= x <= RANGE_STD_MAX_M,
                             f"must be >= {RANGE_STD_MIN_M:g} m (the floor below which the converted "
                             f"covariance loses its digits) and <= {RANGE_STD_MAX_M:g} m"),
        azimuth_std_deg=t.number("azimuth_std_deg", lambda x: ANGLE_STD_MIN_DEG <= x <= ANGLE_STD_MAX_DEG,
                                 f"must be >= {ANGLE_STD_MIN_DEG:g} degrees (the floor below which the "
                                 f"converted covariance loses its digits) and <= {ANGLE_STD_MAX_DEG:g}"),
        elevation_std_deg=t.number("elevation_std_deg", lambda x: ANGLE_STD_MIN_DEG <= x <= ANGLE_STD_MAX_DEG,
                                   f"must be >= {ANGLE_STD_MIN_DEG:g} degrees (the floor below which the "
                                   f"converted covariance loses its digits) and <= {ANGLE_STD_MAX_DEG:g}"),
        range_max_m=t.number("range_max_m", *LENGTH_M, default=None),
    )
    t.done()
    return radar


def _read_uav(t: Table) -> Uav:
    uav = Uav(
        name=t.name(),
        speed_min_mps=t.number("speed_min_mps", *SPEED_MPS),
        speed_max_mps=t.number("speed_max_mps", *SPEED_MAX_MPS),
        heading_change_max_deg=t.number(
            "heading_change_max_deg", lambda x: 0 < x <= 180, "must be in (0, 180] degrees per step"
        ),
        altitude_m=t.number("altitude_m", *HEIGHT_M),
        comm_radius_m=t.number("comm_radius_m", *LENGTH_M),
        radar=read_radar(t.table("radar")),
        start_xy_m=t.point("start_xy_m", default=None),
        start_heading_deg=t.number("start_heading_deg", *HEADING_DEG, default=None),
        start_speed_mps=t.number("start_speed_mps", *SPEED_MPS, default=None),
    )
    if uav.speed_min_mps > uav.speed_max_mps:
        raise t.fail("speed_min_mps", uav.speed_min_mps,
                     f"must be <= speed_max_mps = {uav.speed_max_mps}")
    start = {"start_xy_m": uav.start_xy_m, "start_heading_deg": uav.start_heading_deg,
             "start_speed_mps": uav.start_speed_mps}
    given = [k for k, v in start.items() if v is not None]
    if given and len(given) < len(start):
        missing = [k for k in start if k not in given]
        raise t.fail(missing[0], None, f"is required with {', '.join(given)}: a start fixes position, "
                     "heading and speed together (leave all three out for a random start)")
    if uav.start_speed_mps is not None and not (
        uav.speed_min_mps <= uav.start_speed_mps <= uav.speed_max_mps
    ):
        raise t.fail("start_speed_mps", uav.start_speed_mps,
                     f"must lie in [speed_min_mps, speed_max_mps] = "
                     f"[{uav.speed_min_mps}, {uav.speed_max_mps}]")
    t.done()
    return uav


def _read_target(t: Table, limits: TargetLimits) -> Target:
    name = t.name()
    waypoints = t.points("waypoints_m", 2)
    loop = t.boolean("loop", default=False)
    n_legs = len(waypoints) if loop else len(waypoints) - 1  # a loop adds the closing leg
    raw = t.raw("speed_mps")
    speeds_raw = raw if isinstance(raw, list) else [raw] * n_legs
    if len(speeds_raw) != n_legs:
        raise t.fail("speed_mps", raw, f"must be one number or a list of {n_legs} (one per leg)")
    speeds = []
    for v in speeds_raw:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not finite_number(v):
            raise t.fail("speed_mps", raw, "must be finite numbers in m/s")
        if v < 0:
            raise t.fail("speed_mps", raw, "speeds must be >= 0")
        if not limits.speed_min_mps <= v <= limits.speed_max_mps:
            raise t.fail("speed_mps", raw,
                         f"must lie in target_limits [{limits.speed_min_mps}, "
                         f"{limits.speed_max_mps}] m/s")
        speeds.append(float(v))
    for k in range(n_legs):
        if waypoints[k] == waypoints[(k + 1) % len(waypoints)]:
            raise t.fail("waypoints_m", [list(p) for p in waypoints],
                         f"legs must have positive length (leg {k} has coinciding ends)")
    target = Target(name, waypoints, tuple(speeds), loop)
    t.done()
    return target


def scenario_from_dict(data: Mapping[str, Any], source: str = "<dict>") -> Scenario:
    """Build and validate a :class:`Scenario` from the parsed contents of a TOML file.

    The tables are read (and checked) in a fixed order — world, time, team, buildings,
    target_limits, targets, uavs, importance, tracking, then the top-level keys — so a file that
    breaks several rules always reports the same first one.
    """
    top = Table(data, "", source)
    world = _read_world(top.table("world"))
    time = _read_time(top.table("time"))
    team = _read_team(top.table("team"))
    buildings = read_buildings(top, world)
    limits = _read_target_limits(top.table("target_limits"))
    targets = _read_targets(top, limits, world, buildings)
    uavs = _read_uavs(top, world, time, team, buildings)
    importance = read_importance(top.table("importance"))
    tracking = _read_tracking(top.table("tracking"))
    scenario = Scenario(
        name=top.name(),
        description=top.string("description", default=""),
        world=world, time=time, team=team, buildings=tuple(buildings), target_limits=limits,
        targets=tuple(targets), uavs=tuple(uavs), importance=importance, tracking=tracking,
    )
    top.done()
    return scenario


def _read_world(t: Table) -> World:
    """``[world]``: ``extent_m`` = [[x_min, y_min], [x_max, y_max]] (m), a non-empty rectangle."""
    extent = t.rectangle("extent_m")
    assert extent is not None  # required: rectangle() raised otherwise
    world = World(extent)
    t.done()
    return world


def _read_time(t: Table) -> Time:
    """``[time]``: step ``dt_s`` (s) > 0, ``horizon_steps`` and ``run_steps`` >= 1."""
    time = Time(t.number("dt_s", *DT_S),
                t.integer("horizon_steps", 1, maximum=HORIZON_STEPS_MAX, why=HORIZON_WHY),
                t.integer("run_steps", 1, maximum=RUN_STEPS_MAX, why="a run's records grow with its steps"))
    t.done()
    return time


def _read_team(t: Table) -> Team:
    """``[team]``: ``separation_min_m`` (m) >= 0, the ε₁ of (7)."""
    team = Team(t.number("separation_min_m", *SEPARATION_M))
    t.done()
    return team


def read_building(t: Table) -> Building:
    """One ``[[buildings]]`` table: a strictly convex counter-clockwise ``footprint_m`` (m), its
    ``name`` and ``height_m`` (m) > 0."""
    fp = t.points("footprint_m", 3)
    problem = geometry.footprint_problem(fp)
    if problem is not None:
        raise t.fail("footprint_m", [list(p) for p in fp], problem)
    building = Building(t.name(), fp, t.number("height_m", *HEIGHT_M))
    t.done()
    return building


def read_buildings(top: Table, world: World | None = None) -> list[Building]:
    """``[[buildings]]`` (possibly none) of a scenario or a window: unique names, footprints
    (inside the world, if one is given) not overlapping one another."""
    buildings = [read_building(bt) for bt in top.tables("buildings", 0)]
    _check_unique(top, "buildings", [b.name for b in buildings])
    for i, a in enumerate(buildings):
        if world is not None:
            _check_inside_extent(top, f"buildings[{i}].footprint_m", a.footprint_m, world)
        for j in range(i):
            if geometry.polygons_overlap(a.footprint_m, buildings[j].footprint_m):
                raise top.fail(f"buildings[{i}].footprint_m", [list(p) for p in a.footprint_m],
                               f"overlaps building {buildings[j].name!r} (buildings[{j}])")
    return buildings


def _read_target_limits(t: Table) -> TargetLimits:
    """``[target_limits]``: the targets' speed range ``speed_min_mps`` <= ``speed_max_mps`` (m/s)."""
    limits = TargetLimits(t.number("speed_min_mps", *SPEED_MPS),
                          t.number("speed_max_mps", *SPEED_MAX_MPS))
    if limits.speed_min_mps > limits.speed_max_mps:
        raise t.fail("speed_min_mps", limits.speed_min_mps, "must be <= speed_max_mps")
    t.done()
    return limits


def _read_targets(top: Table, limits: TargetLimits, world: World,
                  buildings: list[Building]) -> list[Target]:
    """``[[targets]]`` (at least one): unique names, waypoints inside the world, and no leg of a
    route through a building or touching one (a waypoint on a wall or corner, a leg along a
    wall: within :data:`~minlp_track.core.validation.TOUCH_M`)."""
    targets = [_read_target(tt, limits) for tt in top.tables("targets", 1)]
    _check_unique(top, "targets", [t.name for t in targets])
    for i, tgt in enumerate(targets):
        key = f"targets[{i}].waypoints_m"
        _check_inside_extent(top, key, tgt.waypoints_m, world)
        route = np.asarray(tgt.waypoints_m + ((tgt.waypoints_m[0],) if tgt.loop else ()))
        for b in buildings:
            hits = geometry.segment_polygon_overlap(route[:-1], route[1:], b.footprint_m, TOUCH_M)
            if np.any(hits):
                leg = int(np.argmax(hits))
                through = geometry.segment_polygon_overlap(route[leg], route[leg + 1], b.footprint_m)
                how = (f"passes through building {b.name!r}" if through else
                       f"touches building {b.name!r} (a target on a wall or corner is seen or hidden "
                       "only by rounding)")
                raise ScenarioError(key, [list(p) for p in tgt.waypoints_m],
                                    f"leg {leg} (waypoint {leg} to {(leg + 1) % len(tgt.waypoints_m)}) "
                                    f"{how}", top.source)
    return targets


def _read_uavs(top: Table, world: World, time: Time, team: Team,
               buildings: list[Building]) -> list[Uav]:
    """``[[uavs]]`` (at least one): unique names, comm radii beyond ``team.separation_min_m``
    and valid fixed starts (see :func:`_check_uav_start`)."""
    uavs = [_read_uav(ut) for ut in top.tables("uavs", 1)]
    _check_unique(top, "uavs", [u.name for u in uavs])
    for i, u in enumerate(uavs):
        if u.comm_radius_m <= team.separation_min_m:
            raise ScenarioError(f"uavs[{i}].comm_radius_m", u.comm_radius_m,
                                f"must exceed team.separation_min_m = {team.separation_min_m} "
                                "(UAVs out of contact must not be able to collide)", top.source)
        _check_uav_start(top, i, uavs, world, time, team, buildings)
    return uavs


def _check_uav_start(top: Table, i: int, uavs: list[Uav], world: World, time: Time, team: Team,
                     buildings: list[Building]) -> None:
    """The start of ``uavs[i]``, if it has one, lies inside the world, outside every building (by
    ``separation_min_m``/2 at its altitude, and off its walls and roof by
    :data:`~minlp_track.core.validation.TOUCH_M`), ``separation_min_m`` (m) from earlier UAVs' starts,
    and — with a start heading too — has a loiter circle clear of the buildings."""
    u = uavs[i]
    if u.start_xy_m is None:
        return
    source = top.source
    key = f"uavs[{i}].start_xy_m"
    _check_inside_extent(top, key, (u.start_xy_m,), world)
    start = np.array([*u.start_xy_m, u.altitude_m])
    for b in buildings:
        if geometry.inside_buildings((b,), start, team.separation_min_m / 2 + TOUCH_M):
            raise ScenarioError(key, list(u.start_xy_m),
                                f"starts inside building {b.name!r} (or on it, or within "
                                f"separation_min_m/2 of it) at altitude {u.altitude_m} m",
                                source)
    for j in range(i):
        other = uavs[j].start_xy_m
        if other is not None and math.dist(other, u.start_xy_m) < max(team.separation_min_m, TOUCH_M):
            raise ScenarioError(key, list(u.start_xy_m),
                                f"closer than team.separation_min_m = {team.separation_min_m} m to "
                                f"uavs[{j}] (two UAVs cannot start at one point)", source)
    if u.has_fixed_start:

        v = loiter_violation(buildings, world.extent_m, u.start_xy_m,
                             math.radians(u.start_heading_deg),  # type: ignore[arg-type]
                             u.altitude_m, u.speed_min_mps, u.heading_change_max_rad, time.dt_s)
        if v > 0:
            raise ScenarioError(
                f"uavs[{i}].start_heading_deg", u.start_heading_deg,
                f"from start {list(u.start_xy_m)} neither loiter circle (hard turn at "
                f"speed_min_mps) is clear of the buildings and inside the world: no plan can "
                f"be guaranteed to avoid them (short by {float(v):.1f} m)", source)


def read_importance(t: Table) -> Importance:
    """``[importance]``: the γ of (1) — ``means_m`` (m), ``sigma_m`` (m) > 0 and its ``form``."""
    importance = Importance(t.points("means_m", 1), t.number("sigma_m", *SIGMA_M),
                            t.string("form", IMPORTANCE_FORMS, default="pdf"))
    t.done()
    return importance


def _read_tracking(t: Table) -> Tracking:
    """``[tracking]``: the target model's noise, the new tracks' velocity spread, when stale
    tracks are dropped, which determinant is minimised and the fusion rule."""
    tracking = Tracking(
        process_noise_psd=t.number("process_noise_psd", *PROCESS_NOISE),
        initial_velocity_std_mps=t.number("initial_velocity_std_mps", *VELOCITY_STD_MPS),
        drop_after_steps=t.integer("drop_after_steps", 0, maximum=RUN_STEPS_MAX,
                                   why="time.run_steps is at most that"),
        determinant=t.string("determinant", DETERMINANT_OF, default="position"),
        fusion=t.string("fusion", FUSION_RULES, default="information"),
    )
    t.done()
    return tracking


def _check_unique(top: Table, name: str, names: list[str]) -> None:
    seen: set[str] = set()
    for i, n in enumerate(names):
        if n in seen:
            raise top.fail(f"{name}[{i}].name", n, "names must be unique")
        seen.add(n)


def _check_inside_extent(top: Table, key: str, pts: tuple[Point, ...], world: World) -> None:
    (x0, y0), (x1, y1) = world.extent_m
    for p in pts:
        if not (x0 <= p[0] <= x1 and y0 <= p[1] <= y1):
            raise ScenarioError(key, list(p), f"lies outside world.extent_m {list(world.extent_m)}",
                                top.source)


def load_scenario(path: str | Path) -> Scenario:
    """Load and validate a scenario TOML file.

    Raises
    ------
    ScenarioError
        The file is missing, is not valid TOML, or breaks a rule (the message names the key).
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise ScenarioError("<file>", str(p), f"cannot be read ({exc.strerror or exc})", str(p)) from None
    except UnicodeDecodeError as exc:
        raise ScenarioError("<file>", str(p), f"is not UTF-8 text (byte {exc.start}): not a TOML file",
                            str(p)) from None
    try:
        data = tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError) as exc:
        raise ScenarioError("<file>", str(p), f"is not valid TOML: {exc}", str(p)) from None
    return scenario_from_dict(data, source=str(p))


DEFAULT_SCENARIO_FILE = "fig2.toml"


def default_scenario_text() -> str:
    """The TOML text of the built-in default scenario (the paper's Fig. 2, reconstructed)."""
    return resources.files("minlp_track").joinpath("data", DEFAULT_SCENARIO_FILE).read_text("utf-8")


def default_scenario() -> Scenario:
    """The built-in default scenario: the paper's Fig. 2, reconstructed (see the file's header)."""
    return scenario_from_dict(tomllib.loads(default_scenario_text()),
                              source=f"<built-in {DEFAULT_SCENARIO_FILE}>")
