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

The formulation MAiNGO gets
---------------------------
The tightened model with the explicit covariance update and measurement information
(``FormulationOptions(covariance="explicit")``), in reduced space (:func:`maingo_model`): every
continuous variable that a row ``v == expression`` defines is replaced by its expression, except
the variables something divides by (their boxes keep every denominator away from zero) and the
objective's (MAiNGO relaxes the objective apart from the rows; eliminating the determinants sent
its root bound from 0.0013 to −6e5 on the smallest window). The eliminated variables' bounds
stay as rows, loosened by :data:`BOUND_SLACK`. Measured on one-step windows
(``benchmarks/bench_certifiers.py``): 3.5–4.2× the nodes per second of the inverse update, the
same bounds; no formulation tried moves MAiNGO's bound past the tightened model's starting bound
where a target is visible (docs/results.md, "Three certifiers").

The dual bound
--------------
MAiNGO's final lower bound (``get_final_LBD``) is the least lower bound over the nodes it has not
fathomed: proved at every stop, limits included, as SCIP's. MAiNGO's feasibility tolerances
(``deltaEq``, ``deltaIneq``) relax the rows, which can only lower that bound. The plan it returns
is re-checked by the window's evaluator as every method's; a bound above a plan the evaluator
accepts is refuted by :func:`minlp_track.studies.gap.refute_contradicted` as for every certifier.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ...core.errors import SolverMissingError
from ...core.status import TerminationCondition, termination_from
from ..results import MethodResult, skipped
from .pyomo_run import Answer, global_row, solve_on_model

if TYPE_CHECKING:
    from ...problem.window import Window
    from ..formulations.pyomo_literal import FormulationOptions


#: MAiNGO's return codes (``maingopy.RETCODE`` names) → termination. ``FEASIBLE_POINT`` and
#: ``NO_FEASIBLE_POINT_FOUND`` say only that optimality was not proved; which limit stopped it is
#: read off the run (:func:`minlp_track.exact.solvers.maingo.solve_maingo`), so they are not in the table.
MAINGO_TERMINATION: Mapping[str, TerminationCondition] = {
    "GLOBALLY_OPTIMAL": TerminationCondition.OPTIMAL,
    "INFEASIBLE": TerminationCondition.INFEASIBLE,
}

#: The settings MAiNGO runs with unless told otherwise: tolerances of the same order as SCIP's
#: packaged ``scip.set`` (absolute and relative optimality gap, feasibility of rows), the log off,
#: and three of MAiNGO's defaults changed so that it honours its time limit on the library's
#: windows (measured on the H = 1 and H = 2 instances, 516 and 1,032 variables after the
#: reduction; MAiNGO checks its limit only between these steps): the root's optimisation-based
#: bound tightening (``PRE_obbtMaxRounds``) took 68 s before the first node at H = 1, the root's
#: multistart local searches (``PRE_maxLocalSearches``, Ipopt) more than 40 s at H = 2, and the
#: local NLP solve at every node (``UBP_solverBab``, SLSQP) 13–60 s per node; with the three off,
#: 16 nodes/s at H = 1 and the same bounds. The upper bound then comes from the start point (the
#: heuristic's plan) and from evaluating each node's point; so the two local searches are off only
#: when a start point is given (:data:`WARM_START_SETTINGS`): without one, MAiNGO needs them to
#: find any plan.
DEFAULT_MAINGO_SETTINGS: dict[str, float | int] = {
    "epsilonA": 1e-9, "epsilonR": 1e-4, "deltaEq": 1e-6, "deltaIneq": 1e-6, "PRE_obbtMaxRounds": 0,
    "loggingDestination": 0, "writeCsv": 0, "writeJson": 0, "writeResultFile": 0,
}
#: Added to :data:`DEFAULT_MAINGO_SETTINGS` when a start point is given.
WARM_START_SETTINGS: dict[str, float | int] = {"PRE_maxLocalSearches": 0, "UBP_solverBab": 0}

