r"""MAiNGO on the window's MINLP (1)–(30): a second deterministic global solver beside SCIP.

MAiNGO (McCormick-based Algorithm for mixed-integer Nonlinear Global Optimization, RWTH Aachen;
PyPI ``maingopy``) bounds a problem with McCormick relaxations of its factorable expressions,
solved as LPs (CLP), and branches on every variable, binaries included. It reads the same Pyomo
model as SCIP (:func:`minlp_track.exact.formulations.pyomo_literal.build_model`), translated here
node by node into MAiNGO's expression type.

Why our own translator, not Pyomo's ``appsi`` MAiNGO interface
--------------------------------------------------------------
``maingopy`` 0.10.3's Python operators convert a plain ``float`` operand to single precision:
``2.7 * x`` evaluates to ``2.700000047683716 x``. The literal model's big-M rows (line of sight
(15)–(16): coefficients near ``2e6`` that must cancel to ``1e-2``) then lose their meaning and
MAiNGO "proves" a window with a feasible plan infeasible — which is what the ``appsi`` interface
reports on the smallest test window. Here every constant becomes a ``maingopy.FFVar`` (a
double-precision constant of MAiNGO's own type) before it meets a variable; a test evaluates the
translated model at a plan and compares it with Pyomo's values.

What else the translation does
------------------------------
* MAiNGO needs a finite box for every variable. The formulation leaves two kinds unbounded, and
  both get bounds that are valid by construction: the unwrapped heading
  :math:`\theta_k \in \theta_0 + [\sum_{i<k}\delta^{\min}_i, \sum_{i<k}\delta^{\max}_i]` (by (5)
  and the heading step), and the tightened model's determinant
  :math:`D_{jk} = \Sigma_{xx}\Sigma_{yy} - \Sigma_{xy}^2 \le \bar\Sigma_{xx}\bar\Sigma_{yy}` (the
  covariances' upper bounds). Any other unbounded variable is an error, named.
* Fixed variables (the tightened model fixes hidden measurements) become constants.
* A ranged row ``l <= g <= u`` becomes two inequalities ``g - u <= 0`` and ``l - g <= 0``.

The dual bound
--------------
MAiNGO's final lower bound (``get_final_LBD``) is the least lower bound over the nodes it has not
fathomed: proved at every stop, limits included, as SCIP's. MAiNGO's feasibility tolerances
(``deltaEq``, ``deltaIneq``) relax the rows, which can only lower that bound. The plan it returns
is re-checked by the window's evaluator as every method's; a bound above a plan the evaluator
accepts is refuted by :func:`minlp_track.gap.refute_contradicted` as for every certifier.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import SolverMissingError
from ..status import MAINGO_TERMINATION, SolutionStatus, TerminationCondition, termination_from
from .deadline import run_bounded
from .results import MethodResult, recheck

if TYPE_CHECKING:
    from ..window import Window

#: The settings MAiNGO runs with unless told otherwise: tolerances of the same order as SCIP's
#: packaged ``scip.set`` (absolute and relative optimality gap, feasibility of rows), the log off.
DEFAULT_MAINGO_SETTINGS: dict[str, float | int] = {
    "epsilonA": 1e-9, "epsilonR": 1e-4, "deltaEq": 1e-6, "deltaIneq": 1e-6,
    "loggingDestination": 0, "writeCsv": 0, "writeJson": 0, "writeResultFile": 0,
}

#: Settings a caller may not override: this driver sets them from its own arguments.
_OWN_SETTINGS = frozenset({"maxTime", "loggingDestination"})


def maingo_available() -> bool:
    """Whether ``maingopy`` can be imported."""
    try:
        import maingopy  # noqa: F401
    except ImportError:
        return False
    return True


def maingo_version() -> str:
    """``"MAiNGO 0.10.3"`` (the version of the ``maingopy`` package, which bundles the solver)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return f"MAiNGO {version('maingopy')}"
    except PackageNotFoundError:  # pragma: no cover - imported from a source tree
        return "MAiNGO"


