r"""Paired closed-loop comparisons of planners: the same runs flown by each planner.

For every UAV count and run, one closed loop per planner, flown as the experiment flies its runs
(:mod:`minlp_track.studies.experiment`: random starts, the run seeds of
:func:`~minlp_track.studies.experiment.spawn_run_seeds` — the experiment's runs for the same
``seed``, UAV counts and ``runs``).

What is paired
--------------
Run :math:`r` with :math:`n` UAVs has one seed, and every planner flies it with that seed.
:func:`~minlp_track.loop.simulation.simulate` draws the random starts and the measurement noise
from streams of their own keyed by the seed alone, and each plan from a stream keyed by (seed,
step, UAV); none depends on the planner. So every planner starts from the same positions,
headings and speeds, the targets follow the same truth, and the measurement noise comes from the
same stream (which draws a measurement takes depends on what the UAVs see: once two planners' UAVs
see different targets, the noise is no longer matched draw for draw). What differs between two
planners' runs is what the planners did. A paired difference per run
(:mod:`minlp_track.studies.paired`) removes the run-to-run spread both planners share — the
starts, which targets are easy to find — and its bootstrap interval says whether the planners
differ beyond the remaining noise.

The file
--------
A NetCDF file with a ``planner`` dimension (the spec's order; the first is the reference of the
differences): per (planner, UAV count, run) the paper's metric per target and step, RMSE, NEES,
OSPA and GOSPA per step, the UAVs' positions, the plans' wall times per step and UAV, the four
per-run metrics of :mod:`~minlp_track.studies.paired`, the plans flown infeasible and the building
entries, ``done`` and ``error``. It is written after every finished run and resumed by a second
call with the same spec and scenario (done runs are skipped, failed ones tried again); a run that
fails is recorded with its reason and the rest goes on. Outside planners are named in the
attribute ``planner_source`` (:func:`~minlp_track.studies.experiment.planner_source_json`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import holding_output_lock, remove_stale_temporaries
from ..core.signals import deferred
from ..loop.planners import is_planner_name, make_planner, planner_rule, planner_source
from ..world.entities import Scenario
from ..world.scenario import scenario_from_dict
from . import experiment as exp
from .paired import LEVEL, METRICS, RESAMPLES, PairedDifference, paired_difference, run_summaries
from .results_files import check_layout, file_scenario_and_spec, load_toolkit_file

#: Attributes every comparison file carries.
COMPARE_ATTRS = ("compare_spec", "scenario_toml")
#: The key of the bootstrap's random streams (beside the spec's seed, the UAV count and planner).
STREAM_BOOTSTRAP = 7


@dataclass(frozen=True)
class CompareSpec:
    """What a comparison runs; stored in its file (resuming requires the same spec).

    ``planners``: at least two distinct names (:func:`~minlp_track.loop.planners.make_planner`),
    the first the reference of the paired differences; the rest as
    :class:`~minlp_track.studies.experiment.ExperimentSpec` (``integration`` and
    ``integration_subintervals``: the windows' covariance rule, ``LoopOptions``).
    """

    planners: tuple[str, ...]
    uav_counts: tuple[int, ...]
    runs: int
    steps: int
    seed: int
    starts: int = 8
    evaluations: int = 1200
    exact_time_limit_s: float = 10.0
    horizon_steps: int | None = None
    integration: str = "discrete"
    integration_subintervals: int = 4
    plan_time_limit_s: float | None = None
    large_det_m4: float = exp.LARGE_DET_M4

    def __post_init__(self) -> None:
        from ..problem.window import INTEGRATION_RULES, SUBINTERVALS_MAX

        if len(self.planners) < 2:
            raise ValueError(f"planners = {self.planners!r}: name at least two planners to compare")
        twice = [p for i, p in enumerate(self.planners) if p in self.planners[:i]]
        if twice:
            raise ValueError(f"planners = {self.planners!r}: names {twice[0]!r} twice")
        for p in self.planners:
            if not is_planner_name(p):
                raise ValueError(f"planners = {self.planners!r}: {p!r} {planner_rule()}")
        if not self.uav_counts or any(n < 1 for n in self.uav_counts):
            raise ValueError(f"uav_counts = {self.uav_counts!r}: need numbers of UAVs >= 1")
        for name in ("runs", "steps", "starts", "evaluations"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} = {getattr(self, name)!r}: must be >= 1")
        if self.integration not in INTEGRATION_RULES:
            raise ValueError(f"integration = {self.integration!r}: must be one of "
                             f"{', '.join(INTEGRATION_RULES)}")
        if not 1 <= self.integration_subintervals <= SUBINTERVALS_MAX:
            raise ValueError(f"integration_subintervals = {self.integration_subintervals!r}: must be in "
                             f"[1, {SUBINTERVALS_MAX}]")
        exp.check_plan_time_limit(self.plan_time_limit_s, self.planners)

    def to_json(self) -> str:
        return exp.spec_json(self)


def compare_spec_from_json(text: str) -> CompareSpec:
    data: dict[str, Any] = json.loads(text)
    data["planners"] = tuple(data["planners"])
    data["uav_counts"] = tuple(data["uav_counts"])
    return CompareSpec(**data)


def compare_run_one(scenario_toml: str, spec_json: str, planner: str, n_uavs: int,
                    seed: int) -> dict[str, Any]:
    """One planner's closed loop of one run, as plain arrays (picklable: runs on Dask workers):
    what the experiment records (:func:`~minlp_track.studies.experiment.run_arrays`) and the plans'
    wall times ``plan_wall_s`` ``(K, U)``."""
    import tomllib

    from ..loop.simulation import LoopOptions, simulate

    spec = compare_spec_from_json(spec_json)
    scenario = scenario_from_dict(tomllib.loads(scenario_toml), "<compare scenario>")
    made = make_planner(planner, spec.starts, spec.evaluations, spec.exact_time_limit_s,
                        spec.plan_time_limit_s)
    options = LoopOptions(horizon_steps=spec.horizon_steps, integration=spec.integration,
                          integration_subintervals=spec.integration_subintervals)
    run = simulate(scenario, n_uavs, spec.steps, seed, made, options, random_starts=True)
    out = exp.run_arrays(run, n_uavs, spec.large_det_m4)
    out["plan_wall_s"] = np.asarray(run.plan_wall_s, dtype=float)
    return out


def _empty_dataset(scenario: Scenario, scenario_toml: str, spec: CompareSpec) -> Any:
    import xarray as xr

    s = _sizes(scenario, spec)
    p, c, r, j, k, u = (s[d] for d in ("planner", "uavs", "run", "target", "step", "uav"))
    nan = np.nan
    per_run = ("planner", "uavs", "run")
    data: dict[str, Any] = {
        "min_det": ((*per_run, "target", "step"), np.full((p, c, r, j, k), nan)),
        **{name: ((*per_run, "step"), np.full((p, c, r, k), nan)) for name in ("rmse_m", "nees", "ospa_m",
                                                                             "gospa_m")},
        "uav_xy_m": ((*per_run, "uav", "step", "xy"), np.full((p, c, r, u, k, 2), nan)),
        "plan_wall_s": ((*per_run, "plan_step", "uav"), np.full((p, c, r, k - 1, u), nan)),
        **{name: (per_run, np.full((p, c, r), nan)) for name in METRICS},
        "infeasible_plans": (per_run, np.zeros((p, c, r), dtype=np.int32)),
        "building_entries": (per_run, np.zeros((p, c, r), dtype=np.int32)),
        "done": (per_run, np.zeros((p, c, r), dtype=np.int8)),
        "error": (per_run, np.full((p, c, r), "", dtype=object)),
        "target_xy_m": (("target", "step", "xy"), np.full((j, k, 2), nan)),
        "run_seed": (("uavs", "run"), _seeds(spec).astype(np.float64)),
    }
    ds = xr.Dataset(
        data,
        coords={"planner": list(spec.planners), "uavs": list(spec.uav_counts), "run": np.arange(r),
                "target": scenario.target_names(), "step": np.arange(k), "plan_step": np.arange(k - 1),
                "xy": ["x", "y"]},
        attrs={"title": "minlp-track compare (paired closed-loop runs per planner)",
               "scenario_toml": scenario_toml, "compare_spec": spec.to_json(),
               "versions": json.dumps(exp._versions()),
               "min_det_rule": "min over UAVs informed at or before the step; dropped tracks count as "
                               f"large_det_m4 = {spec.large_det_m4:g} m^4; NaN before any detection",
               "dt_s": scenario.time.dt_s},
    )
    ds["run_seed"].attrs["note"] = "uint32 seed of each run, stored as float64 (NetCDF3 has no uint32)"
    ds["plan_time_s"].attrs["description"] = "median over the run's plans of the planner's wall time (s)"
    ds["final_metric_m4"].attrs["description"] = "mean over the detected targets of min_det at the last step"
    ds["lost_fraction"].attrs["description"] = ("fraction of the targets whose min_det at the last step is "
                                                "large_det_m4 or NaN")
    ds["mean_log10_metric"].attrs["description"] = "mean of log10 min_det over targets and steps 1..K"
    return ds


def _seeds(spec: CompareSpec) -> NDArray[np.uint32]:
    """``(cases, runs)``: each run's seed, the experiment's (:func:`~.experiment.spawn_run_seeds`)."""
    return exp.spawn_run_seeds(spec.seed, len(spec.uav_counts), spec.runs)


def _sizes(scenario: Scenario, spec: CompareSpec) -> dict[str, int]:
    """The dimensions of :func:`_empty_dataset` for ``spec`` (cheap: no arrays are made)."""
    return {"planner": len(spec.planners), "uavs": len(spec.uav_counts), "run": spec.runs,
            "target": len(scenario.targets), "step": spec.steps + 1, "plan_step": spec.steps,
            "uav": max(spec.uav_counts), "xy": 2}


def _load(path: Path) -> Any:
    """The NetCDF file at ``path``, loaded, if it carries a comparison's attributes (else a ValueError)."""
    return load_toolkit_file(path, COMPARE_ATTRS, "a comparison file", "compare")


def open_compare(path: str | Path) -> Any:
    """The comparison file at ``path``, loaded; a ValueError naming ``path`` unless it is one,
    whole: the layout its spec and scenario give (:mod:`minlp_track.studies.results_files`)."""
    p = Path(path)
    ds = _load(p)
    scenario, spec = file_scenario_and_spec(ds, p, "a comparison file", "compare_spec",
                                            compare_spec_from_json)
    check_layout(ds, p, "a comparison file", lambda: _sizes(scenario, spec),
                 lambda: _empty_dataset(scenario, ds.attrs["scenario_toml"], spec))
    return ds


def is_compare_file(path: str | Path) -> bool:
    """Whether ``path`` is a NetCDF file with a comparison's attributes (whole or not)."""
    try:
        _load(Path(path))
    except ValueError:
        return False
    return True


def file_spec(ds: Any) -> CompareSpec:
    """The spec a comparison's dataset names."""
    return compare_spec_from_json(ds.attrs["compare_spec"])


def _start(path: Path, scenario: Scenario, scenario_toml: str, spec: CompareSpec) -> Any:
    """The dataset to fill: the file's (same spec and scenario, else a ValueError naming it) or a new one."""
    if not path.exists():
        return _empty_dataset(scenario, scenario_toml, spec)
    ds = open_compare(path)
    if ds.attrs.get("compare_spec") != spec.to_json() or ds.attrs.get("scenario_toml") != scenario_toml:
        raise ValueError(f"{path}: holds a comparison with another spec or scenario; choose another "
                         "--out or delete the file")
    ds["error"] = ds["error"].astype(object)
    return ds


def _store(ds: Any, at: tuple[int, int, int], n_uavs: int, res: dict[str, Any], large_det_m4: float) -> None:
    """A finished run's arrays into the dataset at (planner, case, run), with its per-run metrics."""
    p, c, r = at
    ds["min_det"].values[p, c, r] = res["min_det"]
    for name in ("rmse_m", "nees", "ospa_m", "gospa_m"):
        ds[name].values[p, c, r] = res[name]
    ds["uav_xy_m"].values[p, c, r, :n_uavs] = res["uav_xy_m"]
    ds["plan_wall_s"].values[p, c, r, :, :n_uavs] = res["plan_wall_s"]
    ds["target_xy_m"].values[...] = res["target_xy_m"]
    ds["infeasible_plans"].values[p, c, r] = res["infeasible_plans"]
    ds["building_entries"].values[p, c, r] = res["building_entries"]
    summary = run_summaries(res["min_det"], res["plan_wall_s"], large_det_m4)
    for name in METRICS:
        ds[name].values[p, c, r] = summary[name]
    ds["done"].values[p, c, r] = 1
    ds["error"].values[p, c, r] = ""


@holding_output_lock("out")  # a second process on one file would lose finished work
def run_compare(
    scenario: Scenario, scenario_toml: str, spec: CompareSpec, out: str | Path,
    workers: int | None = None, scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Any:
    """Run (or resume) the comparison, writing ``out`` (NetCDF) after every finished run.

    Runs already ``done`` in an existing file with the same spec are not flown again; a run that
    fails is recorded with its error and the rest goes on. With ``workers`` (a local Dask
    cluster) or ``scheduler`` (an existing Dask scheduler's address) runs go in parallel
    (:func:`~minlp_track.studies.experiment.run_tasks`).
    """
    path = Path(out)
    if max(spec.uav_counts) > len(scenario.uavs):
        raise ValueError(f"uav_counts = {spec.uav_counts!r}: the scenario defines {len(scenario.uavs)} UAVs")
    sources = {n: s for n in spec.planners if (s := planner_source(n)) is not None}  # made once: checked
    remove_stale_temporaries(path)
    ds = _start(path, scenario, scenario_toml, spec)
    if sources:
        ds.attrs["planner_source"] = exp.planner_source_json(sources)
    seeds = _seeds(spec)
    shape = ds["done"].shape
    todo = [at for at in np.ndindex(*shape) if not int(ds["done"].values[at])]
    total, finished = int(np.prod(shape)), int(np.prod(shape)) - len(todo)
    if progress is not None:
        progress(finished, total)

    def record(key: tuple[int, ...], res: dict[str, Any] | None, err: str) -> None:
        nonlocal finished
        with deferred():  # a stop signal waits until the run is recorded and the file written
            p, c, r = key
            if res is None:
                ds["error"].values[p, c, r] = err
            else:
                _store(ds, (p, c, r), spec.uav_counts[c], res, spec.large_det_m4)
            finished += 1
            exp._save(ds, path)
            if progress is not None:
                progress(finished, total)

    # run by run, each planner in turn: an interrupted comparison keeps whole pairs where it can
    tasks = [exp.Task(tuple(int(v) for v in at),
                      (scenario_toml, spec.to_json(), spec.planners[at[0]], spec.uav_counts[at[1]],
                       int(seeds[at[1], at[2]])), spec.uav_counts[at[1]])
             for at in sorted(todo, key=lambda a: (a[1], a[2], a[0]))]
    exp.run_tasks(compare_run_one, tasks, record, workers, scheduler)
    return ds


@dataclass(frozen=True)
class PlannerRow:
    """One planner at one UAV count: its runs done and, for every planner but the first, each
    metric's :class:`~minlp_track.studies.paired.PairedDifference` against the first (the first
    planner's row: against itself)."""

    planner: str
    runs_done: int
    differences: tuple[PairedDifference, ...]


def paired_summary(ds: Any, resamples: int = RESAMPLES, level: float = LEVEL) -> dict[int, list[PlannerRow]]:
    """Per UAV count, a :class:`PlannerRow` per planner from a comparison's dataset: the paired
    differences over the runs both planners finished, each bootstrap drawing from its own stream
    (the spec's seed, :data:`STREAM_BOOTSTRAP`, the UAV count, the planner, the metric)."""
    spec = file_spec(ds)
    done = ds["done"].values.astype(bool)
    out: dict[int, list[PlannerRow]] = {}
    for c, n in enumerate(spec.uav_counts):
        rows = []
        for p, name in enumerate(spec.planners):
            both = done[0, c] & done[p, c]
            diffs = []
            for m, metric in enumerate(METRICS):
                v = ds[metric].values[:, c]
                first, other = np.where(both, v[0], np.nan), np.where(both, v[p], np.nan)
                rng = np.random.default_rng(np.random.SeedSequence([spec.seed, STREAM_BOOTSTRAP, n, p, m]))
                diffs.append(paired_difference(metric, first, other, rng, resamples, level))
            rows.append(PlannerRow(name, int(done[p, c].sum()), tuple(diffs)))
        out[n] = rows
    return out


def _value(metric: str, v: float, signed: bool = False) -> str:
    """A metric's value (or difference, ``signed``) as the table shows it."""
    if not np.isfinite(v):
        return "-"
    sign = "+" if signed and v > 0 else ""
    if metric == "lost_fraction":
        return f"{sign}{100 * v:.1f} %"
    if metric == "plan_time_s":
        return f"{sign}{1e3 * v:.1f} ms"
    if metric == "mean_log10_metric":
        return f"{sign}{v:.2f}"
    return sign + f"{v:.3g}".replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


#: The table's names of the metrics.
TABLE_LABELS = {"final_metric_m4": "paper's metric at the end (m⁴)",
                "lost_fraction": "lost tracks at the end",
                "mean_log10_metric": "mean log10 metric over the run", "plan_time_s": "time per plan"}


def compare_table(ds: Any, resamples: int = RESAMPLES) -> str:
    """The comparison's tables, one per UAV count, in Markdown (the form of docs/results.md):
    per planner and metric the mean over the paired runs and, for every planner but the first,
    the mean paired difference with its 95 % bootstrap interval and the runs better and worse."""
    spec = file_spec(ds)
    ref = spec.planners[0]
    lines = []
    for n, rows in paired_summary(ds, resamples).items():
        lines += [f"{n} UAV{'s' if n > 1 else ''}: difference = planner − {ref} per run, its mean over "
                  f"the paired runs with a {100 * LEVEL:g} % paired bootstrap interval ({resamples:,} "
                  f"resamples); negative = better than {ref}", "",
                  "| planner | runs done | metric | mean | difference [95 % CI] | better / worse / tied |",
                  "|---|---|---|---|---|---|"]
        for row in rows:
            for k, d in enumerate(row.differences):
                lead = f"| {row.planner} | {row.runs_done} |" if k == 0 else "| | |"
                mean = _value(d.metric, d.mean_other)
                if row.planner == ref:
                    lines.append(f"{lead} {TABLE_LABELS[d.metric]} | {mean} | - | - |")
                    continue
                ci = (f"{_value(d.metric, d.mean_difference, True)} [{_value(d.metric, d.low, True)}, "
                      f"{_value(d.metric, d.high, True)}]" + (" *" if d.excludes_zero else ""))
                lines.append(f"{lead} {TABLE_LABELS[d.metric]} | {mean} | {ci} | "
                             f"{d.better} / {d.worse} / {d.ties} |")
        lines.append("")
    failed = int((ds["error"].values.astype(str) != "").sum())
    lines.append(f"{int(ds['done'].values.sum())} runs done, {failed} failed. Means over the runs both "
                 f"planners finished (the first planner's row: over its own); * the interval excludes zero")
    return "\n".join(lines)


def planner_failures(ds: Any) -> Sequence[tuple[str, int, int, str]]:
    """``(planner, UAVs, run, error)`` of every failed run of a comparison's dataset."""
    spec = file_spec(ds)
    errors = ds["error"].values.astype(str)
    return [(spec.planners[p], spec.uav_counts[c], int(r), errors[p, c, r])
            for p, c, r in zip(*np.nonzero(errors != ""), strict=True)]
