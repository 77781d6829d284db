r"""The compiled planner: the heuristic's penalised objective and its lock-step Nelder–Mead.

The search (:mod:`minlp_track.planning`, where the method is described) runs every start's simplex
in lock step; here the whole loop runs in one kernel call, each trial plan evaluated by the
evaluator's own per-plan kernels (:func:`minlp_track.kernels.window.objective_plan` and
:func:`~minlp_track.kernels.window.violations_plan`).

Variables: ``z (n,)`` unconstrained; the plan's free controls (flat indices ``free``) are
:math:`c = \ell + (u - \ell)(1 + \sin z)/2`, the pinned ones stay at ``lo``. Penalised value: the
objective of a feasible plan, :math:`\mathrm{cap}\,(1 + \sum_i w_i v_i)` of an infeasible one
(``weights`` per constraint, in the order of :data:`minlp_track.problem.objective.CONSTRAINTS`).

Each kernel has a discrete entry and a continuous one (``_continuous``), sharing one body compiled
per rule, as the evaluator's kernels do (:mod:`minlp_track.kernels.window`): the discrete entries
pass no continuous scratch, so their compilation never reaches the continuous rule's recursion.
The caller picks the entry by the window's rule (:mod:`minlp_track.planning.nelder_mead`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit
from .window import (
    N_CONSTRAINTS,
    ConstraintData,
    EvalData,
    SampleScratch,
    Scratch,
    objective_plan,
    sample_scratch,
    scratch,
    violations_plan,
)

FEASIBILITY_TOL = 1e-6  # minlp_track.problem.objective.FEASIBILITY_TOL (a test keeps them equal)


Problem = tuple  # (lo, span, free, flat, plan, ev, cons, weights, cap, viol, scratch): see _penalised


@inline
def _decode(z: NDArray[np.float64], lo: NDArray[np.float64], span: NDArray[np.float64],
            free: NDArray[np.int64], out: NDArray[np.float64]) -> None:
    """Controls ``out`` (flat, ``lo.shape``) of the point ``z``."""
    out[:] = lo
    for i in range(free.shape[0]):
        q = free[i]
        out[q] = lo[q] + span[i] * (1.0 + math.sin(z[i])) / 2.0


@inline
def _penalised(z: NDArray[np.float64], lo: NDArray[np.float64], span: NDArray[np.float64],
               free: NDArray[np.int64], flat: NDArray[np.float64], plan: NDArray[np.float64],
               ev: EvalData, cons: ConstraintData, weights: NDArray[np.float64], cap: float,
               viol: NDArray[np.float64], s: Scratch) -> float:
    """The penalised value of one point ``z`` (``flat``/``plan``: one plan's controls, flat and
    shaped, sharing memory; ``viol``, ``s``: scratch)."""
    _decode(z, lo, span, free, flat)
    obj = objective_plan(plan, ev, s.xy[0], s.th[0], s.psi[0], s.det[0], s.cov[0], s.info, s.p, s.tmp,
                         s.samples)
    violations_plan(plan, s.xy[0], s.th[0], cons, viol)
    ok = math.isfinite(obj)
    weighted = 0.0
    for i in range(N_CONSTRAINTS):
        ok = ok and viol[i] <= FEASIBILITY_TOL
        weighted += viol[i] * weights[i]
    return obj if ok else cap * (1.0 + weighted)


@inline
def _penalised_batch(z: NDArray[np.float64], lo: NDArray[np.float64], span: NDArray[np.float64],
                     free: NDArray[np.int64], n_u: int, n_h: int, ev: EvalData, cons: ConstraintData,
                     weights: NDArray[np.float64], cap: float,
                     samples: SampleScratch | None) -> NDArray[np.float64]:
    """The body of :func:`penalised_batch` and :func:`penalised_batch_continuous`."""
    s = scratch(1, n_u, n_h, ev.targets.shape[1], False, samples)
    flat = np.empty(lo.shape[0])
    plan = flat.reshape((n_u, n_h, 2))
    viol = np.empty(N_CONSTRAINTS)
    out = np.empty(z.shape[0])
    for i in range(z.shape[0]):
        out[i] = _penalised(z[i], lo, span, free, flat, plan, ev, cons, weights, cap, viol, s)
    return out


@jit
def penalised_batch(z: NDArray[np.float64], lo: NDArray[np.float64], span: NDArray[np.float64],
                    free: NDArray[np.int64], n_u: int, n_h: int, ev: EvalData, cons: ConstraintData,
                    weights: NDArray[np.float64], cap: float) -> NDArray[np.float64]:
    """Penalised values ``(N,)`` of the points ``z (N, n)`` under the discrete rule."""
    return _penalised_batch(z, lo, span, free, n_u, n_h, ev, cons, weights, cap, None)


@jit
def penalised_batch_continuous(z: NDArray[np.float64], lo: NDArray[np.float64], span: NDArray[np.float64],
                               free: NDArray[np.int64], n_u: int, n_h: int, ev: EvalData,
                               cons: ConstraintData, weights: NDArray[np.float64],
                               cap: float) -> NDArray[np.float64]:
    """:func:`penalised_batch` under the continuous rule."""
    return _penalised_batch(z, lo, span, free, n_u, n_h, ev, cons, weights, cap,
                            sample_scratch(n_u, n_h, ev.targets.shape[1], ev))


@inline
def _sort_simplex(x: NDArray[np.float64], f: NDArray[np.float64]) -> None:
    """Order one simplex's vertices by value (stable insertion sort, in place)."""
    for i in range(1, f.shape[0]):
        fi = f[i]
        xi = x[i].copy()
        j = i - 1
        while j >= 0 and f[j] > fi:
            f[j + 1] = f[j]
            x[j + 1] = x[j]
            j -= 1
        f[j + 1] = fi
        x[j + 1] = xi


