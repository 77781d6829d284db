r"""The census: how far from optimal the planners are on the windows the closed loop really plans.

The closed loop is flown as :mod:`minlp_track.studies.experiment` flies it (random starts, the run seeds
of :func:`~minlp_track.studies.experiment.spawn_run_seeds`, so the same root seed and UAV counts give the
same runs), with the planner ``spec.planner``. Every ``every`` steps (steps 0, K, 2K, …) every
UAV's window is taken as the loop built it, together with the flown planner's answer, and then

1. every planner of ``spec.compare`` plans the same window with the same keyed random stream the
   loop gave the flown planner (so planners are compared on the same windows);
2. the branch and bound on the controls (:func:`~minlp_track.exact.branch_bound.branch_and_bound`)
   certifies a lower bound :math:`\underline F`, warm-started with the best plan of step 1, within the node
   limit (reproducible: the same numbers on every machine) or the time limit (not);
3. per planner p, the **certified gap** :math:`g_p = (F_p - \underline F)/F_p` — an upper bound on
   how far the plan is from the optimum, so "within 1 %" counts windows *proved* within 1 % — and
   the **share of the reducible objective left**, :math:`(F_p - \underline F)/(F_0 - \underline F)`
   with :math:`F_0` the no-information objective (what no plan can change is left out), and the
   **proved excess** :math:`e_p = (F_p - F^*)/F_p`, :math:`F^*` the best plan any method found for
   the window — a lower bound on the distance to the optimum. The true gap lies in
   :math:`[e_p, g_p]`: a large :math:`g_p` with a small :math:`e_p` is a bound still open, a large
   :math:`e_p` a plan proved poor.

Every number comes from the window's evaluator; a bound above a plan the evaluator accepts would
be no bound, and such a window is recorded as failed, never as a gap.

The covariance rule (``spec.integration``, ``census --integration``): the loop builds its windows
under it (:class:`~minlp_track.loop.simulation.LoopOptions`), so every window carries it, and every
plan, bound and gap is of that rule. Under the Kalman–Bucy rule (``kalman-bucy``, ``N`` =
``integration_subintervals``) the branch and bound certifies as under the discrete one: the
Riccati flow is monotone in its start and antitone in the information rate, so the box's
dominating information taken at every measurement time of the window's sampling window (H·N
steps of dt/N) bounds every plan's covariances (:mod:`minlp_track.exact.box_context`; without the
tangent bound, which is of the discrete rule). It is the census's only certifier, so no census
stores a bound its rule does not give.

The file
--------
A NetCDF file (xarray, NetCDF 3) with dimensions ``horizon × uavs × run × step × owner`` for the
windows (``owner`` the planning UAV, slots beyond a run's UAVs unused), ``planner`` for the
per-planner numbers and ``slot × h × control`` for plans. It is written after every finished
window (unless writing it would take more than :data:`SAVE_SHARE` of the time: then at least every
:data:`SAVE_EVERY_S` seconds), at the end, and on Ctrl-C, SIGTERM or SIGHUP
(:mod:`minlp_track.core.signals`; a second signal waits until the file is written), and an existing
file with the same spec and scenario is resumed: finished windows are not recomputed, failed ones
are tried again. A window (or a whole run) that fails is recorded with its error and the census
goes on; an interrupt is never a failed window: it ends the census.
Each window is also kept as the JSON of :meth:`~minlp_track.problem.window.Window.to_dict`, and every
window whose certified gap (of the flown planner) exceeds ``save_above`` is written beside the
file, in ``<name>.windows/``, so that
``minlp-track gap --window FILE`` re-solves it. A census that flies or compares outside
planners (:mod:`minlp_track.loop.plugins`) names each in the attribute ``planner_source``: its
``module:attribute`` and version (JSON, :func:`~minlp_track.studies.experiment.planner_source_json`).
"""

from __future__ import annotations

import json
import math
import time
import tomllib
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import atomic_path, holding_output_lock, remove_stale_temporaries
from ..core.signals import deferred, interrupt_in_chain
from ..loop.dist import dask_client
from ..loop.planners import is_planner_name, make_planner, planner_rule, planner_source
from ..planning.base import PlanResult
from ..world.entities import Scenario
from ..world.scenario import scenario_from_dict
from .experiment import check_plan_time_limit, planner_source_json, spawn_run_seeds, spec_json
from .results_files import LayoutError, check_layout, file_scenario_and_spec, load_toolkit_file

#: Attributes every census file carries.
CENSUS_ATTRS = ("census_spec", "scenario_toml")
#: The file is rewritten after every finished window unless writing it takes more than
#: :data:`SAVE_SHARE` of the time since the last write; then at least every SAVE_EVERY_S seconds.
#: Always at the end, and on Ctrl-C or another stop signal (:mod:`minlp_track.core.signals`).
SAVE_EVERY_S = 10.0
#: The share of the census's time that rewriting its file may take (a large file is written less often).
SAVE_SHARE = 0.05


