"""Measure the heuristic against certified bounds on one window: the ``minlp-track gap`` job."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property, partial
from pathlib import Path
from typing import Any

import numpy as np

from ..core.fileio import atomic_path
from ..core.status import SolutionStatus, TerminationCondition
from ..exact.branch_bound import BRANCH_AND_BOUND_NAME, branch_and_bound
from ..exact.formulations.pyomo_literal import unsupported_reason
from ..exact.information_bound import BoundResult, information_bound
from ..exact.results import (
    HEURISTIC_NAME,
    MethodResult,
    bound_contradicts,
    from_plan,
    relative_gap,
    row_or_failure,
    skipped,
)
from ..exact.solvers.casadi_local import CASADI_LABELS, CASADI_METHODS, solve_casadi
from ..exact.solvers.scip import solve_scip
from ..planning.nelder_mead import NelderMeadPlanner
from ..problem.objective import check_window_numbers, no_information_objective
from ..problem.window import Window


def bound_row(ib: BoundResult) -> MethodResult:
    """The information bound as a report row (a value, no plan)."""
    return MethodResult(ib.name, TerminationCondition.COMPLETED, SolutionStatus.NONE, None, ib.bound,
                        ib.certified, ib.wall_s, None, "minlp-track", ib.note)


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


@dataclass(frozen=True, eq=False)
class GapReport:
    """All methods' rows for one window, the best certified bound and the heuristic's gap."""

    window: Window
    methods: tuple[MethodResult, ...]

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
        return "\n".join([*lines, "", "notes:", *notes])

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
                "no_information_objective": self.no_information}

    def save_json(self, path: str | Path) -> Path:
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(self.to_json_dict(), indent=1), encoding="utf-8")
        return Path(path)


def refute_contradicted(rows: tuple[MethodResult, ...]) -> tuple[MethodResult, ...]:
    """No certificate may contradict a plan the window's evaluator re-checked as feasible: a row
    whose certified bound (or proved infeasibility, a bound of +inf) lies above the best such
    plan is reported as failed (``error``, bound no longer certified) with the reason."""
    plans = [(m.objective, m.name) for m in rows if m.has_plan and m.objective is not None]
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


def _check_solvers(scip: bool, scip_settings: dict[str, Any] | None, maingo: bool,
                   maingo_settings: dict[str, Any] | None, gurobi: bool) -> None:
    """Before any long work: settings only for solvers that run, and every solver asked for there."""
    if scip_settings is not None and not scip:
        raise ValueError("scip_settings: set SCIP, which runs only with scip=True")
    if maingo_settings is not None and not maingo:
        raise ValueError("maingo_settings: set MAiNGO, which runs only with maingo=True")
    if scip_settings is not None:
        from ..exact.solvers.options import check_scip_settings

        check_scip_settings(scip_settings)
    if maingo:
        from ..exact.solvers.maingo import check_maingo_settings, require_maingo

        require_maingo()
        if maingo_settings is not None:
            check_maingo_settings(maingo_settings)
    if gurobi:
        from ..exact.solvers.gurobi import require_gurobi

        require_gurobi()


def _branch_and_bound_row(window: Window, time_limit_s: float, gap_tol: float,
                          start: np.ndarray | None, node_limit: int | None,
                          say: Callable[[str], None]) -> MethodResult:
    """The branch and bound on the controls, reporting its progress every 10 s."""
    say(f"branch and bound on the controls (time limit {time_limit_s:g} s, "
        f"gap tolerance {100 * gap_tol:g} %)")
    last = [0.0]

    def report(wall: float, incumbent: float, bound: float, n_open: int) -> None:
        if wall - last[0] >= 10.0:
            last[0] = wall
            g = relative_gap(incumbent, bound) if math.isfinite(incumbent) else None
            say(f"  {wall:.0f} s: incumbent {incumbent:.6g}, bound {bound:.6g}, gap "
                f"{'-' if g is None else f'{100 * g:.2f} %'}, {n_open} open boxes")

    return branch_and_bound(window, time_limit_s, gap_tol, start, max_nodes=node_limit, progress=report)[0]


#: The global solvers of ``gap`` and ``export``: option name → label.
GLOBAL_SOLVERS = {"scip": "SCIP", "maingo": "MAiNGO", "gurobi": "Gurobi"}


def settings_text(settings: dict[str, Any] | None, limit: int = 6) -> str:
    """``"settings: a = 1, b = 'x'"``: what a solver ran with, for a failed row (``""``: none)."""
    if not settings:
        return ""
    items = [f"{k} = {v!r}" for k, v in settings.items()]
    more = f", ... ({len(items) - limit} more)" if len(items) > limit else ""
    return "settings: " + ", ".join(items[:limit]) + more


def _global_solver_call(name: str, window: Window, time_limit_s: float, start: np.ndarray | None,
                        settings: Any, beat: Callable[[float], None]) -> Callable[[], MethodResult]:
    """The call that runs global solver ``name`` (a key of :data:`GLOBAL_SOLVERS`) on ``window``."""
    if name == "scip":
        return lambda: solve_scip(window, time_limit_s, settings, warm_start=start, heartbeat=beat)
    if name == "maingo":
        from ..exact.solvers.maingo import solve_maingo

        return lambda: solve_maingo(window, time_limit_s, settings, warm_start=start, heartbeat=beat)
    from ..exact.solvers.gurobi import solve_gurobi

    return lambda: solve_gurobi(window, time_limit_s, warm_start=start, heartbeat=beat)


def _skip_reason(name: str, window: Window) -> str | None:
    """Why global solver ``name`` does not run on ``window`` (None: it runs)."""
    if name == "maingo":
        from ..exact.solvers.maingo import maingo_skip_reason

        return maingo_skip_reason(window)
    return unsupported_reason(window)


def global_solver_row(name: str, window: Window, time_limit_s: float, start: np.ndarray | None,
                      settings: Any = None, beat: Callable[[float], None] | None = None) -> MethodResult:
    """Global solver ``name``'s row for ``window``: its answer, a ``skipped`` row where the exact
    formulations do not take the window, or the ``error`` (``interrupted``) row of a solver that
    failed (:func:`~minlp_track.exact.results.row_or_failure`): never an exception (an interrupt
    is an ``interrupted`` row: :func:`run_gap` then stops and reports)."""
    label = GLOBAL_SOLVERS[name]
    reason = _skip_reason(name, window)
    if reason is not None:
        return skipped(f"{label} (tightened MINLP)", reason, label)
    call = _global_solver_call(name, window, time_limit_s, start, settings, beat or (lambda _: None))
    return row_or_failure(f"{label} (tightened MINLP)", label, call, settings_text(settings),
                          interrupt_row=True)


def _own_rows(rows: list[MethodResult], window: Window, seed: int, planner: NelderMeadPlanner | None,
              polish: bool, time_limit_s: float, say: Callable[[str], None],
              branch_bound: Callable[..., MethodResult] | None) -> np.ndarray | None:
    """Append the heuristic's, the information bound's, the polish's (with ``polish``) and the
    branch and bound's rows to ``rows``; returns the exact methods' start. An interrupt anywhere
    in them (a progress line included) ends them with an ``interrupted`` row for the method that
    was running: the report then holds what was done."""
    running, t0, start = HEURISTIC_NAME, time.perf_counter(), None
    try:
        say("heuristic")
        heuristic = from_plan((planner or NelderMeadPlanner()).plan(window, np.random.default_rng(seed)))
        rows.append(heuristic)
        running, t0 = "information bound", time.perf_counter()
        say("information bound")
        rows.append(bound_row(information_bound(window)))
        start = heuristic.controls if heuristic.has_plan else None
        if polish and start is not None:
            from ..exact.polish import POLISH_NAME, polish_row

            running, t0 = POLISH_NAME, time.perf_counter()
            say("Ipopt polish of the heuristic's plan (local)")
            polished = polish_row(window, start, min(30.0, time_limit_s))
            rows.append(polished)
            if polished.has_plan and (polished.objective or math.inf) < (heuristic.objective or math.inf):
                start = polished.controls  # the better start for the exact methods
        if branch_bound is not None:
            running, t0 = BRANCH_AND_BOUND_NAME, time.perf_counter()
            rows.append(branch_bound(start=start))  # (it reports its own interrupt as its row)
    except KeyboardInterrupt:
        rows.append(MethodResult(running, TerminationCondition.INTERRUPTED, SolutionStatus.NONE, None, None,
                                 False, time.perf_counter() - t0, None, "minlp-track",
                                 "interrupted before it answered: no plan, no bound"))
    return start


def _stopped(rows: list[MethodResult]) -> bool:
    return any(m.termination is TerminationCondition.INTERRUPTED for m in rows)


def _global_solver_rows(window: Window, time_limit_s: float, start: np.ndarray | None,
                        solvers: dict[str, Any], say: Callable[[str], None]) -> list[MethodResult]:
    """SCIP, MAiNGO and Gurobi, those of ``solvers`` (name → settings, or None for the defaults);
    after an interrupt the rest are not started."""
    rows: list[MethodResult] = []
    for name, settings in solvers.items():
        if _stopped(rows):
            break
        label = GLOBAL_SOLVERS[name]
        if _skip_reason(name, window) is None:
            say(f"{label} (time limit {time_limit_s:g} s, started at the heuristic's plan)")

        def beat(t: float, who: str = label) -> None:
            say(f"  {who}: {t:.0f} s of {time_limit_s:g} s")

        rows.append(global_solver_row(name, window, time_limit_s, start, settings, beat))
    return rows


def _casadi_rows(window: Window, time_limit_s: float, say: Callable[[str], None]) -> list[MethodResult]:
    """Ipopt and Bonmin through CasADi (local values, never bounds), at most 30 s each."""
    rows: list[MethodResult] = []
    reason = unsupported_reason(window)
    for method in CASADI_METHODS:
        if _stopped(rows):
            break
        if reason is not None:
            rows.append(skipped(CASADI_LABELS[method], reason, "CasADi"))
            continue
        say(f"{method} through CasADi (local)")
        limit = min(30.0, time_limit_s)

        def beat(t: float, m: str = method, lim: float = limit) -> None:
            say(f"  {m}: {t:.0f} s of {lim:g} s")

        rows.append(row_or_failure(CASADI_LABELS[method], "CasADi",
                                   partial(solve_casadi, window, method, limit, heartbeat=beat),
                                   interrupt_row=True))
    return rows


def run_gap(window: Window, time_limit_s: float = 60.0, seed: int = 0,
            planner: NelderMeadPlanner | None = None, scip: bool = False,
            progress: Callable[[str], None] | None = None,
            scip_settings: dict[str, Any] | None = None, casadi: bool = False,
            branch_bound: bool = True, gap_tol: float = 1e-2,
            node_limit: int | None = None, maingo: bool = False,
            maingo_settings: dict[str, Any] | None = None, gurobi: bool = False,
            polish: bool = False) -> GapReport:
    """Heuristic, information bound, branch and bound on the controls (optional; stops at
    ``gap_tol``, or after ``node_limit`` boxes: a bound that does not depend on the machine's
    speed), SCIP (only with ``scip``: on the README's windows it never moved the plan or the
    bound), MAiNGO (only with ``maingo``: a second global solver,
    :mod:`minlp_track.exact.solvers.maingo`), Gurobi (only with ``gurobi``; skipped with the reason where
    the window exceeds the pip licence, :mod:`minlp_track.exact.solvers.gurobi`) and the CasADi local
    solves (optional), and with ``polish`` Ipopt on the smooth piece around the heuristic's plan
    (:mod:`minlp_track.exact.solvers.casadi_native`; local, re-checked). Each exact method gets
    ``time_limit_s`` and the heuristic's plan as its start."""
    check_window_numbers(window)
    _check_solvers(scip, scip_settings, maingo, maingo_settings, gurobi)
    say = progress or (lambda _: None)
    rows: list[MethodResult] = []
    start = _own_rows(rows, window, seed, planner, polish, time_limit_s, say,
                      partial(_branch_and_bound_row, window, time_limit_s, gap_tol, node_limit=node_limit,
                              say=say) if branch_bound else None)
    if _stopped(rows):  # Ctrl-C (or a signal made one): report what there is
        say("  interrupted: the remaining methods are skipped")
        return GapReport(window, refute_contradicted(tuple(rows)))
    solvers = {name: settings for name, run, settings in (("scip", scip, scip_settings),
                                                          ("maingo", maingo, maingo_settings),
                                                          ("gurobi", gurobi, None)) if run}
    rows += _global_solver_rows(window, time_limit_s, start, solvers, say)
    if casadi and not _stopped(rows):
        rows += _casadi_rows(window, time_limit_s, say)
    if _stopped(rows):
        say("  interrupted: the remaining methods are skipped")
    return GapReport(window, refute_contradicted(tuple(rows)))
