r"""The planning window: one instance of problem (1)–(30), as frozen data.

A :class:`Window` is the seam between the simulator and every solver: the simulator builds it from
one UAV's own knowledge (its fused picture, its neighbours' states and shared plans), solvers only
read it, and it round-trips through JSON so one window can be solved again anywhere.

Controls
--------
A plan for the window is an array ``controls`` of shape ``(U, H, 2)``: for each window UAV
(index 0 is the planning UAV *i*, the rest its neighbours) and each step, the speed S (m/s) and the
heading change δ (rad) held over that step (see :mod:`minlp_track.dynamics`). Batches of plans
have shape ``(B, U, H, 2)``.

Targets' future
---------------
No future measurement value is known inside a window: the targets' predicted means are the fused
tracks extrapolated with the constant-velocity model, :math:`\hat X_{j,k} = \Phi^k X_j(t_c)`, and
only whether (line of sight) and how well (the radar's converted covariance at the predicted
geometry) each UAV would measure them depends on the plan.

Where windows come from
-----------------------
The builders are in :mod:`minlp_track.simulation`:

- :func:`~minlp_track.simulation.build_window` — UAV *i*'s window from the loop's state at one
  step (its fused tracks, its neighbours' states, shared and committed plans); the closed loop
  calls it for every UAV at every step;
- :func:`~minlp_track.simulation.window_at` — the window UAV *i* had at step *k* of a seeded
  closed-loop run (the run is stopped there): the window a solver should be measured on;
- :func:`~minlp_track.simulation.synthetic_window` — a reproducible window without running the
  loop (file starts, every target at its true state with a diagonal covariance), for tests and
  benchmarks.

A saved window is read back with :func:`load_window` (a JSON file written by
:meth:`Window.save`) or :func:`window_from_dict` (the dictionary of :meth:`Window.to_dict`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .fileio import atomic_path
from .geometry import LosMode
from .importance import gamma
from .scenario import Building, Importance, Radar
from .tracking import cv_discrete

WINDOW_FORMAT = "minlp-track-window/1"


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
    terminal_loiter:
        Every UAV's final state must have a clear loiter circle (hard turn at minimum speed, see
        :func:`minlp_track.dynamics.loiter_violation`). Not in the paper: it makes the receding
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
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        j = len(self.target_names)
        mean = np.asarray(self.track_mean, dtype=float).reshape(j, 4)
        cov = np.asarray(self.track_cov, dtype=float).reshape(j, 4, 4)
        mean.setflags(write=False)
        cov.setflags(write=False)
        object.__setattr__(self, "track_mean", mean)
        object.__setattr__(self, "track_cov", cov)
        if self.horizon_steps < 1:
            raise ValueError(f"horizon_steps = {self.horizon_steps!r}: must be >= 1")
        if not self.uavs:
            raise ValueError("uavs = (): a window needs its planning UAV")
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


class WindowFileError(ValueError):
    """A window file is missing, unreadable or malformed (names the file and the field)."""


def window_from_dict(d: dict[str, Any], source: str = "<dict>") -> Window:
    """Rebuild a :class:`Window` from :meth:`Window.to_dict` output."""
    if d.get("format") != WINDOW_FORMAT:
        raise WindowFileError(f"{source}: format = {d.get('format')!r}: expected {WINDOW_FORMAT!r}")
    try:
        uavs = tuple(
            WindowUav(
                name=u["name"], xy_m=(float(u["xy_m"][0]), float(u["xy_m"][1])),
                heading_rad=float(u["heading_rad"]), speed_mps=float(u["speed_mps"]),
                speed_min_mps=float(u["speed_min_mps"]), speed_max_mps=float(u["speed_max_mps"]),
                heading_change_max_rad=float(u["heading_change_max_rad"]),
                altitude_m=float(u["altitude_m"]), comm_radius_m=float(u["comm_radius_m"]),
                radar=Radar(**u["radar"]),
                fixed_controls=tuple((float(a), float(b)) for a, b in u["fixed_controls"]),
                prior_controls=None if u["prior_controls"] is None
                else tuple((float(a), float(b)) for a, b in u["prior_controls"]),
            )
            for u in d["uavs"]
        )
        return Window(
            step=int(d["step"]), dt_s=float(d["dt_s"]), horizon_steps=int(d["horizon_steps"]),
            uavs=uavs, target_names=tuple(d["target_names"]),
            track_mean=np.asarray(d["track_mean"], dtype=float).reshape(-1, 4),
            track_cov=np.asarray(d["track_cov"], dtype=float).reshape(-1, 4, 4),
            process_noise_psd=float(d["process_noise_psd"]),
            buildings=tuple(Building(b["name"], tuple((float(x), float(y)) for x, y in b["footprint_m"]),
                                     float(b["height_m"])) for b in d["buildings"]),
            importance=Importance(tuple((float(x), float(y)) for x, y in d["importance"]["means_m"]),
                                  float(d["importance"]["sigma_m"]), d["importance"]["form"]),
            separation_min_m=float(d["separation_min_m"]), determinant=d["determinant"],
            los_mode=d["los_mode"], los_margin_m=float(d["los_margin_m"]),
            comm_limited=bool(d["comm_limited"]), arc_substeps=int(d["arc_substeps"]),
            arc_margin_m=float(d["arc_margin_m"]),
            area_m=None if d.get("area_m") is None else (
                (float(d["area_m"][0][0]), float(d["area_m"][0][1])),
                (float(d["area_m"][1][0]), float(d["area_m"][1][1]))),
            terminal_loiter=bool(d.get("terminal_loiter", True)),
            meta=dict(d.get("meta", {})),
        )
    except KeyError as exc:
        raise WindowFileError(f"{source}: missing field {exc.args[0]!r}") from None
    except (TypeError, ValueError) as exc:
        raise WindowFileError(f"{source}: malformed window: {exc}") from None


def load_window(path: str | Path) -> Window:
    """Read a window written by :meth:`Window.save`."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise WindowFileError(f"{p}: cannot be read ({exc.strerror or exc})") from None
    except json.JSONDecodeError as exc:
        raise WindowFileError(f"{p}: not valid JSON: {exc}") from None
    return window_from_dict(data, str(p))