#: Settings a caller may not override: this driver sets them from its own arguments.
_OWN_SETTINGS = frozenset({"maxTime", "maxwTime", "loggingDestination"})


def maingo_available() -> bool:
    """Whether ``maingopy`` can be imported."""
    try:
        import maingopy  # noqa: F401
    except ImportError:
        return False
    return True


def require_maingo() -> None:
    """Raise :class:`~minlp_track.core.errors.SolverMissingError` (with how to install it) unless
    MAiNGO can be imported."""
    if not maingo_available():
        raise SolverMissingError("MAiNGO is not available: install it with "
                                 "`pip install 'minlp-track[maingo]'` (PyPI maingopy)")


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

    def __init__(self, index: dict[int, int], definitions: dict[int, Any] | None = None) -> None:
        self.index = index  # id(pyomo var) → position in MAiNGO's variable list
        self.definitions = definitions or {}  # id(eliminated var) → the expression it equals
        self._functions = _unary_functions()
        self._named: dict[int, Any] = {}  # id(named expression or eliminated var) → its translation
        self._variables: Sequence[Any] | None = None
        self._open: set[int] = set()  # eliminated variables being translated (a cycle guard)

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
            key = id(node)
            if key in self.definitions:  # reduced space: the expression the variable is defined by
                if key not in self._named:
                    if key in self._open:
                        raise ValueError(f"MAiNGO translation: {node.name} is defined through itself")
                    self._open.add(key)
                    self._named[key] = self._walk(self.definitions[key], variables)
                    self._open.discard(key)
                return self._named[key]
            return variables[self.index[key]]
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


def explicit_definitions(rows: Sequence[Any], keep: set[int] | None = None,
                         keep_denominators: bool = True) -> tuple[dict[int, Any], dict[int, Any], set[int]]:
    r"""The rows of the form ``v == expression`` that define a continuous variable explicitly (the
    reduced space of :func:`maingo_model`): ``(definitions, variables, used)`` — id(v) → the
    expression, id(v) → v, and the ids of the rows used.

    First pass: a row ``v == e`` with ``v`` a free continuous variable not yet defined, ``e`` not
    a plain variable and free of ``v``. Second pass: ``v == w`` between two variables (symmetry)
    defines the one not yet defined by the other. A variable some expression divides by is kept:
    its box (bounded away from zero) is what lets a relaxation divide by it; so are the ids in
    ``keep`` (the objective's variables: their boxes bound the objective's relaxation)."""
    from pyomo.core.expr import EqualityExpression
    from pyomo.core.expr.visitor import identify_variables

    definitions: dict[int, Any] = {}
    variables: dict[int, Any] = {}
    used: set[int] = set()
    keep = (_denominator_variables(rows) if keep_denominators else set()) | (keep or set())

    def sides(row: Any) -> tuple[Any, Any] | None:
        if not row.equality or not isinstance(row.expr, EqualityExpression):
            return None
        lhs, rhs = row.expr.args
        return lhs, rhs

    def definable(v: Any) -> bool:
        return (not isinstance(v, int | float) and v.is_variable_type() and not v.fixed
                and v.is_continuous() and id(v) not in definitions and id(v) not in keep)

    for row in rows:
        pair = sides(row)
        if pair is None:
            continue
        lhs, rhs = pair
        rhs_is_var = not isinstance(rhs, int | float) and rhs.is_variable_type()
        if definable(lhs) and not rhs_is_var and all(w is not lhs for w in identify_variables(rhs)):
            definitions[id(lhs)], variables[id(lhs)] = rhs, lhs
            used.add(id(row))
    for row in rows:
        pair = sides(row)
        if pair is None or id(row) in used:
            continue
        lhs, rhs = pair
        if isinstance(rhs, int | float) or not rhs.is_variable_type():
            continue
        for a, b in ((lhs, rhs), (rhs, lhs)):
            if definable(a) and a is not b:
                definitions[id(a)], variables[id(a)] = b, a
                used.add(id(row))
                break
    return definitions, variables, used


