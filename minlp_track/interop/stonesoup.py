r"""Stone Soup interchange: a closed-loop run as Stone Soup objects, and back.

Stone Soup (PyPI ``stonesoup``; ``pip install 'minlp-track[stonesoup]'``) is the tracking field's
open framework; with a run in its types, its metrics (OSPA, GOSPA, SIAP, …) and plotters apply
to our runs unchanged.

The mapping
-----------
* Time: step :math:`k` is ``start + k·dt`` (``start`` a ``datetime``, default 2000-01-01 00:00).
* Each target's truth is a ``GroundTruthPath`` (``id`` = the target's name) of
  ``GroundTruthState``\ s with the state vector :math:`(x, y)` in metres, one per step.
* Each UAV's picture is a set of ``Track``\ s, one per target it ever held (``id`` =
  ``"UAV/target"``), of ``GaussianState``\ s: the fused track's position mean :math:`(x, y)` and
  its 2 × 2 position covariance (m²) at every step the UAV held the track. A dropped and
  re-acquired track is one ``Track`` with a gap.
* Each UAV's own path is a ``GroundTruthPath`` (``id`` = the UAV's name) of :math:`(x, y)`
  states, the heading in its metadata.

:func:`from_stonesoup` is the inverse (the round trip is exact: a test), so tracks made or
changed in Stone Soup come back as the arrays our metrics and plots read.

Visibility
----------
:func:`obstacles` gives the scenario's buildings as Stone Soup ``Obstacle`` platforms. Stone
Soup's visibility is a 2-D ray cast against their edges; ours is the 3-D segment test of
(15)–(25). While every building is taller than both ends of the sight line, the two agree (a
segment below the roofs meets a prism exactly where its ground projection meets the
footprint): ``tests/integration/test_stonesoup.py`` checks that on random pairs in the default scenario.
"""

from __future__ import annotations

import datetime as dt
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ..loop.simulation import RunResult
    from ..world.entities import Scenario

#: Step 0's time when none is given.
START = dt.datetime(2000, 1, 1)


def _require() -> None:
    try:
        import stonesoup  # noqa: F401
    except ImportError:
        raise ImportError("Stone Soup is not installed: pip install 'minlp-track[stonesoup]' "
                          "(PyPI stonesoup)") from None


@dataclass(frozen=True, eq=False)
class TrackHistory:
    """What a run's pictures and truths are (the part of
    :class:`~minlp_track.loop.simulation.RunResult` a tracking tool reads), from a run or from its
    ``simulate --json`` file. Arrays are indexed by step 0…K; NaN where a UAV holds no track."""

    dt_s: float
    uav_names: tuple[str, ...]
    target_names: tuple[str, ...]
    uav_xy_m: NDArray[np.float64]  # (U, K+1, 2)
    uav_heading_rad: NDArray[np.float64]  # (U, K+1)
    target_xy_m: NDArray[np.float64]  # (J, K+1, 2)
    track_xy_m: NDArray[np.float64]  # (U, J, K+1, 2)
    track_cov_xy_m2: NDArray[np.float64]  # (U, J, K+1, 2, 2)

    def __post_init__(self) -> None:
        n_u, n_j, n_k = len(self.uav_names), len(self.target_names), self.target_xy_m.shape[1]
        expect = {"uav_xy_m": (n_u, n_k, 2), "uav_heading_rad": (n_u, n_k), "target_xy_m": (n_j, n_k, 2),
                  "track_xy_m": (n_u, n_j, n_k, 2), "track_cov_xy_m2": (n_u, n_j, n_k, 2, 2)}
        for name, shape in expect.items():
            got = np.shape(getattr(self, name))
            if got != shape:
                raise ValueError(f"TrackHistory.{name}: shape {got}, expected {shape} "
                                 f"({n_u} UAVs, {n_j} targets, {n_k} steps)")
        if not (math.isfinite(self.dt_s) and self.dt_s > 0):
            raise ValueError(f"TrackHistory.dt_s: {self.dt_s!r}, must be a positive number of seconds")

    @property
    def n_steps(self) -> int:
        """K + 1: the number of recorded steps."""
        return int(self.target_xy_m.shape[1])

    @classmethod
    def from_run(cls, run: RunResult) -> TrackHistory:
        return cls(run.dt_s, tuple(run.uav_names), tuple(run.target_names), run.uav_xy_m,
                   run.uav_heading_rad, run.target_xy_m, run.track_xy_m, run.track_cov_xy)

    @classmethod
    def from_json_dict(cls, d: dict[str, Any], source: str = "<dict>") -> TrackHistory:
        """From ``RunResult.to_json_dict()`` (``simulate --json``); None entries are NaN."""
        need = ("dt_s", "uav_names", "target_names", "uav_xy_m", "uav_heading_rad", "target_xy_m",
                "track_xy_m", "track_cov_xy_m2")
        missing = [k for k in need if k not in d]
        if missing:
            raise ValueError(f"{source}: not a run file of `minlp-track simulate --json` with tracks "
                             f"(missing {', '.join(missing)}; files written before the tracks were "
                             "recorded lack them)")

        def arr(key: str) -> NDArray[np.float64]:
            return np.array(d[key], dtype=float)  # None → NaN

        return cls(float(d["dt_s"]), tuple(d["uav_names"]), tuple(d["target_names"]), arr("uav_xy_m"),
                   arr("uav_heading_rad"), arr("target_xy_m"), arr("track_xy_m"), arr("track_cov_xy_m2"))

    @classmethod
    def load_json(cls, path: str | Path) -> TrackHistory:
        """From a ``minlp-track simulate --json`` file."""
        p = Path(path)
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as exc:
            raise ValueError(f"{p}: cannot read a run file: {exc}") from None
        if not isinstance(data, dict):
            raise ValueError(f"{p}: not a run file of `minlp-track simulate --json`")
        return cls.from_json_dict(data, str(p))


