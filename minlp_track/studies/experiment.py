r"""The paper's experiment (Section IV), reproducible, resumable and scalable.

For each number of UAVs and each run, one closed-loop simulation with random initial UAV positions
and velocities (the paper's "10 independent runs"); per target and step the paper's metric, and
the tracking metrics people expect.

The paper's metric
------------------
For target j at step τ: the minimum, over the UAVs, of the determinant of the UAV's fused
covariance, where a UAV counts only if it received information on j at τ or before (its own
measurement or a neighbour's, through fusion). A UAV that had information but no longer reports
the target (the track was dropped after ``drop_after_steps``) counts with ``large_det`` — "a
covariance matrix indicating a large uncertainty": by default the determinant of an isotropic
position covariance of 500 m standard deviation, :math:`(500^2)^2 = 6.25\cdot10^{10}` m⁴. Before any
UAV has detected j the value is NaN (not part of an average).

Other metrics, per run and step, over the targets some UAV holds (the UAV with the smallest
determinant for each target): position RMSE (m), mean position NEES (2 degrees of freedom), and
OSPA and GOSPA (α = 2; c = 100 m, p = 2; :mod:`minlp_track.estimation.metrics`) between each UAV's picture
and the truth, averaged over the UAVs.

Seeds: one ``SeedSequence(seed)`` spawns one child per (UAVs, run) in a fixed order; a run's seed
is drawn from its child and stored in the file, so any run can be repeated alone.

An outside planner (:mod:`minlp_track.loop.plugins`) is named in the file's attribute
``planner_source``: its ``module:attribute`` and version (:func:`planner_source_json`).
"""

from __future__ import annotations

import json
import math
import platform
import traceback
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import atomic_path, holding_output_lock, remove_stale_temporaries
from ..core.signals import deferred, interrupt_in_chain
from ..core.status import SolutionStatus
from ..estimation.metrics import gospa, ospa
from ..loop.dist import dask_client
from ..loop.planners import is_outside, is_planner_name, make_planner, planner_rule, planner_source
from ..world.entities import Scenario
from ..world.scenario import scenario_from_dict
from .results_files import check_layout, file_scenario_and_spec, load_toolkit_file

if TYPE_CHECKING:
    from ..loop.simulation import RunResult

LARGE_DET_M4 = (500.0**2) ** 2


@dataclass(frozen=True)
class ExperimentSpec:
    """What an experiment runs; stored in the results file (resuming requires the same spec)."""

    uav_counts: tuple[int, ...]
    runs: int
    steps: int
    seed: int
    planner: str = "heuristic"
    starts: int = 8
    evaluations: int = 1200
    exact_time_limit_s: float = 10.0
    horizon_steps: int | None = None
    large_det_m4: float = LARGE_DET_M4
    plan_time_limit_s: float | None = None
    """An outside planner's time limit per plan (None: none; not in the file's spec when None)."""

    def __post_init__(self) -> None:
        if not self.uav_counts or any(n < 1 for n in self.uav_counts):
            raise ValueError(f"uav_counts = {self.uav_counts!r}: need numbers of UAVs >= 1")
        if self.runs < 1:
            raise ValueError(f"runs = {self.runs!r}: must be >= 1")
        if self.steps < 1:
            raise ValueError(f"steps = {self.steps!r}: must be >= 1")
        if not is_planner_name(self.planner):
            raise ValueError(f"planner = {self.planner!r}: {planner_rule()}")
        check_plan_time_limit(self.plan_time_limit_s, (self.planner,))

    def to_json(self) -> str:
        return spec_json(self)


def check_plan_time_limit(limit_s: float | None, planners: Sequence[str]) -> None:
    """A spec's ``plan_time_limit_s``: None, or a finite number of seconds > 0 for a spec naming an
    outside planner (the only ones it applies to); a :class:`ValueError` otherwise."""
    if limit_s is None:
        return
    if not (math.isfinite(limit_s) and limit_s > 0):
        raise ValueError(f"plan_time_limit_s = {limit_s!r}: must be a finite number of seconds > 0")
    if not any(map(is_outside, planners)):
        raise ValueError(f"plan_time_limit_s = {limit_s!r}: applies only to outside planners (none named)")


def spec_json(spec: Any) -> str:
    """A spec as its file stores it: ``plan_time_limit_s`` only when set (the files written before
    it existed keep their spec, and resume)."""
    data = asdict(spec)
    if data.get("plan_time_limit_s") is None:
        data.pop("plan_time_limit_s", None)
    return json.dumps(data, sort_keys=True)


