r"""The decentralized receding-horizon closed loop (Section II of the paper).

One step at time :math:`t_k = k\,\Delta t` reads like the algorithm:

1. **sense** — every UAV measures every target it can see (segment line of sight, range) and
   updates its own Kalman filter of that target (predicting it from :math:`t_{k-1}` first);
2. **exchange and fuse** — every UAV hears the messages of its neighbours :math:`N_i(t_k)` and
   replaces its tracks by its fused picture (10)–(11) (:mod:`minlp_track.estimation.fusion`); tracks without
   information for ``drop_after_steps`` steps are dropped;
3. **plan** — every UAV builds its own :class:`~minlp_track.problem.window.Window` from its own picture
   (no UAV sees the whole) and plans for itself and its neighbours;
4. **fly** — every UAV flies the first step of its own plan; the targets move on their routes.

Separation between UAVs in contact (a stated rule; the paper leaves it open)
----------------------------------------------------------------------------
Every UAV plans for its neighbours too, but each flies only its own plan, so two plans made from
two pictures need not agree. The UAVs therefore decide in a fixed priority order (their index):
UAV i plans after its lower-indexed neighbours have broadcast this step's choice, and its window
pins their first step to it (``WindowUav.fixed_controls``). Separation (7) between i and such a
neighbour at the next sample is then a constraint of i's own plan. UAVs *not* in contact cannot
come within ε₁ in one step when :math:`C_i > \varepsilon_1 + (S^{max}_i + S^{max}_j)\Delta t`,
which :func:`check_contact_margin` verifies for the scenario (the paper's argument after (7)).

All randomness comes from one seed: the measurement noise from one stream, the random starts from
another, and each (step, UAV) planning call from its own keyed stream, so a run is reproducible
exactly and independent of how many plans are evaluated elsewhere.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import atomic_path
from ..estimation.fusion import Message, exchange, fuse_picture, neighbours
from ..estimation.tracking import (
    Track,
    covariance_determinant,
    cv_discrete,
    init_track,
    predict_track,
    update_track,
)
from ..planning.base import Planner
from ..planning.nelder_mead import NelderMeadPlanner
from ..problem.window import Window, WindowUav
from ..world.dynamics import (
    UavState,
    arc_displacement,
    dubins_step,
    initial_uav_states,
    loiter_violation,
    random_uav_starts,
    rollout_arrays,
    targets_at,
)
from ..world.entities import Scenario, Uav
from ..world.geometry import Faces, blocked, building_faces, inside_buildings
from ..world.sensing import detectable, ground_observation, measure

STREAM_STARTS, STREAM_NOISE, STREAM_PLAN = 0, 1, 2


def check_contact_margin(scenario: Scenario, n_uavs: int) -> list[str]:
    """Pairs of UAVs for which out-of-contact does *not* imply no collision within one step."""
    bad = []
    uavs = scenario.uavs[:n_uavs]
    dt, eps = scenario.time.dt_s, scenario.team.separation_min_m
    for a in range(len(uavs)):
        for b in range(a + 1, len(uavs)):
            need = eps + (uavs[a].speed_max_mps + uavs[b].speed_max_mps) * dt
            comms = min(uavs[a].comm_radius_m, uavs[b].comm_radius_m)
            if comms <= need:
                bad.append(f"{uavs[a].name}-{uavs[b].name}: comms {comms:g} m "
                           f"<= eps1 + (S_max,a + S_max,b) dt = {need:g} m")
    return bad


def shift_plan(
    controls: NDArray[np.float64], scenario: Scenario | None = None, uav: int = 0,
    state: UavState | None = None, area: tuple[tuple[float, float], tuple[float, float]] | None = None,
) -> tuple[tuple[float, float], ...]:
    """A plan shifted by one step (its first control has been flown), one control appended.

    Without ``scenario`` the last control is repeated. With it (and the UAV's current
    ``state``), the appended step is the first step of the loiter circle — hard turn at minimum
    speed — in whichever direction leaves a clear circle at the new final state: if the old plan
    ended with a clear circle, this shifted plan ends on the same circle, so it is feasible again
    (recursive feasibility of the receding horizon, as far as buildings and the area go).
    """
    c = np.asarray(controls, dtype=float)
    options = [np.concatenate([c[1:], c[-1:]], axis=0)]
    if scenario is not None and state is not None:
        spec = scenario.uavs[uav]
        best, best_v = options[0], np.inf
        for sign in (1.0, -1.0):
            cand = np.concatenate([c[1:], [[spec.speed_min_mps, sign * spec.heading_change_max_rad]]])
            xy, th = rollout_arrays(np.array(state.xy_m), state.heading_rad, cand[:, 0], cand[:, 1],
                                    scenario.time.dt_s)
            v = float(loiter_violation(scenario.buildings, area, xy[-1], th[-1], spec.altitude_m,
                                       spec.speed_min_mps, spec.heading_change_max_rad,
                                       scenario.time.dt_s))
            if v < best_v:
                best, best_v = cand, v
        options = [best]
    return tuple((float(s), float(d)) for s, d in options[0])


@dataclass(frozen=True)
class LoopOptions:
    """Settings of the closed loop that are not part of the scenario."""

    horizon_steps: int | None = None  # None: the scenario's time.horizon_steps
    los_mode: str = "segment"
    comm_limited: bool = True
    arc_substeps: int = 4
    arc_margin_m: float = 1.0
    keep_in_area: bool = True
    integration: str = "discrete"  # the windows' covariance rule (Window.integration)
    integration_subintervals: int = 4


def build_window(
    scenario: Scenario, step: int, owner: int, members: list[int], states: list[UavState],
    tracks: dict[int, Track], shared: dict[int, NDArray[np.float64]],
    committed: dict[int, NDArray[np.float64]], options: LoopOptions,
) -> Window:
    """UAV ``owner``'s planning window from what it knows at ``step``.

    ``members`` are the window's UAVs (owner first); ``shared`` the plans they broadcast last
    step; ``committed`` the plans already chosen this step by higher-priority neighbours.
    """
    horizon = options.horizon_steps or scenario.time.horizon_steps
    wuavs = []
    for u in members:
        spec = scenario.uavs[u]
        fixed: tuple[tuple[float, float], ...] = ()
        prior: tuple[tuple[float, float], ...] | None = None
        if u in committed:
            c = committed[u]
            fixed = ((float(c[0, 0]), float(c[0, 1])),)
            prior = tuple((float(s), float(d)) for s, d in _fit(c, horizon))
        elif u in shared:
            area = scenario.world.extent_m if options.keep_in_area else None
            prior = shift_plan(_fit(shared[u], horizon), scenario, u, states[u], area)
        s = states[u]
        wuavs.append(WindowUav(spec.name, s.xy_m, s.heading_rad, s.speed_mps, spec.speed_min_mps,
                               spec.speed_max_mps, spec.heading_change_max_rad, spec.altitude_m,
                               spec.comm_radius_m, spec.radar, fixed, prior))
    ids = sorted(tracks)
    mean = np.array([tracks[j].mean for j in ids]).reshape(len(ids), 4)
    cov = np.array([tracks[j].cov for j in ids]).reshape(len(ids), 4, 4)
    return Window(
        step=step, dt_s=scenario.time.dt_s, horizon_steps=horizon, uavs=tuple(wuavs),
        target_names=tuple(scenario.targets[j].name for j in ids), track_mean=mean, track_cov=cov,
        process_noise_psd=scenario.tracking.process_noise_psd, buildings=scenario.buildings,
        importance=scenario.importance, separation_min_m=scenario.team.separation_min_m,
        determinant=scenario.tracking.determinant, los_mode=options.los_mode,  # type: ignore[arg-type]
        comm_limited=options.comm_limited, arc_substeps=options.arc_substeps,
        arc_margin_m=options.arc_margin_m,
        area_m=scenario.world.extent_m if options.keep_in_area else None,
        integration=options.integration, integration_subintervals=options.integration_subintervals,
        meta={"scenario": scenario.name, "owner": scenario.uavs[owner].name},
    )


class _Captured(Exception):
    def __init__(self, window: Window) -> None:
        self.window = window


def window_at(
    scenario: Scenario, n_uavs: int, step: int, seed: int, uav: int = 0,
    planner: Planner | None = None, options: LoopOptions | None = None, random_starts: bool = False,
    progress: Callable[[int], None] | None = None,
) -> Window:
    """UAV ``uav``'s planning window at ``step`` of a closed-loop run (the run stops there).

    This is the window a solver should be measured on: built from a real fused picture, with the
    neighbours and shared plans the loop had at that moment. ``progress(k)`` is called after each
    step of the run (building a window at a late step takes a while).
    """
    if not 0 <= uav < n_uavs:
        raise ValueError(f"uav = {uav!r}: must be in 0..{n_uavs - 1}")

    def grab(k: int, i: int, window: Window) -> None:
        if k == step and i == uav:
            raise _Captured(window)

    try:
        simulate(scenario, n_uavs, step + 1, seed, planner, options, random_starts, progress=progress,
                 on_window=grab)
    except _Captured as got:
        return got.window
    raise AssertionError("unreachable: the run passes every (step, uav)")


def _fit(plan: NDArray[np.float64], horizon: int) -> NDArray[np.float64]:
    """A plan cut or padded (last control repeated) to ``horizon`` steps."""
    p = np.asarray(plan, dtype=float)
    if len(p) >= horizon:
        return p[:horizon]
    return np.concatenate([p, np.repeat(p[-1:], horizon - len(p), axis=0)], axis=0)


@dataclass(frozen=True, eq=False)
class RunResult:
    """Everything a closed-loop run produced (arrays indexed by step 0…K)."""

    scenario: str
    seed: int
    dt_s: float
    uav_names: tuple[str, ...]
    target_names: tuple[str, ...]
    uav_xy_m: NDArray[np.float64]  # (U, K+1, 2)
    uav_heading_rad: NDArray[np.float64]  # (U, K+1)
    target_xy_m: NDArray[np.float64]  # (J, K+1, 2)
    det_uav: NDArray[np.float64]  # (U, J, K+1) |Σ| of each UAV's track after fusion, NaN if none
    measured: NDArray[np.bool_]  # (U, J, K+1) UAV measured target at step
    track_xy_m: NDArray[np.float64]  # (U, J, K+1, 2) fused track position means, NaN if none
    track_cov_xy: NDArray[np.float64]  # (U, J, K+1, 2, 2) their position covariances
    plan_status: tuple[tuple[str, ...], ...]  # (K, U) each plan's SolutionStatus word
    plan_objective: NDArray[np.float64]  # (K, U)
    plan_wall_s: NDArray[np.float64]  # (K, U)
    plan_window_uavs: NDArray[np.int64]  # (K, U) size of each window
    building_entries: int  # samples or arcs of flown steps inside a building
    min_separation_m: float
    settings: dict[str, Any] = field(default_factory=dict)

    @property
    def min_det(self) -> NDArray[np.float64]:
        """``(J, K+1)``: per target and step, the minimum over UAVs of the determinant of their
        fused covariance (NaN where no UAV holds a track)."""
        d = self.det_uav
        out = np.full(d.shape[1:], np.nan)
        held = ~np.isnan(d)
        any_held = held.any(axis=0)
        out[any_held] = np.nanmin(np.where(held, d, np.inf), axis=0)[any_held]
        return out

    def to_json_dict(self) -> dict[str, Any]:
        """Everything but the wall-clock timings, so that the same seed gives the same file."""
        def clean(a: NDArray[np.float64]) -> Any:
            return [clean(x) for x in a] if np.ndim(a) > 1 else [
                None if not math.isfinite(v) else float(v) for v in a]

        return {
            "scenario": self.scenario, "seed": self.seed, "dt_s": self.dt_s,
            "uav_names": list(self.uav_names), "target_names": list(self.target_names),
            "uav_xy_m": self.uav_xy_m.tolist(), "target_xy_m": self.target_xy_m.tolist(),
            "min_det_fused_cov": clean(self.min_det),
            "det_fused_cov_per_uav": clean(self.det_uav),
            "uav_heading_rad": self.uav_heading_rad.tolist(),
            "track_xy_m": clean(self.track_xy_m), "track_cov_xy_m2": clean(self.track_cov_xy),
            "measured": self.measured.astype(int).tolist(),
            "plan_status": [list(s) for s in self.plan_status],
            "plan_objective": clean(self.plan_objective),
            "building_entries": self.building_entries, "min_separation_m": self.min_separation_m,
            "settings": self.settings,
        }

    def save_json(self, path: str | Path) -> Path:
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(self.to_json_dict(), indent=1), encoding="utf-8")
        return Path(path)


@dataclass(eq=False)
class _Record:
    """What a run records as it goes (the arrays of :class:`RunResult`, indexed by step)."""

    uav_xy: NDArray[np.float64]  # (U, K+1, 2)
    uav_th: NDArray[np.float64]  # (U, K+1)
    tgt_xy: NDArray[np.float64]  # (J, K+1, 2)
    det_uav: NDArray[np.float64]  # (U, J, K+1)
    track_xy: NDArray[np.float64]  # (U, J, K+1, 2)
    track_cov: NDArray[np.float64]  # (U, J, K+1, 2, 2)
    measured: NDArray[np.bool_]  # (U, J, K+1)
    plan_obj: NDArray[np.float64]  # (K, U)
    plan_wall: NDArray[np.float64]  # (K, U)
    plan_size: NDArray[np.int64]  # (K, U)
    status: list[tuple[str, ...]] = field(default_factory=list)
    entries: int = 0
    min_sep: float = math.inf

    @classmethod
    def empty(cls, n_uavs: int, n_j: int, steps: int) -> _Record:
        """A record of ``steps`` steps of ``n_uavs`` UAVs and ``n_j`` targets, nothing filled in."""
        return cls(
            uav_xy=np.zeros((n_uavs, steps + 1, 2)), uav_th=np.zeros((n_uavs, steps + 1)),
            tgt_xy=np.zeros((n_j, steps + 1, 2)), det_uav=np.full((n_uavs, n_j, steps + 1), np.nan),
            track_xy=np.full((n_uavs, n_j, steps + 1, 2), np.nan),
            track_cov=np.full((n_uavs, n_j, steps + 1, 2, 2), np.nan),
            measured=np.zeros((n_uavs, n_j, steps + 1), dtype=bool),
            plan_obj=np.full((steps, n_uavs), np.nan), plan_wall=np.zeros((steps, n_uavs)),
            plan_size=np.zeros((steps, n_uavs), dtype=np.int64),
        )

    def positions(self, k: int, states: list[UavState], truth_xy: NDArray[np.float64]) -> NDArray[np.float64]:
        """Record the UAVs' and targets' positions at step ``k`` and the closest pair of UAVs;
        returns the UAVs' positions ``(U, 2)``."""
        xy_now = np.array([s.xy_m for s in states])
        self.uav_xy[:, k], self.uav_th[:, k], self.tgt_xy[:, k] = (
            xy_now, [s.heading_rad for s in states], truth_xy)
        n_uavs = len(states)
        if n_uavs > 1:
            d = np.linalg.norm(xy_now[:, None] - xy_now[None], axis=-1)
            self.min_sep = min(self.min_sep, float(d[np.triu_indices(n_uavs, 1)].min()))
        return xy_now

    def tracks(self, k: int, tracks: list[dict[int, Track]], determinant: str) -> None:
        """Record every UAV's fused tracks at step ``k`` (determinant, position mean and covariance)."""
        for u, own in enumerate(tracks):
            for j, t in own.items():
                self.det_uav[u, j, k] = float(covariance_determinant(t.cov, determinant))
                self.track_xy[u, j, k] = t.mean[:2]
                self.track_cov[u, j, k] = t.cov[:2, :2]

    def result(self, scenario: Scenario, seed: int, n_uavs: int, settings: dict[str, Any]) -> RunResult:
        """The finished run."""
        return RunResult(
            scenario=scenario.name, seed=seed, dt_s=scenario.time.dt_s,
            uav_names=tuple(u.name for u in scenario.uavs[:n_uavs]),
            target_names=tuple(t.name for t in scenario.targets), uav_xy_m=self.uav_xy,
            uav_heading_rad=self.uav_th, target_xy_m=self.tgt_xy, det_uav=self.det_uav,
            measured=self.measured, track_xy_m=self.track_xy, track_cov_xy=self.track_cov,
            plan_status=tuple(self.status), plan_objective=self.plan_obj, plan_wall_s=self.plan_wall,
            plan_window_uavs=self.plan_size, building_entries=self.entries,
            min_separation_m=self.min_sep, settings=settings,
        )


