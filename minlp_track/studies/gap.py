"""Measure the heuristic against certified bounds on one window: the ``minlp-track gap`` job.

The methods come from the registry (:mod:`minlp_track.methods.registry`): :func:`run_gap` runs
the ones named, in the registry's order, through its one contract; this module only chains their
start plans, stops at an interrupt, refutes a contradicted certificate and writes the table.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path
from typing import Any

from ..core.fileio import atomic_path
from ..core.status import TerminationCondition
from ..exact.results import MethodResult, bound_contradicts, relative_gap
from ..methods import registry
from ..methods.registry import Capability, MethodSpec
from ..problem.objective import check_window_numbers, no_information_objective
from ..problem.window import Window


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


def run_gap(window: Window, methods: Iterable[str] = DEFAULT_METHODS, *, time_limit_s: float = 60.0,
            seed: int = 0, settings: Mapping[str, Mapping[str, Any]] | None = None,
            node_limit: int | None = None, gap_tol: float = 1e-2,
            progress: Callable[[str], None] | None = None) -> GapReport:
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
    (:func:`refute_contradicted`)."""
    check_window_numbers(window)
    chosen = gap_methods(methods, settings)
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
    return GapReport(window, refute_contradicted(tuple(rows)))