@inline
def _converged(x: NDArray[np.float64], f: NDArray[np.float64], xatol: float, fatol: float) -> bool:
    """A sorted simplex smaller than ``xatol`` whose values differ by at most ``fatol`` relative."""
    size = 0.0
    spread = 0.0
    for v in range(1, f.shape[0]):
        spread = max(spread, abs(f[v] - f[0]))
        for i in range(x.shape[1]):
            size = max(size, abs(x[v, i] - x[0, i]))
    return size <= xatol and spread <= fatol * max(1.0, abs(f[0]))


@inline
def _toward(x: NDArray[np.float64], step: float, out: NDArray[np.float64]) -> None:
    """``out = c + step (c - worst)``, c the centroid of all vertices but the worst (the last)."""
    n1 = x.shape[0]
    for i in range(x.shape[1]):
        acc = 0.0
        for v in range(n1 - 1):
            acc += x[v, i]
        c = acc / (n1 - 1)
        out[i] = c + step * (c - x[n1 - 1, i])


@inline
def _scored(z: NDArray[np.float64], p: Problem, best_z: NDArray[np.float64],
            best_f: NDArray[np.float64]) -> float:
    """:func:`_penalised` of ``z``, kept as the best point if it is better than any before."""
    value = _penalised(z, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9], p[10])
    if value < best_f[0]:
        best_f[0] = value
        best_z[:] = z
    return value


@inline
def _second(x: NDArray[np.float64], f: NDArray[np.float64], xr: NDArray[np.float64], fr: float,
            trial: NDArray[np.float64], coef: tuple[float, float, float], may_evaluate: bool,
            p: Problem, best_z: NDArray[np.float64], best_f: NDArray[np.float64]) -> tuple[bool, int]:
    """After the reflection ``xr`` (value ``fr``) of a sorted simplex: expand, accept, or contract
    outside or inside (``coef`` = ρ, χ, γ), replacing the worst vertex. Returns (whether the
    simplex needs a shrink, evaluations spent). ``may_evaluate``: the budget allows the trial."""
    rho, chi, gam = coef
    n1 = f.shape[0]
    f0, fsw, fw = f[0], f[n1 - 2], f[n1 - 1]
    expand = fr < f0
    accept = f0 <= fr < fsw
    outside = fsw <= fr < fw
    inside = fr >= fw
    if accept:
        x[n1 - 1] = xr
        f[n1 - 1] = fr
        return False, 0
    _toward(x, rho * chi if expand else (rho * gam if outside else -gam), trial)
    ft = math.inf
    spent = 0
    if may_evaluate:
        ft = _scored(trial, p, best_z, best_f)
        spent = 1
    if expand:
        better = ft < fr
        x[n1 - 1] = trial if better else xr
        f[n1 - 1] = ft if better else fr
        return False, spent
    if (outside and ft <= fr) or (inside and ft < fw):
        x[n1 - 1] = trial
        f[n1 - 1] = ft
        return False, spent
    return True, spent


@inline
def _shrink(x: NDArray[np.float64], f: NDArray[np.float64], sig: float, p: Problem,
            best_z: NDArray[np.float64], best_f: NDArray[np.float64]) -> int:
    """Shrink a sorted simplex towards its best vertex and evaluate the moved vertices."""
    for v in range(1, f.shape[0]):
        for i in range(x.shape[1]):
            x[v, i] = x[0, i] + sig * (x[v, i] - x[0, i])
        f[v] = _scored(x[v], p, best_z, best_f)
    return f.shape[0] - 1


