r"""A cheap lower bound on a window's optimum that is provably valid.

Argument
--------
1. *Information per measurement is bounded.* The converted covariance is the measurement-
   conditioned second moment :math:`R = \mathrm E[(z_c - p)(z_c - p)^\top] \succeq \mathrm{Cov}(p)`
   with :math:`p = r(\cos\phi\cos\theta, \cos\phi\sin\theta)` of independent Gaussian
   :math:`r, \theta, \phi`. By the Hoeffding (ANOVA) decomposition,
   :math:`\mathrm{Cov}(p) \succeq \mathrm{Cov}(\mathrm E[p\mid r]) + \mathrm{Cov}(\mathrm E[p\mid\theta])`,
   which in the radial/tangential basis is :math:`\mathrm{diag}(\sigma_r^2L^2\cos^2\phi + \ldots,\;
   \rho^2\lambda_\phi^2(1-\lambda_\theta^4)/2)` with :math:`L = \lambda_\theta\lambda_\phi`. Hence
   :math:`\lambda_{\min}(R) \ge \ell(\rho) = \min(\sigma_r^2L^2\rho^2/(\rho^2+\Delta z^2),\;
   \rho^2\lambda_\phi^2(1-\lambda_\theta^4)/2)`, increasing in the ground range :math:`\rho`.
2. *Where a UAV can be.* After k steps a UAV is within :math:`k\,S_{\max}\Delta t` of its start,
   so its ground range to a predicted target position is at least
   :math:`\rho_{\min} = \max(0, \|t - p_0\| - k S_{\max}\Delta t)`, and
   :math:`R^{-1} \preceq I/\ell(\rho_{\min})`.
3. *Monotonicity.* The Kalman prediction :math:`\Sigma \mapsto \Phi\Sigma\Phi^\top + Q_d` and the
   update :math:`\Sigma \mapsto (\Sigma^{-1} + H^\top S H)^{-1}` are monotone in the Loewner order
   in :math:`\Sigma` and antitone in :math:`S`; :math:`\psi \le 1` for every UAV, target and step.
   So the covariances propagated with :math:`S_{jk} = \sum_u I/\ell_{ujk}` are below those of
   every plan, and so are their position blocks and determinants (the determinant is monotone on
   positive definite matrices), and :math:`\gamma \ge 0`.

4. *Where no UAV can see.* If every point a UAV can reach at step k lies in the *shadow* of one
   building as seen from a target's predicted position, :math:`\psi = 0` there for every plan
   (the shadow test and its argument: :mod:`minlp_track.exact.shadows`). Then that (UAV, step,
   target) contributes no information.

5. *Who cannot talk.* A neighbour's information counts only within the planning UAV's radius; if
   their reachable discs are farther apart than that, it contributes none.

Buildings and communication enter only through 4 and 5 (otherwise every UAV sees every target at
its best possible range), which is what makes the bound cheap.

The arithmetic of :math:`\ell` is one function shared with the compiled box bound of
:mod:`minlp_track.exact.branch_bound` (:func:`minlp_track.kernels.box.eigenvalue_floor`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..kernels.box import eigenvalue_floor
from ..problem.objective import objective_from_cov, propagate
from ..problem.window import Window
from ..world.entities import Radar
from .shadows import reachable_discs, sight_possible


def eigenvalue_constants(radar: Radar) -> tuple[float, float, float]:
    r"""The numbers of :math:`\ell` that depend on the radar alone: :math:`\sigma_r^2L^2`,
    :math:`\lambda_\phi^2` and :math:`1-\lambda_\theta^4` (see the module docstring)."""
    lt = math.exp(-(radar.azimuth_std_rad**2) / 2)
    lp = math.exp(-(radar.elevation_std_rad**2) / 2)
    return radar.range_std_m**2 * (lt * lp) ** 2, lp**2, 1.0 - lt**4


def min_eigenvalue_bound(radar: Radar, rho2: NDArray[np.float64] | float,
                         dz: NDArray[np.float64] | float) -> NDArray[np.float64]:
    r""":math:`\ell(\rho)`: a lower bound on the smallest eigenvalue of the ground covariance at
    squared ground range ``rho2`` and height difference ``dz`` (see the module docstring). The
    arithmetic is :func:`minlp_track.kernels.box.eigenvalue_floor`, which the compiled box bound
    calls too."""
    return eigenvalue_floor(np.asarray(rho2, dtype=float), dz, *eigenvalue_constants(radar))


def min_ground_range2(window: Window) -> NDArray[np.float64]:
    """``(U, H, J)``: squared ground range below which no UAV can come to a predicted target."""
    centres, radii = reachable_discs(window)
    tgt = np.swapaxes(window.predicted_xyz[:, 1:, :2], 0, 1)  # (H, J, 2)
    dist = np.linalg.norm(tgt[None] - centres[:, None, None, :], axis=-1)  # (U, H, J)
    return np.maximum(0.0, dist - radii[..., None]) ** 2


@dataclass(frozen=True)
class BoundResult:
    """The information bound's answer for one window (a value, no plan).

    ``bound`` is a lower bound on the window's optimum, ``certified`` whether it is proved (always,
    for :func:`information_bound`), ``note`` what it assumed. :func:`minlp_track.studies.gap.run_gap`
    reports it as a :class:`~minlp_track.exact.results.MethodResult` row.
    """

    name: str
    bound: float
    certified: bool
    wall_s: float
    note: str


def information_bound(window: Window) -> BoundResult:
    """The cheap valid lower bound of the module docstring."""
    t0 = time.perf_counter()
    cov, possible = lower_covariances(window)
    value = float(objective_from_cov(window, cov[None])[0][0])
    hidden = int((~possible).sum())
    return BoundResult("information bound", max(0.0, value), True, time.perf_counter() - t0,
                       f"every UAV sees every target from its nearest reachable range, except the "
                       f"{hidden} of {possible.size} (UAV, step, target) proved hidden by a building "
                       "or out of comms reach")


def lower_covariances(window: Window) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Covariances ``(H, J, 4, 4)`` below (Loewner) those of every plan, and ``sight_possible``
    ``(U, n_samples, J)`` at the window's measurement times.

    Under the continuous rule the points 2, 4 and 5 are applied at its measurement times, through
    the window's :meth:`~minlp_track.problem.window.Window.sampling_window` (its reachable discs hold the
    positions there), and point 3 holds for the Riccati flow: it is monotone in its start and
    antitone in the information rate (the comparison theorem for Riccati equations), so the bound
    information as the rate over each sub-interval gives covariances below every plan's.

    An unbounded information bound (a reachable point right above a target) is capped at 1e12,
    which changes the bound by less than 1e-12 relative (the posterior position block is ~0).
    """
    geometry = window.sampling_window()
    rho2 = min_ground_range2(geometry)
    possible = sight_possible(geometry)
    info = np.zeros((1, window.n_samples, window.n_targets, 2, 2))
    for a, u in enumerate(window.uavs):
        dz = float(0.0 - u.altitude_m)
        ell = min_eigenvalue_bound(u.radar, rho2[a], dz)  # (H, J)
        with np.errstate(divide="ignore"):
            inv = np.where(ell > 0, 1.0 / np.maximum(ell, 1e-300), np.inf)
        inv = np.where(possible[a], inv, 0.0)
        info[0, :, :, 0, 0] += inv
        info[0, :, :, 1, 1] += inv
    info = np.minimum(info, 1e12)
    return propagate(window, info)[0], possible