def planner_source_json(sources: dict[str, Any]) -> str:
    """The ``planner_source`` attribute of a sweep flying (or comparing) outside planners: per
    planner name, its ``module:attribute``, version ("" if none) and entry point ("" if none)
    (:class:`~minlp_track.loop.plugins.PlannerSource`)."""
    return json.dumps({name: asdict(s) for name, s in sources.items()}, sort_keys=True)


def spec_from_json(text: str) -> ExperimentSpec:
    data: dict[str, Any] = json.loads(text)
    data["uav_counts"] = tuple(data["uav_counts"])
    return ExperimentSpec(**data)


def spawn_run_seeds(seed: int, cases: int, runs: int) -> NDArray[np.uint32]:
    """``(cases, runs)``: each run's seed, from ``SeedSequence(seed).spawn`` in a fixed order (the
    experiment's and the census's: the same root seed and UAV counts give the same runs)."""
    children = np.random.SeedSequence(seed).spawn(cases * runs)
    seeds = np.array([c.generate_state(1, dtype=np.uint32)[0] for c in children], dtype=np.uint32)
    return seeds.reshape(cases, runs)


def run_seeds(spec: ExperimentSpec) -> NDArray[np.uint32]:
    """``(cases, runs)``: each run's seed (:func:`spawn_run_seeds` of the spec's root seed)."""
    return spawn_run_seeds(spec.seed, len(spec.uav_counts), spec.runs)


def paper_metric(det_uav: NDArray[np.float64], large_det: float) -> NDArray[np.float64]:
    """``(J, K+1)`` from per-UAV determinants ``(U, J, K+1)`` (NaN where a UAV holds no track)."""
    held = ~np.isnan(det_uav)
    informed = np.maximum.accumulate(held, axis=-1)  # had information at τ or before
    values = np.where(held, det_uav, np.where(informed, large_det, np.inf))
    out = values.min(axis=0)
    return np.where(np.isinf(out), np.nan, out)


def run_one(scenario_toml: str, spec_json: str, n_uavs: int, seed: int) -> dict[str, Any]:
    """One closed-loop run of the experiment, as plain arrays (picklable: runs on Dask workers)."""
    import tomllib

    from ..loop.simulation import LoopOptions, simulate

    spec = spec_from_json(spec_json)
    scenario = scenario_from_dict(tomllib.loads(scenario_toml), "<experiment scenario>")
    planner = make_planner(spec.planner, spec.starts, spec.evaluations, spec.exact_time_limit_s,
                           spec.plan_time_limit_s)
    run = simulate(scenario, n_uavs, spec.steps, seed, planner, LoopOptions(horizon_steps=spec.horizon_steps),
                   random_starts=True)
    return run_arrays(run, n_uavs, spec.large_det_m4)


def run_arrays(run: RunResult, n_uavs: int, large_det_m4: float) -> dict[str, Any]:
    """What the experiment records of a flown run, as plain arrays: the paper's metric
    (:func:`paper_metric`), RMSE, NEES, OSPA and GOSPA per step, the best tracks, the positions,
    the measurements, the plans flown infeasible and the building entries."""
    metric = paper_metric(run.det_uav, large_det_m4)
    n_j, n_k = metric.shape
    best = np.where(np.isnan(run.det_uav), np.inf, run.det_uav).argmin(axis=0)  # (J, K+1)
    rmse, nees = np.full(n_k, np.nan), np.full(n_k, np.nan)
    ospa_m, gospa_m = np.zeros(n_k), np.zeros(n_k)
    for k in range(n_k):
        errs, ne = [], []
        for j in range(n_j):
            u = best[j, k]
            if np.isnan(run.det_uav[u, j, k]):
                continue
            e = run.track_xy_m[u, j, k] - run.target_xy_m[j, k]
            errs.append(float(e @ e))
            ne.append(float(e @ np.linalg.solve(run.track_cov_xy[u, j, k], e)))
        if errs:
            rmse[k], nees[k] = math.sqrt(np.mean(errs)), float(np.mean(ne))
        per_uav, per_uav_g = [], []
        for u in range(n_uavs):
            have = ~np.isnan(run.track_xy_m[u, :, k, 0])
            per_uav.append(ospa(run.track_xy_m[u, have, k], run.target_xy_m[:, k]))
            per_uav_g.append(gospa(run.track_xy_m[u, have, k], run.target_xy_m[:, k]))
        ospa_m[k], gospa_m[k] = float(np.mean(per_uav)), float(np.mean(per_uav_g))
    held: NDArray[np.bool_] = np.asarray(np.any(~np.isnan(run.det_uav), axis=0))  # (J, K+1)
    pick = np.clip(best, 0, n_uavs - 1)  # the smallest-determinant UAV per (target, step)
    jj, kk = np.meshgrid(np.arange(n_j), np.arange(n_k), indexing="ij")
    best_xy = np.where(held[..., None], run.track_xy_m[pick, jj, kk], np.nan)
    best_cov = np.where(held[..., None, None], run.track_cov_xy[pick, jj, kk], np.nan)
    return {"min_det": metric, "rmse_m": rmse, "nees": nees, "ospa_m": ospa_m, "gospa_m": gospa_m,
            "measured": run.measured.astype(np.int8), "best_track_xy_m": best_xy,
            "best_track_cov_m2": best_cov,
            "uav_xy_m": run.uav_xy_m, "target_xy_m": run.target_xy_m,
            "infeasible_plans": sum(not SolutionStatus(s).has_plan for row in run.plan_status for s in row),
            "building_entries": run.building_entries}