@inline
def _lockstep(x: NDArray[np.float64], f: NDArray[np.float64], budget: int, evaluations: int,
              xatol: float, fatol: float, lo: NDArray[np.float64], span: NDArray[np.float64],
              free: NDArray[np.int64], n_u: int, n_h: int, ev: EvalData, cons: ConstraintData,
              weights: NDArray[np.float64], cap: float, best_z: NDArray[np.float64],
              best_f: NDArray[np.float64], samples: SampleScratch | None) -> int:
    """The body of :func:`nelder_mead_lockstep` and :func:`nelder_mead_lockstep_continuous`."""
    n_s, n = x.shape[0], x.shape[2]
    coef = (1.0, 1.0 + 2.0 / n, 0.75 - 1.0 / (2 * n))
    sig = 1.0 - 1.0 / n
    flat = np.empty(lo.shape[0])
    p = (lo, span, free, flat, flat.reshape((n_u, n_h, 2)), ev, cons, weights, cap,
         np.empty(N_CONSTRAINTS), scratch(1, n_u, n_h, ev.targets.shape[1], False, samples))
    active = np.ones(n_s, dtype=np.bool_)
    shrink = np.zeros(n_s, dtype=np.bool_)
    xr = np.empty((n_s, n))
    fr = np.empty(n_s)
    trial = np.empty(n)
    reflected = np.zeros(n_s, dtype=np.bool_)
    while evaluations < budget:
        for q in range(n_s):
            _sort_simplex(x[q], f[q])
            active[q] = active[q] and not _converged(x[q], f[q], xatol, fatol)
        if not active.any():
            break
        for q in range(n_s):  # every evaluation within the budget: the last round may be partial
            reflected[q] = active[q] and evaluations < budget
            if reflected[q]:
                _toward(x[q], coef[0], xr[q])
                fr[q] = _scored(xr[q], p, best_z, best_f)
                evaluations += 1
        for q in range(n_s):
            shrink[q] = False
            if reflected[q]:
                shrink[q], spent = _second(x[q], f[q], xr[q], fr[q], trial, coef, evaluations < budget, p,
                                           best_z, best_f)
                evaluations += spent
        for q in range(n_s):
            if reflected[q] and shrink[q] and evaluations + n <= budget:
                evaluations += _shrink(x[q], f[q], sig, p, best_z, best_f)
    return evaluations


@jit
def nelder_mead_lockstep(x: NDArray[np.float64], f: NDArray[np.float64], budget: int, evaluations: int,
                         xatol: float, fatol: float, lo: NDArray[np.float64], span: NDArray[np.float64],
                         free: NDArray[np.int64], n_u: int, n_h: int, ev: EvalData, cons: ConstraintData,
                         weights: NDArray[np.float64], cap: float, best_z: NDArray[np.float64],
                         best_f: NDArray[np.float64]) -> int:
    """Nelder–Mead on every simplex ``x (S, n+1, n)`` (values ``f (S, n+1)``) at once, in place,
    until ``budget`` evaluations (``evaluations`` already spent) or every simplex has converged;
    the best point seen goes to ``best_z``/``best_f[0]``. Returns the evaluations spent in all.

    Each round, as in SciPy's method with the adaptive coefficients of Gao & Han (2012): order
    every simplex; retire those smaller than ``xatol`` whose values differ by at most ``fatol``
    relative; reflect the worst vertex of the others (the round's first batch of evaluations),
    then expand or contract (a second batch, if the budget is not spent), and shrink the simplices
    where neither helped (a third, likewise).
    """
    return _lockstep(x, f, budget, evaluations, xatol, fatol, lo, span, free, n_u, n_h, ev, cons, weights,
                     cap, best_z, best_f, None)


@jit
def nelder_mead_lockstep_continuous(x: NDArray[np.float64], f: NDArray[np.float64], budget: int,
                                    evaluations: int, xatol: float, fatol: float, lo: NDArray[np.float64],
                                    span: NDArray[np.float64], free: NDArray[np.int64], n_u: int, n_h: int,
                                    ev: EvalData, cons: ConstraintData, weights: NDArray[np.float64],
                                    cap: float, best_z: NDArray[np.float64],
                                    best_f: NDArray[np.float64]) -> int:
    """:func:`nelder_mead_lockstep` under the continuous rule."""
    return _lockstep(x, f, budget, evaluations, xatol, fatol, lo, span, free, n_u, n_h, ev, cons, weights,
                     cap, best_z, best_f, sample_scratch(n_u, n_h, ev.targets.shape[1], ev))