@dataclass(frozen=True, eq=False)
class _Loop:
    """What every step of a run uses and does not change: the scenario's first ``n_uavs`` UAVs,
    the planner and settings, the target model's transition ``(phi, qd)``, the comm radii and the
    buildings' faces."""

    scenario: Scenario
    n_uavs: int
    seed: int
    planner: Planner
    options: LoopOptions
    on_window: Callable[[int, int, Window], None] | None
    phi: NDArray[np.float64]
    qd: NDArray[np.float64]

    @property
    def uav_specs(self) -> tuple[Uav, ...]:
        """The specifications of the run's UAVs."""
        return self.scenario.uavs[:self.n_uavs]

    def sense(self, k: int, states: list[UavState], tracks: list[dict[int, Track]],
              shared: dict[int, NDArray[np.float64]], truth_xy: NDArray[np.float64],
              noise_rng: np.random.Generator, record: _Record) -> list[Message]:
        """Step 1, sense: every UAV predicts its own tracks to :math:`t_k` and updates them with its
        own measurements (drawn from ``noise_rng``); returns the messages the UAVs broadcast."""
        scenario = self.scenario
        truth_xyz = np.column_stack([truth_xy, np.zeros(len(scenario.targets))])
        msgs = []
        for u, spec in enumerate(self.uav_specs):
            own = {j: predict_track(t, self.phi, self.qd) for j, t in tracks[u].items()} if k > 0 else {}
            pos = np.array([*states[u].xy_m, spec.altitude_m])
            seen = detectable(scenario, pos, truth_xyz, spec.radar)
            got = set()
            for jn in np.flatnonzero(seen):
                jj = int(jn)
                z = measure(pos, truth_xyz[jj], spec.radar, noise_rng)
                z_xy, r_xy = ground_observation(pos, z, spec.radar)
                own[jj] = (update_track(own[jj], z_xy, r_xy, k) if jj in own else
                           init_track(jj, z_xy, r_xy, k, scenario.tracking.initial_velocity_std_mps))
                got.add(jj)
                record.measured[u, jj, k] = True
            msgs.append(Message(u, k, states[u].xy_m, own, frozenset(got),
                                shared.get(u)))
        return msgs

    def exchange_and_fuse(self, k: int, msgs: list[Message],
                          nbrs: NDArray[np.bool_]) -> list[dict[int, Track]]:
        """Step 2, exchange and fuse: every UAV's fused picture (10)–(11) of what its neighbours
        ``nbrs`` sent (stale tracks dropped)."""
        trk = self.scenario.tracking
        received = exchange(msgs, nbrs)
        return [fuse_picture(received[u], k, trk.fusion, trk.drop_after_steps, trk.determinant)
                for u in range(self.n_uavs)]

    def plan(self, k: int, states: list[UavState], tracks: list[dict[int, Track]],
             shared: dict[int, NDArray[np.float64]], nbrs: NDArray[np.bool_],
             record: _Record) -> dict[int, NDArray[np.float64]]:
        """Step 3, plan in priority order (see the module docstring): every UAV's window from its
        own picture, planned with its own keyed random stream; returns each UAV's chosen plan."""
        committed: dict[int, NDArray[np.float64]] = {}
        row = []
        for i in range(self.n_uavs):
            members = [i] + [int(m) for m in np.flatnonzero(nbrs[i]) if m != i]
            win = build_window(self.scenario, k, i, members, states, tracks[i], shared,
                               {m: committed[m] for m in members if m in committed}, self.options)
            rng = np.random.default_rng(np.random.SeedSequence([self.seed, STREAM_PLAN, k, i]))
            if self.on_window is not None:
                self.on_window(k, i, win)
            res = self.planner.plan(win, rng)
            committed[i] = res.controls[0]
            row.append(str(res.solution))
            record.plan_obj[k, i], record.plan_wall[k, i], record.plan_size[k, i] = (
                res.objective, res.wall_s, len(members))
        record.status.append(tuple(row))
        return committed

    def fly(self, states: list[UavState], committed: dict[int, NDArray[np.float64]],
            faces: Faces, record: _Record) -> list[UavState]:
        """Step 4, fly: every UAV flies the first step of its own plan; a flown arc that enters a
        building (``faces``) is counted in ``record.entries``. Returns the new states."""
        dt = self.scenario.time.dt_s
        new_states = []
        for i, spec in enumerate(self.uav_specs):
            s, (speed, dh) = states[i], committed[i][0]
            xy1, th1 = dubins_step(np.array(s.xy_m), s.heading_rad, speed, dh, dt)
            frac = np.linspace(0.0, 1.0, max(self.options.arc_substeps, 1) + 1)
            path = np.asarray(s.xy_m) + arc_displacement(s.heading_rad, speed, dh, dt, frac[:, None])[:, 0]
            path3 = np.column_stack([path, np.full(len(path), spec.altitude_m)])
            hit = blocked(path3[:-1], path3[1:], faces, "segment").any()
            hit |= bool(inside_buildings(self.scenario.buildings, path3).any())
            record.entries += int(hit)
            new_states.append(UavState((float(xy1[0]), float(xy1[1])), float(th1), float(speed)))
        return new_states