def _denominator_variables(rows: Sequence[Any]) -> set[int]:
    """The ids of the variables that are, alone, the denominator of a division in ``rows``
    (named expressions followed once)."""
    from pyomo.core.expr import DivisionExpression
    from pyomo.core.expr.numvalue import native_types

    out: set[int] = set()
    seen: set[int] = set()
    stack = [r.body for r in rows]
    while stack:
        node = stack.pop()
        if type(node) in native_types or not node.is_expression_type():
            continue
        if node.is_named_expression_type():
            if id(node) in seen:
                continue
            seen.add(id(node))
        if isinstance(node, DivisionExpression):
            den = node.args[1]
            if type(den) not in native_types and den.is_variable_type():
                out.add(id(den))
        stack.extend(node.args)
    return out


def settle_definitions(m: Any) -> None:
    """Recompute every explicitly defined variable of ``m`` from its definition, in dependency
    order, from the variables that are not so defined (the controls, the binaries, …).

    A start point assigned from the evaluator satisfies the model's rows only to the model's own
    approximations (the Taylor ``sinc``: positions within about 1e-7 m), which a reduced-space
    model accumulates into residuals above MAiNGO's feasibility tolerance; settled, the start is
    the model's own point for those controls."""
    import pyomo.environ as pyo
    from pyomo.core.expr.visitor import identify_variables

    rows = list(m.component_data_objects(pyo.Constraint, active=True))
    definitions, variables, _ = explicit_definitions(rows, keep_denominators=False)
    done: set[int] = set()

    def settle(key: int) -> None:
        if key in done:
            return
        done.add(key)
        for w in identify_variables(definitions[key]):
            if id(w) in definitions:
                settle(id(w))
        variables[key].set_value(float(pyo.value(definitions[key])), skip_validation=True)

    for key in definitions:
        settle(key)


#: Slack on the bounds of an eliminated variable, relative to the bound: they are implied by the
#: model (valid by construction), so a looser version is valid too, and rounding of the expression
#: that replaced the variable can never cut off a feasible plan.
BOUND_SLACK = 1e-7


def _maingo_model_class() -> type:
    import maingopy as mg
    import pyomo.environ as pyo
    from pyomo.core.expr.visitor import identify_variables

    class WindowModel(mg.MAiNGOmodel):  # type: ignore[misc,name-defined]
        """A Pyomo model as MAiNGO's model: its free variables, rows and active objective."""

        def __init__(self, model: Any, reduced: bool = False) -> None:
            mg.MAiNGOmodel.__init__(self)
            rows = list(model.component_data_objects(pyo.Constraint, active=True))
            objectives = list(model.component_data_objects(pyo.Objective, active=True))
            in_objective = {id(v) for o in objectives for v in identify_variables(o.expr)}
            definitions, eliminated, used = (explicit_definitions(rows, in_objective) if reduced
                                             else ({}, {}, set()))
            self.eliminated = list(eliminated.values())
            self.pyomo_vars = [v for v in model.component_data_objects(pyo.Var, descend_into=True)
                               if not v.fixed and id(v) not in eliminated]
            for v in self.pyomo_vars:
                if v.lb is None or v.ub is None:
                    raise ValueError(f"MAiNGO needs finite bounds: variable {v.name} has "
                                     f"({v.lb}, {v.ub})")
            self.translate = PyomoToMaingo({id(v): i for i, v in enumerate(self.pyomo_vars)}, definitions)
            self.rows = [r for r in rows if id(r) not in used]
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
            eq, ineq = _translated_rows(self.translate, self.rows, variables)
            res.eq = eq
            res.ineq = ineq + _eliminated_bounds(self.translate, self.eliminated, variables)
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


