"""The one sequence every Pyomo-based driver runs: build → warm start → solve → load → re-check.

SCIP, MAiNGO, Gurobi and the CasADi local solves all solve the same Pyomo transcription of the
window (:func:`~minlp_track.exact.formulations.pyomo_literal.build_model`); they differ only in how
the model reaches the solver and how the answer is read. Each driver is a :class:`PyomoBackend`:

1. *build* — the model of :meth:`PyomoBackend.options` (the clock starts before it: building counts
   against the time limit);
2. *warm start* — a start plan's full point by
   :func:`~minlp_track.exact.formulations.pyomo_literal.assign_solution`, then
   :meth:`PyomoBackend.prepare` (MAiNGO's finite boxes and reduced-space settling);
3. *solve* — :meth:`PyomoBackend.solve` with the time that is left, returning an :class:`Answer`:
   the termination, the solver's own words, its incumbent value, bound and nodes, and how to read
   a variable's value in its solution (none: no plan);
4. *load* — the controls ``S``, ``delta`` of every UAV and step through :attr:`Answer.value_of`;
5. *re-check* — the window's evaluator's verdict on them
   (:func:`~minlp_track.exact.results.recheck`), which decides the row's solution status and
   objective; the solver's own value is only quoted.

:func:`global_row` adds what every *global* solver's row gets: the call runs in a child process
killed past its hard limit (:func:`~minlp_track.exact.solvers.deadline.run_bounded`, a
:func:`~minlp_track.exact.results.killed_row` then), a bound of the collocated model is not
certified (:func:`~minlp_track.exact.results.collocated_row`), and a claimed infeasibility is
checked before it counts (:func:`~minlp_track.exact.solvers.confirm.confirm_infeasible`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from numpy.typing import NDArray

from ...core.status import SolutionStatus, TerminationCondition
from ..results import MethodResult, Recheck, collocated_row, killed_row, recheck
from .confirm import confirm_infeasible
from .deadline import run_bounded

if TYPE_CHECKING:
    from ...problem.window import Window
    from ..formulations.pyomo_literal import FormulationOptions


@dataclass(frozen=True, kw_only=True)
class Answer:
    """What a solver said about the model, before the evaluator's re-check.

    Attributes
    ----------
    termination:
        Why it stopped (from the backend's own status table).
    status_note:
        The backend's own status word as the row's message starts (``"SCIP status 'optimal'"``;
        empty: none).
    incumbent:
        The solver's own objective value of its plan (quoted beside the evaluator's).
    bound:
        Its dual bound (None: none), or a local method's value reported in the bound column.
    certified:
        Whether ``bound`` is proved (a global solver's bound is; a local value never).
    nodes, solver, interface:
        Branched nodes; the solver's version; the interface it was reached through.
    value_of:
        ``value_of(var)``: a model variable's value in the solver's solution (None: no plan).
    note:
        The message when there is no plan (default: ``"no solution found"``).
    describe:
        ``describe(check)``: the message for a plan, given the evaluator's verdict (default: the
        solver's incumbent beside the re-evaluated value, :meth:`Recheck.incumbent_note`).
    clip:
        Whether the loaded controls are clipped into the window's control bounds first (a local
        solver may end a hair outside them).
    """

    termination: TerminationCondition
    status_note: str = ""
    incumbent: float | None = None
    bound: float | None = None
    certified: bool = False
    nodes: int | None = None
    solver: str = ""
    interface: str = ""
    value_of: Callable[[Any], float] | None = None
    note: str = "no solution found"
    describe: Callable[[Recheck], str] | None = None
    clip: bool = False


class PyomoBackend(Protocol):
    """A solver that takes the window's Pyomo model (module docstring)."""

    @property
    def name(self) -> str:
        """The row's name ("SCIP (tightened MINLP)")."""
        ...

    @property
    def short(self) -> str:
        """The solver's short name ("SCIP"), as its incumbent is quoted."""
        ...

    def options(self, window: Window) -> FormulationOptions:
        """The formulation the solver gets."""
        ...

    def prepare(self, model: Any, window: Window, warm: bool) -> None:
        """Anything the model needs after the warm start's point is set (usually nothing)."""
        ...

    def solve(self, model: Any, window: Window, warm: bool, started: float, time_limit_s: float) -> Answer:
        """Solve ``model`` (from its current point when ``warm``) within ``time_limit_s`` of
        ``started`` (the :func:`time.perf_counter` time the sequence began: the build counts)."""
        ...