def simulate(
    scenario: Scenario, n_uavs: int, steps: int, seed: int, planner: Planner | None = None,
    options: LoopOptions | None = None, random_starts: bool = False,
    progress: Callable[[int], None] | None = None,
    on_window: Callable[[int, int, Window], None] | None = None,
) -> RunResult:
    """Run the closed loop for ``steps`` steps with the first ``n_uavs`` UAVs of the scenario.

    Starts come from the file unless ``random_starts`` (or a UAV has none), drawn from the
    seed's start stream. ``progress(k)`` is called after each step; ``on_window(k, i, window)``
    with every window before it is planned.
    """
    if not 1 <= n_uavs <= len(scenario.uavs):
        raise ValueError(f"n_uavs = {n_uavs!r}: the scenario defines {len(scenario.uavs)} UAVs")
    if steps < 0:
        raise ValueError(f"steps = {steps!r}: must be >= 0")
    planner = planner or NelderMeadPlanner()
    options = options or LoopOptions()
    root = np.random.SeedSequence(seed)
    start_rng = np.random.default_rng(root.spawn(3)[STREAM_STARTS])
    noise_rng = np.random.default_rng(np.random.SeedSequence([seed, STREAM_NOISE]))
    if random_starts:
        states = random_uav_starts(scenario, n_uavs, start_rng)
    else:
        states = initial_uav_states(scenario, n_uavs, start_rng)
    dt = scenario.time.dt_s
    phi, qd = cv_discrete(dt, scenario.tracking.process_noise_psd)
    loop = _Loop(scenario, n_uavs, seed, planner, options, on_window, phi, qd)
    radii = np.array([u.comm_radius_m for u in loop.uav_specs])
    altitudes = np.array([u.altitude_m for u in loop.uav_specs])
    faces = building_faces(scenario.buildings)
    record = _Record.empty(n_uavs, len(scenario.targets), steps)
    tracks: list[dict[int, Track]] = [{} for _ in range(n_uavs)]
    shared: dict[int, NDArray[np.float64]] = {}

    for k in range(steps + 1):
        truth_xy, _ = targets_at(scenario, k * dt)
        xy_now = record.positions(k, states, truth_xy)
        msgs = loop.sense(k, states, tracks, shared, truth_xy, noise_rng, record)  # 1. sense
        nbrs = neighbours(np.column_stack([xy_now, altitudes]), radii)
        tracks = loop.exchange_and_fuse(k, msgs, nbrs)  # 2. exchange and fuse
        record.tracks(k, tracks, scenario.tracking.determinant)
        if k == steps:
            break
        committed = loop.plan(k, states, tracks, shared, nbrs, record)  # 3. plan
        shared = {i: committed[i] for i in range(n_uavs)}
        states = loop.fly(states, committed, faces, record)  # 4. fly
        if progress is not None:
            progress(k)

    return record.result(scenario, seed, n_uavs, settings={
        "planner": repr(planner), "options": repr(options), "random_starts": random_starts})
