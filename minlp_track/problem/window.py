r"""The planning window: one instance of problem (1)–(30), as frozen data.

A :class:`Window` is the seam between the simulator and every solver: the simulator builds it from
one UAV's own knowledge (its fused picture, its neighbours' states and shared plans), solvers only
read it, and it round-trips through JSON so one window can be solved again anywhere.

Controls
--------
A plan for the window is an array ``controls`` of shape ``(U, H, 2)``: for each window UAV
(index 0 is the planning UAV *i*, the rest its neighbours) and each step, the speed S (m/s) and the
heading change δ (rad) held over that step (see :mod:`minlp_track.world.dynamics`). Batches of plans
have shape ``(B, U, H, 2)``.

Targets' future
---------------
No future measurement value is known inside a window: the targets' predicted means are the fused
tracks extrapolated with the constant-velocity model, :math:`\hat X_{j,k} = \Phi^k X_j(t_c)`, and
only whether (line of sight) and how well (the radar's converted covariance at the predicted
geometry) each UAV would measure them depends on the plan.

Where windows come from
-----------------------
The builders are in :mod:`minlp_track.loop.simulation`:

- :func:`~minlp_track.loop.simulation.build_window` — UAV *i*'s window from the loop's state at one
  step (its fused tracks, its neighbours' states, shared and committed plans); the closed loop
  calls it for every UAV at every step;
- :func:`~minlp_track.loop.simulation.window_at` — the window UAV *i* had at step *k* of a seeded
  closed-loop run (the run is stopped there): the window a solver should be measured on;
- :func:`~minlp_track.examples.synthetic_window` — a reproducible window without running the
  loop (file starts, every target at its true state with a diagonal covariance), for tests and
  benchmarks.

A saved window is read back with :func:`load_window` (a JSON file written by
:meth:`Window.save`) or :func:`window_from_dict` (the dictionary of :meth:`Window.to_dict`). Both
validate every field and refuse what no window can hold (a UAV on a wall, two UAVs at one point,
...); :func:`load_window`, the reader of ``--window`` files, also refuses what the closed loop can
build but no solver should be asked (:func:`check_plannable`: nothing to plan, a target's track
through a building).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.errors import WindowFieldError, WindowFileError
from ..core.fileio import atomic_path
from ..core.validation import (
    COORDINATE_MAX_M,
    DT_S,
    HEADING_RAD,
    HEIGHT_M,
    LENGTH_M,
    MARGIN_M,
    PROCESS_NOISE,
    SEPARATION_M,
    SPEED_MAX_MPS,
    SPEED_MPS,
    TOUCH_M,
    Table,
    as_point,
    name_problem,
)
from ..estimation.tracking import cv_discrete
from ..world.entities import DETERMINANT_OF, Building, Importance, Radar
from ..world.geometry import LosMode
from ..world.importance import gamma
from ..world.scenario import (
    HORIZON_STEPS_MAX,
    HORIZON_WHY,
    RUN_STEPS_MAX,
    read_buildings,
    read_importance,
    read_radar,
)

__all__ = ["INTEGRATION_RULES", "SUBINTERVALS_MAX", "WINDOW_FORMAT", "Window", "WindowFieldError",
           "WindowFileError", "WindowUav", "check_plannable", "load_window", "nothing_to_plan",
           "window_from_dict"]

WINDOW_FORMAT = "minlp-track-window/1"
#: The integration rules of the covariances (12)–(14) (:attr:`Window.integration`).
INTEGRATION_RULES = ("discrete", "kalman-bucy")
#: Sub-intervals per step of the continuous rule, at most.
SUBINTERVALS_MAX = 32


@dataclass(frozen=True, eq=False)
class WindowUav:
    """One UAV of a window: its state at the window's start, its limits, its radar.

    ``fixed_controls`` pins the first ``len(fixed_controls)`` steps (e.g. a neighbour's first
    step, already committed this step); ``prior_controls`` is the plan it last shared, shifted by
    one step (a warm start), or None.
    """

    name: str
    xy_m: tuple[float, float]
    heading_rad: float
    speed_mps: float
    speed_min_mps: float
    speed_max_mps: float
    heading_change_max_rad: float
    altitude_m: float
    comm_radius_m: float
    radar: Radar
    fixed_controls: tuple[tuple[float, float], ...] = ()
    prior_controls: tuple[tuple[float, float], ...] | None = None


@dataclass(frozen=True, eq=False)
class Window:
    """One planning problem for UAV ``uavs[0]`` over ``horizon_steps`` steps of ``dt_s``.

    Attributes
    ----------
    track_mean, track_cov:
        The planning UAV's fused picture at the window's start: ``(J, 4)`` and ``(J, 4, 4)``.
    target_names:
        The ``J`` targets in that picture (not necessarily all of the scenario's).
    los_mode, los_margin_m:
        Line-of-sight test (``"segment"`` exact, ``"line"`` literal) and building growth for it.
    comm_limited:
        If true, a neighbour's information counts at step k only while it is within the planning
        UAV's communication radius then (the time-dependent :math:`N_i(t)` of (10)).
    arc_substeps, arc_margin_m:
        Between samples each step's arc is checked as a polyline of ``arc_substeps`` chords
        against buildings grown by ``arc_margin_m`` (chosen larger than the arc's sagitta), a
        constraint stricter than the paper's sample-point (8)–(9); 0 sub-steps switches it off.
    area_m:
        ``((x_min, y_min), (x_max, y_max))``: the area of operations every sample must stay in
        (not in the paper; without it a UAV with nothing in its picture flies away for good).
        None switches it off.
    integration, integration_subintervals:
        How the covariances (12)–(14) are carried over a step (:mod:`minlp_track.problem.objective`,
        point 3): ``"discrete"``, the exact discrete equivalent with the step's measurements at its
        end (the simulator's filters, the default); or ``"kalman-bucy"``, the paper's
        continuous-time Riccati equation solved exactly over ``integration_subintervals`` equal
        sub-intervals per step, each with the information rate of the measurements at its end's
        geometry. The sub-intervals are read only by the continuous rule.
    terminal_loiter:
        Every UAV's final state must have a clear loiter circle (hard turn at minimum speed, see
        :func:`minlp_track.world.dynamics.loiter_violation`). Not in the paper: it makes the receding
        horizon recursively feasible — the shifted plan followed by one loiter step is again
        feasible — so a UAV never flies into a state from which no plan avoids the buildings.
    """

    step: int
    dt_s: float
    horizon_steps: int
    uavs: tuple[WindowUav, ...]
    target_names: tuple[str, ...]
    track_mean: NDArray[np.float64]
    track_cov: NDArray[np.float64]
    process_noise_psd: float
    buildings: tuple[Building, ...]
    importance: Importance
    separation_min_m: float
    determinant: str = "position"
    los_mode: LosMode = "segment"
    los_margin_m: float = 0.0
    comm_limited: bool = True
    arc_substeps: int = 4
    arc_margin_m: float = 1.0
    area_m: tuple[tuple[float, float], tuple[float, float]] | None = None
    terminal_loiter: bool = True
    integration: str = "discrete"
    integration_subintervals: int = 4
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        j = len(self.target_names)
        mean = np.asarray(self.track_mean, dtype=float).reshape(j, 4)
        cov = np.asarray(self.track_cov, dtype=float).reshape(j, 4, 4)
        mean.setflags(write=False)
        cov.setflags(write=False)
        object.__setattr__(self, "track_mean", mean)
        object.__setattr__(self, "track_cov", cov)
        if isinstance(self.step, bool) or not isinstance(self.step, (int, np.integer)) or self.step < 0:
            raise ValueError(f"step = {self.step!r}: must be an integer >= 0")
        if self.horizon_steps < 1:
            raise ValueError(f"horizon_steps = {self.horizon_steps!r}: must be >= 1")
        if not self.uavs:
            raise ValueError("uavs = (): a window needs its planning UAV")
        for what, names in (("uavs", [u.name for u in self.uavs]), ("target_names", self.target_names)):
            if len(set(names)) != len(names):
                raise ValueError(f"{what}: names {list(names)!r} must be unique")
        if self.integration not in INTEGRATION_RULES:
            raise ValueError(f"integration = {self.integration!r}: must be one of "
                             f"{', '.join(INTEGRATION_RULES)}")
        n = self.integration_subintervals
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= SUBINTERVALS_MAX:
            raise ValueError(f"integration_subintervals = {n!r}: must be an integer in "
                             f"[1, {SUBINTERVALS_MAX}]")
        for u in self.uavs:
            if len(u.fixed_controls) > self.horizon_steps:
                raise ValueError(f"uavs[{u.name}].fixed_controls: more than horizon_steps")

    # -- derived data (computed once per window) --------------------------------------------

    @property
    def n_uavs(self) -> int:
        return len(self.uavs)

    @property
    def n_targets(self) -> int:
        return len(self.target_names)

    @property
    def n_controls(self) -> int:
        return self.n_uavs * self.horizon_steps * 2

    @cached_property
    def transition(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """:math:`(\\Phi, Q_d)` of the constant-velocity model over one step."""
        return cv_discrete(self.dt_s, self.process_noise_psd)

    @cached_property
    def predicted_mean(self) -> NDArray[np.float64]:
        """Extrapolated target means ``(J, H+1, 4)``: index k is time ``t_c + k dt``."""
        phi, _ = self.transition
        out = np.empty((self.n_targets, self.horizon_steps + 1, 4))
        out[:, 0] = self.track_mean
        for k in range(self.horizon_steps):
            out[:, k + 1] = out[:, k] @ phi.T
        return out

    @property
    def continuous(self) -> bool:
        """Whether the covariances follow the Kalman–Bucy rule (else the discrete one)."""
        return self.integration == "kalman-bucy"

    @property
    def sample_fractions(self) -> NDArray[np.float64]:
        """Where in each step the measurements are taken, as fractions of the step: ``[1]`` under
        the discrete rule, ``[1/n, 2/n, …, 1]`` under the continuous one."""
        n = self.integration_subintervals if self.continuous else 1
        return np.arange(1, n + 1) / n

    @property
    def n_samples(self) -> int:
        """Measurement times in the window: ``H n`` under the continuous rule, ``H`` otherwise."""
        return self.horizon_steps * len(self.sample_fractions)

    def sampling_window(self) -> Window:
        """The window whose steps are this window's measurement intervals: under the continuous
        rule ``H n`` steps of ``dt / n``, each UAV's heading change limit divided by n and its
        fixed and prior controls split into n equal parts (a plan of this window, each control
        repeated n times with its heading change divided by n, flies the same arcs and is at the
        measurement times at its steps' ends); its targets' predicted positions are this
        window's at the measurement times (:attr:`sample_xyz`). Under the discrete rule, the window
        itself. Its geometry (reachable sets, shadows) is that of the measurements."""
        if not self.continuous:
            return self
        n = self.integration_subintervals

        def split(controls: tuple[tuple[float, float], ...]) -> tuple[tuple[float, float], ...]:
            fine = self.sampling_plan(np.reshape(np.asarray(controls, dtype=float), (-1, 2)))
            return tuple((float(a), float(b)) for a, b in fine)

        uavs = tuple(replace(u, heading_change_max_rad=u.heading_change_max_rad / n,
                             fixed_controls=split(u.fixed_controls),
                             prior_controls=None if u.prior_controls is None else split(u.prior_controls))
                     for u in self.uavs)
        return replace(self, dt_s=self.dt_s / n, horizon_steps=self.horizon_steps * n, uavs=uavs,
                       integration="discrete", meta={**self.meta, "sampling_window_of": n})

    def sampling_plan(self, controls: Any) -> NDArray[np.float64]:
        """Controls ``(..., H, 2)`` (a plan, or one UAV's rows) as those of :meth:`sampling_window`:
        each step's control n times, its heading change divided by n — the same arcs, at the
        measurement times at the sampling window's steps' ends (n = 1 under the discrete rule)."""
        n = len(self.sample_fractions)
        fine = np.repeat(np.asarray(controls, dtype=float), n, axis=-2)
        fine[..., 1] /= n
        return fine

    @cached_property
    def sample_xyz(self) -> NDArray[np.float64]:
        """Predicted target positions at every measurement time ``(J, n_samples, 3)``: under the
        continuous rule index ``k n + i`` is the end of sub-interval i of step k, time
        ``t_c + (k + (i + 1)/n) dt`` (the predicted positions of :meth:`sampling_window`); under
        the discrete rule the steps' ends (:attr:`predicted_xyz` without time 0)."""
        src = self.sampling_window() if self.continuous else self
        return np.array(src.predicted_xyz[:, 1:])

    @cached_property
    def predicted_xyz(self) -> NDArray[np.float64]:
        """Predicted target positions on the ground ``(J, H+1, 3)``."""
        xy = self.predicted_mean[..., :2]
        return np.concatenate([xy, np.zeros((*xy.shape[:-1], 1))], axis=-1)

    @cached_property
    def gamma(self) -> NDArray[np.float64]:
        """Importance γ (31) at the predicted positions, ``(J, H)`` for steps 1…H."""
        return gamma(self.importance, self.predicted_mean[:, 1:, :2])

    def control_bounds(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Lower and upper bounds ``(U, H, 2)`` of the controls, (5)–(6), fixed steps pinned."""
        lo = np.empty((self.n_uavs, self.horizon_steps, 2))
        hi = np.empty_like(lo)
        for a, u in enumerate(self.uavs):
            lo[a, :, 0], hi[a, :, 0] = u.speed_min_mps, u.speed_max_mps
            lo[a, :, 1], hi[a, :, 1] = -u.heading_change_max_rad, u.heading_change_max_rad
            for k, c in enumerate(u.fixed_controls):
                lo[a, k], hi[a, k] = c, c
        return lo, hi

    # -- files -----------------------------------------------------------------------------

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": WINDOW_FORMAT,
            "step": self.step, "dt_s": self.dt_s, "horizon_steps": self.horizon_steps,
            "uavs": [_uav_to_dict(u) for u in self.uavs],
            "target_names": list(self.target_names),
            "track_mean": self.track_mean.tolist(), "track_cov": self.track_cov.tolist(),
            "process_noise_psd": self.process_noise_psd,
            "buildings": [{"name": b.name, "footprint_m": [list(p) for p in b.footprint_m],
                           "height_m": b.height_m} for b in self.buildings],
            "importance": {"means_m": [list(p) for p in self.importance.means_m],
                           "sigma_m": self.importance.sigma_m, "form": self.importance.form},
            "separation_min_m": self.separation_min_m, "determinant": self.determinant,
            "los_mode": self.los_mode, "los_margin_m": self.los_margin_m,
            "comm_limited": self.comm_limited, "arc_substeps": self.arc_substeps,
            "arc_margin_m": self.arc_margin_m,
            "area_m": None if self.area_m is None else [list(p) for p in self.area_m],
            "terminal_loiter": self.terminal_loiter,
            "integration": self.integration,
            "integration_subintervals": self.integration_subintervals,
            "meta": self.meta,
        }

    def save(self, path: str | Path) -> Path:
        """Write the window as JSON (atomically)."""
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(self.to_dict(), indent=1), encoding="utf-8")
        return Path(path)


def _uav_to_dict(u: WindowUav) -> dict[str, Any]:
    return {
        "name": u.name, "xy_m": list(u.xy_m), "heading_rad": u.heading_rad, "speed_mps": u.speed_mps,
        "speed_min_mps": u.speed_min_mps, "speed_max_mps": u.speed_max_mps,
        "heading_change_max_rad": u.heading_change_max_rad, "altitude_m": u.altitude_m,
        "comm_radius_m": u.comm_radius_m,
        "radar": {"range_std_m": u.radar.range_std_m, "azimuth_std_deg": u.radar.azimuth_std_deg,
                  "elevation_std_deg": u.radar.elevation_std_deg,
                  "range_max_m": u.radar.range_max_m},
        "fixed_controls": [list(c) for c in u.fixed_controls],
        "prior_controls": None if u.prior_controls is None else [list(c) for c in u.prior_controls],
    }


def window_from_dict(d: Any, source: str = "<dict>") -> Window:
    """Rebuild a :class:`Window` from :meth:`Window.to_dict` output, validated with the
    scenario's rules and messages: a bad field raises :class:`~minlp_track.core.errors.WindowFieldError`
    naming its key, the value and the rule; unknown keys are errors."""
    top = Table(d, "", source, WindowFieldError)
    fmt = top.raw("format")
    if fmt != WINDOW_FORMAT:
        raise top.fail("format", fmt, f"expected {WINDOW_FORMAT!r}")
    step = top.integer("step", 0, maximum=RUN_STEPS_MAX, why="a window is at a step of a run")
    dt_s = top.number("dt_s", *DT_S)
    horizon = top.integer("horizon_steps", 1, maximum=HORIZON_STEPS_MAX, why=HORIZON_WHY)
    uavs = tuple(_read_uav(t, horizon) for t in top.tables("uavs", 1))
    for i, u in enumerate(uavs):
        if u.name in [v.name for v in uavs[:i]]:
            raise top.fail(f"uavs[{i}].name", u.name, "names must be unique")
    names = _read_names(top)
    mean = _read_array(top, "track_mean", (len(names), 4))
    if len(mean) and (np.abs(mean[:, :2]).max() > COORDINATE_MAX_M
                      or np.abs(mean[:, 2:]).max() > TRACK_VELOCITY_MAX_MPS):
        raise top.fail("track_mean", mean.tolist(), f"positions must lie within +-{COORDINATE_MAX_M:g} m, "
                       f"velocities within +-{TRACK_VELOCITY_MAX_MPS:g} m/s")
    cov = _read_covariances(top, len(names))
    buildings = tuple(read_buildings(top))
    area = top.rectangle("area_m", default=None)
    w = Window(
        step=step, dt_s=dt_s, horizon_steps=horizon, uavs=uavs, target_names=names,
        track_mean=mean, track_cov=cov,
        process_noise_psd=top.number("process_noise_psd", *PROCESS_NOISE), buildings=buildings,
        importance=read_importance(top.table("importance")),
        separation_min_m=top.number("separation_min_m", *SEPARATION_M),
        determinant=top.string("determinant", DETERMINANT_OF),
        los_mode=top.string("los_mode", ("segment", "line")),  # type: ignore[arg-type]
        los_margin_m=top.number("los_margin_m", *MARGIN_M),
        comm_limited=top.boolean("comm_limited"), arc_substeps=_arc_substeps(top),
        arc_margin_m=top.number("arc_margin_m", *MARGIN_M), area_m=area,
        terminal_loiter=top.boolean("terminal_loiter", default=True),
        integration=top.string("integration", INTEGRATION_RULES, default="discrete"),
        integration_subintervals=_subintervals(top),
        meta=_read_meta(top),
    )
    top.done()
    _check_uav_positions(top, w)
    if w.n_uavs > 1 and w.separation_min_m >= w.uavs[0].comm_radius_m:
        raise top.fail("separation_min_m", w.separation_min_m, f"must be below the planning UAV's comms "
                       f"radius {w.uavs[0].comm_radius_m} m (UAVs out of contact must not collide)")
    return w


#: Chords per step of the arc check, at most (each is tested against every building face).
ARC_SUBSTEPS_MAX = 64


def _arc_substeps(top: Table) -> int:
    n = top.integer("arc_substeps", 0)
    if n > ARC_SUBSTEPS_MAX:
        raise top.fail("arc_substeps", n, f"must be <= {ARC_SUBSTEPS_MAX} (4 chords already check a step's "
                       "arc to 0.2 m)")
    return n


def _subintervals(top: Table) -> int:
    n = top.integer("integration_subintervals", 1, default=4)
    if n > SUBINTERVALS_MAX:
        raise top.fail("integration_subintervals", n, f"must be <= {SUBINTERVALS_MAX} (each "
                       "sub-interval is a line-of-sight test of every UAV and target)")
    return n


def _read_uav(t: Table, horizon: int) -> WindowUav:
    speed_min = t.number("speed_min_mps", *SPEED_MPS)
    speed_max = t.number("speed_max_mps", *SPEED_MAX_MPS)
    if speed_min > speed_max:
        raise t.fail("speed_min_mps", speed_min, f"must be <= speed_max_mps = {speed_max}")
    turn = t.number("heading_change_max_rad", lambda x: 0 < x <= np.pi, "must be in (0, pi] rad per step")
    limits = (speed_min, speed_max, turn)
    fixed = _read_controls(t, "fixed_controls", limits)
    if len(fixed) > horizon:
        raise t.fail("fixed_controls", [list(c) for c in fixed], f"more than horizon_steps = {horizon} steps")
    prior = None if t.raw("prior_controls") is None else _read_controls(t, "prior_controls", limits)
    if prior is not None and not 1 <= len(prior) <= horizon:
        raise t.fail("prior_controls", [list(c) for c in prior],
                     f"must hold 1 to horizon_steps = {horizon} [speed_mps, heading_change_rad] pairs, "
                     "or null")
    speed = t.number("speed_mps", *SPEED_MPS)
    if speed > speed_max * (1 + 1e-9):
        raise t.fail("speed_mps", speed, f"must be <= speed_max_mps = {speed_max}")
    u = WindowUav(
        name=t.name(), xy_m=t.point("xy_m"), heading_rad=t.number("heading_rad", *HEADING_RAD),
        speed_mps=speed, speed_min_mps=speed_min, speed_max_mps=speed_max,
        heading_change_max_rad=turn, altitude_m=t.number("altitude_m", *HEIGHT_M),
        comm_radius_m=t.number("comm_radius_m", *LENGTH_M), radar=read_radar(t.table("radar")),
        fixed_controls=fixed, prior_controls=prior,
    )
    t.done()
    return u


def _read_controls(t: Table, name: str, limits: tuple[float, float, float] | None
                   ) -> tuple[tuple[float, float], ...]:
    """A list of ``[S, delta]`` pairs, each within ``limits`` = (S_min, S_max, |delta|_max) if given."""
    value = t.raw(name)
    if not isinstance(value, list):
        raise t.fail(name, value, "must be a list of [speed_mps, heading_change_rad] pairs")
    out = []
    for i, c in enumerate(value):
        def fail(rule: str, i: int = i, c: Any = c) -> Exception:
            return t.fail(f"{name}[{i}]", c, rule.replace("a point [x, y] of two numbers in metres",
                                                          "a pair [speed_mps, heading_change_rad]"))

        pair = as_point(c, fail)
        if limits is not None:
            lo, hi, turn = limits
            tol = 1e-9 * max(1.0, hi)
            if not (lo - tol <= pair[0] <= hi + tol and abs(pair[1]) <= turn * (1 + 1e-9)):
                raise t.fail(f"{name}[{i}]", c, f"outside the UAV's limits: speed in [{lo}, {hi}] m/s, "
                             f"|heading change| <= {turn} rad")
        out.append(pair)
    return tuple(out)


def _read_names(top: Table) -> tuple[str, ...]:
    names = top.raw("target_names")
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise top.fail("target_names", names, "must be a list of strings")
    for i, n in enumerate(names):
        problem = name_problem(n)
        if problem is not None:
            raise top.fail(f"target_names[{i}]", n, problem)
        if n in names[:i]:
            raise top.fail(f"target_names[{i}]", n, "names must be unique")
    return tuple(names)


#: Track means: positions within the coordinate range, velocities below 1e4 m/s; covariances'
#: variances below (1e7 m)^2.
TRACK_VELOCITY_MAX_MPS = 1e4
TRACK_VARIANCE_MAX = 1e14


def _read_array(top: Table, name: str, shape: tuple[int, ...]) -> NDArray[np.float64]:
    value = top.raw(name)
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise top.fail(name, value, f"must be a numeric array of shape {shape}") from None
    except OverflowError:  # an integer of 400 digits has no float
        raise top.fail(name, value, "must be finite (no NaN or infinity)") from None
    if arr.size == 0 and np.prod(shape) == 0:
        return arr.reshape(shape)
    if arr.shape != shape:
        raise top.fail(name, value, f"must have shape {shape} (one row per target name), not {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise top.fail(name, value, "must be finite (no NaN or infinity)")
    return arr


def _read_covariances(top: Table, n: int) -> NDArray[np.float64]:
    cov = _read_array(top, "track_cov", (n, 4, 4))
    for j in range(n):
        c = cov[j]
        if np.abs(c).max() > TRACK_VARIANCE_MAX:
            raise WindowFieldError(f"track_cov[{j}]", c.tolist(),
                                   f"entries must be <= {TRACK_VARIANCE_MAX:g} (m^2, m^2/s, m^2/s^2)",
                                   top.source)
        scale = max(1.0, float(np.abs(c).max()))
        if not np.allclose(c, c.T, rtol=1e-9, atol=1e-12 * scale):
            raise WindowFieldError(f"track_cov[{j}]", c.tolist(), "must be symmetric", top.source)
        try:
            np.linalg.cholesky(c)
        except np.linalg.LinAlgError:
            raise WindowFieldError(f"track_cov[{j}]", c.tolist(), "must be positive definite (a "
                                   "covariance: every variance > 0)", top.source) from None
    return cov


def _read_meta(top: Table) -> dict[str, Any]:
    meta = top.raw("meta", default={})
    if not isinstance(meta, dict):
        raise top.fail("meta", meta, "must be an object (free-form notes)")
    return dict(meta)


def _check_uav_positions(top: Table, w: Window) -> None:
    """Every UAV starts outside the buildings it cannot fly over (a wall, corner or roof within
    :data:`~minlp_track.core.validation.TOUCH_M` counts as inside), inside the area, and not at the
    point of another UAV (the separation (7) is between planar positions)."""
    from ..world.geometry import inside_buildings

    for i, u in enumerate(w.uavs):
        for j, other in enumerate(w.uavs[:i]):
            if np.hypot(u.xy_m[0] - other.xy_m[0], u.xy_m[1] - other.xy_m[1]) < TOUCH_M:
                raise WindowFieldError(f"uavs[{i}].xy_m", list(u.xy_m),
                                       f"at the point of uavs[{j}] {other.name!r}: two UAVs cannot be "
                                       "at one point", top.source)
        p = np.array([*u.xy_m, u.altitude_m])
        for b in w.buildings:
            if inside_buildings((b,), p, TOUCH_M):
                raise WindowFieldError(f"uavs[{i}].xy_m", list(u.xy_m),
                                       f"inside building {b.name!r} (or on a wall, corner or roof of it) "
                                       f"at altitude {u.altitude_m} m", top.source)
        if w.area_m is not None:
            (x0, y0), (x1, y1) = w.area_m
            if not (x0 <= u.xy_m[0] <= x1 and y0 <= u.xy_m[1] <= y1):
                raise WindowFieldError(f"uavs[{i}].xy_m", list(u.xy_m),
                                       f"outside area_m {[list(q) for q in w.area_m]}", top.source)


def nothing_to_plan(w: Window) -> tuple[str, Any, str] | None:
    """``(key, value, rule)`` if every plan of ``w`` has objective 0 — no targets, or an
    importance γ (31) of 0 at every target's every predicted position (far from every mean for
    ``sigma_m``: the exponential underflows) — else None. A gap would be 0/0 there."""
    if w.n_targets == 0:
        return "target_names", [], "no targets: nothing to plan (every plan's objective is 0)"
    if not np.any(w.gamma > 0):
        return ("importance.sigma_m", w.importance.sigma_m, "the importance is 0 at every predicted "
                "target position (all are too far from every mean for this sigma): nothing to plan "
                "(every plan's objective is 0)")
    return None


def check_plannable(w: Window, source: str = "<window>") -> None:
    """Refuse a window that is valid field by field but has nothing true to plan.

    - Nothing to plan (:func:`nothing_to_plan`): no targets, or no importance anywhere; every
      plan's objective is 0 (and a gap would be 0/0).
    - A target whose track over the window — the straight line of its predicted positions from
      time 0 to step H — passes through a building or touches one (within
      :data:`~minlp_track.core.validation.TOUCH_M`): no UAV sees it inside, so every plan scores alike
      there, while the bounds do not know it (a "certified gap" of 53 % was printed on a window
      where every plan is optimal); on a wall it is seen or hidden only by rounding.

    The closed loop can build such windows (a UAV that has lost every target; an estimate
    extrapolated through a corner: 49 of 3,600 windows of 20 runs of the default scenario with 3
    UAVs from random starts), so :class:`Window` and :func:`window_from_dict` (which census files
    are read back with) accept them; :func:`load_window`, the reader of ``--window`` files, calls
    this.

    Raises
    ------
    WindowFieldError
        Naming ``target_names`` or ``track_mean[j]``, the value and the building.
    """
    from ..world.geometry import segment_polygon_overlap

    empty = nothing_to_plan(w)
    if empty is not None:
        raise WindowFieldError(*empty, source)
    start, end = w.predicted_mean[:, 0, :2], w.predicted_mean[:, -1, :2]
    for b in w.buildings:
        hits = segment_polygon_overlap(start, end, b.footprint_m, TOUCH_M)
        if hits.any():
            j = int(np.argmax(hits))
            raise WindowFieldError(
                f"track_mean[{j}]", w.track_mean[j].tolist(),
                f"target {w.target_names[j]!r}: its track from {start[j].round(3).tolist()} (time 0) to "
                f"{end[j].round(3).tolist()} (step {w.horizon_steps}) passes through or touches building "
                f"{b.name!r}: no UAV can see it there, and the bounds do not know it", source)


class _DuplicateKeyError(json.JSONDecodeError):
    pass


def _no_duplicate_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """A JSON object's fields, refusing a key given twice (json keeps the last one silently)."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _DuplicateKeyError(f"the key {key!r} appears twice in one object", "", 0)
        out[key] = value
    return out


def load_window(path: str | Path) -> Window:
    """Read a window written by :meth:`Window.save`: validated by :func:`window_from_dict`, then
    refused if it has nothing true to plan (:func:`check_plannable`)."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"), object_pairs_hook=_no_duplicate_keys)
    except OSError as exc:
        raise WindowFileError(f"{p}: cannot be read ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        raise WindowFileError(f"{p}: not UTF-8 text (byte {exc.start}): not a window file") from None
    except json.JSONDecodeError as exc:
        raise WindowFileError(f"{p}: not valid JSON: {exc}") from None
    except RecursionError:
        raise WindowFileError(f"{p}: not a window: nested too deeply") from None
    w = window_from_dict(data, str(p))
    check_plannable(w, str(p))
    return w