def solve_on_model(backend: PyomoBackend, window: Window, time_limit_s: float,
                   warm_start: NDArray[np.float64] | None) -> MethodResult:
    """The sequence of the module docstring, in this process: ``backend``'s row for ``window``."""
    from ..formulations.pyomo_literal import assign_solution, build_model

    t0 = time.perf_counter()
    opt = backend.options(window)
    model = build_model(window, opt)
    warm = warm_start is not None
    if warm_start is not None:
        assign_solution(model, window, np.asarray(warm_start, dtype=float), opt)
    backend.prepare(model, window, warm)
    answer = backend.solve(model, window, warm, t0, time_limit_s)
    wall = time.perf_counter() - t0
    return answer_row(backend.name, backend.short, window, model, answer, wall)


def load_controls(model: Any, value_of: Callable[[Any], float]) -> NDArray[np.float64]:
    """The controls ``(U, H, 2)`` of a solution: speed ``S`` and heading change ``delta``."""
    return np.array([[[value_of(model.S[a, k]), value_of(model.delta[a, k])] for k in model.K]
                     for a in model.U], dtype=float)


def answer_row(name: str, short: str, window: Window, model: Any, answer: Answer,
               wall_s: float) -> MethodResult:
    """The row of ``answer``: a proved infeasibility is a bound of ``+inf``; no plan keeps the
    solver's bound; a plan is loaded and re-checked by the window's evaluator."""

    def row(solution: SolutionStatus, objective: float | None, bound: float | None, certified: bool,
            message: str, controls: NDArray[np.float64] | None = None) -> MethodResult:
        text = f"{answer.status_note}; {message}" if answer.status_note else message
        return MethodResult(name=name, termination=answer.termination, solution=solution, objective=objective,
                            bound=bound, bound_certified=certified, wall_s=wall_s, nodes=answer.nodes,
                            solver=answer.solver, message=text, controls=controls, interface=answer.interface)

    if answer.termination is TerminationCondition.INFEASIBLE:
        return row(SolutionStatus.NONE, None, math.inf, True, "no plan satisfies (2)-(30)")
    if answer.value_of is None:
        return row(SolutionStatus.NONE, None, answer.bound, answer.certified, answer.note)
    controls = load_controls(model, answer.value_of)
    if answer.clip:
        lo, hi = window.control_bounds()
        controls = np.clip(controls, lo, hi)
    check = recheck(window, controls)
    if answer.describe is not None:
        message = answer.describe(check)
    else:
        message = check.incumbent_note(short, math.nan if answer.incumbent is None else answer.incumbent)
    return row(check.solution(answer.termination is TerminationCondition.OPTIMAL), check.objective,
               answer.bound, answer.certified, message, controls)


def bounded_row(backend: PyomoBackend, window: Window, time_limit_s: float,
                warm_start: NDArray[np.float64] | None, heartbeat: Callable[[float], None] | None, *,
                here: Callable[..., MethodResult] = solve_on_model, who: str = "", solver: str = "",
                interface: Callable[[], str] | None = None) -> MethodResult:
    """``here(backend, window, time_limit_s, warm_start)`` (default :func:`solve_on_model`; a
    driver passes its own name for it, which tests replace) in a child process killed past its
    hard limit: then a :func:`~minlp_track.exact.results.killed_row` (``who`` did not stop;
    ``solver``: its solver column; ``interface()``: its interface column)."""

    def killed(wall_s: float, hard_s: float) -> MethodResult:
        return killed_row(backend.name, solver or backend.short, who or backend.short, time_limit_s, wall_s,
                          hard_s, interface() if interface is not None else "")

    return run_bounded(here, time_limit_s, killed, backend, window, time_limit_s, warm_start,
                       heartbeat=heartbeat)


def global_row(backend: PyomoBackend, window: Window, time_limit_s: float,
               warm_start: NDArray[np.float64] | None, heartbeat: Callable[[float], None] | None, *,
               here: Callable[..., MethodResult] = solve_on_model, who: str = "",
               solver: str = "") -> MethodResult:
    """A global solver's row (module docstring): :func:`bounded_row`, the collocated model's
    bound not certified, a claimed infeasibility confirmed."""
    row = bounded_row(backend, window, time_limit_s, warm_start, heartbeat, here=here, who=who, solver=solver)
    return confirm_infeasible(window, collocated_row(window, row), warm_start, time_limit_s)
