r"""Measure the heuristic against certified bounds on one window: the ``minlp-track gap`` job.

The methods come from the registry (:mod:`minlp_track.methods.registry`): :func:`run_gap` runs
the ones named, in the registry's order, through its one contract; this module only chains their
start plans, stops at an interrupt, refutes a contradicted certificate and writes the table.

Planners beside the methods (``gap --planner``, ``run_gap(..., planners=...)``): any planner the
closed loop flies (:func:`~minlp_track.loop.planners.make_planner`: the registry's, an outside
``module:attribute`` or entry point) plans the window once, after the methods, with a
:class:`numpy.random.Generator` of the report's seed (``default_rng(seed)``, the heuristic's
stream). Its answer is checked (a :class:`~minlp_track.planning.base.PlanResult` with finite
controls of the window's shape) and re-evaluated by the window's evaluator
(:func:`~minlp_track.problem.objective.evaluate`): the objective and feasibility reported are the
evaluator's. Its gap is against the best certified bound of the report's methods,
:math:`(F_p - \underline F)/|F_p|`, an upper bound on its distance to the optimum ("certified
within"), given only when some method certified a bound and the plan is feasible. A planner that
raises or answers a malformed plan is its ``failed`` row with the reason; the others go on. Its
feasible plan is evidence against a contradicted certificate as the methods' plans are
(:func:`refute_contradicted`).
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace
from enum import StrEnum
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..core.fileio import atomic_path
from ..core.status import TerminationCondition
from ..exact.results import MethodResult, bound_contradicts, relative_gap
from ..methods import registry
from ..methods.registry import Capability, MethodSpec
from ..problem.objective import check_window_numbers, no_information_objective
from ..problem.window import Window

if TYPE_CHECKING:
    from ..planning.base import Planner


def rule_text(window: Window) -> str:
    """The window's covariance rule in words (the tables' captions)."""
    if window.continuous:
        n = window.integration_subintervals
        return f"Kalman-Bucy rule ({n} sub-interval{'' if n == 1 else 's'} per step)"
    return "discrete rule"


def _solver_label(m: MethodResult) -> str:
    """`` [SCIP 10.0.2; PySCIPOpt 6.3.0 via Pyomo 6.10.1]``: the solver and the interface apart."""
    parts = [p for p in (m.solver, m.interface) if p and p != "minlp-track"]
    return f" [{'; '.join(parts)}]" if parts else ""


def reducible_gap(incumbent: float, bound: float, no_information: float) -> float:
    """The gap as a share of what any plan can change: (incumbent − bound) / (no-information
    objective − bound). Much of a window's objective can be out of every plan's reach (targets no
    UAV can see), which makes the plain gap look small."""
    return (incumbent - bound) / (no_information - bound) if no_information > bound else 0.0


class PlannerStatus(StrEnum):
    """What a planner's row says (module docstring): its plan as the evaluator finds it, or why
    there is none."""

    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    FAILED = "failed"
    """It raised, or answered with something that is no plan for the window (the reason says which)."""
    INTERRUPTED = "interrupted"
    """Ctrl-C (or a stop signal) while it planned; the planners after it did not run."""


@dataclass(frozen=True, eq=False)
class PlannerRow:
    """One planner's answer for the window, re-evaluated (module docstring).

    ``name`` is the name it was asked by (``aimed-polish``, ``mymod:Planner``), ``status`` the
    evaluator's verdict or the failure, ``objective`` the evaluator's objective (1) of its plan
    (None without a plan), ``controls`` the plan ``(U, H, 2)``, ``wall_s`` its time,
    ``evaluations`` what it says it spent, ``message`` its note or the failure's reason."""

    name: str
    status: PlannerStatus
    objective: float | None
    wall_s: float
    evaluations: int = 0
    controls: NDArray[np.float64] | None = None
    message: str = ""

    @property
    def has_plan(self) -> bool:
        """The evaluator accepts its plan."""
        return self.status is PlannerStatus.FEASIBLE

    def to_dict(self, best_bound: float | None) -> dict[str, Any]:
        """As plain JSON types, the plan included, with its gap to ``best_bound``."""
        g = relative_gap(self.objective, best_bound) if self.has_plan else None
        return {"name": self.name, "status": str(self.status), "objective": _finite(self.objective),
                "feasible": self.has_plan, "wall_s": self.wall_s, "evaluations": self.evaluations,
                "gap": _finite(g), "message": self.message,
                "controls": None if self.controls is None else np.asarray(self.controls, float).tolist()}


def _finite(v: Any) -> Any:
    return None if isinstance(v, float) and not math.isfinite(v) else v