def check_maingo_settings(settings: dict[str, Any]) -> None:
    """Refuse a setting this driver owns or a value that is not a finite number (naming it)."""
    for key, val in settings.items():
        if key in _OWN_SETTINGS:
            raise ValueError(f"MAiNGO setting {key!r}: set by the driver (use time_limit_s)")
        if isinstance(val, bool) or not isinstance(val, int | float) or not math.isfinite(float(val)):
            raise ValueError(f"MAiNGO setting {key!r} = {val!r}: not a finite number")


# --------------------------------------------------------------------------------------------
# Pyomo expression → MAiNGO expression


def _unary_functions() -> dict[str, Callable[[Any], Any]]:
    import maingopy as mg

    return {"sin": mg.sin, "cos": mg.cos, "tan": mg.tan, "exp": mg.exp, "log": mg.log,
            "sqrt": mg.sqrt, "atan": mg.atan, "asin": mg.asin, "acos": mg.acos,
            "sinh": mg.sinh, "cosh": mg.cosh, "tanh": mg.tanh}


class PyomoToMaingo:
    """Translate Pyomo expressions over a fixed list of variables into MAiNGO expressions.

    Every number that meets a MAiNGO variable is first made a double-precision ``FFVar``
    constant (see the module docstring); ``x**n`` with an integer ``n`` stays an integer power.
    """

    def __init__(self, index: dict[int, int]) -> None:
        self.index = index  # id(pyomo var) → position in MAiNGO's variable list
        self._functions = _unary_functions()
        self._named: dict[int, Any] = {}  # id(named expression) → its translation (a DAG node)
        self._variables: Sequence[Any] | None = None

    def __call__(self, expr: Any, variables: Sequence[Any]) -> Any:
        import maingopy as mg

        if variables is not self._variables:  # a new evaluation: named expressions anew
            self._named, self._variables = {}, variables
        out = self._walk(expr, variables)
        return out if isinstance(out, mg.FFVar) else mg.FFVar(float(out))

    def _leaf(self, node: Any, variables: Sequence[Any]) -> Any:
        from pyomo.core.expr.numvalue import native_numeric_types, value

        if type(node) in native_numeric_types:
            return float(node)
        if node.is_variable_type() and not node.fixed:
            return variables[self.index[id(node)]]
        return float(value(node))  # a fixed variable or a parameter: a constant

    def _walk(self, node: Any, variables: Sequence[Any]) -> Any:
        from pyomo.core.expr.numvalue import native_numeric_types, value

        if type(node) in native_numeric_types or not node.is_expression_type():
            return self._leaf(node, variables)
        if not node.is_potentially_variable():
            return float(value(node))
        if node.is_named_expression_type():  # translated once and shared (a DAG, not a tree)
            key = id(node)
            if key not in self._named:
                self._named[key] = self._walk(node.expr, variables)
            return self._named[key]
        args = [self._walk(a, variables) for a in node.args]
        return self._combine(node, args)

    def _combine(self, node: Any, args: list[Any]) -> Any:
        import maingopy as mg
        from pyomo.core.expr import (
            DivisionExpression,
            MonomialTermExpression,
            NegationExpression,
            PowExpression,
            ProductExpression,
            SumExpression,
        )

        def ff(v: Any) -> Any:
            return v if isinstance(v, mg.FFVar) else mg.FFVar(float(v))

        if isinstance(node, SumExpression):  # LinearExpression included
            const = sum(a for a in args if not isinstance(a, mg.FFVar))
            terms = [a for a in args if isinstance(a, mg.FFVar)]
            total = terms[0] if terms else ff(const)
            for t in terms[1:]:
                total = total + t
            return total + ff(const) if terms and const != 0.0 else total
        if isinstance(node, ProductExpression | MonomialTermExpression):
            numbers = [a for a in args if not isinstance(a, mg.FFVar)]
            if len(numbers) == 2 or any(a == 0.0 for a in numbers):
                return math.prod(numbers)  # constant (a zero coefficient included)
            if numbers == [1.0]:
                return args[1] if numbers[0] is args[0] else args[0]
            return ff(args[0]) * ff(args[1])
        if isinstance(node, DivisionExpression):
            return ff(args[0]) / ff(args[1])
        if isinstance(node, NegationExpression):
            return -ff(args[0])
        if isinstance(node, PowExpression):
            return self._power(args[0], args[1])
        return self._function(node, ff(args[0]))

    def _function(self, node: Any, arg: Any) -> Any:
        """``abs`` and the unary functions (sin, cos, exp, …) of a MAiNGO expression."""
        import maingopy as mg
        from pyomo.core.expr import AbsExpression, UnaryFunctionExpression

        if isinstance(node, AbsExpression):
            return mg.fabs(arg)
        if isinstance(node, UnaryFunctionExpression):
            name = node.getname()
            if name not in self._functions:
                raise ValueError(f"MAiNGO translation: function {name!r} is not supported")
            return self._functions[name](arg)
        raise ValueError(f"MAiNGO translation: expression type {type(node).__name__} is not supported")

    @staticmethod
    def _power(base: Any, exponent: Any) -> Any:
        import maingopy as mg

        if isinstance(exponent, mg.FFVar):
            raise ValueError("MAiNGO translation: a variable exponent is not supported")
        b = base if isinstance(base, mg.FFVar) else mg.FFVar(float(base))
        if float(exponent).is_integer():
            n = int(exponent)
            return mg.sqr(b) if n == 2 else mg.pow(b, n)
        return mg.pow(b, float(exponent))