@dataclass(frozen=True)
class CensusSpec:
    """What a census runs; stored in its file (resuming requires the same spec).

    ``node_limit`` (boxes per window; reproducible) or ``time_limit_s`` (s per window) bounds the
    branch and bound — exactly one of them. ``planner`` flies the loop; ``compare`` are planned on
    the same windows (each a name :func:`~minlp_track.loop.planners.make_planner` takes: a registry
    planner, or an outside one, ``module:attribute`` or an entry point's name; with ``starts``
    and ``evaluations``, and ``exact_time_limit_s`` per plan for an exact one). ``save_above``:
    windows whose certified gap exceeds it are saved as JSON. ``plan_time_limit_s``: the outside
    planners' time limit per plan (None: none; :mod:`minlp_track.loop.plugins`). ``integration``
    and ``integration_subintervals``: the windows' covariance rule (module docstring; the
    sub-intervals are read only by ``kalman-bucy``); in the file's spec only when not the discrete
    rule (the census files of before keep their spec, and resume).
    """

    uav_counts: tuple[int, ...]
    runs: int
    steps: int
    every: int
    horizons: tuple[int, ...]
    seed: int = 0
    node_limit: int | None = 20_000
    time_limit_s: float | None = None
    gap_tol: float = 0.01
    planner: str = "heuristic"
    compare: tuple[str, ...] = ()
    starts: int = 8
    evaluations: int = 1200
    save_above: float = 0.05
    exact_time_limit_s: float = 10.0
    plan_time_limit_s: float | None = None
    integration: str = "discrete"
    integration_subintervals: int = 4

    def __post_init__(self) -> None:
        from ..problem.window import INTEGRATION_RULES, SUBINTERVALS_MAX

        checks = [
            (bool(self.uav_counts) and min(self.uav_counts) >= 1, "uav_counts", self.uav_counts,
             "need numbers of UAVs >= 1"),
            (self.runs >= 1, "runs", self.runs, "must be >= 1"),
            (self.steps >= 1, "steps", self.steps, "must be >= 1"),
            (1 <= self.every, "every", self.every, "must be >= 1"),
            (bool(self.horizons) and min(self.horizons) >= 1, "horizons", self.horizons,
             "need horizons >= 1"),
            ((self.node_limit is None) != (self.time_limit_s is None), "node_limit, time_limit_s",
             (self.node_limit, self.time_limit_s), "give exactly one of them"),
            (self.node_limit is None or self.node_limit >= 1, "node_limit", self.node_limit, "must be >= 1"),
            (self.time_limit_s is None or (math.isfinite(self.time_limit_s) and self.time_limit_s > 0),
             "time_limit_s", self.time_limit_s, "must be a finite number of seconds > 0"),
            (0.0 <= self.gap_tol < 1.0, "gap_tol", self.gap_tol, "must be in [0, 1)"),
            (is_planner_name(self.planner), "planner", self.planner, planner_rule()),
            (all(map(is_planner_name, self.compare)), "compare", self.compare, f"each {planner_rule()}"),
            (len(set(self.planners)) == len(self.planners), "compare", self.compare,
             "must not repeat a planner or name the flown one"),
            (self.starts >= 1, "starts", self.starts, "must be >= 1"),
            (self.evaluations >= 1, "evaluations", self.evaluations, "must be >= 1"),
            (math.isfinite(self.save_above) and self.save_above >= 0, "save_above", self.save_above,
             "must be a finite number >= 0"),
            (math.isfinite(self.exact_time_limit_s) and self.exact_time_limit_s > 0, "exact_time_limit_s",
             self.exact_time_limit_s, "must be a finite number of seconds > 0"),
            (self.integration in INTEGRATION_RULES, "integration", self.integration,
             f"must be one of {', '.join(INTEGRATION_RULES)}"),
            (type(self.integration_subintervals) is int
             and 1 <= self.integration_subintervals <= SUBINTERVALS_MAX, "integration_subintervals",
             self.integration_subintervals, f"must be an integer in 1..{SUBINTERVALS_MAX}"),
            (self.integration == "kalman-bucy" or self.integration_subintervals == 4,
             "integration_subintervals", self.integration_subintervals,
             "read only by the kalman-bucy rule (the rule here is discrete)"),
        ]
        for ok, name, value, rule in checks:
            if not ok:
                raise ValueError(f"{name} = {value!r}: {rule}")
        check_plan_time_limit(self.plan_time_limit_s, self.planners)

    @property
    def planners(self) -> tuple[str, ...]:
        """The flown planner, then the compared ones (the file's ``planner`` coordinate)."""
        return (self.planner, *self.compare)

    @property
    def sampled_steps(self) -> tuple[int, ...]:
        """The steps whose windows are certified: 0, every, 2 every, … below ``steps``."""
        return tuple(range(0, self.steps, self.every))

    def to_json(self) -> str:
        """The spec as its file stores it (:func:`~minlp_track.studies.experiment.spec_json`),
        without the covariance rule when it is the discrete one (the files of before it existed
        keep their spec, and resume)."""
        text = spec_json(self)
        if self.integration != "discrete":
            return text
        data = json.loads(text)
        for key in ("integration", "integration_subintervals"):
            data.pop(key, None)
        return json.dumps(data, sort_keys=True)

    def loop_options(self, horizon: int) -> Any:
        """The closed loop's options for windows of ``horizon`` steps under the spec's rule."""
        from ..loop.simulation import LoopOptions

        return LoopOptions(horizon_steps=horizon, integration=self.integration,
                           integration_subintervals=self.integration_subintervals)


