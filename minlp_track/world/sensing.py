r"""Radar sensing: range, azimuth and elevation with Gaussian noise, and their Cartesian conversion.

Measurement model
-----------------
A UAV at :math:`p_u` measures a target at :math:`p_t` (relative position :math:`\Delta = p_t - p_u`)
as

.. math:: r = \|\Delta\| + w_r,\quad \theta = \operatorname{atan2}(\Delta_y, \Delta_x) + w_\theta,\quad
          \phi = \operatorname{asin}(\Delta_z / \|\Delta\|) + w_\phi,

with independent zero-mean Gaussian :math:`w_r, w_\theta, w_\phi` (standard deviations from the
scenario's ``radar``), and only when it has line of sight (and is within ``range_max_m``, if set).
The elevation is negative here: the UAVs fly at 100 m, the targets drive on the ground.

Conversion to Cartesian (the "standard transformation" the paper cites as [27])
-------------------------------------------------------------------------------
We use the *unbiased converted measurement* of Longbin, Xiaoquan, Yiyu, Kang and Bar-Shalom,
"Unbiased converted measurements for tracking", IEEE Trans. AES 34(3):1023–1027, 1998, in its
3-D form (Suchomski, "Explicit expressions for debiased statistics of 3D converted measurements",
IEEE Trans. AES 35(1):368–370, 1999). With :math:`\lambda_\theta = e^{-\sigma_\theta^2/2}` and
:math:`\lambda_\phi = e^{-\sigma_\phi^2/2}`,

.. math:: z_c = \frac{r}{\lambda_\theta\lambda_\phi}
          \begin{bmatrix}\cos\phi\cos\theta\\ \cos\phi\sin\theta\\ \lambda_\theta\sin\phi\end{bmatrix},

which satisfies :math:`\mathrm E[z_c \mid \Delta] = \Delta` exactly. Its covariance is the
measurement-conditioned one, :math:`R = \mathrm E[(z_c - \Delta)(z_c - \Delta)^\top \mid r, \theta,
\phi]` with the true polar values taken as Gaussian about the measured ones; every moment it needs
is closed-form (:math:`\mathrm E\cos\theta = \lambda_\theta\cos\theta_m`,
:math:`\mathrm E\cos^2\theta = \tfrac12(1 + \lambda_\theta^4\cos 2\theta_m)`, …). In 2-D
(:math:`\sigma_\phi = 0`, :math:`\phi = 0`) it reduces to Longbin et al.'s eq. (9)–(11) — a test.

The tracks live on the ground plane, so the filters use the :math:`(x, y)` block of
:math:`(z_c, R)` (the marginal, a conservative choice: conditioning on the known target altitude
would tighten it slightly).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..kernels.sensing import covariance_entries, covariance_from_parts
from .entities import Radar, Scenario
from .geometry import blocked, building_faces


@dataclass(frozen=True, eq=False)
class Polar:
    """Range (m), azimuth (rad) and elevation (rad), arrays of one shape."""

    range_m: NDArray[np.float64]
    azimuth_rad: NDArray[np.float64]
    elevation_rad: NDArray[np.float64]


def to_polar(delta_xyz: ArrayLike) -> Polar:
    """Exact polar coordinates of relative positions ``(..., 3)``."""
    d = np.asarray(delta_xyz, dtype=float)
    r = np.linalg.norm(d, axis=-1)
    az = np.arctan2(d[..., 1], d[..., 0])
    el = np.arcsin(np.clip(d[..., 2] / np.where(r > 0, r, 1.0), -1.0, 1.0))
    return Polar(r, az, el)


def measure(
    uav_xyz: ArrayLike, target_xyz: ArrayLike, radar: Radar, rng: np.random.Generator
) -> Polar:
    """Noisy radar measurements of targets from UAVs (broadcast ``(..., 3)``); no visibility check."""
    true = to_polar(np.asarray(target_xyz, dtype=float) - np.asarray(uav_xyz, dtype=float))
    shape = true.range_m.shape
    return Polar(
        true.range_m + rng.normal(0.0, radar.range_std_m, shape),
        true.azimuth_rad + rng.normal(0.0, radar.azimuth_std_rad, shape),
        true.elevation_rad + rng.normal(0.0, radar.elevation_std_rad, shape),
    )


def detectable(
    scenario: Scenario, uav_xyz: ArrayLike, target_xyz: ArrayLike, radar: Radar
) -> NDArray[np.bool_]:
    """Whether each UAV–target pair can be measured: exact (segment) line of sight and in range."""
    u = np.asarray(uav_xyz, dtype=float)
    t = np.asarray(target_xyz, dtype=float)
    ok = ~blocked(u, t, building_faces(scenario.buildings), "segment")
    if radar.range_max_m is not None:
        ok &= np.linalg.norm(t - u, axis=-1) <= radar.range_max_m
    return ok


def _trig_moments(mean: NDArray[np.float64], std: float) -> dict[str, NDArray[np.float64]]:
    """E[cos], E[sin], E[cos²], E[sin²], E[sin·cos] of an angle ~ N(mean, std²)."""
    lam = np.exp(-(std**2) / 2)
    lam4 = lam**4
    c, s = np.cos(mean), np.sin(mean)
    c2, s2 = np.cos(2 * mean), np.sin(2 * mean)
    return {"c": lam * c, "s": lam * s, "cc": 0.5 * (1 + lam4 * c2), "ss": 0.5 * (1 - lam4 * c2),
            "sc": 0.5 * lam4 * s2}


def convert_unbiased(
    z: Polar, radar: Radar, dims: int = 3
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unbiased converted measurement ``(..., 3)`` (relative to the UAV) and its covariance ``(..., 3, 3)``.

    With ``dims=2`` only the ground-plane part is computed: ``(..., 2)`` and ``(..., 2, 2)``, the
    same numbers as the leading blocks of the full result, in fewer operations (planning evaluates
    it for every candidate plan). See the module docstring for the formulas and references.
    """
    st, sp, sr = radar.azimuth_std_rad, radar.elevation_std_rad, radar.range_std_m
    lt, lp = np.exp(-(st**2) / 2), np.exp(-(sp**2) / 2)
    r, th, ph = z.range_m, z.azimuth_rad, z.elevation_rad
    mt, mp = _trig_moments(th, st), _trig_moments(ph, sp)
    rc = r * np.cos(ph) / (lt * lp)
    zc_rows = [rc * np.cos(th), rc * np.sin(th)]
    # conditional mean and second moment of the true relative position given the measurement
    mean_rows = [r * mp["c"] * mt["c"], r * mp["c"] * mt["s"]]
    r2 = r**2 + sr**2
    second = np.empty((*r.shape, dims, dims))
    second[..., 0, 0] = r2 * mp["cc"] * mt["cc"]
    second[..., 1, 1] = r2 * mp["cc"] * mt["ss"]
    second[..., 0, 1] = second[..., 1, 0] = r2 * mp["cc"] * mt["sc"]
    if dims == 3:
        zc_rows.append(r * np.sin(ph) / lp)
        mean_rows.append(r * mp["s"])
        second[..., 2, 2] = r2 * mp["ss"]
        second[..., 0, 2] = second[..., 2, 0] = r2 * mp["sc"] * mt["c"]
        second[..., 1, 2] = second[..., 2, 1] = r2 * mp["sc"] * mt["s"]
    elif dims != 2:
        raise ValueError(f"dims = {dims!r}: must be 2 or 3")
    zc = np.stack(zc_rows, axis=-1)
    mean = np.stack(mean_rows, axis=-1)
    cross = zc[..., :, None] * mean[..., None, :]
    cov = zc[..., :, None] * zc[..., None, :] - cross - np.swapaxes(cross, -1, -2) + second
    return zc, 0.5 * (cov + np.swapaxes(cov, -1, -2))