def _eliminated_bounds(translate: PyomoToMaingo, eliminated: list[Any], variables: Sequence[Any]
                       ) -> list[Any]:
    """The bounds of the eliminated variables as rows on the expressions that replaced them,
    loosened by :data:`BOUND_SLACK` (they are implied; they help MAiNGO's bound propagation)."""
    import maingopy as mg

    out = []
    for v in eliminated:
        expr = translate(v, variables)
        if v.ub is not None and math.isfinite(v.ub):
            out.append(expr - mg.FFVar(float(v.ub) + BOUND_SLACK * (1.0 + abs(float(v.ub)))))
        if v.lb is not None and math.isfinite(v.lb):
            out.append(mg.FFVar(float(v.lb) - BOUND_SLACK * (1.0 + abs(float(v.lb)))) - expr)
    return out


def maingo_model(m: Any, reduced: bool = False) -> Any:
    """MAiNGO's model of the Pyomo model ``m`` (bounded; see :func:`bound_for_maingo`). With
    ``reduced``, every continuous variable a row defines explicitly (:func:`explicit_definitions`)
    is replaced by its defining expression: MAiNGO then branches on the controls, the binaries and
    the variables the model defines only implicitly — the reduced-space formulation its
    McCormick relaxations are made for."""
    return _maingo_model_class()(m, reduced)


# --------------------------------------------------------------------------------------------
# the driver


def _name(tight: bool, covariance: str, reduced: bool = True) -> str:
    form = "tightened" if tight else "literal"
    return f"MAiNGO ({form} MINLP, {covariance} update{', reduced space' if reduced else ''})"


def maingo_skip_reason(window: Window) -> str | None:
    """Why MAiNGO cannot take ``window`` (None: it can). MAiNGO needs a finite box for every
    variable, and under the Kalman-Bucy rule the collocation's states and derivatives (``Sig``,
    ``dSig``) have none that is valid by construction; the exact formulations' own limits
    (:func:`~minlp_track.exact.formulations.pyomo_literal.unsupported_reason`) come first."""
    from ..formulations.pyomo_literal import unsupported_reason

    reason = unsupported_reason(window)
    if reason is None and window.continuous:
        reason = ("MAiNGO needs a finite box for every variable, and the Kalman-Bucy rule's collocation "
                  "variables (Sig, dSig) have none valid by construction: MAiNGO takes windows of the "
                  "discrete rule only")
    return reason


def solve_maingo(window: Window, time_limit_s: float = 60.0, settings: dict[str, Any] | None = None,
                 warm_start: NDArray[np.float64] | None = None, tight: bool = True,
                 node_limit: int | None = None, covariance: str = "explicit", reduced: bool = True,
                 heartbeat: Callable[[float], None] | None = None) -> MethodResult:
    """Solve the window's MINLP (1)–(30) globally with MAiNGO.

    ``tight`` uses the tightened formulation (as SCIP's default), otherwise the literal one.
    ``warm_start`` (controls ``(U, H, 2)``) is completed to a full point (settled through the
    definitions in reduced space) and given to MAiNGO as its initial point, which it checks and
    keeps as its first incumbent when feasible; with a start point MAiNGO's own local searches are
    off (:data:`WARM_START_SETTINGS`). ``reduced`` and ``covariance`` choose the formulation
    (module docstring; the default is the one MAiNGO handles best of those measured). ``settings``
    are MAiNGO options over :data:`DEFAULT_MAINGO_SETTINGS`; ``node_limit`` sets
    ``BAB_maxIterations`` (nodes processed; MAiNGO's ``BAB_maxNodes`` limits the nodes held in
    memory). ``time_limit_s`` covers building, translating and solving; the call runs in
    a child process killed after :func:`~minlp_track.exact.solvers.deadline.hard_limit_s`. A window
    MAiNGO cannot take (:func:`maingo_skip_reason`) returns a ``skipped`` row with the reason.
    """
    require_maingo()
    if settings is not None:
        check_maingo_settings(settings)
    if node_limit is not None and node_limit < 1:
        raise ValueError(f"node_limit: {node_limit!r}, must be at least 1")
    reason = maingo_skip_reason(window)
    if reason is not None:
        return skipped(_name(tight, covariance, reduced), reason, maingo_version())

    return global_row(_MaingoBackend(settings, tight, node_limit, covariance, reduced), window, time_limit_s,
                      warm_start, heartbeat, here=_solve_maingo_here, who="MAiNGO", solver=maingo_version())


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