def census_spec_from_json(text: str) -> CensusSpec:
    data: dict[str, Any] = json.loads(text)
    for key in ("uav_counts", "horizons", "compare"):
        data[key] = tuple(data[key])
    return CensusSpec(**data)


# ---------------------------------------------------------------------------------------------
# The two kinds of task (plain arguments and results: they run on Dask workers)


def _plan_record(res: PlanResult) -> dict[str, Any]:
    return {"objective": float(res.objective), "feasible": bool(res.feasible), "wall_s": float(res.wall_s),
            "evaluations": int(res.evaluations), "controls": np.asarray(res.controls, dtype=float).tolist()}


def _planner(spec: CensusSpec, name: str) -> Any:
    return make_planner(name, spec.starts, spec.evaluations, spec.exact_time_limit_s, spec.plan_time_limit_s)


def census_run(scenario_toml: str, spec_json: str, horizon: int, n_uavs: int, seed: int
               ) -> list[dict[str, Any]]:
    """Fly one run; per sampled step and UAV, its window (as a dict) and the flown planner's answer."""
    from ..loop.simulation import simulate

    spec = census_spec_from_json(spec_json)
    scenario = scenario_from_dict(tomllib.loads(scenario_toml), "<census scenario>")
    flown = _planner(spec, spec.planner)
    sampled = set(spec.sampled_steps)
    out: list[dict[str, Any]] = []
    at: list[tuple[int, int]] = []

    class _Recording:
        """The flown planner, recording the sampled windows and its answers for them."""

        name = flown.name

        def plan(self, window: Any, rng: np.random.Generator) -> PlanResult:
            res: PlanResult = flown.plan(window, rng)
            k, i = at[-1]
            if k in sampled:
                out.append({"step": k, "owner": i, "window": window.to_dict(), "plan": _plan_record(res)})
            return res

    simulate(scenario, n_uavs, max(sampled) + 1, seed, _Recording(), spec.loop_options(horizon),
             random_starts=True, on_window=lambda k, i, w: at.append((k, i)))
    return out


def census_window(window_dict: dict[str, Any], spec_json: str, seed: int, flown: dict[str, Any]
                  ) -> dict[str, Any]:
    """Certify one window: the compared planners on it (the loop's keyed stream), then the branch
    and bound warm-started with the best plan; returns the window's record (:func:`_record`)."""
    from ..core.status import TerminationCondition
    from ..exact.branch_bound import branch_and_bound
    from ..loop.simulation import STREAM_PLAN
    from ..problem.window import window_from_dict

    spec = census_spec_from_json(spec_json)
    window = window_from_dict(window_dict, "<census window>")
    owner = int(window_dict["meta"]["census_owner"])
    plans = [flown]
    for name in spec.compare:
        rng = np.random.default_rng(np.random.SeedSequence([seed, STREAM_PLAN, window.step, owner]))
        plans.append(_plan_record(_planner(spec, name).plan(window, rng)))
    feasible = [p for p in plans if p["feasible"]]
    warm = np.array(min(feasible, key=lambda p: p["objective"])["controls"]) if feasible else None
    limit = math.inf if spec.time_limit_s is None else spec.time_limit_s
    bb, _ = branch_and_bound(window, limit, spec.gap_tol, warm, max_nodes=spec.node_limit)
    if bb.termination is TerminationCondition.INTERRUPTED:  # Ctrl-C ends the census, not the window
        raise KeyboardInterrupt
    return _record(window, plans, bb)


def _record(window: Any, plans: list[dict[str, Any]], bb: Any) -> dict[str, Any]:
    """A certified window's record: the plans, the branch and bound's answer ``bb`` and, per plan,
    certified gap, proved excess and share of the reducible objective left (module docstring)."""
    from ..exact.results import bound_contradicts, relative_gap
    from ..problem.objective import no_information_objective
    from .gap import reducible_gap

    f0 = no_information_objective(window)
    bound = -math.inf if bb.bound is None else float(bb.bound)
    feasible = [p for p in plans if p["feasible"]]
    for p in feasible:
        if bound_contradicts(bound, p["objective"]):
            raise RuntimeError(f"certificate refuted: bound {bound:.9g} above the evaluator-accepted plan's "
                               f"objective {p['objective']:.9g}")
    known = [p["objective"] for p in feasible] + ([] if bb.objective is None else [float(bb.objective)])
    best = min(known, default=math.nan)

    def per_plan(value: Callable[[float], float | None]) -> list[float]:
        out = [value(p["objective"]) if p["feasible"] else math.nan for p in plans]
        return [math.nan if v is None else float(v) for v in out]

    lo, hi = window.control_bounds()
    return {"plans": plans, "bnb_objective": math.nan if bb.objective is None else float(bb.objective),
            "bound": bound, "termination": str(bb.termination), "nodes": int(bb.nodes or 0),
            "bnb_wall_s": float(bb.wall_s),
            "bnb_controls": None if bb.controls is None else np.asarray(bb.controls, dtype=float).tolist(),
            "gap": per_plan(lambda f: relative_gap(f, bound)),
            "excess": per_plan(lambda f: relative_gap(f, best)),
            "reducible_left": per_plan(lambda f: reducible_gap(f, bound, f0)),
            "no_information": float(f0), "window_uavs": window.n_uavs, "window_targets": window.n_targets,
            "controls": int(np.count_nonzero(hi > lo))}


