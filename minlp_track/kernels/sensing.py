"""The converted radar covariance as plain arithmetic that numba can also compile
(``register_jitable``): the evaluator's kernels (:mod:`minlp_track.kernels.window`,
:mod:`minlp_track.kernels.tangent`) and the exact models (Pyomo, CasADi expressions) call these
same functions, so the measurement model has one source. The derivation is with
:func:`minlp_track.world.sensing.ground_covariance_entries`, which calls them with a radar's
constants (:func:`minlp_track.world.sensing.radar_constants`)."""

from __future__ import annotations

from typing import Any

from numba.extending import register_jitable

from ..core.constants import RHO2_FLOOR_M2


@register_jitable
def covariance_entries(dx: Any, dy: Any, dz: Any, k: float, l4: float, lp4: float,
                       sr2: float) -> tuple[Any, Any, Any]:
    """:func:`~minlp_track.world.sensing.ground_covariance_entries` with the radar's constants
    (:func:`~minlp_track.world.sensing.radar_constants`) passed as numbers. Plain arithmetic: the
    exact models call it on their expressions, and the compiled evaluator
    (:mod:`minlp_track.kernels.window`) calls this same function."""
    rho2 = dx * dx + dy * dy + RHO2_FLOOR_M2
    r2 = rho2 + dz * dz
    e_cc_phi = 0.5 * (1.0 + lp4 * (rho2 - dz * dz) / r2)
    c2t = (dx * dx - dy * dy) / rho2
    s2t = 2.0 * dx * dy / rho2
    return covariance_from_parts(dx, dy, dz, rho2, c2t, s2t, e_cc_phi, k, l4, sr2)


@register_jitable
def covariance_from_parts(dx: Any, dy: Any, dz: Any, rho2: Any, cos2theta: Any, sin2theta: Any,
                          e_cos2_phi: Any, k: float, l4: float, sr2: float) -> tuple[Any, Any, Any]:
    """:func:`~minlp_track.world.sensing.ground_covariance_from_parts` with the radar's constants
    passed as numbers."""
    scale = (rho2 + dz * dz + sr2) * e_cos2_phi
    rxx = k * dx * dx + scale * 0.5 * (1.0 + l4 * cos2theta)
    ryy = k * dy * dy + scale * 0.5 * (1.0 - l4 * cos2theta)
    rxy = k * dx * dy + scale * 0.5 * l4 * sin2theta
    return rxx, rxy, ryy