@dataclass(frozen=True, eq=False)
class GapReport:
    """All methods' rows for one window, the best certified bound and the heuristic's gap, and
    the rows of the planners run beside them (none unless asked for)."""

    window: Window
    methods: tuple[MethodResult, ...]
    planners: tuple[PlannerRow, ...] = ()

    @property
    def best_bound(self) -> float | None:
        bounds = [m.bound for m in self.methods if m.bound_certified and m.bound is not None]
        return max(bounds) if bounds else None

    @property
    def heuristic(self) -> MethodResult:
        return self.methods[0]

    @property
    def gap(self) -> float | None:
        """The heuristic's gap to the best certified bound (None: no bound, or the heuristic's
        plan is infeasible — then there is no gap to speak of)."""
        if not self.heuristic.has_plan:
            return None
        return relative_gap(self.heuristic.objective, self.best_bound)

    @cached_property
    def no_information(self) -> float:
        """The objective if nothing were measured (an upper bound on every plan's)."""
        return no_information_objective(self.window)

    @property
    def reducible_gap(self) -> float | None:
        """The heuristic's :func:`reducible_gap` to the best certified bound."""
        best, inc = self.best_bound, self.heuristic.objective
        if best is None or inc is None or not self.heuristic.has_plan:
            return None
        return reducible_gap(inc, best, self.no_information)

    def table(self) -> str:
        best = self.best_bound
        head = (f"window: {self.window.uavs[0].name} at step {self.window.step}, "
                f"{self.window.n_uavs} UAV(s), {self.window.n_targets} target(s), "
                f"H = {self.window.horizon_steps}, {len(self.window.buildings)} buildings, "
                f"{rule_text(self.window)}")
        rows = [("method", "status", "objective", "bound", "gap to best bound", "wall", "nodes")]
        for m in self.methods:
            bound = "-" if m.bound is None else (f"{m.bound:.6g}" + (" (certified)" if m.bound_certified
                                                                       else " (not a bound)"))
            g = relative_gap(m.objective, best) if m.has_plan else None
            gap_cell = "plan infeasible" if m.objective is not None and not m.has_plan else (
                "-" if g is None else f"{100 * g:.2f} %")
            rows.append((m.name, f"{m.termination}; {m.solution}",
                         "-" if m.objective is None else f"{m.objective:.6g}", bound,
                         gap_cell, f"{m.wall_s:.2f} s",
                         "-" if m.nodes is None else str(m.nodes)))
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        lines = [head, ""] + ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip()
                              for r in rows]
        gap = self.gap
        lines.append("")
        if self.heuristic.has_plan:
            verdict = f"(incumbent - bound) / |incumbent| = {'-' if gap is None else f'{100 * gap:.2f} %'}"
        else:
            verdict = "none: the heuristic found no feasible plan (see its note)"
        lines.append(f"best certified bound: {'-' if best is None else f'{best:.6g}'};  heuristic gap "
                     f"{verdict}")
        share = self.reducible_gap
        if share is not None:
            lines.append(f"of what a plan can change (no-information objective "
                         f"{self.no_information:.6g} - bound): {100 * share:.2f} %")
        notes = [f"  {m.name}{_solver_label(m)}: {m.message}" for m in self.methods if m.message]
        return "\n".join([*lines, "", "notes:", *notes, *self._planner_lines()])

    def _planner_lines(self) -> list[str]:
        """The planners' table and notes (nothing without planners)."""
        if not self.planners:
            return []
        best = self.best_bound
        rows = [("planner", "status", "objective (re-evaluated)", "gap to best bound", "wall")]
        for p in self.planners:
            g = relative_gap(p.objective, best) if p.has_plan else None
            cell = ("plan infeasible" if p.status is PlannerStatus.INFEASIBLE else
                    "-" if g is None else f"certified within {100 * g:.2f} %")
            rows.append((p.name, str(p.status), "-" if p.objective is None else f"{p.objective:.6g}", cell,
                         f"{p.wall_s:.2f} s"))
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        table = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows]
        why = ("" if best is not None else
               "; no method certified a bound, so no planner's gap is certified")
        notes = [f"  {p.name}: {p.message}" for p in self.planners if p.message]
        return ["", f"planners (each plan re-evaluated by the window's evaluator{why}):", *table,
                *(["", "planner notes:", *notes] if notes else [])]

    def to_json_dict(self) -> dict[str, Any]:
        def clean(v: Any) -> Any:
            return None if isinstance(v, float) and not math.isfinite(v) else v

        return {"window": {"step": self.window.step, "owner": self.window.uavs[0].name,
                           "uavs": self.window.n_uavs, "targets": self.window.n_targets,
                           "horizon_steps": self.window.horizon_steps,
                           "integration": self.window.integration,
                           "integration_subintervals": self.window.integration_subintervals},
                "methods": [{k: clean(v) for k, v in m.to_dict().items()} for m in self.methods],
                "best_bound": clean(self.best_bound), "gap": clean(self.gap),
                "heuristic_feasible": self.heuristic.has_plan,
                "gap_of_reducible": clean(self.reducible_gap),
                "no_information_objective": self.no_information,
                **({"planners": [p.to_dict(self.best_bound) for p in self.planners]}
                   if self.planners else {})}

    def save_json(self, path: str | Path) -> Path:
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(self.to_json_dict(), indent=1), encoding="utf-8")
        return Path(path)