# ---------------------------------------------------------------------------------------------
# The file


#: What each variable of a census file holds (also its ``description`` attribute in the file).
VARIABLES = {
    "done": "1 when the window is certified",
    "error": "why the window (or its run) failed; empty otherwise",
    "window_uavs": "UAVs in the window (the owner and its neighbours)",
    "window_targets": "targets in the owner's fused picture",
    "controls": "free controls of the window (speeds and heading changes not pinned)",
    "no_information": "objective (1) of the window if no UAV measured anything",
    "objective": "objective (1) of the planner's plan, by the window's evaluator",
    "feasible": "1 when the evaluator accepts the planner's plan",
    "plan_wall_s": "the planner's wall time for the window (s)",
    "evaluations": "objective evaluations the planner spent",
    "gap": "certified gap (objective - bound) / objective: an upper bound on the distance to the optimum",
    "reducible_left": "(objective - bound) / (no_information - bound)",
    "excess": "(objective - best plan any method found) / objective: a lower bound on the distance "
              "to the optimum",
    "plan_controls": "the planner's plan: speed (m/s) and heading change (rad) per window UAV and step",
    "bnb_objective": "objective of the branch and bound's incumbent",
    "bound": "the branch and bound's certified lower bound",
    "termination": "why the branch and bound stopped",
    "nodes": "boxes the branch and bound branched",
    "bnb_wall_s": "the branch and bound's wall time, set-up included (s)",
    "bnb_controls": "the branch and bound's incumbent plan",
    "window_json": "the window as minlp-track window JSON (minlp_track.problem.window.window_from_dict)",
    "run_seed": "the run's seed",
}


def _empty_dataset(scenario: Scenario, scenario_toml: str, spec: CensusSpec) -> Any:
    import xarray as xr

    from .experiment import _versions

    shape = (len(spec.horizons), len(spec.uav_counts), spec.runs, len(spec.sampled_steps),
             max(spec.uav_counts))
    dims = ("horizon", "uavs", "run", "step", "owner")
    n_p, n_h, slots = len(spec.planners), max(spec.horizons), max(spec.uav_counts)
    nan = np.nan

    def full(extra: tuple[int, ...] = (), fill: Any = nan, dtype: Any = float) -> NDArray[Any]:
        return np.full(shape + extra, fill, dtype=dtype)

    pdims = (*dims, "planner")
    ds = xr.Dataset(
        {
            "done": (dims, full(fill=0, dtype=np.int8)),
            "error": (dims, full(fill="", dtype=object)),
            "window_uavs": (dims, full(fill=0, dtype=np.int32)),
            "window_targets": (dims, full(fill=0, dtype=np.int32)),
            "controls": (dims, full(fill=0, dtype=np.int32)),
            "no_information": (dims, full()),
            "objective": (pdims, full((n_p,))),
            "feasible": (pdims, full((n_p,), 0, np.int8)),
            "plan_wall_s": (pdims, full((n_p,))),
            "evaluations": (pdims, full((n_p,), 0, np.int32)),
            "gap": (pdims, full((n_p,))),
            "reducible_left": (pdims, full((n_p,))),
            "excess": (pdims, full((n_p,))),
            "plan_controls": ((*pdims, "slot", "h", "control"), full((n_p, slots, n_h, 2))),
            "bnb_objective": (dims, full()),
            "bound": (dims, full()),
            "termination": (dims, full(fill="", dtype=object)),
            "nodes": (dims, full(fill=0, dtype=np.int32)),
            "bnb_wall_s": (dims, full()),
            "bnb_controls": ((*dims, "slot", "h", "control"), full((slots, n_h, 2))),
            "window_json": (dims, full(fill="", dtype=object)),
            "run_seed": (("uavs", "run"), spawn_run_seeds(spec.seed, len(spec.uav_counts), spec.runs)
                         .astype(np.float64)),
        },
        coords={"horizon": list(spec.horizons), "uavs": list(spec.uav_counts), "run": np.arange(spec.runs),
                "step": list(spec.sampled_steps), "owner": np.arange(slots), "planner": list(spec.planners),
                "slot": np.arange(slots), "h": np.arange(n_h),
                "control": ["speed_mps", "heading_change_rad"]},
        attrs={"title": "minlp-track census: certified optimality gaps of the closed loop's windows",
               "scenario_toml": scenario_toml, "census_spec": spec.to_json(),
               "versions": json.dumps(_versions()),
               "gap_rule": "certified gap (objective - bound) / objective, bound from the branch and bound; "
                           "reducible_left = (objective - bound) / (no_information - bound); "
                           "excess = (objective - best known) / objective, best known the least "
                           "objective of every plan found for the window (the true gap lies in "
                           "[excess, gap])"},
    )
    for name, text in VARIABLES.items():
        ds[name].attrs["description"] = text
    ds["run_seed"].attrs["note"] = "uint32 seed of each run, stored as float64 (NetCDF3 has no uint32)"
    ds["owner"].attrs["note"] = "index of the planning UAV in the run; slots >= the run's UAVs are unused"
    ds["slot"].attrs["note"] = "the window's UAVs, the owner first (the window's order)"
    return ds