def _versions() -> dict[str, str]:
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for pkg in ("minlp-track", "numpy", "scipy", "xarray", "pyomo", "pyscipopt"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def _empty_dataset(scenario: Scenario, scenario_toml: str, spec: ExperimentSpec) -> Any:
    import xarray as xr

    cases, runs, n_j, n_k = len(spec.uav_counts), spec.runs, len(scenario.targets), spec.steps + 1
    n_slot = max(spec.uav_counts)
    nan = np.nan
    ds = xr.Dataset(
        {
            "min_det": (("uavs", "run", "target", "step"), np.full((cases, runs, n_j, n_k), nan)),
            "rmse_m": (("uavs", "run", "step"), np.full((cases, runs, n_k), nan)),
            "nees": (("uavs", "run", "step"), np.full((cases, runs, n_k), nan)),
            "ospa_m": (("uavs", "run", "step"), np.full((cases, runs, n_k), nan)),
            "gospa_m": (("uavs", "run", "step"), np.full((cases, runs, n_k), nan)),
            "uav_xy_m": (("uavs", "run", "uav", "step", "xy"), np.full((cases, runs, n_slot, n_k, 2), nan)),
            "measured": (("uavs", "run", "uav", "target", "step"),
                         np.zeros((cases, runs, n_slot, n_j, n_k), dtype=np.int8)),
            "best_track_xy_m": (("uavs", "run", "target", "step", "xy"),
                                np.full((cases, runs, n_j, n_k, 2), nan)),
            "best_track_cov_m2": (("uavs", "run", "target", "step", "xy", "xy2"),
                                  np.full((cases, runs, n_j, n_k, 2, 2), nan)),
            "target_xy_m": (("target", "step", "xy"), np.full((n_j, n_k, 2), nan)),
            "infeasible_plans": (("uavs", "run"), np.zeros((cases, runs), dtype=np.int32)),
            "building_entries": (("uavs", "run"), np.zeros((cases, runs), dtype=np.int32)),
            "done": (("uavs", "run"), np.zeros((cases, runs), dtype=np.int8)),
            "error": (("uavs", "run"), np.full((cases, runs), "", dtype=object)),
            "run_seed": (("uavs", "run"), run_seeds(spec).astype(np.float64)),
        },
        coords={"uavs": list(spec.uav_counts), "run": np.arange(runs), "target": scenario.target_names(),
                "step": np.arange(n_k), "xy": ["x", "y"], "xy2": ["x", "y"]},
        attrs={"title": "minlp-track experiment (paper Section IV)", "scenario_toml": scenario_toml,
               "spec": spec.to_json(), "versions": json.dumps(_versions()),
               "min_det_rule": "min over UAVs informed at or before the step; dropped tracks count as "
                               f"large_det_m4 = {spec.large_det_m4:g} m^4; NaN before any detection",
               "dt_s": scenario.time.dt_s},
    )
    ds["run_seed"].attrs["note"] = "uint32 seed of each run, stored as float64 (NetCDF3 has no uint32)"
    return ds


def _save(ds: Any, path: Path) -> None:
    out = ds.copy()
    out["error"] = out["error"].astype(str)
    with atomic_path(path) as tmp:
        out.to_netcdf(tmp, engine="scipy")


#: Attributes every results file of :func:`run_experiment` carries.
RESULTS_ATTRS = ("spec", "scenario_toml")


def _open_results(path: Path) -> Any:
    """An experiment's results file, loaded; a ValueError naming the file if it is none, or if it
    carries the experiment's attributes but not the layout its spec and scenario give
    (:func:`~minlp_track.studies.results_files.check_layout`: a variable missing, a dimension cut, ...)."""
    ds = _load_results(path)
    scenario, spec = file_scenario_and_spec(ds, path, "an experiment results file", "spec", spec_from_json)
    check_layout(ds, path, "an experiment results file", lambda: _sizes(scenario, spec),
                 lambda: _empty_dataset(scenario, ds.attrs["scenario_toml"], spec))
    return ds


def _load_results(path: Path) -> Any:
    """The NetCDF file at ``path``, loaded, if it carries the experiment's attributes (else a
    ValueError); a file written before GOSPA was recorded gets a NaN ``gospa_m``."""
    ds = load_toolkit_file(path, RESULTS_ATTRS, "an experiment results file", "experiment")
    if "gospa_m" not in ds and "ospa_m" in ds:  # written before GOSPA was recorded: its runs lack it
        ds["gospa_m"] = xr_like_nan(ds["ospa_m"])
    return ds


def _sizes(scenario: Scenario, spec: ExperimentSpec) -> dict[str, int]:
    """The dimensions of :func:`_empty_dataset` for ``spec`` (cheap: no arrays are made)."""
    return {"uavs": len(spec.uav_counts), "run": spec.runs, "target": len(scenario.targets),
            "step": spec.steps + 1, "uav": max(spec.uav_counts), "xy": 2, "xy2": 2}


def xr_like_nan(template: Any) -> Any:
    """A NaN-filled variable of ``template``'s dims and shape."""
    return template.copy(data=np.full(template.shape, np.nan))


def check_results_file(path: str | Path) -> Any:
    """The experiment's results file at ``path``, loaded; a ValueError naming ``path`` unless it is
    one, whole: the layout its spec and scenario give (:mod:`minlp_track.studies.results_files`)."""
    return _open_results(Path(path))


def is_results_file(path: str | Path) -> bool:
    """Whether ``path`` is a NetCDF file with the experiment's attributes (else: not, or
    unreadable); whether it is a whole one, :func:`check_results_file` says."""
    try:
        _load_results(Path(path))
    except ValueError:
        return False
    return True


@holding_output_lock("out")  # a second process on one file would lose finished work
def run_experiment(
    scenario: Scenario, scenario_toml: str, spec: ExperimentSpec, out: str | Path,
    workers: int | None = None, scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Any:
    """Run (or resume) the experiment, writing ``out`` (NetCDF) after every finished run.

    Runs already ``done`` in an existing file with the same spec are not recomputed; a run that
    fails is recorded with its error and the sweep goes on. With ``workers`` (a local Dask
    cluster) or ``scheduler`` (an existing Dask scheduler's address) runs go in parallel.
    """

    path = Path(out)
    if max(spec.uav_counts) > len(scenario.uavs):
        raise ValueError(f"uav_counts = {spec.uav_counts!r}: the scenario defines {len(scenario.uavs)} UAVs")
    source = planner_source(spec.planner)  # an outside planner is made once here, before any work
    remove_stale_temporaries(path)  # left by a killed write of an earlier sweep into this file
    if path.exists():
        ds = _open_results(path)
        if ds.attrs.get("spec") != spec.to_json() or ds.attrs.get("scenario_toml") != scenario_toml:
            raise ValueError(f"{path}: holds an experiment with another spec or scenario; "
                             "choose another --out or delete the file")
        ds["error"] = ds["error"].astype(object)
    else:
        ds = _empty_dataset(scenario, scenario_toml, spec)
    if source is not None:
        ds.attrs["planner_source"] = planner_source_json({spec.planner: source})
    seeds = run_seeds(spec)
    todo = [(c, r) for c in range(len(spec.uav_counts)) for r in range(spec.runs)
            if not int(ds["done"].values[c, r])]
    total = len(spec.uav_counts) * spec.runs
    finished = total - len(todo)
    if progress is not None:
        progress(finished, total)

    def record(key: tuple[int, ...], res: dict[str, Any] | None, err: str) -> None:
        with deferred():  # a stop signal waits until the run is recorded and the file written
            c, r = key
            _record(c, r, res, err)

    def _record(c: int, r: int, res: dict[str, Any] | None, err: str) -> None:
        nonlocal finished
        if res is None:
            ds["error"].values[c, r] = err
        else:
            n = spec.uav_counts[c]
            ds["min_det"].values[c, r] = res["min_det"]
            for name in ("rmse_m", "nees", "ospa_m", "gospa_m"):
                ds[name].values[c, r] = res[name]
            ds["uav_xy_m"].values[c, r, :n] = res["uav_xy_m"]
            ds["measured"].values[c, r, :n] = res["measured"]
            ds["best_track_xy_m"].values[c, r] = res["best_track_xy_m"]
            ds["best_track_cov_m2"].values[c, r] = res["best_track_cov_m2"]
            ds["target_xy_m"].values[...] = res["target_xy_m"]
            ds["infeasible_plans"].values[c, r] = res["infeasible_plans"]
            ds["building_entries"].values[c, r] = res["building_entries"]
            ds["done"].values[c, r] = 1
            ds["error"].values[c, r] = ""
        finished += 1
        _save(ds, path)
        if progress is not None:
            progress(finished, total)

    tasks = [Task((c, r), (scenario_toml, spec.to_json(), spec.uav_counts[c], int(seeds[c, r])),
                  spec.uav_counts[c]) for c, r in todo]
    run_tasks(run_one, tasks, record, workers, scheduler)
    return ds


@dataclass(frozen=True)
class Task:
    """One run of a sweep: its ``key`` (its place in the file: ``(case, run)`` for the experiment),
    the task function's picklable ``args``, and its Dask ``priority`` (its number of UAVs)."""

    key: tuple[int, ...]
    args: tuple[Any, ...]
    priority: int


#: How a sweep records a task's answer: ``record(key, result, "")`` or ``record(key, None, error)``.
Recorder = Callable[[tuple[int, ...], "dict[str, Any] | None", str], None]


def run_tasks(task: Callable[..., dict[str, Any]], tasks: Sequence[Task], record: Recorder,
              workers: int | None = None, scheduler: str | None = None) -> None:
    """Run ``task(*t.args)`` for every task and ``record`` each answer (or error) as it arrives:
    in this process, or with ``workers`` (a local Dask cluster) or ``scheduler`` (an existing
    one's address) on Dask. A failed task is recorded with its reason and the rest goes on; an
    interrupt ends the sweep (on Dask the tasks finished but not yet read are recorded first)."""
    if workers is None and scheduler is None:
        _run_serial(task, tasks, record)
    else:
        _run_on_dask(task, tasks, workers, scheduler, record)


def _run_serial(task: Callable[..., dict[str, Any]], tasks: Sequence[Task], record: Recorder) -> None:
    for t in tasks:
        try:
            res = task(*t.args)
        except Exception as exc:
            if interrupt_in_chain(exc):  # an interrupt ends the experiment, never fails a run
                raise KeyboardInterrupt from exc
            record(t.key, None, f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}")
            continue
        record(t.key, res, "")


def _run_on_dask(task: Callable[..., dict[str, Any]], tasks: Sequence[Task], workers: int | None,
                 scheduler: str | None, record: Recorder) -> None:
    from dask.distributed import as_completed

    with dask_client(workers, scheduler) as client:
        # the runs with most UAVs first (Dask runs higher priorities first): the longest jobs do
        # not end up as the sweep's tail on one worker while the others idle
        futures = {client.submit(task, *t.args, pure=False, priority=int(t.priority)): t.key for t in tasks}
        try:
            for fut in as_completed(futures):
                key = futures.pop(fut)
                _record_future(fut, key, record)
        except KeyboardInterrupt:  # the runs finished but not yet read are kept too
            for fut, key in futures.items():
                if fut.status == "finished":
                    _record_future(fut, key, record, HARVEST_TIMEOUT_S)
            raise


#: How long, after a stop signal, a finished run's answer may take to arrive from its worker (s).
HARVEST_TIMEOUT_S = 5.0


def _record_future(fut: Any, key: tuple[int, ...], record: Recorder, timeout_s: float | None = None) -> None:
    """Record a finished task's run, or its error in one line (the worker's traceback stays on the
    worker); an interrupt (a worker stopped by Ctrl-C) ends the experiment instead."""
    try:
        res = fut.result(timeout=timeout_s)
    except Exception as exc:
        if interrupt_in_chain(exc):
            raise KeyboardInterrupt from exc
        if timeout_s is not None:  # harvesting after a stop signal: what does not come is not kept
            return
        record(key, None, f"{type(exc).__name__}: {exc}")
        return
    record(key, res, "")