@dataclass(frozen=True, eq=False)
class StoneSoupRun:
    """A run in Stone Soup's types (module docstring)."""

    truths: frozenset[Any]  # GroundTruthPath per target
    tracks: dict[str, frozenset[Any]]  # UAV name → its Tracks
    uav_paths: frozenset[Any]  # GroundTruthPath per UAV
    timestamps: tuple[dt.datetime, ...]
    uav_names: tuple[str, ...]  # our order of the UAVs and targets (Stone Soup's sets have none)
    target_names: tuple[str, ...]

    def truth(self, name: str) -> Any:
        """The target ``name``'s truth path."""
        return next(t for t in self.truths if t.id == name)


def timestamps(n_steps: int, dt_s: float, start: dt.datetime = START) -> tuple[dt.datetime, ...]:
    """Step k's time: ``start + k·dt``."""
    return tuple(start + dt.timedelta(seconds=k * dt_s) for k in range(n_steps))


def to_stonesoup(history: TrackHistory | RunResult, start: dt.datetime = START) -> StoneSoupRun:
    """The run as Stone Soup objects (module docstring)."""
    _require()
    from stonesoup.types.array import CovarianceMatrix, StateVector
    from stonesoup.types.groundtruth import GroundTruthPath, GroundTruthState
    from stonesoup.types.state import GaussianState
    from stonesoup.types.track import Track

    h = history if isinstance(history, TrackHistory) else TrackHistory.from_run(history)
    times = timestamps(h.n_steps, h.dt_s, start)
    truths = frozenset(
        GroundTruthPath([GroundTruthState(StateVector(h.target_xy_m[j, k]), timestamp=t)
                         for k, t in enumerate(times)], id=name)
        for j, name in enumerate(h.target_names))
    uav_paths = frozenset(
        GroundTruthPath([GroundTruthState(StateVector(h.uav_xy_m[u, k]), timestamp=t,
                                          metadata={"heading_rad": float(h.uav_heading_rad[u, k])})
                         for k, t in enumerate(times)], id=name)
        for u, name in enumerate(h.uav_names))
    tracks: dict[str, frozenset[Any]] = {}
    for u, uav in enumerate(h.uav_names):
        own = []
        for j, target in enumerate(h.target_names):
            held = np.flatnonzero(~np.isnan(h.track_xy_m[u, j, :, 0]))
            if held.size:
                own.append(Track([GaussianState(StateVector(h.track_xy_m[u, j, k]),
                                                CovarianceMatrix(h.track_cov_xy_m2[u, j, k]),
                                                timestamp=times[k]) for k in held],
                                 id=f"{uav}/{target}"))
        tracks[uav] = frozenset(own)
    return StoneSoupRun(truths, tracks, uav_paths, times, h.uav_names, h.target_names)