def _save(ds: Any, path: Path) -> None:
    out = ds.copy()
    for name in ("error", "termination", "window_json"):
        out[name] = out[name].astype(str)
    with atomic_path(path) as tmp:
        out.to_netcdf(tmp, engine="scipy")


def open_census(path: str | Path) -> Any:
    """A census file, loaded; a ValueError naming the file if it is none, or if it carries the
    census's attributes but not the layout its spec and scenario give
    (:func:`~minlp_track.studies.results_files.check_layout`: a variable missing, a dimension cut, ...)."""
    p = Path(path)
    ds = _load_census(p)
    scenario, spec = file_scenario_and_spec(ds, p, "a census file", "census_spec", census_spec_from_json)
    check_layout(ds, p, "a census file", lambda: _sizes(scenario, spec),
                 lambda: _empty_dataset(scenario, ds.attrs["scenario_toml"], spec))
    for name in ("error", "termination", "window_json"):
        ds[name] = ds[name].astype(object)
    _check_certified_windows(ds, p)
    return ds


def _check_certified_windows(ds: Any, p: Path) -> None:
    """Every certified window's ``window_json`` is a JSON object (``plot`` draws the worst ones,
    the recorder saves them to ``census.windows/``); a LayoutError naming the window if not. Only
    parsed: a whole window check of every window would cost each resume seconds."""
    for at in zip(*np.nonzero(ds["done"].values == 1), strict=True):
        try:
            window = json.loads(str(ds["window_json"].values[at]))
        except ValueError:
            window = None
        if not isinstance(window, dict):
            where = ", ".join(f"{dim} {ds[dim].values[i]}"
                              for dim, i in zip(ds["done"].dims, at, strict=True))
            raise LayoutError(f"{p}: a census file whose certified window ({where}) has no window JSON "
                              "in window_json (a damaged or edited file: it can be neither resumed nor "
                              "plotted)")


def _load_census(p: Path) -> Any:
    """The NetCDF file at ``p``, loaded, if it carries the census's attributes (else a ValueError)."""
    return load_toolkit_file(p, CENSUS_ATTRS, "a census file", "census")


def _sizes(scenario: Scenario, spec: CensusSpec) -> dict[str, int]:
    """The dimensions of :func:`_empty_dataset` for ``spec`` (cheap: no arrays are made)."""
    slots = max(spec.uav_counts)
    return {"horizon": len(spec.horizons), "uavs": len(spec.uav_counts), "run": spec.runs,
            "step": len(spec.sampled_steps), "owner": slots, "planner": len(spec.planners),
            "slot": slots, "h": max(spec.horizons), "control": 2}


def is_census_file(path: str | Path) -> bool:
    """Whether ``path`` is a NetCDF file with the census's attributes (else: not, or unreadable);
    whether it is a whole one, :func:`open_census` says."""
    try:
        _load_census(Path(path))
    except ValueError:
        return False
    return True


def windows_dir(path: str | Path) -> Path:
    """Where a census at ``path`` saves the windows whose certified gap exceeds ``save_above``."""
    p = Path(path)
    return p.with_name(p.stem + ".windows")


def window_file_name(horizon: int, uavs: int, run: int, step: int, owner: int) -> str:
    """The saved window's file name: horizon, UAVs of the run, run, step, owner (1-based, as ``--uav``)."""
    return f"h{horizon}_u{uavs}_run{run}_step{step}_uav{owner + 1}.json"


# ---------------------------------------------------------------------------------------------
# The sweep


Key = tuple[int, int, int, int, int]  # (horizon, uavs, run, step, owner) indices