def refute_contradicted(rows: tuple[MethodResult, ...], planners: Iterable[PlannerRow] = ()
                        ) -> tuple[MethodResult, ...]:
    """No certificate may contradict a plan the window's evaluator re-checked as feasible (a
    method's, or a planner's of ``planners``): a row whose certified bound (or proved
    infeasibility, a bound of +inf) lies above the best such plan is reported as failed
    (``error``, bound no longer certified) with the reason."""
    plans = [(m.objective, m.name) for m in rows if m.has_plan and m.objective is not None]
    plans += [(p.objective, f"planner {p.name}") for p in planners if p.has_plan and p.objective is not None]
    if not plans:
        return rows
    best, who = min(plans)
    out = []
    for m in rows:
        if m.bound_certified and m.bound is not None and bound_contradicts(m.bound, best):
            claim = "infeasibility" if math.isinf(m.bound) else f"bound {m.bound:.9g}"
            out.append(replace(
                m, termination=TerminationCondition.ERROR, bound_certified=False,
                message=f"refuted: its certified {claim} lies above the plan of {who} that the "
                        f"window's evaluator accepts ({best:.9g}); reported as failed "
                        f"(it said: {m.termination}; {m.message})"))
        else:
            out.append(m)
    return tuple(out)


#: What a gap report always runs, first: the heuristic (the report measures it) and the
#: information bound.
ALWAYS = ("heuristic", "information")
#: The methods it runs besides unless told otherwise: the branch and bound on the controls.
DEFAULT_METHODS = ("bnb",)


def gap_methods(methods: Iterable[str] = DEFAULT_METHODS,
                settings: Mapping[str, Mapping[str, Any]] | None = None) -> tuple[MethodSpec, ...]:
    """The methods a report of ``methods`` runs (:data:`ALWAYS` and ``methods``, in the registry's
    order), checked before any work: an unknown name, a method that cannot run here (the install
    hint), settings of a method that does not run, and settings a method refuses."""
    chosen = registry.resolve((*ALWAYS, *methods))
    run = [s.name for s in chosen]
    for name in settings or {}:
        if name not in run:
            registry.get(name)  # an unknown name is named as such
            raise ValueError(f"settings of {name!r}: {registry.get(name).short} runs only when it is among "
                             f"the methods ({', '.join(run)})")
    for spec in chosen:
        spec.checked_settings((settings or {}).get(spec.name))
    return chosen


def gap_planners(names: Iterable[str], time_limit_s: float = 60.0) -> tuple[tuple[str, Planner], ...]:
    """The planners called ``names``, made before any work (each name once, in the order given):
    :func:`~minlp_track.loop.planners.make_planner` with its default budget and ``time_limit_s``
    as an exact planner's time limit per plan. A name that gives no planner is a
    :class:`~minlp_track.loop.plugins.PlannerLoadError` (a :class:`ValueError` naming it and why),
    a registry planner that cannot run here a
    :class:`~minlp_track.core.errors.SolverMissingError` (the install hint)."""
    from ..loop.planners import make_planner, planner_names

    out = []
    for name in dict.fromkeys(names):
        if name in planner_names():
            registry.get(name).require()
        out.append((name, make_planner(name, exact_time_limit_s=time_limit_s)))
    return tuple(out)