def from_stonesoup(run: StoneSoupRun, dt_s: float) -> TrackHistory:
    """Our arrays from Stone Soup objects laid out as :func:`to_stonesoup` makes them: truths and
    UAV paths (ids: ``run.target_names``, ``run.uav_names``) with a state at every time of
    ``run.timestamps``; tracks named ``"UAV/target"`` (a state at a time not in
    ``run.timestamps`` is an error, naming it)."""
    index = {t: k for k, t in enumerate(run.timestamps)}
    n_k = len(run.timestamps)
    targets, uavs = run.target_names, run.uav_names
    for what, names, paths in (("targets", targets, run.truths), ("UAVs", uavs, run.uav_paths)):
        if sorted(names) != sorted(p.id for p in paths):
            raise ValueError(f"the run's {what} {sorted(names)} and its paths' ids "
                             f"{sorted(p.id for p in paths)} differ")

    def path_array(path: Any, what: str) -> NDArray[np.float64]:
        out = np.full((n_k, 2), np.nan)
        for s in path.states:
            if s.timestamp not in index:
                raise ValueError(f"{what} {path.id}: a state at {s.timestamp}, not a step's time")
            out[index[s.timestamp]] = np.asarray(s.state_vector, dtype=float).ravel()[:2]
        return out

    by_name = {p.id: p for p in run.truths}
    target_xy = np.stack([path_array(by_name[n], "truth") for n in targets])
    uav_by_name = {p.id: p for p in run.uav_paths}
    uav_xy = np.stack([path_array(uav_by_name[n], "UAV path") for n in uavs])
    heading = np.array([[s.metadata.get("heading_rad", np.nan) for s in uav_by_name[n].states] for n in uavs],
                       dtype=float)
    track_xy = np.full((len(uavs), len(targets), n_k, 2), np.nan)
    track_cov = np.full((len(uavs), len(targets), n_k, 2, 2), np.nan)
    for u, uav in enumerate(uavs):
        for track in run.tracks.get(uav, ()):
            owner, _, target = str(track.id).partition("/")
            if owner != uav or target not in targets:
                raise ValueError(f"track {track.id!r} of UAV {uav}: expected the id 'UAV/target' "
                                 f"with a target of the run")
            j = targets.index(target)
            for s in track.states:
                if s.timestamp not in index:
                    raise ValueError(f"track {track.id}: a state at {s.timestamp}, not a step's time")
                k = index[s.timestamp]
                track_xy[u, j, k] = np.asarray(s.state_vector, dtype=float).ravel()[:2]
                track_cov[u, j, k] = np.asarray(s.covar, dtype=float)[:2, :2]
    return TrackHistory(float(dt_s), uavs, targets, uav_xy, heading, target_xy, track_xy, track_cov)


def stonesoup_distances(run: StoneSoupRun, uav: str, c: float, p: float) -> dict[str, NDArray[np.float64]]:
    """Stone Soup's own OSPA and GOSPA (α = 2) between UAV ``uav``'s tracks and the truths at every
    step: ``{"ospa": (K+1,), "gospa": (K+1,)}`` (the reference for :mod:`minlp_track.estimation.metrics`)."""
    _require()
    from stonesoup.metricgenerator.ospametric import GOSPAMetric, OSPAMetric

    o_metric, g_metric = OSPAMetric(c=c, p=p), GOSPAMetric(c=c, p=p)
    out = {"ospa": np.zeros(len(run.timestamps)), "gospa": np.zeros(len(run.timestamps))}
    est_at: dict[dt.datetime, list[Any]] = {t: [] for t in run.timestamps}
    truth_at: dict[dt.datetime, list[Any]] = {t: [] for t in run.timestamps}
    for tr in run.tracks.get(uav, ()):
        for s in tr.states:
            est_at.setdefault(s.timestamp, []).append(s)
    for path in run.truths:
        for s in path.states:
            truth_at.setdefault(s.timestamp, []).append(s)
    for k, t in enumerate(run.timestamps):
        est, truth = est_at[t], truth_at[t]
        if not est and not truth:  # Stone Soup needs a state to know the time
            continue
        out["ospa"][k] = float(o_metric.compute_OSPA_distance(est, truth).value)
        out["gospa"][k] = float(g_metric.compute_gospa_metric(est, truth)[0].value["distance"])
    return out


def obstacles(scenario: Scenario) -> frozenset[Any]:
    """The scenario's buildings as Stone Soup ``Obstacle`` platforms (footprints in the plane)."""
    _require()
    from stonesoup.platform.base import Obstacle
    from stonesoup.platform.shape import Shape
    from stonesoup.types.array import StateVector
    from stonesoup.types.state import State

    out = []
    for b in scenario.buildings:
        fp = np.asarray(b.footprint_m, dtype=float)
        out.append(Obstacle(shape=Shape(shape_data=fp.T), states=[State(StateVector([0.0, 0.0]))],
                            position_mapping=(0, 1)))
    return frozenset(out)


def stonesoup_visible(scenario: Scenario, sensor_xy: NDArray[np.float64],
                      target_xy: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Stone Soup's 2-D visibility from each ``sensor_xy[i]`` to ``target_xy[i]`` (``(n, 2)``)
    among the scenario's buildings (a ``RadarBearingRange`` with the buildings as obstacles)."""
    _require()
    from stonesoup.platform.base import FixedPlatform
    from stonesoup.sensor.radar.radar import RadarBearingRange
    from stonesoup.types.array import CovarianceMatrix, StateVector
    from stonesoup.types.state import State

    obs = obstacles(scenario)
    out = np.zeros(len(sensor_xy), dtype=bool)
    for i, (a, b) in enumerate(zip(np.asarray(sensor_xy, float), np.asarray(target_xy, float), strict=True)):
        radar = RadarBearingRange(ndim_state=2, position_mapping=(0, 1),
                                  noise_covar=CovarianceMatrix(np.eye(2)), obstacles=set(obs))
        FixedPlatform(states=[State(StateVector(a))], position_mapping=(0, 1), sensors=[radar])
        out[i] = bool(np.all(radar.is_visible(State(StateVector(b)))))
    return out