@dataclass
class _Recorder:
    """Writes each finished window into the dataset and the file (throttled: :data:`SAVE_SHARE`),
    and counts. A stop signal waits until a window is recorded and the file written
    (:func:`~minlp_track.core.signals.deferred`): neither is ever half done."""

    ds: Any
    spec: CensusSpec
    path: Path
    progress: Callable[[int, int], None] | None
    finished: int
    total: int
    last_save: float = -math.inf
    save_cost_s: float = 0.0
    unsaved: int = 0

    def window(self, key: Key, window_dict: dict[str, Any],
               res: dict[str, Any] | None, err: str) -> None:
        with deferred():
            ds, at = self.ds, key
            ds["window_json"].values[at] = json.dumps(window_dict, separators=(",", ":"))
            if res is None:
                ds["error"].values[at] = err
            else:
                self._fill(at, res)
            self.finished += 1
            self.unsaved += 1
            self.save()

    def _fill(self, at: Key, res: dict[str, Any]) -> None:
        ds = self.ds
        for name in ("window_uavs", "window_targets", "controls", "no_information", "bnb_objective", "bound",
                     "termination", "nodes", "bnb_wall_s"):
            ds[name].values[at] = res[name]
        n_u = res["window_uavs"]
        for p, plan in enumerate(res["plans"]):
            ds["objective"].values[(*at, p)] = plan["objective"]
            ds["feasible"].values[(*at, p)] = int(plan["feasible"])
            ds["plan_wall_s"].values[(*at, p)] = plan["wall_s"]
            ds["evaluations"].values[(*at, p)] = plan["evaluations"]
            ds["gap"].values[(*at, p)] = res["gap"][p]
            ds["reducible_left"].values[(*at, p)] = res["reducible_left"][p]
            ds["excess"].values[(*at, p)] = res["excess"][p]
            c = np.asarray(plan["controls"])
            ds["plan_controls"].values[(*at, p)][:n_u, :c.shape[1]] = c
        if res["bnb_controls"] is not None:
            c = np.asarray(res["bnb_controls"])
            ds["bnb_controls"].values[at][:n_u, :c.shape[1]] = c
        ds["done"].values[at] = 1
        ds["error"].values[at] = ""
        gap = res["gap"][0]
        if math.isfinite(gap) and gap > self.spec.save_above:
            self._save_window(at)

    def _save_window(self, at: Key) -> None:
        from ..problem.window import window_from_dict

        h, c, r, s, o = at
        spec = self.spec
        folder = windows_dir(self.path)
        folder.mkdir(exist_ok=True)
        name = window_file_name(spec.horizons[h], spec.uav_counts[c], r, spec.sampled_steps[s], o)
        window_from_dict(json.loads(self.ds["window_json"].values[at]), name).save(folder / name)

    def run_failed(self, keys: list[Key], err: str) -> None:
        with deferred():
            for at in keys:
                self.ds["error"].values[at] = err
                self.finished += 1
            self.unsaved += len(keys)
            self.save()

    def save(self, force: bool = False) -> None:
        """Write the file when ``force``, or when windows are unsaved and writing is cheap enough
        (:data:`SAVE_SHARE`) or :data:`SAVE_EVERY_S` has passed; then report progress."""
        with deferred():
            now = time.monotonic()
            since = now - self.last_save
            if force or (self.unsaved and (since >= SAVE_EVERY_S or self.save_cost_s <= SAVE_SHARE * since)):
                _save(self.ds, self.path)
                self.last_save = time.monotonic()
                self.save_cost_s, self.unsaved = self.last_save - now, 0
            if self.progress is not None:
                self.progress(self.finished, self.total)


def _prepare(scenario: Scenario, scenario_toml: str, spec: CensusSpec, path: Path) -> Any:
    if max(spec.uav_counts) > len(scenario.uavs):
        raise ValueError(f"uav_counts = {spec.uav_counts!r}: the scenario defines {len(scenario.uavs)} UAVs")
    remove_stale_temporaries(path)
    if not path.exists():
        return _empty_dataset(scenario, scenario_toml, spec)
    ds = open_census(path)
    if ds.attrs.get("census_spec") != spec.to_json() or ds.attrs.get("scenario_toml") != scenario_toml:
        raise ValueError(f"{path}: holds a census with another spec or scenario; "
                         "choose another --out or delete the file")
    return ds


