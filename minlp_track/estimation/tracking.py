r"""Target tracking: constant-velocity Kalman filters, the Kalman–Bucy equations (12)–(14), track life.

Target model
------------
State :math:`X = (x, y, \dot x, \dot y)`, continuous white-noise acceleration with spectral density
:math:`q` (m²/s³):

.. math:: \dot X = F X + G w,\quad F = \begin{bmatrix}0 & I\\ 0 & 0\end{bmatrix},\quad
          \bar Q = q\begin{bmatrix}0 & 0\\ 0 & I\end{bmatrix},\quad H = [I\ \ 0].

Discrete equivalent over :math:`\Delta t` (Bar-Shalom, Li & Kirubarajan, *Estimation with
Applications to Tracking and Navigation*, 2001, §6.2.2):

.. math:: \Phi = \begin{bmatrix}I & \Delta t I\\ 0 & I\end{bmatrix},\quad
          Q_d = q\begin{bmatrix}\Delta t^3/3\, I & \Delta t^2/2\, I\\ \Delta t^2/2\, I & \Delta t\, I
          \end{bmatrix}.

Kalman–Bucy (12)–(14)
---------------------
.. math:: \dot\Sigma = F\Sigma + \Sigma F^\top + \bar Q - \Sigma H^\top \bar R^{-1} H \Sigma,
          \qquad K = \Sigma H^\top \bar R^{-1},

where :math:`\bar R` is the measurement noise *spectral density*. A radar that takes one measurement
of covariance :math:`R` every :math:`\Delta t` corresponds to :math:`\bar R = R\,\Delta t`; the discrete
filter with measurements every :math:`\delta` and covariance :math:`\bar R/\delta` converges to the
Kalman–Bucy solution as :math:`\delta \to 0` (tested). The Riccati equation is solved exactly through
its Hamiltonian: with :math:`\Sigma = X Y^{-1}`,
:math:`\tfrac{d}{dt}[X; Y] = [[F, \bar Q], [H^\top\bar R^{-1}H, -F^\top]]\,[X; Y]`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

H_POS = np.hstack([np.eye(2), np.zeros((2, 2))])  # position measurement matrix
F_CONT = np.block([[np.zeros((2, 2)), np.eye(2)], [np.zeros((2, 2)), np.zeros((2, 2))]])


def cv_discrete(dt_s: float, q: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Transition :math:`\\Phi` and process noise :math:`Q_d` of the CV model over ``dt_s``."""
    i2 = np.eye(2)
    phi = np.block([[i2, dt_s * i2], [np.zeros((2, 2)), i2]])
    qd = q * np.block([[dt_s**3 / 3 * i2, dt_s**2 / 2 * i2], [dt_s**2 / 2 * i2, dt_s * i2]])
    return phi, qd


def cv_continuous_noise(q: float) -> NDArray[np.float64]:
    """:math:`\\bar Q` of (13) for the CV model."""
    return q * np.diag([0.0, 0.0, 1.0, 1.0])


def symmetrize(a: NDArray[np.float64]) -> NDArray[np.float64]:
    return 0.5 * (a + np.swapaxes(a, -1, -2))