def plan_row(name: str, planner: Planner, window: Window, seed: int) -> PlannerRow:
    """``planner``'s row for ``window`` (module docstring): planned with ``default_rng(seed)``,
    checked and re-evaluated; a failure is its ``failed`` row with the reason (an interrupt its
    ``interrupted`` row)."""
    from ..loop.plugins import PlannerFailure
    from ..planning.base import PlanResult
    from ..problem.objective import evaluate

    t0 = time.perf_counter()
    try:
        res = planner.plan(window, np.random.default_rng(seed))
    except KeyboardInterrupt:
        return PlannerRow(name, PlannerStatus.INTERRUPTED, None, time.perf_counter() - t0,
                          message="interrupted while it planned")
    except Exception as exc:  # any error of the planner's own code is its row, not the report's end
        text = " ".join(str(exc).split()) or type(exc).__name__
        why = text if isinstance(exc, PlannerFailure) else f"raised {type(exc).__name__}: {text}"
        return PlannerRow(name, PlannerStatus.FAILED, None, time.perf_counter() - t0,
                          message=f"failed: {why}")
    wall_s = time.perf_counter() - t0

    def failed(why: str) -> PlannerRow:
        return PlannerRow(name, PlannerStatus.FAILED, None, wall_s, message=f"failed: {why}")

    if not isinstance(res, PlanResult):
        return failed(f"returned {type(res).__name__}, not a PlanResult")
    try:
        controls = np.array(res.controls, dtype=float)
    except (TypeError, ValueError) as exc:
        return failed(f"its controls are not numbers: {exc}")
    shape = (window.n_uavs, window.horizon_steps, 2)
    if controls.shape != shape:
        return failed(f"controls of shape {controls.shape}, the window's is {shape} (UAVs, horizon steps, "
                      "speed and heading change)")
    if not np.isfinite(controls).all():
        return failed(f"controls not finite ({int((~np.isfinite(controls)).sum())} NaN or infinite)")
    ev = evaluate(window, controls)
    feasible = bool(ev.feasible[0])
    try:
        evaluations = int(res.evaluations)
    except (TypeError, ValueError, OverflowError):
        evaluations = 0
    return PlannerRow(name, PlannerStatus.FEASIBLE if feasible else PlannerStatus.INFEASIBLE,
                      float(ev.objective[0]), wall_s, evaluations, controls, str(res.message))


def run_gap(window: Window, methods: Iterable[str] = DEFAULT_METHODS, *, time_limit_s: float = 60.0,
            seed: int = 0, settings: Mapping[str, Mapping[str, Any]] | None = None,
            node_limit: int | None = None, gap_tol: float = 1e-2,
            progress: Callable[[str], None] | None = None, planners: Iterable[str] = ()) -> GapReport:
    """The rows of ``window``'s gap report: the heuristic and the information bound, then each of
    ``methods`` (names of :mod:`minlp_track.methods.registry`; default the branch and bound), in the
    registry's order, each through the registry's contract
    (:meth:`~minlp_track.methods.registry.MethodSpec.solve`).

    Each method gets ``time_limit_s`` (a local one at most its cap), ``gap_tol`` and ``node_limit``
    (the methods that take them: the branch and bound stops at ``gap_tol`` or after ``node_limit``
    boxes, a bound that does not depend on the machine's speed), ``settings[name]`` (SCIP's and
    MAiNGO's parameters, the heuristic's ``starts``/``max_evaluations``, ...), and as its start the
    best plan so far of the methods that give one (the heuristic's, or the polish's when better).
    The polish runs only from a plan. Everything asked for is checked before any work
    (:func:`gap_methods`). A method that fails is its ``error`` row; an interrupt ends the report
    with an ``interrupted`` row for the method that was running (the rest are not started). A
    certificate that contradicts a plan the evaluator accepts is refuted
    (:func:`refute_contradicted`).

    ``planners`` (names :func:`~minlp_track.loop.planners.make_planner` takes) each plan the window
    after the methods (module docstring), made before any work (:func:`gap_planners`); not after
    an interrupt."""
    check_window_numbers(window)
    chosen = gap_methods(methods, settings)
    made = gap_planners(planners, time_limit_s)
    say = progress or (lambda _: None)
    rows: list[MethodResult] = []
    start, start_value = None, math.inf
    for spec in chosen:
        if spec.has(Capability.NEEDS_START) and start is None:
            continue
        row = spec.solve(window, time_limit_s=time_limit_s, start=start,
                         settings=(settings or {}).get(spec.name), node_limit=node_limit, gap_tol=gap_tol,
                         seed=seed, progress=say)
        rows.append(row)
        if row.termination is TerminationCondition.INTERRUPTED:  # Ctrl-C (or a signal made one)
            say("  interrupted: the remaining methods are skipped")
            break
        if spec.has(Capability.GIVES_START) and row.has_plan and row.objective is not None \
                and row.objective < start_value:
            start, start_value = row.controls, row.objective  # the better start for the methods after it
    planned: list[PlannerRow] = []
    if not any(r.termination is TerminationCondition.INTERRUPTED for r in rows):
        for name, planner in made:
            say(f"planner {name}")
            planned.append(plan_row(name, planner, window, seed))
            if planned[-1].status is PlannerStatus.INTERRUPTED:
                say("  interrupted: the remaining planners are skipped")
                break
    return GapReport(window, refute_contradicted(tuple(rows), planned), tuple(planned))