@holding_output_lock("out")  # a second process on one file would lose finished work
def run_census(
    scenario: Scenario, scenario_toml: str, spec: CensusSpec, out: str | Path,
    workers: int | None = None, scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> Any:
    """Run (or resume) the census (module docstring), writing ``out``; returns the dataset.

    In this process, or with ``workers`` (a local Dask cluster of that many processes) or
    ``scheduler`` (an existing Dask scheduler's address) in parallel: one task flies a run and
    hands back its windows, one task certifies a window. ``progress(finished, total)`` counts
    windows. On Ctrl-C (or a stop signal) the finished windows are saved before the interrupt goes
    on, those finished on Dask workers but not yet read included.
    """
    path = Path(out)
    sources = {n: s for n in spec.planners if (s := planner_source(n)) is not None}  # made once: checked
    ds = _prepare(scenario, scenario_toml, spec, path)
    if sources:
        ds.attrs["planner_source"] = planner_source_json(sources)
    done = ds["done"].values.astype(bool)  # a window that failed is tried again, as experiment's runs are
    runs = []
    for h, horizon in enumerate(spec.horizons):
        for c, n in enumerate(spec.uav_counts):
            for r in range(spec.runs):
                keys = [(h, c, r, s, o) for s in range(len(spec.sampled_steps)) for o in range(n)
                        if not done[h, c, r, s, o]]
                if keys:
                    runs.append((horizon, n, int(ds["run_seed"].values[c, r]), keys))
    total = sum(len(spec.sampled_steps) * n for n in spec.uav_counts) * spec.runs * len(spec.horizons)
    rec = _Recorder(ds, spec, path, progress, total - sum(len(k) for *_, k in runs), total)
    rec.save(force=True)
    try:
        if workers is None and scheduler is None:
            _serial(runs, scenario_toml, spec, rec)
        else:
            _on_dask(runs, scenario_toml, spec, rec, workers, scheduler)
    finally:
        rec.save(force=True)
    return ds


def _index(spec: CensusSpec, keys: list[Key], item: dict[str, Any]) -> Key | None:
    s = spec.sampled_steps.index(item["step"])
    key = next((k for k in keys if k[3] == s and k[4] == item["owner"]), None)
    item["window"]["meta"]["census_owner"] = item["owner"]
    return key


def _failure(exc: BaseException) -> str:
    """The failed window's (or run's) error text; an interrupt is re-raised instead: it ends the
    census, it is never a failed window (:func:`~minlp_track.core.signals.interrupt_in_chain`)."""
    if interrupt_in_chain(exc):
        raise KeyboardInterrupt from exc
    return f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}"


def _serial(runs: list[tuple[int, int, int, list[Key]]], scenario_toml: str, spec: CensusSpec,
            rec: _Recorder) -> None:
    text = spec.to_json()
    for horizon, n, seed, keys in runs:
        try:
            items = census_run(scenario_toml, text, horizon, n, seed)
        except Exception as exc:
            rec.run_failed(keys, _failure(exc))
            continue
        for item in items:
            key = _index(spec, keys, item)
            if key is None:
                continue
            res, err = None, ""
            try:
                res = census_window(item["window"], text, seed, item["plan"])
            except Exception as exc:
                err = _failure(exc)
            rec.window(key, item["window"], res, err)


def _on_dask(runs: list[tuple[int, int, int, list[Key]]], scenario_toml: str, spec: CensusSpec,
             rec: _Recorder, workers: int | None, scheduler: str | None) -> None:
    from dask.distributed import as_completed

    text = spec.to_json()
    with dask_client(workers, scheduler) as client:
        # a window as soon as there is one (Dask runs higher priorities first), so that the file
        # fills and the progress moves from the first run on; then the runs, those of most UAVs first
        pending: dict[Any, Any] = {
            client.submit(census_run, scenario_toml, text, horizon, n, seed, pure=False, priority=n):
                ("run", (horizon, n, seed, keys)) for horizon, n, seed, keys in runs}
        queue = as_completed(list(pending))
        try:
            for fut in queue:
                kind, what = pending.pop(fut)
                if kind == "run":
                    for task, job in _window_tasks(client, spec, text, fut, what, rec):
                        pending[task] = job
                        queue.add(task)
                else:
                    key, item = what
                    res, err = None, ""
                    try:
                        res = fut.result()
                    except Exception as exc:
                        err = _remote_failure(exc)
                    rec.window(key, item["window"], res, err)
        except KeyboardInterrupt:  # the windows certified but not yet read are kept too
            _harvest(pending, rec)
            raise


def _window_tasks(client: Any, spec: CensusSpec, text: str, fut: Any, what: Any,
                  rec: _Recorder) -> list[tuple[Any, Any]]:
    """The certification tasks of a finished run's windows (none if the run failed: recorded)."""
    seed, keys = what[2], what[3]
    try:
        items = fut.result()
    except Exception as exc:
        rec.run_failed(keys, _remote_failure(exc))
        return []
    tasks = []
    for item in items:
        key = _index(spec, keys, item)
        if key is not None:
            task = client.submit(census_window, item["window"], text, seed, item["plan"], pure=False,
                                 priority=1000 + len(item["window"]["uavs"]))
            tasks.append((task, ("window", (key, item))))
    return tasks


def _remote_failure(exc: BaseException) -> str:
    """A task's error text (one line: the worker's traceback stays on the worker); an interrupt
    (a worker stopped by Ctrl-C) ends the census instead."""
    if interrupt_in_chain(exc):
        raise KeyboardInterrupt from exc
    return f"{type(exc).__name__}: {exc}"


#: How long, after a stop signal, a finished window's answer may take to arrive from its worker (s).
HARVEST_TIMEOUT_S = 5.0


