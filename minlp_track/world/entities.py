"""The scenario as frozen data: the dataclasses a scenario file is read into
(:mod:`minlp_track.world.scenario` reads and validates the TOML; ``docs/scenario.md`` lists every
key). Every field mirrors a TOML key of the same name, and every name carries its unit: ``_m``
metres, ``_mps`` metres per second, ``_deg`` degrees, ``_s`` seconds.

The lowest module of the world: geometry, dynamics and sensing take these types, and the reader
(which needs geometry and dynamics to validate a file) builds them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Point = tuple[float, float]

IMPORTANCE_FORMS = ("pdf", "literal")
DETERMINANT_OF = ("position", "full")
FUSION_RULES = ("information", "covariance_intersection")


@dataclass(frozen=True)
class World:
    """The rectangle the scenario lives in (plots, random launches, target routes)."""

    extent_m: tuple[Point, Point]  # ((x_min, y_min), (x_max, y_max))


@dataclass(frozen=True)
class Time:
    """Discrete time: a UAV control is held for ``dt_s``; a planning window has ``horizon_steps``."""

    dt_s: float
    horizon_steps: int
    run_steps: int


@dataclass(frozen=True)
class Building:
    """A convex prism on the ground: counter-clockwise footprint and height."""

    name: str
    footprint_m: tuple[Point, ...]
    height_m: float


@dataclass(frozen=True)
class TargetLimits:
    """Speed range every target leg must respect (the paper: 0–30 mph)."""

    speed_min_mps: float
    speed_max_mps: float


@dataclass(frozen=True)
class Target:
    """A ground target with a known identity moving along a polyline at a constant speed per leg.

    ``speed_mps`` has one entry per leg; in TOML a single number means the same speed on every
    leg. Without ``loop`` there are ``len(waypoints_m) - 1`` legs and after the last waypoint the
    target waits there (speed 0); with ``loop`` a closing leg back to the first waypoint is added
    and the route repeats. A leg of speed 0 parks the target at the leg's start for good.
    """

    name: str
    waypoints_m: tuple[Point, ...]
    speed_mps: tuple[float, ...]
    loop: bool = False


@dataclass(frozen=True)
class Radar:
    """Omni-directional radar: range, azimuth and elevation with independent Gaussian noise."""

    range_std_m: float
    azimuth_std_deg: float
    elevation_std_deg: float
    range_max_m: float | None = None  # None: unlimited range (the paper states none)

    @property
    def azimuth_std_rad(self) -> float:
        return math.radians(self.azimuth_std_deg)

    @property
    def elevation_std_rad(self) -> float:
        return math.radians(self.elevation_std_deg)


@dataclass(frozen=True)
class Uav:
    """One UAV: a Dubins vehicle (3)–(6) at fixed altitude with a radar and a comms radius C_i.

    ``heading_change_max_deg`` bounds the heading change over one step of ``dt_s`` (the paper's
    "turning radius was limited to 30 degrees", read as 30° per step; Ω_i = this / dt_s in (5)).
    ``start_*`` fix the initial state; when absent, runs draw it at random (see
    :func:`minlp_track.world.dynamics.random_uav_starts`).
    """

    name: str
    speed_min_mps: float
    speed_max_mps: float
    heading_change_max_deg: float
    altitude_m: float
    comm_radius_m: float
    radar: Radar
    start_xy_m: Point | None = None
    start_heading_deg: float | None = None
    start_speed_mps: float | None = None

    @property
    def heading_change_max_rad(self) -> float:
        return math.radians(self.heading_change_max_deg)

    @property
    def has_fixed_start(self) -> bool:
        """Whether the file fixes the whole initial state (position, heading and speed)."""
        return None not in (self.start_xy_m, self.start_heading_deg, self.start_speed_mps)


@dataclass(frozen=True)
class Team:
    """Team-wide settings: the minimum separation ε₁ of (7)."""

    separation_min_m: float


@dataclass(frozen=True)
class Importance:
    """Importance function γ (31): a sum of circular Gaussians with means ``means_m``.

    ``form = "pdf"`` uses the bivariate normal density (exponent −½ d²/σ²), as the text describes;
    ``form = "literal"`` uses (31) exactly as printed, whose exponent lacks the ½.
    """

    means_m: tuple[Point, ...]
    sigma_m: float
    form: str = "pdf"


@dataclass(frozen=True)
class Tracking:
    """Target model, filters and fusion.

    ``process_noise_psd`` is the continuous white-noise acceleration spectral density q in
    m²/s³ of the constant-velocity model. ``determinant`` chooses what ``|Σ|`` in (1) measures:
    the 2×2 position block (default; the paper speaks of positional accuracy) or the full 4×4
    state covariance.
    """

    process_noise_psd: float
    initial_velocity_std_mps: float
    drop_after_steps: int
    determinant: str = "position"
    fusion: str = "information"


@dataclass(frozen=True)
class Scenario:
    """A whole scenario. Build it with :func:`load_scenario` or :func:`scenario_from_dict`."""

    name: str
    description: str
    world: World
    time: Time
    team: Team
    buildings: tuple[Building, ...]
    target_limits: TargetLimits
    targets: tuple[Target, ...]
    uavs: tuple[Uav, ...]
    importance: Importance
    tracking: Tracking

    def uav_names(self) -> list[str]:
        return [u.name for u in self.uavs]

    def target_names(self) -> list[str]:
        return [t.name for t in self.targets]