# --------------------------------------------------------------------------------------------
# the model handed to MAiNGO


def bound_for_maingo(m: Any, window: Window) -> None:
    """Give the formulation's unbounded variables the finite bounds that are valid by construction
    (module docstring): the unwrapped heading and the tightened model's determinants."""
    lo, hi = window.control_bounds()
    for a in m.U:
        theta0 = float(window.uavs[a].heading_rad)
        for k in m.T:
            var = m.theta[a, k]
            if var.lb is None or var.ub is None:
                var.setlb(theta0 + float(lo[a, :k, 1].sum()) if var.lb is None else var.lb)
                var.setub(theta0 + float(hi[a, :k, 1].sum()) if var.ub is None else var.ub)
    if hasattr(m, "D"):
        for j in m.J:
            for k in m.T1:
                if m.D[j, k].ub is None:
                    m.D[j, k].setub(float(m.Sp[j, k, 0, 0].ub) * float(m.Sp[j, k, 1, 1].ub))


def _maingo_model_class() -> type:
    import maingopy as mg
    import pyomo.environ as pyo

    class WindowModel(mg.MAiNGOmodel):  # type: ignore[misc,name-defined]
        """A Pyomo model as MAiNGO's model: its free variables, rows and active objective."""

        def __init__(self, model: Any) -> None:
            mg.MAiNGOmodel.__init__(self)
            self.pyomo_vars = [v for v in model.component_data_objects(pyo.Var, descend_into=True)
                               if not v.fixed]
            for v in self.pyomo_vars:
                if v.lb is None or v.ub is None:
                    raise ValueError(f"MAiNGO needs finite bounds: variable {v.name} has "
                                     f"({v.lb}, {v.ub})")
            self.translate = PyomoToMaingo({id(v): i for i, v in enumerate(self.pyomo_vars)})
            self.rows = list(model.component_data_objects(pyo.Constraint, active=True))
            objectives = list(model.component_data_objects(pyo.Objective, active=True))
            if len(objectives) != 1 or objectives[0].sense != pyo.minimize:
                raise ValueError("MAiNGO translation: one minimised objective expected")
            self.objective = objectives[0]

        def get_variables(self) -> list[Any]:
            out = []
            for v in self.pyomo_vars:
                vt = mg.VT_BINARY if v.is_binary() else (mg.VT_INTEGER if v.is_integer() else
                                                         mg.VT_CONTINUOUS)
                out.append(mg.OptimizationVariable(mg.Bounds(float(v.lb), float(v.ub)), vt, v.name))
            return out

        def get_initial_point(self) -> list[float]:
            return [min(max(float(v.value), float(v.lb)), float(v.ub)) if v.value is not None
                    else 0.5 * (float(v.lb) + float(v.ub)) for v in self.pyomo_vars]

        def evaluate(self, variables: Sequence[Any]) -> Any:
            res = mg.EvaluationContainer()
            res.objective = self.translate(self.objective.expr, variables)
            res.eq, res.ineq = _translated_rows(self.translate, self.rows, variables)
            return res

    return WindowModel


