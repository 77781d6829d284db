"""The ground-range floor of the converted covariance: its effect is what the docstring says, and
the certified eigenvalue bound stays below the floored covariance, overhead included."""

from __future__ import annotations

import math

import numpy as np
import pytest

from minlp_track.core.constants import RHO2_FLOOR_M2
from minlp_track.exact.information_bound import min_eigenvalue_bound
from minlp_track.world.entities import Radar
from minlp_track.world.sensing import ground_covariance_entries, ground_covariance_from_parts

RADAR = Radar(range_std_m=10.0, azimuth_std_deg=1.5, elevation_std_deg=1.5)


def _eigen(radar: Radar, rho: float, dz: float, floor: float, ang: float = 0.3) -> np.ndarray:
    """Eigenvalues (ascending: tangential, radial near overhead) of the covariance with ``floor``."""
    dx, dy = rho * math.cos(ang), rho * math.sin(ang)
    lp4 = math.exp(-(radar.elevation_std_rad**2) / 2) ** 4
    rho2 = dx * dx + dy * dy + floor
    e = 0.5 * (1 + lp4 * (rho2 - dz * dz) / (rho2 + dz * dz))
    rxx, rxy, ryy = ground_covariance_from_parts(dx, dy, dz, rho2, (dx * dx - dy * dy) / rho2,
                                                 2 * dx * dy / rho2, e, radar)
    return np.linalg.eigvalsh(np.array([[rxx, rxy], [rxy, ryy]]))


@pytest.mark.parametrize(("rho", "expected"), [(1e-3, 0.73), (1e-2, 7.3e-3), (1e-1, 7.3e-5), (1.0, 7.3e-7)])
def test_the_tangential_variance_grows_by_the_stated_amount(rho, expected):
    lt4 = math.exp(-(RADAR.azimuth_std_rad**2) / 2) ** 4
    formula = lt4 * RHO2_FLOOR_M2 / ((rho * rho + RHO2_FLOOR_M2) * (1 - lt4))
    floored, exact = _eigen(RADAR, rho, -100.0, RHO2_FLOOR_M2), _eigen(RADAR, rho, -100.0, 0.0)
    change = floored[0] / exact[0] - 1
    assert change == pytest.approx(formula, rel=1e-3)
    assert change == pytest.approx(expected, rel=0.01)
    assert abs(floored[1] / exact[1] - 1) < 1e-3


def test_the_model_function_uses_that_floor():
    rxx, rxy, ryy = ground_covariance_entries(1e-3 * math.cos(0.3), 1e-3 * math.sin(0.3), -100.0, RADAR)
    got = np.linalg.eigvalsh(np.array([[rxx, rxy], [rxy, ryy]]))
    np.testing.assert_allclose(got, _eigen(RADAR, 1e-3, -100.0, RHO2_FLOOR_M2), rtol=1e-12)


@pytest.mark.parametrize("radar", [RADAR, Radar(range_std_m=1.0, azimuth_std_deg=0.1, elevation_std_deg=3.0),
                                   Radar(range_std_m=30.0, azimuth_std_deg=5.0, elevation_std_deg=0.2)])
def test_the_eigenvalue_bound_stays_below_the_floored_covariance(radar):
    for rho in (0.0, 1e-6, 1e-4, 1e-3, 1e-2, 0.1, 1.0, 10.0, 300.0):
        for dz in (-50.0, -100.0, -150.0):
            lam = _eigen(radar, rho, dz, RHO2_FLOOR_M2)
            assert lam.min() >= float(min_eigenvalue_bound(radar, rho * rho, dz)) * (1 - 1e-12)
            assert lam.min() > 0