def ground_observation(
    uav_xyz: ArrayLike, z: Polar, radar: Radar
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Converted ground-plane position ``(..., 2)`` and its 2×2 covariance, in world coordinates."""
    zc, cov = convert_unbiased(z, radar, dims=2)
    u = np.asarray(uav_xyz, dtype=float)
    return u[..., :2] + zc, cov


def ground_covariance_entries(dx: Any, dy: Any, dz: Any, radar: Radar) -> tuple[Any, Any, Any]:
    r"""Entries :math:`(R_{xx}, R_{xy}, R_{yy})` of the ground-plane converted covariance at the
    noise-free geometry, as *rational* functions of the relative position
    :math:`(\Delta x, \Delta y, \Delta z)` (target minus UAV).

    The same numbers as :func:`convert_unbiased` at the exact polar values (a test), rewritten
    with :math:`\rho^2 = \Delta x^2 + \Delta y^2`, :math:`r^2 = \rho^2 + \Delta z^2`,
    :math:`\cos 2\theta = (\Delta x^2 - \Delta y^2)/\rho^2`, :math:`\sin 2\theta =
    2\Delta x\Delta y/\rho^2`, :math:`\cos 2\phi = (\rho^2 - \Delta z^2)/r^2`:

    .. math:: R = \Big(\frac{1}{L^2} - 2\Big)\begin{bmatrix}\Delta x^2 & \Delta x\Delta y\\
              \Delta x\Delta y & \Delta y^2\end{bmatrix} + (r^2 + \sigma_r^2)\,
              \mathrm E[\cos^2\phi]\begin{bmatrix}\mathrm E\cos^2\theta & \mathrm E\sin\theta
              \cos\theta\\ \cdot & \mathrm E\sin^2\theta\end{bmatrix},\qquad
              L = \lambda_\theta\lambda_\phi.

    Only + − × ÷ appear, so the same function builds the exact models' expressions (Pyomo,
    CasADi) from their variables: one source of truth for the measurement model. The azimuth is
    undefined exactly overhead; the squared ground range carries a floor
    :math:`\varepsilon` = ``RHO2_FLOOR_M2`` (1e-9 m²), so no model divides by 0.

    *What the floor changes.* In the radial/tangential frame the floored :math:`\cos 2\theta`
    terms are scaled by :math:`c = \rho^2/(\rho^2+\varepsilon)`, so the tangential variance
    :math:`\tfrac12 s\,(1 - \lambda_\theta^4 c)` grows by the relative amount
    :math:`\lambda_\theta^4\varepsilon / ((\rho^2+\varepsilon)(1-\lambda_\theta^4))` — large because
    :math:`1 - \lambda_\theta^4 \approx 2\sigma_\theta^2` is small: for
    :math:`\sigma_\theta` = 1.5° that is +73 % at 1 mm of ground range, +0.73 % at 1 cm,
    +7.3e-5 at 10 cm and +7.3e-7 at 1 m (a test pins these), while the radial variance changes by
    less than 1e-3 relative beyond 1 mm. Exactly overhead (:math:`\rho = 0`) the covariance is
    isotropic, :math:`\tfrac12 s\,I`, against a tangential variance
    :math:`1/(1-\lambda_\theta^4)` (≈ 730) times smaller just beside it: the objective of a plan
    that puts a UAV *exactly* above a predicted target position jumps. The floor only *adds*
    variance tangentially, and the certified bounds are computed for the floored model
    (:mod:`minlp_track.exact.branch_bound` keeps :math:`\varepsilon` exactly;
    the eigenvalue bound of :mod:`minlp_track.exact.information_bound` stays below the floored
    covariance's eigenvalues, overhead included — tested), so they are valid for what the
    evaluator computes.
    """
    return covariance_entries(dx, dy, dz, *radar_constants(radar))


def radar_constants(radar: Radar) -> tuple[float, float, float, float]:
    """The numbers of the converted covariance that depend on the radar alone:
    :math:`k = 1/L^2 - 2`, :math:`\\lambda_\\theta^4`, :math:`\\lambda_\\phi^4` and
    :math:`\\sigma_r^2` (see :func:`ground_covariance_entries`)."""
    lt = math.exp(-(radar.azimuth_std_rad**2) / 2)
    lp = math.exp(-(radar.elevation_std_rad**2) / 2)
    return 1.0 / (lt * lp) ** 2 - 2.0, lt**4, lp**4, radar.range_std_m**2


def ground_covariance_from_parts(
    dx: Any, dy: Any, dz: Any, rho2: Any, cos2theta: Any, sin2theta: Any, e_cos2_phi: Any,
    radar: Radar,
) -> tuple[Any, Any, Any]:
    """:func:`ground_covariance_entries` from its divided parts — :math:`\\rho^2`,
    :math:`\\cos 2\\theta`, :math:`\\sin 2\\theta` and :math:`\\mathrm E\\cos^2\\phi` — as a
    polynomial. Exact models lift the parts into bounded variables defined by bilinear equations
    (``cos2theta * rho2 == dx² - dy²``, …) instead of dividing."""
    k, l4, _, sr2 = radar_constants(radar)
    return covariance_from_parts(dx, dy, dz, rho2, cos2theta, sin2theta, e_cos2_phi, k, l4, sr2)


def expected_ground_covariance(
    uav_xyz: ArrayLike, target_xyz: ArrayLike, radar: Radar
) -> NDArray[np.float64]:
    """The 2×2 measurement covariance a detection *would* have, evaluated at the noise-free polar
    values (:func:`ground_covariance_entries`). This is what a planning window uses: no future
    measurement value is known, only how well it would be taken.
    """
    d = np.asarray(target_xyz, dtype=float) - np.asarray(uav_xyz, dtype=float)
    rxx, rxy, ryy = ground_covariance_entries(d[..., 0], d[..., 1], d[..., 2], radar)
    return np.stack([np.stack([rxx, rxy], -1), np.stack([rxy, ryy], -1)], -2)