def _harvest(pending: dict[Any, Any], rec: _Recorder) -> None:
    """Record the windows whose tasks finished but whose answers were not read yet."""
    for fut, (kind, what) in list(pending.items()):
        if kind != "window" or fut.status != "finished":
            continue
        try:
            res = fut.result(timeout=HARVEST_TIMEOUT_S)
        except Exception:  # the cluster is going down: what does not come is not kept
            continue
        key, item = what
        rec.window(key, item["window"], res, "")


# ---------------------------------------------------------------------------------------------
# The summary


#: The gap thresholds of the summary table.
GAP_LEVELS = (0.01, 0.05, 0.10)
#: The summary's thresholds of proved excess: a plan counts as proved worse by a level when
#: another method found a plan at least that much better.
EXCESS_LEVELS = (0.01, 0.05, 0.10, 0.50)


@dataclass(frozen=True)
class CensusRow:
    """One line of :func:`census_summary`: one planner on the finished windows of one horizon with
    ``window_uavs`` UAVs (0: all). ``within`` are shares of those windows *certified* within each
    of :data:`GAP_LEVELS`; a window without a feasible plan counts as not within. Medians and the
    worst are over the windows with a plan (NaN when there are none)."""

    horizon: int
    planner: str
    window_uavs: int
    windows: int
    no_plan: int
    within: tuple[float, ...]
    median_gap: float
    worst_gap: float
    proved_worse: tuple[float, ...]
    worst_excess: float
    median_plan_ms: float


def census_summary(ds: Any) -> list[CensusRow]:
    """Per horizon, planner and number of UAVs in the window (then all together), over the
    finished windows."""
    rows = []
    done = ds["done"].values.astype(bool)
    n_uav = ds["window_uavs"].values
    for h, horizon in enumerate(ds["horizon"].values):
        for p, planner in enumerate(ds["planner"].values):
            gap = ds["gap"].values[h, ..., p]
            excess = ds["excess"].values[h, ..., p]
            wall = ds["plan_wall_s"].values[h, ..., p]
            for n in [*sorted({int(v) for v in n_uav[h][done[h]]}), 0]:
                sel = done[h] & ((n_uav[h] == n) if n else True)
                g, e, t = gap[sel], excess[sel], wall[sel]
                fin, fe = g[np.isfinite(g)], e[np.isfinite(e)]
                within = tuple(float(np.mean(np.isfinite(g) & (g <= lvl))) if g.size else math.nan
                               for lvl in GAP_LEVELS)
                rows.append(CensusRow(
                    int(horizon), str(planner), n, int(sel.sum()), int(g.size - fin.size), within,
                    float(np.median(fin)) if fin.size else math.nan,
                    float(fin.max()) if fin.size else math.nan,
                    tuple(float(np.mean(~np.isfinite(e) | (e > lvl))) if e.size else math.nan
                          for lvl in EXCESS_LEVELS),
                    float(fe.max()) if fe.size else math.nan,
                    float(np.median(t) * 1e3) if t.size else math.nan))
    return rows


def _pct(v: float) -> str:
    return "-" if not math.isfinite(v) else f"{100 * v:.1f} %"


def census_table(ds: Any) -> str:
    """The summary as a Markdown table (the form of docs/results.md)."""
    levels = " | ".join(f"≤ {100 * lvl:g} %" for lvl in GAP_LEVELS)
    worse = " | ".join(f"proved > {100 * lvl:g} % worse" for lvl in EXCESS_LEVELS)
    lines = [f"| H | planner | UAVs in window | windows | certified {levels} | median gap | worst gap | "
             f"{worse} | worst proved | median plan time |",
             "|---|---|---|---|" + "---|" * (len(GAP_LEVELS) + len(EXCESS_LEVELS)) + "---|---|---|---|"]
    for r in census_summary(ds):
        if not r.windows:
            continue
        shares = " | ".join(_pct(v) for v in r.within)
        extra = f" ({r.no_plan} without a plan)" if r.no_plan else ""
        t = "-" if not math.isfinite(r.median_plan_ms) else f"{r.median_plan_ms:.0f} ms"
        lines.append(f"| {r.horizon} | {r.planner} | {r.window_uavs or 'all'} | {r.windows}{extra} | "
                     f"{shares} | {_pct(r.median_gap)} | {_pct(r.worst_gap)} | "
                     f"{' | '.join(_pct(v) for v in r.proved_worse)} | {_pct(r.worst_excess)} | {t} |")
    failed = int((ds["error"].values.astype(str) != "").sum())
    done = int(ds["done"].values.sum())
    lines.append("")
    spec = census_spec_from_json(ds.attrs["census_spec"])
    if spec.integration != "discrete":  # (the discrete rule's table is as it was)
        n = spec.integration_subintervals
        lines.append(f"Every window under the Kalman-Bucy rule ({n} sub-interval{'' if n == 1 else 's'} per "
                     "step): its plans, bounds and gaps are of that rule.")
    lines.append(f"{done} windows certified, {failed} failed. Gaps are certified: upper bounds on the "
                 "distance to the optimum; 'proved worse' counts plans another method beat (lower bounds)")
    return "\n".join(lines)