def kf_predict(
    mean: ArrayLike, cov: ArrayLike, phi: NDArray[np.float64], qd: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Kalman prediction (broadcasts over leading axes)."""
    m = np.asarray(mean, dtype=float)
    p = np.asarray(cov, dtype=float)
    return m @ phi.T, symmetrize(phi @ p @ phi.T + qd)


def kf_update(
    mean: ArrayLike, cov: ArrayLike, z: ArrayLike, r: ArrayLike, h: NDArray[np.float64] = H_POS
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Kalman update in Joseph form (stays symmetric positive definite); broadcasts."""
    m = np.asarray(mean, dtype=float)
    p = np.asarray(cov, dtype=float)
    innov = np.asarray(z, dtype=float) - m @ h.T
    s = h @ p @ h.T + np.asarray(r, dtype=float)
    gain = np.linalg.solve(s, h @ p).swapaxes(-1, -2)  # P Hᵀ S⁻¹ (S symmetric)
    m_new = m + (gain @ innov[..., None])[..., 0]
    ikh = np.eye(m.shape[-1]) - gain @ h
    p_new = ikh @ p @ ikh.swapaxes(-1, -2) + gain @ np.asarray(r, dtype=float) @ gain.swapaxes(-1, -2)
    return m_new, symmetrize(p_new)


def kalman_bucy_rhs(cov: Any, q_bar: Any, s_info: Any, f: Any = F_CONT) -> Any:
    """Right-hand side of (13) with (14) substituted: :math:`F\\Sigma + \\Sigma F^\\top + \\bar Q -
    \\Sigma S \\Sigma`, where :math:`S = H^\\top \\bar R^{-1} H` (zero without line of sight).
    Matrix arithmetic only: numpy arrays, or CasADi matrices (the native model's integrator)."""
    return f @ cov + cov @ f.T + q_bar - cov @ s_info @ cov


def measurement_information(r_bar: ArrayLike, h: NDArray[np.float64] = H_POS) -> NDArray[np.float64]:
    """:math:`S = H^\\top \\bar R^{-1} H` for a measurement noise spectral density ``r_bar``."""
    return h.T @ np.linalg.solve(np.asarray(r_bar, dtype=float), h)


def kalman_bucy_covariance(
    cov0: ArrayLike, duration_s: float, q_bar: NDArray[np.float64], s_info: NDArray[np.float64],
    f: NDArray[np.float64] = F_CONT, substeps: int = 1,
) -> NDArray[np.float64]:
    """Exact solution of the Riccati equation (13)–(14) after ``duration_s``, with constant
    :math:`F, \\bar Q, S` (Hamiltonian method; ``substeps`` splits long intervals for conditioning)."""
    n = f.shape[0]
    ham = np.block([[f, q_bar], [s_info, -f.T]])
    z = scipy.linalg.expm(ham * (duration_s / substeps))
    p = np.asarray(cov0, dtype=float)
    for _ in range(substeps):
        x = z[:n, :n] @ p + z[:n, n:]
        y = z[n:, :n] @ p + z[n:, n:]
        p = symmetrize(np.linalg.solve(y.T, x.T).T)
    return p


# ----------------------------------------------------------------------------------------------
# Tracks and their life cycle
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Track:
    """One UAV's estimate of one target.

    ``last_info_step`` is the step of the newest measurement the estimate contains (its own or a
    neighbour's, through fusion): it decides when the track is dropped.
    """

    target: int
    mean: NDArray[np.float64]
    cov: NDArray[np.float64]
    last_info_step: int

    def age(self, step: int) -> int:
        return step - self.last_info_step


def init_track(target: int, z_xy: ArrayLike, r_xy: ArrayLike, step: int,
               velocity_std_mps: float) -> Track:
    """A new track from one ground-plane position measurement: velocity unknown (zero mean)."""
    mean = np.concatenate([np.asarray(z_xy, dtype=float), np.zeros(2)])
    cov = np.zeros((4, 4))
    cov[:2, :2] = np.asarray(r_xy, dtype=float)
    cov[2:, 2:] = velocity_std_mps**2 * np.eye(2)
    return Track(target, mean, cov, step)


def predict_track(track: Track, phi: NDArray[np.float64], qd: NDArray[np.float64]) -> Track:
    m, p = kf_predict(track.mean, track.cov, phi, qd)
    return replace(track, mean=m, cov=p)


def update_track(track: Track, z_xy: ArrayLike, r_xy: ArrayLike, step: int) -> Track:
    m, p = kf_update(track.mean, track.cov, z_xy, r_xy)
    return replace(track, mean=m, cov=p, last_info_step=step)


def is_alive(track: Track, step: int, drop_after_steps: int) -> bool:
    """A track is extrapolated for ``drop_after_steps`` steps without information, then dropped."""
    return track.age(step) <= drop_after_steps


def covariance_determinant(cov: ArrayLike, which: str = "position") -> NDArray[np.float64]:
    """``|Σ|`` of (1): of the 2×2 position block (``"position"``) or of the full state (``"full"``)."""
    c = np.asarray(cov, dtype=float)
    if which == "position":  # closed form: the evaluator calls this for every candidate plan
        return c[..., 0, 0] * c[..., 1, 1] - c[..., 0, 1] * c[..., 1, 0]
    if which == "full":
        return np.linalg.det(c)
    raise ValueError(f"which = {which!r}: must be 'position' or 'full'")


def nees(error: ArrayLike, cov: ArrayLike) -> NDArray[np.float64]:
    """Normalised estimation error squared :math:`e^\\top \\Sigma^{-1} e` (broadcasts)."""
    e = np.asarray(error, dtype=float)
    return np.einsum("...i,...i->...", e, np.linalg.solve(np.asarray(cov, dtype=float), e[..., None])[..., 0])
