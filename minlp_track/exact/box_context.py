r"""The box bound's view of a window: :class:`BoxContext`, every array the compiled box bound of
:mod:`minlp_track.kernels.box` reads, computed once per window — the discs' starts, the radar
constants, the targets at the measurement times, the shadows, the screens' footprints and masks,
the Kalman recursion's matrices. The maths each array serves is in
:mod:`minlp_track.exact.branch_bound` (points 1–5 of its docstring); the branch and bound and the
decomposition bound (:mod:`minlp_track.exact.hull_bound`) both build on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..estimation.tracking import cv_discrete
from ..kernels import box as kbox
from ..problem.objective import FEASIBILITY_TOL
from ..problem.window import Window
from ..world.dynamics import grown_buildings
from ..world.entities import Radar
from ..world.geometry import footprint_distances, packed_footprints
from ..world.sensing import radar_constants
from .information_bound import eigenvalue_constants
from .shadows import ShadowSet, window_shadows


def box_radar_constants(radar: Radar) -> NDArray[np.float64]:
    r"""The numbers of point 2 that depend on the radar alone, in the layout of
    :mod:`minlp_track.kernels.box` (``RC_*``): :math:`k, \lambda_\theta^4, \lambda_\phi^4,
    \sigma_r^2` (:func:`minlp_track.world.sensing.radar_constants`), :math:`\kappa = k +
    \tfrac14(1+\lambda_\theta^4)(1+\lambda_\phi^4)` and the eigenvalue bound's
    (:func:`minlp_track.exact.information_bound.eigenvalue_constants`)."""
    k, l4, lp4, sr2 = radar_constants(radar)
    kappa = k + 0.25 * (1.0 + l4) * (1.0 + lp4)
    return np.array([k, l4, lp4, sr2, kappa, *eigenvalue_constants(radar)], dtype=float)


@dataclass(frozen=True, eq=False)
class BoxContext:
    """Everything about a window the box bound needs, computed once, as the arrays the compiled
    box bound (:func:`minlp_track.kernels.box.box_bounds`) reads."""

    window: Window
    xy0: NDArray[np.float64]  # (U, 2)
    heading0: NDArray[np.float64]  # (U,)
    altitude: NDArray[np.float64]  # (U,)
    targets: NDArray[np.float64]  # (n_samples, J, 3) predicted positions at the measurement times
    radar: NDArray[np.float64]  # (U, 8): box_radar_constants per UAV
    range_max: NDArray[np.float64]  # (U,), inf without a range limit
    comm_r2: float  # squared comms radius of UAV 0
    dz_uav2: NDArray[np.float64]  # (U,) squared altitude difference to UAV 0
    shadows: ShadowSet  # disc index a n_samples + k: UAV a at measurement time k+1
    footprints: tuple[NDArray[np.float64], ...]  # packed: the buildings grown as the arc check grows
    # them, then the buildings themselves
    inside_mask: NDArray[np.bool_]  # (U, 2 buildings): the footprints a disc may not lie inside (point 5)
    inside_pad: NDArray[np.float64]  # (U, 2 buildings): how deep it may (1e-9 in grown ones, the
    # tolerance in the buildings themselves)
    loiter_mask: NDArray[np.bool_]  # (U, 2 buildings): the grown buildings a loiter circle must clear
    loiter_limits: NDArray[np.float64]  # (U, 2) loiter speed (the least) and turn (the largest)
    area: NDArray[np.float64]  # (2, 2) lo, hi (zeros without an area)
    kalman: tuple[NDArray[np.float64], ...]  # (p0 (J, 4, 4), phi, qd, gamma (J, H)) of the recursion
    weights: NDArray[np.float64]  # (U, H, 2) branching weight per unit of control width
    tangent: bool = True  # also the tangent bound ("The tangent bound" in the module docstring)
    # the continuous rule: (continuous, n, q, phi_h, qd_h); targets and shadows are then at its
    # measurement times (the window's sampling_window)
    sampling: tuple[Any, ...] = (False, 1, 0.0, np.eye(4), np.zeros((4, 4)))

    @classmethod
    def of(cls, window: Window, tangent: bool = True) -> BoxContext:
        """The context of ``window``; under the continuous rule without the tangent bound (it is of
        the discrete rule) and with the information at the rule's measurement times."""
        uavs, n_h, tol, margin = window.uavs, window.horizon_steps, FEASIBILITY_TOL, window.arc_margin_m
        geometry = window.sampling_window()  # where the measurements are taken
        n_sub = window.integration_subintervals
        phi_h, qd_h = cv_discrete(window.dt_s / n_sub, window.process_noise_psd)
        sampling = (window.continuous, n_sub, float(window.process_noise_psd),
                    np.ascontiguousarray(phi_h), np.ascontiguousarray(qd_h))
        alt = np.array([u.altitude_m for u in uavs], dtype=float)
        n_bld = len(window.buildings)
        # point 5: per UAV the buildings it cannot fly over, grown as the arc check grows them
        # (when it is on), else the buildings taller than it (when it flies above the tolerance)
        grown = np.array([[b.height_m + margin > u.altitude_m for b in window.buildings] for u in uavs],
                         dtype=bool).reshape(len(uavs), n_bld)
        tall = np.array([[b.height_m - u.altitude_m > tol for b in window.buildings] for u in uavs],
                        dtype=bool).reshape(len(uavs), n_bld)
        use_grown = np.logical_and(grown.any(axis=1), window.arc_substeps > 0)
        # a sample inside a grown building proves that a chord of the arc check crosses its
        # boundary only if the UAV started outside it: a UAV that starts inside may stay inside
        # without crossing a face (then only the building itself is screened, as a tall one)
        xy0 = np.array([u.xy_m for u in uavs], dtype=float).reshape(-1, 2)
        starts_out = footprint_distances(xy0, grown_buildings(window.buildings, margin)) > 1e-9
        by_grown = grown & use_grown[:, None] & starts_out
        by_tall = tall & (alt > tol)[:, None] & ~by_grown
        inside = np.concatenate([by_grown, by_tall], axis=1)
        pad = np.concatenate([np.full(by_grown.shape, 1e-9), np.full(by_tall.shape, tol)], axis=1)
        loiter = np.concatenate([grown & bool(window.terminal_loiter), np.zeros_like(tall)], axis=1)
        w = np.zeros((window.n_uavs, n_h, 2))
        for a, u in enumerate(uavs):
            step = u.speed_max_mps * window.dt_s
            for i in range(n_h):
                # how much one unit of width widens the sum of the position discs' radii (point 1)
                w[a, i, 0] = 0.5 * window.dt_s * (n_h - i)
                w[a, i, 1] = step * (0.25 * (n_h - i) + 0.5 * sum(n_h - m for m in range(i + 1, n_h)))
        return cls(
            window, np.array([u.xy_m for u in uavs], dtype=float).reshape(-1, 2),
            np.array([u.heading_rad for u in uavs], dtype=float), alt,
            np.array(np.swapaxes(window.sample_xyz, 0, 1), dtype=float, order="C"),
            np.array([box_radar_constants(u.radar) for u in uavs]),
            np.array([math.inf if u.radar.range_max_m is None else u.radar.range_max_m for u in uavs],
                     dtype=float),
            uavs[0].comm_radius_m ** 2,
            np.array([(u.altitude_m - uavs[0].altitude_m) ** 2 for u in uavs], dtype=float),
            ShadowSet.of([per_k for per_u in window_shadows(geometry) for per_k in per_u]),
            packed_footprints(grown_buildings(window.buildings, margin) + window.buildings),
            inside, pad, loiter,
            np.array([[u.speed_min_mps, u.heading_change_max_rad] for u in uavs], dtype=float),
            np.zeros((2, 2)) if window.area_m is None else np.array(window.area_m, dtype=float),
            tuple(np.array(x, dtype=float, order="C") for x in (window.track_cov, *window.transition,
                                                                window.gamma)), w,
            tangent and not window.continuous, sampling)

    def bounds(self, lo: NDArray[np.float64], hi: NDArray[np.float64], cutoff: float = math.inf) -> tuple[
            NDArray[np.float64], NDArray[np.bool_], NDArray[np.float64]]:
        """:func:`minlp_track.kernels.box.box_bounds` (or, under the continuous rule,
        :func:`~minlp_track.kernels.box.box_bounds_continuous`) on boxes ``(N, U, H, 2)``
        (contiguous): bounds, infeasibility and split scores; the tangent bound is skipped for
        boxes whose first bound reaches ``cutoff``."""
        w, sh = self.window, self.shadows
        screens = (self.inside_mask, self.inside_pad, self.loiter_mask, self.loiter_limits,
                   w.area_m is not None, self.area, w.separation_min_m - FEASIBILITY_TOL, FEASIBILITY_TOL)
        args = (lo, hi, float(w.dt_s), self.xy0, self.heading0, self.altitude, self.targets, self.radar,
                self.range_max, bool(w.comm_limited), self.comm_r2, self.dz_uav2, screens, self.footprints,
                (sh.start, sh.wedge, sh.front), sh.triangles, self.kalman, w.determinant == "full")
        # the kernel of the window's rule: a discrete run never compiles the continuous one
        if w.continuous:
            return kbox.box_bounds_continuous(*args, cutoff, self.sampling[1:])
        return kbox.box_bounds(*args, self.tangent, cutoff)