def _solve_maingo_here(backend: _MaingoBackend, window: Window, time_limit_s: float,
                       warm_start: NDArray[np.float64] | None) -> MethodResult:
    """:func:`solve_maingo` in this process (no hard limit)."""
    return solve_on_model(backend, window, time_limit_s, warm_start)


@dataclass(frozen=True)
class _MaingoBackend:
    """MAiNGO as a :class:`~minlp_track.exact.solvers.pyomo_run.PyomoBackend`: the model with finite
    boxes (:func:`bound_for_maingo`), settled in reduced space, translated by :class:`PyomoToMaingo`."""

    settings: dict[str, Any] | None
    tight: bool = True
    node_limit: int | None = None
    covariance: str = "explicit"
    reduced: bool = True
    short: str = "MAiNGO"

    @property
    def name(self) -> str:
        return _name(self.tight, self.covariance, self.reduced)

    def options(self, window: Window) -> FormulationOptions:
        from ..formulations.pyomo_literal import FormulationOptions

        return FormulationOptions(los=window.los_mode, tight=self.tight,
                                  covariance=self.covariance)  # type: ignore[arg-type]

    def prepare(self, model: Any, window: Window, warm: bool) -> None:
        bound_for_maingo(model, window)
        if warm and self.reduced:
            settle_definitions(model)

    def solve(self, model: Any, window: Window, warm: bool, started: float, time_limit_s: float) -> Answer:
        import maingopy as mg

        translated = maingo_model(model, self.reduced)
        solver = mg.MAiNGO(translated)
        options = {**DEFAULT_MAINGO_SETTINGS, **(WARM_START_SETTINGS if warm else {}),
                   **(self.settings or {})}
        if self.node_limit is not None:
            options["BAB_maxIterations"] = int(self.node_limit)
        left = time_limit_s - (time.perf_counter() - started)
        options["maxTime"] = options["maxwTime"] = max(1, int(left))  # CPU and wall seconds, whole
        for key, val in options.items():
            if not solver.set_option(key, float(val)):
                raise ValueError(f"MAiNGO setting {key!r}: MAiNGO does not know it")
        status = solver.solve()
        word = status.name
        lbd = solver.get_final_LBD()
        bound = float(lbd) if math.isfinite(lbd) and abs(lbd) < 1e300 else None
        iterations = int(solver.get_iterations())
        has_point = word in ("GLOBALLY_OPTIMAL", "FEASIBLE_POINT")
        incumbent = float(solver.get_objective_value()) if has_point else None
        gap_ok = (incumbent is not None and bound is not None
                  and incumbent - bound <= max(options["epsilonA"], options["epsilonR"] * abs(incumbent)))
        # the node limit, from node_limit or from the settings
        limit = int(options["BAB_maxIterations"]) if "BAB_maxIterations" in options else None
        termination = _stop_reason(word, max(float(solver.get_wallclock_solution_time()),
                                             float(solver.get_cpu_solution_time())), options["maxTime"],
                                   iterations, limit, gap_ok)
        value_of = None
        if incumbent is not None:  # MAiNGO holds a point: its values, the eliminated variables' settled ones
            point = solver.get_solution_point()
            values = dict(zip((id(v) for v in translated.pyomo_vars), point, strict=True))

            def value_of(var: Any) -> float:
                return float(values[id(var)]) if id(var) in values else float(var.value)

        return Answer(termination=termination, status_note=f"MAiNGO status {word}", incumbent=incumbent,
                      bound=bound, certified=bound is not None, nodes=iterations, solver=maingo_version(),
                      interface="maingopy", value_of=value_of)