def _translated_rows(translate: PyomoToMaingo, rows: list[Any], variables: Sequence[Any]
                     ) -> tuple[list[Any], list[Any]]:
    """The rows as MAiNGO's ``g = 0`` and ``g <= 0`` lists (a ranged row gives two)."""
    import maingopy as mg
    from pyomo.core.expr.numvalue import value

    eq, ineq = [], []
    for row in rows:
        body = translate(row.body, variables)
        if row.equality:
            eq.append(body - mg.FFVar(float(value(row.upper))))
            continue
        if row.has_ub():
            ineq.append(body - mg.FFVar(float(value(row.upper))))
        if row.has_lb():
            ineq.append(mg.FFVar(float(value(row.lower))) - body)
    return eq, ineq


def maingo_model(m: Any) -> Any:
    """MAiNGO's model of the Pyomo model ``m`` (bounded; see :func:`bound_for_maingo`)."""
    return _maingo_model_class()(m)


# --------------------------------------------------------------------------------------------
# the driver


def _name(tight: bool, covariance: str) -> str:
    form = "tightened" if tight else "literal"
    return f"MAiNGO ({form} MINLP, {covariance} update)"


def solve_maingo(window: Window, time_limit_s: float = 60.0, settings: dict[str, Any] | None = None,
                 warm_start: NDArray[np.float64] | None = None, tight: bool = True,
                 node_limit: int | None = None, covariance: str = "explicit",
                 heartbeat: Callable[[float], None] | None = None) -> MethodResult:
    """Solve the window's MINLP (1)–(30) globally with MAiNGO.

    ``tight`` uses the tightened formulation (as SCIP's default), otherwise the literal one.
    ``warm_start`` (controls ``(U, H, 2)``) is completed to a full point and given to MAiNGO as
    its initial point (its local searches start there; MAiNGO takes no incumbent). ``settings``
    are MAiNGO options over :data:`DEFAULT_MAINGO_SETTINGS`; ``node_limit`` sets
    ``BAB_maxNodes``. ``time_limit_s`` covers building, translating and solving; the call runs in
    a child process killed after :func:`~minlp_track.exact.deadline.hard_limit_s`.
    """
    if not maingo_available():
        raise SolverMissingError("MAiNGO is not available: install it with "
                                 "`pip install 'minlp-track[maingo]'` (PyPI maingopy)")
    if settings is not None:
        check_maingo_settings(settings)
    if node_limit is not None and node_limit < 1:
        raise ValueError(f"node_limit: {node_limit!r}, must be at least 1")

    def killed(wall_s: float, hard_s: float) -> MethodResult:
        return MethodResult(_name(tight, covariance), TerminationCondition.TIME_LIMIT, SolutionStatus.NONE,
                            None, None, False, wall_s, None, maingo_version(),
                            f"killed after {hard_s:.1f} s: MAiNGO did not stop at the time limit of "
                            f"{time_limit_s:g} s")

    return run_bounded(_solve_maingo_here, time_limit_s, killed, window, time_limit_s, settings,
                       warm_start, tight, node_limit, covariance, heartbeat=heartbeat)


def _stop_reason(word: str, solve_s: float, max_time_s: float, iterations: int,
                 node_limit: int | None, gap_ok: bool) -> TerminationCondition:
    """MAiNGO's status says whether it proved optimality, not which limit stopped it: that is
    read off the time, the node count and the gap."""
    termination = termination_from(MAINGO_TERMINATION, word)
    if termination is not TerminationCondition.UNKNOWN or word not in ("FEASIBLE_POINT",
                                                                       "NO_FEASIBLE_POINT_FOUND"):
        return termination
    if gap_ok:
        return TerminationCondition.GAP_LIMIT
    if node_limit is not None and iterations >= node_limit:
        return TerminationCondition.NODE_LIMIT
    if solve_s >= 0.98 * max_time_s:
        return TerminationCondition.TIME_LIMIT
    return TerminationCondition.UNKNOWN


def _solve_maingo_here(window: Window, time_limit_s: float, settings: dict[str, Any] | None,
                       warm_start: NDArray[np.float64] | None, tight: bool,
                       node_limit: int | None, covariance: str) -> MethodResult:
    """:func:`solve_maingo` in this process (no hard limit)."""
    import maingopy as mg

    from .formulations.pyomo_literal import FormulationOptions, assign_solution, build_model

    t0 = time.perf_counter()
    opt = FormulationOptions(los=window.los_mode, tight=tight, covariance=covariance)  # type: ignore[arg-type]
    m = build_model(window, opt)
    bound_for_maingo(m, window)
    if warm_start is not None:
        assign_solution(m, window, np.asarray(warm_start, dtype=float), opt)
    model = maingo_model(m)
    solver = mg.MAiNGO(model)
    options = {**DEFAULT_MAINGO_SETTINGS, **(settings or {})}
    if node_limit is not None:
        options["BAB_maxNodes"] = int(node_limit)
    left = time_limit_s - (time.perf_counter() - t0)
    options["maxTime"] = max(1, int(left))  # MAiNGO's maxTime is whole seconds
    for key, val in options.items():
        if not solver.set_option(key, float(val)):
            raise ValueError(f"MAiNGO setting {key!r}: MAiNGO does not know it")
    status = solver.solve()
    wall = time.perf_counter() - t0
    word = status.name
    lbd = solver.get_final_LBD()
    bound = float(lbd) if math.isfinite(lbd) and abs(lbd) < 1e300 else None
    iterations = int(solver.get_iterations())
    has_point = word in ("GLOBALLY_OPTIMAL", "FEASIBLE_POINT")
    incumbent = float(solver.get_objective_value()) if has_point else None
    gap_ok = (incumbent is not None and bound is not None
              and incumbent - bound <= max(options["epsilonA"], options["epsilonR"] * abs(incumbent)))
    termination = _stop_reason(word, float(solver.get_wallclock_solution_time()), options["maxTime"],
                               iterations, node_limit, gap_ok)
    version = maingo_version()

    def row(solution: SolutionStatus, objective: float | None, bound: float | None, message: str,
            controls: NDArray[np.float64] | None = None) -> MethodResult:
        return MethodResult(_name(tight, covariance), termination, solution, objective, bound,
                            bound is not None, wall, iterations, version, f"MAiNGO status {word}; {message}",
                            controls, "maingopy")

    if termination is TerminationCondition.INFEASIBLE:
        return row(SolutionStatus.NONE, None, math.inf, "no plan satisfies (2)-(30)")
    if not has_point:
        return row(SolutionStatus.NONE, None, bound, "no solution found")
    point = solver.get_solution_point()
    values = dict(zip((id(v) for v in model.pyomo_vars), point, strict=True))

    def at(var: Any) -> float:
        return float(values[id(var)]) if id(var) in values else float(var.value)

    controls = np.array([[[at(m.S[a, k]), at(m.delta[a, k])] for k in m.K] for a in m.U])
    check = recheck(window, controls)
    message = f"MAiNGO incumbent {incumbent:.6g}; re-evaluated {check.objective:.6g}"
    if not check.feasible:
        message += f"; violates {check.broken}"
    return row(check.solution(termination is TerminationCondition.OPTIMAL), check.objective, bound,
               message, controls)
